/*
 * cmd-handin.c -- handin [LESSON]: put the Markdown report and the record
 * of a lesson's progress (or of every lesson played) into the hand-in box
 * the administrator named, as a new file only the instructor can read,
 * saying which of the lessons handed in changed since they were played.
 * A command of its own beside the lab's: it reads the lessons as they
 * are now, which the lab does not.
 */

#include "config.h"

#include <stdlib.h>

#include "tui/cmd.h"
#include "tui/lab/handin.h"
#include "tui/lesson/lesson.h"
#include "tui/policy.h"
#include "tui/util.h"

static enum cmd_retval cmd_handin_exec(struct session *, int, char **,
			    struct out *, char **);

const struct cmd_entry cmd_handin_entry = {
	.name = "handin",
	.alias = NULL,
	.lower = 0,
	.upper = 1,
	.usage = "[LESSON]",
	.help = "hand the report and record of LESSON (or all) in to the "
	    "instructor",
	.exec = cmd_handin_exec,
	.complete = { CMD_C_LESSON }
};

/*
 * Say which of the lessons that handing in lesson hands in changed
 * since the student played them: the record is of the version played.
 */
static void
cmd_handin_changed(struct session *s, const char *lesson, struct out *o)
{
	struct progress p;
	struct lesson *l;
	char what[PROGRESS_NAME_MAX + 1], *cause = NULL;
	int i;

	if (handin_lessons(s, lesson, &p, what, &cause) != 0) {
		free(cause);
		return;
	}
	for (i = 0; i < p.n; i++) {
		if ((l = lesson_load(s, p.lesson[i].name, &cause)) == NULL) {
			free(cause);
			continue;
		}
		if (progress_changed(&p.lesson[i], lesson_nsteps(l),
		    lesson_sha(l)))
			out_printf(o, "%s changed since you played it: the "
			    "hand-in holds the record of the version you "
			    "played\n", p.lesson[i].name);
		lesson_free(l);
	}
	progress_free(&p);
}

/* Write the hand-in and say the file it made. */
static enum cmd_retval
cmd_handin_exec(struct session *s, int argc, char **argv, struct out *o,
    char **cause)
{
	char *file, *q;

	if (handin_write(s, argc > 1 ? argv[1] : NULL, &file, cause) != 0)
		return (CMD_ERROR);
	q = policy_quote(s->opts.handin);
	out_printf(o, "handed in as %s in %s\n", file, q);
	free(q);
	free(file);
	cmd_handin_changed(s, argc > 1 ? argv[1] : NULL, o);
	return (CMD_OK);
}
