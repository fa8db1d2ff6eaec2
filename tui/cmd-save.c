/*
 * cmd-save.c -- save FILE and load FILE: the whole state (the fields of
 * statefile.c: the preset, the saved parameters, the law and its
 * settings) in its text format.
 */

#include "config.h"

#include <stdlib.h>

#include "cmd.h"
#include "policy.h"
#include "statefile.h"
#include "util.h"

static enum cmd_retval cmd_save_exec(struct session *, int, char **,
			    struct out *, char **);
static enum cmd_retval cmd_load_exec(struct session *, int, char **,
			    struct out *, char **);

const struct cmd_entry cmd_save_entry = {
	.name = "save",
	.alias = NULL,
	.lower = 1,
	.upper = 1,
	.usage = "FILE",
	.help = "save the state to FILE, atomically, mode 0600 (help save lists it)",
	.exec = cmd_save_exec,
	.complete = { CMD_C_FILE }
};

const struct cmd_entry cmd_load_entry = {
	.name = "load",
	.alias = NULL,
	.lower = 1,
	.upper = 1,
	.usage = "FILE",
	.help = "load a state saved with save; a bad file changes nothing",
	.exec = cmd_load_exec,
	.complete = { CMD_C_FILE }
};

/* Write the session's state to the file named by argv[1]. */
static enum cmd_retval
cmd_save_exec(struct session *s, int argc, char **argv, struct out *o,
    char **cause)
{
	char *q;

	(void)argc;
	if (policy_check_write(s, argv[1], cause) != 0)
		return (CMD_ERROR);
	if (statefile_save(s, argv[1], cause) != 0)
		return (CMD_ERROR);
	s->dirty = 0;
	q = policy_quote(argv[1]);
	out_printf(o, "saved to %s\n", q);
	free(q);
	return (CMD_OK);
}

/* Replace the session's state by the file named by argv[1]. */
static enum cmd_retval
cmd_load_exec(struct session *s, int argc, char **argv, struct out *o,
    char **cause)
{
	char *q;

	(void)argc;
	if (policy_check_read(s, argv[1], cause) != 0)
		return (CMD_ERROR);
	if (statefile_load(s, argv[1], cause) != 0)
		return (CMD_ERROR);
	q = policy_quote(argv[1]);
	out_printf(o, "loaded %s\n", q);
	free(q);
	return (CMD_OK);
}
