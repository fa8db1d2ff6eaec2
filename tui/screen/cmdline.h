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
/*
 * Show the prefill selected: the first printable key replaces it, and
 * Left, Right, Backspace, Home or End edit it instead.
 */
void cmdline_select(struct scr *);
/*
 * While the line is empty, give up every key but the printable ones in
 * keep: cmdline_key closes the line and returns 0 for the key to act as
 * it does without the line (Esc only closes it).
 */
void cmdline_pass(const char *keep);
/* Is a line being edited? */
int cmdline_active(void);
/* One key for the line being edited; 0 when the line gave it up. */
int cmdline_key(struct scr *, int key);
/* Throw the line away. */
void cmdline_cancel(struct scr *);
/* Draw the prompt and the line in the status pane. */
void cmdline_draw(struct scr *, struct scr_pane_win *);
/* The completions on show, one a line, or NULL. */
const char *cmdline_matches(void);
/* Give readline back as it was, when the screen ends. */
void cmdline_free(void);

#endif /* STEERLAB_SCREEN_CMDLINE_H */
