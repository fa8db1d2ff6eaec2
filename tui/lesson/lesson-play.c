/*
 * lesson-play.c -- playing a lesson: a step's commands, captures and
 * expectations run on a session with a transcript, a task checked on the
 * student's own state, a whole lesson headless (--check), and the
 * session's lesson player, which the lesson command and the full screen
 * move through the steps.
 *
 * Playing a step says what happened (struct lesson_result); the player
 * records that in the student's progress.
 */

#include "config.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lesson-int.h"
#include "tui/cmd.h"
#include "tui/fmt.h"
#include "tui/lab/progress.h"
#include "tui/policy.h"
#include "tui/util.h"

/* Record a run-time error at an item and show it in the transcript. */
static int
play_fail(struct lesson *l, const struct item *it, struct out *o,
    const char *msg)
{
	free(l->error);
	xasprintf(&l->error, "%s:%d: %s", it->file, it->line, msg);
	out_printf(o, "%s\n", l->error);
	return (-1);
}

/*
 * Fill in the {EXPR} parts of a text of item it for a person (what is
 * its keyword, or NULL for the item's own): the text, allocated, or NULL
 * after play_fail.
 */
static char *
play_text(struct evalctx *c, const struct item *it, const char *what,
    const char *text, struct out *o)
{
	char *res, *why, *msg;

	if (text_interp(c->l, c, text, 0, &res, &why) == 0)
		return (res);
	if (what != NULL) {
		xasprintf(&msg, "%s: %s", what, why);
		free(why);
		why = msg;
	}
	play_fail(c->l, it, o, why);
	free(why);
	return (NULL);
}

/*
 * Run one command line; *failed counts a failed expect command.  The
 * line as run goes to *ran unless ran is NULL.
 */
static int
play_cmd(struct evalctx *c, const struct item *it, struct out *o,
    const char *mark, int *failed, char **ran)
{
	enum cmd_retval rv;
	char *line, *cause = NULL, *msg;
	int pack, dirty;

	if (text_interp(c->l, c, it->text, 1, &line, &cause) != 0) {
		play_fail(c->l, it, o, cause);
		free(cause);
		return (-1);
	}
	out_printf(o, "> %s%s\n", line, mark);
	/*
	 * A lesson pack's commands write no files (policy.h), and what a
	 * lesson sets is not a change of the student's to save on quitting.
	 */
	pack = c->s->lesson_cmd;
	dirty = c->s->dirty;
	c->s->lesson_cmd = c->l->by_name;
	rv = cmd_execute(c->s, line, o, &cause);
	c->s->lesson_cmd = pack;
	c->s->dirty = dirty;
	if (rv == CMD_QUIT) {
		free(line);
		free(cause);
		return (play_fail(c->l, it, o, "quit has no place in a lesson"));
	}
	if (rv == CMD_ERROR) {
		xasprintf(&msg, "%s", cause != NULL ? cause : "failed");
		if (cmd_line_is(line, "expect")) {
			out_printf(o, "  FAILED at %s:%d: %s\n", it->file,
			    it->line, msg);
			(*failed)++;
			c->l->nfailed++;
		} else {
			play_fail(c->l, it, o, msg);
			free(msg);
			free(line);
			free(cause);
			return (-1);
		}
		free(msg);
	}
	if (cmd_line_is(line, "expect"))
		c->l->nchecks++;
	if (ran != NULL)
		*ran = line;
	else
		free(line);
	free(cause);
	return (0);
}

/* Note the equations "(8) (9)" of a passed expect: as compared. */
static void
play_covered(struct lesson *l, const char *tags)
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
static void
play_value(char *buf, size_t len, double v, const char *unit, int typed)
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
static void
play_typed(char *buf, size_t len, const struct item *it, double v,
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
play_small(char *buf, size_t len, double v, const char *unit)
{
	const struct unit *u = *unit != '\0' ? lesson_unit(unit) : NULL;
	char num[FMT_NUMLEN];

	fmt_num_digits(num, u != NULL ? v / u->si : v, 2);
	snprintf(buf, len, "%s%s%s", num, u != NULL ? " " : "",
	    u != NULL ? u->name : "");
}

/* What one side of a comparison is, for the student: "simulated 4.5 deg/s". */
static void
play_side(char *buf, size_t len, struct evalctx *c, const struct node *n,
    double v, const char *unit, const char *tags, int right)
{
	char val[FMT_NUMLEN + 32];
	int src = expr_sources(c->l, n);

	play_value(val, sizeof val, v, unit, src == SRC_STUDENT);
	if (src & SRC_SIM)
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

/*
 * Evaluate a condition and say on its own line what each comparison
 * found, as "ok: simulated 4.565 deg/s; (8) gives 4.565 deg/s": 1 true,
 * 0 false, -1 error.
 */
static int
play_cond(struct evalctx *c, const struct node *n, struct out *o,
    const char *where, const char *tags)
{
	char bx[FMT_NUMLEN + 64], by[FMT_NUMLEN + 64], bd[FMT_NUMLEN + 32];
	char bt[FMT_NUMLEN + 32];
	const char *ux, *uy;
	double x, y, tol = 0, v;
	int r0, r1;

	if (n->kind == N_AND || n->kind == N_OR) {
		if ((r0 = play_cond(c, n->arg[0], o, where, tags)) < 0 ||
		    (r1 = play_cond(c, n->arg[1], o, where, tags)) < 0)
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
	ux = expr_unit(c->l, n->arg[0]);
	uy = expr_unit(c->l, n->arg[1]);
	if (*ux == '\0')
		ux = uy;
	if (*uy == '\0')
		uy = ux;
	play_side(bx, sizeof bx, c, n->arg[0], x, ux, tags, 0);
	play_side(by, sizeof by, c, n->arg[1], y, uy, tags, 1);
	out_printf(o, "  %s%s%s ", v != 0 ? "ok" : "FAILED", v != 0 ? "" :
	    " at ", v != 0 ? ":" : where);
	if (n->op == OP_EQ || n->op == OP_NE) {
		play_small(bd, sizeof bd, fabs(x - y), uy);
		play_small(bt, sizeof bt, tol, uy);
		out_printf(o, "%s%s %s (difference %s, allowed %s)\n", bx,
		    n->op == OP_EQ ? ";" : ", not", by, bd, bt);
	} else
		out_printf(o, "%s %s %s\n", bx, expr_cmp_name(n->op), by);
	return (v != 0);
}

/* Evaluate an expect: or until: item; 1 passed, 0 failed, -1 error. */
static int
play_check(struct evalctx *c, const struct item *it, struct out *o,
    const char *word)
{
	char *where;
	int rv;

	xasprintf(&where, "%s:%d:", it->file, it->line);
	out_printf(o, "%s%s%s: %s\n", word, *it->tags != '\0' ? " " : "",
	    it->tags, it->text);
	rv = play_cond(c, it->expr, o, where, it->tags);
	free(where);
	if (rv < 0)
		return (play_fail(c->l, it, o, c->cause));
	if (rv > 0 && it->covers)
		play_covered(c->l, it->tags);
	return (rv);
}

/* Set up an evaluation context. */
static void
play_ctx(struct evalctx *c, struct lesson *l, struct session *s)
{
	memset(c, 0, sizeof *c);
	c->l = l;
	c->s = s;
}

/* Note one expectation's outcome in r. */
static void
play_note(struct lesson_result *r, int passed)
{
	size_t n = strlen(r->checks);

	if (!passed)
		r->failed++;
	if (n < LESSON_CHECKS_MAX) {
		r->checks[n] = passed ? '+' : '-';
		r->checks[n + 1] = '\0';
	}
}

/* Give lesson variable name the value v. */
static void
play_set_var(struct lesson *l, const char *name, double v)
{
	int i = lesson_var_find(l, name, strlen(name));

	l->var[i].value = v;
	l->var[i].set = 1;
}

/* ------------------------------------------------------- questions */

/* A student's answers (--check --answers FILE): NAME VALUE [UNIT] lines. */
struct lesson_answers {
	char *file;
	int n;
	struct answer {
		char *name;
		double value;			/* as written */
		const struct unit *unit;	/* as written, or NULL */
		int line;
	} *a;
};

/* The perfect student: the lesson's answers and examples. */
static const struct lesson_answers play_perfect;

/* The unit of question it a student's answer is in, or NULL when wrong. */
static int
play_answer_si(const struct item *it, double v, const struct unit *u,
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
static int
play_right(struct evalctx *c, const struct item *it, double *right,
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
static int
play_grade(struct evalctx *c, const struct item *it, double v)
{
	double right, tol;

	if (play_right(c, it, &right, &tol) != 0)
		return (-1);
	return (fabs(v - right) <= tol);
}

/* How a question (its text filled in) is asked: "Predict (in deg/s): ...". */
static void
play_ask(struct out *o, const struct item *it, const char *text)
{
	char *prefix;

	xasprintf(&prefix, "%s%s%s%s: ", it->kind == IT_PREDICT ? "Predict" :
	    "Question", it->unit != NULL ? " (in " : "", it->unit != NULL ?
	    it->unit->name : "", it->unit != NULL ? ")" : "");
	text_wrap(o, prefix, text);
	free(prefix);
}

/* Find NAME in a student's answers, or NULL. */
static const struct answer *
play_find_answer(const struct lesson_answers *ans, const char *name)
{
	int i;

	for (i = 0; i < ans->n; i++) {
		if (strcmp(ans->a[i].name, name) == 0)
			return (&ans->a[i]);
	}
	return (NULL);
}

/*
 * Show how ask: item it is worked out, its values filled in as they are
 * now: its solution: line, with prefix, if it has one.  The hint is
 * filled in too (without a person it is not shown), so that headless
 * playback finds a value that cannot be.  0, or -1 after play_fail.
 */
static int
play_worked(struct evalctx *c, const struct item *it, struct out *o,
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

/*
 * Answer question it, asked as text, without a person: as the perfect
 * student, or from a student's answers.  0, or -1 on an error; r->wrong
 * counts a wrong answer.
 */
static int
play_headless(struct evalctx *c, const struct item *it, const char *text,
    struct out *o, const struct lesson_answers *ans, struct lesson_result *r)
{
	const struct answer *a = NULL;
	char val[FMT_NUMLEN + 32], *why = NULL;
	double v, right, tol;
	int ok;

	if (ans != &play_perfect)
		a = play_find_answer(ans, it->var);
	if (it->kind == IT_PREDICT) {
		if (a != NULL) {
			if (play_answer_si(it, a->value, a->unit, &v,
			    &why) != 0) {
				play_fail(c->l, it, o, why);
				free(why);
				return (-1);
			}
		} else if (ans == &play_perfect && it->has_example)
			v = it->example;
		else {
			out_printf(o, "  (no prediction)\n");
			return (0);
		}
		play_set_var(c->l, it->var, v);
		play_typed(val, sizeof val, it, v, a != NULL ? a->unit : NULL);
		out_printf(o, "  predicted %s\n", val);
		return (0);
	}
	if (play_right(c, it, &right, &tol) != 0)
		return (play_fail(c->l, it, o, c->cause));
	if (play_worked(c, it, o, "  Solution: ") != 0)
		return (-1);
	v = right;
	ok = 1;
	if (ans != &play_perfect) {
		if (a == NULL)
			ok = 0;
		else if (play_answer_si(it, a->value, a->unit, &v, &why) != 0) {
			out_printf(o, "  %s\n", why);
			free(why);
			ok = 0;
		} else
			ok = fabs(v - right) <= tol;
	}
	if (a != NULL)
		play_typed(val, sizeof val, it, v, a->unit);
	else
		play_value(val, sizeof val, v, it->unit != NULL ?
		    it->unit->name : "", 0);
	c->l->nchecks++;
	if (ok) {
		out_printf(o, "  answered %s: right\n", val);
		play_set_var(c->l, it->var, v);
		return (0);
	}
	c->l->nfailed++;
	r->wrong++;
	if (a == NULL)
		xasprintf(&why, "%s:%d: ask %s: \"%s\" was not answered in %s",
		    it->file, it->line, it->var, text, ans->file);
	else
		xasprintf(&why, "%s:%d: ask %s: \"%s\" answered %s (%s:%d), "
		    "which is not right", it->file, it->line, it->var, text,
		    val, ans->file, a->line);
	out_printf(o, "  WRONG at %s\n", why);
	fprintf(stderr, "%s\n", why);
	free(why);
	play_set_var(c->l, it->var, right);	/* the lesson goes on right */
	return (0);
}

/* The step (0-based) of l whose predict: asks for var, or -1. */
static int
play_predict_step(const struct lesson *l, const char *var)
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
static int
play_compare(struct evalctx *c, const struct item *it, struct out *o)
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
	play_value(by, sizeof by, y, unit, 0);
	if (!c->l->var[i].set) {
		out_printf(o, "The simulation gives %s.\n", by);
		return (0);
	}
	play_value(bx, sizeof bx, c->l->var[i].value, unit, 1);
	if (c->s->player.lesson == c->l &&
	    (k = play_predict_step(c->l, it->var)) >= 0)
		progress_compared(c->s, c->l->name, c->l->nsteps, k, it->var,
		    y, o);
	x = c->l->var[i].value;
	/* Next to zero a percentage says nothing: the difference does. */
	if (x != 0 && y != 0 && fabs(x - y) <= 10 * fabs(y))
		snprintf(bd, sizeof bd, " (%s%% off)", fmt_num_digits(pct,
		    100 * fabs(x - y) / fabs(y), 2));
	else if (x != y) {
		play_value(pct, sizeof pct, fabs(x - y), unit, 0);
		snprintf(bd, sizeof bd, " (off by %s)", pct);
	} else
		bd[0] = '\0';
	out_printf(o, "You predicted %s; the simulation gives %s%s.\n", bx, by,
	    bd);
	return (0);
}

/* ------------------------------------------------------- playing steps */

/*
 * Play one item of step st: 0, 1 when it is a question to wait for (ans
 * is NULL: a person answers), or -1 on an error.  What the item shows,
 * its values filled in now, is added to the step's shown text.
 */
static int
play_item(struct lesson *l, struct step *st, int j, struct session *s,
    struct out *o, int narrate, const struct lesson_answers *ans,
    struct lesson_result *r)
{
	const struct item *it = &st->item[j];
	struct evalctx c;
	char num[FMT_NUMLEN], *text = NULL;
	int rv = 0, failed = 0;
	double v;

	play_ctx(&c, l, s);
	switch (it->kind) {
	case IT_TEXT:
	case IT_TASK:
	case IT_HINT:
	case IT_PREDICT:
	case IT_ASK:
		if ((text = play_text(&c, it, NULL, it->text, o)) == NULL) {
			free(c.cause);
			return (-1);
		}
		break;
	default:
		break;
	}
	switch (it->kind) {
	case IT_TEXT:
		if (narrate) {
			if (j > 0 && st->item[j - 1].kind != IT_TEXT)
				out_printf(o, "\n");
			text_wrap(o, "", text);
			out_printf(o, "\n");
		}
		break;
	case IT_CMD:
		rv = play_cmd(&c, it, o, "", &failed, &text);
		if (rv == 0 && cmd_line_is(it->text, "expect"))
			play_note(r, failed == 0);
		break;
	case IT_LET:
		if (expr_eval(&c, it->expr, &v) != 0) {
			rv = play_fail(l, it, o, c.cause);
			break;
		}
		play_set_var(l, it->var, v);
		snprintf(num, sizeof num, "%.7g", v);
		out_printf(o, "let %s = %s\n", it->var, num);
		break;
	case IT_EXPECT:
		l->nchecks++;
		if ((rv = play_check(&c, it, o, "expect")) == 0)
			l->nfailed++;
		if (rv >= 0)
			play_note(r, rv);
		rv = rv < 0 ? -1 : 0;
		break;
	case IT_FIGURE:
		out_printf(o, "%s: %s\n", it->tags, it->text);
		text = xstrdup(it->text);
		break;
	case IT_TASK:
		text_wrap(o, "Task: ", text);
		break;
	case IT_HINT:
		if (narrate)
			text_wrap(o, "Hint: ", text);
		break;
	case IT_PREDICT:
	case IT_ASK:
		play_ask(o, it, text);
		if (ans == NULL)
			rv = 1;
		else
			rv = play_headless(&c, it, text, o, ans, r);
		break;
	case IT_COMPARE:
		rv = play_compare(&c, it, o);
		break;
	case IT_UNTIL:
	case IT_SOLUTION:
		break;
	}
	if (rv >= 0 && text != NULL)
		text_add(&st->shown, &st->shown_prev, it, text_piece(it, text));
	free(text);
	free(c.cause);
	return (rv);
}

/*
 * Play step i from item from on: the index of the question it stopped
 * at (ans NULL), the number of items when the step is over, or -1.
 */
static int
play_items(struct lesson *l, int i, int from, struct session *s,
    struct out *o, int narrate, const struct lesson_answers *ans,
    struct lesson_result *r)
{
	struct step *st = &l->step[i];
	int j, rv;

	if (from == 0) {
		free(st->shown);
		st->shown = xstrdup("");
		st->shown_prev = -1;
	}
	for (j = from; j < st->n; j++) {
		if ((rv = play_item(l, st, j, s, o, narrate, ans, r)) < 0) {
			r->error = 1;
			return (-1);
		}
		if (rv > 0)
			return (j);
	}
	r->pending = st->task >= 0;
	return (j);
}

/* Start step i: clear the error; 0, or -1 when there is no such step. */
static int
play_begin(struct lesson *l, int i, struct out *o, struct lesson_result *r)
{
	memset(r, 0, sizeof *r);
	free(l->error);
	l->error = NULL;
	if (i < 0 || i >= l->nsteps) {
		xasprintf(&l->error, "%s: no step %d (the lesson has %d)",
		    l->path, i + 1, l->nsteps);
		out_printf(o, "%s\n", l->error);
		r->error = 1;
		return (-1);
	}
	return (0);
}

/* Play step i whole, the questions answered by ans. */
static int
play_step(struct lesson *l, int i, struct session *s, struct out *o,
    int narrate, const struct lesson_answers *ans, struct lesson_result *r)
{
	if (play_begin(l, i, o, r) != 0 ||
	    play_items(l, i, 0, s, o, narrate, ans, r) < 0)
		return (-1);
	return (r->failed);
}

int
lesson_step_play(struct lesson *l, int i, struct session *s, struct out *o,
    int narrate, struct lesson_result *res)
{
	struct lesson_result mine;

	return (play_step(l, i, s, o, narrate, &play_perfect,
	    res != NULL ? res : &mine));
}

/* Are the laws the same? */
static int
play_same_law(const struct law *a, const struct law *b)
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
play_listed(const char *list, const char *w)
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
 * Check a task's only: and ran: lines against the state it started from
 * (s->player's task_* fields): 1 when they hold, 0 (o says why) if not.
 */
static int
play_task_rules(const struct item *task, struct session *s, struct out *o)
{
	const struct lesson_player *p = &s->player;
	const struct param *par;
	struct session then;
	char *w, *copy, *q;
	int ok = 1, i;

	if (task->only != NULL) {
		then = *s;
		then.veh = p->task_veh;
		then.u = p->task_u;
		then.df = p->task_df;
		then.f_lag = p->task_f_lag;
		for (par = param_table; par->name != NULL; par++) {
			if (param_get(par, s) != param_get(par, &then) &&
			    !play_listed(task->only, par->name)) {
				out_printf(o, "  not this way: the task lets "
				    "you change only %s, and %s changed\n",
				    task->only, par->name);
				ok = 0;
			}
		}
		if (!play_same_law(&s->law, &p->task_law) &&
		    !play_listed(task->only, "law")) {
			out_printf(o, "  not this way: the task lets you change "
			    "only %s, and the law changed\n", task->only);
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
static int
play_until(struct lesson *l, int i, struct session *s, struct out *o)
{
	struct evalctx c;
	struct step *st = &l->step[i];
	int j, rv, done = 1;

	for (j = st->task; j < st->n; j++) {
		if (st->item[j].kind != IT_UNTIL)
			continue;
		play_ctx(&c, l, s);
		rv = play_check(&c, &st->item[j], o, "until");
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
static int
lesson_task_check(struct lesson *l, int i, struct session *s, struct out *o)
{
	struct step *st;
	const struct item *hint = NULL;
	struct evalctx c;
	char *text;
	int j, done;

	if (i < 0 || i >= l->nsteps || l->step[i].task < 0)
		return (0);
	st = &l->step[i];
	for (j = st->task; j < st->n && hint == NULL; j++) {
		if (st->item[j].kind == IT_HINT)
			hint = &st->item[j];
	}
	if ((done = play_until(l, i, s, o)) < 0)
		return (-1);
	if (!play_task_rules(&st->item[st->task], s, o))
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
	text = play_text(&c, hint, NULL, hint->text, o);
	free(c.cause);
	if (text == NULL)
		return (-1);
	out_printf(o, "Not yet: the task is not done. Hint: %s\n", text);
	free(text);
	return (1);
}

int
lesson_task_solve(struct lesson *l, int i, struct session *s, struct out *o)
{
	struct evalctx c;
	struct step *st;
	int j, failed = 0, rv;

	if (i < 0 || i >= l->nsteps || l->step[i].task < 0)
		return (0);
	st = &l->step[i];
	for (j = st->task; j < st->n; j++) {
		if (st->item[j].kind != IT_SOLUTION)
			continue;
		play_ctx(&c, l, s);
		rv = play_cmd(&c, &st->item[j], o, "   (solution)", &failed,
		    NULL);
		free(c.cause);
		if (rv < 0)
			return (-1);
	}
	return (lesson_task_check(l, i, s, o));
}

/* ------------------------------------------------- a student's answers */

/* Free what lesson_answers_load made; safe on NULL. */
static void
lesson_answers_free(struct lesson_answers *ans)
{
	int i;

	if (ans == NULL)
		return;
	for (i = 0; i < ans->n; i++)
		free(ans->a[i].name);
	free(ans->a);
	free(ans->file);
	free(ans);
}

/* Read a student's answers from path: NULL with *cause allocated on failure. */
static struct lesson_answers *
lesson_answers_load(const char *path, char **cause)
{
	struct lesson_answers *ans;
	struct answer *a;
	const char *why;
	char *buf = NULL, *w[4], *q, *e;
	size_t cap = 0;
	int lineno = 0, n, rv = 0;
	FILE *f;

	if ((f = fopen(path, "r")) == NULL) {
		e = fmt_esc_str(path);
		xasprintf(cause, "%s: %s", e, strerror(errno));
		free(e);
		return (NULL);
	}
	ans = xcalloc(1, sizeof *ans);
	ans->file = fmt_esc_str(path);	/* as every message shows it */
	while (rv == 0 && getline(&buf, &cap, f) != -1) {
		lineno++;
		buf[strcspn(buf, "\r\n")] = '\0';
		for (n = 0, q = buf; n < 4 && (w[n] = strsep(&q, " \t")) !=
		    NULL; )
			n += *w[n] != '\0';
		if (n == 0 || w[0][0] == '#')
			continue;
		if (n < 2 || n > 3) {
			xasprintf(cause, "%s:%d: a line is NAME VALUE [UNIT]",
			    ans->file, lineno);
			rv = -1;
			break;
		}
		ans->a = xrealloc(ans->a, (size_t)(ans->n + 1) * sizeof *ans->a);
		a = &ans->a[ans->n++];
		a->name = xstrdup(w[0]);
		a->line = lineno;
		a->unit = NULL;
		if (units_number(w[1], &a->value, &why) != 0) {
			e = fmt_esc_str(w[1]);
			xasprintf(cause, "%s:%d: %s: %s", ans->file, lineno, e,
			    why);
			free(e);
			rv = -1;
		} else if (n == 3 && (a->unit = lesson_unit(w[2])) == NULL) {
			e = fmt_esc_str(w[2]);
			xasprintf(cause, "%s:%d: %s is not a unit", ans->file,
			    lineno, e);
			free(e);
			rv = -1;
		}
	}
	free(buf);
	fclose(f);
	if (rv != 0) {
		lesson_answers_free(ans);
		return (NULL);
	}
	return (ans);
}

/* ------------------------------------------------------------ --check */

static void player_mark(struct session *, const struct lesson_result *,
		    struct out *);
static void player_task_start(struct session *);

/* Refuse a task that is done before the student does anything. */
static int
check_task_start(struct session *s, struct lesson *l, int i)
{
	struct out quiet;
	const struct item *task = &l->step[i].item[l->step[i].task];

	memset(&quiet, 0, sizeof quiet);
	if (play_until(l, i, s, &quiet) != 1)
		return (0);
	free(l->error);
	xasprintf(&l->error, "%s:%d: task: its until: lines already hold "
	    "when it starts, so it asks nothing of the student", task->file,
	    task->line);
	return (-1);
}

/* The lesson's equations compared with the simulation: "(8) (9)". */
static void
check_covered(struct out *o, const struct lesson *l)
{
	int i, any = 0;

	for (i = 1; i <= 42; i++) {
		if (!l->covered[i])
			continue;
		out_printf(o, "%s(%d)", any ? " " : "Compared with the "
		    "simulation: ", i);
		any = 1;
	}
	if (any)
		out_printf(o, "\n");
}

int
lesson_check_main(struct session *s, const char *name, const char *answers,
    struct out *o)
{
	const struct lesson_answers *ans = &play_perfect;
	struct lesson_answers *given = NULL;
	struct lesson_result r;
	struct lesson *l;
	char *cause;
	int i, rv, errors = 0, wrong = 0;

	if (answers != NULL) {
		if (policy_check_read(s, answers, &cause) != 0 ||
		    (given = lesson_answers_load(answers, &cause)) == NULL) {
			fprintf(stderr, "steerlab: --answers: %s\n", cause);
			free(cause);
			return (1);
		}
		ans = given;
	}
	if (lesson_player_start(s, name, NULL, 0, o, &cause) < 0) {
		fprintf(stderr, "%s\n", cause);
		free(cause);
		lesson_answers_free(given);
		return (1);
	}
	l = s->player.lesson;
	out_printf(o, "Lesson %s: %s\n", l->name, l->title);
	for (i = 0; i < l->nsteps; i++) {
		out_printf(o, "\n--- step %d of %d%s%s\n", i + 1, l->nsteps,
		    *l->step[i].heading != '\0' ? ": " : "",
		    l->step[i].heading);
		s->player.step = i;
		rv = play_step(l, i, s, o, 1, ans, &r);
		player_mark(s, &r, o);
		wrong += r.wrong;
		if (rv < 0) {
			fprintf(stderr, "%s\n", l->error);
			errors++;
			continue;
		}
		if (l->step[i].task < 0)
			continue;
		l->nchecks++;
		player_task_start(s);
		if (check_task_start(s, l, i) != 0) {
			fprintf(stderr, "%s\n", l->error);
			errors++;
			continue;
		}
		rv = lesson_player_check(s, o, 1);
		if (rv < 0) {
			fprintf(stderr, "%s\n", l->error);
			errors++;
		} else if (rv > 0) {
			out_printf(o, "  FAILED: the solution does not do the "
			    "task\n");
			l->nfailed++;
		}
	}
	check_covered(o, l);
	out_printf(o, "\n%s: %d step%s, %d check%s, %d failed, %d error%s\n",
	    l->name, l->nsteps, l->nsteps == 1 ? "" : "s", l->nchecks,
	    l->nchecks == 1 ? "" : "s", l->nfailed, errors,
	    errors == 1 ? "" : "s");
	rv = l->nfailed > 0 || errors > 0;
	if (l->nfailed > 0)
		fprintf(stderr, "%s: %d of %d checks failed\n", l->name,
		    l->nfailed, l->nchecks);
	if (wrong > 0)
		fprintf(stderr, "%s: %d question%s answered wrongly\n",
		    l->name, wrong, wrong == 1 ? "" : "s");
	lesson_player_stop(s, NULL);
	lesson_answers_free(given);
	return (rv);
}

/* ---------------------------------------------------------- the player */

/* The progress state of a step as r leaves it. */
static enum progress_state
player_state(const struct lesson_result *r)
{
	if (r->error)
		return (PROGRESS_ERROR);
	return (r->pending ? PROGRESS_RAN : PROGRESS_DONE);
}

/* Record what the current step came to in the student's progress. */
static void
player_mark(struct session *s, const struct lesson_result *r, struct out *o)
{
	const struct lesson *l = s->player.lesson;

	progress_mark(s, l->name, l->nsteps, s->player.step, player_state(r),
	    r->checks, o);
}

/* The step's task starts: keep the state for its only: and ran: lines. */
static void
player_task_start(struct session *s)
{
	struct lesson_player *p = &s->player;

	p->task_cmds = s->ncmds;
	p->task_veh = s->veh;
	p->task_law = s->law;
	p->task_u = s->u;
	p->task_df = s->df;
	p->task_f_lag = s->f_lag;
}

/* Play step i quietly and do its task the lesson's way; 0 or -1. */
static int
player_catch_up(struct session *s, int i)
{
	struct lesson_result r;
	struct lesson *l = s->player.lesson;
	struct out quiet;
	int rv;

	memset(&quiet, 0, sizeof quiet);
	s->player.step = i;
	rv = play_step(l, i, s, &quiet, 0, &play_perfect, &r);
	player_mark(s, &r, &quiet);
	if (rv < 0)
		return (-1);
	if (!r.pending)
		return (0);
	player_task_start(s);
	if (lesson_task_solve(l, i, s, &quiet) != 0)
		return (-1);
	progress_mark(s, l->name, l->nsteps, i, PROGRESS_DONE, NULL, &quiet);
	return (0);
}

/* Forget where the current step was. */
static void
player_reset(struct lesson_player *p)
{
	p->pos = 0;
	p->waiting = 0;
	p->tries = 0;
	p->failed = 0;
	p->checks[0] = '\0';
}

int
lesson_player_start(struct session *s, const char *name, const char *step,
    int resume, struct out *o, char **cause)
{
	struct lesson *l;
	char *q;
	int at = 0, n, i;

	if (s->player.busy) {
		*cause = xstrdup("a lesson cannot start or move a lesson");
		return (-1);
	}
	if ((l = lesson_load(s, name, cause)) == NULL)
		return (-1);
	n = l->nsteps;
	if (step != NULL) {
		if ((at = progress_count(step, n)) < 0) {
			q = policy_quote(step);
			xasprintf(cause, "no step %s in %s (it has %d step%s)",
			    q, l->name, n, n == 1 ? "" : "s");
			free(q);
			lesson_free(l);
			return (-1);
		}
		at--;
	} else if (resume)
		at = progress_resume(s, l->name, n);
	lesson_player_stop(s, o);
	s->player.lesson = l;
	s->player.busy = 1;
	for (i = 0; i < at && player_catch_up(s, i) == 0; i++)
		;
	s->player.busy = 0;
	s->player.step = i;
	return (i);
}

void
lesson_player_stop(struct session *s, struct out *o)
{
	if (s->player.lesson == NULL)
		return;
	if (o != NULL)
		out_printf(o, "Left lesson %s.\n", s->player.lesson->name);
	lesson_free(s->player.lesson);
	s->player.lesson = NULL;
	s->player.step = 0;
	player_reset(&s->player);
}

/*
 * Play the current step on from p->pos: up to a question, which then
 * waits, or to its end, which is recorded.  As lesson_step_play.
 */
static int
player_go(struct session *s, struct out *o, int narrate)
{
	struct lesson_player *p = &s->player;
	struct lesson *l = p->lesson;
	struct lesson_result r;
	const struct step *st = &l->step[p->step];
	int at;

	memset(&r, 0, sizeof r);
	memcpy(r.checks, p->checks, sizeof r.checks);
	r.failed = p->failed;
	p->busy = 1;
	at = play_items(l, p->step, p->pos, s, o, narrate, NULL, &r);
	p->busy = 0;
	memcpy(p->checks, r.checks, sizeof p->checks);
	p->failed = r.failed;
	if (at >= 0 && at < st->n) {
		p->pos = at;
		p->waiting = 1;
		p->tries = 0;
		r.pending = 1;		/* played so far, not done */
		player_mark(s, &r, o);
		return (r.failed);
	}
	p->waiting = 0;
	p->pos = 0;
	if (r.pending)
		player_task_start(s);
	player_mark(s, &r, o);
	return (at < 0 ? -1 : r.failed);
}

int
lesson_player_play(struct session *s, struct out *o, int narrate)
{
	player_reset(&s->player);
	free(s->player.lesson->error);
	s->player.lesson->error = NULL;
	if (s->player.step < 0 || s->player.step >= s->player.lesson->nsteps)
		return (-1);
	return (player_go(s, o, narrate));
}

int
lesson_player_waiting(const struct session *s)
{
	const struct lesson_player *p = &s->player;

	if (p->lesson == NULL || !p->waiting)
		return (0);
	return (p->lesson->step[p->step].item[p->pos].kind == IT_ASK ? 'a' :
	    'p');
}

const char *
lesson_player_text(const struct session *s)
{
	const struct lesson_player *p = &s->player;

	/* As far as it has been played, values filled in. */
	if (p->step >= 0 && p->step < p->lesson->nsteps &&
	    p->lesson->step[p->step].shown != NULL)
		return (p->lesson->step[p->step].shown);
	return (lesson_step_text(p->lesson, p->step));
}

/* Record the answer to the waiting question in the progress. */
static void
player_note_answer(struct session *s, const struct item *it, int result,
    double v, struct out *o)
{
	const struct lesson_player *p = &s->player;

	progress_answer(s, p->lesson->name, p->lesson->nsteps, p->step,
	    it->var, it->kind == IT_ASK, p->tries, result, v, o);
}

/* The question answered (or solved) with v: go on with the step. */
static int
player_answered(struct session *s, const struct item *it, double v,
    struct out *o)
{
	play_set_var(s->player.lesson, it->var, v);
	s->player.pos++;
	s->player.waiting = 0;
	return (player_go(s, o, 1) < 0 ? -1 : 0);
}

int
lesson_player_answer(struct session *s, double value, const char *unit,
    struct out *o, char **cause)
{
	struct lesson_player *p = &s->player;
	const struct unit *u = NULL;
	const struct item *it;
	struct evalctx c;
	char val[FMT_NUMLEN + 32], *list, *text;
	double v;
	int rv;

	if (!lesson_player_waiting(s)) {
		*cause = xstrdup(p->lesson == NULL ? "no lesson is playing "
		    "(lesson NAME starts one)" : "no question is waiting for "
		    "an answer in this step");
		return (-1);
	}
	it = &p->lesson->step[p->step].item[p->pos];
	if (unit != NULL && (u = lesson_unit(unit)) == NULL &&
	    (it->unit == NULL || (u = units_find(it->unit->dim, unit)) ==
	    NULL)) {
		if (it->unit == NULL)
			xasprintf(cause, "%s is not a unit", unit);
		else {
			list = units_list(it->unit->dim);
			xasprintf(cause, "%s is not a unit; %s is in %s (one "
			    "of: %s)", unit, it->var, it->unit->name, list);
			free(list);
		}
		return (-1);
	}
	if (play_answer_si(it, value, u, &v, cause) != 0)
		return (-1);
	play_typed(val, sizeof val, it, v, u);
	p->tries++;
	if (it->kind == IT_PREDICT) {
		out_printf(o, "Your prediction: %s.\n", val);
		player_note_answer(s, it, PROGRESS_GIVEN, v, o);
		return (player_answered(s, it, v, o));
	}
	play_ctx(&c, p->lesson, s);
	rv = play_grade(&c, it, v);
	if (rv < 0) {
		play_fail(p->lesson, it, o, c.cause);
		free(c.cause);
		*cause = xstrdup(p->lesson->error);
		return (-1);
	}
	free(c.cause);
	if (rv) {
		out_printf(o, "Right: %s%s.\n", val, p->tries == 1 ?
		    ", at the first try" : "");
		player_note_answer(s, it, PROGRESS_RIGHT, v, o);
		return (player_answered(s, it, v, o));
	}
	player_note_answer(s, it, PROGRESS_WRONG, v, o);
	if (p->tries >= 2 && it->hint != NULL) {
		play_ctx(&c, p->lesson, s);
		text = play_text(&c, it, "hint", it->hint, o);
		free(c.cause);
		if (text == NULL) {
			*cause = xstrdup(p->lesson->error);
			return (-1);
		}
		out_printf(o, "Not yet: %s is not the answer. Hint: %s\n", val,
		    text);
		free(text);
	} else
		out_printf(o, "Not yet: %s is not the answer.%s\n", val,
		    p->tries >= 2 ? "" : " Try again; lesson solve shows how.");
	return (1);
}

/* lesson solve at a question: show the answer and how, and go on. */
static int
player_solve_question(struct session *s, struct out *o)
{
	struct lesson_player *p = &s->player;
	const struct item *it = &p->lesson->step[p->step].item[p->pos];
	struct evalctx c;
	char val[FMT_NUMLEN + 32];
	double right, tol;
	int rv;

	if (it->kind == IT_PREDICT) {
		out_printf(o, "A prediction has no right answer: give your "
		    "best guess with answer VALUE%s%s.\n", it->unit != NULL ?
		    " " : "", it->unit != NULL ? it->unit->name : "");
		return (1);
	}
	play_ctx(&c, p->lesson, s);
	if (play_right(&c, it, &right, &tol) != 0) {
		play_fail(p->lesson, it, o, c.cause);
		free(c.cause);
		return (-1);
	}
	rv = play_worked(&c, it, o, "Solution: ");
	free(c.cause);
	if (rv != 0)
		return (-1);
	play_value(val, sizeof val, right, it->unit != NULL ? it->unit->name :
	    "", 0);
	out_printf(o, "The answer: %s.\n", val);
	player_note_answer(s, it, PROGRESS_SOLVED, right, o);
	return (player_answered(s, it, right, o));
}

int
lesson_player_check(struct session *s, struct out *o, int solve)
{
	struct lesson_player *p = &s->player;
	int rv;

	if (lesson_player_waiting(s)) {
		if (solve)
			return (player_solve_question(s, o));
		out_printf(o, "Answer the question first: answer VALUE "
		    "(lesson solve shows the answer).\n");
		return (1);
	}
	p->busy = 1;
	rv = solve ? lesson_task_solve(p->lesson, p->step, s, o) :
	    lesson_task_check(p->lesson, p->step, s, o);
	p->busy = 0;
	if (rv == 0 && lesson_step_task(p->lesson, p->step))
		progress_mark(s, p->lesson->name, p->lesson->nsteps, p->step,
		    PROGRESS_DONE, NULL, o);
	return (rv);
}

int
lesson_player_task_holds(struct session *s, struct out *o)
{
	struct lesson_player *p = &s->player;
	int rv;

	if (p->lesson == NULL || p->busy || lesson_player_waiting(s))
		return (0);
	p->busy = 1;
	rv = lesson_task_check(p->lesson, p->step, s, o);
	p->busy = 0;
	return (rv == 0);
}

void
lesson_player_keys(const struct session *s, struct out *o)
{
	const struct lesson_player *p = &s->player;
	const struct item *it;

	if (p->lesson == NULL)
		return;
	if (lesson_player_waiting(s)) {
		it = &p->lesson->step[p->step].item[p->pos];
		out_printf(o, "[answer VALUE%s%s: %s%s]\n", it->unit != NULL ?
		    " " : "", it->unit != NULL ? it->unit->name : "",
		    it->kind == IT_ASK ? "your answer" : "your prediction",
		    it->kind == IT_ASK ? ".  lesson solve: show me" : "");
	} else if (lesson_step_task(p->lesson, p->step))
		out_printf(o, "[lesson check: is it done?  lesson solve: show "
		    "me.  lesson next when done]\n");
	else
		out_printf(o, "[lesson next, back, again, stop]\n");
}
