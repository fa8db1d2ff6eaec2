/*
 * lesson-check.c -- a lesson played whole without a person (--check):
 * its questions answered by the perfect student (the lesson's own
 * answers and examples) or from a student's answers file (--answers),
 * each task done by its solution: lines, and the checks counted.
 */

#include "config.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lesson-int.h"
#include "tui/fmt.h"
#include "tui/lab/class.h"
#include "tui/policy.h"
#include "tui/util.h"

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
	int perfect;			/* the lesson's own answers */
	struct check_keying *key;	/* the questions noted, or NULL */
};

/* The questions of a lesson noted as it is played (lesson_key). */
struct check_keying {
	struct class_key *k;
	int step;			/* being played, 0-based */
};

/* The perfect student: the lesson's answers and examples. */
const struct lesson_answers check_perfect = { NULL, 0, NULL, 1, NULL };

/* Find NAME in a student's answers, or NULL. */
static const struct answer *
check_find_answer(const struct lesson_answers *ans, const char *name)
{
	int i;

	for (i = 0; i < ans->n; i++) {
		if (strcmp(ans->a[i].name, name) == 0)
			return (&ans->a[i]);
	}
	return (NULL);
}

/*
 * The right answer of it and its tolerance as the lesson gives them, in
 * the question's unit: "2.64 deg/g within 1%", "0.0123 s within 0.0002 s".
 */
static void
check_expected(char *buf, size_t len, const struct item *it, double right,
    double tol)
{
	char r[FMT_NUMLEN + 32], t[FMT_NUMLEN + 32], pct[FMT_NUMLEN];
	const char *unit = it->unit != NULL ? it->unit->name : "";

	grade_value(r, sizeof r, right, unit, 0);
	if (it->rel && right != 0)
		snprintf(t, sizeof t, "%s%%", fmt_num(pct, 100 * tol /
		    fabs(right)));
	else
		grade_value(t, sizeof t, tol, unit, 0);
	snprintf(buf, len, "%s within %s", r, t);
}

/* Note question it in the key being made, if one is (lesson_key). */
static void
check_key_note(const struct lesson_answers *ans, const struct item *it,
    int known, double right, double tol)
{
	struct class_key *k;
	struct class_keyq *q;
	int i;

	if (ans->key == NULL)
		return;
	k = ans->key->k;
	for (i = 0; i < k->n; i++) {
		if (k->q[i].step == ans->key->step &&
		    strcmp(k->q[i].name, it->var) == 0)
			return;
	}
	k->q = xrealloc(k->q, (size_t)(k->n + 1) * sizeof *k->q);
	q = &k->q[k->n++];
	memset(q, 0, sizeof *q);
	q->step = ans->key->step;
	q->name = xstrdup(it->var);
	q->ask = it->kind == IT_ASK;
	q->unit = xstrdup(it->unit != NULL ? it->unit->name : "");
	q->unit_si = it->unit != NULL ? it->unit->si : 1;
	q->known = known;
	q->right = right;
	q->tol = tol;
	q->pct = it->rel && right != 0 ? 100 * tol / fabs(right) : 0;
}

/*
 * Answer question it, asked as text, without a person: as the perfect
 * student, or from a student's answers.  0, or -1 on an error; r->wrong
 * counts a wrong answer, r->unanswered one the student did not give.
 */
int
check_answer(struct evalctx *c, const struct item *it, const char *text,
    struct out *o, const struct lesson_answers *ans, struct lesson_result *r)
{
	const struct answer *a = NULL;
	char val[FMT_NUMLEN + 32], right_s[2 * FMT_NUMLEN + 80], *why = NULL;
	double v, right, tol;
	int ok;

	if (!ans->perfect)
		a = check_find_answer(ans, it->var);
	if (it->kind == IT_PREDICT) {
		check_key_note(ans, it, 0, 0, 0);
		if (a != NULL) {
			if (grade_answer_si(it, a->value, a->unit, &v,
			    &why) != 0) {
				play_fail(c->l, it, o, why);
				free(why);
				return (-1);
			}
		} else if (ans->perfect && it->has_example)
			v = it->example;
		else {
			out_printf(o, "  (no prediction)\n");
			return (0);
		}
		play_set_var(c->l, it->var, v);
		grade_typed(val, sizeof val, it, v, a != NULL ? a->unit : NULL);
		out_printf(o, "  predicted %s\n", val);
		return (0);
	}
	if (grade_right(c, it, &right, &tol) != 0)
		return (play_fail(c->l, it, o, c->cause));
	if (grade_worked(c, it, o, "  Solution: ") != 0)
		return (-1);
	check_key_note(ans, it, 1, right, tol);
	v = right;
	ok = 1;
	if (!ans->perfect) {
		if (a == NULL)
			ok = 0;
		else if (grade_answer_si(it, a->value, a->unit, &v, &why) != 0) {
			out_printf(o, "  %s\n", why);
			free(why);
			ok = 0;
		} else
			ok = fabs(v - right) <= tol;
	}
	if (a != NULL)
		grade_typed(val, sizeof val, it, v, a->unit);
	else
		grade_value(val, sizeof val, v, it->unit != NULL ?
		    it->unit->name : "", 0);
	if (a == NULL && !ok) {
		/* Not answered is not answered wrongly: no check, no fail. */
		r->unanswered++;
		xasprintf(&why, "%s:%d: ask %s: \"%s\" was not answered in %s",
		    it->file, it->line, it->var, text, ans->file);
		out_printf(o, "  NOT ANSWERED at %s\n", why);
		fprintf(stderr, "%s\n", why);
		free(why);
		play_set_var(c->l, it->var, right);	/* the lesson goes on */
		return (0);
	}
	c->l->nchecks++;
	if (ok) {
		out_printf(o, "  answered %s: right\n", val);
		play_set_var(c->l, it->var, v);
		return (0);
	}
	c->l->nfailed++;
	r->wrong++;
	check_expected(right_s, sizeof right_s, it, right, tol);
	xasprintf(&why, "%s:%d: ask %s: \"%s\" answered %s (%s:%d), which is "
	    "not right: the answer is %s", it->file, it->line, it->var, text,
	    val, ans->file, a->line, right_s);
	out_printf(o, "  WRONG at %s\n", why);
	fprintf(stderr, "%s\n", why);
	free(why);
	play_set_var(c->l, it->var, right);	/* the lesson goes on right */
	return (0);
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

/* Refuse a task that is done before the student does anything. */
static int
check_task_start(struct session *s, struct lesson *l, int i)
{
	struct out quiet;
	const struct item *task = &l->step[i].item[l->step[i].task];

	memset(&quiet, 0, sizeof quiet);
	if (grade_until(l, i, s, &quiet) != 1)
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
	const struct lesson_answers *ans = &check_perfect;
	struct lesson_answers *given = NULL;
	struct lesson_result r;
	struct lesson *l;
	char *cause;
	int i, rv, errors = 0, wrong = 0, unanswered = 0;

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
		unanswered += r.unanswered;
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
	rv = l->nfailed > 0 || errors > 0 || unanswered > 0;
	if (l->nfailed > 0)
		fprintf(stderr, "%s: %d of %d checks failed\n", l->name,
		    l->nfailed, l->nchecks);
	if (wrong > 0)
		fprintf(stderr, "%s: %d question%s answered wrongly\n",
		    l->name, wrong, wrong == 1 ? "" : "s");
	if (unanswered > 0)
		fprintf(stderr, "%s: %d question%s not answered\n", l->name,
		    unanswered, unanswered == 1 ? "" : "s");
	lesson_player_stop(s, NULL);
	lesson_answers_free(given);
	return (rv);
}

/* ------------------------------------------------------ the class's key */

int
lesson_key(struct session *s, const char *name, struct class_key *k,
    char **cause)
{
	struct check_keying keying = { k, 0 };
	struct lesson_answers ans = { NULL, 0, NULL, 1, &keying };
	struct lesson_result r;
	struct lesson *l;
	struct out quiet;
	int i;

	memset(k, 0, sizeof *k);
	if ((l = lesson_load(s, name, cause)) == NULL)
		return (-1);
	memset(&quiet, 0, sizeof quiet);
	k->lesson = xstrdup(l->name);
	for (i = 0; i < l->nsteps; i++) {
		keying.step = i;
		if (play_step(l, i, s, &quiet, 0, &ans, &r) >= 0)
			lesson_task_solve(l, i, s, &quiet);
	}
	lesson_free(l);
	return (0);
}
