/*
 * signals.c -- hang-ups, SIGTERM and a closed stdout in the line modes.
 *
 * The handlers only record the signal; the REPL and batch loops call
 * signals_check() at safe points, which saves the session to the resume
 * file in the state directory (with malloc, stdio and the rest, safely
 * outside the handler) and then ends the program with the same signal,
 * so that the parent sees how it ended.  A second signal before the
 * first is handled kills at once: a hung save cannot hold a session
 * open after its terminal has gone.
 */

#include "config.h"

#include <errno.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "signals.h"
#include "statefile.h"
#include "util.h"

static volatile sig_atomic_t signals_got;
static const struct session *signals_session;	/* last seen by signals_check */

static void __attribute__((noreturn)) signals_finish(const struct session *,
		    int, const char *);

/* Record SIGHUP or SIGTERM; a second one ends the program. */
static void
signals_handler(int sig)
{
	if (signals_got != 0) {
		signal(sig, SIG_DFL);
		raise(sig);	/* delivered when the handler returns */
		return;
	}
	signals_got = sig;
}

/*
 * At exit, honour a signal that came too late for the loops to see: a
 * hang-up often reaches the REPL as end of input first.
 */
static void
signals_atexit(void)
{
	int sig;

	if ((sig = signals_got) != 0 && signals_session != NULL)
		signals_finish(signals_session, sig,
		    sig == SIGHUP ? "hang-up" : "terminated");
}

void
signals_init(void)
{
	static int registered;
	struct sigaction sa, old;

	if (!registered) {
		atexit(signals_atexit);
		registered = 1;
	}

	memset(&sa, 0, sizeof sa);
	sigemptyset(&sa.sa_mask);
	sa.sa_flags = 0;	/* no SA_RESTART: reads return EINTR */
	sa.sa_handler = signals_handler;

	/* Run under nohup, a hang-up stays ignored. */
	if (sigaction(SIGHUP, NULL, &old) == 0 && old.sa_handler != SIG_IGN)
		sigaction(SIGHUP, &sa, NULL);
	sigaction(SIGTERM, &sa, NULL);

	sa.sa_handler = SIG_IGN;
	sigaction(SIGPIPE, &sa, NULL);
}

int
signals_pending(void)
{
	return (signals_got);
}

/* Write a message to stderr, ignoring errors: the terminal may be gone. */
static void
signals_say(const char *what, const char *fmt, const char *arg)
{
	fprintf(stderr, "steerlab: %s: ", what);
	fprintf(stderr, fmt, arg);
	fputc('\n', stderr);
	fflush(stderr);
}

/* Save s to the resume file, say so, and die of sig. */
static void
signals_finish(const struct session *s, int sig, const char *what)
{
	struct sigaction sa;
	sigset_t set;
	char *cause, *path;

	signals_session = NULL;		/* no second save from atexit */
	if (fatal_cleanup != NULL)
		fatal_cleanup();
	if (statefile_save_resume(s, &cause) == 0) {
		if (statefile_path("resume.state", &path, &cause) == 0) {
			signals_say(what, "session saved to %s; steerlab "
			    "--resume restores it", path);
			free(path);
		} else
			free(cause);
	} else {
		signals_say(what, "session not saved: %s", cause);
		free(cause);
	}

	memset(&sa, 0, sizeof sa);
	sigemptyset(&sa.sa_mask);
	sa.sa_handler = SIG_DFL;
	sigaction(sig, &sa, NULL);
	sigemptyset(&set);
	sigaddset(&set, sig);
	sigprocmask(SIG_UNBLOCK, &set, NULL);
	raise(sig);
	_exit(128 + sig);
}

void
signals_check(const struct session *s)
{
	int sig;

	signals_session = s;
	if ((sig = signals_got) == 0)
		return;
	signals_finish(s, sig, sig == SIGHUP ? "hang-up" : "terminated");
}

int
signals_flush_stdout(const struct session *s)
{
	struct pollfd pfd;
	int gone;

	signals_check(s);
	if (fflush(stdout) != EOF && !ferror(stdout))
		return (0);
	gone = errno == EPIPE;
	if (!gone) {
		/* An earlier error may have lost errno: ask the pipe. */
		pfd.fd = STDOUT_FILENO;
		pfd.events = POLLOUT;
		pfd.revents = 0;
		gone = poll(&pfd, 1, 0) == 1 && (pfd.revents & POLLERR) != 0;
	}
	if (!gone)
		return (-1);
	signals_finish(s, SIGPIPE, "output closed");
}
