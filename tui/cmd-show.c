/*
 * cmd-show.c -- show [NAME ...]: print parameters and readouts, one
 * "NAME = VALUE UNIT" line each, or "NAME = none (reason)" where a
 * quantity does not exist.  With no names: every parameter, the law, the
 * preset, then every readout.
 */

#include "config.h"

#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "fmt.h"
#include "lawtext.h"
#include "param.h"
#include "pin.h"
#include "readout.h"
#include "util.h"

static enum cmd_retval cmd_show_exec(struct session *, int, char **,
			    struct out *, char **);

const struct cmd_entry cmd_show_entry = {
	.name = "show",
	.alias = NULL,
	.lower = 0,
	.upper = -1,
	.usage = "[NAME ...] | pins",
	.help = "show parameters, the law and readouts (all of them by default)",
	.exec = cmd_show_exec,
	.complete = { CMD_C_PARAM | CMD_C_READOUT | CMD_C_WORDS | CMD_C_MORE },
	.words = "law preset pins"
};

/* The value of name as show prints it, allocated; NULL if unknown. */
static char *
cmd_show_value(const struct session *s, const char *name)
{
	const struct param *p;
	const struct readout *r;

	if ((p = param_find(name)) != NULL)
		return (param_format(p, s));
	if (strcmp(name, "law") == 0)
		return (lawtext_format(&s->law, 4));
	if (strcmp(name, "preset") == 0) {
		if (s->preset[0] == '\0')
			return (fmt_none("vehicle edited"));
		return (xstrdup(s->preset));
	}
	if ((r = readout_find(name)) != NULL)
		return (readout_format(r, s));
	return (NULL);
}

/* Print one "NAME = VALUE" line. */
static void
cmd_show_one(struct out *o, const struct session *s, const char *name)
{
	char *v;

	v = cmd_show_value(s, name);
	out_printf(o, "%s = %s\n", name, v);
	free(v);
}

/* Show the named quantities, or all of them. */
static enum cmd_retval
cmd_show_exec(struct session *s, int argc, char **argv, struct out *o,
    char **cause)
{
	const struct param *p;
	const struct readout *r;
	char *v, *e;
	int i;

	if (argc == 1) {
		for (p = param_table; p->name != NULL; p++)
			cmd_show_one(o, s, p->name);
		cmd_show_one(o, s, "law");
		cmd_show_one(o, s, "preset");
		for (r = readout_table; r->name != NULL; r++)
			cmd_show_one(o, s, r->name);
		return (CMD_OK);
	}
	if (argc == 2 && strcmp(argv[1], "pins") == 0) {
		pin_list(o, s);
		return (CMD_OK);
	}

	/* Check every name before printing any. */
	for (i = 1; i < argc; i++) {
		if ((v = cmd_show_value(s, argv[i])) == NULL) {
			e = fmt_escape(argv[i], strlen(argv[i]));
			xasprintf(cause, "unknown name: %s (show alone lists "
			    "every name)", e);
			free(e);
			return (CMD_ERROR);
		}
		free(v);
	}
	for (i = 1; i < argc; i++)
		cmd_show_one(o, s, argv[i]);
	return (CMD_OK);
}
