/*
 * handin-spool.c -- handing in through the spool box's helper.
 *
 * When the box named is the spool box this steerlab was built for
 * (HANDIN_SPOOL: the same directory, by device and inode), steerlab,
 * which cannot reach into it, gives the hand-in on a pipe to the
 * set-group-ID helper HANDIN_HELPER (steerlab-handin.c), run by that
 * absolute path, with the lesson's name as its only argument, no
 * environment, its standard output and error on a second pipe, and
 * every signal at its default.  It is the one program steerlab ever
 * runs.  This file alone is built with the paths, so that the suite can
 * build a steerlab of its own that runs a helper it installs.
 */

#include "config.h"

#include <sys/stat.h>
#include <sys/wait.h>

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "tui/fmt.h"
#include "handin-helper.h"
#include "tui/util.h"

#define SPOOL_OUT_MAX	4096	/* bytes of the helper's output kept */

int
handin_spool_is(const char *dir)
{
	struct stat a, b;

	return (stat(dir, &a) == 0 && stat(HANDIN_SPOOL, &b) == 0 &&
	    a.st_dev == b.st_dev && a.st_ino == b.st_ino);
}

/* Give text to fd, the helper's standard input; 0, or an errno. */
static int
spool_feed(int fd, const char *text)
{
	size_t len = strlen(text), off = 0;
	ssize_t n;

	while (off < len) {
		if ((n = write(fd, text + off, len - off)) < 0) {
			if (errno == EINTR)
				continue;
			return (errno);
		}
		off += (size_t)n;
	}
	return (0);
}

/* What the helper said on fd, at most SPOOL_OUT_MAX bytes of it. */
static char *
spool_drain(int fd)
{
	char chunk[512];
	struct buf b = { NULL, 0, 0 };
	ssize_t n;

	for (;;) {
		if ((n = read(fd, chunk, sizeof chunk)) < 0 && errno == EINTR)
			continue;
		if (n <= 0)
			break;
		if (b.len < SPOOL_OUT_MAX)
			buf_add(&b, chunk, (size_t)n);
	}
	if (b.p == NULL)
		buf_adds(&b, "");
	if (b.len > SPOOL_OUT_MAX)
		b.p[SPOOL_OUT_MAX] = '\0';
	return (b.p);
}

/* Run the helper with text on its standard input; its status and output. */
static int
spool_run(const char *what, const char *text, int *status, char **output,
    char **cause)
{
	static const struct timespec now = { 0, 0 };
	posix_spawn_file_actions_t fa;
	posix_spawnattr_t attr;
	sigset_t pipeset, old, all;
	char *argv[3], *envp[1] = { NULL };
	int in[2], out[2], e, fed;
	pid_t pid;

	if (pipe2(in, O_CLOEXEC) != 0) {
		xasprintf(cause, "a pipe to the hand-in helper: %s",
		    strerror(errno));
		return (-1);
	}
	if (pipe2(out, O_CLOEXEC) != 0) {
		xasprintf(cause, "a pipe from the hand-in helper: %s",
		    strerror(errno));
		close(in[0]);
		close(in[1]);
		return (-1);
	}
	/* A helper that ends early must not end steerlab with SIGPIPE. */
	sigemptyset(&pipeset);
	sigaddset(&pipeset, SIGPIPE);
	sigprocmask(SIG_BLOCK, &pipeset, &old);
	posix_spawn_file_actions_init(&fa);
	posix_spawn_file_actions_adddup2(&fa, in[0], 0);
	posix_spawn_file_actions_adddup2(&fa, out[1], 1);
	posix_spawn_file_actions_adddup2(&fa, out[1], 2);
	posix_spawnattr_init(&attr);
	sigfillset(&all);
	posix_spawnattr_setsigdefault(&attr, &all);
	posix_spawnattr_setsigmask(&attr, &old);
	posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF |
	    POSIX_SPAWN_SETSIGMASK);
	argv[0] = (char *)HANDIN_HELPER;
	argv[1] = (char *)what;
	argv[2] = NULL;
	e = posix_spawn(&pid, HANDIN_HELPER, &fa, &attr, argv, envp);
	posix_spawn_file_actions_destroy(&fa);
	posix_spawnattr_destroy(&attr);
	close(in[0]);
	close(out[1]);
	if (e != 0) {
		close(in[1]);
		close(out[0]);
		sigprocmask(SIG_SETMASK, &old, NULL);
		xasprintf(cause, "the hand-in box is the spool, but its helper "
		    "%s cannot be run: %s (the administrator installs it with "
		    "make install, as root)", HANDIN_HELPER, strerror(e));
		return (-1);
	}
	fed = spool_feed(in[1], text);
	close(in[1]);
	*output = spool_drain(out[0]);
	close(out[0]);
	while (waitpid(pid, status, 0) == -1) {
		if (errno != EINTR) {
			*status = -1;
			break;
		}
	}
	if (fed == EPIPE)
		sigtimedwait(&pipeset, NULL, &now);
	sigprocmask(SIG_SETMASK, &old, NULL);
	return (0);
}

int
handin_spool_write(const char *what, const char *text, char **file,
    char **cause)
{
	char *output = NULL, *nl, *q;
	int status;

	*file = NULL;
	if (strlen(text) > HELPER_MAX) {
		xasprintf(cause, "the hand-in is over %d bytes, more than the "
		    "box takes", HELPER_MAX);
		return (-1);
	}
	if (spool_run(what, text, &status, &output, cause) != 0)
		return (-1);
	if ((nl = strchr(output, '\n')) != NULL)
		*nl = '\0';
	if (status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0 &&
	    helper_word(output, HELPER_WORD_MAX * 3) &&
	    strlen(output) > 3 && strcmp(output + strlen(output) - 3,
	    ".md") == 0) {
		*file = output;
		return (0);
	}
	if (nl != NULL)
		*nl = '\n';
	output[strcspn(output, "\n")] = '\0';
	q = fmt_esc_str(strncmp(output, "steerlab-handin: ", 17) == 0 ?
	    output + 17 : output);
	if (*q != '\0')
		xasprintf(cause, "the spool box's helper refused: %s", q);
	else
		xasprintf(cause, "the spool box's helper %s failed (status "
		    "%d); nothing handed in", HANDIN_HELPER, status);
	free(q);
	free(output);
	return (-1);
}
