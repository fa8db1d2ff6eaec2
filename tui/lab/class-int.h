/*
 * class-int.h -- the class view's reading of a box (class-read.c), for
 * class.c, which sums and shows what it read.
 *
 * A box is read entry by entry and kept between the refreshes of
 * --watch: an entry whose device, inode, size, mtime and ctime are
 * those of the last read is not read again.  What is read is bounded:
 * CLASS_MAX_BYTES of files, CLASS_MAX_STEPS steps and CLASS_MAX_ANSWERS
 * answers in all; the files beyond are skipped, saying so.  Only the
 * lessons in the lesson directories are kept of a record (when the
 * caller names them), the others counted.  Each hand-in read is checked
 * against the ledger of the box in the instructor's state directory:
 * its SHA-256 when first seen, so that one changed or removed later is
 * flagged, as is one whose inode changed after its record was written.
 */

#ifndef STEERLAB_CLASS_INT_H
#define STEERLAB_CLASS_INT_H

#include <sys/types.h>

#include <time.h>

#include "class.h"
#include "handin.h"
#include "sha256.h"

#define CLASS_MAX_BYTES		(64L * 1024 * 1024)	/* read in all */
#define CLASS_MAX_STEPS		100000L	/* steps kept in all */
#define CLASS_MAX_ANSWERS	100000L	/* answers kept in all */
#define CLASS_FUTURE		300	/* a record written later than this
					   from now is refused [s] */
#define CLASS_CTIME_SLACK	60	/* a file's inode may change this
					   long after its record [s] */

/* One entry of the box, as last read. */
struct class_entry {
	char *name;		/* as in the directory */
	dev_t dev;
	ino_t ino;
	off_t size;
	struct timespec mtime, ctime;
	int ok;			/* h holds its record */
	int budget;		/* skipped for the bounds alone (read
				   again only when it changes) */
	struct handin h;
	int other;		/* lessons not in the lesson directories */
	long steps, answers;	/* kept */
	char *why;		/* skipped: why, escaped */
	char sha[SHA256_HEX + 1];	/* of what was read, or "" */
	char *flag;		/* changed after hand-in: how, or NULL */
	int seen;		/* read at the last pass (2: moved on) */
};

/* A hand-in of the ledger: its SHA-256 when first seen. */
struct class_seen {
	char *name;
	char sha[SHA256_HEX + 1];
	long long first;	/* first seen [s since 1970] */
	int found;		/* in the directory at the last read */
};

struct class_box {
	int n;
	struct class_entry *e;	/* sorted by name */
	char **known;		/* the lesson directories' lessons, or NULL */
	char **known_sha;	/* each one's content, or NULL */
	char key[17];		/* the box in the ledger */
	int nseen;
	struct class_seen *seen;
	char **removed;		/* escaped "NAME: removed (...)" lines */
	int nremoved;
	char *noledger;		/* why there is no ledger, or NULL */
	long long bytes, steps, answers;	/* kept, in all */
};

/* ------------------------------------- what class.c sums of a box */

/* A file that was not read, and why. */
struct class_skip {
	char *file;
	char *why;
};

/* What one student's latest hand-in of one lesson says. */
struct class_cell {
	const struct progress_lesson *pl;	/* NULL: not handed in */
	long long written;
	int done;				/* steps done */
	int passed, checks;			/* checks */
	int first, asked;			/* questions right
						   at first try */
	int predicted;				/* predictions */
	long long time;				/* the lesson's time [s],
						   -1: not known */
	int capped;				/* steps counted at
						   PROGRESS_STEP_CAP */
	int changed;				/* played before the
						   lesson changed */
};

struct class_student {
	const char *user;
	long long last;			/* latest hand-in */
	int nfiles;
	struct class_cell *cell;	/* one per lesson */
};

struct class {
	int nfile;
	struct handin *file;		/* the box's, shallow copies */
	int *other;			/* per file: lessons set aside */
	int nskip;
	struct class_skip *skip;	/* the box's strings */
	int nflag;
	struct class_skip *flag;	/* changed or removed since */
	const char *noledger;		/* why there is no ledger */
	char **known, **known_sha;	/* the box's */
	char *aside;			/* lessons not in the lesson
					   directories, or NULL */
	int nlesson;
	const char **lesson;		/* sorted */
	int *asks;			/* per lesson: questions answered */
	int nstudent;
	struct class_student *student;	/* sorted by user */
};

/*
 * Read (or read again) the box dir into b, which starts zeroed with
 * known set.  0, or -1 with *cause allocated if the directory cannot be
 * read.
 */
int class_box_read(struct class_box *b, const char *dir, char **cause);
void class_box_free(struct class_box *b);
/* The time t as local "YYYY-MM-DD HH:MM:SS" into buf, which it returns. */
const char *class_when(char *buf, size_t size, long long t);

/*
 * class-grade.c: each student's answers to lesson i of c, graded
 * against the lesson's own (--grade).
 */
void class_grade(const struct class *c, int i, const struct class_key *k,
	    struct out *out);
/* v [SI] in question q's unit, as "4.565 deg/s", into buf. */
const char *class_in_unit(char *buf, size_t size, const struct class_keyq *q,
	    double v);

#endif /* STEERLAB_CLASS_INT_H */
