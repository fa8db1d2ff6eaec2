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
#include "lawtext.h"
#include "lesson.h"
#include "param.h"
#include "policy.h"
#include "readout.h"
#include "repl.h"
#include "signals.h"
#include "statefile.h"
#include "units.h"
#include "util.h"

static volatile sig_atomic_t	repl_sigint;
static struct session		*repl_session;	/* for completion */
static char			*repl_line;	/* the line readline handed over */
static int			 repl_done;	/* a line (or EOF) arrived */

/* The candidates of the completion in progress. */
static const char	**repl_cand;
static size_t		  repl_ncand, repl_candsize;
static char		**repl_lessons;	/* lesson names, read once */

/* Note a Ctrl-C; the loop acts on it. */
static void
repl_on_sigint(int sig)
{
	(void)sig;
	repl_sigint = 1;
}

/* Add a completion candidate. */
static void
repl_cand_add(const char *s)
{
	if (repl_ncand == repl_candsize) {
		repl_candsize = repl_candsize == 0 ? 64 : repl_candsize * 2;
		repl_cand = xrealloc(repl_cand,
		    repl_candsize * sizeof *repl_cand);
	}
	repl_cand[repl_ncand++] = s;
}

/* Hand readline the candidates that start with text, one per call. */
static char *
repl_generator(const char *text, int state)
{
	static size_t i, len;

	if (state == 0) {
		i = 0;
		len = strlen(text);
	}
	while (i < repl_ncand) {
		if (strncmp(repl_cand[i++], text, len) == 0)
			return (xstrdup(repl_cand[i - 1]));
	}
	return (NULL);
}

/* Candidates: every command name and alias. */
static void
repl_cand_commands(void)
{
	const struct cmd_entry **ce;

	for (ce = cmd_table; *ce != NULL; ce++) {
		repl_cand_add((*ce)->name);
		if ((*ce)->alias != NULL)
			repl_cand_add((*ce)->alias);
	}
}

/* Candidates: parameters, and readouts too if asked. */
static void
repl_cand_names(int readouts)
{
	const struct param *p;
	const struct readout *r;

	for (p = param_table; p->name != NULL; p++)
		repl_cand_add(p->name);
	if (!readouts)
		return;
	repl_cand_add("law");
	repl_cand_add("preset");
	for (r = readout_table; r->name != NULL; r++)
		repl_cand_add(r->name);
}

/* Fill the candidates for word number nword of a command. */
static int
repl_fill(char **words, int nword)
{
	const struct cmd_entry *ce;
	const struct lawtext_kind *k;
	const struct veh_preset *vp;
	const struct param *p;
	const struct unit *un;
	char *cause = NULL;
	int i;

	if (nword == 0) {
		repl_cand_commands();
		return (0);
	}
	if ((ce = cmd_find(words[0], &cause)) == NULL) {
		free(cause);
		return (0);
	}
	if (strcmp(ce->name, "set") == 0) {
		if (nword == 1)
			repl_cand_names(0);
		else if (nword >= 3 && (p = param_find(words[1])) != NULL) {
			for (i = 0; (un = units_at(i)) != NULL; i++)
				if (un->dim == p->dim &&
				    strchr(un->name, ' ') == NULL)
					repl_cand_add(un->name);
		}
	} else if (strcmp(ce->name, "show") == 0)
		repl_cand_names(1);
	else if (strcmp(ce->name, "expect") == 0 && nword == 1)
		repl_cand_names(1);
	else if (strcmp(ce->name, "help") == 0 && nword == 1) {
		repl_cand_commands();
		repl_cand_names(1);
		for (k = lawtext_kinds; k->name != NULL; k++)
			repl_cand_add(k->name);
	} else if (strcmp(ce->name, "law") == 0) {
		if (nword == 1)
			for (k = lawtext_kinds; k->name != NULL; k++)
				repl_cand_add(k->name);
		else {
			repl_cand_add("delay");
			repl_cand_add("lag");
			repl_cand_add("feedback");
		}
	} else if (strcmp(ce->name, "preset") == 0 && nword == 1) {
		for (vp = veh_presets; vp->name != NULL; vp++)
			repl_cand_add(vp->name);
	} else if (strcmp(ce->name, "lesson") == 0 && nword == 1) {
		if (repl_lessons == NULL)
			repl_lessons = lesson_names();
		for (i = 0; repl_lessons[i] != NULL; i++)
			repl_cand_add(repl_lessons[i]);
	} else
		return (-1);
	return (0);
}

/* Complete the word that ends at end, from what came before it. */
static char **
repl_complete(const char *text, int start, int end)
{
	char *before, *semi, *w, *save = NULL;
	char *words[4];
	int nword = 0, fill;
	char **m;

	(void)end;
	rl_attempted_completion_over = 1;
	repl_ncand = 0;

	/* The words of this command before the one being completed. */
	before = xstrndup(rl_line_buffer, (size_t)start);
	semi = strrchr(before, ';');
	for (w = strtok_r(semi != NULL ? semi + 1 : before, " \t", &save);
	    w != NULL; w = strtok_r(NULL, " \t", &save)) {
		if (nword < 4)
			words[nword] = w;
		nword++;
	}
	fill = repl_fill(words, nword);
	if (fill != 0 && !repl_session->restricted) {
		/* Other commands take file names. */
		free(before);
		rl_attempted_completion_over = 0;
		return (NULL);
	}
	m = rl_completion_matches(text, repl_generator);
	free(before);
	return (m);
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
	free(repl_cand);
	repl_cand = NULL;
	if (repl_lessons != NULL)
		lesson_names_free(repl_lessons);
	repl_lessons = NULL;
	repl_ncand = repl_candsize = 0;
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
