/*
 * batch.h -- commands without a person: -c, -f and commands piped in.
 *
 * No prompt and no terminal control; output on stdout, errors on stderr
 * as "NAME:LINE: command: message".  Every command of a line runs even if
 * an earlier one failed, unless stop (-e) is set.
 */

#ifndef STEERLAB_BATCH_H
#define STEERLAB_BATCH_H

#include <stdio.h>

#include "out.h"
#include "session.h"

/* How a run of commands ended. */
struct batch_state {
	int failed;	/* some command failed */
	int quit;	/* quit was run, or -e stopped the run */
	int stop;	/* -e: stop at the first failure */
};

/*
 * Run one line of commands; name and lineno say where it came from in
 * messages.  Updates *st.
 */
void batch_line(struct session *, const char *line, const char *name,
	    long lineno, struct out *, struct batch_state *st);
/*
 * Run every line of f until its end, quit, or (with st->stop) the first
 * failure.  Lines that are too long, or hold a NUL byte, are errors.
 * Returns -1 if f could not be read (the message printed), else 0.
 */
int batch_file(struct session *, FILE *f, const char *name, struct out *,
	    struct batch_state *st);
/*
 * Read one line of f into an allocated *line (without the newline or a
 * trailing CR); *len is the full length read.  A line longer than
 * CMD_LINE_MAX is read to its end but *line holds only the start, and a
 * NUL byte sets *nul.  Returns 0, or -1 at the end of f (ferror(f) tells
 * a read error).  A read interrupted by a signal goes on after
 * signals_check(s).
 */
int batch_read_line(const struct session *s, FILE *f, char **line,
	    size_t *len, int *nul);
/* Print a located error on stderr, after flushing stdout. */
void batch_error(const char *name, long lineno, const char *msg);

#endif /* STEERLAB_BATCH_H */
