/*
 * cmd-help.c -- help [NAME]: the command list from the command table, one
 * command's usage, or what a parameter, readout or law means.
 */

#include "config.h"

#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "fmt.h"
#include "lawtext.h"
#include "param.h"
#include "readout.h"
#include "util.h"

static enum cmd_retval	cmd_help_exec(struct session *, int, char **,
			    struct out *, char **);

const struct cmd_entry cmd_help_entry = {
	.name = "help",
	.alias = "?",
	.lower = 0,
	.upper = 1,
	.usage = "[COMMAND | NAME]",
	.help = "list the commands, or explain a command, parameter, readout "
	    "or law",
	.exec = cmd_help_exec
};

/* Print every command with its one-line help. */
static void
cmd_help_list(struct out *o)
{
	const struct cmd_entry **ce;
	const struct param *p;
	const struct readout *r;
	const struct lawtext_kind *k;

	out_printf(o, "Commands (a unique prefix is enough; "
	    "help COMMAND for more):\n");
	for (ce = cmd_table; *ce != NULL; ce++)
		out_printf(o, "  %-8s %s\n", (*ce)->name, (*ce)->help);
	out_printf(o, "Parameters:");
	for (p = param_table; p->name != NULL; p++)
		out_printf(o, " %s", p->name);
	out_printf(o, "\nReadouts:");
	for (r = readout_table; r->name != NULL; r++)
		out_printf(o, " %s", r->name);
	out_printf(o, "\nLaws:");
	for (k = lawtext_kinds; k->name != NULL; k++)
		out_printf(o, " %s", k->name);
	out_printf(o, "\n");
}

/* Print one command's usage and help. */
static void
cmd_help_command(struct out *o, const struct cmd_entry *ce)
{
	out_printf(o, "usage: %s%s%s\n%s\n", ce->name,
	    *ce->usage != '\0' ? " " : "", ce->usage, ce->help);
	if (ce->alias != NULL)
		out_printf(o, "alias: %s\n", ce->alias);
}

/* Explain a command, a parameter, a readout or a law by name. */
static enum cmd_retval
cmd_help_exec(struct session *s, int argc, char **argv, struct out *o,
    char **cause)
{
	const struct cmd_entry **ce, *found;
	const struct param *p;
	const struct readout *r;
	const struct lawtext_kind *k;
	char *range, *c = NULL;

	(void)s;
	if (argc == 1) {
		cmd_help_list(o);
		return (CMD_OK);
	}

	/* An exact command name or alias first, then other names. */
	for (ce = cmd_table; *ce != NULL; ce++) {
		if (strcmp((*ce)->name, argv[1]) == 0 ||
		    ((*ce)->alias != NULL &&
		    strcmp((*ce)->alias, argv[1]) == 0)) {
			cmd_help_command(o, *ce);
			return (CMD_OK);
		}
	}
	if ((p = param_find(argv[1])) != NULL) {
		range = param_range(p);
		out_printf(o, "%s [%s]: %s; %s\n", p->name, p->unit, p->text,
		    range);
		free(range);
		return (CMD_OK);
	}
	if ((r = readout_find(argv[1])) != NULL) {
		out_printf(o, "%s%s%s%s%s%s: %s\n", r->name,
		    *r->unit != '\0' ? " [" : "", r->unit,
		    *r->unit != '\0' ? "]" : "",
		    *r->eq != '\0' ? ", equation " : "", r->eq, r->text);
		return (CMD_OK);
	}
	if ((k = lawtext_find(argv[1])) != NULL) {
		out_printf(o, "law %s%s%s: %s\n", k->name,
		    *k->args != '\0' ? " " : "", k->args, k->text);
		return (CMD_OK);
	}
	if ((found = cmd_find(argv[1], &c)) != NULL) {
		cmd_help_command(o, found);
		return (CMD_OK);
	}
	*cause = c;
	return (CMD_ERROR);
}
