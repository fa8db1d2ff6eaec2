/*
 * repl.c -- the interactive prompt.
 *
 * With a terminal on stdin, readline's callback interface runs under a
 * select() loop, so that a signal interrupts the wait and the loop, not
 * readline, decides what happens: Ctrl-C throws the line away and gives
 * a fresh prompt.  Readline installs no signal handlers of its own.
 * Without a terminal the prompt is printed and lines are read plainly.
 */

#include "config.h"

#include <sys/select.h>
#include <sys/stat.h>
#include <sys/types.h>

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <readline/history.h>
#include <readline/readline.h>

#include "batch.h"
#include "cmd.h"
#include "complete.h"
#include "policy.h"
#include "repl.h"
#include "signals.h"
#include "statefile.h"
#include "util.h"

static volatile sig_atomic_t	repl_sigint;
static struct session		*repl_session;	/* for completion */
static char			*repl_line;	/* the line readline handed over */
static int			 repl_done;	/* a line (or EOF) arrived */


/* Note a Ctrl-C; the loop acts on it. */
static void
repl_on_sigint(int sig)
{
	(void)sig;
	repl_sigint = 1;
}

/* Complete the word that starts at start, from what came before it. */
static char **
repl_complete(const char *text, int start, int end)
{
	(void)end;
	return (complete_readline(repl_session, text, start));
}

/* The history file's path in the private state directory, or NULL. */
static char *
repl_history_path(const struct session *s)
{
	char *path, *cause = NULL;
	int fd;

	if (policy_check_history(s, &cause) != 0 ||
	    statefile_path("history", &path, &cause) != 0) {
		free(cause);
		return (NULL);
	}
	fd = open(path, O_WRONLY | O_CREAT | O_APPEND | O_NOFOLLOW, 0600);
	if (fd == -1) {
		free(path);
		return (NULL);
	}
	(void)fchmod(fd, 0600);
	close(fd);
	return (path);
}

/* readline has a whole line (or EOF): keep it for the loop. */
static void
repl_on_line(char *line)
{
	repl_line = line;
	repl_done = 1;
	rl_callback_handler_remove();
}

/* Read one line with readline; NULL at EOF. */
static char *
repl_readline(void)
{
	fd_set fds;
	int fd = fileno(rl_instream), n;

	repl_done = 0;
	repl_line = NULL;
	rl_callback_handler_install(REPL_PROMPT, repl_on_line);
	while (!repl_done) {
		FD_ZERO(&fds);
		FD_SET(fd, &fds);
		n = select(fd + 1, &fds, NULL, NULL, NULL);
		if (n > 0) {
			rl_callback_read_char();
			continue;
		}
		if (n == -1 && errno != EINTR) {
			rl_callback_handler_remove();
			return (NULL);
		}
		signals_check(repl_session);
		if (repl_sigint) {
			/* Abandon the line and start afresh. */
			repl_sigint = 0;
			rl_free_line_state();
			rl_callback_sigcleanup();
			rl_cleanup_after_signal();
			rl_callback_handler_remove();
			fputs("\n", rl_outstream);
			fflush(rl_outstream);
			rl_callback_handler_install(REPL_PROMPT, repl_on_line);
		}
	}
	return (repl_line);
}

/* Run one typed line and print its error, if any. */
static int
repl_execute(struct session *s, const char *line, struct out *o)
{
	enum cmd_retval rv;
	char *cause = NULL;

	rv = cmd_execute(s, line, o, &cause);
	fflush(stdout);
	if (rv == CMD_ERROR) {
		fprintf(stderr, "%s\n", cause != NULL ? cause : "failed");
		fflush(stderr);
	}
	free(cause);
	return (rv == CMD_QUIT);
}

/* The prompt with readline on a terminal. */
static int
repl_tty(struct session *s, struct out *o)
{
	struct sigaction sa, old;
	char *line, *hist;
	HIST_ENTRY *prev;

	repl_session = s;
	rl_instream = stdin;
	rl_outstream = stdout;
	rl_readline_name = "steerlab";
	rl_catch_signals = 0;
	rl_attempted_completion_function = repl_complete;
	rl_basic_word_break_characters = " \t;";

	hist = repl_history_path(s);
	using_history();
	stifle_history(REPL_HISTORY_MAX);
	if (hist != NULL)
		read_history(hist);

	memset(&sa, 0, sizeof sa);
	sa.sa_handler = repl_on_sigint;
	sigemptyset(&sa.sa_mask);
	sa.sa_flags = 0;	/* no SA_RESTART: select() must return */
	sigaction(SIGINT, &sa, &old);

	printf("%s: type help for the commands; quit or Ctrl-D leaves.\n",
	    PACKAGE_STRING);
	fflush(stdout);
	while ((line = repl_readline()) != NULL) {
		if (*line != '\0' && strspn(line, " \t") != strlen(line)) {
			prev = history_length > 0 ?
			    history_get(history_base + history_length - 1) :
			    NULL;
			if (prev == NULL || strcmp(prev->line, line) != 0) {
				add_history(line);
				if (hist != NULL && append_history(1, hist) == 0)
					history_truncate_file(hist,
					    REPL_HISTORY_MAX);
			}
		}
		signals_check(s);
		if (repl_execute(s, line, o)) {
			free(line);
			break;
		}
		free(line);
	}
	if (line == NULL)
		fputs("\n", stdout);
	sigaction(SIGINT, &old, NULL);
	free(hist);
	complete_readline_done();
	return (0);
}

/* The prompt without a terminal: print it, read plain lines. */
static int
repl_plain(struct session *s, struct out *o)
{
	char *line, *msg;
	size_t len;
	int nul, quit = 0;

	while (!quit) {
		fputs(REPL_PROMPT, stdout);
		fflush(stdout);
		if (batch_read_line(stdin, &line, &len, &nul) != 0)
			break;
		signals_check(s);
		if (len > CMD_LINE_MAX || nul) {
			if (nul)
				msg = xstrdup("NUL byte in the line");
			else
				xasprintf(&msg, "line too long (%zu bytes; "
				    "the limit is %d)", len, CMD_LINE_MAX);
			batch_error(NULL, 0, msg);
			free(msg);
		} else
			quit = repl_execute(s, line, o);
		free(line);
	}
	if (!quit)
		fputs("\n", stdout);
	return (0);
}

/* Run the prompt: readline on a terminal, plain lines otherwise. */
int
repl_run(struct session *s, struct out *o)
{
	if (isatty(STDIN_FILENO))
		return (repl_tty(s, o));
	return (repl_plain(s, o));
}
