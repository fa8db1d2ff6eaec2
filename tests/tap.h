/*
 * tap.h -- a small Test Anything Protocol producer for the C unit tests.
 * Each check prints "ok N - name" or "not ok N - name" with the numbers
 * that differed; tap_done() prints the plan and returns the exit status.
 */

#ifndef STEERLAB_TAP_H
#define STEERLAB_TAP_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

static int tap_n, tap_failed;

/* The checks are static inline so that a test calling only some of them
 * is not warned about the others. */

static inline void
tap_vreport(int ok, const char *fmt, va_list ap)
{
	printf("%s %d - ", ok ? "ok" : "not ok", ++tap_n);
	vprintf(fmt, ap);
	putchar('\n');
	if (!ok)
		tap_failed++;
}

/* Pass when cond is true. */
static inline int
tap_ok(int cond, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	tap_vreport(cond, fmt, ap);
	va_end(ap);
	return (cond);
}

/* Pass when got is within rel (relative) of want; want 0 means absolute. */
static inline int
tap_rel(double got, double want, double rel, const char *fmt, ...)
{
	va_list ap;
	double err;
	int ok;

	err = want == 0 ? fabs(got) : fabs(got - want) / fabs(want);
	ok = isfinite(got) && err <= rel;
	va_start(ap, fmt);
	tap_vreport(ok, fmt, ap);
	va_end(ap);
	if (!ok)
		printf("#   got %.17g, want %.17g (rel. error %.3g > %.3g)\n",
		    got, want, err, rel);
	return (ok);
}

/* Pass when |got - want| <= tol. */
static inline int
tap_abs(double got, double want, double tol, const char *fmt, ...)
{
	va_list ap;
	int ok;

	ok = isfinite(got) && fabs(got - want) <= tol;
	va_start(ap, fmt);
	tap_vreport(ok, fmt, ap);
	va_end(ap);
	if (!ok)
		printf("#   got %.17g, want %.17g (|diff| %.3g > %.3g)\n",
		    got, want, fabs(got - want), tol);
	return (ok);
}

/* Print the plan; the exit status is 0 only when every check passed. */
static inline int
tap_done(void)
{
	printf("1..%d\n", tap_n);
	return (tap_failed != 0);
}

#endif /* STEERLAB_TAP_H */
