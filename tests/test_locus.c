/*
 * test_locus.c -- unit tests of the poles and gains against speed and of
 * the exact peaks of a drive: the eigenvalues of (7) (with the yaw-rate
 * feedback, and the lag's pole) against the quadratic formula on a state
 * matrix written out here; wn and zeta, for unstable pairs too; the
 * static margin against its definition and K; the steady-state gains
 * against (8), (9) and (7a), and the yaw-rate gain's peak at u_char; and
 * drive_run()'s beta_peak, r_peak and Ay_peak against the maxima of an
 * independent solution (Duhamel's integral of the closed-form step
 * response resp_at, by Gauss-Legendre quadrature, maximised by golden
 * section), to 1e-9.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"
#include "tests/fixture.h"
#include "tests/tap.h"

#define G	MDL_G
#define DEG	MDL_DEG

/* ------------------------------------------------------------ the poles */

/* (7) written out again, with delta_r += kr r: the poles as (re, im) pairs. */
static void
ref_poles(const struct veh_params *v, double kr, double u, double re[2],
    double im[2])
{
	double c1, c2, a11, a12, a21, a22, tr, det, disc;

	c1 = v->Caf / (1 + v->Caf * v->Cf);
	c2 = v->Car / (1 + v->Car * v->Cr);
	a11 = -(c1 + c2) / (v->M * u);
	a12 = -1 - (v->a * c1 - v->b * c2) / (v->M * u * u) +
	    c2 * kr / (v->M * u);
	a21 = -(v->a * c1 - v->b * c2) / v->I;
	a22 = -(v->a * v->a * c1 + v->b * v->b * c2) / (v->I * u) -
	    v->b * c2 * kr / v->I;
	tr = a11 + a22;
	det = a11 * a22 - a12 * a21;
	disc = tr * tr / 4 - det;
	if (disc >= 0) {
		re[0] = tr / 2 + sqrt(disc);
		re[1] = tr / 2 - sqrt(disc);
		im[0] = im[1] = 0;
	} else {
		re[0] = re[1] = tr / 2;
		im[0] = sqrt(-disc);
		im[1] = -im[0];
	}
}

/* The poles of mdl_poles() against the quadratic formula. */
static void
check_poles(const char *name, const struct veh_params *v,
    const struct law *l)
{
	struct mdl_poles po;
	double re[2], im[2], us[] = { 1, 5, 12.5, 25, 40, 60, 100 }, scale;
	const char *why;
	size_t i;
	int j, bad, badw;

	bad = badw = 0;
	for (i = 0; i < sizeof us / sizeof us[0]; i++) {
		if (mdl_poles(v, l, us[i], &po, &why) == -1) {
			bad++;
			continue;
		}
		ref_poles(v, l->kr, us[i], re, im);
		scale = hypot(re[1], im[1]);
		for (j = 0; j < 2; j++)
			if (fabs(po.re[j] - re[j]) > 1e-9 * scale ||
			    fabs(po.im[j] - im[j]) > 1e-9 * scale)
				bad++;
		if (po.n != (l->lag > 0 ? 3 : 2) ||
		    (po.n == 3 && (po.re[2] != -1 / l->lag || po.im[2] != 0)))
			bad++;
		/* wn^2 = lambda1 lambda2, 2 zeta wn = -(lambda1 + lambda2) */
		if (re[0] * re[1] + im[0] * im[0] > 0) {
			if (po.wn.none != NULL || po.zeta.none != NULL ||
			    fabs(po.wn.value * po.wn.value - (re[0] * re[1] +
			    im[0] * im[0])) > 1e-9 * scale * scale ||
			    fabs(2 * po.zeta.value * po.wn.value + re[0] +
			    re[1]) > 1e-9 * scale)
				badw++;
		} else if (po.wn.none == NULL || po.zeta.none == NULL)
			badw++;
		if (po.stable != (re[0] < 0 && re[1] < 0))
			bad++;
	}
	tap_ok(bad == 0, "%s: the poles at 1 to 100 m/s agree with the "
	    "quadratic formula to 1e-9", name);
	tap_ok(badw == 0, "%s: wn^2 is the poles' product and 2 zeta wn "
	    "minus their sum, to 1e-9", name);
}

static void
test_poles(void)
{
	struct veh_params over = T1;
	struct law l;
	struct mdl_poles a, b, loc[60];
	const char *why;
	int i, same;

	law_init(&l, LAW_FRONT);
	check_poles("table1, front", &T1, &l);
	l.kr = 0.1;
	check_poles("table1, feedback 0.1", &T1, &l);
	l.kr = -0.15;
	check_poles("table1, feedback -0.15", &T1, &l);
	l = mklaw(LAW_CONST, 0.3);
	l.lag = 0.08;
	check_poles("table1, const 0.3 lag 0.08", &T1, &l);
	over.a = 1.5;
	over.b = 1.04;
	law_init(&l, LAW_FRONT);
	check_poles("oversteer, front", &over, &l);
	l.kr = 0.12;
	check_poles("oversteer, feedback 0.12", &over, &l);

	/* feed-forward moves no pole: zero sideslip's locus is front steer's */
	law_init(&l, LAW_FRONT);
	same = 1;
	for (i = 1; i <= 60; i++) {
		struct law zs;

		law_init(&zs, LAW_ZS);
		zs.delay = 0.05;
		if (mdl_poles(&T1, &l, i, &a, &why) == -1 ||
		    mdl_poles(&T1, &zs, i, &b, &why) == -1 ||
		    a.re[0] != b.re[0] || a.re[1] != b.re[1] ||
		    a.im[0] != b.im[0] || a.n != b.n)
			same = 0;
	}
	tap_ok(same, "zero sideslip with a delay has front steer's poles at "
	    "1 to 60 m/s");

	/* the oversteering car's real pole crosses 0 at u_crit (35) */
	{
		struct mdl_opt uc;
		double K;

		K = veh_K(&over);
		mdl_ucrit(&over, &l, 0, &uc, &why);
		tap_rel(uc.value, sqrt(-G * veh_L(&over) / K), 1e-12,
		    "oversteer: u_crit is (35)");
		mdl_poles(&over, &l, uc.value * (1 - 1e-6), &a, &why);
		mdl_poles(&over, &l, uc.value * (1 + 1e-6), &b, &why);
		tap_ok(a.stable && !b.stable && a.re[0] < 0 && b.re[0] > 0 &&
		    a.im[0] == 0 && b.im[0] == 0, "oversteer: a real pole "
		    "crosses 0 at u_crit (%.3g, %.3g)", a.re[0], b.re[0]);
		tap_ok(a.wn.none == NULL && b.wn.none != NULL,
		    "oversteer: wn exists just below u_crit, not above");
	}

	/* the locus: its speeds and each point as mdl_poles() */
	l.kr = 0.05;
	tap_ok(mdl_locus(&T1, &l, 1, 60, 60, loc, &why) == 0,
	    "locus 1 to 60 m/s, 60 speeds");
	same = 1;
	for (i = 0; i < 60; i++) {
		mdl_poles(&T1, &l, 1 + i, &a, &why);
		if (fabs(loc[i].u - (1 + i)) > 1e-12 || loc[i].re[0] !=
		    a.re[0] || loc[i].re[1] != a.re[1] || loc[i].im[0] !=
		    a.im[0])
			same = 0;
	}
	tap_ok(same, "locus: speed i is 1 + i m/s, with its poles");
	REFUSED(mdl_locus(&T1, &l, 10, 5, 60, loc, &why),
	    "locus refuses U1 < U0 (%s)", why);
	REFUSED(mdl_locus(&T1, &l, 0.5, 5, 60, loc, &why),
	    "locus refuses a speed below 1 m/s (%s)", why);
	REFUSED(mdl_locus(&T1, &l, 1, 5, 1, loc, &why),
	    "locus refuses one speed (%s)", why);
	REFUSED(mdl_locus(&T1, &l, 1, 5, LOCUS_MAX + 1, loc, &why),
	    "locus refuses more than %d speeds (%s)", LOCUS_MAX, why);
}

/* The unstable car with complex poles: wn and zeta < 0, in the readouts. */
static void
test_unstable_pair(void)
{
	struct mdl_readouts ro;
	struct law l;
	double re[2], im[2], wn;
	const char *why;

	l = mklaw(LAW_CONST, 0.17071);
	l.kr = -0.114;
	if (mdl_update(&T1, &l, 56.45, 1 * DEG, &ro, &why) == -1) {
		tap_ok(0, "const 0.17071 feedback -0.114 at 56.45 m/s: %s", why);
		return;
	}
	ref_poles(&T1, l.kr, 56.45, re, im);
	tap_ok(!ro.stable && im[0] != 0 && re[0] > 0, "const 0.17071 "
	    "feedback -0.114 at 56.45 m/s: unstable, complex poles");
	wn = sqrt(re[0] * re[0] + im[0] * im[0]);
	tap_ok(ro.wn.none == NULL && ro.zeta.none == NULL,
	    "the unstable pair has wn and zeta");
	tap_rel(ro.wn.value, wn, 1e-9, "wn = |lambda|");
	tap_rel(ro.zeta.value, -re[0] / wn, 1e-9, "zeta = -Re lambda / |lambda|");
	tap_ok(ro.zeta.value < 0 && ro.zeta.value > -1, "-1 < zeta < 0 "
	    "(got %.6g)", ro.zeta.value);
}

/* ---------------------------------------------------- static margin, gains */

static void
test_sm(void)
{
	struct veh_params over = T1, neutral = { 1400, 1, 1.5, 2000, 60000,
	    40000, 0, 0 }, comp = T1;
	struct mdl_readouts ro;
	struct law l;
	double c1, c2, xn;
	const char *why;

	/* the neutral-steer point: no yaw moment from a side force there */
	c1 = T1.Caf;
	c2 = T1.Car;
	xn = (T1.a + T1.b) * c2 / (c1 + c2);
	tap_rel(veh_SM(&T1), (xn - T1.a) / (T1.a + T1.b), 1e-12,
	    "table1: SM is the neutral-steer point behind the cg over L");
	tap_ok(veh_SM(&T1) > 0 && veh_K(&T1) > 0, "table1: SM > 0, "
	    "understeer (%.4g)", veh_SM(&T1));
	tap_rel(veh_SM(&T1), veh_K(&T1) * c1 * c2 / (T1.M * G * (c1 + c2)),
	    1e-12, "table1: SM = K C'af C'ar / (M g (C'af + C'ar))");
	over.a = 1.5;
	over.b = 1.04;
	tap_ok(veh_SM(&over) < 0 && veh_K(&over) < 0, "oversteer: SM < 0");
	tap_ok(veh_SM(&neutral) == 0 && veh_K(&neutral) == 0,
	    "a C'af = b C'ar: SM is exactly 0, as K");
	comp.Cf = 2e-6;
	comp.Cr = 1e-6;
	c1 = comp.Caf / (1 + comp.Caf * comp.Cf);
	c2 = comp.Car / (1 + comp.Car * comp.Cr);
	tap_rel(veh_SM(&comp), (comp.b * c2 - comp.a * c1) / ((c1 + c2) *
	    (comp.a + comp.b)), 1e-12, "compliance: SM with C'af, C'ar (6)");
	law_init(&l, LAW_FRONT);
	mdl_update(&T1, &l, 25, DEG, &ro, &why);
	tap_ok(ro.SM == veh_SM(&T1), "the readouts carry SM");
}

/* r_ss / df at speed u, from the readouts. */
static double
rgain(const struct law *l, double u)
{
	struct mdl_readouts ro;
	const char *why;

	if (mdl_update(&T1, l, u, DEG, &ro, &why) == -1 || ro.r_ss.none)
		return (NAN);
	return (ro.r_ss.value / DEG);
}

static void
test_gains(void)
{
	struct mdl_readouts ro;
	struct law l;
	double L, K, c1, c2, u, r, beta, lo, hi, x1, x2, f1, f2, gr;
	const char *why;
	int i, bad;

	L = T1.a + T1.b;
	c1 = T1.Caf;
	c2 = T1.Car;
	K = T1.M * T1.b / (L * c1) - T1.M * T1.a / (L * c2);
	l = mklaw(LAW_CONST, 0.2);
	bad = 0;
	for (i = 1; i <= 60; i++) {
		u = i;
		mdl_update(&T1, &l, u, DEG, &ro, &why);
		r = u * (1 - 0.2) / (L + u * u * K);	/* (8), per rad */
		beta = (c1 + c2 * 0.2 - (u * T1.M + (T1.a * c1 - T1.b * c2) /
		    u) * r) / (c1 + c2);	/* (7a) at rest */
		if (ro.r_ss.none || ro.Ay_ss.none || ro.beta_ss.none ||
		    fabs(ro.r_ss.value / DEG - r) > 1e-9 * fabs(r) ||
		    fabs(ro.Ay_ss.value / DEG - u * r) > 1e-9 * fabs(u * r) ||
		    fabs(ro.beta_ss.value / DEG - beta) > 1e-9 * (fabs(beta) +
		    fabs(r)))
			bad++;
	}
	tap_ok(bad == 0, "const 0.2: r_ss/df, Ay_ss/df and beta_ss/df at 1 to "
	    "60 m/s are (8), (9) and (7a) to 1e-9");

	/* the yaw-rate gain peaks at u_char (29): golden section on it */
	law_init(&l, LAW_FRONT);
	gr = (sqrt(5) - 1) / 2;
	lo = 1;
	hi = 60;
	x1 = hi - gr * (hi - lo);
	x2 = lo + gr * (hi - lo);
	f1 = rgain(&l, x1);
	f2 = rgain(&l, x2);
	for (i = 0; i < 80; i++) {
		if (f1 > f2) {
			hi = x2;
			x2 = x1;
			f2 = f1;
			x1 = hi - gr * (hi - lo);
			f1 = rgain(&l, x1);
		} else {
			lo = x1;
			x1 = x2;
			f1 = f2;
			x2 = lo + gr * (hi - lo);
			f2 = rgain(&l, x2);
		}
	}
	mdl_update(&T1, &l, 25, DEG, &ro, &why);
	tap_rel((lo + hi) / 2, sqrt(G * L / (K * G)), 1e-6,
	    "front: the yaw-rate gain peaks at (29) u_char");
	tap_rel(ro.uchar.value, sqrt(G * L / (K * G)), 1e-12,
	    "front: the readout u_char is (29)");
}

/* ----------------------------------------------------- the exact peaks */

/*
 * An independent drive: the response of a linear system to an input
 * df(t) continuous from df(0+) = d0 is d0 y_s(t) + int_0^t y_s(t - s)
 * df'(s) ds, y_s the response to a unit step, which resp_at gives in
 * closed form.  The integral is 8-point Gauss-Legendre on panels of at
 * most 5 ms, split where y_s jumps (Ay at the rear delay) and where
 * df' does (the manoeuvre's end).
 */
struct ref {
	struct resp unit;	/* step response per rad */
	struct drive_man m;
	double df, t1, delay;
};

static const double gx[8] = {
	-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
	-0.1834346424956498, 0.1834346424956498, 0.5255324099163290,
	0.7966664774136267, 0.9602898564975363
};
static const double gw[8] = {
	0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
	0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
	0.2223810344533745, 0.1012285362903763
};

/* One output of the unit step response at time t. */
static double
unit_at(const struct ref *o, enum resp_var var, double t)
{
	double y[3];

	resp_at(&o->unit, t, &y[0], &y[1], &y[2]);
	return (y[var] / o->unit.df);
}

/* df'(s) of the manoeuvre, on [0, t1). */
static double
rate_at(const struct ref *o, double s)
{
	double w;

	switch (o->m.shape) {
	case DRIVE_RAMP:
		return (o->df > 0 ? o->m.rate : -o->m.rate);
	case DRIVE_LANE:
		w = 2 * MDL_PI / o->m.T;
		return (o->df * w * cos(w * s));
	case DRIVE_SINE:
		w = 2 * MDL_PI * o->m.f;
		return (o->df * w * cos(w * s));
	default:
		return (0);
	}
}

/* int_a^b y_s(t - s) df'(s) ds, smooth on [a, b]. */
static double
panel(const struct ref *o, enum resp_var var, double t, double a, double b)
{
	double s, h, c, x;
	int n, i, q;

	if (b <= a)
		return (0);
	n = (int)ceil((b - a) / 0.005);
	h = (b - a) / n;
	for (s = 0, i = 0; i < n; i++)
		for (q = 0; q < 8; q++) {
			c = a + h * (i + 0.5);
			x = c + h / 2 * gx[q];
			s += h / 2 * gw[q] * unit_at(o, var, t - x) *
			    rate_at(o, x);
		}
	return (s);
}

/* The response at t, from the left (left = 1) or the right of t. */
static double
ref_at(const struct ref *o, enum resp_var var, double t, int left)
{
	double e, b, cut, y;

	e = left ? 1e-13 : 0;
	y = o->m.shape == DRIVE_STEP ? o->df * unit_at(o, var, t - e) : 0;
	if (o->m.shape == DRIVE_STEP)
		return (y);
	b = fmin(t, o->t1);
	/* y_s(t - s) jumps at t - s = delay, s = t - delay */
	cut = t - o->delay;
	if (o->delay > 0 && cut > 0 && cut < b) {
		y += panel(o, var, t, 0, cut - (left ? 0 : e));
		y += panel(o, var, t, cut - (left ? 0 : e), b);
	} else
		y += panel(o, var, t, 0, b);
	return (y);
}

/* The largest |y| over [a, b] of a smooth stretch: a scan, then golden section. */
static double
ref_max(const struct ref *o, enum resp_var var, double a, double b)
{
	double best, tb, t, y, lo, hi, x1, x2, f1, f2, gr;
	int i, n;

	n = (int)ceil((b - a) / 0.004);
	best = -1;
	tb = a;
	for (i = 0; i <= n; i++) {
		t = a + (b - a) * i / n;
		y = fabs(ref_at(o, var, t, i == n));
		if (y > best) {
			best = y;
			tb = t;
		}
	}
	gr = (sqrt(5) - 1) / 2;
	lo = fmax(a, tb - (b - a) / n);
	hi = fmin(b, tb + (b - a) / n);
	x1 = hi - gr * (hi - lo);
	x2 = lo + gr * (hi - lo);
	f1 = fabs(ref_at(o, var, x1, 0));
	f2 = fabs(ref_at(o, var, x2, 0));
	for (i = 0; i < 60; i++) {
		if (f1 > f2) {
			hi = x2;
			x2 = x1;
			f2 = f1;
			x1 = hi - gr * (hi - lo);
			f1 = fabs(ref_at(o, var, x1, 0));
		} else {
			lo = x1;
			x1 = x2;
			f1 = f2;
			x2 = lo + gr * (hi - lo);
			f2 = fabs(ref_at(o, var, x2, 0));
		}
	}
	return (fmax(best, fmax(f1, f2)));
}

/* The peak of one output over [0, span]: the smooth stretches between corners. */
static double
ref_peak(const struct ref *o, enum resp_var var, double span)
{
	double c[5], best, x;
	int n, i, j;

	n = 0;
	c[n++] = 0;
	if (o->t1 > 0 && o->t1 < span)
		c[n++] = o->t1;
	if (o->delay > 0 && o->delay < span)
		c[n++] = o->delay;
	if (o->delay > 0 && o->t1 > 0 && o->t1 + o->delay < span)
		c[n++] = o->t1 + o->delay;
	c[n++] = span;
	for (i = 1; i < n; i++)
		for (j = i; j > 0 && c[j - 1] > c[j]; j--) {
			x = c[j];
			c[j] = c[j - 1];
			c[j - 1] = x;
		}
	for (best = 0, i = 1; i < n; i++)
		best = fmax(best, ref_max(o, var, c[i - 1], c[i]));
	return (best);
}

/* drive_run()'s peaks at dt against the reference. */
static void
check_peaks(const char *name, const struct veh_params *v,
    const struct law *l, double u, double df, const struct drive_man *m,
    double span, double dt)
{
	struct ref o;
	struct drive_out out;
	struct drive_metrics met;
	const char *why;
	size_t n;

	memset(&out, 0, sizeof out);
	n = drive_samples(m, l, df, span, dt);
	out.cap = n;
	if (resp_init(&o.unit, v, l, u, DEG, &why) == -1 ||
	    drive_run(v, l, u, df, m, span, dt, &out, &n, &met, &why) == -1) {
		tap_ok(0, "%s: %s", name, why);
		return;
	}
	o.m = *m;
	o.df = df;
	o.t1 = drive_length(m, df);
	o.delay = l->delay;
	tap_rel(met.beta_peak, ref_peak(&o, RESP_BETA, span), 1e-9,
	    "%s: beta_peak is the exact solution's to 1e-9", name);
	tap_rel(met.r_peak, ref_peak(&o, RESP_R, span), 1e-9,
	    "%s: r_peak", name);
	tap_rel(met.Ay_peak, ref_peak(&o, RESP_AY, span), 1e-9,
	    "%s: Ay_peak", name);
}

static void
test_peaks(void)
{
	struct veh_params v = { 1756.9, 1.4294, 1.7821, 2022.9, 40479.8,
	    103783, 0, 0 };
	struct drive_man m;
	struct law l;

	/* the car: beta_peak 1.4% short at 0.02 s with the parabola */
	law_init(&l, LAW_PHASE);
	l.kr = 0.047;
	memset(&m, 0, sizeof m);
	m.shape = DRIVE_RAMP;
	m.rate = 49.43 * DEG;
	check_peaks("phase feedback 0.047, ramp 49.43 deg/s at 5.145 m/s",
	    &v, &l, 5.145, 5 * DEG, &m, 5 / 49.43 + 2, 0.02);

	law_init(&l, LAW_FRONT);
	m.shape = DRIVE_STEP;
	check_peaks("table1, front, step at 25 m/s", &T1, &l, 25, DEG, &m,
	    3, 0.02);
	l = mklaw(LAW_CONST, -0.3);
	l.delay = 0.13;
	check_peaks("table1, const -0.3 delay 0.13, step at 8 m/s", &T1, &l,
	    8, 2 * DEG, &m, 2, 0.02);

	m.shape = DRIVE_LANE;
	m.T = 2.5;
	law_init(&l, LAW_ZS);
	l.lag = 0.1;
	l.delay = 0.03;
	check_peaks("table1, zs lag 0.1 delay 0.03, lane change 2.5 s", &T1,
	    &l, 30, 2 * DEG, &m, 4, 0.02);

	m.shape = DRIVE_SINE;
	m.f = 1.3;
	m.n = 2;
	l = mklaw(LAW_CONST, 0.2);
	l.kr = 0.05;
	check_peaks("table1, const 0.2 feedback 0.05, 2 periods at 1.3 Hz",
	    &T1, &l, 20, -3 * DEG, &m, 3, 0.05);

	m.shape = DRIVE_RAMP;
	m.rate = 200 * DEG;
	law_init(&l, LAW_FRONT);
	check_peaks("table1, front, ramp 200 deg/s at 3 m/s", &T1, &l, 3,
	    5 * DEG, &m, 1.5, 0.1);
}

int
main(void)
{
	test_poles();
	test_unstable_pair();
	test_sm();
	test_gains();
	test_peaks();
	return (tap_done());
}
