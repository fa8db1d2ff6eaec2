/*
 * cmd-pin.c -- pin [LABEL] and unpin [LABEL]: keep the car as it is
 * under a label, for --vs LABEL to draw next to the car it becomes, and
 * let it go again (pin.h).
 */

#include "config.h"

#include <stdlib.h>

#include "cmd.h"
#include "lawtext.h"
#include "pin.h"
#include "util.h"

static enum cmd_retval cmd_pin_exec(struct session *, int, char **,
			    struct out *, char **);
static enum cmd_retval cmd_unpin_exec(struct session *, int, char **,
			    struct out *, char **);

const struct cmd_entry cmd_pin_entry = {
	.name = "pin",
	.alias = NULL,
	.lower = 0,
	.upper = 1,
	.usage = "[LABEL]",
	.help = "keep the car and its law under LABEL, for --vs LABEL to "
	    "compare",
	.exec = cmd_pin_exec
};

const struct cmd_entry cmd_unpin_entry = {
	.name = "unpin",
	.alias = NULL,
	.lower = 0,
	.upper = 1,
	.usage = "[LABEL]",
	.help = "remove the pin LABEL, or every pin",
	.exec = cmd_unpin_exec
};

/* Pin the car. */
static enum cmd_retval
cmd_pin_exec(struct session *s, int argc, char **argv, struct out *out,
    char **cause)
{
	const struct pin *p;
	char *l;
	int replaced;

	if ((p = pin_add(s, argc > 1 ? argv[1] : NULL, &replaced,
	    cause)) == NULL)
		return (CMD_ERROR);
	l = lawtext_format(&p->law, 4);
	out_printf(out, "pinned %s%s: %s, law %s (step r --vs %s draws it)\n",
	    p->label, replaced ? " again" : "", p->preset[0] != '\0' ?
	    p->preset : "edited car", l, p->label);
	free(l);
	return (CMD_OK);
}

/* Unpin one car or all. */
static enum cmd_retval
cmd_unpin_exec(struct session *s, int argc, char **argv, struct out *out,
    char **cause)
{
	int n = s->npins;

	if (pin_remove(s, argc > 1 ? argv[1] : NULL, cause) != 0)
		return (CMD_ERROR);
	if (argc > 1)
		out_printf(out, "unpinned %s\n", argv[1]);
	else
		out_printf(out, "unpinned %d pin%s\n", n, n == 1 ? "" : "s");
	return (CMD_OK);
}
