/*
 * progress-sum.c -- what a lesson's progress adds up to, for the lesson
 * list and for resuming (progress.h): only the record of the version of
 * the lesson there is now counts, never an earlier one's.
 */

#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "progress.h"
#include "tui/util.h"

/*
 * The sum of lesson name's progress; 0, -1 (and *sum zeroed) when it
 * was never played, or 1 (*sum zeroed) when the record is of another
 * version of it: another number of steps or content than sha.
 */
static int
progress_summary(const struct session *s, const char *name, int nsteps,
    const char *sha, struct progress_sum *sum)
{
	struct progress p;
	const struct progress_lesson *l;
	const char *r;
	char *problem;
	int i, rv = -1;

	memset(sum, 0, sizeof *sum);
	progress_get(s, &p, &problem);
	free(problem);
	if ((l = progress_find(&p, name)) != NULL &&
	    progress_changed(l, nsteps, sha))
		rv = 1;
	else if (l != NULL) {
		for (i = 0; i < l->nsteps; i++) {
			if (l->step[i].state == PROGRESS_NONE)
				continue;
			sum->played++;
			if (l->step[i].state == PROGRESS_DONE)
				sum->done++;
			for (r = l->step[i].results; *r != '\0'; r++) {
				if (*r == '+')
					sum->passed++;
				else
					sum->failed++;
			}
		}
		for (i = 0; i < l->nanswers; i++) {
			if (!l->answer[i].ask) {
				sum->predicted++;
				continue;
			}
			sum->asked++;
			sum->right += l->answer[i].result == PROGRESS_RIGHT;
		}
		for (i = 0; i < l->nsteps; i++)
			sum->hints += l->step[i].hints;
		sum->at = l->at;
		rv = 0;
	}
	progress_free(&p);
	return (rv);
}

int
progress_resume(const struct session *s, const char *name, int nsteps,
    const char *sha)
{
	struct progress_sum sum;

	if (progress_summary(s, name, nsteps, sha, &sum) != 0 ||
	    sum.done == nsteps)
		return (0);
	return (sum.at);
}

char *
progress_describe(const struct session *ss, const char *name, int nsteps,
    const char *sha)
{
	struct progress_sum sum;
	char *s, *q, *h;
	int rv;

	if ((rv = progress_summary(ss, name, nsteps, sha, &sum)) < 0)
		return (NULL);
	/* Not the counts of another version against this one's. */
	if (rv > 0)
		return (xstrdup("changed since you played it: it starts "
		    "afresh, the record of the version you played kept"));
	if (sum.asked > 0)
		xasprintf(&q, ", %d/%d questions right", sum.right, sum.asked);
	else
		q = xstrdup("");
	if (sum.hints > 0) {
		xasprintf(&h, "%s, %d hint%s asked", q, sum.hints,
		    sum.hints == 1 ? "" : "s");
		free(q);
		q = h;
	}
	if (sum.done == nsteps)
		xasprintf(&s, "finished: %d/%d steps done, %d/%d checks "
		    "passed%s", sum.done, nsteps, sum.passed,
		    sum.passed + sum.failed, q);
	else
		xasprintf(&s, "%d/%d steps done, %d/%d checks passed%s, at "
		    "step %d", sum.done, nsteps, sum.passed,
		    sum.passed + sum.failed, q, sum.at + 1);
	free(q);
	return (s);
}
