/*
 * report.c -- the Markdown lab report.
 *
 * Every number comes from where the rest of steerlab gets it: the
 * parameters through param_format(), the readouts through
 * readout_format() (so the report reads exactly as show does), the
 * plots by running the step command on a copy of the session, and the
 * progress from progress.c.  Plots are drawn in ASCII, 72 columns wide,
 * inside fenced code blocks, so that any Markdown converter and any
 * printer keeps them as they are.
 */

#include "config.h"

#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "model/model.h"

#include "progress.h"
#include "report.h"
#include "tui/cmd.h"
#include "tui/dataset.h"
#include "tui/fmt.h"
#include "tui/lawtext.h"
#include "tui/param.h"
#include "tui/policy.h"
#include "tui/readout.h"
#include "tui/statefile.h"
#include "tui/util.h"

#define REPORT_PLOT_SIZE	"72x14"	/* plot size [cells] */

/* Speeds at which a speed-dependent law's ratio is tabulated [m/s]. */
static const double report_speeds[] = { 5, 10, 15, 20, 25, 30, 35, 40 };

/* Append text for a table cell: '|' escaped, no line breaks. */
static void
rep_cell(struct buf *b, const char *s)
{
	for (; *s != '\0'; s++) {
		if (*s == '|')
			buf_add(b, "\\|", 2);
		else if (*s == '\n')
			buf_add(b, " ", 1);
		else
			buf_add(b, s, 1);
	}
}

/* The title and what the report is of. */
static void
rep_head(struct buf *b, const struct session *s)
{
	const struct veh_preset *vp;
	time_t now = time(NULL);
	struct tm tm;
	char when[64];

	if (localtime_r(&now, &tm) == NULL ||
	    strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S %z", &tm) == 0)
		snprintf(when, sizeof when, "%lld", (long long)now);
	buf_printf(b, "# Lab report: four-wheel steering\n\n");
	buf_printf(b, "Written by %s on %s, from the linear two-degree-of-"
	    "freedom model of SAE paper 880643 (Bernard, Vanderploeg and "
	    "Shannan, 1988).  Equation numbers are the paper's.\n\n",
	    PACKAGE_STRING, when);
	vp = s->preset[0] != '\0' ? veh_preset_find(s->preset) : NULL;
	if (vp != NULL)
		buf_printf(b, "Vehicle: %s (%s; %s).\n\n", vp->name, vp->desc,
		    vp->source);
	else
		buf_printf(b, "Vehicle: edited by hand (no preset).\n\n");
}

/* The parameters, as set shows them. */
static void
rep_params(struct buf *b, const struct session *s)
{
	const struct param *p;
	char *v;

	buf_printf(b, "## Parameters\n\n");
	buf_printf(b, "| Parameter | Name | Value |\n|---|---|---|\n");
	for (p = param_table; p->name != NULL; p++) {
		v = param_format(p, s);
		buf_printf(b, "| ");
		rep_cell(b, p->label);
		buf_printf(b, " | `%s` | ", p->name);
		rep_cell(b, v);
		buf_printf(b, " |\n");
		free(v);
	}
	buf_printf(b, "\n");
}

/* The steer law, its table, and its ratio where it depends on speed. */
static void
rep_law(struct buf *b, const struct session *s)
{
	const struct law_entry *lk;
	const struct law *l = &s->law;
	const char *why;
	char *text, x[FMT_NUMLEN], y[FMT_NUMLEN], r[FMT_NUMLEN];
	double k, kL;
	size_t i;
	int j;

	text = lawtext_format(l, 4);
	buf_printf(b, "## Steer law\n\n");
	buf_printf(b, "`law %s`", text);
	if ((lk = law_entry_of(l->kind)) != NULL)
		buf_printf(b, ": %s", lk->text);
	buf_printf(b, ".  The rear wheels steer delta_r = k delta_f, "
	    "(20).\n\n");
	free(text);

	if (lk != NULL && lk->points == LAW_PTS_SPEED) {
		buf_printf(b, "Its table, interpolated by a monotone cubic "
		    "and held beyond its ends:\n\n");
		buf_printf(b, "| u [m/s] | k |\n|---:|---:|\n");
		for (j = 0; j < l->n && j < LAW_TABLE_MAX; j++)
			buf_printf(b, "| %s | %s |\n", fmt_num(x, l->x[j]),
			    fmt_num(y, l->y[j]));
		buf_printf(b, "\n");
	}
	if (lk != NULL && lk->points == LAW_PTS_STEER) {
		buf_printf(b, "Its table of rear against front steer angle, "
		    "odd in the front angle:\n\n");
		buf_printf(b, "| front [deg] | rear [deg] | ratio |\n"
		    "|---:|---:|---:|\n");
		for (j = 0; j < l->n && j < LAW_TABLE_MAX; j++) {
			if (l->x[j] != 0)
				fmt_num(r, l->y[j] / l->x[j]);
			else
				snprintf(r, sizeof r, "-");
			buf_printf(b, "| %s | %s | %s |\n",
			    fmt_num(x, l->x[j] / MDL_DEG),
			    fmt_num(y, l->y[j] / MDL_DEG), r);
		}
		buf_printf(b, "\n");
	}
	if (law_speed_dependent(l)) {
		buf_printf(b, "The ratio it gives at df = %s deg:\n\n",
		    fmt_num(x, s->df / MDL_DEG));
		buf_printf(b, "| u [m/s] | k | k_L |\n|---:|---:|---:|\n");
		for (i = 0; i < sizeof report_speeds / sizeof report_speeds[0];
		    i++) {
			if (law_ratio(l, &s->veh, report_speeds[i], s->df, &k,
			    &kL, &why) != 0)
				buf_printf(b, "| %s | none (%s) | |\n",
				    fmt_num(x, report_speeds[i]), why);
			else
				buf_printf(b, "| %s | %s | %s |\n",
				    fmt_num(x, report_speeds[i]),
				    fmt_num(y, k), fmt_num(r, kL));
		}
		buf_printf(b, "\n");
	}
}

/* Every readout, as show prints it, with its equation. */
static void
rep_readouts(struct buf *b, const struct session *s)
{
	const struct readout *r;
	char *v;

	buf_printf(b, "## Readouts\n\n");
	if (!s->ro_ok)
		buf_printf(b, "The model gives no readouts in this state: "
		    "%s.\n\n", s->ro_why);
	buf_printf(b, "| Readout | Name | Value | Paper |\n"
	    "|---|---|---|---|\n");
	for (r = readout_table; r->name != NULL; r++) {
		v = readout_format(r, s);
		buf_printf(b, "| ");
		rep_cell(b, r->label);
		buf_printf(b, " | `%s` | ", r->name);
		rep_cell(b, v);
		buf_printf(b, " | %s |\n", *r->eq != '\0' ? r->eq : "-");
		free(v);
	}
	buf_printf(b, "\n");
}

/* The step response, drawn by the step command on a copy of s. */
static void
rep_step(struct buf *b, const struct session *s)
{
	static const char *const argv0[] = { "step", "all", "--ascii",
	    "--size", REPORT_PLOT_SIZE, NULL };
	struct session copy;
	struct buf plot = { NULL, 0, 0 };
	struct out o;
	char *argv[6], *cause = NULL;
	int i;

	for (i = 0; i < 6; i++)
		argv[i] = (char *)(uintptr_t)argv0[i];
	copy = *s;
	copy.last = NULL;
	memset(&o, 0, sizeof o);
	o.write = buf_write;
	o.ctx = &plot;
	o.ascii = 1;
	o.width = 72;

	buf_printf(b, "## Step response\n\n");
	buf_printf(b, "The exact response of (7) to a front steer step of "
	    "df at the speed u, with the metrics of each curve (as in "
	    "Figures 7 to 9):\n\n");
	if (cmd_run(&copy, 5, argv, &o, &cause) != CMD_OK) {
		buf_printf(b, "No step response: ");
		rep_cell(b, cause != NULL ? cause : "the step failed");
		buf_printf(b, ".\n\n");
	}
	if (plot.len > 0) {
		buf_printf(b, "```text\n");
		buf_add(b, plot.p, plot.len);
		if (plot.p[plot.len - 1] != '\n')
			buf_printf(b, "\n");
		buf_printf(b, "```\n\n");
	}
	free(cause);
	free(plot.p);
	dataset_free(copy.last);
}

/* One step's state and checks, as "3 done (++-)". */
static void
rep_step_state(struct buf *b, int i, const struct progress_step *st)
{
	static const char *const names[] = { "-", "ran", "done", "error" };

	buf_printf(b, "%d %s", i + 1, names[st->state]);
	if (st->results[0] != '\0')
		buf_printf(b, " (%s)", st->results);
}

/* The student's predictions and answers to the lessons' questions. */
static void
rep_answers(struct buf *b, const struct progress *p)
{
	static const char *const results[] = {
		"predicted", "right", "not yet right", "solution shown"
	};
	const struct progress_answer *a;
	enum progress_result fr;
	char v[FMT_NUMLEN], first[48];
	int i, j, ft, any = 0;

	for (i = 0; i < p->n; i++) {
		for (j = 0; j < p->lesson[i].nanswers; j++) {
			a = &p->lesson[i].answer[j];
			if (!any)
				buf_printf(b, "\nPredictions and answers (tries "
				    "over every play of the lesson; the first "
				    "play's tries and result; the last answer "
				    "as typed, and in SI units):\n\n"
				    "| Lesson | Step | Question | Kind | Tries "
				    "| Plays | First play | Result | Last answer "
				    "| In SI |\n"
				    "|---|---:|---|---|---:|---:|---|---|---:|"
				    "---:|\n");
			any = 1;
			ft = progress_first(a, &fr);
			snprintf(first, sizeof first, "%s, %d %s", results[fr],
			    ft, ft == 1 ? "try" : "tries");
			buf_printf(b, "| %s%s | %d | %s | %s | %d | %d | %s | "
			    "%s | %s%s%s | %s |\n", p->lesson[i].name,
			    p->lesson[i].old ? " (earlier version)" : "",
			    a->step + 1,
			    a->name, a->ask ? "question" : "prediction",
			    a->tries, a->plays, first, results[a->result],
			    a->typed[0] != '\0' ? a->typed : "-",
			    a->unit[0] != '\0' ? " " : "", a->unit,
			    fmt_num_plain(v, a->value, 6));
		}
	}
}

/* The lesson progress p, or why it could not be read. */
static void
rep_progress(struct buf *b, const struct progress *p, const char *problem)
{
	struct progress_sum sum;
	const struct progress_lesson *l;
	const char *r;
	char t[32];
	int i, j, first, capped;

	buf_printf(b, "## Lesson progress\n\n");
	if (problem != NULL) {
		buf_printf(b, "The progress file cannot be read: ");
		rep_cell(b, problem);
		buf_printf(b, ".\n\n");
	}
	if (p->n == 0) {
		buf_printf(b, "No lesson has been played yet.\n");
		return;
	}
	buf_printf(b, "Per step: done, ran (a task not yet done) or error, "
	    "and its checks as last played, + passed and - failed.  The time "
	    "runs from the lesson's start to its last step done, each step "
	    "counted at most %d min.\n\n", PROGRESS_STEP_CAP / 60);
	buf_printf(b, "| Lesson | Steps done | Checks passed | Checks "
	    "failed | Hints asked | Time | Steps |\n"
	    "|---|---:|---:|---:|---:|---:|---|\n");
	for (i = 0; i < p->n; i++) {
		l = &p->lesson[i];
		memset(&sum, 0, sizeof sum);
		for (j = 0; j < l->nsteps; j++) {
			sum.done += l->step[j].state == PROGRESS_DONE;
			sum.hints += l->step[j].hints;
			for (r = l->step[j].results; *r != '\0'; r++)
				*r == '+' ? sum.passed++ : sum.failed++;
		}
		buf_printf(b, "| %s%s | %d of %d | %d | %d | %d | %s | ",
		    l->name, l->old ? " (earlier version)" : "", sum.done,
		    l->nsteps, sum.passed, sum.failed, sum.hints,
		    progress_duration(t, sizeof t,
		    (double)progress_times(l, NULL, &capped)));
		first = 1;
		for (j = 0; j < l->nsteps; j++) {
			if (l->step[j].state == PROGRESS_NONE)
				continue;
			if (!first)
				buf_printf(b, ", ");
			rep_step_state(b, j, &l->step[j]);
			first = 0;
		}
		buf_printf(b, " |\n");
	}
	rep_answers(b, p);
}

/* The report of s with the lesson progress p (problem: why none). */
static char *
rep_format(const struct session *s, const struct progress *p,
    const char *problem)
{
	struct buf b = { NULL, 0, 0 };

	rep_head(&b, s);
	rep_params(&b, s);
	rep_law(&b, s);
	rep_readouts(&b, s);
	rep_step(&b, s);
	rep_progress(&b, p, problem);
	return (b.p);
}

/* The report of s as Markdown; allocated.  s is not changed. */
static char *
report_format(const struct session *s)
{
	struct progress p;
	char *problem, *text;

	progress_get(s, &p, &problem);
	text = rep_format(s, &p, problem);
	free(problem);
	progress_free(&p);
	return (text);
}

char *
report_format_progress(const struct session *s, const struct progress *p)
{
	return (rep_format(s, p, NULL));
}

int
report_write(const struct session *s, const char *path, char **cause)
{
	char *text;
	int rv;

	if (policy_check_write(s, path, cause) != 0)
		return (-1);
	text = report_format(s);
	rv = statefile_write_atomic(path, text, strlen(text), cause);
	free(text);
	return (rv);
}
