/*
 * cmd-quit.c -- quit: leave steerlab (the REPL, the TUI or a script).
 */

#include "config.h"

#include "cmd.h"

static enum cmd_retval cmd_quit_exec(struct session *, int, char **,
			    struct out *, char **);

const struct cmd_entry cmd_quit_entry = {
	.name = "quit",
	.alias = "exit",
	.lower = 0,
	.upper = 0,
	.usage = "",
	.help = "leave steerlab",
	.exec = cmd_quit_exec
};

/* Ask the caller to stop reading commands. */
static enum cmd_retval
cmd_quit_exec(struct session *s, int argc, char **argv, struct out *o,
    char **cause)
{
	(void)s;
	(void)argc;
	(void)argv;
	(void)o;
	(void)cause;
	return (CMD_QUIT);
}
