/*
 * cmd-step.c -- step: the step response to a front steer step of df at
 * the current speed, for the session's law and any --vs laws, as text
 * plots with the metrics of each curve (the paper's Figures 7 and 9):
 * the exact response of (7) on the linear tyre, the integrated
 * nonlinear car on the saturating one (nl_step_run()).
 */

#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"

#include "cmd.h"
#include "dataset.h"
#include "fmt.h"
#include "util.h"

#define STEP_N		2501	/* samples over the time window */
#define STEP_T		2.5	/* default window [s], as in the paper */

static enum cmd_retval cmd_step_exec(struct session *, int, char **,
			    struct out *, char **);

const struct cmd_entry cmd_step_entry = {
	.name = "step",
	.alias = NULL,
	.lower = 0,
	.upper = -1,
	.usage = "[r|Ay|beta|all] [--vs LAW]... [--time T] [--size WxH] "
	    "[--ascii] [--no-plot] [--ylim LO HI] [--title TEXT]",
	.help = "plot the step response at the current speed and df, with metrics",
	.exec = cmd_step_exec,
	.complete = { CMD_C_WORDS },
	.words = "r Ay beta all"
};

/* One output of the response: its name, unit and scale from SI. */
struct step_var {
	const char *name;	/* column and selector name */
	const char *what;	/* words for the heading */
	const char *unit;
	double scale;	/* display unit per SI unit */
	enum resp_var rv;
};

static const struct step_var step_vars[] = {
	{ "r", "yaw rate", "deg/s", 1 / MDL_DEG, RESP_R },
	{ "Ay", "lateral acceleration", "g", 1 / MDL_G, RESP_AY },
	{ "beta", "sideslip", "deg", 1 / MDL_DEG, RESP_BETA },
};

/* Which outputs a selector names: a bit per step_vars entry, 0 if none. */
static int
step_select(const char *s)
{
	if (strcmp(s, "r") == 0 || strcmp(s, "yaw") == 0)
		return (1);
	if (strcmp(s, "Ay") == 0 || strcmp(s, "ay") == 0)
		return (2);
	if (strcmp(s, "beta") == 0 || strcmp(s, "b") == 0)
		return (4);
	if (strcmp(s, "all") == 0)
		return (7);
	return (0);
}

/* Print a metric, or none with the reason. */
static void
step_cell(struct out *out, const struct mdl_opt *m, double scale,
    int width)
{
	char buf[FMT_NUMLEN];

	if (m->none != NULL)
		out_printf(out, "%*s", width, "none");
	else
		out_printf(out, "%*s", width,
		    fmt_num(buf, m->value * scale));
}

/* Print the metrics of one output for every law. */
static void
step_metrics(struct out *out, const struct step_var *v,
    const struct calc_opts *o, const struct resp_metrics *m)
{
	const char *names[] = { "steady state", "t90", "peak time", "peak",
	    "overshoot" };
	char unit[32];
	int i, j, w;

	out_printf(out, "%s %s: steady state, time to 90%% of it, first peak, "
	    "overshoot\n", v->what, v->name);
	for (i = 0, w = 12; i < o->nlaw; i++) {
		if ((int)strlen(o->lawname[i]) + 1 > w)
			w = (int)strlen(o->lawname[i]) + 1;
	}
	/* "law or car" fits the 12 columns: no law is pinned car or file */
	out_printf(out, "  %-*s%10s%10s%11s%10s%11s\n", w, calc_rows_head(o),
	    "steady", "t90", "peak at", "peak", "overshoot");
	snprintf(unit, sizeof unit, "[%s]", v->unit);
	out_printf(out, "  %-*s%10s%10s%11s%10s%11s\n", w, "", unit, "[s]",
	    "[s]", unit, "[%]");
	for (i = 0; i < o->nlaw; i++) {
		out_printf(out, "  %-*s", w, o->lawname[i]);
		step_cell(out, &m[i].ss, v->scale, 10);
		step_cell(out, &m[i].t90, 1, 10);
		step_cell(out, &m[i].tpeak, 1, 11);
		step_cell(out, &m[i].peak, v->scale, 10);
		step_cell(out, &m[i].overshoot, 100, 11);
		out_printf(out, "\n");
	}
	for (i = 0; i < o->nlaw; i++) {
		const struct mdl_opt *f[5] = { &m[i].ss, &m[i].t90,
		    &m[i].tpeak, &m[i].peak, &m[i].overshoot };

		for (j = 0; j < 5; j++) {
			if (f[j]->none == NULL)
				continue;
			/* One line per reason: the first metric it hides. */
			if (j > 0 && f[j - 1]->none != NULL &&
			    strcmp(f[j - 1]->none, f[j]->none) == 0)
				continue;
			out_printf(out, "  %s: %s: none (%s)\n", o->lawname[i],
			    names[j], f[j]->none);
		}
	}
}

/* One law's response: its samples of each output (SI) and metrics. */
struct step_run {
	double *y[3];		/* by enum resp_var */
	struct nl_step st;
};

/* The level beyond which unbounded curves are clipped in the plot. */
static double
step_clip(const struct step_run *R, int nlaw, double *const *y, size_t n)
{
	double m = 0, early = 0;
	size_t i;
	int j, unstable = 0;

	for (j = 0; j < nlaw; j++) {
		if (!R[j].st.bounded) {
			unstable = 1;
			for (i = 0; i < n / 10; i++)
				early = fmax(early, fabs(y[j][i]));
			continue;
		}
		for (i = 0; i < n; i++)
			m = fmax(m, fabs(y[j][i]));
	}
	if (!unstable)
		return (0);
	return (m > 0 ? 3 * m : 10 * early);
}

/*
 * Add to ds the panel of variable v for each law of o (responses R),
 * plot it unless o says not and print its metrics; 0, or -1 with
 * *cause allocated.
 */
static int
step_panel(struct dataset *ds, const struct step_var *v, struct calc_opts *o,
    const struct step_run *R, struct out *out, char **cause)
{
	struct resp_metrics m[DATASET_MAX_LAWS];
	char ylabel[64], name[96], note[160];
	double *y[DATASET_MAX_LAWS], hl[PLOT_MAX_HLINES];
	size_t i, col0;
	int j, p, nhl, nunst;

	snprintf(ylabel, sizeof ylabel, "%s [%s]", v->name, v->unit);
	p = dataset_add_panel(ds, ylabel, 0);
	col0 = ds->ncol;
	for (j = 0; j < o->nlaw; j++) {
		calc_colname(name, sizeof name, v->name,
		    j == 0 ? NULL : o->lawname[j]);
		dataset_panel_add(ds, p,
		    dataset_add(ds, name, v->unit, o->lawname[j]));
	}
	nhl = nunst = 0;
	for (j = 0; j < o->nlaw; j++) {
		y[j] = dataset_col(ds, col0 + (size_t)j);
		for (i = 0; i < STEP_N; i++)
			y[j][i] = R[j].y[v->rv][i] * v->scale;
		m[j] = R[j].st.m[v->rv];
		if (m[j].ss.none == NULL && nhl < PLOT_MAX_HLINES)
			hl[nhl++] = m[j].ss.value * v->scale;
		if (!R[j].st.bounded)
			nunst++;
	}
	ds->panel[p].clip = step_clip(R, o->nlaw, y, STEP_N);
	if (nunst > 0)
		snprintf(note, sizeof note, "unstable: no steady state, "
		    "clipped");
	else
		snprintf(note, sizeof note, "dashed: steady state");
	if (!o->noplot && calc_plot(ds, p, o, out, hl, nhl, note,
	    cause) != 0)
		return (-1);
	step_metrics(out, v, o, m);
	return (0);
}

/* Free the samples of the runs. */
static void
step_runs_free(struct step_run *R, int nlaw)
{
	int j, k;

	for (j = 0; j < nlaw; j++)
		for (k = 0; k < 3; k++)
			free(R[j].y[k]);
}

/* Compute, print and keep the step response. */
static enum cmd_retval
cmd_step_exec(struct session *s, int argc, char **argv, struct out *out,
    char **cause)
{
	struct calc_opts o;
	struct step_run R[DATASET_MAX_LAWS];
	struct dataset *ds;
	const char *why;
	char title[256], tt[64], b1[FMT_NUMLEN], b2[FMT_NUMLEN];
	double T, dt, *t;
	size_t i;
	int sel, j, k;

	if (calc_parse(s, argc, argv, CALC_OPT_PLOT | CALC_OPT_VS |
	    CALC_OPT_TIME | CALC_OPT_CARS, &o, cause) != 0)
		return (CMD_ERROR);
	sel = 1;
	if (o.npos > 1) {
		xasprintf(cause, "too many arguments; usage: %s %s",
		    cmd_step_entry.name, cmd_step_entry.usage);
		goto fail;
	}
	if (o.npos == 1 && (sel = step_select(o.pos[0])) == 0) {
		char *q = xstrdup(o.pos[0]);

		for (i = 0; q[i] != '\0'; i++) {
			if (q[i] < 0x20 || q[i] >= 0x7f)
				q[i] = '?';
		}
		xasprintf(cause, "unknown output '%.40s'; allowed are r, Ay, "
		    "beta, all", q);
		free(q);
		goto fail;
	}
	T = o.time > 0 ? o.time : s->t_end > 0 ? s->t_end : STEP_T;
	dt = T / (STEP_N - 1);
	memset(R, 0, sizeof R);
	for (j = 0; j < o.nlaw; j++) {
		for (k = 0; k < 3; k++)
			R[j].y[k] = xcalloc(STEP_N, sizeof(double));
		if (nl_step_run(&o.veh[j], &o.tyre[j], &o.law[j], s->u, s->df,
		    dt, STEP_N, R[j].y[RESP_BETA], R[j].y[RESP_R],
		    R[j].y[RESP_AY], &R[j].st, &why) != 0) {
			xasprintf(cause, "law %s: %s", o.lawname[j], why);
			step_runs_free(R, j + 1);
			goto fail;
		}
	}

	session_tyre_text(s, tt, sizeof tt);
	snprintf(title, sizeof title, "step response: law %s%s, u = %s m/s, "
	    "df = %s deg", o.lawname[0], tt, fmt_num(b1, s->u),
	    fmt_num(b2, s->df / MDL_DEG));
	ds = dataset_new(DATASET_STEP, STEP_N, s, title);
	ds->xcol = dataset_add(ds, "t", "s", "t");
	t = dataset_col(ds, ds->xcol);
	for (i = 0; i < STEP_N; i++)
		t[i] = (double)i * dt;

	out_printf(out, "%s\n", title);
	for (k = 0; k < 3; k++) {
		if (!(sel & (1 << k)))
			continue;
		if (step_panel(ds, &step_vars[k], &o, R, out, cause) != 0) {
			dataset_free(ds);
			step_runs_free(R, o.nlaw);
			goto fail;
		}
	}
	step_runs_free(R, o.nlaw);
	return (calc_finish(s, ds, -1, &o, out, cause));
fail:
	calc_opts_free(&o);
	return (CMD_ERROR);
}
