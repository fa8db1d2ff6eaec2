/*
 * screen.h -- the full-screen ncurses simulator.
 */

#ifndef STEERLAB_SCREEN_H
#define STEERLAB_SCREEN_H

#include "session.h"

struct screen_opts {
	int ascii;	/* only ASCII glyphs */
	int mono;	/* no colour */
};

/*
 * Can the terminal on stdin/stdout run the full screen?  When it cannot
 * (TERM unset, unknown or dumb), *why says so and the caller falls back to
 * the REPL.
 */
int screen_usable(const char **why);
/* Run the full-screen simulator on s until the user quits; exit status. */
int screen_run(struct session *s, const struct screen_opts *);

#endif /* STEERLAB_SCREEN_H */
