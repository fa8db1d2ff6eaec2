/*
 * cmd-lesson.c -- lesson: list the lessons, or play one step by step at
 * the prompt.  "lesson NAME" shows the first step; "lesson next", "back",
 * "again" move through it; a step that ends with a task waits for "lesson
 * check" (or "lesson next", which checks first) and "lesson solve" shows
 * it done.  The lesson being played is the session's lesson player,
 * which the full screen shares.
 */

#include "config.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lesson.h"
#include "tui/cmd.h"
#include "tui/lab/record.h"
#include "tui/util.h"

static enum cmd_retval cmd_lesson_exec(struct session *, int, char **,
			    struct out *, char **);

const struct cmd_entry cmd_lesson_entry = {
	.name = "lesson",
	.alias = NULL,
	.lower = 0,
	.upper = 2,
	.usage = "[NAME [STEP] | next | back | again | check | hint | solve | "
	    "stop]",
	.help = "list the lessons, or play one step by step",
	.exec = cmd_lesson_exec,
	.complete = { CMD_C_LESSON | CMD_C_WORDS },
	.words = "next back again check hint solve stop"
};

/* Print every lesson with its title, and where the current one is. */
static enum cmd_retval
cl_list(struct session *s, struct out *o, char **cause)
{
	const struct lesson_player *p = &s->player;

	if (lesson_list_main(s, o, o->width > 0 ? o->width : 80) != 0 &&
	    p->lesson == NULL) {
		*cause = xstrdup("some lessons cannot be played (see above)");
		return (CMD_ERROR);
	}
	if (p->lesson != NULL)
		out_printf(o, "playing %s, step %d of %d\n",
		    lesson_name(p->lesson), p->step + 1,
		    lesson_nsteps(p->lesson));
	return (CMD_OK);
}

/* Show and run the current step, with the keys to go on. */
static enum cmd_retval
cl_play(struct session *s, struct out *o, char **cause)
{
	const struct lesson_player *p = &s->player;
	const char *h;
	int rv, n = lesson_nsteps(p->lesson);

	h = lesson_step_heading(p->lesson, p->step);
	out_printf(o, "--- %s, step %d of %d%s%s\n", lesson_name(p->lesson),
	    p->step + 1, n, *h != '\0' ? ": " : "", h);
	rv = lesson_player_play(s, o, 1);
	lesson_player_keys(s, o);
	if (rv < 0) {
		*cause = xstrdup("the step stopped on an error (see above)");
		return (CMD_ERROR);
	}
	if (rv > 0) {
		xasprintf(cause, "%d check%s failed in this step", rv,
		    rv == 1 ? "" : "s");
		return (CMD_ERROR);
	}
	return (CMD_OK);
}

/* Check the current step's task; CMD_OK only when it is done. */
static enum cmd_retval
cl_check(struct session *s, struct out *o, int solve, char **cause)
{
	const struct lesson_player *p = &s->player;
	int rv, waiting = lesson_player_waiting(s);

	if (!waiting && !lesson_step_task(p->lesson, p->step)) {
		out_printf(o, "This step asks nothing of you: lesson next.\n");
		return (CMD_OK);
	}
	rv = lesson_player_check(s, o, solve);
	if (waiting && rv >= 0)
		lesson_player_keys(s, o);
	if (rv < 0) {
		*cause = xstrdup(lesson_error(p->lesson) != NULL ?
		    lesson_error(p->lesson) : "the check failed");
		return (CMD_ERROR);
	}
	if (rv > 0) {
		*cause = xstrdup(waiting ? "the question waits for an answer" :
		    "not done yet");
		return (CMD_ERROR);
	}
	return (CMD_OK);
}

/* A word that takes no STEP was given one. */
static enum cmd_retval
cl_extra(const char *w, char **cause)
{
	xasprintf(cause, "usage: lesson %s (only lesson NAME takes a STEP)", w);
	return (CMD_ERROR);
}

/* Start lesson name, at step if given, else where it was left. */
static enum cmd_retval
cl_start(struct session *s, const char *name, const char *step,
    struct out *o, char **cause)
{
	struct lesson_player *p = &s->player;
	char num[16], *words[3];

	if (lesson_player_start(s, name, step, !s->opts.batch, o, cause) < 0)
		return (CMD_ERROR);
	/* A transcript replays the same step whatever the progress is then. */
	snprintf(num, sizeof num, "%d", p->step + 1);
	words[0] = (char *)(uintptr_t)"lesson";
	words[1] = (char *)(uintptr_t)name;
	words[2] = num;
	record_as(s, 3, words);
	out_printf(o, "Lesson %s: %s (%d step%s)\n", lesson_name(p->lesson),
	    lesson_title(p->lesson), lesson_nsteps(p->lesson),
	    lesson_nsteps(p->lesson) == 1 ? "" : "s");
	if (p->step > 0)
		out_printf(o, "Starting at step %d, the steps before it played "
		    "quietly (lesson back goes back).\n", p->step + 1);
	return (cl_play(s, o, cause));
}

/* lesson [NAME [STEP] | next | back | again | check | hint | solve | stop] */
static enum cmd_retval
cmd_lesson_exec(struct session *s, int argc, char **argv, struct out *o,
    char **cause)
{
	struct lesson_player *p = &s->player;
	const char *w;

	if (p->busy) {
		*cause = xstrdup("a lesson cannot start or move a lesson");
		return (CMD_ERROR);
	}
	if (argc < 2)
		return (cl_list(s, o, cause));
	w = argv[1];
	if (strcmp(w, "stop") == 0 || strcmp(w, "q") == 0) {
		if (argc > 2)
			return (cl_extra(w, cause));
		if (p->lesson == NULL)
			out_printf(o, "No lesson is playing.\n");
		lesson_player_stop(s, o);
		return (CMD_OK);
	}
	if (strcmp(w, "hint") == 0 || strcmp(w, "h") == 0) {
		if (argc > 2)
			return (cl_extra(w, cause));
		if (lesson_player_hint(s, o) < 0) {
			*cause = xstrdup("the hint cannot be shown");
			return (CMD_ERROR);
		}
		return (CMD_OK);
	}
	if (strcmp(w, "next") == 0 || strcmp(w, "n") == 0 ||
	    strcmp(w, "back") == 0 || strcmp(w, "p") == 0 ||
	    strcmp(w, "again") == 0 || strcmp(w, "r") == 0 ||
	    strcmp(w, "check") == 0 || strcmp(w, "solve") == 0) {
		if (argc > 2)
			return (cl_extra(w, cause));
		if (p->lesson == NULL) {
			*cause = xstrdup("no lesson is playing: lesson NAME "
			    "starts one, lesson alone lists them");
			return (CMD_ERROR);
		}
		if (strcmp(w, "check") == 0 || strcmp(w, "solve") == 0)
			return (cl_check(s, o, w[0] == 's', cause));
		if (w[0] == 'b' || w[0] == 'p') {
			if (p->step == 0) {
				*cause = xstrdup("this is the first step");
				return (CMD_ERROR);
			}
			p->step--;
		} else if (w[0] == 'n') {
			if ((lesson_player_waiting(s) ||
			    lesson_step_task(p->lesson, p->step)) &&
			    cl_check(s, o, 0, cause) != CMD_OK)
				return (CMD_ERROR);
			if (p->step + 1 == lesson_nsteps(p->lesson)) {
				out_printf(o, "That was the last step of %s.\n",
				    lesson_name(p->lesson));
				lesson_player_stop(s, o);
				return (CMD_OK);
			}
			p->step++;
		}
		return (cl_play(s, o, cause));
	}
	return (cl_start(s, w, argc > 2 ? argv[2] : NULL, o, cause));
}
