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
 * program with the signal.  A second SIGHUP or SIGTERM a second or more
 * after the first ends the program at once, handled or not.  At exit,
 * a signal that came too late for the loops, or a terminal that has
 * been hung up (a hang-up often reaches the prompt as end of input, with
 * no SIGHUP), is handled for the session last passed to signals_check().
 */

#ifndef STEERLAB_SIGNALS_H
#define STEERLAB_SIGNALS_H

#include "session.h"

/* Install the line-mode handlers; SIGPIPE is ignored. */
void signals_init(void);
/*
 * If a SIGHUP or SIGTERM arrived: restore the terminal (fatal_cleanup,
 * then the terminal modes signals_init() found), save s to the resume
 * file (unless restricted), say so on stderr, and die of the signal.
 * Otherwise return.
 */
void signals_check(const struct session *);
/*
 * Handle a pending signal as signals_check() does, then flush stdout; if
 * the reader has gone (EPIPE), save s to the resume file and exit.
 * Returns 0, or -1 on another error.  Calling it after every command and
 * before leaving covers a read that a signal interrupted.
 */
int signals_flush_stdout(const struct session *);

/*
 * Ctrl-C during a long evaluation: the prompt's and the screen's SIGINT
 * handlers note it (async-signal-safe), and a long computation asks
 * whether one came since it last asked, to stop with "interrupted".
 */
void signals_note_interrupt(void);
int signals_interrupted(void);

#endif /* STEERLAB_SIGNALS_H */
