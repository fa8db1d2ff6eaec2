/*
 * play.c -- a lesson played on the full screen: running a step and
 * keeping what it printed and what its checks gave for the narration
 * pane, moving between steps (a step's task must be done before the
 * next), and starting and leaving a lesson.
 */

#include "config.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmdline.h"
#include "play.h"
#include "view.h"

/*
 * Drop the last line of text when it is the prompt's list of commands
 * ("[lesson next, back, again, stop]"): the screen has keys for them.
 */
static void
scr_drop_prompt_keys(char *text)
{
	size_t len = strlen(text);
	char *p;

	while (len > 0 && text[len - 1] == '\n')
		text[--len] = '\0';
	for (p = text + len; p > text && p[-1] != '\n'; p--)
		;
	if (strncmp(p, "[lesson ", 8) == 0 ||
	    strncmp(p, "[answer VALUE", 13) == 0)
		*p = '\0';
}

int
scr_answer_run(struct scr *scr, const char *line)
{
	const struct lesson_player *lp = &scr->s->player;
	const struct lesson *l = lp->lesson;
	char *output = NULL, *text;
	int rc, step = lp->step, pos = lp->pos, waiting;

	waiting = lesson_player_waiting(scr->s);
	rc = scr_run_output(scr, line, 1, &output);
	if (rc == 0 && output != NULL && waiting && lp->lesson == l &&
	    lp->step == step && (lp->pos != pos ||
	    !lesson_player_waiting(scr->s))) {
		/* The rest of the step ran: f and the narration show it. */
		scr->answered = 1;
		scr_drop_prompt_keys(output);
		xasprintf(&text, "%s%s%s\n", scr->step_output != NULL ?
		    scr->step_output : "", scr->step_output != NULL &&
		    *scr->step_output != '\0' && scr->step_output[strlen(
		    scr->step_output) - 1] != '\n' ? "\n" : "", output);
		free(scr->step_output);
		scr->step_output = text;
		if (scr->popup_text != NULL &&
		    strcmp(scr->popup_title, line) == 0) {
			text = view_narr_answer(scr->popup_text,
			    lesson_player_explain(scr->s));
			scr_drop_prompt_keys(text);
			scr_popup(scr, line, text);
			free(text);
		}
	}
	free(output);
	return (rc);
}

void
scr_hint(struct scr *scr)
{
	char *output = NULL;
	int waiting = lesson_player_waiting(scr->s);

	scr_run_output(scr, "lesson hint", 0, &output);
	/* The prompt opened again would hide the status line. */
	if (waiting && output != NULL && *output != '\0')
		scr_popup(scr, "hint", output);
	free(output);
	scr_step_ask(scr);
}

/* An answer typed at the prompt a question opened: run it as a command. */
static void
scr_answer_typed(struct scr *scr, const char *line, void *arg)
{
	char *cmd;

	(void)arg;
	if (line[strspn(line, " \t")] == '\0') {
		scr_step_ask(scr);	/* Enter alone: the prompt stays */
		return;
	}
	xasprintf(&cmd, "answer %s", line);
	if (scr_answer_run(scr, cmd) != 0 && scr->popup_text == NULL &&
	    scr->status != NULL) {
		/*
		 * A refused answer ("a pure number: give it without a
		 * unit") would be lost under the prompt opened again.
		 */
		const char *why = scr->status;

		if (strncmp(why, "answer: ", 8) == 0)
			why += 8;
		scr_popup(scr, "answer refused", why);
	}
	free(cmd);
	scr_step_ask(scr);	/* not yet, or the step's next question */
}

/* Say in the narration how many of the step's checks failed, if any. */
static void
scr_step_failed(struct scr *scr, int failed)
{
	free(scr->step_result);
	scr->step_result = NULL;
	if (failed > 0)
		xasprintf(&scr->step_result, "%d check%s FAILED", failed,
		    failed == 1 ? "" : "s");
}

void
scr_step_arrived(struct scr *scr)
{
	struct lesson_player *lp = &scr->s->player;

	free(scr->step_output);
	scr->step_output = NULL;
	if (scr->popup_text != NULL) {
		/* The step's transcript: the narration pane shows the text. */
		scr->step_output = xstrdup(scr->popup_text);
		scr_popup_close(scr);
	}
	scr_step_failed(scr, lp->failed);
	scr->task_done = 0;
	scr->answered = 0;
	scr->step_ran = 1;
	scr_set_status(scr, 0, "step %d of %d: n goes on, f shows what it "
	    "printed", lp->step + 1, lesson_nsteps(lp->lesson));
	scr_mark(scr, PANE_NARR);
}

void
scr_step_ask(struct scr *scr)
{
	int q = lesson_player_waiting(scr->s);

	if (q == 0 || cmdline_active())
		return;
	cmdline_open(scr, q == 'a' ? "answer: " : "prediction: ", NULL,
	    scr_answer_typed, NULL);
	/* Nothing typed yet, a key that cannot start a number acts. */
	cmdline_pass(SCR_NUMBER_START);
}

int
scr_step_ask_key(struct scr *scr, int c)
{
	if (c <= 0 || c > 127 || strchr(SCR_NUMBER_START, c) == NULL ||
	    cmdline_active() || lesson_player_waiting(scr->s) == 0)
		return (0);
	scr_step_ask(scr);
	if (!cmdline_active())
		return (0);
	cmdline_key(scr, c);
	return (1);
}

/* Run the current step's commands and keep what they gave. */
static void
scr_step_run(struct scr *scr)
{
	struct buf b = { NULL, 0, 0 };
	struct out o;
	const char *tags, *caption;
	char *title, *text;
	int failed;

	scr_out(scr, &o, &b);
	failed = lesson_player_play(scr->s, &o, 0);
	scr->task_done = 0;
	scr->answered = 0;
	free(scr->step_output);
	scr->step_output = b.p;		/* f shows it */
	scr_step_failed(scr, failed);
	if (failed < 0) {
		const char *e = lesson_error(scr->s->player.lesson);

		xasprintf(&scr->step_result, "error: %s", e != NULL ? e :
		    "the step failed");
		scr_set_status(scr, 1, "%s", scr->step_result);
	}
	/*
	 * What the step is about is the figure it draws: show it, once
	 * drawn.  A prediction asked before it waits with the figure
	 * still to come; its answer's pop-up shows the figure.
	 */
	if (failed >= 0 && b.p != NULL &&
	    lesson_step_figure(scr->s->player.lesson, scr->s->player.step,
	    lesson_player_waiting(scr->s) ? scr->s->player.pos : INT_MAX,
	    &tags, &caption)) {
		xasprintf(&title, "%s: %s", tags, caption);
		text = view_narr_cut_tables(b.p);
		scr_popup(scr, title, text);
		free(text);
		free(title);
	}
	scr->step_ran = 1;
	scr_mark_state(scr);
	scr_mark(scr, PANE_NARR);
	scr_step_ask(scr);
}

/* The last non-empty line of text (cut at its newline), or dflt. */
static const char *
scr_last_line(char *text, const char *dflt)
{
	char *p, *end;

	if (text == NULL)
		return (dflt);
	end = text + strlen(text);
	while (end > text && end[-1] == '\n')
		*--end = '\0';
	if (end == text)
		return (dflt);
	for (p = end; p > text && p[-1] != '\n'; p--)
		;
	return (p);
}

void
scr_step_go(struct scr *scr, int i, int check)
{
	struct lesson_player *lp = &scr->s->player;
	struct buf b = { NULL, 0, 0 };
	struct out o;
	int rc;

	if (i < 0 || i >= lesson_nsteps(lp->lesson)) {
		scr_set_status(scr, 0, i < 0 ? "this is the first step" :
		    "the lesson is over: q leaves it");
		return;
	}
	if (check && lesson_player_waiting(scr->s)) {
		scr_set_status(scr, 1, "answer the question first: a opens "
		    "its prompt (:lesson solve shows the answer)");
		return;
	}
	if (check && lesson_step_task(lp->lesson, lp->step)) {
		scr_out(scr, &o, &b);
		o.width = scr->cols - 4;
		rc = lesson_player_check(scr->s, &o, 0);
		if (rc != 0) {
			/* The last line says what to do; the ones above, why. */
			scr_set_status(scr, 1, "%s", scr_last_line(b.p,
			    "Not yet: the task is not done."));
			free(b.p);
			return;
		}
		free(b.p);
	}
	lp->step = i;
	scr_step_run(scr);
}

void
scr_lesson_start(struct scr *scr, const char *name)
{
	char *cause = NULL;
	int at;

	at = lesson_player_start(scr->s, name, NULL, 1, NULL, &cause);
	if (at < 0) {
		scr_set_status(scr, 1, "%s", cause != NULL ? cause :
		    "the lesson cannot be loaded");
		free(cause);
		return;
	}
	scr_step_run(scr);
	if (at > 0)
		scr_set_status(scr, 0, "back at step %d, where you left the "
		    "lesson (N goes back)", at + 1);
}

void
scr_lesson_stop(struct scr *scr)
{
	lesson_player_stop(scr->s, NULL);
	free(scr->step_result);
	scr->step_result = NULL;
	free(scr->step_output);
	scr->step_output = NULL;
	scr->relayout = 1;	/* the narration pane goes */
	scr_set_status(scr, 0, "left the lesson; the state it set stays");
}


/*
 * Say on the status line, as soon as it is made, a change that the task's
 * only: line does not allow, with how to put it back.
 */
static void
scr_task_broken(struct scr *scr)
{
	struct buf b = { NULL, 0, 0 };
	struct out o;
	char *nl, *msg;

	scr_out(scr, &o, &b);
	if (lesson_player_task_broken(scr->s, &o) && b.p != NULL) {
		if ((nl = strchr(b.p, '\n')) != NULL)
			*nl = '\0';
		msg = b.p + strspn(b.p, " ");
		if (strncmp(msg, "not this way: ", 14) == 0)
			msg += 14;	/* the rest fits 80 columns */
		scr_set_status(scr, 1, "%s", msg);
	}
	free(b.p);
}

void
scr_task_watch(struct scr *scr)
{
	struct lesson_player *lp = &scr->s->player;
	struct buf b = { NULL, 0, 0 };
	struct out o;
	int rc;

	if (lp->lesson == NULL || lp->busy ||
	    !lesson_step_task(lp->lesson, lp->step))
		return;
	if (lesson_player_hints_now(scr->s))
		scr_mark(scr, PANE_NARR);	/* a hint's values follow the car */
	scr_out(scr, &o, &b);
	if (scr->task_done) {
		/* Undone again (a press too far): n would refuse to go on. */
		rc = lesson_player_task_holds(scr->s, &o);
		free(b.p);
		if (rc)
			return;
		scr->task_done = 0;
		scr_set_status(scr, 1, "the task is not done any more: n goes "
		    "on when it is");
		scr_mark(scr, PANE_NARR);
		return;
	}
	rc = lesson_player_check(scr->s, &o, 0);	/* marks it done */
	free(b.p);
	if (rc != 0) {
		scr_task_broken(scr);
		return;
	}
	scr->task_done = 1;
	scr_set_status(scr, 0, "Task done%s", lp->step + 1 <
	    lesson_nsteps(lp->lesson) ? ": n goes on to the next step" :
	    ", and with it the lesson: q leaves it");
	scr_mark(scr, PANE_NARR);
}
