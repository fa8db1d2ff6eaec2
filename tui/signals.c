/*
 * signals.c -- hang-ups, SIGTERM and a closed stdout in the line modes.
 *
 * The handlers only record the signal; the REPL and batch loops call
 * signals_check() at safe points, which saves the session to the resume
 * file in the state directory (with malloc, stdio and the rest, safely
 * outside the handler) and then ends the program with the same signal,
 * so that the parent sees how it ended.  A second signal well after the
 * first kills at once: a hung save cannot hold a session open after its
 * terminal has gone.
 */

#include "config.h"

#include <errno.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include "out.h"
#include "signals.h"
#include "statefile.h"
#include "util.h"

static volatile sig_atomic_t signals_got;
static volatile sig_atomic_t signals_int;	/* a Ctrl-C not yet acted on */
static struct timespec signals_when;		/* of the first signal */
static const struct session *signals_session;	/* last seen by signals_check */
static struct termios signals_tty;		/* the terminal as we found it */
static int signals_have_tty;

static void __attribute__((noreturn)) signals_finish(const struct session *,
		    int, const char *);

/*
 * Record SIGHUP or SIGTERM.  A second one a second or more after the
 * first ends the program at once; closer together they are one event
 * (a hang-up often comes both from the kernel and from the terminal's
 * owner, sshd or tmux).  clock_gettime() is async-signal-safe.
 */
static void
signals_handler(int sig)
{
	struct timespec now;

	clock_gettime(CLOCK_MONOTONIC, &now);
	if (signals_got != 0) {
		if (now.tv_sec - signals_when.tv_sec < 2)
			return;
		signal(sig, SIG_DFL);
		raise(sig);	/* delivered when the handler returns */
		return;
	}
	signals_when = now;
	signals_got = sig;
}

/*
 * Has the terminal we started on been hung up?  The far side closing
 * shows at once as POLLHUP; the kernel's hang-up (EIO, SIGHUP) follows
 * a little later.
 */
static int
signals_tty_gone(void)
{
	struct pollfd pfd;
	struct termios t;

	if (!signals_have_tty)
		return (0);
	if (tcgetattr(STDIN_FILENO, &t) == -1 && errno == EIO)
		return (1);
	pfd.fd = STDIN_FILENO;
	pfd.events = POLLIN;
	pfd.revents = 0;
	return (poll(&pfd, 1, 0) == 1 && (pfd.revents & POLLHUP) != 0);
}

/*
 * At exit, honour a signal that came too late for the loops to see, and
 * a terminal that has gone: a hang-up often reaches the prompt as end
 * of input before SIGHUP arrives, or instead of it.  A terminal that
 * answers EIO has been hung up; one where the user typed Ctrl-D has not.
 */
static void
signals_atexit(void)
{
	if (signals_session == NULL)
		return;
	if (signals_got != 0)
		signals_check(signals_session);
	if (signals_tty_gone())
		signals_finish(signals_session, SIGHUP, "hang-up");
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
	/* The prompt puts the terminal in raw mode: keep the mode to restore. */
	if (isatty(STDIN_FILENO) && tcgetattr(STDIN_FILENO, &signals_tty) == 0)
		signals_have_tty = 1;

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
	if (signals_have_tty) {
		/* Fails harmlessly when the terminal has gone. */
		(void)tcsetattr(STDIN_FILENO, TCSANOW, &signals_tty);
		fputc('\n', stderr);
	}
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
	int gone, err;

	signals_check(s);
	err = fflush(stdout) == EOF ? errno : 0;
	if (err == 0 && !ferror(stdout))
		return (0);
	gone = err == EPIPE;
	if (!gone) {
		/* An earlier error may have lost errno: ask the pipe. */
		pfd.fd = STDOUT_FILENO;
		pfd.events = POLLOUT;
		pfd.revents = 0;
		gone = poll(&pfd, 1, 0) == 1 && (pfd.revents & POLLERR) != 0;
	}
	if (!gone) {
		out_stdout_failed(err);
		return (-1);
	}
	signals_finish(s, SIGPIPE, "output closed");
}

void
signals_note_interrupt(void)
{
	signals_int = 1;
}

int
signals_interrupted(void)
{
	int was = signals_int;

	signals_int = 0;
	return (was);
}
