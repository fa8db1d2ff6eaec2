/*
 * play.h -- a lesson played on the full screen (scr->s->player).
 */

#ifndef STEERLAB_SCREEN_PLAY_H
#define STEERLAB_SCREEN_PLAY_H

#include "core.h"

/*
 * Start the lesson called name (or in the file name) at the step the
 * student's progress says; the status line says if it cannot.
 */
void scr_lesson_start(struct scr *, const char *name);
/* Leave the lesson: the narration pane goes, the state stays. */
void scr_lesson_stop(struct scr *);
/*
 * A command on the ':' line has moved the lesson to another step: its
 * narration is in the pane, what it printed is kept for f.
 */
void scr_step_arrived(struct scr *);
/*
 * Run a line while a question waits: when it answers it (answer, lesson
 * solve), what the rest of the step prints goes to f and the narration,
 * the comparison with a prediction first in its pop-up.  0, or -1 when
 * it failed.
 */
int scr_answer_run(struct scr *, const char *line);
/* The keys that can start a number, and so an answer. */
#define SCR_NUMBER_START	"0123456789+-."
/* Open the answer prompt if the step waits on a question. */
void scr_step_ask(struct scr *);
/*
 * While a question waits with its prompt put away, a key that can start
 * a number opens the prompt with that key typed, rather than changing
 * the car (. is a coarse step up); 1 when it did.
 */
int scr_step_ask_key(struct scr *, int c);
/*
 * The next hint (h, or hint typed at the answer prompt): a question's in
 * a pop-up over its prompt, a task's in the narration.
 */
void scr_hint(struct scr *);
/* Go to step i; with check, only once the current step's task is done. */
void scr_step_go(struct scr *, int i, int check);

/*
 * After a change of state: if the current step's task has just been
 * done, say so at once and record it in the student's progress.
 */
void scr_task_watch(struct scr *);

#endif /* STEERLAB_SCREEN_PLAY_H */
