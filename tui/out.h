/*
 * out.h -- where a command's output goes.  The REPL and batch mode write
 * to stdout, the TUI collects into a buffer for its pop-up, and a
 * transcript may see everything that was written.
 */

#ifndef STEERLAB_OUT_H
#define STEERLAB_OUT_H

#include <stddef.h>

struct out {
	void	(*write)(void *ctx, const char *s, size_t len);
	void *ctx;
	int ascii;	/* plots in ASCII only */
	int width;	/* columns available for plots */
};

/* Write formatted text to o. */
void out_printf(struct out *o, const char *fmt, ...)
	    __attribute__((format(printf, 2, 3)));
/* Write len bytes of s to o. */
void out_write(struct out *o, const char *s, size_t len);
/*
 * An out that writes to stdout: plots in ASCII when ascii is set or the
 * locale's character set is not UTF-8; width from the terminal on stdout,
 * else COLUMNS, else 80.
 */
void out_stdout(struct out *o, int ascii);
/* Note an error writing stdout (errno, or 0 when it is unknown). */
void out_stdout_failed(int err);
/*
 * At exit, in every mode: flush stdout, and after any error writing it
 * say "steerlab: write error: REASON" on stderr and exit 1.
 */
void out_stdout_close(void);

#endif /* STEERLAB_OUT_H */
