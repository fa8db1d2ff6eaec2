/*
 * progress-time.c -- the time a student spent on a lesson, from the
 * times its steps were first done (progress.h): each step counts from
 * the one done before it, at most PROGRESS_STEP_CAP.
 */

#include "config.h"

#include <stdio.h>
#include <stdlib.h>

#include "progress.h"
#include "tui/util.h"

/* A step first done at a time, for putting the steps in the order done. */
struct prog_done {
	long long at;	/* [s since 1970] */
	int step;	/* 0-based */
};

static int
prog_cmp_done(const void *a, const void *b)
{
	const struct prog_done *x = a, *y = b;

	if (x->at != y->at)
		return (x->at < y->at ? -1 : 1);
	return (x->step - y->step);
}

long long
progress_times(const struct progress_lesson *l, long long *t, int *capped)
{
	struct prog_done *d;
	long long prev = l->started, sum = -1, dt;
	int j, k, n = 0;

	d = xcalloc((size_t)l->nsteps, sizeof *d);
	for (j = 0; j < l->nsteps; j++) {
		if (t != NULL)
			t[j] = -1;
		if (l->step[j].done_at > 0) {
			d[n].at = l->step[j].done_at;
			d[n++].step = j;
		}
	}
	qsort(d, (size_t)n, sizeof *d, prog_cmp_done);
	*capped = 0;
	for (k = 0; k < n; k++) {
		if (prev > 0) {
			dt = d[k].at > prev ? d[k].at - prev : 0;
			if (dt >= PROGRESS_STEP_CAP) {
				dt = PROGRESS_STEP_CAP;
				(*capped)++;
			}
			if (t != NULL)
				t[d[k].step] = dt;
			sum = (sum < 0 ? 0 : sum) + dt;
		}
		prev = d[k].at;
	}
	free(d);
	return (sum);
}

const char *
progress_duration(char *buf, size_t size, double t)
{
	if (t < 0)
		snprintf(buf, size, "-");
	else if (t < 59.5)
		snprintf(buf, size, "%.0f s", t);
	else
		snprintf(buf, size, "%.0f min", t / 60);
	return (buf);
}
