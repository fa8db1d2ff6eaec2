/*
 * out.c -- writing a command's output to wherever it goes.
 */

#include "config.h"

#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "out.h"
#include "util.h"

void
out_write(struct out *o, const char *s, size_t len)
{
	if (o != NULL && o->write != NULL && len > 0)
		o->write(o->ctx, s, len);
}

void
out_printf(struct out *o, const char *fmt, ...)
{
	va_list ap;
	char *s;
	int n;

	va_start(ap, fmt);
	n = xvasprintf(&s, fmt, ap);
	va_end(ap);
	out_write(o, s, (size_t)n);
	free(s);
}
