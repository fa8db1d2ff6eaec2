/*
 * cmd-handin.c -- handin [LESSON]: put the Markdown report and the record
 * of a lesson's progress (or of every lesson played) into the hand-in box
 * the administrator named, as a new file only the instructor can read.
 */

#include "config.h"

#include <stdlib.h>

#include "handin.h"
#include "tui/cmd.h"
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
	return (CMD_OK);
}
