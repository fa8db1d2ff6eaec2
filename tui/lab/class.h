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

struct class_opts {
	const char *dir;	/* the hand-in box */
	int csv;		/* --csv: comma-separated values */
	const char *lesson;	/* --lesson NAME: that lesson in detail */
	int watch;		/* --watch: the full screen, refreshed */
	int ascii, mono;	/* for --watch */
	char **known;		/* the lessons in the lesson directories
				   (NULL-terminated); NULL or none: all */
};

/* Run the view; the exit status (0, or 1 if the box cannot be read). */
int class_main(const struct class_opts *, struct out *);

#endif /* STEERLAB_CLASS_H */
