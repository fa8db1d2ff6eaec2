/*
 * cmd-report.c -- report FILE: write a Markdown lab report of the
 * current state, the step response and the lesson progress.
 */

#include "config.h"

#include <stdlib.h>

#include "report.h"
#include "tui/cmd.h"
#include "tui/policy.h"
#include "tui/util.h"

static enum cmd_retval cmd_report_exec(struct session *, int, char **,
			    struct out *, char **);

const struct cmd_entry cmd_report_entry = {
	.name = "report",
	.alias = NULL,
	.lower = 1,
	.upper = 1,
	.usage = "FILE",
	.help = "write a Markdown lab report of the state, plots and lesson progress",
	.exec = cmd_report_exec,
	.complete = { CMD_C_FILE }
};

/* Write the report to the file named by argv[1]. */
static enum cmd_retval
cmd_report_exec(struct session *s, int argc, char **argv, struct out *o,
    char **cause)
{
	char *q;

	(void)argc;
	if (report_write(s, argv[1], cause) != 0)
		return (CMD_ERROR);
	q = policy_quote(argv[1]);
	out_printf(o, "report written to %s\n", q);
	free(q);
	return (CMD_OK);
}
