/*
 * keys.h -- what each key does on the full screen: one table, from
 * which the help pop-up is made too.
 */

#ifndef STEERLAB_SCREEN_KEYS_H
#define STEERLAB_SCREEN_KEYS_H

#include "core.h"

/* One key from the terminal (KEY_RESIZE excepted: that is the loop's). */
void scr_key(struct scr *, int c);
/* Leave, or ask first when there is unsaved work. */
void scr_quit_request(struct scr *);

#endif /* STEERLAB_SCREEN_KEYS_H */
