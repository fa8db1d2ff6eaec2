/*
 * lesson-player.c -- the session's lesson player, which the lesson
 * command and the full screen move through the steps: starting a lesson
 * where it was left (the steps before played quietly), a step played up
 * to the question that waits for the student's answer, the answer
 * graded, the task checked, and each outcome recorded in the student's
 * progress.
 */

#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lesson-int.h"
#include "tui/fmt.h"
#include "tui/lab/progress.h"
#include "tui/policy.h"
#include "tui/util.h"

/* The progress state of a step as r leaves it. */
static enum progress_state
player_state(const struct lesson_result *r)
{
	if (r->error)
		return (PROGRESS_ERROR);
	return (r->pending ? PROGRESS_RAN : PROGRESS_DONE);
}

/* Record what the current step came to in the student's progress. */
void
player_mark(struct session *s, const struct lesson_result *r, struct out *o)
{
	const struct lesson *l = s->player.lesson;

	progress_mark(s, l->name, l->nsteps, l->sha, s->player.step, player_state(r),
	    r->checks, o);
}

/* The step's task starts: keep the state for its only: and ran: lines. */
void
player_task_start(struct session *s)
{
	struct lesson_player *p = &s->player;

	p->task_hints = 1;	/* the first shows with the task */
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
	rv = play_step(l, i, s, &quiet, 0, &check_perfect, &r);
	player_mark(s, &r, &quiet);
	if (rv < 0)
		return (-1);
	if (!r.pending)
		return (0);
	player_task_start(s);
	if (lesson_task_solve(l, i, s, &quiet) != 0)
		return (-1);
	progress_mark(s, l->name, l->nsteps, l->sha, i, PROGRESS_DONE, NULL,
	    &quiet);
	return (0);
}

/* Forget where the current step was. */
static void
player_reset(struct lesson_player *p)
{
	p->pos = 0;
	p->waiting = 0;
	p->tries = 0;
	p->hint_shown = 0;
	p->task_hints = 0;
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
		at = progress_resume(s, l->name, n, l->sha);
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
		p->hint_shown = 0;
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

const char *
lesson_player_explain(const struct session *s)
{
	const struct lesson_player *p = &s->player;
	const char *e;

	if (p->lesson == NULL || p->step < 0 || p->step >= p->lesson->nsteps)
		return (NULL);
	e = p->lesson->step[p->step].explain;
	return (e != NULL && *e != '\0' ? e : NULL);
}

/*
 * Record the answer to the waiting question in the progress: typed (the
 * number as typed, with unit) or NULL for lesson solve.
 */
static void
player_note_answer(struct session *s, const struct item *it, int result,
    double v, const char *typed, const char *unit, struct out *o)
{
	const struct lesson_player *p = &s->player;
	struct progress_try t;

	struct progress_answer a;
	enum progress_result fr;
	int ft;

	t.tried = typed != NULL;
	t.fresh = p->tries <= 1;	/* the first of this play */
	t.typed = typed;
	/* As typed: in the question's unit when none was typed. */
	t.unit = unit != NULL ? unit : it->unit != NULL ? it->unit->name : NULL;
	progress_answer(s, p->lesson->name, p->lesson->nsteps, p->lesson->sha,
	    p->step, it->var, it->kind == IT_ASK, &t, result, v, o);
	if (it->kind != IT_ASK || result == PROGRESS_WRONG ||
	    progress_answer_get(s, p->lesson->name, p->lesson->nsteps,
	    p->lesson->sha, p->step, it->var, &a) != 0 || a.plays < 2)
		return;
	ft = progress_first(&a, &fr);
	out_printf(o, "Played again: your record keeps the first play (%d "
	    "%s, %s).\n", ft, ft == 1 ? "try" : "tries", fr == PROGRESS_RIGHT ?
	    "right" : fr == PROGRESS_SOLVED ? "answer shown" : "not yet right");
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
lesson_player_answer(struct session *s, double value, const char *typed,
    const char *unit, struct out *o, char **cause)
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
	if (grade_answer_si(it, value, u, &v, cause) != 0)
		return (-1);
	grade_typed(val, sizeof val, it, v, u);
	p->tries++;
	if (it->kind == IT_PREDICT) {
		out_printf(o, "Your prediction: %s.\n", val);
		player_note_answer(s, it, PROGRESS_GIVEN, v, typed, unit, o);
		return (player_answered(s, it, v, o));
	}
	play_ctx(&c, p->lesson, s);
	rv = grade_answer(&c, it, v);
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
		player_note_answer(s, it, PROGRESS_RIGHT, v, typed, unit, o);
		return (player_answered(s, it, v, o));
	}
	player_note_answer(s, it, PROGRESS_WRONG, v, typed, unit, o);
	if (it->hint != NULL) {
		p->hint_shown = 1;	/* from the first wrong answer on */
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

/* Add a hint asked for to what the step shows, and count it. */
static void
player_hint_shown(struct session *s, const struct item *it, char *text,
    struct out *o)
{
	struct lesson_player *p = &s->player;
	struct step *st = &p->lesson->step[p->step];

	text_wrap(o, "Hint: ", text);
	text_add(&st->shown, &st->shown_prev, it, text_piece(it, text));
	free(text);
	progress_hint(s, p->lesson->name, p->lesson->nsteps, p->lesson->sha,
	    p->step, o);
}

int
lesson_player_hint(struct session *s, struct out *o)
{
	struct lesson_player *p = &s->player;
	const struct item *it, *hint = NULL;
	const struct step *st;
	struct evalctx c;
	char *text, *why;
	int j, n = 0;

	if (p->lesson == NULL) {
		out_printf(o, "No lesson is playing: lesson NAME starts one.\n");
		return (1);
	}
	st = &p->lesson->step[p->step];
	if (lesson_player_waiting(s)) {
		it = &st->item[p->pos];
		if (it->kind == IT_PREDICT) {
			out_printf(o, "A prediction has no hint: your best "
			    "guess is what it asks for.\n");
			return (1);
		}
		if (it->hint == NULL || p->hint_shown) {
			out_printf(o, "No %shint: lesson solve shows how it is "
			    "worked out.\n", it->hint == NULL ? "" : "more ");
			return (1);
		}
		play_ctx(&c, p->lesson, s);
		text = play_text(&c, it, "hint", it->hint, o);
		free(c.cause);
		if (text == NULL)
			return (-1);
		p->hint_shown = 1;
		text_wrap(o, "Hint: ", text);
		free(text);
		progress_hint(s, p->lesson->name, p->lesson->nsteps,
		    p->lesson->sha, p->step, o);
		return (0);
	}
	if (!lesson_step_task(p->lesson, p->step)) {
		out_printf(o, "This step asks nothing of you: lesson next goes "
		    "on.\n");
		return (1);
	}
	for (j = st->task; j < st->n && hint == NULL; j++) {
		if (st->item[j].kind == IT_HINT && n++ == p->task_hints)
			hint = &st->item[j];
	}
	if (hint == NULL) {
		out_printf(o, "No %shint: lesson solve shows one way to do "
		    "it.\n", n > 0 ? "more " : "");
		return (1);
	}
	/* Its values are those of the student's state now. */
	play_ctx(&c, p->lesson, s);
	if (text_interp(p->lesson, &c, hint->text, 0, &text, &why) != 0) {
		free(c.cause);
		if (c.missing[0] == '\0') {
			play_fail(p->lesson, hint, o, why);
			free(why);
			return (-1);
		}
		free(why);
		out_printf(o, "The next hint needs the car to have it: %s.\n",
		    c.missing);
		return (1);
	}
	free(c.cause);
	p->task_hints++;
	player_hint_shown(s, hint, text, o);
	return (0);
}

int
lesson_player_hints_now(struct session *s)
{
	struct lesson_player *p = &s->player;
	struct step *st;
	struct evalctx c;
	char *shown, *text, *why;
	int j, n, prev = IT_TASK, rv = 0;

	if (p->lesson == NULL || p->busy || p->waiting ||
	    !lesson_step_task(p->lesson, p->step))
		return (0);
	st = &p->lesson->step[p->step];
	if (st->shown == NULL || st->task_end == 0 ||
	    st->task_end > strlen(st->shown))
		return (0);
	/* The task as shown, then its hints shown so far, filled in now. */
	shown = xstrndup(st->shown, st->task_end);
	for (j = st->task, n = 0; j < st->n && n < p->task_hints; j++) {
		if (st->item[j].kind != IT_HINT)
			continue;
		n++;
		play_ctx(&c, p->lesson, s);
		rv = text_interp(p->lesson, &c, st->item[j].text, 0, &text,
		    &why);
		free(c.cause);
		free(why);
		if (rv != 0)
			break;	/* the car has not what it needs: as it was */
		text_add(&shown, &prev, &st->item[j], text_piece(&st->item[j],
		    text));
		free(text);
	}
	if (rv != 0 || strcmp(shown, st->shown) == 0) {
		free(shown);
		return (0);
	}
	free(st->shown);
	st->shown = shown;
	st->shown_prev = prev;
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
	if (grade_right(&c, it, &right, &tol) != 0) {
		play_fail(p->lesson, it, o, c.cause);
		free(c.cause);
		return (-1);
	}
	rv = grade_worked(&c, it, o, "Solution: ");
	free(c.cause);
	if (rv != 0)
		return (-1);
	grade_value(val, sizeof val, right, it->unit != NULL ? it->unit->name :
	    "", 0);
	out_printf(o, "The answer: %s.\n", val);
	player_note_answer(s, it, PROGRESS_SOLVED, right, NULL, NULL, o);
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
		if (p->lesson->step[p->step].item[p->pos].kind == IT_ASK)
			out_printf(o, "Answer the question first: answer "
			    "VALUE (lesson solve shows the answer).\n");
		else
			out_printf(o, "Give your prediction first: answer "
			    "VALUE (any value: it is not graded).\n");
		return (1);
	}
	p->busy = 1;
	rv = solve ? lesson_task_solve(p->lesson, p->step, s, o) :
	    grade_task(p->lesson, p->step, s, o);
	p->busy = 0;
	if (rv == 0 && lesson_step_task(p->lesson, p->step))
		progress_mark(s, p->lesson->name, p->lesson->nsteps,
		    p->lesson->sha, p->step, PROGRESS_DONE, NULL, o);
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
	rv = grade_task(p->lesson, p->step, s, o);
	p->busy = 0;
	return (rv == 0);
}

int
lesson_player_task_broken(struct session *s, struct out *o)
{
	struct lesson_player *p = &s->player;
	const struct step *st;
	const struct item *task;

	if (p->lesson == NULL || p->busy || lesson_player_waiting(s) ||
	    !lesson_step_task(p->lesson, p->step))
		return (0);
	st = &p->lesson->step[p->step];
	task = &st->item[st->task];
	if (task->only == NULL)
		return (0);
	return (!grade_rules(task, s, o));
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
		    it->kind == IT_ASK ? ".  lesson hint, lesson solve: show "
		    "me" : "");
	} else if (lesson_step_task(p->lesson, p->step))
		out_printf(o, "[lesson check: is it done?  lesson hint, lesson "
		    "solve: show me.  lesson next when done]\n");
	else
		out_printf(o, "[lesson next, back, again, stop]\n");
}
