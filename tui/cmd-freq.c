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

static enum cmd_retval	cmd_freq_exec(struct session *, int, char **,
			    struct out *, char **);

const struct cmd_entry cmd_freq_entry = {
	"freq", NULL, 0, -1,
	"[F | FROM TO [N]] [Hz] [--vs LAW]... [--size WxH] [--ascii] "
	"[--no-plot] [--title TEXT]",
	"gain and phase of r/df and Ay/df at one frequency or over a band",
	cmd_freq_exec
};

/* The columns kept for each law. */
static const struct {
	const char	*name;
	const char	*unit;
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

/* Print the table of one law. */
static void
freq_table(struct out *out, const struct dataset *ds, size_t c0)
{
	char b[FREQ_NCOL + 1][FMT_NUMLEN], unit[16];
	size_t i;
	int j;

	out_printf(out, "%10s", "f");
	for (j = 0; j < FREQ_NCOL; j++)
		out_printf(out, "%11s", freq_cols[j].name);
	out_printf(out, "\n%10s", "[Hz]");
	for (j = 0; j < FREQ_NCOL; j++) {
		snprintf(unit, sizeof unit, "[%s]", freq_cols[j].unit);
		out_printf(out, "%11s", unit);
	}
	out_printf(out, "\n");
	for (i = 0; i < ds->n; i++) {
		fmt_num(b[0], ds->col[ds->xcol].v[i]);
		for (j = 0; j < FREQ_NCOL; j++)
			fmt_num(b[j + 1], ds->col[c0 + (size_t)j].v[i]);
		out_printf(out, "%10s%11s%11s%11s%11s%11s%11s\n", b[0], b[1],
		    b[2], b[3], b[4], b[5], b[6]);
	}
}

/*
 * Say when a law leaves the car unstable at the session's speed: the
 * transfer function still has a value at s = j 2 pi f, but a sinusoidal
 * steer gives no steady oscillation to measure it on, since the free
 * response grows.
 */
static void
freq_unstable(struct out *out, const struct session *s,
    const struct law *law, const char *lawname)
{
	struct mdl_readouts ro;
	const char *why;
	char b1[FMT_NUMLEN], b2[FMT_NUMLEN];
	double re;

	if (mdl_update(&s->veh, law, s->u, s->df, &ro, &why) != 0 ||
	    ro.stable)
		return;
	re = fmax(ro.eig_re[0], ro.eig_re[1]);
	out_printf(out, "  note: law %s is unstable at u = %s m/s", lawname,
	    fmt_num(b1, s->u));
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

/* Compute, print and keep a frequency response. */
static enum cmd_retval
cmd_freq_exec(struct session *s, int argc, char **argv, struct out *out,
    char **cause)
{
	struct calc_opts o;
	struct freq_point fp;
	struct dataset *ds;
	const struct unit *un = NULL;
	const char *why;
	char title[256], name[96], label[96], b1[FMT_NUMLEN], b2[FMT_NUMLEN],
	    b3[FMT_NUMLEN];
	double lo = FREQ_LO, hi = FREQ_HI, f, *fv;
	size_t i, c0[DATASET_MAX_LAWS];
	int npos, n = FREQ_N, j, l, lw, pg, pp;

	if (calc_parse(s, argc, argv, CALC_OPT_PLOT | CALC_OPT_VS, &o,
	    cause) != 0)
		return (CMD_ERROR);
	npos = o.npos;
	if (npos > 0 && (un = units_find(UNIT_FREQ, o.pos[npos - 1])) != NULL)
		npos--;
	if (npos > 3) {
		xasprintf(cause, "too many arguments; usage: %s %s",
		    cmd_freq_entry.name, cmd_freq_entry.usage);
		goto fail;
	}
	if (npos >= 1 && calc_number(o.pos[0], &lo, npos == 1 ? "F" :
	    "FROM", cause) != 0)
		goto fail;
	if (npos >= 2 && calc_number(o.pos[1], &hi, "TO", cause) != 0)
		goto fail;
	if (npos == 3 && (n = calc_count(o.pos[2], 2, FREQ_NMAX, "N",
	    cause)) < 0)
		goto fail;
	if (un != NULL && npos >= 1) {
		lo *= un->si;
		hi *= un->si;
	}
	if (npos == 1) {
		hi = lo;
		n = 1;
	}
	if (!(lo > 0 && lo <= FREQ_FMAX && hi > 0 && hi <= FREQ_FMAX)) {
		xasprintf(cause, "frequencies must be above 0 and at most %g Hz "
		    "(got %s)", FREQ_FMAX, fmt_num(b1, lo > 0 && lo <= FREQ_FMAX ?
		    hi : lo));
		goto fail;
	}
	if (n > 1 && !(lo < hi)) {
		xasprintf(cause, "FROM must be below TO (got %s to %s Hz)",
		    fmt_num(b1, lo), fmt_num(b2, hi));
		goto fail;
	}

	if (n == 1)
		snprintf(title, sizeof title, "frequency response at %s Hz: "
		    "law %s, u = %s m/s", fmt_num(b1, lo), o.lawname[0],
		    fmt_num(b2, s->u));
	else
		snprintf(title, sizeof title, "frequency response, %s to %s Hz:"
		    " law %s, u = %s m/s", fmt_num(b1, lo), fmt_num(b2, hi),
		    o.lawname[0], fmt_num(b3, s->u));
	ds = dataset_new(DATASET_FREQ, (size_t)n, s, title);
	ds->xcol = dataset_add(ds, "f", "Hz", "f");
	fv = dataset_col(ds, ds->xcol);
	for (l = 0; l < o.nlaw; l++) {
		c0[l] = ds->ncol;
		for (j = 0; j < FREQ_NCOL; j++) {
			calc_colname(name, sizeof name, freq_cols[j].name,
			    l == 0 ? NULL : o.lawname[l]);
			snprintf(label, sizeof label, "%s/df %s",
			    j < 3 ? "r" : "Ay", o.lawname[l]);
			dataset_add(ds, name, freq_cols[j].unit, label);
		}
	}
	for (i = 0; i < (size_t)n; i++) {
		f = n == 1 ? lo : lo * pow(hi / lo, (double)i / (n - 1));
		fv[i] = f;
		for (l = 0; l < o.nlaw; l++) {
			if (freq_at(&s->veh, &o.law[l], s->u, s->df, f, &fp,
			    &why) != 0) {
				xasprintf(cause, "law %s at %s Hz: %s",
				    o.lawname[l], fmt_num(b1, f), why);
				dataset_free(ds);
				goto fail;
			}
			freq_store(ds, c0[l], i, &fp);
		}
	}
	for (l = 0; l < o.nlaw; l++) {
		freq_unwrap(ds->col[c0[l] + 2].v, ds->n);
		freq_unwrap(ds->col[c0[l] + 5].v, ds->n);
	}
	pg = dataset_add_panel(ds, "gain [dB]", 1);
	pp = dataset_add_panel(ds, "phase [deg]", 1);
	for (l = 0; l < o.nlaw; l++) {
		dataset_panel_add(ds, pg, c0[l] + 1);
		dataset_panel_add(ds, pg, c0[l] + 4);
		dataset_panel_add(ds, pp, c0[l] + 2);
		dataset_panel_add(ds, pp, c0[l] + 5);
	}

	out_printf(out, "%s\n", title);
	for (l = 0; l < o.nlaw; l++)
		freq_unstable(out, s, &o.law[l], o.lawname[l]);
	if (n == 1) {
		/* 76 columns, more only for a law name over 18 characters */
		for (l = 0, lw = 18; l < o.nlaw; l++)
			if ((int)strlen(o.lawname[l]) > lw)
				lw = (int)strlen(o.lawname[l]);
		out_printf(out, "  %-*s %9s %7s %9s %9s %7s %9s\n", lw, "law",
		    "r/df", "r/df", "r phase", "Ay/df", "Ay/df", "Ay phase");
		out_printf(out, "  %-*s %9s %7s %9s %9s %7s %9s\n", lw, "",
		    "[1/s]", "[dB]", "[deg]", "[g/deg]", "[dB]", "[deg]");
		for (l = 0; l < o.nlaw; l++) {
			char c[FREQ_NCOL][FMT_NUMLEN];

			for (j = 0; j < FREQ_NCOL; j++)
				fmt_num(c[j], ds->col[c0[l] + (size_t)j].v[0]);
			out_printf(out, "  %-*s %9s %7s %9s %9s %7s %9s\n",
			    lw, o.lawname[l], c[0], c[1], c[2], c[3], c[4],
			    c[5]);
		}
		out_printf(out, "  phase below 0 is a lag behind the steer\n");
	} else {
		for (l = 0; l < o.nlaw; l++) {
			if (o.nlaw > 1)
				out_printf(out, "law %s\n", o.lawname[l]);
			freq_table(out, ds, c0[l]);
		}
		for (j = 0; !o.noplot && j < 2; j++) {
			if (calc_plot(ds, j == 0 ? pg : pp, &o, out, NULL, 0,
			    j == 0 ? "gain: dB of r/df [1/s] and Ay/df [g/deg]"
			    : "phase below 0 is a lag behind the steer",
			    cause) != 0) {
				dataset_free(ds);
				goto fail;
			}
		}
	}
	dataset_retitle(ds, o.title);
	dataset_keep(s, ds);
	calc_opts_free(&o);
	return (CMD_OK);
fail:
	calc_opts_free(&o);
	return (CMD_ERROR);
}
