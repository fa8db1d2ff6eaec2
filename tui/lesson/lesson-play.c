/*
 * lesson-play.c -- the item walk: a step's items played in order on a
 * session with a transcript (its narration, commands, let: values,
 * figures, expectations and questions), and a task's solution: lines
 * run.  lesson-grade.c judges what the walk meets, lesson-check.c
 * answers its questions without a person (--check), and lesson-player.c
 * is the session's player, which moves through the steps.
 *
 * Playing a step says what happened (struct lesson_result); the player
 * records that in the student's progress.
 */

#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lesson-int.h"
#include "tui/cmd.h"
#include "tui/fmt.h"
#include "tui/util.h"

/*
 * Show a let: value to a lesson's author: in SI as computed, and in the
 * unit a student is shown it in ("let K2 = 0.04608 rad/g (2.64 deg/g)").
 */
static void
play_let_shown(struct lesson *l, const struct item *it, double v,
    struct out *o)
{
	const struct var *var;
	const char *si;
	char num[64], shown[FMT_NUMLEN + 32];
	int i;

	snprintf(num, sizeof num, "%.7g", v);
	i = lesson_var_find(l, it->var, strlen(it->var));
	var = &l->var[i];
	si = dim_si(&var->dim);
	grade_value(shown, sizeof shown, v, var->unit, 0);
	if (*var->unit != '\0' && strcmp(var->unit, si) != 0)
		out_printf(o, "let %s = %s%s%s (%s)\n", it->var, num,
		    *si != '\0' ? " " : "", si, shown);
	else
		out_printf(o, "let %s = %s%s%s\n", it->var, num,
		    *si != '\0' ? " " : "", si);
}

/* Record a run-time error at an item and show it in the transcript. */
int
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
char *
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
	const char *root;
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
	root = c->s->lesson_root;
	dirty = c->s->dirty;
	c->s->lesson_cmd = c->l->by_name;
	c->s->lesson_root = c->l->root;
	rv = cmd_execute(c->s, line, o, &cause);
	c->s->lesson_cmd = pack;
	c->s->lesson_root = root;
	c->s->dirty = dirty;
	if (rv == CMD_QUIT) {
		free(line);
		free(cause);
		return (play_fail(c->l, it, o, "quit has no place in a lesson"));
	}
	if (rv == CMD_ERROR) {
		xasprintf(&msg, "%s", cause != NULL ? cause : "failed");
		if (cmd_line_is(line, "expect") && !grade_verbose(c->s)) {
			out_printf(o, "  FAILED: %s\n", msg);
			(*failed)++;
			c->l->nfailed++;
		} else if (cmd_line_is(line, "expect")) {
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

/* Set up an evaluation context. */
void
play_ctx(struct evalctx *c, struct lesson *l, struct session *s)
{
	memset(c, 0, sizeof *c);
	c->l = l;
	c->s = s;
}

/* Give lesson variable name the value v. */
void
play_set_var(struct lesson *l, const char *name, double v)
{
	int i = lesson_var_find(l, name, strlen(name));

	l->var[i].value = v;
	l->var[i].set = 1;
}

/*
 * Is item j of st a task's hint after its first, shown only when the
 * student asks (lesson hint, h)?
 */
static int
play_later_hint(const struct step *st, int j)
{
	int i;

	if (st->item[j].kind != IT_HINT || st->task < 0 || j < st->task)
		return (0);
	for (i = st->task; i < j; i++) {
		if (st->item[i].kind == IT_HINT)
			return (1);
	}
	return (0);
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
	char *text = NULL, *more;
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
			grade_note(r, failed == 0);
		break;
	case IT_LET:
		if (expr_eval(&c, it->expr, &v) != 0) {
			rv = play_fail(l, it, o, c.cause);
			break;
		}
		play_set_var(l, it->var, v);
		if (grade_verbose(c.s))
			play_let_shown(l, it, v, o);
		break;
	case IT_EXPECT:
		l->nchecks++;
		if ((rv = grade_check(&c, it, o, "expect")) == 0)
			l->nfailed++;
		if (rv >= 0)
			grade_note(r, rv);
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
		if (play_later_hint(st, j)) {
			free(text);	/* shown when asked for */
			text = NULL;
		} else if (narrate)
			text_wrap(o, "Hint: ", text);
		break;
	case IT_PREDICT:
	case IT_ASK:
		play_ask(o, it, text);
		if (ans == NULL)
			rv = 1;
		else
			rv = check_answer(&c, it, text, o, ans, r);
		break;
	case IT_COMPARE:
		rv = grade_compare(&c, it, o);
		break;
	case IT_UNTIL:
	case IT_SOLUTION:
		break;
	}
	if (rv >= 0 && text != NULL)
		text_add(&st->shown, &st->shown_prev, it, text_piece(it, text));
	if (rv >= 0 && it->kind == IT_TASK)
		st->task_end = strlen(st->shown);	/* its hints follow */
	/* The narration after a compare: explains it. */
	if (rv >= 0 && it->kind == IT_TEXT && st->explaining) {
		xasprintf(&more, "%s%s%s", st->explain, *st->explain != '\0' ?
		    "\n\n" : "", text);
		free(st->explain);
		st->explain = more;
	} else if (rv >= 0 && it->kind == IT_COMPARE) {
		free(st->explain);
		st->explain = xstrdup("");
		st->explaining = 1;
	} else
		st->explaining = 0;
	free(text);
	free(c.cause);
	return (rv);
}

/*
 * Play step i from item from on: the index of the question it stopped
 * at (ans NULL), the number of items when the step is over, or -1.
 */
int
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
		free(st->explain);
		st->explain = NULL;
		st->explaining = 0;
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
int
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

	return (play_step(l, i, s, o, narrate, &check_perfect,
	    res != NULL ? res : &mine));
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
	return (grade_task(l, i, s, o));
}
