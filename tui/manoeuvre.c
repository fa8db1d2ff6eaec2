/*
 * manoeuvre.c -- manoeuvres for the faces: their words, a drive of several
 * laws, the path plot with the car's outline, and the car from above.
 * The numbers all come from the model (drive_run, tyre_tyres); what is
 * here is words, units and drawing.
 */

#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"

#include "dataset.h"
#include "fmt.h"
#include "manoeuvre.h"
#include "out.h"
#include "util.h"

#define DRV_DT		0.02	/* step of the samples [s]: 0.5 m at 25 m/s */
#define DRV_NMAX	5000	/* at most this many samples: longer spans step wider */
#define DRV_STEP_SPAN	4.0	/* default span of a step, which has no end [s] */
#define DRV_LANE_T	4.0	/* default length of a lane change [s] */

/* The body outline drawn around the axles: a drawing, not a parameter. */
#define BODY_FRONT	0.9	/* overhang ahead of the front axle [m] */
#define BODY_REAR	0.9	/* behind the rear axle [m] */
#define BODY_HALFW	0.85	/* half the width [m] */

const struct drv_varinfo drv_vars[DRV_NVAR] = {
	{ "t", "s", 1, "time" },
	{ "df", "deg", MDL_DEG_PER_RAD, "front steer" },
	{ "dr", "deg", MDL_DEG_PER_RAD, "rear steer" },
	{ "r", "deg/s", MDL_DEG_PER_RAD, "yaw rate" },
	{ "Ay", "g", 1 / MDL_G, "lateral acceleration" },
	{ "beta", "deg", MDL_DEG_PER_RAD, "sideslip" },
	{ "psi", "deg", MDL_DEG_PER_RAD, "heading" },
	{ "x", "m", 1, "distance along the road" },
	{ "y", "m", 1, "distance to the left" },
};

/* ------------------------------------------------------------- words */

/* Parse a number and an optional unit word after it; returns words used. */
static int
drv_num(int argc, char **argv, int i, const char *what, const char *unit,
    const char *alt, double altscale, double *v, char **cause)
{
	if (i >= argc) {
		xasprintf(cause, "%s is missing", what);
		return (-1);
	}
	if (calc_number(argv[i], v, what, cause) != 0)
		return (-1);
	if (i + 1 < argc && strcmp(argv[i + 1], unit) == 0)
		return (2);
	if (alt != NULL && i + 1 < argc && strcmp(argv[i + 1], alt) == 0) {
		*v *= altscale;
		return (2);
	}
	return (1);
}

/* Parse the words of a manoeuvre. */
int
drv_parse(int argc, char **argv, struct drive_man *m, char **cause)
{
	const char *why;
	double x;
	int i, k;

	memset(m, 0, sizeof *m);
	if (argc == 0) {
		xasprintf(cause, "which manoeuvre? step, sine F [N], "
		    "lane-change [T], ramp RATE");
		return (-1);
	}
	i = 1;
	if (strcmp(argv[0], "step") == 0)
		m->shape = DRIVE_STEP;
	else if (strcmp(argv[0], "sine") == 0) {
		m->shape = DRIVE_SINE;
		if ((k = drv_num(argc, argv, i, "the frequency F", "Hz", NULL,
		    1, &m->f, cause)) < 0)
			return (-1);
		i += k;
		m->n = 1;
		if (i < argc) {
			if ((m->n = calc_count(argv[i], 1, DRIVE_N_MAX,
			    "the number of periods N", cause)) < 0)
				return (-1);
			i++;
		}
	} else if (strcmp(argv[0], "lane-change") == 0 ||
	    strcmp(argv[0], "lane") == 0) {
		m->shape = DRIVE_LANE;
		m->T = DRV_LANE_T;
		if (i < argc) {
			if ((k = drv_num(argc, argv, i, "the length T", "s",
			    NULL, 1, &m->T, cause)) < 0)
				return (-1);
			i += k;
		}
	} else if (strcmp(argv[0], "ramp") == 0) {
		m->shape = DRIVE_RAMP;
		if ((k = drv_num(argc, argv, i, "the steer rate RATE", "deg/s",
		    "rad/s", MDL_DEG_PER_RAD, &x, cause)) < 0)
			return (-1);
		m->rate = x * MDL_DEG;
		i += k;
	} else {
		calc_bad(cause, "unknown manoeuvre ", argv[0], "; allowed "
		    "are step, sine F [Hz] [N], lane-change [T [s]], ramp "
		    "RATE [deg/s]");
		return (-1);
	}
	if (i < argc) {
		calc_bad(cause, "unexpected ", argv[i], " after the "
		    "manoeuvre");
		return (-1);
	}
	if (drive_validate(m, &why) != 0) {
		xasprintf(cause, "%s", why);
		return (-1);
	}
	return (i);
}

/* The manoeuvre in words. */
void
drv_describe(const struct drive_man *m, char *buf, size_t size)
{
	char b1[FMT_NUMLEN];

	switch (m->shape) {
	case DRIVE_STEP:
		snprintf(buf, size, "step");
		break;
	case DRIVE_SINE:
		snprintf(buf, size, "sine of %s Hz, %d period%s",
		    fmt_num(b1, m->f), m->n, m->n == 1 ? "" : "s");
		break;
	case DRIVE_LANE:
		snprintf(buf, size, "lane change of %s s", fmt_num(b1, m->T));
		break;
	case DRIVE_RAMP:
		snprintf(buf, size, "ramp at %s deg/s",
		    fmt_num(b1, m->rate * MDL_DEG_PER_RAD));
		break;
	}
}

/* The time span of a drive. */
double
drv_span(const struct drive_man *m, double df, double time)
{
	if (time > 0)
		return (time);
	if (m->shape == DRIVE_STEP)
		return (DRV_STEP_SPAN);
	return (drive_length(m, df) + 2);
}

/* ------------------------------------------------------------- drives */

/* Free what a run holds. */
static void
drv_run_free(struct drv_run *r)
{
	int k;

	for (k = 0; k < DRV_NVAR; k++) {
		free(r->v[k]);
		r->v[k] = NULL;
	}
	r->n = 0;
}

/* Drive the manoeuvre for each law. */
int
drv_compute(struct drv_set *ds, const struct veh_params *v,
    const struct tyre *ty, double u, double df, const struct drive_man *m,
    double span, int nlaw, const struct law *laws, char names[][DRV_LAWNAME],
    const struct veh_params *vehs, const struct tyre *tys, char **cause)
{
	struct drive_out o;
	const char *why;
	double dt;
	size_t cap;
	int j, k;

	memset(ds, 0, sizeof *ds);
	ds->man = *m;
	ds->span = span;
	ds->veh = *v;
	ds->tyre = *ty;
	ds->u = u;
	ds->df = df;
	dt = fmax(DRV_DT, span / DRV_NMAX);
	for (j = 0; j < nlaw; j++) {
		struct drv_run *r = &ds->run[j];

		r->law = laws[j];
		r->veh = vehs != NULL ? vehs[j] : *v;
		r->tyre = tys != NULL ? tys[j] : *ty;
		snprintf(r->lawname, sizeof r->lawname, "%s", names[j]);
		if ((cap = drive_samples(m, &laws[j], df, span, dt)) == 0) {
			xasprintf(cause, "the time span must be > 0 and at "
			    "most %g s", DRIVE_SPAN_MAX);
			goto fail;
		}
		for (k = 0; k < DRV_NVAR; k++)
			r->v[k] = xcalloc(cap, sizeof(double));
		o.cap = cap;
		o.t = r->v[DRV_T];
		o.df = r->v[DRV_DF];
		o.dr = r->v[DRV_DR];
		o.r = r->v[DRV_R];
		o.Ay = r->v[DRV_AY];
		o.beta = r->v[DRV_BETA];
		o.psi = r->v[DRV_PSI];
		o.x = r->v[DRV_X];
		o.y = r->v[DRV_Y];
		ds->nlaw = j + 1;
		if (drive_run_tyre(&r->veh, &r->tyre, &laws[j], u, df, m, span,
		    dt, &o,
		    &r->n, &r->met, &why) != 0) {
			xasprintf(cause, "law %s: %s", names[j], why);
			goto fail;
		}
	}
	return (0);
fail:
	drv_free(ds);
	return (-1);
}

void
drv_free(struct drv_set *ds)
{
	int j;

	for (j = 0; j < ds->nlaw; j++)
		drv_run_free(&ds->run[j]);
	ds->nlaw = 0;
}

/* The notes of the laws used (the Honda curve's), each once. */
void
drv_law_notes(struct out *out, const struct law *laws, int nlaw)
{
	const struct law_entry *e;
	int i, j;

	for (j = 0; j < nlaw; j++) {
		if ((e = law_entry_of(laws[j].kind)) == NULL || e->note == NULL)
			continue;
		for (i = 0; i < j && laws[i].kind != laws[j].kind; i++)
			;
		if (i == j)
			out_printf(out, "note: %s\n", e->note);
	}
}

/* Why the car is unstable under law l at speed u: its pole and u_crit. */
int
drv_unstable(const struct veh_params *v, const struct law *l, double u,
    int brief, char *buf, size_t size)
{
	char at[FMT_NUMLEN + 16];
	struct mdl_poles po;
	struct mdl_opt uc;
	char b1[FMT_NUMLEN], b2[FMT_NUMLEN], b3[FMT_NUMLEN], pole[80];
	const char *why;

	if (mdl_poles(v, l, u, &po, &why) != 0 || po.stable)
		return (0);
	if (po.im[0] != 0)
		snprintf(pole, sizeof pole, "poles %s +/- %si 1/s",
		    fmt_num(b1, po.re[0]), fmt_num(b2, po.im[0]));
	else
		snprintf(pole, sizeof pole, "pole %s%s 1/s",
		    po.re[0] > 0 ? "+" : "", fmt_num(b1, po.re[0]));
	snprintf(at, sizeof at, brief ? "" : " at u = %s m/s", fmt_num(b3, u));
	if (mdl_ucrit(v, l, 0, &uc, &why) == 0 && uc.none == NULL &&
	    u >= uc.value)
		snprintf(buf, size, "unstable%s%s above u_crit = %s m/s (%s)",
		    at, brief ? "" : ",", fmt_num(b2, uc.value), pole);
	else
		snprintf(buf, size, "unstable%s (%s)", at, pole);
	return (1);
}

/* The value of var at time t, interpolated linearly between samples. */
double
drv_value(const struct drv_run *r, enum drv_var var, double t)
{
	return (drv_interp(r->v[DRV_T], r->v[var], r->n, t));
}

/* y at t from n samples at increasing times tt, linearly between them. */
double
drv_interp(const double *tt, const double *y, size_t n, double t)
{
	size_t lo, hi, mid;
	double f;

	if (n == 0)
		return (NAN);
	if (t <= tt[0])
		return (y[0]);
	if (t >= tt[n - 1])
		return (y[n - 1]);
	lo = 0;
	hi = n - 1;
	while (hi - lo > 1) {
		mid = (lo + hi) / 2;
		if (tt[mid] <= t)
			lo = mid;
		else
			hi = mid;
	}
	f = (t - tt[lo]) / (tt[hi] - tt[lo]);
	return (y[lo] + f * (y[hi] - y[lo]));
}

/* ------------------------------------------------------------- drawing */

/*
 * The body outline with a pointed nose, at (x, y), heading psi, on a
 * plot whose y is drawn k times its x (1: equal scales), where the
 * heading looks steeper and the car keeps its shape.
 */
static void
outline(struct plot_poly *p, const struct veh_params *v, double x, double y,
    double psi, double k)
{
	struct plot_body b = { v->a + BODY_FRONT, v->b + BODY_REAR,
	    BODY_HALFW, BODY_HALFW };

	plot_poly_body(p, &b, x, y, atan2(k * sin(psi), cos(psi)), k);
}

/* The smallest 1-2-5 multiple of a power of ten at least d. */
static double
nice_step(double d)
{
	double e = pow(10, floor(log10(d))), f = d / e;

	return ((f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) * e);
}

/* The box round every law's path: x from x0 to x1, y from y0 to y1. */
static void
path_box(const struct drv_set *ds, double *x0, double *x1, double *y0,
    double *y1)
{
	size_t i;
	int j;

	*x0 = *y0 = HUGE_VAL;
	*x1 = *y1 = -HUGE_VAL;
	for (j = 0; j < ds->nlaw; j++)
		for (i = 0; i < ds->run[j].n; i++) {
			*x0 = fmin(*x0, ds->run[j].v[DRV_X][i]);
			*x1 = fmax(*x1, ds->run[j].v[DRV_X][i]);
			*y0 = fmin(*y0, ds->run[j].v[DRV_Y][i]);
			*y1 = fmax(*y1, ds->run[j].v[DRV_Y][i]);
		}
}

/*
 * How many times larger than x to draw y, for the paths to fill a plot
 * of width by height cells (a cell twice as high as wide): one digit
 * and zeros (8, 20, 300), and 1 when they fill it at equal scales.
 */
static double
path_stretch(const struct drv_set *ds, int width, int height)
{
	double x0, x1, y0, y1, k, e;

	path_box(ds, &x0, &x1, &y0, &y1);
	/* the rows left for the curves, and room for a car's width */
	k = (x1 - x0) / (width - 10) * (2.0 * (height - 6)) /
	    (y1 - y0 + 4 * BODY_HALFW);
	if (!isfinite(k) || k < 2)
		return (1);
	e = pow(10, floor(log10(k)));
	return (floor(k / e) * e);
}

/* The path plot. */
int
drv_path_plot(const struct drv_set *ds, int width, int height, int ascii,
    const char *title, double tcar, struct plot_grid *g, char **cause)
{
	struct plot_spec spec;
	struct plot_poly cars[DRV_MAX_LAWS];
	char note[96 + DRV_LAWNAME], why[96], b1[FMT_NUMLEN], b2[FMT_NUMLEN];
	double len, every, t, x, y, psi, k;
	int j, rc;

	memset(cars, 0, sizeof cars);
	plot_spec_init(&spec, width, height, ascii, title, "x [m]", "y [m]");
	spec.equal = 1;
	k = ds->equal ? 1 : path_stretch(ds, width, height);
	spec.stretch = k;
	/* an outline every so many metres: a few cars along the path */
	len = ds->u * ds->span;
	every = nice_step(len / 8);
	for (j = 0; j < ds->nlaw; j++) {
		const struct drv_run *r = &ds->run[j];

		spec.series[j].x = r->v[DRV_X];
		spec.series[j].y = r->v[DRV_Y];
		spec.series[j].n = r->n;
		spec.series[j].label = r->lawname;
		if (!isnan(tcar)) {
			x = drv_value(r, DRV_X, tcar);
			y = drv_value(r, DRV_Y, tcar);
			psi = drv_value(r, DRV_PSI, tcar);
			outline(&cars[j], &r->veh, x, y, psi, k);
			continue;
		}
		for (t = 0; t <= ds->span + 1e-9; t += every / ds->u) {
			x = drv_value(r, DRV_X, t);
			y = drv_value(r, DRV_Y, t);
			psi = drv_value(r, DRV_PSI, t);
			outline(&cars[j], &r->veh, x, y, psi, k);
		}
	}
	for (j = 0; j < ds->nlaw; j++)
		plot_poly_series(&spec.series[ds->nlaw + j], &cars[j], NULL);
	spec.nseries = 2 * ds->nlaw;
	/* the paths and a car's length round them, at every instant */
	spec.box = 1;
	path_box(ds, &spec.bx0, &spec.bx1, &spec.by0, &spec.by1);
	len = ds->veh.a + ds->veh.b + BODY_FRONT + BODY_REAR;
	spec.bx0 -= len;
	spec.bx1 += len;
	spec.by0 -= len / k;
	spec.by1 += len / k;
	for (j = 0; j < ds->nlaw; j++)
		if (drv_unstable(&ds->run[j].veh, &ds->run[j].law, ds->u, 1, why,
		    sizeof why))
			break;
	if (j < ds->nlaw)
		snprintf(note, sizeof note, "%s%s%s: a spin",
		    ds->nlaw > 1 ? ds->run[j].lawname : "",
		    ds->nlaw > 1 ? " " : "", why);
	else if (isnan(tcar) && k > 1)
		snprintf(note, sizeof note, "y x%s (--equal for equal scales); "
		    "the car every %s m", fmt_num(b1, k), fmt_num(b2, every));
	else if (isnan(tcar))
		snprintf(note, sizeof note, "equal scales; the car every %s m",
		    fmt_num(b1, every));
	else if (k > 1)	/* a pane of its own: the note short */
		snprintf(note, sizeof note, "y x%s (--equal: 1:1); car at t = "
		    "%4.1f s", fmt_num(b1, k), tcar);
	else
		snprintf(note, sizeof note, "equal scales; the car at t = %4.1f "
		    "s", tcar);
	spec.note = note;
	rc = plot_render(&spec, g, cause);
	for (j = 0; j < ds->nlaw; j++)
		plot_poly_free(&cars[j]);
	return (rc);
}

/* ------------------------------------------------------------- the car */

/* Fill the tyres of a car from its state; -1 with *cause. */
static int
car_fill(const struct veh_params *v, const struct tyre *ty, double u,
    struct drv_car *c, char **cause)
{
	const char *why;

	if (tyre_tyres(v, ty, u, c->beta, c->r, c->df, c->dr, &c->ty,
	    &c->sat_f, &c->sat_r, &why) != 0) {
		xasprintf(cause, "%s", why);
		return (-1);
	}
	return (0);
}

/*
 * A steer angle that is zero but for round-off (a sine at the end of its
 * period) shown as zero: below 1e-12 of the amplitude.
 */
static double
snap(double v, double amp)
{
	return (fabs(v) <= 1e-12 * fabs(amp) ? 0 : v);
}

/* The car at time t of run 0. */
int
drv_car_at(const struct drv_set *ds, double t, struct drv_car *c,
    char **cause)
{
	const struct drv_run *r = &ds->run[0];
	char b1[FMT_NUMLEN], b2[FMT_NUMLEN];

	if (!(t >= 0 && t <= ds->span)) {
		xasprintf(cause, "time %s s is outside the last drive (0 to "
		    "%s s)", fmt_num(b1, t), fmt_num(b2, ds->span));
		return (-1);
	}
	c->t = t;
	c->df = snap(drv_value(r, DRV_DF, t), ds->df);
	c->dr = snap(drv_value(r, DRV_DR, t), ds->df);
	c->beta = drv_value(r, DRV_BETA, t);
	c->r = drv_value(r, DRV_R, t);
	return (car_fill(&ds->veh, &ds->tyre, ds->u, c, cause));
}

/* The car in the steady turn of a state. */
int
drv_car_steady(const struct veh_params *v, const struct tyre *ty,
    const struct law *l, double u, double df, struct drv_car *c,
    char **cause)
{
	struct veh_steady st;
	const char *why;

	if ((ty->kind == TYRE_FIALA ? tyre_steady(v, ty, l, u, df, &st, NULL,
	    &why) : veh_steady(v, l, u, df, &st, &why)) != 0) {
		xasprintf(cause, "no steady turn to draw: %s", why);
		return (-1);
	}
	c->t = NAN;
	c->df = df;
	c->dr = st.dr;
	c->beta = st.beta;
	c->r = st.r;
	return (car_fill(v, ty, u, c, cause));
}

/* An arrow from (x0, y0) by (dx, dy), its head a quarter of its length. */
static void
arrow(struct plot_poly *p, double x0, double y0, double dx, double dy)
{
	double l = hypot(dx, dy), h, th;

	if (!(l > 0))
		return;
	h = fmin(0.25 * l, 0.5);
	th = atan2(dy, dx);
	plot_poly_add(p, x0, y0);
	plot_poly_add(p, x0 + dx, y0 + dy);
	plot_poly_break(p);
	plot_poly_add(p, x0 + dx - h * cos(th - 0.5),
	    y0 + dy - h * sin(th - 0.5));
	plot_poly_add(p, x0 + dx, y0 + dy);
	plot_poly_add(p, x0 + dx - h * cos(th + 0.5),
	    y0 + dy - h * sin(th + 0.5));
	plot_poly_break(p);
}

/* A wheel of radius 0.33 m centred at (x, 0), turned by th. */
static void
wheel(struct plot_poly *p, double x, double y, double th)
{
	plot_poly_add(p, x - 0.33 * cos(th), y - 0.33 * sin(th));
	plot_poly_add(p, x + 0.33 * cos(th), y + 0.33 * sin(th));
	plot_poly_break(p);
}

/* The enlargement that shows the largest angle amax as about 20 deg. */
static double
car_enlarge(double amax)
{
	double f;

	f = amax > 0 ? fmax(1, floor(20 * MDL_DEG / amax)) : 1;
	return (fmin(f, 1000));
}

/* The largest angle drawn of a car. */
static double
car_amax(const struct drv_car *c)
{
	return (fmax(fmax(fabs(c->ty.wf), fabs(c->ty.wr)),
	    fmax(fmax(fabs(c->beta), fabs(c->ty.vf)), fabs(c->ty.vr))));
}

/* The scale for one car: its largest angle about 20 deg, its larger force. */
static void
drv_car_scale(const struct drv_car *c, struct drv_carscale *sc)
{
	sc->enlarge = car_enlarge(car_amax(c));
	sc->fmax = fmax(fabs(c->ty.Fyf), fabs(c->ty.Fyr));
}

/* The scale for every instant of run 0. */
void
drv_set_scale(const struct drv_set *ds, struct drv_carscale *sc)
{
	const struct drv_run *r = &ds->run[0];
	struct drv_car c;
	const char *why;
	double amax = 0, fm = 0;
	size_t i;

	for (i = 0; i < r->n; i++) {
		c.df = r->v[DRV_DF][i];
		c.dr = r->v[DRV_DR][i];
		c.beta = r->v[DRV_BETA][i];
		c.r = r->v[DRV_R][i];
		if (tyre_tyres(&ds->veh, &ds->tyre, ds->u, c.beta, c.r, c.df,
		    c.dr, &c.ty, NULL, NULL, &why) != 0)
			continue;
		amax = fmax(amax, car_amax(&c));
		fm = fmax(fm, fmax(fabs(c.ty.Fyf), fabs(c.ty.Fyr)));
	}
	sc->enlarge = car_enlarge(amax);
	sc->fmax = fm;
}

/* The car from above. */
int
drv_car_plot(const struct drv_car *c, const struct veh_params *v, double u,
    const struct drv_carscale *scale, int width, int height, int ascii,
    const char *title, int compact, struct plot_grid *g, char **cause)
{
	struct plot_spec spec;
	struct plot_mark mk[2];
	struct plot_poly p[DRV_CAR_NSERIES];
	char lab[DRV_CAR_NSERIES][64], note[96], ctitle[128];
	char b1[FMT_NUMLEN], b2[FMT_NUMLEN];
	struct drv_carscale sc;
	double f, F, Fmax, vl, a, b, hw;
	int i, rc, sat, nmk;

	plot_spec_init(&spec, width, height, ascii, title, "forward [m]",
	    "left [m]");
	memset(p, 0, sizeof p);
	a = v->a;
	b = v->b;
	hw = BODY_HALFW;
	/* angles enlarged so that the largest reads as about 20 deg */
	if (scale == NULL) {
		drv_car_scale(c, &sc);
		scale = &sc;
	}
	f = scale->enlarge;
	/* 0: body and axis */
	outline(&p[0], v, 0, 0, 0, 1);
	plot_poly_add(&p[0], -(b + BODY_REAR), 0);
	plot_poly_add(&p[0], a + BODY_FRONT, 0);
	plot_poly_break(&p[0]);
	/* 1: wheels, both sides of each axle; 6: an axle's that slides */
	for (i = -1; i <= 1; i += 2) {
		wheel(&p[c->sat_f ? 6 : 1], a, i * (hw - 0.2), f * c->ty.wf);
		wheel(&p[c->sat_r ? 6 : 1], -b, i * (hw - 0.2), f * c->ty.wr);
	}
	/* 2: the velocity of the cg at beta; 3, 4: the axles' velocities */
	vl = a + b;
	arrow(&p[2], 0, 0, vl * cos(f * c->beta), vl * sin(f * c->beta));
	arrow(&p[3], a, 0, 0.5 * vl * cos(f * c->ty.vf),
	    0.5 * vl * sin(f * c->ty.vf));
	arrow(&p[4], -b, 0, 0.5 * vl * cos(f * c->ty.vr),
	    0.5 * vl * sin(f * c->ty.vr));
	/* 5: side forces, square to the wheels, the larger 1.5 a long */
	Fmax = scale->fmax;
	nmk = 0;
	for (i = 0; i < 2 && Fmax > 0; i++) {
		double x = i == 0 ? a : -b;
		double w = f * (i == 0 ? c->ty.wf : c->ty.wr);

		F = (i == 0 ? c->ty.Fyf : c->ty.Fyr) / Fmax * 1.5 * a;
		arrow(&p[5], x, 0, -F * sin(w), F * cos(w));
		/* the force of an axle at its limit: marked at its head */
		if (i == 0 ? c->sat_f : c->sat_r)
			mk[nmk++] = (struct plot_mark){ x - F * sin(w),
			    F * cos(w), "!", compact ? NULL : "limit", 6 };
	}
	sat = c->sat_f || c->sat_r;
	snprintf(lab[0], sizeof lab[0], "body, beta %s deg",
	    fmt_num(b1, c->beta * MDL_DEG_PER_RAD));
	snprintf(lab[1], sizeof lab[1], "wheels df %s dr %s deg",
	    fmt_num(b1, c->ty.wf * MDL_DEG_PER_RAD),
	    fmt_num(b2, c->ty.wr * MDL_DEG_PER_RAD));
	snprintf(lab[2], sizeof lab[2], "v %s m/s", fmt_num(b1, u));
	snprintf(lab[3], sizeof lab[3], "front: af %s deg",
	    fmt_num(b1, c->ty.af * MDL_DEG_PER_RAD));
	snprintf(lab[4], sizeof lab[4], "rear: ar %s deg",
	    fmt_num(b1, c->ty.ar * MDL_DEG_PER_RAD));
	snprintf(lab[5], sizeof lab[5], "forces Fyf %s N, Fyr %s N",
	    fmt_num(b1, c->ty.Fyf), fmt_num(b2, c->ty.Fyr));
	snprintf(lab[6], sizeof lab[6], "at the limit, sliding: %s",
	    c->sat_f && c->sat_r ? "both axles" : c->sat_f ? "front axle" :
	    "rear axle");
	for (i = 0; i < DRV_CAR_NSERIES; i++)
		plot_poly_series(&spec.series[i], &p[i],
		    compact ? NULL : lab[i]);
	/* the seventh only when an axle slides: its legend says which */
	spec.nseries = sat ? DRV_CAR_NSERIES : DRV_CAR_NSERIES - 1;
	spec.marks = mk;
	spec.nmarks = nmk;
	spec.equal = 1;
	/* one frame for every instant: what is drawn stays inside it */
	spec.box = 1;
	spec.bx0 = -(b + BODY_REAR) - 0.2;
	spec.bx1 = fmax(a + BODY_FRONT, vl) + 0.2;
	spec.by0 = -1.5 * a - 0.2;
	spec.by1 = 1.5 * a + 0.2;
	snprintf(note, sizeof note, "angles drawn x%s; forces square to the "
	    "wheels, to scale", fmt_num(b1, f));
	if (compact) {
		snprintf(ctitle, sizeof ctitle, "%s%sangles x%s%s",
		    title != NULL ? title : "", title != NULL ? ", " : "",
		    fmt_num(b1, f), !sat ? "" : c->sat_f && c->sat_r ?
		    ", both slide" : c->sat_f ? ", front slides" :
		    ", rear slides");
		spec.title = ctitle;
		/* fixed widths, so that an animation redraws the digits only */
		snprintf(note, sizeof note, "af %5.2f ar %5.2f deg  F %5.0f "
		    "%5.0f N", c->ty.af * MDL_DEG_PER_RAD,
		    c->ty.ar * MDL_DEG_PER_RAD, c->ty.Fyf, c->ty.Fyr);
	}
	spec.note = note;
	rc = plot_render(&spec, g, cause);
	for (i = 0; i < DRV_CAR_NSERIES; i++)
		plot_poly_free(&p[i]);
	return (rc);
}
