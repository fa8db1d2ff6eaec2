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
#include "statefile.h"
#include "util.h"

static enum cmd_retval cmd_help_exec(struct session *, int, char **,
			    struct out *, char **);

const struct cmd_entry cmd_help_entry = {
	.name = "help",
	.alias = "?",
	.lower = 0,
	.upper = 1,
	.usage = "[COMMAND | NAME]",
	.help = "list the commands, or explain a command, parameter or readout",
	.exec = cmd_help_exec,
	.complete = { CMD_C_COMMAND | CMD_C_PARAM | CMD_C_READOUT | CMD_C_LAW |
	    CMD_C_WORDS },
	.words = "law preset"
};

/* Order commands by name. */
static int
cmd_help_cmp(const void *a, const void *b)
{
	const struct cmd_entry *const *x = a, *const *y = b;

	return (strcmp((*x)->name, (*y)->name));
}

/* Print text indented, wrapped to the output's width (80 if it has none). */
static void
cmd_help_wrap(struct out *o, const char *text, int indent)
{
	const char *p = text, *end, *brk;
	int room = (o->width > 0 ? o->width : 80) - indent;

	if (room < 20)
		room = 20;
	while (*p != '\0') {
		end = p + strlen(p);
		if (end - p > room) {
			for (brk = p + room; brk > p && *brk != ' '; brk--)
				continue;
			if (brk == p)
				brk = p + room;
			end = brk;
		}
		out_printf(o, "%*s%.*s\n", indent, "", (int)(end - p), p);
		p = end;
		while (*p == ' ')
			p++;
	}
}

/* Add name to a list of names, a space between them. */
static void
cmd_help_add(char **list, const char *name)
{
	char *t;

	xasprintf(&t, "%s%s%s", *list, **list ? " " : "", name);
	free(*list);
	*list = t;
}

/* Print a heading and the names of the readouts, laws or parameters. */
static void
cmd_help_names(struct out *o, const char *heading, const struct readout *r,
    const struct law_entry *k)
{
	const struct param *p;
	char *list = xstrdup("");

	if (r != NULL)
		for (; r->name != NULL; r++)
			cmd_help_add(&list, r->name);
	else if (k != NULL)
		for (; k->name != NULL; k++)
			cmd_help_add(&list, k->name);
	else
		for (p = param_table; p->name != NULL; p++)
			cmd_help_add(&list, p->name);
	out_printf(o, "%s\n", heading);
	cmd_help_wrap(o, list, 2);
	free(list);
}

/* Print every law with its arguments and its line of help: law_table. */
static void
cmd_help_laws(struct out *o)
{
	const struct law_entry *k;

	out_printf(o, "Laws:\n");
	for (k = law_table; k->name != NULL; k++) {
		out_printf(o, "  law %s%s%s\n", k->name,
		    *k->args != '\0' ? " " : "", k->args);
		cmd_help_wrap(o, k->text, 6);
	}
	cmd_help_wrap(o, "The phase law takes, of the roots of its phase "
	    "condition, the one in [-1, 1] of smaller |k|, and none where no "
	    "root lies there: at k = 1 the rear wheels steer as far as the "
	    "front and the car crabs without yawing, beyond it the yaw turns "
	    "the other way, and no car's rear steer turns as far as its "
	    "front. Its u_char is none, with or without delay, lag or "
	    "feedback (help u_char).", 0);
}

/* Print the fields of a save file, in the order save writes them. */
static void
cmd_help_saved(struct out *o)
{
	const char *name;
	char *list = xstrdup("");
	size_t i;
	int since;

	for (i = 0; (name = statefile_field(i, &since)) != NULL; i++)
		cmd_help_add(&list, name);
	out_printf(o, "Saved (format %d):\n", STATEFILE_VERSION);
	cmd_help_wrap(o, list, 2);
	free(list);
}

/* Print every command with its one-line help, then the names. */
static void
cmd_help_list(struct out *o)
{
	const struct cmd_entry **ce, **sorted;
	size_t n = 0, i;
	int w = 8;

	/* a column as wide as the longest name, and one space more */
	for (ce = cmd_table; *ce != NULL; ce++) {
		if ((int)strlen((*ce)->name) >= w)
			w = (int)strlen((*ce)->name) + 1;
		n++;
	}
	sorted = xcalloc(n, sizeof *sorted);
	memcpy(sorted, cmd_table, n * sizeof *sorted);
	qsort(sorted, n, sizeof *sorted, cmd_help_cmp);
	out_printf(o, "Commands (a unique prefix is enough; "
	    "help COMMAND for more):\n");
	for (i = 0; i < n; i++)
		out_printf(o, "  %-*s %s\n", w, sorted[i]->name,
		    sorted[i]->help);
	free(sorted);
	cmd_help_names(o, "Parameters:", NULL, NULL);
	cmd_help_names(o, "Readouts:", readout_table, NULL);
	cmd_help_names(o, "Laws:", NULL, law_table);
}

/*
 * Print one command's usage and help; for set the parameters, for law
 * the laws, for save and load the fields of the file, from their tables.
 */
static void
cmd_help_command(struct out *o, const struct cmd_entry *ce)
{
	out_printf(o, "usage: %s%s%s\n%s\n", ce->name,
	    *ce->usage != '\0' ? " " : "", ce->usage, ce->help);
	if (ce->alias != NULL)
		out_printf(o, "alias: %s\n", ce->alias);
	if (strcmp(ce->name, "set") == 0)
		cmd_help_names(o, "Parameters:", NULL, NULL);
	else if (strcmp(ce->name, "law") == 0)
		cmd_help_laws(o);
	else if (strcmp(ce->name, "save") == 0 || strcmp(ce->name, "load") == 0)
		cmd_help_saved(o);
}

/* Explain a command, a parameter, a readout or a law by name. */
static enum cmd_retval
cmd_help_exec(struct session *s, int argc, char **argv, struct out *o,
    char **cause)
{
	const struct cmd_entry **ce, *found;
	const struct param *p;
	const struct readout *r;
	const struct law_entry *k;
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
		out_printf(o, "%s [%s]: %s%s%s\n", p->name, p->unit, p->label,
		    *p->eq == '\0' ? "" : strchr(p->eq, ' ') != NULL ?
		    ", equations " : ", equation ", p->eq);
		xasprintf(&c, "%s; %s.", p->text, range);
		cmd_help_wrap(o, c, 2);
		free(c);
		c = NULL;
		free(range);
		return (CMD_OK);
	}
	if ((r = readout_find(argv[1])) != NULL) {
		out_printf(o, "%s%s%s%s: %s%s%s\n", r->name,
		    *r->unit != '\0' ? " [" : "", r->unit,
		    *r->unit != '\0' ? "]" : "", r->label,
		    *r->eq != '\0' ? ", equation " : "", r->eq);
		cmd_help_wrap(o, r->text, 2);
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
