/*
 * policy.h -- restricted mode, for lab accounts on a shared server.
 *
 * A session is restricted (s->restricted, one of session.h's RESTRICT_*)
 * by --restricted or STEERLAB_RESTRICTED set to anything but "" or "0"
 * in the environment (in the spirit of less's LESSSECURE): then it writes
 * no file (save, export, record, report) and reads files only inside the
 * lesson directories, but keeps its own state files in the user's
 * private state directory: the progress, the resume file and the history,
 * which steerlab names itself.  --restricted=strict or
 * STEERLAB_RESTRICTED=strict, for kiosks, keeps not even those, and so
 * does --replay, which plays someone else's transcript.
 *
 * The command line and the environment belong to whoever starts steerlab
 * (the administrator's wrapper for a lab account): restricted mode governs
 * what can be done from inside a session, so the files named by -f and
 * --replay are read, and directories given with --lesson-dir or
 * STEERLAB_LESSONS at start are lesson directories.
 *
 * Every command that opens a file calls policy_check_write() or
 * policy_check_read() first, and the state files policy_check_state(); a
 * refusal's *cause says what refused it.
 */

#ifndef STEERLAB_POLICY_H
#define STEERLAB_POLICY_H

#include "session.h"

/* The restriction STEERLAB_RESTRICTED asks for: RESTRICT_OFF, _LAB or _STRICT. */
int policy_env_restricted(void);

/*
 * Add a lesson directory (from --lesson-dir) to ld: lessons are looked
 * for in it, and restricted mode may read its files.  Call before any
 * command runs.
 */
void policy_add_lesson_dir(struct lesson_dirs *ld, const char *dir);
/*
 * Add to ld, once, the lesson directories nobody gave on the command
 * line: those of STEERLAB_LESSONS, the source tree's lessons/ for a
 * program run from its build tree, and the installed lessons.  main()
 * calls it once the options are read.
 */
void policy_find_lesson_dirs(struct lesson_dirs *ld);
/*
 * The i-th lesson directory of ld (0-based) in the order lessons are
 * looked for, as it was given, or NULL past the last: the --lesson-dir
 * ones, then those policy_find_lesson_dirs() added.
 */
const char *policy_lesson_dir(const struct lesson_dirs *ld, int i);
/*
 * Who named the i-th lesson directory: "--lesson-dir",
 * "STEERLAB_LESSONS", "the source tree" or "installed"; NULL past the
 * last.
 */
const char *policy_lesson_dir_origin(const struct lesson_dirs *ld, int i);
/*
 * Is the i-th lesson directory one a person named (--lesson-dir,
 * STEERLAB_LESSONS) that is not a directory?  The defaults are allowed
 * to be absent.
 */
int policy_lesson_dir_missing(const struct lesson_dirs *ld, int i);

/* May s write path?  0, or -1 with *cause allocated. */
int policy_check_write(const struct session *, const char *path,
	    char **cause);
/*
 * May s read path?  Always 0 outside restricted mode; in restricted mode
 * only when the file's real path lies inside one of s->opts.dirs.
 */
int policy_check_read(const struct session *, const char *path,
	    char **cause);
/*
 * Does path, its links and ".." resolved, lie inside root (a lesson's
 * own directory, a real path)?  0, or -1 with *cause allocated.  Every
 * include of a lesson and every file its commands read is checked so
 * (policy_check_read() does it while a lesson's command runs).
 */
int policy_check_lesson_read(const char *root, const char *path,
	    char **cause);
/*
 * A copy of user text fit for a message: in double quotes, control
 * characters, quotes and bytes that are not ASCII as \xNN escapes, cut
 * to 60 bytes with "..." after; allocated.
 */
char *policy_quote(const char *);

/*
 * May s write a hand-in into the box the administrator named
 * (handin.h)?  The box is the one directory outside the state directory
 * that restricted mode writes to, and only through the handin command,
 * which creates a new file there and never follows a link; strict mode
 * and replays write no hand-in either.  0, or -1 with *cause allocated.
 */
int policy_check_handin(const struct session *, char **cause);


/*
 * May s keep its own state files (progress, resume.state, history)?  0,
 * or -1 with *cause allocated (when cause is not NULL).
 */
int policy_check_state(const struct session *, char **cause);

#endif /* STEERLAB_POLICY_H */
