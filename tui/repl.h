/*
 * repl.h -- the line-mode prompt: GNU readline with history and tab
 * completion when stdin is a terminal, a plain prompt otherwise.
 *
 * History lives in $XDG_STATE_HOME/steerlab/history (by default
 * ~/.local/state/steerlab/history; directory 0700, file 0600), at most
 * REPL_HISTORY_MAX lines, never through a symbolic link and checked
 * afresh before each line is added; strict restricted mode and replays
 * keep none (policy_check_state()).  Ctrl-C
 * abandons the line being typed; Ctrl-D on an empty line, or quit, leaves.
 */

#ifndef STEERLAB_REPL_H
#define STEERLAB_REPL_H

#include "out.h"
#include "session.h"

#define REPL_HISTORY_MAX	1000
#define REPL_HISTORY_BYTES	(1024 * 1024)	/* most of the file read */
#define REPL_PROMPT		"steerlab> "

/* Run the prompt on s until quit or end of input; the exit status. */
int repl_run(struct session *s, struct out *o);

/*
 * In restricted mode, keep readline from reading any init file (inputrc)
 * now or later; call before readline first starts.  Nothing otherwise.
 */
void repl_readline_restrict(const struct session *);

#endif /* STEERLAB_REPL_H */
