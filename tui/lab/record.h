/*
 * record.h -- transcripts: every command a student runs, with its output
 * and its plots, in a file that steerlab -f replays.
 *
 * A transcript is a command file.  It starts with a header of "## "
 * comment lines (the car, the law, the time, where plots are drawn) and
 * the commands that set up the state recording began in, so that a
 * replay starts from the same state.  Then each command follows as a
 * line that can be typed again, its output as comment lines ("# " and
 * the line, or "#" alone for an empty one) and, if it failed, its error
 * as "#! " lines.  Replayed with steerlab -f, the commands print what the
 * "# " lines hold.
 *
 * The file is opened once (O_APPEND, O_NOFOLLOW, mode 0600: an existing
 * transcript is added to, never truncated; a symbolic link, a directory
 * or another user's file is refused) and each command is written with
 * one write() as soon as it has run, so a hang-up loses nothing.
 *
 * While a transcript is kept, a hook (cmd_set_hook) sees every command
 * that cmd_run() runs; only commands run at the top (not those a lesson
 * or another command runs) are written, the output of the inner ones
 * being part of the outer one's.  A session keeps one transcript at a
 * time (s->record).
 */

#ifndef STEERLAB_RECORD_H
#define STEERLAB_RECORD_H

#include "tui/out.h"
#include "tui/session.h"

/*
 * Start a transcript in path: checks restricted mode, opens the file and
 * writes the header and the state of s.  Fails if a transcript is
 * already being kept.  0, or -1 with *cause allocated.
 */
int record_start(struct session *, const char *path, char **cause);
/* Stop the transcript, with a closing comment; -1 if none was kept. */
int record_stop(struct session *, char **cause);
/* The transcript's path, or NULL when none is kept. */
const char *record_path(const struct session *);
/*
 * Has a transcript write failed (a full disk)?  It was said on stderr
 * then; the program's exit status is to be 1.
 */
int record_failed(const struct session *);
/* The number of commands written to the transcript so far. */
int record_count(const struct session *);

/* The command being run is not to be written (record itself). */
void record_skip(struct session *);
/*
 * Write the top-level command being run as these words instead of as
 * typed: for a command whose effect depends on more than its words (a
 * lesson resumed from the student's progress), the command that does
 * the same from any state.  Ignored for a command run by another one.
 */
void record_as(struct session *, int argc, char **argv);


#endif /* STEERLAB_RECORD_H */
