/*
 * repl.h -- the line-mode prompt: GNU readline with history and tab
 * completion when stdin is a terminal, a plain prompt otherwise.
 *
 * History lives in $XDG_STATE_HOME/steerlab/history (by default
 * ~/.local/state/steerlab/history; directory 0700, file 0600), at most
 * REPL_HISTORY_MAX lines, and is not kept in restricted mode.  Ctrl-C
 * abandons the line being typed; Ctrl-D on an empty line, or quit, leaves.
 */

#ifndef STEERLAB_REPL_H
#define STEERLAB_REPL_H

#include "out.h"
#include "session.h"

#define REPL_HISTORY_MAX	1000
#define REPL_PROMPT		"steerlab> "

/* Run the prompt on s until quit or end of input; the exit status. */
int	repl_run(struct session *s, struct out *o);

#endif /* STEERLAB_REPL_H */
