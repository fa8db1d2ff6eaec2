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

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "fmt.h"
#include "lesson-int.h"
#include "policy.h"
#include "progress.h"
#include "util.h"

#define LESSON_WRAP	76	/* transcript narration width */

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

/* Print text wrapped at LESSON_WRAP columns, with a prefix on each line. */
static void
play_wrap(struct out *o, const char *prefix, const char *text)
{
	const char *p = text, *q, *brk;
	size_t width = LESSON_WRAP - strlen(prefix);
	int first = 1;

	while (*p != '\0') {
		brk = NULL;
		for (q = p; *q != '\0' && *q != '\n'; q++) {
			if (*q == ' ' && (size_t)(q - p) <= width)
				brk = q;
			if ((size_t)(q - p) >= width && brk != NULL)
				break;
		}
		if (*q == '\0' || *q == '\n' || brk == NULL)
			brk = q;
		out_printf(o, "%*s%.*s\n", first ? 0 : (int)strlen(prefix),
		    first ? prefix : "", (int)(brk - p), p);
		first = 0;
		p = brk;
		if (*p == ' ' || *p == '\n')
			p++;
	}
}

/* Replace each {EXPR} of a command with its value. */
static int
play_interp(struct evalctx *c, const char *text, char **res)
{
	const char *q = text, *open, *end;
	char *out = xstrdup(""), *inner, *tmp, num[FMT_NUMLEN];
	struct node *n;
	double v;

	while ((open = strchr(q, '{')) != NULL &&
	    (end = strchr(open, '}')) != NULL) {
		inner = xstrndup(open + 1, (size_t)(end - open - 1));
		n = expr_parse(c->l, inner, 0, &c->cause);
		free(inner);
		if (n == NULL || expr_eval(c, n, &v) != 0) {
			expr_free(n);
			free(out);
			return (-1);
		}
		expr_free(n);
		snprintf(num, sizeof num, "%.17g", v);
		xasprintf(&tmp, "%s%.*s%s", out, (int)(open - q), q, num);
		free(out);
		out = tmp;
		q = end + 1;
	}
	xasprintf(&tmp, "%s%s", out, q);
	free(out);
	*res = tmp;
	return (0);
}

/* Is the first command of line the expect command? */
static int
play_is_expect(const char *line)
{
	const struct cmd_entry *e;
	char word[64], *cause = NULL;
	size_t len;

	line += strspn(line, " \t");
	len = strcspn(line, " \t;");
	if (len == 0 || len >= sizeof word)
		return (0);
	memcpy(word, line, len);
	word[len] = '\0';
	e = cmd_find(word, &cause);
	free(cause);
	return (e != NULL && strcmp(e->name, "expect") == 0);
}

/* Run one command line; *failed counts a failed expect command. */
static int
play_cmd(struct evalctx *c, const struct item *it, struct out *o,
    const char *mark, int *failed)
{
	enum cmd_retval rv;
	char *line, *cause = NULL, *msg;

	if (play_interp(c, it->text, &line) != 0) {
		play_fail(c->l, it, o, c->cause);
		return (-1);
	}
	out_printf(o, "> %s%s\n", line, mark);
	rv = cmd_execute(c->s, line, o, &cause);
	if (rv == CMD_QUIT) {
		free(line);
		free(cause);
		return (play_fail(c->l, it, o, "quit has no place in a lesson"));
	}
	if (rv == CMD_ERROR) {
		xasprintf(&msg, "%s", cause != NULL ? cause : "failed");
		if (play_is_expect(line)) {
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
	if (play_is_expect(line))
		c->l->nchecks++;
	free(line);
	free(cause);
	return (0);
}

/*
 * Evaluate a condition and report each comparison on its own line:
 * 1 true, 0 false, -1 error.
 */
static int
play_cond(struct evalctx *c, const struct node *n, struct out *o,
    const char *where)
{
	char bx[FMT_NUMLEN], by[FMT_NUMLEN], bd[FMT_NUMLEN], bt[FMT_NUMLEN];
	double x, y, tol = 0, v;
	int r0, r1;

	if (n->kind == N_AND || n->kind == N_OR) {
		if ((r0 = play_cond(c, n->arg[0], o, where)) < 0 ||
		    (r1 = play_cond(c, n->arg[1], o, where)) < 0)
			return (-1);
		return (n->kind == N_AND ? r0 && r1 : r0 || r1);
	}
	if (expr_eval(c, n, &v) != 0 || expr_eval(c, n->arg[0], &x) != 0 ||
	    expr_eval(c, n->arg[1], &y) != 0 ||
	    (n->arg[2] != NULL && expr_eval(c, n->arg[2], &tol) != 0))
		return (-1);
	if (n->rel)
		tol = fabs(y) * tol / 100;
	snprintf(bx, sizeof bx, "%.7g", x);
	snprintf(by, sizeof by, "%.7g", y);
	if (n->arg[2] != NULL) {
		snprintf(bd, sizeof bd, "%.2g", fabs(x - y));
		snprintf(bt, sizeof bt, "%.2g", tol);
		out_printf(o, "  %s%s%s %s %s %s (difference %s, allowed %s)\n",
		    v != 0 ? "ok" : "FAILED", v != 0 ? "" : " at ",
		    v != 0 ? ":" : where, bx, expr_cmp_name(n->op), by, bd, bt);
	} else
		out_printf(o, "  %s%s%s %s %s %s\n", v != 0 ? "ok" : "FAILED",
		    v != 0 ? "" : " at ", v != 0 ? ":" : where, bx,
		    expr_cmp_name(n->op), by);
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
	rv = play_cond(c, it->expr, o, where);
	free(where);
	if (rv < 0)
		return (play_fail(c->l, it, o, c->cause));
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

/* Play one item of a step; 0, or -1 on an error. */
static int
play_item(struct lesson *l, const struct step *st, int j, struct session *s,
    struct out *o, int narrate, struct lesson_result *r)
{
	const struct item *it = &st->item[j];
	struct evalctx c;
	char num[FMT_NUMLEN];
	int rv = 0, var, failed = 0;
	double v;

	memset(&c, 0, sizeof c);
	c.l = l;
	c.s = s;
	switch (it->kind) {
	case IT_TEXT:
		if (narrate) {
			if (j > 0 && st->item[j - 1].kind != IT_TEXT)
				out_printf(o, "\n");
			play_wrap(o, "", it->text);
			out_printf(o, "\n");
		}
		break;
	case IT_CMD:
		rv = play_cmd(&c, it, o, "", &failed);
		if (rv == 0 && play_is_expect(it->text))
			play_note(r, failed == 0);
		break;
	case IT_LET:
		if (expr_eval(&c, it->expr, &v) != 0) {
			rv = play_fail(l, it, o, c.cause);
			break;
		}
		var = lesson_var_find(l, it->var, strlen(it->var));
		l->var[var].value = v;
		l->var[var].set = 1;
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
		break;
	case IT_TASK:
		play_wrap(o, "Task: ", it->text);
		break;
	case IT_HINT:
		if (narrate)
			play_wrap(o, "Hint: ", it->text);
		break;
	case IT_UNTIL:
	case IT_SOLUTION:
		break;
	}
	free(c.cause);
	return (rv);
}

int
lesson_step_play(struct lesson *l, int i, struct session *s, struct out *o,
    int narrate, struct lesson_result *res)
{
	struct lesson_result mine;
	struct lesson_result *r = res != NULL ? res : &mine;
	struct step *st;
	int j;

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
	st = &l->step[i];
	for (j = 0; j < st->n; j++) {
		if (play_item(l, st, j, s, o, narrate, r) != 0) {
			r->error = 1;
			return (-1);
		}
	}
	r->pending = st->task >= 0;
	return (r->failed);
}

int
lesson_task_check(struct lesson *l, int i, struct session *s, struct out *o)
{
	struct evalctx c;
	struct step *st;
	const char *hint = NULL;
	int j, rv, done = 1;

	if (i < 0 || i >= l->nsteps || l->step[i].task < 0)
		return (0);
	st = &l->step[i];
	for (j = st->task; j < st->n; j++) {
		if (st->item[j].kind == IT_HINT && hint == NULL)
			hint = st->item[j].text;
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
	if (done)
		out_printf(o, "Task done.\n");
	else if (hint != NULL)
		out_printf(o, "Not yet: the task is not done. Hint: %s\n", hint);
	else
		out_printf(o, "Not yet: the task is not done.\n");
	return (done ? 0 : 1);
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
		rv = play_cmd(&c, &st->item[j], o, "   (solution)", &failed);
		free(c.cause);
		if (rv < 0)
			return (-1);
	}
	return (lesson_task_check(l, i, s, o));
}

/* ------------------------------------------------------------ --check */

int
lesson_check_main(struct session *s, const char *name, struct out *o)
{
	struct lesson *l;
	char *cause;
	int i, rv, errors = 0;

	if (lesson_player_start(s, name, NULL, 0, o, &cause) < 0) {
		fprintf(stderr, "%s\n", cause);
		free(cause);
		return (1);
	}
	l = s->player.lesson;
	out_printf(o, "Lesson %s: %s\n", l->name, l->title);
	for (i = 0; i < l->nsteps; i++) {
		out_printf(o, "\n--- step %d of %d%s%s\n", i + 1, l->nsteps,
		    *l->step[i].heading != '\0' ? ": " : "",
		    l->step[i].heading);
		s->player.step = i;
		if (lesson_player_play(s, o, 1) < 0) {
			fprintf(stderr, "%s\n", l->error);
			errors++;
			continue;
		}
		if (l->step[i].task < 0)
			continue;
		l->nchecks++;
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
	out_printf(o, "\n%s: %d step%s, %d check%s, %d failed, %d error%s\n",
	    l->name, l->nsteps, l->nsteps == 1 ? "" : "s", l->nchecks,
	    l->nchecks == 1 ? "" : "s", l->nfailed, errors,
	    errors == 1 ? "" : "s");
	rv = l->nfailed > 0 || errors > 0;
	if (l->nfailed > 0)
		fprintf(stderr, "%s: %d of %d checks failed\n", l->name,
		    l->nfailed, l->nchecks);
	lesson_player_stop(s, NULL);
	return (rv);
}

/* ---------------------------------------------------------- the player */

/* Record what playing step i of the player's lesson came to. */
static void
player_mark(struct session *s, int i, enum progress_state state,
    const char *checks, struct out *o)
{
	const struct lesson *l = s->player.lesson;

	progress_mark(s, l->name, l->nsteps, i, state, checks, o);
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
	rv = lesson_step_play(l, i, s, &quiet, 0, &r);
	player_mark(s, i, rv < 0 ? PROGRESS_ERROR : r.pending ?
	    PROGRESS_RAN : PROGRESS_DONE, r.checks, &quiet);
	if (rv < 0)
		return (-1);
	if (!r.pending)
		return (0);
	if (lesson_task_solve(l, i, s, &quiet) != 0)
		return (-1);
	player_mark(s, i, PROGRESS_DONE, NULL, &quiet);
	return (0);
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
}

int
lesson_player_play(struct session *s, struct out *o, int narrate)
{
	struct lesson_result r;
	struct lesson_player *p = &s->player;
	int rv;

	p->busy = 1;
	rv = lesson_step_play(p->lesson, p->step, s, o, narrate, &r);
	p->busy = 0;
	player_mark(s, p->step, rv < 0 ? PROGRESS_ERROR : r.pending ?
	    PROGRESS_RAN : PROGRESS_DONE, r.checks, o);
	return (rv);
}

int
lesson_player_check(struct session *s, struct out *o, int solve)
{
	struct lesson_player *p = &s->player;
	int rv;

	p->busy = 1;
	rv = solve ? lesson_task_solve(p->lesson, p->step, s, o) :
	    lesson_task_check(p->lesson, p->step, s, o);
	p->busy = 0;
	if (rv == 0 && lesson_step_task(p->lesson, p->step))
		player_mark(s, p->step, PROGRESS_DONE, NULL, o);
	return (rv);
}
