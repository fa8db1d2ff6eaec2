/*
 * cmd-locus.c -- locus: the poles of the car under the law (and --vs
 * laws) against speed, as a table (u, both poles, wn, zeta, stable) and
 * as the root locus plotted in the complex plane, with u_char and
 * u_crit and the poles there.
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
#include "locus.h"
#include "util.h"

#define LOCUS_HEIGHT	20	/* default plot height [rows] */

static enum cmd_retval cmd_locus_exec(struct session *, int, char **,
			    struct out *, char **);

const struct cmd_entry cmd_locus_entry = {
	.name = "locus",
	.alias = NULL,
	.lower = 0,
	.upper = -1,
	.usage = "[U0 U1 [N]] [--vs LAW]... [--size WxH] [--ascii] "
	    "[--no-plot] [--ylim LO HI] [--title TEXT]",
	.help = "the poles against speed: the root locus, 1 to 60 m/s unless "
	    "given",
	.exec = cmd_locus_exec
};

/* Read U0 U1 [N] [m/s]. */
static int
locus_args(const struct calc_opts *o, double *u0, double *u1, int *n,
    char **cause)
{
	char b1[FMT_NUMLEN], b2[FMT_NUMLEN];
	const char *why;

	*u0 = LCS_U0;
	*u1 = LCS_U1;
	*n = LCS_N;
	if (o->npos == 1 || o->npos > 3) {
		xasprintf(cause, "expected no speeds, or U0 U1 and an optional "
		    "N; usage: %s %s", cmd_locus_entry.name,
		    cmd_locus_entry.usage);
		return (-1);
	}
	if (o->npos == 0)
		return (0);
	if (calc_number(o->pos[0], u0, "locus U0", cause) != 0 ||
	    calc_number(o->pos[1], u1, "locus U1", cause) != 0 ||
	    (o->npos == 3 && (*n = calc_count(o->pos[2], 2, LOCUS_MAX,
	    "locus N", cause)) < 0))
		return (-1);
	if (veh_validate_speed(*u0, &why) != 0) {
		xasprintf(cause, "locus U0 = %s m/s: %s", fmt_num(b1, *u0), why);
		return (-1);
	}
	if (!(*u1 > *u0) || !isfinite(*u1)) {
		xasprintf(cause, "locus U1 must be above U0 (got %s to %s m/s)",
		    fmt_num(b1, *u0), fmt_num(b2, *u1));
		return (-1);
	}
	return (0);
}

/* Print one law's table, then u_char, u_crit and the lag's pole. */
static void
locus_table(struct out *out, const struct lcs_set *set, int j,
    const char *kind)
{
	const struct lcs_run *r = &set->run[j];
	char b1[FMT_NUMLEN], b2[FMT_NUMLEN], b3[FMT_NUMLEN], p0[64], p1[64];
	int i;

	if (set->nlaw > 1)
		out_printf(out, "%s%s %s:\n", j > 0 ? "\n" : "", kind,
		    r->lawname);
	/* 67 columns: the table fits a lesson's pop-up at 80x24 */
	out_printf(out, "%6s %17s %17s %8s %8s %6s\n", "u", "lambda1",
	    "lambda2", "wn", "zeta", "stable");
	out_printf(out, "%6s %17s %17s %8s %8s\n", "[m/s]", "[1/s]",
	    "[1/s]", "[rad/s]", "[-]");
	for (i = 0; i < set->n; i++) {
		const struct mdl_poles *p = &r->p[i];

		lcs_pole_text(p, 0, p0, sizeof p0);
		lcs_pole_text(p, 1, p1, sizeof p1);
		out_printf(out, "%6s %17s %17s %8s %8s %6s\n",
		    fmt_num(b1, p->u), p0, p1,
		    p->wn.none == NULL ? fmt_num(b2, p->wn.value) : "none",
		    p->zeta.none == NULL ? fmt_num(b3, p->zeta.value) :
		    "none", p->stable ? "yes" : "no");
	}
	if (r->p[0].wn.none != NULL || r->p[set->n - 1].wn.none != NULL)
		out_printf(out, "  wn, zeta none: %s\n", r->p[0].wn.none !=
		    NULL ? r->p[0].wn.none : r->p[set->n - 1].wn.none);
	if (r->uchar.none == NULL) {
		lcs_pole_text(&r->at_uchar, 0, p0, sizeof p0);
		out_printf(out, "u_char = %s m/s: poles %s%s there\n",
		    fmt_num(b1, r->uchar.value), p0,
		    r->at_uchar.im[0] != 0 ? " and conjugate" : "");
	} else
		out_printf(out, "u_char = none (%s)\n", r->uchar.none);
	if (r->ucrit.none == NULL && r->at_ucrit.im[0] != 0) {
		lcs_pole_text(&r->at_ucrit, 0, p0, sizeof p0);
		out_printf(out, "u_crit = %s m/s: the pair crosses into the "
		    "right half plane there (%s and conjugate)\n",
		    fmt_num(b1, r->ucrit.value), p0);
	} else if (r->ucrit.none == NULL) {
		/* the other pole: the one that crosses is 0 there */
		lcs_pole_text(&r->at_ucrit, 1, p1, sizeof p1);
		out_printf(out, "u_crit = %s m/s: a real pole crosses 0 there "
		    "(the other is at %s)\n", fmt_num(b1, r->ucrit.value), p1);
	}
	else
		out_printf(out, "u_crit = none (%s)\n", r->ucrit.none);
	if (r->p[0].n == 3)
		out_printf(out, "the lag's pole: %s 1/s at every speed\n",
		    fmt_num(b1, r->p[0].re[2]));
}

/* The dataset of a locus, for export: every law's poles, wn, zeta. */
static struct dataset *
locus_dataset(const struct session *s, const struct lcs_set *set,
    const char *title)
{
	static const struct {
		const char *name, *unit;
	} cols[] = {
		{ "re1", "1/s" }, { "im1", "1/s" }, { "re2", "1/s" },
		{ "im2", "1/s" }, { "wn", "rad/s" }, { "zeta", "-" },
		{ "stable", "-" }, { "lag_pole", "1/s" }
	};
	struct dataset *ds;
	char name[96];
	size_t i, c0;
	int j, k, p;

	ds = dataset_new(DATASET_LOCUS, (size_t)set->n, s, title);
	ds->xcol = dataset_add(ds, "u", "m/s", "u");
	for (i = 0; i < ds->n; i++)
		ds->col[ds->xcol].v[i] = set->run[0].p[i].u;
	for (j = 0; j < set->nlaw; j++) {
		const struct lcs_run *r = &set->run[j];

		c0 = ds->ncol;
		for (k = 0; k < 8; k++) {
			calc_colname(name, sizeof name, cols[k].name,
			    j == 0 ? NULL : r->lawname);
			dataset_add(ds, name, cols[k].unit, r->lawname);
		}
		for (i = 0; i < ds->n; i++) {
			const struct mdl_poles *q = &r->p[i];

			ds->col[c0].v[i] = q->re[0];
			ds->col[c0 + 1].v[i] = q->im[0];
			ds->col[c0 + 2].v[i] = q->re[1];
			ds->col[c0 + 3].v[i] = q->im[1];
			ds->col[c0 + 4].v[i] = q->wn.none == NULL ?
			    q->wn.value : NAN;
			ds->col[c0 + 5].v[i] = q->zeta.none == NULL ?
			    q->zeta.value : NAN;
			ds->col[c0 + 6].v[i] = q->stable;
			ds->col[c0 + 7].v[i] = q->n == 3 ? q->re[2] : NAN;
		}
		/* the upper branch in the complex plane, for a plotting tool */
		if (ds->npanel < DATASET_MAX_PANELS) {
			p = dataset_add_panel(ds, "Im [1/s]", 0);
			ds->panel[p].xcol = (int)c0;
			dataset_panel_add(ds, p, c0 + 1);
		}
	}
	return (ds);
}

/* Compute, print and keep a locus. */
static enum cmd_retval
cmd_locus_exec(struct session *s, int argc, char **argv, struct out *out,
    char **cause)
{
	struct calc_opts o;
	struct lcs_set set;
	struct plot_grid g;
	struct dataset *ds;
	char title[256], b1[FMT_NUMLEN], b2[FMT_NUMLEN];
	double u0, u1, ylim[2];
	int n, j, w, h;

	if (calc_parse(s, argc, argv, CALC_OPT_PLOT | CALC_OPT_VS |
	    CALC_OPT_CARS, &o, cause) != 0)
		return (CMD_ERROR);
	if (o.nylim > 1) {
		xasprintf(cause, "--ylim: locus draws one plot; give it once");
		calc_opts_free(&o);
		return (CMD_ERROR);
	}
	if (locus_args(&o, &u0, &u1, &n, cause) != 0 ||
	    lcs_compute(&set, &s->veh, u0, u1, n, s->df, o.nlaw, o.law,
	    o.lawname, o.veh, cause) != 0) {
		calc_opts_free(&o);
		return (CMD_ERROR);
	}
	snprintf(title, sizeof title, "locus: law %s, u from %s to %s m/s, %d "
	    "speeds", o.lawname[0], fmt_num(b1, u0), fmt_num(b2, u1), n);
	out_printf(out, "%s\n", title);
	for (j = 0; j < set.nlaw; j++)
		locus_table(out, &set, j, calc_row_kind(&o, j));
	if (!o.noplot) {
		calc_size(&o, out, LOCUS_HEIGHT, &w, &h);
		ylim[0] = o.ylo[0];
		ylim[1] = o.yhi[0];
		if (lcs_plot(&set, w, h, o.ascii || out->ascii, o.title, s->u,
		    o.nylim > 0 ? ylim : NULL, &g, cause) != 0) {
			lcs_free(&set);
			calc_opts_free(&o);
			return (CMD_ERROR);
		}
		calc_print_grid(out, &g);
	}
	ds = locus_dataset(s, &set, title);
	lcs_free(&set);
	return (calc_finish(s, ds, -1, &o, out, cause));
}
