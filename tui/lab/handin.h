/*
 * handin.h -- the hand-in box: a directory the administrator names
 * (STEERLAB_HANDIN=DIR, or --handin-dir DIR) into which the handin
 * command writes a student's work, and the reading of what was handed
 * in, for the instructor's view of the class (class.h).
 *
 * A hand-in is one new file, USER-LESSON-YYYYMMDD-HHMMSS-RANDOM.md (the
 * time in UTC, LESSON "all" for every lesson played, RANDOM 128 bits from
 * getrandom in hex, a new draw if the name exists), created with
 * O_EXCL|O_NOFOLLOW so that nothing already there, a planted symbolic
 * link least of all, is ever written through.  It holds the Markdown lab
 * report of those lessons and, at its end, a machine-readable record in
 * a fenced block:
 *
 *	```steerlab-handin
 *	steerlab-handin 1
 *	user NAME
 *	handed-in LESSON
 *	written EPOCH
 *	started EPOCH
 *	steerlab-progress 2
 *	lesson NAME STEPS AT STARTED
 *	step NAME N STATE RESULTS DONE
 *	answer NAME N QUESTION KIND TRIES RESULT VALUE [SIM]
 *	```
 *
 * USER comes from the password database (never from the environment);
 * written is when the file was made and started when the session began,
 * in seconds since 1970 (UTC); the lines from steerlab-progress on are
 * those of the progress file (progress.h) for the lessons handed in:
 * when each lesson was first started, each step's state, checks and when
 * it was first done, and each prediction and answer to a question with
 * its tries.  A record of progress format 1 (from before the times were
 * kept) reads with the times unknown.
 */

#ifndef STEERLAB_HANDIN_H
#define STEERLAB_HANDIN_H

#include <stddef.h>
#include <time.h>

#include "progress.h"
#include "tui/session.h"

#define HANDIN_VERSION	1
#define HANDIN_MAX	(1024 * 1024)	/* largest hand-in file read [bytes] */
#define HANDIN_USER_MAX	32		/* longest user name [bytes] */
#define HANDIN_FENCE	"```steerlab-handin"
#define HANDIN_RANDOM	16		/* random bytes in a hand-in's name */
#define HANDIN_TRIES	8		/* names tried before giving up */

/* One hand-in's record. */
struct handin {
	char user[HANDIN_USER_MAX + 1];
	char what[PROGRESS_NAME_MAX + 1];	/* a lesson, or "all" */
	long long written;			/* when it was made [s since 1970] */
	long long started;			/* when the session began [s since 1970] */
	struct progress progress;		/* of the lessons handed in */
};

/*
 * The progress that handing in lesson (as for handin_write) hands in,
 * into *p (free with progress_free), its name (or "all") into what
 * (PROGRESS_NAME_MAX + 1 bytes): 0, or -1 with *cause allocated.  An
 * earlier version's record of a lesson is not handed in.
 */
int handin_lessons(const struct session *, const char *lesson,
	    struct progress *p, char *what, char **cause);
/*
 * Hand in s's work on lesson (a name or unique prefix of one played;
 * NULL: every lesson played) into the box.  0 with *file the allocated
 * name written (without the directory), or -1 with *cause allocated and
 * nothing written.
 */
int handin_write(const struct session *, const char *lesson, char **file,
	    char **cause);

/*
 * Parse the record at the end of a hand-in file's text into h.  0, or
 * -1 with *cause an allocated "line N: message" and h empty.
 */
int handin_parse(struct handin *h, const char *buf, size_t len,
	    char **cause);
void handin_free(struct handin *);

#endif /* STEERLAB_HANDIN_H */
