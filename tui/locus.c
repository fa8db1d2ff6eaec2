/*
 * locus.c -- the root locus for the locus command and the full screen's
 * locus view: the poles of each law at evenly spaced speeds (the model's
 * mdl_locus), u_char and u_crit with the poles there, and the plot of
 * the complex plane.
 */

#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"

#include "fmt.h"
#include "locus.h"
#include "util.h"

/* Compute the loci: see locus.h. */
int
lcs_compute(struct lcs_set *set, const struct veh_params *v, double u0,
    double u1, int n, double df, int nlaw, const struct law *laws,
    char names[][LCS_LAWNAME], const struct veh_params *vehs, char **cause)
{
	struct lcs_run *r;
	const char *why;
	int j;

	memset(set, 0, sizeof *set);
	set->veh = *v;
	set->u0 = u0;
	set->u1 = u1;
	set->n = n;
	set->df = df;
	for (j = 0; j < nlaw && j < LCS_MAX_LAWS; j++) {
		r = &set->run[j];
		r->law = laws[j];
		r->veh = vehs != NULL ? vehs[j] : *v;
		snprintf(r->lawname, sizeof r->lawname, "%s", names[j]);
		r->p = xcalloc((size_t)n, sizeof *r->p);
		set->nlaw = j + 1;
		if (mdl_locus(&r->veh, &laws[j], u0, u1, n, r->p, &why) != 0 ||
		    mdl_uchar(&r->veh, &laws[j], df, &r->uchar, &why) != 0 ||
		    mdl_ucrit(&r->veh, &laws[j], df, &r->ucrit, &why) != 0 ||
		    (r->uchar.none == NULL && mdl_poles(&r->veh, &laws[j],
		    r->uchar.value, &r->at_uchar, &why) != 0) ||
		    (r->ucrit.none == NULL && mdl_poles(&r->veh, &laws[j],
		    r->ucrit.value, &r->at_ucrit, &why) != 0)) {
			xasprintf(cause, "law %s: %s", names[j], why);
			lcs_free(set);
			return (-1);
		}
	}
	return (0);
}

/* Free the poles of every law. */
void
lcs_free(struct lcs_set *set)
{
	int j;

	for (j = 0; j < set->nlaw; j++) {
		free(set->run[j].p);
		set->run[j].p = NULL;
	}
	set->nlaw = 0;
}

/* Pole i as text. */
void
lcs_pole_text(const struct mdl_poles *p, int i, char *buf, size_t size)
{
	char b1[FMT_NUMLEN], b2[FMT_NUMLEN];

	if (p->im[i] == 0)
		snprintf(buf, size, "%s", fmt_num(b1, p->re[i]));
	else
		snprintf(buf, size, "%s %c %si", fmt_num(b1, p->re[i]),
		    p->im[i] < 0 ? '-' : '+', fmt_num(b2, fabs(p->im[i])));
}

/* The smallest 1-2-5 multiple of a power of ten at least d. */
static double
nice_step(double d)
{
	double e = pow(10, floor(log10(d))), f = d / e;

	return ((f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) * e);
}

/* What the plot's marks point at and say. */
struct lcs_marks {
	int n;
	struct plot_mark m[PLOT_MAX_MARKS];
	char text[PLOT_MAX_MARKS][24];
};

/*
 * Mark the poles of p (the first two) with glyph and text: the upper of
 * a pair, or the larger of two real poles, carries the text.
 */
static void
mark_poles(struct lcs_marks *mk, const struct mdl_poles *p, int series,
    const char *glyph, const char *text)
{
	int i;

	for (i = 0; i < 2 && mk->n < PLOT_MAX_MARKS; i++) {
		mk->m[mk->n].x = p->re[i];
		mk->m[mk->n].y = p->im[i];
		mk->m[mk->n].glyph = glyph;
		mk->m[mk->n].series = series;
		mk->m[mk->n].text = NULL;
		if (text != NULL && i == 0) {
			snprintf(mk->text[mk->n], sizeof mk->text[mk->n], "%s",
			    text);
			mk->m[mk->n].text = mk->text[mk->n];
		}
		mk->n++;
	}
}

/* The plot of the loci: see locus.h. */
int
lcs_plot(const struct lcs_set *set, int width, int height, int ascii,
    const char *title, double u, const double *ylim, struct plot_grid *g,
    char **cause)
{
	struct plot_spec spec;
	struct lcs_marks *mk;
	struct mdl_poles po;
	char note[128], b1[FMT_NUMLEN], b2[FMT_NUMLEN], text[32];
	double *xs[LCS_MAX_LAWS], *ys[LCS_MAX_LAWS], axy[2], axx[2], ymax;
	double step, us, ucut, xcut, uhid;
	const char *why, *dot;
	size_t i, n, m;
	int j, rc;

	mk = xcalloc(1, sizeof *mk);
	plot_spec_init(&spec, width, height, ascii, title, "Re [1/s]",
	    "Im [1/s]");
	n = (size_t)set->n;
	ymax = 0;
	/*
	 * Near standstill the poles run off to -infinity (they go as 1/u):
	 * the plot shows the speeds above the lowest tenth of the range,
	 * and says which poles it leaves out at the left.
	 */
	ucut = set->u0 + (set->u1 - set->u0) / 10;
	xcut = 0;
	for (j = 0; j < set->nlaw; j++)
		for (i = 0; i < n; i++)
			if (set->run[j].p[i].u >= ucut)
				xcut = fmin(xcut, set->run[j].p[i].re[1]);
	xcut = xcut < 0 ? 1.05 * xcut : -1;
	uhid = NAN;
	for (j = 0; j < set->nlaw; j++) {
		const struct lcs_run *r = &set->run[j];

		/*
		 * The upper branch (with the lag's pole after a break) is
		 * the law's labelled series, the lower one follows it
		 * unlabelled: the plot names a series by a marker at the
		 * middle of its cells in a column, which for a conjugate
		 * pair would fall on the real axis.
		 */
		m = n + 2;
		xs[j] = xcalloc(2 * m, sizeof *xs[j]);
		ys[j] = xcalloc(2 * m, sizeof *ys[j]);
		for (i = 0; i < 2 * m; i++)
			xs[j][i] = ys[j][i] = NAN;
		for (i = 0; i < n; i++) {
			if (r->p[i].re[1] < xcut)
				uhid = isnan(uhid) ? r->p[i].u : fmax(uhid,
				    r->p[i].u);
			if (r->p[i].re[0] >= xcut) {
				xs[j][i] = r->p[i].re[0];
				ys[j][i] = r->p[i].im[0];
			}
			if (r->p[i].re[1] >= xcut) {
				xs[j][m + i] = r->p[i].re[1];
				ys[j][m + i] = r->p[i].im[1];
			}
			ymax = fmax(ymax, fabs(r->p[i].im[0]));
		}
		if (r->p[0].n == 3 && r->p[0].re[2] >= xcut) {
			xs[j][m - 1] = r->p[0].re[2];
			ys[j][m - 1] = 0;
		}
		spec.series[j].x = xs[j];
		spec.series[j].y = ys[j];
		spec.series[j].n = m;
		spec.series[j].label = r->lawname;
		spec.series[set->nlaw + j].x = xs[j] + m;
		spec.series[set->nlaw + j].y = ys[j] + m;
		spec.series[set->nlaw + j].n = n;
		spec.series[set->nlaw + j].label = NULL;
	}
	spec.nseries = 2 * set->nlaw;
	/* the imaginary axis, where the poles cross into instability */
	if (ymax > 0 && spec.nseries < PLOT_MAX_SERIES) {
		axx[0] = axx[1] = 0;
		axy[0] = -ymax;
		axy[1] = ymax;
		spec.series[spec.nseries].x = axx;
		spec.series[spec.nseries].y = axy;
		spec.series[spec.nseries].n = 2;
		spec.series[spec.nseries].label = NULL;
		spec.nseries++;
	}
	spec.nhlines = 1;
	spec.hline[0] = 0;
	spec.hlabel[0] = "";
	spec.box = 1;	/* the origin always shows */
	spec.bx0 = spec.bx1 = spec.by0 = spec.by1 = 0;
	if (ylim != NULL) {
		spec.clip = 1;
		spec.ymin = ylim[0];
		spec.ymax = ylim[1];
	}

	/* the marks: u first, then u_crit, u_char, the lag, the speeds */
	step = nice_step((set->u1 - set->u0) / 5);
	dot = ascii ? ":" : "\xe2\x80\xa2";	/* U+2022 bullet; no pen of a series */
	for (j = 0; j < set->nlaw; j++) {
		const struct lcs_run *r = &set->run[j];

		if (isfinite(u) && mdl_poles(&r->veh, &r->law, u, &po,
		    &why) == 0) {
			snprintf(text, sizeof text, "u=%s", fmt_num(b1, u));
			mark_poles(mk, &po, j, "@", j == 0 ? text : NULL);
		}
		if (r->ucrit.none == NULL && r->ucrit.value <= set->u1 &&
		    r->ucrit.value >= set->u0)
			mark_poles(mk, &r->at_ucrit, j, "X", j == 0 ?
			    "u_crit" : NULL);
		if (r->uchar.none == NULL && r->uchar.value <= set->u1 &&
		    r->uchar.value >= set->u0)
			mark_poles(mk, &r->at_uchar, j, "C", j == 0 ?
			    "u_char" : NULL);
		if (r->p[0].n == 3 && mk->n < PLOT_MAX_MARKS) {
			mk->m[mk->n].x = r->p[0].re[2];
			mk->m[mk->n].y = 0;
			mk->m[mk->n].glyph = "L";
			mk->m[mk->n].text = j == 0 ? "lag" : NULL;
			mk->m[mk->n].series = j;
			mk->n++;
		}
	}
	for (j = 0; j < set->nlaw; j++)
		for (us = ceil(set->u0 / step) * step; us <= set->u1 *
		    (1 + 1e-12); us += step) {
			if (mdl_poles(&set->run[j].veh, &set->run[j].law, us, &po,
			    &why) != 0)
				continue;
			mark_poles(mk, &po, j, dot, j == 0 ?
			    fmt_num(b1, us) : NULL);
		}
	spec.nmarks = mk->n;
	spec.marks = mk->m;
	n = (size_t)snprintf(note, sizeof note, "%s every %s m/s; @ u = %s "
	    "m/s; C u_char, X u_crit", dot,
	    fmt_num(b1, step), fmt_num(b2, u));
	if (!isnan(uhid) && n < sizeof note)
		snprintf(note + n, sizeof note - n, "; left out: u <= %s m/s",
		    fmt_num(b1, uhid));
	spec.note = note;
	rc = plot_render(&spec, g, cause);
	for (j = 0; j < set->nlaw; j++) {
		free(xs[j]);
		free(ys[j]);
	}
	free(mk);
	return (rc);
}
