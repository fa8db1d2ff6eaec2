/*
 * cmd-freq.c -- freq: the frequency response of yaw rate and lateral
 * acceleration to front steer, r/df and Ay/df from (7) with the law's
 * rear path, at one frequency or over a band as a table and Bode plots
 * on a logarithmic frequency axis.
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
#include "units.h"
#include "util.h"

#define FREQ_LO		0.1	/* default band [Hz] */
#define FREQ_HI		10.0
#define FREQ_N		41	/* default points, log spaced */
#define FREQ_NMAX	1000
#define FREQ_FMAX	1000.0	/* highest frequency accepted [Hz] */
#define FREQ_NCOL	6

static enum cmd_retval cmd_freq_exec(struct session *, int, char **,
			    struct out *, char **);

const struct cmd_entry cmd_freq_entry = {
	.name = "freq",
	.alias = NULL,
	.lower = 0,
	.upper = -1,
	.usage = "[F | FROM TO [N]] [Hz] [--vs LAW]... [--size WxH] [--ascii] "
	    "[--no-plot] [--ylim LO HI] [--title TEXT]",
	.help = "gain and phase of r/df and Ay/df at one frequency or over a band",
	.exec = cmd_freq_exec
};

/* The columns kept for each law. */
static const struct {
	const char *name;
	const char *unit;
} freq_cols[FREQ_NCOL] = {
	{ "r_gain", "1/s" },
	{ "r_dB", "dB" },
	{ "r_phase", "deg" },
	{ "Ay_gain", "g/deg" },
	{ "Ay_dB", "dB" },
	{ "Ay_phase", "deg" },
};

/* Fill row i of law columns c0.. from a frequency point. */
static void
freq_store(struct dataset *ds, size_t c0, size_t i,
    const struct freq_point *fp)
{
	double rg = fp->r_gain;			/* [1/s] = (deg/s)/deg */
	double ag = fp->ay_gain / MDL_G * MDL_DEG;	/* [g/deg] */

	ds->col[c0 + 0].v[i] = rg;
	ds->col[c0 + 1].v[i] = rg > 0 ? 20 * log10(rg) : NAN;
	ds->col[c0 + 2].v[i] = fp->r_phase / MDL_DEG;
	ds->col[c0 + 3].v[i] = ag;
	ds->col[c0 + 4].v[i] = ag > 0 ? 20 * log10(ag) : NAN;
	ds->col[c0 + 5].v[i] = fp->ay_phase / MDL_DEG;
}

/* Make a phase column continuous: no jumps of 360 deg between rows. */
static void
freq_unwrap(double *v, size_t n)
{
	size_t i;
	double d;

	for (i = 1; i < n; i++) {
		if (!isfinite(v[i]) || !isfinite(v[i - 1]))
			continue;
		d = v[i] - v[i - 1];
		v[i] -= 360 * floor((d + 180) / 360);
	}
}

/*
 * Print the table of one law: columns of 11 (10 for f), as export octave
 * prints it too.  Where the output is narrower (a pop-up of 72 columns),
 * a column is two wider than its longest entry instead, so that the
 * table still fits and two numbers never run together.
 */
static void
freq_table(struct out *out, const struct dataset *ds, size_t c0)
{
	char buf[FMT_NUMLEN], unit[16];
	size_t i;
	int j, n, w[FREQ_NCOL + 1];

	w[0] = 10;
	for (j = 1; j <= FREQ_NCOL; j++)
		w[j] = 11;
	if (out->width > 0 && 10 + 11 * FREQ_NCOL > out->width) {
		w[0] = 6;
		for (j = 1; j <= FREQ_NCOL; j++)
			w[j] = (int)strlen(freq_cols[j - 1].name) + 2;
		for (i = 0; i < ds->n; i++) {
			for (j = 0; j <= FREQ_NCOL; j++) {
				n = (int)strlen(fmt_num(buf, ds->col[j == 0 ?
				    ds->xcol : c0 + (size_t)j - 1].v[i])) + 2;
				if (n > w[j])
					w[j] = n < 11 ? n : 11;
			}
		}
	}
	out_printf(out, "%*s", w[0], "f");
	for (j = 0; j < FREQ_NCOL; j++)
		out_printf(out, "%*s", w[j + 1], freq_cols[j].name);
	out_printf(out, "\n%*s", w[0], "[Hz]");
	for (j = 0; j < FREQ_NCOL; j++) {
		snprintf(unit, sizeof unit, "[%s]", freq_cols[j].unit);
		out_printf(out, "%*s", w[j + 1], unit);
	}
	out_printf(out, "\n");
	for (i = 0; i < ds->n; i++) {
		out_printf(out, "%*s", w[0], fmt_num(buf,
		    ds->col[ds->xcol].v[i]));
		for (j = 0; j < FREQ_NCOL; j++)
			out_printf(out, "%*s", w[j + 1], fmt_num(buf,
			    ds->col[c0 + (size_t)j].v[i]));
		out_printf(out, "\n");
	}
}

/*
 * Say when series l of o, a law or a pinned car, is unstable at the
 * session's speed: the
 * transfer function still has a value at s = j 2 pi f, but a sinusoidal
 * steer gives no steady oscillation to measure it on, since the free
 * response grows.
 */
static void
freq_unstable(struct out *out, const struct session *s,
    const struct calc_opts *o, int l)
{
	const struct veh_params *veh = &o->veh[l];
	const struct law *law = &o->law[l];
	struct mdl_readouts ro;
	const char *why;
	char b1[FMT_NUMLEN], b2[FMT_NUMLEN];
	double re;

	if (mdl_update(veh, law, s->u, s->df, &ro, &why) != 0 ||
	    ro.stable)
		return;
	re = fmax(ro.eig_re[0], ro.eig_re[1]);
	out_printf(out, "  note: %s %s is unstable at u = %s m/s",
	    calc_row_kind(o, l), o->lawname[l], fmt_num(b1, s->u));
	if (ro.ucrit.none == NULL)
		out_printf(out, " (u_crit = %s m/s)", fmt_num(b1,
		    ro.ucrit.value));
	if (ro.eig_im[0] != 0)
		out_printf(out, ":\n  eigenvalues %s +- %sj 1/s", fmt_num(b1,
		    ro.eig_re[0]), fmt_num(b2, fabs(ro.eig_im[0])));
	else
		out_printf(out, ":\n  eigenvalues %s and %s 1/s", fmt_num(b1,
		    ro.eig_re[0]), fmt_num(b2, ro.eig_re[1]));
	out_printf(out, ", so there is no sinusoidal steady state.\n"
	    "  The gains and phases are those of the transfer function at "
	    "s = j 2 pi f,\n  but the response to a sine ");
	if (re > 0)
		out_printf(out, "grows, doubling every %s s.\n", fmt_num(b1,
		    log(2) / re));
	else
		out_printf(out, "does not settle.\n");
}

/* A frequency response: the band, and where its columns and plots are. */
struct freq_band {
	double lo, hi;				/* the band [Hz]; lo == hi: one point */
	int n;					/* points, log spaced */
	size_t c0[DATASET_MAX_LAWS];		/* first column of each law */
	int pg, pp;				/* the gain and phase panels */
	const char *none[DATASET_MAX_LAWS];	/* why a law has no k */
};

/* Read F, or FROM TO [N], and an optional frequency unit. */
static int
freq_parse(const struct calc_opts *o, struct freq_band *fb, char **cause)
{
	const struct unit *un = NULL;
	char b1[FMT_NUMLEN], b2[FMT_NUMLEN];
	int npos = o->npos;

	fb->lo = FREQ_LO;
	fb->hi = FREQ_HI;
	fb->n = FREQ_N;
	if (npos > 0 && (un = units_find(UNIT_FREQ, o->pos[npos - 1])) != NULL)
		npos--;
	if (npos > 3) {
		xasprintf(cause, "too many arguments; usage: %s %s",
		    cmd_freq_entry.name, cmd_freq_entry.usage);
		return (-1);
	}
	if (npos >= 1 && calc_number(o->pos[0], &fb->lo, npos == 1 ? "F" :
	    "FROM", cause) != 0)
		return (-1);
	if (npos >= 2 && calc_number(o->pos[1], &fb->hi, "TO", cause) != 0)
		return (-1);
	if (npos == 3 && (fb->n = calc_count(o->pos[2], 2, FREQ_NMAX, "N",
	    cause)) < 0)
		return (-1);
	if (un != NULL && npos >= 1) {
		fb->lo *= un->si;
		fb->hi *= un->si;
	}
	if (npos == 1) {
		fb->hi = fb->lo;
		fb->n = 1;
	}
	if (!(fb->lo > 0 && fb->lo <= FREQ_FMAX && fb->hi > 0 &&
	    fb->hi <= FREQ_FMAX)) {
		xasprintf(cause, "frequencies must be above 0 and at most %g Hz "
		    "(got %s)", FREQ_FMAX, fmt_num(b1, fb->lo > 0 &&
		    fb->lo <= FREQ_FMAX ? fb->hi : fb->lo));
		return (-1);
	}
	if (fb->n > 1 && !(fb->lo < fb->hi)) {
		xasprintf(cause, "FROM must be below TO (got %s to %s Hz)",
		    fmt_num(b1, fb->lo), fmt_num(b2, fb->hi));
		return (-1);
	}
	return (0);
}

/* The response's dataset: f and six columns for every law. */
static struct dataset *
freq_new(const struct session *s, const struct calc_opts *o,
    struct freq_band *fb)
{
	struct dataset *ds;
	char title[256], name[96], label[96], b1[FMT_NUMLEN], b2[FMT_NUMLEN],
	    b3[FMT_NUMLEN];
	int j, l;

	if (fb->n == 1)
		snprintf(title, sizeof title, "frequency response at %s Hz: "
		    "law %s, u = %s m/s", fmt_num(b1, fb->lo), o->lawname[0],
		    fmt_num(b2, s->u));
	else
		snprintf(title, sizeof title, "frequency response, %s to %s Hz:"
		    " law %s, u = %s m/s", fmt_num(b1, fb->lo),
		    fmt_num(b2, fb->hi), o->lawname[0], fmt_num(b3, s->u));
	ds = dataset_new(DATASET_FREQ, (size_t)fb->n, s, title);
	ds->xcol = dataset_add(ds, "f", "Hz", "f");
	for (l = 0; l < o->nlaw; l++) {
		fb->c0[l] = ds->ncol;
		for (j = 0; j < FREQ_NCOL; j++) {
			calc_colname(name, sizeof name, freq_cols[j].name,
			    l == 0 ? NULL : o->lawname[l]);
			snprintf(label, sizeof label, "%s/df %s",
			    j < 3 ? "r" : "Ay", o->lawname[l]);
			dataset_add(ds, name, freq_cols[j].unit, label);
		}
	}
	return (ds);
}

/* Compute every point for every law, and add the gain and phase panels. */
static int
freq_fill(struct dataset *ds, const struct session *s,
    const struct calc_opts *o, struct freq_band *fb, char **cause)
{
	struct freq_point fp;
	const char *why;
	char b1[FMT_NUMLEN];
	double f, *fv;
	size_t i;
	int l;

	fv = dataset_col(ds, ds->xcol);
	for (l = 0; l < o->nlaw; l++)
		fb->none[l] = NULL;
	for (i = 0; i < (size_t)fb->n; i++) {
		f = fb->n == 1 ? fb->lo : fb->lo * pow(fb->hi / fb->lo,
		    (double)i / (fb->n - 1));
		fv[i] = f;
		for (l = 0; l < o->nlaw; l++) {
			if (freq_at(&o->veh[l], &o->law[l], s->u, s->df, f, &fp,
			    &why) != 0) {
				/* a law with no k at this speed: none, go on */
				if (o->nlaw == 1) {
					xasprintf(cause, "law %s at %s Hz: %s",
					    o->lawname[l], fmt_num(b1, f), why);
					return (-1);
				}
				fb->none[l] = why;
				fp.r_gain = fp.r_phase = NAN;
				fp.ay_gain = fp.ay_phase = NAN;
			}
			freq_store(ds, fb->c0[l], i, &fp);
		}
	}
	fb->pg = dataset_add_panel(ds, "gain [dB]", 1);
	fb->pp = dataset_add_panel(ds, "phase [deg]", 1);
	for (l = 0; l < o->nlaw; l++) {
		freq_unwrap(ds->col[fb->c0[l] + 2].v, ds->n);
		freq_unwrap(ds->col[fb->c0[l] + 5].v, ds->n);
		dataset_panel_add(ds, fb->pg, fb->c0[l] + 1);
		dataset_panel_add(ds, fb->pg, fb->c0[l] + 4);
		dataset_panel_add(ds, fb->pp, fb->c0[l] + 2);
		dataset_panel_add(ds, fb->pp, fb->c0[l] + 5);
	}
	return (0);
}

/* Print the response at one frequency: a row per law. */
static void
freq_point_table(struct out *out, const struct dataset *ds,
    const struct calc_opts *o, const struct freq_band *fb)
{
	char c[FREQ_NCOL][FMT_NUMLEN];
	int j, l, lw;

	/* 76 columns, more only for a law name over 18 characters */
	for (l = 0, lw = 18; l < o->nlaw; l++)
		if ((int)strlen(o->lawname[l]) > lw)
			lw = (int)strlen(o->lawname[l]);
	out_printf(out, "  %-*s %9s %7s %9s %9s %7s %9s\n", lw,
	    calc_rows_head(o), "r/df", "r/df", "r phase", "Ay/df", "Ay/df", "Ay phase");
	out_printf(out, "  %-*s %9s %7s %9s %9s %7s %9s\n", lw, "",
	    "[1/s]", "[dB]", "[deg]", "[g/deg]", "[dB]", "[deg]");
	for (l = 0; l < o->nlaw; l++) {
		for (j = 0; j < FREQ_NCOL; j++)
			fmt_num(c[j], ds->col[fb->c0[l] + (size_t)j].v[0]);
		out_printf(out, "  %-*s %9s %7s %9s %9s %7s %9s\n",
		    lw, o->lawname[l], c[0], c[1], c[2], c[3], c[4],
		    c[5]);
	}
	out_printf(out, "  phase below 0 is a lag behind the steer\n");
}

/* Print the response: the point's row, or each law's table and plots. */
static int
freq_print(struct out *out, const struct session *s,
    const struct calc_opts *o, const struct dataset *ds,
    const struct freq_band *fb, char **cause)
{
	int j, l;

	out_printf(out, "%s\n", ds->title);
	for (l = 0; l < o->nlaw; l++) {
		if (fb->none[l] != NULL)
			out_printf(out, "  %s %s: none: %s\n",
			    calc_row_kind(o, l), o->lawname[l], fb->none[l]);
		freq_unstable(out, s, o, l);
	}
	if (fb->n == 1) {
		freq_point_table(out, ds, o, fb);
		return (0);
	}
	for (l = 0; l < o->nlaw; l++) {
		if (o->nlaw > 1)
			out_printf(out, "%s %s\n", calc_row_kind(o, l),
			    o->lawname[l]);
		freq_table(out, ds, fb->c0[l]);
	}
	for (j = 0; !o->noplot && j < 2; j++) {
		if (calc_plot(ds, j == 0 ? fb->pg : fb->pp, o, out, NULL, 0,
		    j == 0 ? "gain: dB of r/df [1/s] and Ay/df [g/deg]" :
		    "phase below 0 is a lag behind the steer", cause) != 0)
			return (-1);
	}
	return (0);
}

/* Compute, print and keep a frequency response. */
static enum cmd_retval
cmd_freq_exec(struct session *s, int argc, char **argv, struct out *out,
    char **cause)
{
	struct calc_opts o;
	struct freq_band fb;
	struct dataset *ds;

	if (calc_parse(s, argc, argv, CALC_OPT_PLOT | CALC_OPT_VS |
	    CALC_OPT_CARS, &o, cause) != 0)
		return (CMD_ERROR);
	if (freq_parse(&o, &fb, cause) != 0) {
		calc_opts_free(&o);
		return (CMD_ERROR);
	}
	ds = freq_new(s, &o, &fb);
	if (freq_fill(ds, s, &o, &fb, cause) != 0 ||
	    freq_print(out, s, &o, ds, &fb, cause) != 0) {
		dataset_free(ds);
		calc_opts_free(&o);
		return (CMD_ERROR);
	}
	return (calc_finish(s, ds, -1, &o, out, cause));
}
