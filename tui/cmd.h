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

/*
 * What an argument completes to on Tab (complete.c): one or more of
 * these, or'ed.
 */
enum cmd_complete {
	CMD_C_COMMAND = 1 << 0,		/* a command name or alias */
	CMD_C_PARAM = 1 << 1,		/* a parameter (param_table) */
	CMD_C_READOUT = 1 << 2,		/* a readout (readout_table) */
	CMD_C_LAW = 1 << 3,		/* a steer law's name */
	CMD_C_LAW_OPTION = 1 << 4,	/* delay, lag, feedback */
	CMD_C_PRESET = 1 << 5,		/* a preset vehicle */
	CMD_C_UNIT = 1 << 6,		/* a unit of the first argument */
	CMD_C_LESSON = 1 << 7,		/* a lesson's name */
	CMD_C_FILE = 1 << 8,		/* a file name */
	CMD_C_WORDS = 1 << 9,		/* one of the entry's .words */
	CMD_C_MORE = 1 << 15		/* and so does every argument after */
};
#define CMD_COMPLETE_MAX	3	/* arguments .complete describes */

struct cmd_entry {
	const char *name;
	const char *alias;
	int lower, upper;	/* argument count bounds; -1: no upper */
	const char *usage;
	const char *help;	/* one line, for help and the man page */
	enum cmd_retval	(*exec)(struct session *, int, char **, struct out *,
			    char **cause);
	/* What argument i completes to is complete[i - 1]; 0: nothing. */
	unsigned complete[CMD_COMPLETE_MAX];
	const char *words;	/* CMD_C_WORDS: blank-separated */
};

/* Every command, ended by NULL. */
extern const struct cmd_entry *cmd_table[];

/* One command's words. */
struct cmd_words {
	int argc;
	char **argv;	/* argc words and a NULL */
};

/* A parsed line: its commands in order. */
struct cmd_list {
	int n;
	struct cmd_words *cmd;
};

/*
 * A hook around every command that cmd_run() runs: the transcript
 * (record.c) sets one while it is kept.  enter gets the frame of the
 * command and the out it was given, and returns the out it is to write
 * to (o, or the frame's tee); leave gets the words, and the error if
 * the command failed.
 */
struct cmd_frame {
	struct session *s;	/* the session it runs on */
	int depth;	/* 0: run at the top, not by another command */
	struct out *o;	/* the out the command was given */
	struct out tee;	/* an out the hook may give it instead */
	int on;		/* the hook acts on this command */
};
struct cmd_hook {
	struct out	*(*enter)(struct cmd_frame *, struct out *o);
	void		 (*leave)(struct cmd_frame *, int argc, char **argv,
			    const char *error);
};
/* Set the hook of s, or none with NULL. */
void cmd_set_hook(struct session *, const struct cmd_hook *);
/* How many commands are running on s now, one inside another. */
int cmd_depth(const struct session *);

/* Look up a command by alias, exact name or unique prefix. */
const struct cmd_entry *cmd_find(const char *name, char **cause);
/* Is the first command of line the command name, however it is written? */
int cmd_line_is(const char *line, const char *name);
/*
 * Split a line into commands and words.  Returns 0, or -1 with *cause
 * allocated (unbalanced quote, bad byte, line too long) and *list empty.
 */
int cmd_parse(const char *line, struct cmd_list *list, char **cause);
void cmd_list_free(struct cmd_list *);
/* sweep Ay (cmd-handling.c): the handling diagram as a table. */
enum cmd_retval cmd_handling_sweep(struct session *, int argc, char **argv,
	    struct out *, char **cause);
/*
 * The top of the handling diagram's levels of Ay/g, for the command and
 * the screen alike: the first axle's limit on the fiala tyre, else 1 g.
 */
double cmd_handling_top(const struct tyre *);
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
