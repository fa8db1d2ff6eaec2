/*
 * course.c -- the ISO 3888 courses for the faces: the course's words, a
 * run of the preview driver for several laws, the sides touched in
 * words, and the path plot with the cones.  The numbers all come from
 * the model (driver_run, course_yref); what is here is words and
 * drawing.
 */

#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"

#include "course.h"
#include "dataset.h"
#include "fmt.h"
#include "util.h"

#define CRS_DT		0.01	/* step of the samples [s] */
#define CRS_CONE	2.5	/* most space between cones drawn [m] */

/* The course a word names. */
int
crs_parse_kind(const char *w, enum course_kind *k, char **cause)
{
	int i;

	for (i = 0; i < COURSE_NKINDS; i++)
		if (strcmp(w, course_name((enum course_kind)i)) == 0) {
			*k = (enum course_kind)i;
			return (0);
		}
	calc_bad(cause, "unknown course ", w, "; allowed are iso3888-1 "
	    "(the double lane change) and iso3888-2 (the obstacle "
	    "avoidance)");
	return (-1);
}

static void
crs_run_free(struct crs_run *r)
{
	int k;

	for (k = 0; k < CRS_NVAR; k++) {
		free(r->v[k]);
		r->v[k] = NULL;
	}
	r->n = 0;
}

/* Drive the course for each law. */
int
crs_compute(struct crs_set *cs, const struct crs_spec *sp,
    const struct veh_params *v, const struct tyre *ty, double W, double u,
    int nlaw, const struct law *laws, char names[][DRV_LAWNAME],
    char **cause)
{
	struct driver_out o;
	const char *why;
	size_t cap;
	int j, k;

	memset(cs, 0, sizeof *cs);
	cs->spec = *sp;
	cs->veh = *v;
	cs->tyre = *ty;
	cs->u = u;
	if (course_init(&cs->c, sp->kind, sp->line, v, W, &why) != 0) {
		xasprintf(cause, "%s", why);
		return (-1);
	}
	cap = driver_samples(&cs->c, u, CRS_DT);
	if (cap == 0) {
		xasprintf(cause, "u must be at least %g m/s", MDL_U_MIN);
		return (-1);
	}
	for (j = 0; j < nlaw; j++) {
		struct crs_run *r = &cs->run[j];

		r->law = laws[j];
		snprintf(r->lawname, sizeof r->lawname, "%s", names[j]);
		for (k = 0; k < CRS_NVAR; k++)
			r->v[k] = xcalloc(cap, sizeof(double));
		o.d.cap = cap;
		o.d.t = r->v[DRV_T];
		o.d.df = r->v[DRV_DF];
		o.d.dr = r->v[DRV_DR];
		o.d.r = r->v[DRV_R];
		o.d.Ay = r->v[DRV_AY];
		o.d.beta = r->v[DRV_BETA];
		o.d.psi = r->v[DRV_PSI];
		o.d.x = r->v[DRV_X];
		o.d.y = r->v[DRV_Y];
		o.yref = r->v[CRS_YREF];
		o.ep = r->v[CRS_EP];
		cs->nlaw = j + 1;
		if (driver_run(&cs->c, &sp->drv, v, ty, &laws[j], u, CRS_DT,
		    &o, &r->n, &r->met, &why) != 0) {
			xasprintf(cause, "law %s: %s", names[j], why);
			crs_free(cs);
			return (-1);
		}
	}
	return (0);
}

void
crs_free(struct crs_set *cs)
{
	int j;

	for (j = 0; j < cs->nlaw; j++)
		crs_run_free(&cs->run[j]);
	cs->nlaw = 0;
}

/* Variable var of run r at time t, by linear interpolation. */
double
crs_value(const struct crs_run *r, int var, double t)
{
	return (drv_interp(r->v[DRV_T], r->v[var], r->n, t));
}

/* The sides of a mask in words. */
void
crs_sides(int mask, char *buf, size_t size)
{
	size_t len;
	int s;

	if (size == 0)
		return;
	buf[0] = '\0';
	for (s = 0; s < COURSE_SIDES; s++) {
		if (!(mask & (1 << s)))
			continue;
		len = strlen(buf);
		snprintf(buf + len, size - len, "%s%s", len > 0 ? ", " : "",
		    course_side_name(s));
	}
	if (buf[0] == '\0')
		snprintf(buf, size, "none");
}

/* ------------------------------------------------------------- drawing */

/* The body the cone test checks, at (x, y, th). */
static void
crs_outline(struct plot_poly *p, const struct course *c, double x, double y,
    double th)
{
	struct plot_body b = { c->front, c->rear, c->W / 2, 0 };

	plot_poly_body(p, &b, x, y, th, 1);
}

/* The cones of side s: a mark every CRS_CONE metres or closer. */
static void
crs_cones(struct plot_poly *p, const struct course *c, int s)
{
	const struct course_lane *l = &c->lane[s / 2];
	double y = course_side_y(c, s);
	int n, i;

	n = (int)ceil((l->x1 - l->x0) / CRS_CONE);
	for (i = 0; i <= n; i++) {
		plot_poly_add(p, l->x0 + (l->x1 - l->x0) * i / n, y);
		plot_poly_break(p);
	}
}

/* The path plot. */
int
crs_path_plot(const struct crs_set *cs, int width, int height, int ascii,
    const char *title, double tcar, struct plot_grid *g, char **cause)
{
	struct plot_spec spec;
	struct plot_poly cones, hit, ref, cars;
	char note[128];
	double x, every, t;
	int j, s, mask, ns, rc;

	memset(&cones, 0, sizeof cones);
	memset(&hit, 0, sizeof hit);
	memset(&ref, 0, sizeof ref);
	memset(&cars, 0, sizeof cars);
	plot_spec_init(&spec, width, height, ascii, title, "x [m]", "y [m]");
	ns = 0;
	for (j = 0; j < cs->nlaw; j++) {
		const struct crs_run *r = &cs->run[j];

		spec.series[ns].x = r->v[DRV_X];
		spec.series[ns].y = r->v[DRV_Y];
		spec.series[ns].n = r->n;
		spec.series[ns].label = r->lawname;
		ns++;
		if (!isnan(tcar)) {
			crs_outline(&cars, &cs->c, crs_value(r, DRV_X, tcar),
			    crs_value(r, DRV_Y, tcar),
			    crs_value(r, DRV_PSI, tcar));
			continue;
		}
		every = 10;
		for (t = 0; t <= r->v[DRV_T][r->n - 1] + 1e-9;
		    t += every / cs->u)
			crs_outline(&cars, &cs->c, crs_value(r, DRV_X, t),
			    crs_value(r, DRV_Y, t), crs_value(r, DRV_PSI, t));
	}
	/* the sides touched by any law in a pen of their own */
	for (mask = 0, j = 0; j < cs->nlaw; j++)
		mask |= cs->run[j].met.mask;
	for (s = 0; s < COURSE_SIDES; s++)
		crs_cones(mask & (1 << s) ? &hit : &cones, &cs->c, s);
	for (x = -COURSE_RUN; x <= cs->c.length + COURSE_RUN; x += 0.5)
		plot_poly_add(&ref, x, course_yref(&cs->c, x));
	plot_poly_series(&spec.series[ns++], &ref,
	    cs->spec.line == COURSE_MARGIN ? "margin line" : "centre line");
	plot_poly_series(&spec.series[ns++], &cones, "cones");
	if (hit.n > 0)
		plot_poly_series(&spec.series[ns++], &hit, "touched");
	plot_poly_series(&spec.series[ns++], &cars, NULL);
	spec.nseries = ns;
	spec.box = 1;
	spec.bx0 = -COURSE_RUN;
	spec.bx1 = cs->c.length + COURSE_RUN;
	spec.by0 = -1.5;
	spec.by1 = cs->c.lane[1].yc + cs->c.lane[1].w / 2 + 0.5;
	if (isnan(tcar))
		snprintf(note, sizeof note, "y enlarged; the body the cones "
		    "see every 10 m");
	else
		snprintf(note, sizeof note, "y enlarged; the car at t = %4.2f "
		    "s", tcar);
	spec.note = note;
	rc = plot_render(&spec, g, cause);
	plot_poly_free(&cones);
	plot_poly_free(&hit);
	plot_poly_free(&ref);
	plot_poly_free(&cars);
	return (rc);
}
