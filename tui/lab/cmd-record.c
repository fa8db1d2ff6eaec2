/*
 * cmd-record.c -- record FILE | off: keep a transcript of the session
 * (every command, its output and its plots) that steerlab -f replays;
 * record alone says whether one is being kept.
 */

#include "config.h"

#include <stdlib.h>
#include <string.h>

#include "record.h"
#include "tui/cmd.h"
#include "tui/policy.h"
#include "tui/util.h"

static enum cmd_retval cmd_record_exec(struct session *, int, char **,
			    struct out *, char **);

const struct cmd_entry cmd_record_entry = {
	.name = "record",
	.alias = NULL,
	.lower = 0,
	.upper = 1,
	.usage = "[FILE | off]",
	.help = "keep a transcript of commands and output in FILE; record off stops",
	.exec = cmd_record_exec,
	.complete = { CMD_C_FILE | CMD_C_WORDS },
	.words = "off"
};

/* Start, stop or report the transcript. */
static enum cmd_retval
cmd_record_exec(struct session *s, int argc, char **argv, struct out *o,
    char **cause)
{
	const char *path = record_path(s);
	char *q;
	int n;

	record_skip(s);
	if (argc == 1) {
		if (path == NULL)
			out_printf(o, "No transcript is being kept (record "
			    "FILE starts one).\n");
		else {
			q = policy_quote(path);
			n = record_count(s);
			out_printf(o, "Recording to %s: %d command%s so far.\n",
			    q, n, n == 1 ? "" : "s");
			free(q);
		}
		return (CMD_OK);
	}
	if (strcmp(argv[1], "off") == 0) {
		if (path == NULL) {
			*cause = xstrdup("no transcript is being kept");
			return (CMD_ERROR);
		}
		q = policy_quote(path);
		n = record_count(s);
		if (record_stop(s, cause) != 0) {
			free(q);
			return (CMD_ERROR);
		}
		out_printf(o, "Transcript %s closed after %d command%s.\n", q,
		    n, n == 1 ? "" : "s");
		free(q);
		return (CMD_OK);
	}
	if (record_start(s, argv[1], cause) != 0)
		return (CMD_ERROR);
	q = policy_quote(argv[1]);
	out_printf(o, "Recording to %s; steerlab -f replays it.\n", q);
	free(q);
	return (CMD_OK);
}
