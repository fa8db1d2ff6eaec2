/*
 * test_drive.c -- unit tests of the manoeuvres (drive_run): every shape
 * against an independent integration written here (classical RK4 at a
 * fine step of (7), the rear path, the heading and the path on the
 * road), the step against the closed form of resp_at, a long step turn
 * that must close its circle, the peaks, and the refusals.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"
#include "tests/fixture.h"
#include "tests/tap.h"

#define PI	MDL_PI
#define DEG	MDL_DEG
#define H	1e-4	/* RK4 step [s] */
#define DT	0.01	/* drive step [s] */

/* ------------------------------------------------ an independent model */

/* The manoeuvre written out again: which piece holds tm, evaluated at t. */
struct ref {
	struct veh_params v;
	const struct law *l;
	struct drive_man m;
	double u, df;
};

/* The front steer at t on the piece that holds tm (tm: mid-step). */
static double
ref_df(const struct ref *o, double t, double tm)
{
	double t1, w;

	if (tm < 0)
		return (0);
	switch (o->m.shape) {
	case DRIVE_STEP:
		return (o->df);
	case DRIVE_RAMP:
		t1 = fabs(o->df) / o->m.rate;
		if (tm >= t1)
			return (o->df);
		return ((o->df > 0 ? o->m.rate : -o->m.rate) * t);
	case DRIVE_SINE:
		w = 2 * PI * o->m.f;
		return (tm < o->m.n / o->m.f ? o->df * sin(w * t) : 0);
	case DRIVE_LANE:
		w = 2 * PI / o->m.T;
		return (tm < o->m.T ? o->df * sin(w * t) : 0);
	}
	return (0);
}

/* The law's rear angle for front angle df (its feed-forward part). */
static double
ref_rear(const struct ref *o, double df)
{
	double k, kL;
	const char *why;

	if (df == 0)
		return (0);
	if (law_ratio(o->l, &o->v, o->u, df, &k, &kL, &why) != 0)
		abort();
	return (k * df);
}

/*
 * Derivatives of (beta, r, psi, x, y, w), w the lagged rear feed-forward
 * state; delta_r = (lagged or delayed law of delta_f) + kr r.
 */
static void
ref_rhs(const struct ref *o, double t, double tm, const double s[6],
    double ds[6], double *Ay, double *dr_out)
{
	double c1, c2, M, a, b, I, u, df, ff, dr;

	c1 = o->v.Caf / (1 + o->v.Caf * o->v.Cf);
	c2 = o->v.Car / (1 + o->v.Car * o->v.Cr);
	M = o->v.M;
	a = o->v.a;
	b = o->v.b;
	I = o->v.I;
	u = o->u;
	df = ref_df(o, t, tm);
	ff = ref_rear(o, ref_df(o, t - o->l->delay, tm - o->l->delay));
	if (o->l->lag > 0) {
		ds[5] = (ff - s[5]) / o->l->lag;
		ff = s[5];
	} else
		ds[5] = 0;
	dr = ff + o->l->kr * s[1];
	ds[0] = (c1 * df + c2 * dr - (c1 + c2) * s[0] -
	    (u * M + (a * c1 - b * c2) / u) * s[1]) / (u * M);
	ds[1] = (a * c1 * df - b * c2 * dr - (a * c1 - b * c2) * s[0] -
	    (a * a * c1 + b * b * c2) / u * s[1]) / I;
	ds[2] = s[1];
	ds[3] = u * cos(s[2] + s[0]);
	ds[4] = u * sin(s[2] + s[0]);
	if (Ay != NULL)
		*Ay = u * (ds[0] + s[1]);
	if (dr_out != NULL)
		*dr_out = dr;
}

/* One RK4 step from t; the inputs' pieces are those of mid-step. */
static void
ref_step(const struct ref *o, double t, double s[6], double h)
{
	double k1[6], k2[6], k3[6], k4[6], y[6], tm;
	int i;

	tm = t + h / 2;
	ref_rhs(o, t, tm, s, k1, NULL, NULL);
	for (i = 0; i < 6; i++)
		y[i] = s[i] + h / 2 * k1[i];
	ref_rhs(o, t + h / 2, tm, y, k2, NULL, NULL);
	for (i = 0; i < 6; i++)
		y[i] = s[i] + h / 2 * k2[i];
	ref_rhs(o, t + h / 2, tm, y, k3, NULL, NULL);
	for (i = 0; i < 6; i++)
		y[i] = s[i] + h * k3[i];
	ref_rhs(o, t + h, tm, y, k4, NULL, NULL);
	for (i = 0; i < 6; i++)
		s[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

/* ----------------------------------------------------------- the checks */

/* A drive's samples, allocated for its span. */
struct run {
	size_t n;
	double *t, *df, *dr, *beta, *r, *Ay, *psi, *x, *y;
	struct drive_metrics met;
	int rc;
	const char *why;
};

static void
run_drive(struct run *R, const struct law *l, double u, double df,
    const struct drive_man *m, double span, double dt)
{
	struct drive_out o;
	size_t cap;

	cap = drive_samples(m, l, df, span, dt);
	o.cap = cap;
	o.t = R->t = calloc(cap, sizeof(double));
	o.df = R->df = calloc(cap, sizeof(double));
	o.dr = R->dr = calloc(cap, sizeof(double));
	o.beta = R->beta = calloc(cap, sizeof(double));
	o.r = R->r = calloc(cap, sizeof(double));
	o.Ay = R->Ay = calloc(cap, sizeof(double));
	o.psi = R->psi = calloc(cap, sizeof(double));
	o.x = R->x = calloc(cap, sizeof(double));
	o.y = R->y = calloc(cap, sizeof(double));
	R->why = "";
	R->rc = drive_run(&T1, l, u, df, m, span, dt, &o, &R->n, &R->met,
	    &R->why);
}

static void
run_free(struct run *R)
{
	free(R->t);
	free(R->df);
	free(R->dr);
	free(R->beta);
	free(R->r);
	free(R->Ay);
	free(R->psi);
	free(R->x);
	free(R->y);
}

/*
 * Drive a manoeuvre and integrate it again by RK4 at H: compare every
 * output at every drive sample that falls on the RK4 grid (the whole
 * span when its pieces are multiples of DT), the states relative to
 * their largest value, the path in metres, and the peaks.
 */
static void
check_rk4(const char *name, const struct law *l, double u, double df,
    const struct drive_man *m, double span, double tol)
{
	struct run R;
	struct ref o;
	double s[6], ds[6], t, ay, dr, e[7], ymax[7], pk[3], want[7];
	double got[7];
	size_t i, step, nstep, every, ncmp;
	int k;
	static const char *nm[7] = { "beta", "r", "Ay", "psi", "df", "dr",
	    "path" };

	run_drive(&R, l, u, df, m, span, DT);
	if (!tap_ok(R.rc == 0 && R.n == (size_t)lround(span / DT) + 1,
	    "%s: drive runs on %zu samples (%s)", name, R.n, R.why)) {
		run_free(&R);
		return;
	}
	o.v = T1;
	o.l = l;
	o.m = *m;
	o.u = u;
	o.df = df;
	memset(s, 0, sizeof s);
	memset(e, 0, sizeof e);
	memset(ymax, 0, sizeof ymax);
	pk[0] = pk[1] = pk[2] = 0;
	nstep = (size_t)lround(span / H);
	every = (size_t)lround(DT / H);
	ncmp = 0;
	for (step = 0; step <= nstep; step++) {
		t = step * H;
		/* values just after t: the pieces of the step that follows */
		ref_rhs(&o, t, t + H / 2, s, ds, &ay, &dr);
		want[0] = s[0];
		want[1] = s[1];
		want[2] = ay;
		want[3] = s[2];
		want[4] = ref_df(&o, t, t + H / 2);
		want[5] = dr;
		pk[0] = fmax(pk[0], fabs(s[0]));
		pk[1] = fmax(pk[1], fabs(s[1]));
		pk[2] = fmax(pk[2], fabs(ay));
		if (step > 0) {
			/* and just before t, for a jump at a knot */
			ref_rhs(&o, t, t - H / 2, s, ds, &ay, NULL);
			pk[2] = fmax(pk[2], fabs(ay));
		}
		for (k = 0; k < 6; k++)
			ymax[k] = fmax(ymax[k], fabs(want[k]));
		if (step % every == 0) {
			i = step / every;
			got[0] = R.beta[i];
			got[1] = R.r[i];
			got[2] = R.Ay[i];
			got[3] = R.psi[i];
			got[4] = R.df[i];
			got[5] = R.dr[i];
			for (k = 0; k < 6; k++)
				e[k] = fmax(e[k], fabs(got[k] - want[k]));
			e[6] = fmax(e[6], hypot(R.x[i] - s[3], R.y[i] - s[4]));
			if (fabs(R.t[i] - t) > 1e-12)
				e[6] = HUGE_VAL;
			ncmp++;
		}
		if (step < nstep)
			ref_step(&o, t, s, H);
	}
	/* the two steer angles on one scale, the front amplitude's */
	ymax[4] = ymax[5] = fmax(ymax[4], ymax[5]);
	for (k = 0; k < 6; k++)
		tap_ok(e[k] <= tol * ymax[k], "%s: %s agrees with RK4 to %g "
		    "of its largest value (%.3g of %.3g) at %zu samples",
		    name, nm[k], tol, e[k], ymax[k], ncmp);
	tap_ok(e[6] <= 1e-6, "%s: the path agrees with RK4 within 1 um "
	    "(%.3g m)", name, e[6]);
	tap_abs(R.met.x_end, s[3], 1e-6, "%s: x_end", name);
	tap_abs(R.met.y_end, s[4], 1e-6, "%s: y_end", name);
	tap_abs(R.met.psi_end, s[2], tol * ymax[3], "%s: psi_end", name);
	/* a parabola through three samples: good to about (dt rate)^3 */
	tap_rel(R.met.beta_peak, pk[0], 1e-5, "%s: beta_peak against the "
	    "RK4 grid", name);
	tap_rel(R.met.r_peak, pk[1], 1e-5, "%s: r_peak", name);
	tap_rel(R.met.Ay_peak, pk[2], 1e-5, "%s: Ay_peak", name);
	run_free(&R);
}

/*
 * Every shape, and laws with delay, lag and feedback, against RK4.  The
 * drive is exact where the inputs are simple, so it must agree to the
 * RK4's own error; for a steer-angle law on a varying input the rear
 * input is taken by quadrature, good to about 1e-8 at dt = 0.01 s.
 */
#define EXACT	1e-9
#define QUAD	1e-8

static void
test_vs_rk4(void)
{
	struct drive_man m;
	struct law l;

	memset(&m, 0, sizeof m);
	law_init(&l, LAW_FRONT);
	m.shape = DRIVE_STEP;
	check_rk4("step, front", &l, 25, 1 * DEG, &m, 4, EXACT);

	law_init(&l, LAW_ZS);
	m.shape = DRIVE_SINE;
	m.f = 0.5;
	m.n = 2;
	check_rk4("sine 0.5 Hz x2, zs", &l, 25, 1 * DEG, &m, 6, EXACT);

	law_init(&l, LAW_CONST);
	l.k = -0.2;
	l.delay = 0.05;
	l.lag = 0.1;
	l.kr = 0.1;
	m.shape = DRIVE_LANE;
	m.T = 4;
	check_rk4("lane change 4 s, const -0.2 delay lag kr", &l, 20,
	    2 * DEG, &m, 6, EXACT);

	law_init(&l, LAW_HONDA);
	m.shape = DRIVE_RAMP;
	m.rate = 10 * DEG;
	check_rk4("ramp 10 deg/s to -15 deg, honda", &l, 15, -15 * DEG, &m,
	    4, QUAD);

	law_init(&l, LAW_HONDA);
	l.delay = 0.05;
	m.shape = DRIVE_LANE;
	m.T = 3;
	check_rk4("lane change 3 s to 20 deg, honda, delay", &l, 12,
	    20 * DEG, &m, 5, QUAD);

	law_init(&l, LAW_STEER_TABLE);
	l.lag = 0.08;
	l.kr = -0.05;
	m.shape = DRIVE_SINE;
	m.f = 1;
	m.n = 1;
	check_rk4("sine 1 Hz, steer table, lag, kr", &l, 20, 10 * DEG, &m, 3, QUAD);

	law_init(&l, LAW_CONST);
	l.k = 0.3;
	l.delay = 0.05;
	l.kr = 0.2;
	m.shape = DRIVE_STEP;
	check_rk4("step, const 0.3, delay and kr: a jump at the delay", &l,
	    25, 1 * DEG, &m, 3, EXACT);
}

/* The step against the closed-form step response of resp_at. */
static void
check_closed(const char *name, const struct law *l, double u, double df)
{
	struct drive_man m;
	struct resp rp;
	struct run R;
	const char *why;
	double b, r, ay, e[3], ymax[3];
	size_t i;

	memset(&m, 0, sizeof m);
	m.shape = DRIVE_STEP;
	run_drive(&R, l, u, df, &m, 5, 0.005);
	if (!tap_ok(R.rc == 0 && resp_init(&rp, &T1, l, u, df, &why) == 0,
	    "%s: drive and resp_init run", name)) {
		run_free(&R);
		return;
	}
	e[0] = e[1] = e[2] = ymax[0] = ymax[1] = ymax[2] = 0;
	for (i = 0; i < R.n; i++) {
		resp_at(&rp, R.t[i], &b, &r, &ay);
		e[0] = fmax(e[0], fabs(R.beta[i] - b));
		e[1] = fmax(e[1], fabs(R.r[i] - r));
		e[2] = fmax(e[2], fabs(R.Ay[i] - ay));
		ymax[0] = fmax(ymax[0], fabs(b));
		ymax[1] = fmax(ymax[1], fabs(r));
		ymax[2] = fmax(ymax[2], fabs(ay));
	}
	tap_ok(e[0] <= 1e-9 * ymax[0] && e[1] <= 1e-9 * ymax[1] &&
	    e[2] <= 1e-9 * ymax[2], "%s: beta, r, Ay equal the closed form "
	    "to 1e-9 (%.2g %.2g %.2g of %.2g %.2g %.2g)", name, e[0], e[1],
	    e[2], ymax[0], ymax[1], ymax[2]);
	run_free(&R);
}

static void
test_closed(void)
{
	struct law l;

	law_init(&l, LAW_FRONT);
	check_closed("front, 25 m/s", &l, 25, 1 * DEG);
	law_init(&l, LAW_ZS);
	check_closed("zs, 30 m/s", &l, 30, -2 * DEG);
	law_init(&l, LAW_HONDA);
	check_closed("honda step, 10 m/s", &l, 10, 20 * DEG);
	law_init(&l, LAW_CONST);
	l.k = -0.3;
	l.delay = 0.033;
	l.lag = 0.07;
	l.kr = 0.1;
	check_closed("const, delay, lag, kr", &l, 20, 1 * DEG);
	law_init(&l, LAW_CONST);
	l.k = 0.2;
	l.delay = 0.0123;
	check_closed("const, delay off the grid", &l, 20, 1 * DEG);
}

/*
 * A long step turn closes its circle: once the transient has died, the
 * centre of curvature (the cg moved by R = u / r_ss normal to its
 * direction psi + beta) stays put, every point lies R from it, and after
 * several laps the path is still on that circle.
 */
static void
test_circle(void)
{
	struct drive_man m;
	struct veh_steady st;
	struct law l;
	struct run R;
	const char *why;
	double u, df, Rr, cx, cy, th, ec, er, x0, y0;
	size_t i, i0;

	memset(&m, 0, sizeof m);
	m.shape = DRIVE_STEP;
	law_init(&l, LAW_FRONT);
	u = 20;
	df = 2 * DEG;
	run_drive(&R, &l, u, df, &m, 120, 0.01);
	if (!tap_ok(R.rc == 0 && veh_steady(&T1, &l, u, df, &st, &why) == 0,
	    "circle: drive and the steady turn run")) {
		run_free(&R);
		return;
	}
	Rr = st.R;
	i0 = R.n / 4;
	th = R.psi[i0] + R.beta[i0];
	cx = R.x[i0] - Rr * sin(th);
	cy = R.y[i0] + Rr * cos(th);
	ec = er = 0;
	for (i = i0; i < R.n; i++) {
		th = R.psi[i] + R.beta[i];
		ec = fmax(ec, hypot(R.x[i] - Rr * sin(th) - cx,
		    R.y[i] + Rr * cos(th) - cy));
		er = fmax(er, fabs(hypot(R.x[i] - cx, R.y[i] - cy) - Rr));
	}
	tap_ok(R.psi[R.n - 1] > 2 * 2 * PI, "circle: more than two laps "
	    "(psi_end %.1f rad)", R.psi[R.n - 1]);
	tap_ok(ec < 1e-6, "circle: the centre stays within 1 um (%.2g m)",
	    ec);
	tap_ok(er < 1e-6, "circle: every point lies R = %.3f m from it "
	    "within 1 um (%.2g m)", Rr, er);
	/* one lap on from a point the path comes back to it */
	x0 = R.x[i0];
	y0 = R.y[i0];
	er = HUGE_VAL;
	for (i = i0 + 1; i < R.n; i++) {
		if (R.psi[i] - R.psi[i0] > 2 * PI - 0.1 &&
		    R.psi[i] - R.psi[i0] < 2 * PI + 0.1)
			er = fmin(er, hypot(R.x[i] - x0, R.y[i] - y0));
	}
	tap_ok(er < u * 0.01, "circle: one lap on the path passes within a "
	    "step of where it was (%.3g m)", er);
	run_free(&R);
}

/* Knots off the grid, the sample count, the lane change's geometry. */
static void
test_grid(void)
{
	struct drive_man m;
	struct law l;
	struct run R;
	size_t i;
	int ok;

	memset(&m, 0, sizeof m);
	m.shape = DRIVE_LANE;
	m.T = 4;
	law_init(&l, LAW_CONST);
	l.k = 0.2;
	l.delay = 0.0123;
	run_drive(&R, &l, 25, 1 * DEG, &m, 6, 0.01);
	ok = R.rc == 0 && R.n == drive_samples(&m, &l, 1 * DEG, 6, 0.01);
	for (i = 1; ok && i < R.n; i++)
		ok = R.t[i] > R.t[i - 1] && R.t[i] - R.t[i - 1] <= 0.01 + 1e-15;
	tap_ok(ok && R.t[R.n - 1] == 6, "off-grid delay: %zu samples, steps "
	    "of at most dt, ending at the span", R.n);
	for (ok = 0, i = 0; i < R.n; i++)
		ok |= fabs(R.t[i] - 0.0123) < 1e-15 ||
		    fabs(R.t[i] - 4.0123) < 1e-15;
	tap_ok(ok, "off-grid delay: the delayed knots are samples");
	/* the lane change ends back on a straight line, moved over */
	tap_ok(R.met.y_end > 0 && fabs(R.r[R.n - 1]) < 0.05 * R.met.r_peak,
	    "lane change: ends moved to the left (y_end %.3f m), yaw dying "
	    "out", R.met.y_end);
	tap_rel(drive_df_at(&m, 1 * DEG, 1), 1 * DEG, 1e-15,
	    "lane change: df at T/4 is the amplitude");
	tap_abs(drive_df_at(&m, 1 * DEG, 5), 0, 0,
	    "lane change: df is 0 after T");
	run_free(&R);
}

/* Bad settings are refused with a reason. */
static void
test_refusals(void)
{
	struct drive_man m;
	struct law l;
	struct run R;
	const char *why;

	memset(&m, 0, sizeof m);
	law_init(&l, LAW_FRONT);
	m.shape = DRIVE_SINE;
	m.f = 0;
	m.n = 1;
	tap_ok(drive_validate(&m, &why) == -1 && strstr(why, "frequency"),
	    "sine at 0 Hz refused");
	m.f = 1;
	m.n = 0;
	tap_ok(drive_validate(&m, &why) == -1 && strstr(why, "periods"),
	    "sine with no period refused");
	m.shape = DRIVE_LANE;
	m.T = 0.01;
	tap_ok(drive_validate(&m, &why) == -1, "lane change of 10 ms refused");
	m.shape = DRIVE_RAMP;
	m.rate = -1;
	tap_ok(drive_validate(&m, &why) == -1, "negative rate refused");
	m.rate = NAN;
	tap_ok(drive_validate(&m, &why) == -1, "NaN rate refused");
	m.shape = DRIVE_STEP;
	tap_ok(drive_samples(&m, &l, 1 * DEG, 0, 0.01) == 0 &&
	    drive_samples(&m, &l, 1 * DEG, 1, 0) == 0 &&
	    drive_samples(&m, &l, 1 * DEG, 1e9, 0.01) == 0,
	    "empty, stepless or endless spans have no samples");
	run_drive(&R, &l, 0.5, 1 * DEG, &m, 2, 0.01);
	tap_ok(R.rc == -1 && strstr(R.why, "speed") != NULL,
	    "speed below 1 m/s refused (%s)", R.why);
	run_free(&R);
	/* far above u_crit the response overflows: refused, not Inf */
	{
		struct veh_params v = T1;
		struct drive_out o;
		struct drive_metrics met;
		double t[2];
		size_t n;

		memset(&o, 0, sizeof o);
		o.cap = 1;
		o.t = t;
		tap_ok(drive_run(&v, &l, 25, 1 * DEG, &m, 2, 0.01, &o, &n,
		    &met, &why) == -1 && strstr(why, "arrays") != NULL,
		    "too small arrays refused");
		v.b = 0.3;	/* strongly oversteering */
		v.a = 2.2;
		o.cap = 1000000;
		o.t = NULL;
		tap_ok(drive_run(&v, &l, 150, 1 * DEG, &m, 500, 0.01, &o, &n,
		    &met, &why) == -1 && strstr(why, "unstable") != NULL,
		    "an overflowing response is refused (%s)", why);
	}
}

int
main(void)
{
	test_vs_rk4();
	test_closed();
	test_circle();
	test_grid();
	test_refusals();
	return (tap_done());
}
