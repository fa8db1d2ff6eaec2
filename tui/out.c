/*
 * out.c -- writing a command's output to wherever it goes.
 */

#include "config.h"

#include <sys/ioctl.h>

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#ifdef HAVE_LANGINFO_H
#include <langinfo.h>
#endif

#include "out.h"
#include "util.h"

/* Send len bytes to the sink. */
void
out_write(struct out *o, const char *s, size_t len)
{
	if (o != NULL && o->write != NULL && len > 0)
		o->write(o->ctx, s, len);
}

/* Format into the sink. */
void
out_printf(struct out *o, const char *fmt, ...)
{
	va_list ap;
	char small[512], *s;
	int n;

	/* Most lines fit on the stack: format once, allocate rarely. */
	va_start(ap, fmt);
	n = vsnprintf(small, sizeof small, fmt, ap);
	va_end(ap);
	if (n < 0)
		return;
	if ((size_t)n < sizeof small) {
		out_write(o, small, (size_t)n);
		return;
	}
	va_start(ap, fmt);
	n = xvasprintf(&s, fmt, ap);
	va_end(ap);
	out_write(o, s, (size_t)n);
	free(s);
}

static int out_errno;	/* the first error writing stdout; 0: none */

/* Write to stdout. */
static void
out_stdout_write(void *ctx, const char *s, size_t len)
{
	(void)ctx;
	if (fwrite(s, 1, len, stdout) != len)
		out_stdout_failed(errno);
}

void
out_stdout_failed(int err)
{
	if (out_errno == 0)
		out_errno = err != 0 ? err : EIO;
}

void
out_stdout_close(void)
{
	if (fflush(stdout) == EOF)
		out_stdout_failed(errno);
	else if (ferror(stdout))
		out_stdout_failed(0);
	if (out_errno == 0)
		return;
	fprintf(stderr, "steerlab: write error: %s\n", strerror(out_errno));
	_exit(1);
}

/* Is the locale's character set UTF-8? */
static int
out_utf8(void)
{
#if defined(HAVE_LANGINFO_H) && defined(HAVE_NL_LANGINFO)
	const char *cs = nl_langinfo(CODESET);

	return (cs != NULL && (strcmp(cs, "UTF-8") == 0 ||
	    strcmp(cs, "utf8") == 0));
#else
	return (0);
#endif
}

/* Set up an out for stdout. */
void
out_stdout(struct out *o, int ascii)
{
	struct winsize ws;
	const char *cols;
	long n;

	o->write = out_stdout_write;
	o->ctx = NULL;
	o->ascii = ascii || !out_utf8();
	o->width = 80;
	if (isatty(STDOUT_FILENO) &&
	    ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0)
		o->width = ws.ws_col;
	else if ((cols = getenv("COLUMNS")) != NULL &&
	    (n = strtol(cols, NULL, 10)) >= 20 && n <= 1000)
		o->width = (int)n;
}
