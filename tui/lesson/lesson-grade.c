/*
 * lesson-grade.c -- judging what a student and the model did: an
 * expect: or until: condition evaluated and each of its comparisons
 * explained ("ok: simulated 4.565 deg/s; (8) gives 4.565 deg/s"), an
 * answer to an ask: graded against its tolerance, a prediction set
 * beside the simulation (compare:), and a task checked on the student's
 * own state (its until:, only: and ran: lines).
 */

#include "config.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lesson-int.h"
#include "tui/cmd.h"
#include "tui/fmt.h"
#include "tui/lawtext.h"
#include "tui/lab/progress.h"
#include "tui/util.h"

/* Note the equations "(8) (9)" of a passed expect: as compared. */
static void
grade_covered(struct lesson *l, const char *tags)
{
	const char *q;
	long n;

	for (q = tags; (q = strchr(q, '(')) != NULL; q++) {
		n = strtol(q + 1, NULL, 10);
		if (n >= 1 && n <= 42)
			l->covered[n] = 1;
	}
}

/*
 * v (SI) written in unit ("4.565 deg/s"), or plainly when unit is "";
 * a student's value (typed) in plain notation to six digits at most
 * ("60000 N/rad"), the model's with four at least.
 */
void
grade_value(char *buf, size_t len, double v, const char *unit, int typed)
{
	const struct unit *u = *unit != '\0' ? lesson_unit(unit) : NULL;
	char num[FMT_NUMLEN];

	if (u != NULL)
		v /= u->si;
	if (typed)
		fmt_num_plain(num, v, 6);
	else
		fmt_num(num, v);
	if (u == NULL && *unit != '\0')
		/* A readout's own unit, such as "deg/g": shown as the model. */
		snprintf(buf, len, "%s (SI)", num);
	else
		snprintf(buf, len, "%s%s%s", num, u != NULL ? " " : "",
		    u != NULL ? u->name : "");
}

/*
 * The student's answer v (SI) to it as typed: in the unit typed (NULL:
 * the question's), every digit given ("0.04608 rad/g", "60000 N/rad").
 */
void
grade_typed(char *buf, size_t len, const struct item *it, double v,
    const struct unit *typed)
{
	char num[FMT_NUMLEN];

	if (typed == NULL)
		typed = it->unit;
	fmt_num_plain(num, typed != NULL ? v / typed->si : v, 9);
	snprintf(buf, len, "%s%s%s", num, typed != NULL ? " " : "",
	    typed != NULL ? typed->name : "");
}

/* A difference or a tolerance (SI) in unit, to two digits. */
static void
grade_small(char *buf, size_t len, double v, const char *unit)
{
	const struct unit *u = *unit != '\0' ? lesson_unit(unit) : NULL;
	char num[FMT_NUMLEN];

	fmt_num_digits(num, u != NULL ? v / u->si : v, 2);
	snprintf(buf, len, "%s%s%s", num, u != NULL ? " " : "",
	    u != NULL ? u->name : "");
}

/*
 * A function of the model at a number as a student says it: "r at 60 s",
 * "k at 10 m/s" (its usage names the argument); 0, or -1.
 */
static int
grade_call_name(char *buf, size_t len, const struct node *n)
{
	static const struct {
		const char *arg, *unit;
	} args[] = { { "t", "s" }, { "u", "m/s" }, { "f", "Hz" } };
	const char *q = strchr(n->fn->usage, '(');
	char num[FMT_NUMLEN];
	size_t i, k;

	if (!n->fn->sim && strcmp(n->fn->name, "k_at") != 0 &&
	    strcmp(n->fn->name, "kL_at") != 0)
		return (-1);
	if (q == NULL || n->nargs != 1 || n->arg[0]->kind != N_NUM)
		return (-1);
	q += 1 + (q[1] == '[');
	k = strlen(n->fn->name);
	if (k > 3 && strcmp(n->fn->name + k - 3, "_at") == 0)
		k -= 3;
	for (i = 0; i < sizeof args / sizeof args[0]; i++) {
		if (strncmp(q, args[i].arg, 1) == 0 && !isalnum((unsigned
		    char)q[1])) {
			fmt_num_plain(num, n->arg[0]->num, 6);
			snprintf(buf, len, "%.*s at %s %s", (int)k,
			    n->fn->name, num, args[i].unit);
			return (0);
		}
	}
	return (-1);
}

/*
 * The name a student knows a side of a comparison by ("R", "|beta_ss|",
 * "t*", "|Q - 1|"), or "" when it is a longer formula.
 */
static void
grade_name(char *buf, size_t len, const struct node *n)
{
	char x[64], y[64];

	buf[0] = '\0';
	switch (n->kind) {
	case N_BUILTIN:
		snprintf(buf, len, "%s", n->ref.ro != NULL ? n->ref.ro->name :
		    n->name);
		break;
	case N_VAR:
		snprintf(buf, len, "%s", n->name);
		break;
	case N_NEG:
		grade_name(x, sizeof x, n->arg[0]);
		if (*x != '\0')
			snprintf(buf, len, "-%.40s", x);
		break;
	case N_BIN:
		if (n->op != '+' && n->op != '-')
			break;
		grade_name(x, sizeof x, n->arg[0]);
		if (n->arg[1]->kind == N_NUM)
			fmt_num_plain(y, n->arg[1]->num, 6);
		else
			grade_name(y, sizeof y, n->arg[1]);
		if (*x != '\0' && *y != '\0')
			snprintf(buf, len, "%.28s %c %.28s", x, n->op, y);
		break;
	case N_CALL:
		if (strcmp(n->fn->name, "abs") == 0) {
			grade_name(x, sizeof x, n->arg[0]);
			if (*x != '\0')
				snprintf(buf, len, "|%.40s|", x);
		} else if (grade_call_name(buf, len, n) != 0)
			buf[0] = '\0';
		break;
	default:
		break;
	}
}

/* Is n a yes/no readout (stable)? */
static int
grade_yesno(const struct node *n)
{
	return (n->kind == N_BUILTIN && n->ref.ro != NULL &&
	    n->ref.ro->type == READOUT_BOOL);
}

/* What one side of a comparison is, for the student: "simulated 4.5 deg/s". */
static void
grade_side(char *buf, size_t len, struct evalctx *c, const struct node *n,
    double v, const char *unit, const char *tags, int right)
{
	char val[FMT_NUMLEN + 32], name[64];
	int src = expr_sources(c->l, n);

	grade_value(val, sizeof val, v, unit, src == SRC_STUDENT);
	if (grade_verbose(c->s))
		name[0] = '\0';
	else
		grade_name(name, sizeof name, n);
	if (!grade_verbose(c->s) && grade_yesno(n))
		snprintf(val, sizeof val, "%s", v != 0 ? "yes" : "no");
	if (right && *tags != '\0' && (src & SRC_SIM) && !grade_verbose(c->s))
		snprintf(buf, len, "%s gives %s", tags, val);	/* from a run */
	else if (*name != '\0' && !grade_verbose(c->s) && (!right ||
	    *tags == '\0'))
		snprintf(buf, len, "%s%s = %s", src & SRC_STUDENT ? "your " :
		    "", name, val);
	else if (right && (src & SRC_SIM) && !grade_verbose(c->s))
		snprintf(buf, len, "%s", val);	/* not "simulated" twice */
	else if (src & SRC_SIM)
		snprintf(buf, len, "simulated %s", val);
	else if (src & SRC_STUDENT)
		snprintf(buf, len, "your %s", val);
	else if (right && *tags != '\0')
		snprintf(buf, len, "%s gives %s", tags, val);
	else if (n->kind == N_BUILTIN && n->ref.ro != NULL)
		snprintf(buf, len, "%s = %s", n->name, val);
	else if (right && (src & (SRC_PARAM | SRC_READOUT)))
		snprintf(buf, len, "the formula gives %s", val);
	else
		snprintf(buf, len, "%s", val);
}

int
grade_verbose(const struct session *s)
{
	return (s->opts.verbose || s->opts.check);
}

/* How a goal of a task reads: "below", "at least", "" (equal). */
static const char *
grade_goal_word(int op)
{
	switch (op) {
	case OP_LT:
		return ("below ");
	case OP_LE:
		return ("at most ");
	case OP_GT:
		return ("above ");
	case OP_GE:
		return ("at least ");
	case OP_NE:
		return ("other than ");
	default:
		return ("");
	}
}

/*
 * Say one comparison of a task's until: line for a student, as a goal:
 * "R = 313.8 m; wanted 100 m (within 0.5%)", "stable = no; wanted yes".
 */
static void
grade_goal(struct evalctx *c, const struct node *n, struct out *o,
    const char *fail, const char *bx, double y, const char *uy, double tol)
{
	char by[FMT_NUMLEN + 32], bt[FMT_NUMLEN + 32], pct[FMT_NUMLEN];
	double t;

	if (grade_yesno(n->arg[0]) && y == 0 && (n->op == OP_GT ||
	    n->op == OP_NE)) {
		out_printf(o, "  %s %s; wanted yes\n", fail, bx);
		return;
	}
	grade_value(by, sizeof by, y, uy, 0);
	if (n->op != OP_EQ) {
		out_printf(o, "  %s %s; wanted %s%s\n", fail, bx,
		    grade_goal_word(n->op), by);
		return;
	}
	if (n->rel && expr_eval(c, n->arg[2], &t) == 0)
		snprintf(bt, sizeof bt, "%s%%", fmt_num_digits(pct, t, 2));
	else
		grade_small(bt, sizeof bt, tol, uy);
	out_printf(o, "  %s %s; wanted %s (within %s)\n", fail, bx, by, bt);
}

/*
 * How near two sides of an equality are, for a student: "0.2%, within
 * 1%", or "0.02 m, within 0.13 m" next to zero.
 */
static void
grade_near(char *buf, size_t len, struct evalctx *c, const struct node *n,
    double x, double y, double tol, const char *uy)
{
	char bd[FMT_NUMLEN + 16], bt[FMT_NUMLEN + 16], pct[FMT_NUMLEN];
	double t;

	if (n->rel && y != 0 && expr_eval(c, n->arg[2], &t) == 0) {
		fmt_num_digits(pct, 100 * fabs(x - y) / fabs(y), 2);
		snprintf(bd, sizeof bd, "%s%%", pct);
		fmt_num_digits(pct, t, 2);
		snprintf(bt, sizeof bt, "%s%%", pct);
	} else {
		grade_small(bd, sizeof bd, fabs(x - y), uy);
		grade_small(bt, sizeof bt, tol, uy);
	}
	if (fabs(x - y) <= 1e-9 * fmax(fabs(x), fabs(y)))
		snprintf(buf, len, "the same");
	else
		snprintf(buf, len, "%s apart, %s %s", bd, n->op == OP_EQ ?
		    "within" : "more than", bt);
}

/*
 * The units the two sides of comparison n are shown in: each its own, or
 * both the measured side's when they are of one dimension (a bare
 * number, a formula of no unit of its own), so that they read alike; a
 * number written with a unit keeps it ("90 km/h").
 */
void
grade_units(const struct lesson *l, const struct node *n, const char **ux,
    const char **uy)
{
	struct dim dx, dy;

	*ux = expr_unit(l, n->arg[0]);
	*uy = expr_unit(l, n->arg[1]);
	if (expr_dim(l, n->arg[0], NULL, &dx, NULL) != 0 ||
	    expr_dim(l, n->arg[1], NULL, &dy, NULL) != 0)
		return;
	if (**ux != '\0' && n->arg[1]->unit == NULL &&
	    (dy.kind != DIM_KNOWN || dy.soft || dim_agree(&dx, &dy)))
		*uy = *ux;
	else if (**ux == '\0' && n->arg[0]->unit == NULL &&
	    (dx.kind != DIM_KNOWN || dx.soft))
		*ux = *uy;	/* a guess, read in the unit it is held to */
}

/*
 * Evaluate a condition and say on its own line what each comparison
 * found, as "ok: simulated 4.565 deg/s; (8) gives 4.565 deg/s", a
 * failure as fail says ("FAILED at FILE:LINE:", "not yet:"): 1 true,
 * 0 false, -1 error.  For a student, a task's goal (goal) says only
 * what is not reached yet, as a goal.
 */
static int
grade_cond(struct evalctx *c, const struct node *n, struct out *o,
    const char *fail, const char *tags, int goal)
{
	char bx[FMT_NUMLEN + 128], by[FMT_NUMLEN + 128], bd[FMT_NUMLEN + 32];
	char bt[FMT_NUMLEN + 32], bn[2 * FMT_NUMLEN + 96];
	const char *ux, *uy;
	double x, y, tol = 0, v;
	int r0, r1, plain = !grade_verbose(c->s);

	if (n->kind == N_AND || n->kind == N_OR) {
		if ((r0 = grade_cond(c, n->arg[0], o, fail, tags, goal)) < 0 ||
		    (r1 = grade_cond(c, n->arg[1], o, fail, tags, goal)) < 0)
			return (-1);
		return (n->kind == N_AND ? r0 && r1 : r0 || r1);
	}
	if (expr_eval(c, n, &v) != 0 || expr_eval(c, n->arg[0], &x) != 0 ||
	    expr_eval(c, n->arg[1], &y) != 0 ||
	    (n->arg[2] != NULL && expr_eval(c, n->arg[2], &tol) != 0))
		return (-1);
	if (n->arg[2] != NULL && tol < 0) {
		xasprintf(&c->cause, "the tolerance is negative (%g)", tol);
		return (-1);
	}
	if (n->rel && y == 0) {
		xasprintf(&c->cause, "a relative tolerance of 0 allows nothing: "
		    "compare with 0 within an absolute tolerance");
		return (-1);
	}
	if (n->rel)
		tol = fabs(y) * tol / 100;
	else if (n->arg[2] != NULL && y != 0 && tol >= fabs(y)) {
		xasprintf(&c->cause, "the tolerance %g is as large as the "
		    "value %g: the check cannot fail", tol, y);
		return (-1);
	}
	grade_units(c->l, n, &ux, &uy);
	grade_side(bx, sizeof bx, c, n->arg[0], x, ux, tags, 0);
	if (plain && goal) {
		/* What is reached already needs no word. */
		if (v == 0)
			grade_goal(c, n, o, fail, bx, y, uy, tol);
		return (v != 0);
	}
	if (plain && n->op != OP_EQ && n->op != OP_NE)
		grade_value(by, sizeof by, y, uy, 0);	/* a bound */
	else
		grade_side(by, sizeof by, c, n->arg[1], y, uy, tags, 1);
	out_printf(o, "  %s ", v != 0 ? "ok:" : fail);
	if (plain && (n->op == OP_EQ || n->op == OP_NE)) {
		grade_near(bn, sizeof bn, c, n, x, y, tol, uy);
		out_printf(o, "%s%s %s (%s)\n", bx, n->op == OP_EQ ? ";" :
		    ", not", by, bn);
	} else if (plain)
		out_printf(o, "%s, %s%s\n", bx, grade_goal_word(n->op), by);
	else if (n->op == OP_EQ || n->op == OP_NE) {
		grade_small(bd, sizeof bd, fabs(x - y), uy);
		grade_small(bt, sizeof bt, tol, uy);
		out_printf(o, "%s%s %s (difference %s, allowed %s)\n", bx,
		    n->op == OP_EQ ? ";" : ", not", by, bd, bt);
	} else
		out_printf(o, "%s %s %s\n", bx, expr_cmp_name(n->op), by);
	return (v != 0);
}

/* Evaluate an expect: or until: item; 1 passed, 0 failed, -1 error. */
int
grade_check(struct evalctx *c, const struct item *it, struct out *o,
    const char *word)
{
	char *fail;
	int rv;

	if (grade_verbose(c->s)) {
		xasprintf(&fail, "FAILED at %s:%d:", it->file, it->line);
		out_printf(o, "%s%s%s: %s\n", word, *it->tags != '\0' ? " " :
		    "", it->tags, it->text);
	} else
		fail = xstrdup(strcmp(word, "until") == 0 ? "not yet:" :
		    "FAILED:");
	c->missing[0] = '\0';
	rv = grade_cond(c, it->expr, o, fail, it->tags, it->kind == IT_UNTIL);
	if (rv < 0 && it->kind == IT_UNTIL && c->missing[0] != '\0') {
		/* The student's car lacks it (no u_crit yet): not done. */
		out_printf(o, "  %s %s\n", fail, c->missing);
		rv = 0;
	}
	free(fail);
	if (rv < 0)
		return (play_fail(c->l, it, o, c->cause));
	if (rv > 0 && it->covers)
		grade_covered(c->l, it->tags);
	return (rv);
}

/* Note one expectation's outcome in r. */
void
grade_note(struct lesson_result *r, int passed)
{
	size_t n = strlen(r->checks);

	if (!passed)
		r->failed++;
	if (n < LESSON_CHECKS_MAX) {
		r->checks[n] = passed ? '+' : '-';
		r->checks[n + 1] = '\0';
	}
}

/* The unit of question it a student's answer is in, or NULL when wrong. */
int
grade_answer_si(const struct item *it, double v, const struct unit *u,
    double *si, char **cause)
{
	char *list;

	if (u == NULL) {
		*si = it->unit != NULL ? v * it->unit->si : v;
		return (0);
	}
	if (it->unit == NULL || u->dim != it->unit->dim) {
		if (it->unit == NULL)
			xasprintf(cause, "%s is a pure number: give it without "
			    "a unit", it->var);
		else {
			list = units_list(it->unit->dim);
			xasprintf(cause, "%s is in %s, not %s (one of: %s)",
			    it->var, it->unit->name, u->name, list);
			free(list);
		}
		return (-1);
	}
	*si = v * u->si;
	return (0);
}

/* The right answer of ask: item it and its tolerance, both SI. */
int
grade_right(struct evalctx *c, const struct item *it, double *right,
    double *tol)
{
	if (expr_eval(c, it->expr, right) != 0 ||
	    expr_eval(c, it->tol, tol) != 0)
		return (-1);
	if (it->rel)
		*tol = fabs(*right) * *tol / 100;
	return (0);
}

/* Is answer v to ask: item it right?  1 yes, 0 no, -1 error. */
int
grade_answer(struct evalctx *c, const struct item *it, double v)
{
	double right, tol;

	if (grade_right(c, it, &right, &tol) != 0)
		return (-1);
	return (fabs(v - right) <= tol);
}

/*
 * Show how ask: item it is worked out, its values filled in as they are
 * now: its solution: line, with prefix, if it has one.  The hint is
 * filled in too (without a person it is not shown), so that headless
 * playback finds a value that cannot be.  0, or -1 after play_fail.
 */
int
grade_worked(struct evalctx *c, const struct item *it, struct out *o,
    const char *prefix)
{
	char *text;

	if (it->hint != NULL) {
		if ((text = play_text(c, it, "hint", it->hint, o)) == NULL)
			return (-1);
		free(text);
	}
	if (it->solution == NULL)
		return (0);
	if ((text = play_text(c, it, "solution", it->solution, o)) == NULL)
		return (-1);
	text_wrap(o, prefix, text);
	free(text);
	return (0);
}

/* The step (0-based) of l whose predict: asks for var, or -1. */
static int
grade_predict_step(const struct lesson *l, const char *var)
{
	int i, j;

	for (i = 0; i < l->nsteps; i++) {
		for (j = 0; j < l->step[i].n; j++) {
			if (l->step[i].item[j].kind == IT_PREDICT &&
			    strcmp(l->step[i].item[j].var, var) == 0)
				return (i);
		}
	}
	return (-1);
}

/* compare: NAME with EXPR -- what the student predicted, and the model. */
int
grade_compare(struct evalctx *c, const struct item *it, struct out *o)
{
	const char *unit;
	char bx[FMT_NUMLEN + 32], by[FMT_NUMLEN + 32], bd[FMT_NUMLEN + 48];
	char pct[FMT_NUMLEN + 32];
	double x, y;
	int i, k;

	if (expr_eval(c, it->expr, &y) != 0)
		return (play_fail(c->l, it, o, c->cause));
	i = lesson_var_find(c->l, it->var, strlen(it->var));
	unit = c->l->var[i].unit;
	if (*unit == '\0')
		unit = expr_unit(c->l, it->expr);
	grade_value(by, sizeof by, y, unit, 0);
	if (!c->l->var[i].set) {
		out_printf(o, "The simulation gives %s.\n", by);
		return (0);
	}
	grade_value(bx, sizeof bx, c->l->var[i].value, unit, 1);
	if (c->s->player.lesson == c->l &&
	    (k = grade_predict_step(c->l, it->var)) >= 0)
		progress_compared(c->s, c->l->name, c->l->nsteps, k, it->var,
		    y, o);
	x = c->l->var[i].value;
	/* Next to zero a percentage says nothing: the difference does. */
	if (x != 0 && y != 0 && fabs(x - y) <= 10 * fabs(y))
		snprintf(bd, sizeof bd, " (%s%% off)", fmt_num_digits(pct,
		    100 * fabs(x - y) / fabs(y), 2));
	else if (x != y) {
		grade_value(pct, sizeof pct, fabs(x - y), unit, 0);
		snprintf(bd, sizeof bd, " (off by %s)", pct);
	} else
		bd[0] = '\0';
	out_printf(o, "You predicted %s; the simulation gives %s%s.\n", bx, by,
	    bd);
	return (0);
}

/* Are the laws the same? */
static int
grade_same_law(const struct law *a, const struct law *b)
{
	int i;

	if (a->kind != b->kind || a->k != b->k || a->f_eq != b->f_eq ||
	    a->n != b->n || a->delay != b->delay || a->lag != b->lag ||
	    a->kr != b->kr)
		return (0);
	for (i = 0; i < a->n; i++) {
		if (a->x[i] != b->x[i] || a->y[i] != b->y[i])
			return (0);
	}
	return (1);
}

/* Is word w in the blank-separated list? */
static int
grade_listed(const char *list, const char *w)
{
	size_t len = strlen(w);
	const char *q;

	for (q = list; (q = strstr(q, w)) != NULL; q += len) {
		if ((q == list || q[-1] == ' ') &&
		    (q[len] == '\0' || q[len] == ' '))
			return (1);
	}
	return (0);
}

/*
 * The shortest text of v that reads back as v, so that the command that
 * puts a value back puts back exactly the value the rule compares.
 */
static void
grade_exact(char *buf, size_t len, double v)
{
	int prec;

	for (prec = 1; prec < 17; prec++) {
		snprintf(buf, len, "%.*g", prec, v);
		if (strtod(buf, NULL) == v && (strchr(buf, 'e') == NULL ||
		    fabs(v) < 1e-4))
			return;		/* 1360, not 1.36e+03 */
	}
	snprintf(buf, len, "%.17g", v);
}

/*
 * Say that parameter par changed although only: did not let it, with the
 * value it had, the value it has and the command that puts it back.
 */
static void
grade_changed(const struct param *par, const struct session *s,
    const struct session *then, const char *only, struct out *o)
{
	char *now, *was, back[32];

	now = param_format(par, s);
	was = param_format(par, then);
	grade_exact(back, sizeof back, param_get(par, then));
	out_printf(o, "  not this way: only %s may change: %s is %s, was "
	    "%s; set %s %s %s puts it back\n", only, par->name, now, was,
	    par->name, back, par->unit);
	free(now);
	free(was);
}

int
grade_rules(const struct item *task, struct session *s, struct out *o)
{
	const struct lesson_player *p = &s->player;
	const struct param *par;
	struct session then;
	char *w, *copy, *q, *now, *was, *back;
	int ok = 1, i;

	if (task->only != NULL) {
		then = *s;
		then.veh = p->task_veh;
		then.u = p->task_u;
		then.df = p->task_df;
		then.f_lag = p->task_f_lag;
		for (par = param_table; par->name != NULL; par++) {
			if (param_get(par, s) != param_get(par, &then) &&
			    !grade_listed(task->only, par->name)) {
				grade_changed(par, s, &then, task->only, o);
				ok = 0;
			}
		}
		if (!grade_same_law(&s->law, &p->task_law) &&
		    !grade_listed(task->only, "law")) {
			now = lawtext_format(&s->law, 4);
			was = lawtext_format(&p->task_law, 4);
			back = lawtext_format(&p->task_law, 15);
			out_printf(o, "  not this way: only %s may change: "
			    "the law is %s, was %s; law %s puts it back\n",
			    task->only, now, was, back);
			free(now);
			free(was);
			free(back);
			ok = 0;
		}
	}
	if (task->ran != NULL) {
		copy = xstrdup(task->ran);
		for (q = copy; (w = strsep(&q, " ")) != NULL; ) {
			for (i = 0; cmd_table[i] != NULL; i++) {
				if (strcmp(cmd_table[i]->name, w) == 0)
					break;
			}
			if (i < SESSION_CMDS && cmd_table[i] != NULL &&
			    s->cmd_ran[i] > p->task_cmds)
				continue;
			out_printf(o, "  not yet: run %s first\n", w);
			ok = 0;
		}
		free(copy);
	}
	return (ok);
}

/* Evaluate the until: lines of step i's task: 1 all hold, 0 not, -1. */
int
grade_until(struct lesson *l, int i, struct session *s, struct out *o)
{
	struct evalctx c;
	struct step *st = &l->step[i];
	int j, rv, done = 1;

	for (j = st->task; j < st->n; j++) {
		if (st->item[j].kind != IT_UNTIL)
			continue;
		play_ctx(&c, l, s);
		rv = grade_check(&c, &st->item[j], o, "until");
		free(c.cause);
		if (rv < 0)
			return (-1);
		if (rv == 0)
			done = 0;
	}
	return (done);
}

/*
 * Check the task of step i on the student's state s: 0 when it is done,
 * 1 when not yet (o says what is still wrong), -1 on error; 0 for a step
 * without a task.
 */
int
grade_task(struct lesson *l, int i, struct session *s, struct out *o)
{
	struct step *st;
	const struct item *hint = NULL;
	struct evalctx c;
	char *text, *why;
	int j, done;

	if (i < 0 || i >= l->nsteps || l->step[i].task < 0)
		return (0);
	st = &l->step[i];
	for (j = st->task; j < st->n && hint == NULL; j++) {
		if (st->item[j].kind == IT_HINT)
			hint = &st->item[j];
	}
	if ((done = grade_until(l, i, s, o)) < 0)
		return (-1);
	if (!grade_rules(&st->item[st->task], s, o))
		done = 0;
	if (done) {
		out_printf(o, "Task done.\n");
		return (0);
	}
	if (hint == NULL) {
		out_printf(o, "Not yet: the task is not done.\n");
		return (1);
	}
	/* The hint's values are those of the student's state now. */
	play_ctx(&c, l, s);
	if (text_interp(l, &c, hint->text, 0, &text, &why) != 0) {
		/* A value it names has none on this car: no hint yet. */
		if (c.missing[0] != '\0' && !grade_verbose(s)) {
			free(why);
			free(c.cause);
			out_printf(o, "Not yet: the task is not done.\n");
			return (1);
		}
		play_fail(l, hint, o, why);
		free(why);
		free(c.cause);
		return (-1);
	}
	free(c.cause);
	out_printf(o, "Not yet: the task is not done. Hint: %s\n", text);
	free(text);
	return (1);
}
