/*
 * cmd-preset.c -- preset [NAME]: load one of the model's preset vehicles
 * (the law, speed and step stay as they are), or list them.
 */

#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "fmt.h"
#include "util.h"

static enum cmd_retval cmd_preset_exec(struct session *, int, char **,
			    struct out *, char **);

const struct cmd_entry cmd_preset_entry = {
	.name = "preset",
	.alias = NULL,
	.lower = 0,
	.upper = 1,
	.usage = "[NAME]",
	.help = "load a preset vehicle (table1 is the paper's), or list them",
	.exec = cmd_preset_exec,
	.complete = { CMD_C_PRESET }
};

/* Load a preset vehicle, or list the presets. */
static enum cmd_retval
cmd_preset_exec(struct session *s, int argc, char **argv, struct out *o,
    char **cause)
{
	const struct veh_preset *p;
	size_t len = 1;
	char *names, *e;

	if (argc == 1) {
		for (p = veh_presets; p->name != NULL; p++)
			out_printf(o, "%c %-12s %s\n",
			    strcmp(p->name, s->preset) == 0 ? '*' : ' ',
			    p->name, p->desc);
		return (CMD_OK);
	}
	if ((p = veh_preset_find(argv[1])) == NULL) {
		for (p = veh_presets; p->name != NULL; p++)
			len += strlen(p->name) + 2;
		names = xmalloc(len);
		*names = '\0';
		for (p = veh_presets; p->name != NULL; p++) {
			if (*names != '\0')
				strcat(names, ", ");
			strcat(names, p->name);
		}
		e = fmt_escape(argv[1], strlen(argv[1]));
		xasprintf(cause, "unknown preset: %s (presets: %s)", e, names);
		free(e);
		free(names);
		return (CMD_ERROR);
	}
	s->veh = p->p;
	snprintf(s->preset, sizeof s->preset, "%s", p->name);
	s->dirty = 1;
	session_update(s);
	return (CMD_OK);
}
