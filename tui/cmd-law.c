/*
 * cmd-law.c -- law [NAME [ARGS]]: choose the rear/front steer law, or
 * show the current one.  The syntax is in lawtext.h and steerlab(1).
 */

#include "config.h"

#include <stdlib.h>

#include "cmd.h"
#include "lawtext.h"
#include "util.h"

static enum cmd_retval cmd_law_exec(struct session *, int, char **,
			    struct out *, char **);

const struct cmd_entry cmd_law_entry = {
	.name = "law",
	.alias = NULL,
	.lower = 0,
	.upper = -1,
	.usage = "[NAME [ARGS]] [delay T] [lag T] [feedback KR]",
	.help = "choose the steer law, or show it (help law lists the laws)",
	.exec = cmd_law_exec,
	.complete = { CMD_C_LAW, CMD_C_LAW_OPTION | CMD_C_MORE }
};

/* Show or replace the steer law. */
static enum cmd_retval
cmd_law_exec(struct session *s, int argc, char **argv, struct out *o,
    char **cause)
{
	struct law l;
	char *text;

	if (argc == 1) {
		text = lawtext_format(&s->law, 4);
		out_printf(o, "law = %s\n", text);
		free(text);
		return (CMD_OK);
	}
	if (lawtext_parse(argc - 1, argv + 1, &l, cause) != 0)
		return (CMD_ERROR);
	s->law = l;
	s->dirty = 1;
	session_update(s);
	return (CMD_OK);
}
