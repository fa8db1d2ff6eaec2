/*
 * statefile.h -- the session save file, atomic file writes, and the
 * user's private state directory.
 *
 * A save file is text, one "NAME = VALUE [UNIT]" line per field, after a
 * first line "steerlab-state VERSION".  The format is described in full
 * at the top of statefile.c and in the README.  Loading is strict:
 * any malformed line refuses the whole file, naming the line, and the
 * session is left as it was.
 *
 * Every file steerlab writes goes through statefile_write_atomic(): a new
 * temporary file beside the target (O_CREAT|O_EXCL|O_NOFOLLOW, mode 0600),
 * written, synced, then renamed over the target, so that an existing file
 * is never truncated by a failed write and no symbolic link is followed.
 */

#ifndef STEERLAB_STATEFILE_H
#define STEERLAB_STATEFILE_H

#include <sys/stat.h>

#include <stddef.h>

#include "session.h"

#define STATEFILE_VERSION	5		/* format this build writes */
#define STATEFILE_MAX		(256 * 1024)	/* largest save file read [bytes] */

/*
 * Write len bytes of data to path atomically; the file ends up mode 0600.
 * Refuses a path that is a directory, a symbolic link or not a regular
 * file.  On failure the old file, if any, is untouched, no temporary file
 * is left behind, and *cause is an allocated message.  Does not consult
 * the restricted-mode policy: callers call policy_check_write() first.
 */
int statefile_write_atomic(const char *path, const void *data, size_t len,
	    char **cause);

/*
 * Open a regular file for reading without waiting on a FIFO or device:
 * the descriptor, with *sb filled, or -1 with *cause allocated naming a
 * missing file, a directory or anything that is not a regular file.
 * Does not consult the policy.
 */
int statefile_open_read(const char *path, struct stat *sb, char **cause);

/*
 * Read a whole regular file of at most max bytes into an allocated,
 * NUL-terminated buffer (*len excludes the NUL).  Refuses directories,
 * devices, FIFOs and files larger than max, with *cause allocated.
 * Does not consult the policy: callers call policy_check_read() first.
 */
int statefile_read(const char *path, size_t max, char **data, size_t *len,
	    char **cause);

/* The save-file text of the session's state; the result is allocated. */
char *statefile_format(const struct session *);

/*
 * The name of the i-th field of the file, in the order it is written,
 * and in *since the format it came in; NULL past the last.
 */
const char *statefile_field(size_t i, int *since);

/*
 * Parse save-file text (name is used in messages) into s: vehicle, law
 * and table, u, df, f_lag and preset.  Fields the file does not give take the
 * paper's starting values.  On error *cause is an allocated
 * "NAME:LINE: message" and s is unchanged.  On success s->dirty is 0 and
 * the readouts are recomputed.
 */
int statefile_parse(struct session *, const char *name, const char *buf,
	    size_t len, char **cause);

/* Save s to path (atomically) or load s from path; *cause on error. */
int statefile_save(const struct session *, const char *path, char **cause);
int statefile_load(struct session *, const char *path, char **cause);

/*
 * The user's state directory, $XDG_STATE_HOME/steerlab or
 * ~/.local/state/steerlab, created mode 0700 (with its parents) if
 * missing; an allocated path.  Refuses a relative XDG_STATE_HOME, as the
 * XDG specification asks, and a state directory that is a symbolic link
 * or not owned by the user, or below a directory that someone else owns
 * or may write to (sticky ones, such as /tmp, excepted).
 */
int statefile_dir(char **dir, char **cause);
/* The state directory's path as statefile_dir() gives it, made or not. */
int statefile_dir_name(char **dir, char **cause);
/* An allocated path "STATEDIR/file" in the state directory. */
int statefile_path(const char *file, char **path, char **cause);

/*
 * The resume file, STATEDIR/resume.state: saved on a hang-up, SIGTERM or
 * a closed stdout, and restored by --resume.  A lab account's restricted
 * session keeps it; strict restricted mode and replays refuse both
 * (policy_check_state()).  A batch session not started with --resume
 * does not replace an existing save, which a person may be counting on.
 */
int statefile_save_resume(const struct session *, char **cause);
int statefile_load_resume(struct session *, char **cause);

#endif /* STEERLAB_STATEFILE_H */
