/*
 * cmd.h -- the one command interpreter.  The REPL, batch mode, the TUI's
 * ':' line and lesson playback all run commands through cmd_execute().
 */

#ifndef STEERLAB_CMD_H
#define STEERLAB_CMD_H

#include "out.h"
#include "session.h"

enum cmd_retval {
	CMD_ERROR = -1,
	CMD_OK = 0,
	CMD_QUIT = 1
};

struct cmd_entry {
	const char	*name;
	const char	*alias;
	int		 lower, upper;	/* argument count bounds; -1: no upper */
	const char	*usage;
	const char	*help;		/* one line, for help and the man page */
	enum cmd_retval	(*exec)(struct session *, int, char **, struct out *,
			    char **cause);
};

extern const struct cmd_entry *cmd_table[];

/* Look up a command by alias, exact name or unique prefix. */
const struct cmd_entry *cmd_find(const char *name, char **cause);
/*
 * Run one line (which may hold several commands separated by ';').  On
 * error *cause is an allocated message without location; the caller adds
 * FILE:LINE and prints it.  Bad input never changes the session.
 */
enum cmd_retval cmd_execute(struct session *, const char *line,
		    struct out *, char **cause);

#endif /* STEERLAB_CMD_H */
