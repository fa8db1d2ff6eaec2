/*
 * signals.h -- hang-ups, SIGTERM and closed pipes in the line modes (the
 * REPL, -c, -f and commands on stdin).
 *
 * signals_init() installs handlers for SIGHUP and SIGTERM that only record
 * the signal (without SA_RESTART, so a blocking read returns EINTR), and
 * ignores SIGPIPE so that a closed stdout shows up as EPIPE.  The loops
 * call signals_check() between commands and whenever a read is
 * interrupted (readline: from rl_signal_event_hook, and when readline()
 * returns NULL); it saves the session to the resume file and ends the
 * program with the signal.  A second SIGHUP or SIGTERM before the first
 * is handled ends the program at once.  A signal that arrives as the
 * program leaves (a hang-up often shows up as end of input first) is
 * handled at exit, for the session last passed to signals_check().
 */

#ifndef STEERLAB_SIGNALS_H
#define STEERLAB_SIGNALS_H

#include "session.h"

/* Install the line-mode handlers; SIGPIPE is ignored. */
void	signals_init(void);
/* The signal number waiting to be handled, or 0. */
int	signals_pending(void);
/*
 * If a SIGHUP or SIGTERM arrived: restore the terminal (fatal_cleanup),
 * save s to the resume file (unless restricted), say so on stderr, and
 * die of the signal.  Otherwise return.
 */
void	signals_check(const struct session *);
/*
 * Handle a pending signal as signals_check() does, then flush stdout; if
 * the reader has gone (EPIPE), save s to the resume file and exit.
 * Returns 0, or -1 on another error.  Calling it after every command and
 * before leaving covers a read that a signal interrupted.
 */
int	signals_flush_stdout(const struct session *);

#endif /* STEERLAB_SIGNALS_H */
