/*
 * cmdline.h -- the ':' line of the full screen, with GNU readline doing
 * the editing, the history and (through complete.c) the completion.
 */

#ifndef STEERLAB_SCREEN_CMDLINE_H
#define STEERLAB_SCREEN_CMDLINE_H

#include "core.h"

/* What to do with the line typed, when Enter ends it. */
typedef void (*cmdline_done_fn)(struct scr *, const char *line,
    void *arg);
/* Start editing a line after prompt, holding prefill (or nothing). */
void cmdline_open(struct scr *, const char *prompt, const char *prefill,
	    cmdline_done_fn, void *arg);
/* Is a line being edited? */
int cmdline_active(void);
/* One key for the line being edited. */
void cmdline_key(struct scr *, int key);
/* Throw the line away. */
void cmdline_cancel(struct scr *);
/* Draw the prompt and the line in the status pane. */
void cmdline_draw(struct scr *, struct scr_pane_win *);
/* The completions on show, in one line, or NULL. */
const char *cmdline_matches(void);
/* Give readline back as it was, when the screen ends. */
void cmdline_free(void);

#endif /* STEERLAB_SCREEN_CMDLINE_H */
