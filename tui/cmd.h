/*
 * cmd.h -- the one command interpreter.  The REPL, batch mode, the TUI's
 * ':' line and lesson playback all run commands through cmd_execute().
 *
 * A line is split into words (blanks separate them; '...' quotes
 * literally, "..." quotes with \" and \\ escapes, a backslash outside
 * quotes escapes the next character), '#' at the start of a word begins a
 * comment, and ';' outside quotes separates commands.  Lines hold at
 * most CMD_LINE_MAX bytes of valid UTF-8 without control characters.
 *
 * A command's exec gets argc/argv with argv[0] the name as typed, after
 * the argument count has been checked against lower/upper.  It returns
 * CMD_OK, CMD_QUIT, or CMD_ERROR with *cause an allocated message
 * without the command's name (cmd_run() adds "name: ").  A command that
 * fails must leave the session as it was.
 */

#ifndef STEERLAB_CMD_H
#define STEERLAB_CMD_H

#include "out.h"
#include "session.h"

#define CMD_LINE_MAX	8192	/* longest line accepted [bytes] */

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

/* Every command, ended by NULL. */
extern const struct cmd_entry *cmd_table[];

/* One command's words. */
struct cmd_words {
	int	  argc;
	char	**argv;		/* argc words and a NULL */
};

/* A parsed line: its commands in order. */
struct cmd_list {
	int			 n;
	struct cmd_words	*cmd;
};

/* Look up a command by alias, exact name or unique prefix. */
const struct cmd_entry *cmd_find(const char *name, char **cause);
/*
 * Split a line into commands and words.  Returns 0, or -1 with *cause
 * allocated (unbalanced quote, bad byte, line too long) and *list empty.
 */
int	cmd_parse(const char *line, struct cmd_list *list, char **cause);
void	cmd_list_free(struct cmd_list *);
/*
 * Run one command given as words: find it, check its argument count
 * ("usage: set NAME VALUE [UNIT]"), run it.  *cause is "name: message".
 */
enum cmd_retval cmd_run(struct session *, int argc, char **argv,
		    struct out *, char **cause);
/*
 * Run one line (which may hold several commands separated by ';'),
 * stopping at the first that fails or quits.  On error *cause is an
 * allocated message without location; the caller adds FILE:LINE and
 * prints it.  Bad input never changes the session.  An empty line or a
 * comment is CMD_OK.
 */
enum cmd_retval cmd_execute(struct session *, const char *line,
		    struct out *, char **cause);

#endif /* STEERLAB_CMD_H */
