/*
 * cmd-lesson.c -- lesson: list the lessons, or play one step by step at
 * the prompt.  "lesson NAME" shows the first step; "lesson next", "back",
 * "again" move through it; a step that ends with a task waits for "lesson
 * check" (or "lesson next", which checks first) and "lesson solve" shows
 * it done.  The lesson being played lives here, one per process.
 */

#include "config.h"

#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "lesson.h"
#include "progress.h"
#include "util.h"

static enum cmd_retval	cmd_lesson_exec(struct session *, int, char **,
			    struct out *, char **);

const struct cmd_entry cmd_lesson_entry = {
	"lesson", NULL, 0, 2,
	"[NAME [STEP] | next | back | again | check | solve | stop]",
	"list the lessons, or play one step by step",
	cmd_lesson_exec
};

static struct lesson	*cl_cur;	/* the lesson being played, or NULL */
static int		 cl_step;	/* its current step, 0-based */
static int		 cl_busy;	/* a step is running: no nesting */

/* Print every lesson with its title, and where the current one is. */
static enum cmd_retval
cl_list(struct out *o, char **cause)
{
	if (lesson_list_main(o) != 0 && cl_cur == NULL) {
		*cause = xstrdup("some lessons cannot be played (see above)");
		return (CMD_ERROR);
	}
	if (cl_cur != NULL)
		out_printf(o, "playing %s, step %d of %d\n",
		    lesson_name(cl_cur), cl_step + 1, lesson_nsteps(cl_cur));
	return (CMD_OK);
}

/* Show and run the current step, with the keys to go on. */
static enum cmd_retval
cl_play(struct session *s, struct out *o, char **cause)
{
	const char *h;
	int rv, n = lesson_nsteps(cl_cur);

	h = lesson_step_heading(cl_cur, cl_step);
	out_printf(o, "--- %s, step %d of %d%s%s\n", lesson_name(cl_cur),
	    cl_step + 1, n, *h != '\0' ? ": " : "", h);
	cl_busy = 1;
	rv = lesson_step_play(cl_cur, cl_step, s, o, 1);
	cl_busy = 0;
	if (lesson_step_task(cl_cur, cl_step))
		out_printf(o, "[lesson check: is it done?  lesson solve: show "
		    "me.  lesson next when done]\n");
	else
		out_printf(o, "[lesson next, back, again, stop]\n");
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
	int rv;

	if (!lesson_step_task(cl_cur, cl_step)) {
		out_printf(o, "This step asks nothing of you: lesson next.\n");
		return (CMD_OK);
	}
	cl_busy = 1;
	rv = solve ? lesson_task_solve(cl_cur, cl_step, s, o) :
	    lesson_task_check(cl_cur, cl_step, s, o);
	cl_busy = 0;
	if (rv < 0) {
		*cause = xstrdup(lesson_error(cl_cur) != NULL ?
		    lesson_error(cl_cur) : "the check failed");
		return (CMD_ERROR);
	}
	if (rv > 0) {
		*cause = xstrdup("not done yet");
		return (CMD_ERROR);
	}
	return (CMD_OK);
}

/* Leave the lesson. */
static void
cl_stop(struct out *o)
{
	if (cl_cur == NULL)
		return;
	out_printf(o, "Left lesson %s.\n", lesson_name(cl_cur));
	lesson_free(cl_cur);
	cl_cur = NULL;
}

/* A word that takes no STEP was given one. */
static enum cmd_retval
cl_extra(const char *w, char **cause)
{
	xasprintf(cause, "usage: lesson %s (only lesson NAME takes a STEP)", w);
	return (CMD_ERROR);
}

/* lesson [NAME [STEP] | next | back | again | check | solve | stop] */
static enum cmd_retval
cmd_lesson_exec(struct session *s, int argc, char **argv, struct out *o,
    char **cause)
{
	struct lesson *l;
	const char *w;
	int at;

	if (cl_busy) {
		*cause = xstrdup("a lesson cannot start or move a lesson");
		return (CMD_ERROR);
	}
	if (argc < 2)
		return (cl_list(o, cause));
	w = argv[1];
	if (strcmp(w, "stop") == 0 || strcmp(w, "q") == 0) {
		if (argc > 2)
			return (cl_extra(w, cause));
		if (cl_cur == NULL)
			out_printf(o, "No lesson is playing.\n");
		cl_stop(o);
		return (CMD_OK);
	}
	if (strcmp(w, "next") == 0 || strcmp(w, "n") == 0 ||
	    strcmp(w, "back") == 0 || strcmp(w, "p") == 0 ||
	    strcmp(w, "again") == 0 || strcmp(w, "r") == 0 ||
	    strcmp(w, "check") == 0 || strcmp(w, "solve") == 0) {
		if (argc > 2)
			return (cl_extra(w, cause));
		if (cl_cur == NULL) {
			*cause = xstrdup("no lesson is playing: lesson NAME "
			    "starts one, lesson alone lists them");
			return (CMD_ERROR);
		}
		if (strcmp(w, "check") == 0 || strcmp(w, "solve") == 0)
			return (cl_check(s, o, w[0] == 's', cause));
		if (w[0] == 'b' || w[0] == 'p') {
			if (cl_step == 0) {
				*cause = xstrdup("this is the first step");
				return (CMD_ERROR);
			}
			cl_step--;
		} else if (w[0] == 'n') {
			if (lesson_step_task(cl_cur, cl_step) &&
			    cl_check(s, o, 0, cause) != CMD_OK)
				return (CMD_ERROR);
			if (cl_step + 1 == lesson_nsteps(cl_cur)) {
				out_printf(o, "That was the last step of %s.\n",
				    lesson_name(cl_cur));
				cl_stop(o);
				return (CMD_OK);
			}
			cl_step++;
		}
		return (cl_play(s, o, cause));
	}
	if (s->restricted)
		lesson_set_restricted(1);
	if ((l = lesson_load(w, cause)) == NULL)
		return (CMD_ERROR);
	cl_busy = 1;
	at = progress_start(l, s, w, argc > 2 ? argv[2] : NULL,
	    !s->opts.batch, cause);
	cl_busy = 0;
	if (at < 0) {
		lesson_free(l);
		return (CMD_ERROR);
	}
	cl_stop(o);
	cl_cur = l;
	cl_step = at;
	out_printf(o, "Lesson %s: %s (%d steps)\n", lesson_name(l),
	    lesson_title(l), lesson_nsteps(l));
	if (cl_step > 0)
		out_printf(o, "Starting at step %d, the steps before it played "
		    "quietly (lesson back goes back).\n", cl_step + 1);
	return (cl_play(s, o, cause));
}
