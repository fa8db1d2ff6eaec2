/*
 * cmd-set.c -- set NAME VALUE [UNIT]: change one parameter of the vehicle,
 * the speed or the front steer step.  The value is parsed strictly and
 * checked against the parameter's range; a refused value changes nothing.
 */

#include "config.h"

#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "fmt.h"
#include "param.h"
#include "util.h"

static enum cmd_retval cmd_set_exec(struct session *, int, char **,
			    struct out *, char **);

const struct cmd_entry cmd_set_entry = {
	.name = "set",
	.alias = NULL,
	.lower = 2,
	.upper = -1,
	.usage = "NAME VALUE [UNIT]",
	.help = "set a parameter, in its own unit or another of its kind",
	.exec = cmd_set_exec,
	.complete = { CMD_C_PARAM, 0, CMD_C_UNIT }
};

/* Join words i.. with single spaces ("kg", "m^2" -> "kg m^2"). */
static char *
cmd_set_join(int argc, char **argv, int i)
{
	size_t len = 1;
	char *s;
	int j;

	for (j = i; j < argc; j++)
		len += strlen(argv[j]) + 1;
	s = xmalloc(len);
	*s = '\0';
	for (j = i; j < argc; j++) {
		if (j > i)
			strcat(s, " ");
		strcat(s, argv[j]);
	}
	return (s);
}

/* Set one parameter from its name, value and optional unit. */
static enum cmd_retval
cmd_set_exec(struct session *s, int argc, char **argv, struct out *o,
    char **cause)
{
	const struct param *p;
	char *unit = NULL, *names, *e;
	int rv;

	(void)o;
	if ((p = param_find(argv[1])) == NULL) {
		e = fmt_escape(argv[1], strlen(argv[1]));
		if (strcmp(argv[1], "law") == 0)
			xasprintf(cause, "the steer law is set with the law "
			    "command: law NAME [ARGS]");
		else if (strcmp(argv[1], "preset") == 0)
			xasprintf(cause, "a preset vehicle is loaded with the "
			    "preset command: preset NAME");
		else {
			names = param_names();
			xasprintf(cause, "unknown parameter: %s (parameters: "
			    "%s)", e, names);
			free(names);
		}
		free(e);
		return (CMD_ERROR);
	}
	if (argc > 3)
		unit = cmd_set_join(argc, argv, 3);
	rv = param_set_text(p, s, argv[2], unit, cause);
	free(unit);
	return (rv == 0 ? CMD_OK : CMD_ERROR);
}
