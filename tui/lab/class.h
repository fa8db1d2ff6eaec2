/*
 * class.h -- the instructor's view of a hand-in box (steerlab --class
 * DIR): a table with a row per student and a column per lesson, from the
 * latest hand-in of each; as CSV for a spreadsheet; one lesson in detail;
 * or the table in the full screen, read again as hand-ins arrive.
 *
 * Only regular files are read, each at most HANDIN_MAX bytes, and only
 * when its record names the user that owns the file; symbolic links,
 * other files, files with more than one name (hard links), oversized or
 * malformed ones and records that name another user are listed as
 * skipped with the reason, never followed or trusted.
 */

#ifndef STEERLAB_CLASS_H
#define STEERLAB_CLASS_H

#include "tui/out.h"

/*
 * One question of a lesson as the lesson itself answers it, played
 * headless as --check plays it (--grade): what the class view grades
 * and shows the students' answers against.
 */
struct class_keyq {
	int step;		/* 0-based */
	char *name;
	int ask;		/* graded, else a prediction */
	char *unit;		/* the unit it is asked in, or "" for SI */
	double unit_si;		/* the SI value of one of that unit */
	int known;		/* right and tol are known */
	double right, tol;	/* the answer and its tolerance [SI] */
	double pct;		/* the tolerance in percent, or 0 */
};

/* A lesson's questions, for the class view (lesson_key() makes it). */
struct class_key {
	char *lesson;		/* the lesson's name, "03-understeer" */
	int n;
	struct class_keyq *q;
};

struct class_opts {
	const char *dir;	/* the hand-in box */
	int csv;		/* --csv: comma-separated values */
	const char *lesson;	/* --lesson NAME: that lesson in detail */
	int grade;		/* --grade: each student's answers graded */
	const struct class_key *key;	/* the lesson's questions, or NULL */
	int watch;		/* --watch: the full screen, refreshed */
	int ascii, mono;	/* for --watch */
	char **known;		/* the lessons in the lesson directories
				   (NULL-terminated); NULL or none: all */
	char **known_sha;	/* each one's content as progress keeps
				   it ("" not known), or NULL */
};

void class_key_free(struct class_key *);

/* Run the view; the exit status (0, or 1 if the box cannot be read). */
int class_main(const struct class_opts *, struct out *);

#endif /* STEERLAB_CLASS_H */
