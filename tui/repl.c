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

static volatile sig_atomic_t repl_sigint;
static struct session *repl_session;	/* for completion */
static char *repl_line;			/* the line readline handed over */
static int repl_done;			/* a line (or EOF) arrived */


/* Note a Ctrl-C; the loop acts on it. */
static void
repl_on_sigint(int sig)
{
	(void)sig;
	repl_sigint = 1;
	signals_note_interrupt();
}

/* Complete the word that starts at start, from what came before it. */
static char **
repl_complete(const char *text, int start, int end)
{
	(void)end;
	return (complete_readline(repl_session, text, start));
}

/*
 * In restricted mode readline reads no init file (an inputrc's $include
 * would show any readable file) and cannot be told to read one again
 * (re-read-init-file, C-x C-r).  Call before readline starts.
 */
void
repl_readline_restrict(const struct session *s)
{
	Keymap maps[5];
	int i;

	if (!s->restricted)
		return;
	setenv("INPUTRC", "/dev/null", 1);
	rl_initialize();
	maps[0] = emacs_standard_keymap;
	maps[1] = emacs_meta_keymap;
	maps[2] = emacs_ctlx_keymap;
	maps[3] = vi_movement_keymap;
	maps[4] = vi_insertion_keymap;
	for (i = 0; i < 5; i++)
		rl_unbind_function_in_map(rl_re_read_init_file, maps[i]);
}

/*
 * Open the history file in the state directory (statefile_path() checks
 * the directories down to it): never through a symbolic link, and only a
 * regular file of the user's own.  The descriptor, or -1 when s keeps
 * no history or the file is not fit to keep it.
 */
static int
repl_history_open(const struct session *s, int flags)
{
	struct stat sb;
	char *path, *cause = NULL;
	int fd;

	if (policy_check_state(s, NULL) != 0 ||
	    statefile_path("history", &path, &cause) != 0) {
		free(cause);
		return (-1);
	}
	fd = open(path, flags | O_CREAT | O_NOFOLLOW | O_NONBLOCK | O_NOCTTY |
	    O_CLOEXEC, 0600);
	if (fd != -1 && (fstat(fd, &sb) == -1 || !S_ISREG(sb.st_mode) ||
	    sb.st_uid != geteuid() || fchmod(fd, 0600) == -1)) {
		close(fd);
		fd = -1;
	}
	free(path);
	return (fd);
}

/*
 * Read the history file into readline's history, at most the last
 * REPL_HISTORY_MAX lines (stifle_history() keeps those), and rewrite it
 * with only those when it has grown longer.
 */
static void
repl_history_load(const struct session *s)
{
	struct buf b = { NULL, 0, 0 };
	char chunk[4096], *p, *nl, *path, *cause = NULL;
	ssize_t n;
	int fd, lines = 0, i;

	if ((fd = repl_history_open(s, O_RDONLY)) == -1)
		return;
	while ((n = read(fd, chunk, sizeof chunk)) > 0 &&
	    b.len < REPL_HISTORY_BYTES)
		buf_add(&b, chunk, (size_t)n);
	close(fd);
	buf_add(&b, "", 1);
	for (p = b.p; (nl = strchr(p, '\n')) != NULL; p = nl + 1) {
		*nl = '\0';
		if (*p != '\0') {
			add_history(p);
			lines++;
		}
	}
	free(b.p);
	if (lines <= REPL_HISTORY_MAX ||
	    statefile_path("history", &path, &cause) != 0) {
		free(cause);
		return;
	}
	b.p = NULL;
	b.len = b.size = 0;
	for (i = 0; i < history_length; i++)
		buf_printf(&b, "%s\n", history_get(history_base + i)->line);
	if (statefile_write_atomic(path, b.p, b.len, &cause) != 0)
		free(cause);
	free(b.p);
	free(path);
}

/* Add a line to the history file, checking the file afresh each time. */
static void
repl_history_append(const struct session *s, const char *line)
{
	struct buf b = { NULL, 0, 0 };
	int fd;

	if ((fd = repl_history_open(s, O_WRONLY | O_APPEND)) == -1)
		return;
	buf_printf(&b, "%s\n", line);
	(void)write(fd, b.p, b.len);
	close(fd);
	free(b.p);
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
	char *line;
	HIST_ENTRY *prev;

	repl_session = s;
	rl_instream = stdin;
	rl_outstream = stdout;
	rl_readline_name = "steerlab";
	rl_catch_signals = 0;
	rl_attempted_completion_function = repl_complete;
	rl_basic_word_break_characters = " \t;";
	repl_readline_restrict(s);

	using_history();
	stifle_history(REPL_HISTORY_MAX);
	repl_history_load(s);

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
				repl_history_append(s, line);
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
		if (batch_read_line(s, stdin, &line, &len, &nul) != 0)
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
	if (ferror(stdin)) {
		fprintf(stderr, "\nsteerlab: <stdin>: read error: %s\n",
		    strerror(errno));
		return (1);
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
