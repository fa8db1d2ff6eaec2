/*
 * test_resp.c -- unit tests of the model's responses: the exact step
 * response (resp_at, resp_grid, the unrolled and the plain grid) against
 * an independent numerical integration, RK4 written here from (7)
 * itself, with delay, lag and feedback; the frequency response against
 * the simulated sinusoidal steady state; and the ISO metrics (t90, the
 * peak, the overshoot) against the closed form.
 */

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "model/model.h"
#include "model/model_int.h"
#include "tests/fixture.h"
#include "tests/tap.h"

/* ------------------------------------------------ an independent model */

/* (7) written out again, with the rear path simulated as it is defined. */
struct ode {
	struct veh_params v;
	double u, df, k, delay, lag, kr;
	int sine;	/* delta_f = df sin(w t) instead of a step */
	double w;	/* [rad/s] */
	int on;		/* step input: the delayed rear step is on */
};

/* The front steer input at t (zero before 0). */
static double
ode_df(const struct ode *o, double t)
{
	if (t < 0)
		return (0);
	return (o->sine ? o->df * sin(o->w * t) : o->df);
}

/*
 * The delayed front steer that drives the rear path.  For a step it is
 * switched per integration step (o->on), so that the switch falls on a
 * step boundary and RK4 keeps its order.
 */
static double
ode_dfd(const struct ode *o, double t)
{
	if (o->sine)
		return (ode_df(o, t - o->delay));
	return (o->on ? o->df : 0);
}

/*
 * Derivatives of (beta, r, w): w is the lagged rear feed-forward state
 * when o->lag > 0; delta_r = (lagged or delayed k delta_f) + kr r.
 * The delay is exact when it falls on a step boundary.
 */
static void
ode_rhs(const struct ode *o, double t, const double x[3], double dx[3],
    double *Ay)
{
	double c1, c2, M, a, b, I, u, df, ff, dr;

	c1 = o->v.Caf / (1 + o->v.Caf * o->v.Cf);	/* (6a) */
	c2 = o->v.Car / (1 + o->v.Car * o->v.Cr);	/* (6b) */
	M = o->v.M;
	a = o->v.a;
	b = o->v.b;
	I = o->v.I;
	u = o->u;
	df = ode_df(o, t);
	if (o->lag > 0) {
		ff = x[2];
		dx[2] = (o->k * ode_dfd(o, t) - x[2]) / o->lag;
	} else {
		ff = o->k * ode_dfd(o, t);
		dx[2] = 0;
	}
	dr = ff + o->kr * x[1];
	dx[0] = (c1 * df + c2 * dr - (c1 + c2) * x[0] -
	    (u * M + (a * c1 - b * c2) / u) * x[1]) / (u * M);
	dx[1] = (a * c1 * df - b * c2 * dr - (a * c1 - b * c2) * x[0] -
	    (a * a * c1 + b * b * c2) / u * x[1]) / I;
	if (Ay != NULL)
		*Ay = u * (dx[0] + x[1]);
}

/* One classical Runge-Kutta step of size h. */
static void
rk4_step(const struct ode *o, double t, double x[3], double h)
{
	double k1[3], k2[3], k3[3], k4[3], y[3];
	int i;

	ode_rhs(o, t, x, k1, NULL);
	for (i = 0; i < 3; i++)
		y[i] = x[i] + h / 2 * k1[i];
	ode_rhs(o, t + h / 2, y, k2, NULL);
	for (i = 0; i < 3; i++)
		y[i] = x[i] + h / 2 * k2[i];
	ode_rhs(o, t + h / 2, y, k3, NULL);
	for (i = 0; i < 3; i++)
		y[i] = x[i] + h * k3[i];
	ode_rhs(o, t + h, y, k4, NULL);
	for (i = 0; i < 3; i++)
		x[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

/*
 * Compare the exact step response with RK4 at h = 1e-4 over [0, T]:
 * the largest difference relative to the largest value, per output, at
 * every 100th step, both for resp_at and for resp_grid.
 */
static void
check_rk4(const char *name, const struct veh_params *v,
    const struct law *l, double u, double df, double T)
{
	struct resp rp;
	struct ode o;
	const char *why = "";
	double x[3], dx[3], h, t, ay, b, r, a, emax[3], gmax[3], ymax[3];
	double gb[401], gr[401], gay[401], kL, k;
	long i, n, every, non;
	int j;

	if (!tap_ok(resp_init(&rp, v, l, u, df, &why) == 0, "%s: resp_init",
	    name)) {
		printf("#   %s\n", why);
		return;
	}
	law_ratio(l, v, u, df, &k, &kL, &why);
	o.v = *v;
	o.u = u;
	o.df = df;
	o.k = k;
	o.delay = l->delay;
	o.lag = l->lag;
	o.kr = l->kr;
	o.sine = 0;
	o.w = 0;
	h = 1e-4;
	n = lround(T / h);
	non = lround(l->delay / h);
	every = n / 400;
	resp_grid(&rp, every * h, 401, gb, gr, gay);
	x[0] = x[1] = x[2] = 0;
	for (j = 0; j < 3; j++)
		emax[j] = gmax[j] = ymax[j] = 0;
	for (i = 0; i <= n; i++) {
		t = i * h;
		o.on = i >= non;
		if (i % every == 0 && i / every <= 400) {
			/* just after the step: the RHS at t with the input on */
			ode_rhs(&o, t, x, dx, &ay);
			resp_at(&rp, t, &b, &r, &a);
			emax[0] = fmax(emax[0], fabs(b - x[0]));
			emax[1] = fmax(emax[1], fabs(r - x[1]));
			emax[2] = fmax(emax[2], fabs(a - ay));
			j = (int)(i / every);
			gmax[0] = fmax(gmax[0], fabs(gb[j] - x[0]));
			gmax[1] = fmax(gmax[1], fabs(gr[j] - x[1]));
			gmax[2] = fmax(gmax[2], fabs(gay[j] - ay));
			ymax[0] = fmax(ymax[0], fabs(x[0]));
			ymax[1] = fmax(ymax[1], fabs(x[1]));
			ymax[2] = fmax(ymax[2], fabs(ay));
		}
		rk4_step(&o, t, x, h);
	}
	tap_ok(emax[0] <= 1e-8 * ymax[0] && emax[1] <= 1e-8 * ymax[1] &&
	    emax[2] <= 1e-8 * ymax[2],
	    "%s: exact response = RK4 to 1e-8 (rel. %.1e %.1e %.1e)", name,
	    emax[0] / ymax[0], emax[1] / ymax[1], emax[2] / ymax[2]);
	tap_ok(gmax[0] <= 1e-8 * ymax[0] && gmax[1] <= 1e-8 * ymax[1] &&
	    gmax[2] <= 1e-8 * ymax[2],
	    "%s: resp_grid = RK4 to 1e-8 (rel. %.1e %.1e %.1e)", name,
	    gmax[0] / ymax[0], gmax[1] / ymax[1], gmax[2] / ymax[2]);
}

/* ----------------------------------------------------------------- tests */

/* The exact responses against RK4, for every kind of rear path. */
static void
test_vs_rk4(void)
{
	struct veh_params ov, cp;
	struct law l;
	struct resp rp;
	const char *why = "";
	double uc;

	ov = preset("oversteer");
	cp = preset("table1-comp");
	uc = sqrt(-MDL_G * veh_L(&ov) / veh_K(&ov));
	l = mklaw(LAW_FRONT, 0);
	check_rk4("front 25 m/s", &T1, &l, 25, MDL_DEG, 3);
	check_rk4("front 3 m/s (overdamped)", &T1, &l, 3, MDL_DEG, 1);
	check_rk4("front, negative step", &T1, &l, 25, -2 * MDL_DEG, 3);
	check_rk4("oversteer at u_crit", &ov, &l, uc, MDL_DEG, 3);
	check_rk4("oversteer above u_crit", &ov, &l, 1.3 * uc, MDL_DEG, 3);
	check_rk4("compliance", &cp, &l, 30, MDL_DEG, 3);
	l = mklaw(LAW_CONST, 0.4);
	check_rk4("k = 0.4", &T1, &l, 25, MDL_DEG, 3);
	l = mklaw(LAW_ZS, 0);
	check_rk4("zs 10 m/s", &T1, &l, 10, MDL_DEG, 3);
	l = mklaw(LAW_HONDA, 0);
	check_rk4("honda 15 deg", &T1, &l, 20, 15 * MDL_DEG, 3);
	l = mklaw(LAW_CONST, 0.3);
	l.delay = 0.1;
	check_rk4("delay 0.1 s", &T1, &l, 25, MDL_DEG, 3);
	l.delay = 0;
	l.lag = 0.15;
	check_rk4("lag 0.15 s (3-state)", &T1, &l, 25, MDL_DEG, 3);
	l.delay = 0.05;
	check_rk4("delay 0.05 s + lag 0.15 s", &T1, &l, 25, MDL_DEG, 3);
	l.delay = 0;
	l.lag = 0.01;
	check_rk4("lag 0.01 s", &T1, &l, 25, MDL_DEG, 3);
	/* a lag time constant equal to a real mode's: resonant forcing */
	l = mklaw(LAW_CONST, 0.3);
	resp_init(&rp, &T1, &l, 3, MDL_DEG, &why);
	l.lag = -1 / rp.lre[0];
	check_rk4("lag on the slow real mode", &T1, &l, 3, MDL_DEG, 1);
	l.lag = -1 / rp.lre[1];
	check_rk4("lag on the fast real mode", &T1, &l, 3, MDL_DEG, 1);
	l.lag = 0;
	l.kr = 0.15;
	check_rk4("feedback kr = 0.15", &T1, &l, 25, MDL_DEG, 3);
	l.kr = -0.3;
	check_rk4("feedback kr = -0.3 (unstable)", &T1, &l, 30, MDL_DEG, 3);
	l.kr = 0.1;
	l.lag = 0.05;
	l.delay = 0.02;
	check_rk4("feedback + lag + delay", &cp, &l, 30, MDL_DEG, 3);
}

/* The delayed step response is the undelayed one shifted. */
static void
test_delay_shift(void)
{
	struct law ld, lf, l0;
	struct resp rd, rf, r0;
	const char *why = "";
	double d, t, bd, rdl, ad, bf, rfr, af, b0, rr0, a0, bf2, rf2, af2;
	double err, scale;

	d = 0.137;
	ld = mklaw(LAW_CONST, 0.4);
	ld.delay = d;
	l0 = mklaw(LAW_CONST, 0.4);
	lf = mklaw(LAW_FRONT, 0);
	resp_init(&rd, &T1, &ld, 25, MDL_DEG, &why);
	resp_init(&r0, &T1, &l0, 25, MDL_DEG, &why);
	resp_init(&rf, &T1, &lf, 25, MDL_DEG, &why);
	err = scale = 0;
	for (t = 0; t < 3; t += 0.01) {
		resp_at(&rd, t, &bd, &rdl, &ad);
		resp_at(&rf, t, &bf, &rfr, &af);
		if (t >= d) {
			/* front part now + (full - front) shifted by d */
			resp_at(&r0, t - d, &b0, &rr0, &a0);
			resp_at(&rf, t - d, &bf2, &rf2, &af2);
			bf += b0 - bf2;
			rfr += rr0 - rf2;
			af += a0 - af2;
		}
		err = fmax(err, fabs(rdl - rfr) + fabs(ad - af) * 0.01 +
		    fabs(bd - bf));
		scale = fmax(scale, fabs(rdl));
	}
	tap_ok(err <= 1e-13 * (1 + scale) * 10,
	    "delayed response = front part + shifted rear part (err %.1e)", err);
	resp_at(&rd, d * (1 - 1e-12), NULL, &rdl, &ad);
	resp_at(&rf, d * (1 - 1e-12), NULL, &rfr, &af);
	tap_rel(ad, af, 1e-9, "before the delay only the front acts");
}

/* The frequency response against the simulated sinusoidal steady state. */
static void
check_freq(const char *name, const struct veh_params *v,
    const struct law *l, double u, double f)
{
	struct freq_point fp;
	struct ode o;
	const char *why = "";
	double x[3], dx[3], h, t, ay, T, sr, cr, sa, ca, k, kL;
	double gr, pr, ga, pa, wt;
	long i, n, n0;

	if (!tap_ok(freq_at(v, l, u, MDL_DEG, f, &fp, &why) == 0, "%s: freq_at",
	    name))
		return;
	law_ratio(l, v, u, MDL_DEG, &k, &kL, &why);
	o.v = *v;
	o.u = u;
	o.df = 1;
	o.k = k;
	o.delay = l->delay;
	o.lag = l->lag;
	o.kr = l->kr;
	o.sine = 1;
	o.on = 1;
	o.w = 2 * MDL_PI * f;
	T = 1 / f;
	h = T / 2000;
	/* settle for 12 s worth of whole periods, then project over 2 periods */
	n0 = 2000 * (long)ceil(12 * f);
	n = n0 + 4000;
	x[0] = x[1] = x[2] = 0;
	sr = cr = sa = ca = 0;
	for (i = 0; i < n; i++) {
		t = i * h;
		if (i >= n0) {
			ode_rhs(&o, t, x, dx, &ay);
			wt = o.w * t;
			sr += x[1] * sin(wt);
			cr += x[1] * cos(wt);
			sa += ay * sin(wt);
			ca += ay * cos(wt);
		}
		rk4_step(&o, t, x, h);
	}
	/* y = G sin(wt + phi): sum y sin -> G cos(phi) N/2, y cos -> G sin(phi) N/2 */
	gr = hypot(sr, cr) * 2 / 4000;
	pr = atan2(cr, sr);
	ga = hypot(sa, ca) * 2 / 4000;
	pa = atan2(ca, sa);
	tap_rel(fp.r_gain, gr, 1e-7, "%s, %g Hz: |r/df| = simulated amplitude",
	    name, f);
	tap_abs(remainder(fp.r_phase - pr, 2 * MDL_PI), 0, 1e-7,
	    "%s, %g Hz: phase of r/df = simulated", name, f);
	tap_rel(fp.ay_gain, ga, 1e-7, "%s, %g Hz: |Ay/df| = simulated amplitude",
	    name, f);
	tap_abs(remainder(fp.ay_phase - pa, 2 * MDL_PI), 0, 1e-7,
	    "%s, %g Hz: phase of Ay/df = simulated", name, f);
}

/* Frequency responses for the rear paths, and the phase law. */
static void
test_freq(void)
{
	struct law l;
	struct freq_point fp;
	struct mdl_readouts ro;
	const char *why = "";
	double k, kL;
	int fails;

	l = mklaw(LAW_FRONT, 0);
	check_freq("front", &T1, &l, 25, 1);
	check_freq("front", &T1, &l, 25, 0.3);
	l = mklaw(LAW_CONST, 0.3);
	l.delay = 0.08;
	check_freq("delay", &T1, &l, 25, 1);
	l.delay = 0;
	l.lag = 0.2;
	check_freq("lag", &T1, &l, 25, 2);
	l.lag = 0;
	l.kr = 0.1;
	check_freq("feedback", &T1, &l, 25, 1);

	/* The phase law: equal lags of r and Ay at f_eq. */
	l = mklaw(LAW_PHASE, 0);
	k = 0;
	fails = law_ratio(&l, &T1, 25, MDL_DEG, &k, &kL, &why) == -1;
	if (tap_ok(!fails && k > -1 && k < 1, "phase law at 25 m/s: k = %.4f",
	    k)) {
		freq_at(&T1, &l, 25, MDL_DEG, 1, &fp, &why);
		tap_abs(remainder(fp.r_phase - fp.ay_phase, 2 * MDL_PI), 0,
		    1e-10,
		    "phase law: r and Ay lag alike at 1 Hz");
		mdl_update(&T1, &l, 25, MDL_DEG, &ro, &why);
		tap_abs(ro.lag_r - ro.lag_Ay, 0, 1e-10,
		    "phase law: the lag readouts agree");
	}
	/* with the const law at that k, front steer is not equal */
	l = mklaw(LAW_FRONT, 0);
	mdl_update(&T1, &l, 25, MDL_DEG, &ro, &why);
	tap_ok(fabs(ro.lag_r - ro.lag_Ay) > 0.05,
	    "front steer: r and Ay lag differently at 1 Hz");
	/* where no k in [-1, 1] exists, a clear message */
	l = mklaw(LAW_PHASE, 0);
	fails = law_ratio(&l, &T1, 1, MDL_DEG, &k, &kL, &why) == -1;
	tap_ok(fails && strstr(why, "no k") != NULL,
	    "phase law without a root says so (%s)", fails ? why : "found");

	/* the lag readouts are at the frequency asked for, not the law's */
	l = mklaw(LAW_CONST, 0.2);
	l.delay = 0.05;
	fails = mdl_update_at(&T1, &l, 25, MDL_DEG, 2.5, &ro, &why) != 0 ||
	    freq_at(&T1, &l, 25, MDL_DEG, 2.5, &fp, &why) != 0;
	if (tap_ok(!fails, "mdl_update_at at 2.5 Hz runs")) {
		tap_abs(ro.f_lag, 2.5, 0, "mdl_update_at: f_lag = 2.5 Hz");
		tap_abs(ro.lag_r, -fp.r_phase, 1e-12,
		    "mdl_update_at: lag_r is minus freq_at's phase at 2.5 Hz");
		tap_abs(ro.lag_Ay, -fp.ay_phase, 1e-12,
		    "mdl_update_at: lag_Ay is minus freq_at's phase at 2.5 Hz");
	}
	l = mklaw(LAW_PHASE, 0);
	l.f_eq = 2;
	mdl_update_at(&T1, &l, 25, MDL_DEG, 2, &ro, &why);
	tap_abs(ro.lag_r - ro.lag_Ay, 0, 1e-10,
	    "phase law at 2 Hz: the lags read at 2 Hz agree");
	mdl_update(&T1, &l, 25, MDL_DEG, &ro, &why);
	tap_ok(ro.f_lag == MDL_F_EQ && fabs(ro.lag_r - ro.lag_Ay) > 1e-3,
	    "phase law at 2 Hz: mdl_update reads the lags at 1 Hz, unequal");
	fails = mdl_update_at(&T1, &l, 25, MDL_DEG, 0, &ro, &why) == -1;
	tap_ok(fails && strstr(why, "frequency") != NULL,
	    "mdl_update_at refuses a phase-lag frequency of 0 (%s)", why);
	fails = mdl_update_at(&T1, &l, 25, MDL_DEG, NAN, &ro, &why) == -1;
	tap_ok(fails && strstr(why, "frequency") != NULL,
	    "mdl_update_at refuses a NaN phase-lag frequency");
}

/* Response metrics of a step: t90, peak, overshoot, and with df negated. */
static void
test_metrics(void)
{
	struct law l;
	struct resp rp, rn;
	struct resp_metrics m, mn;
	const char *why = "";
	double y, t, ymax, tmax;
	int below;

	l = mklaw(LAW_FRONT, 0);
	resp_init(&rp, &T1, &l, 25, MDL_DEG, &why);
	resp_metrics(&rp, RESP_R, &m, &why);
	resp_at(&rp, m.t90.value, NULL, &y, NULL);
	tap_rel(y / m.ss.value, 0.9, 1e-10, "t90_r: r(t90) = 0.9 r_ss");
	below = 1;
	for (t = 0; t < m.t90.value * (1 - 1e-9); t += m.t90.value / 1000) {
		resp_at(&rp, t, NULL, &y, NULL);
		below &= y < 0.9 * m.ss.value;
	}
	tap_ok(below, "t90_r: below 90%% before it (dense check)");
	ymax = tmax = 0;
	for (t = 0; t < 3; t += 1e-4) {
		resp_at(&rp, t, NULL, &y, NULL);
		if (y > ymax) {
			ymax = y;
			tmax = t;
		}
	}
	tap_abs(m.tpeak.value, tmax, 2e-4, "r peak time = dense-grid maximum");
	tap_ok(m.peak.value >= ymax && m.peak.value - ymax < 1e-9 * ymax,
	    "r peak value = dense-grid maximum");
	tap_rel(m.overshoot.value, (m.peak.value - m.ss.value) / m.ss.value,
	    1e-12, "overshoot = (peak - ss) / ss");
	/* a negative step gives the same times */
	resp_init(&rn, &T1, &l, 25, -MDL_DEG, &why);
	resp_metrics(&rn, RESP_R, &mn, &why);
	tap_rel(mn.t90.value, m.t90.value, 1e-9, "negative df: same t90");
	tap_rel(mn.tpeak.value, m.tpeak.value, 1e-9, "negative df: same peak time");
	tap_rel(mn.peak.value, -m.peak.value, 1e-9, "negative df: peak negated");
}

/* Response metrics at their edges: at once, never, after a delay. */
static void
test_metrics_edges(void)
{
	struct veh_params v;
	struct law l;
	struct resp rp;
	struct resp_metrics m;
	const char *why = "";
	double y, t, yb;
	int ok, i, mono;

	/* Ay with the zs law starts above 90%: t90 = 0 (Figures 8b, 9) */
	l = mklaw(LAW_ZS, 0);
	resp_init(&rp, &T1, &l, 25, MDL_DEG, &why);
	resp_metrics(&rp, RESP_AY, &m, &why);
	resp_at(&rp, 0, NULL, NULL, &y);
	tap_ok(m.t90.none == NULL && m.t90.value == 0 && y >= 0.9 * m.ss.value,
	    "zs Ay starts at %.0f%% of steady state: t90 = 0",
	    100 * y / m.ss.value);
	/* overdamped and monotone at low speed: no peak */
	l = mklaw(LAW_FRONT, 0);
	ok = 0;
	for (i = 0; i < 20 && !ok; i++) {
		resp_init(&rp, &T1, &l, 2 + i, MDL_DEG, &why);
		if (rp.lim[0] != 0)
			break;
		mono = 1;
		yb = 0;
		for (t = 0; t < 5; t += 1e-3) {
			resp_at(&rp, t, NULL, &y, NULL);
			mono &= y >= yb && y <= rp.xss[1] * (1 + 1e-12);
			yb = y;
		}
		if (mono) {
			resp_metrics(&rp, RESP_R, &m, &why);
			ok = m.tpeak.none != NULL && m.overshoot.none != NULL;
			tap_ok(ok, "monotone r at %d m/s: no peak (%s)", 2 + i,
			    m.tpeak.none ? m.tpeak.none : "peak found");
		}
	}
	if (!ok)
		tap_ok(0, "found a monotone overdamped case");
	/* unstable: none */
	v = preset("oversteer");
	resp_init(&rp, &v, &l, 40, MDL_DEG, &why);
	resp_metrics(&rp, RESP_R, &m, &why);
	tap_ok(m.ss.none != NULL && m.t90.none != NULL && m.peak.none != NULL,
	    "unstable: no ss, t90 or peak (%s)", m.t90.none ? m.t90.none : "");
	/* delay: the Ay jump at the delay can be the 90% time */
	l = mklaw(LAW_CONST, 0.5);
	l.delay = 0.2;
	resp_init(&rp, &T1, &l, 25, MDL_DEG, &why);
	resp_metrics(&rp, RESP_AY, &m, &why);
	resp_at(&rp, m.t90.value, NULL, NULL, &y);
	tap_ok(m.t90.none == NULL && m.t90.value <= 0.2 + 1e-12 &&
	    y >= 0.9 * m.ss.value * (1 - 1e-9),
	    "delayed k = 0.5: Ay reaches 90%% at or before the delay (t90 = %.4f)",
	    m.t90.value);
	/* t90 of Ay against a dense-grid reading of the definition, k 0..0.6 */
	ok = 1;
	for (i = 0; i <= 12; i++) {
		l = mklaw(LAW_CONST, 0.05 * i);
		resp_init(&rp, &T1, &l, 25, MDL_DEG, &why);
		resp_metrics(&rp, RESP_AY, &m, &why);
		for (t = 0; t < 3; t += 1e-5) {
			resp_at(&rp, t, NULL, NULL, &y);
			if (y >= 0.9 * m.ss.value)
				break;
		}
		ok &= m.t90.none == NULL && m.t90.value <= t &&
		    m.t90.value > t - 1e-5 - 1e-12;
	}
	tap_ok(ok, "t90 of Ay = first 90%% crossing on a dense grid, k = 0..0.6");
	REFUSED(resp_metrics(&rp, (enum resp_var)7, &m, &why),
	    "metrics of an unknown output fail (%s)", why);
}

/* One output of the exact response at t, divided by its steady state. */
static double
norm_out(const struct resp *rp, enum resp_var var, double ss, double t)
{
	double b, r, ay;

	resp_at(rp, t, &b, &r, &ay);
	return ((var == RESP_BETA ? b : var == RESP_R ? r : ay) / ss);
}

/*
 * t90 and the peak of every output against a dense-grid reading of their
 * definitions (the first 90% crossing, the first maximum above the steady
 * state), over laws, speeds and steer amplitudes, oscillatory or not.
 */
static void
test_metrics_sweep(void)
{
	static const enum resp_var vars[3] = { RESP_BETA, RESP_R, RESP_AY };
	static const double us[5] = { 3, 6, 12, 25, 38 };
	struct law l;
	struct resp rp;
	struct resp_metrics m;
	const char *why = "";
	double h, t, y, yp, ypp, tpk, ypk;
	int i, j, k, n, nosc, nreal, ok90, okpk;

	ok90 = okpk = 1;
	n = nosc = nreal = 0;
	for (i = 0; i < 7; i++) {
		l = i < 3 ? mklaw(i == 0 ? LAW_FRONT : i == 1 ? LAW_ZS :
		    LAW_HONDA, 0) : mklaw(LAW_CONST, -0.3 + 0.3 * (i - 3));
		for (j = 0; j < 5; j++) {
			if (resp_init(&rp, &T1, &l, us[j], (1 + 3 * (j % 2)) *
			    MDL_DEG, &why) == -1)
				continue;
			nosc += rp.lim[0] != 0;
			nreal += rp.lim[0] == 0;
			for (k = 0; k < 3; k++) {
				resp_metrics(&rp, vars[k], &m, &why);
				if (m.t90.none != NULL || m.ss.value == 0)
					continue;
				n++;
				/* 90% at t90 and below it on a dense grid before */
				if (m.t90.value > 0) {
					y = norm_out(&rp, vars[k], m.ss.value,
					    m.t90.value);
					ok90 &= fabs(y - 0.9) < 1e-10;
					h = m.t90.value / 2000;
					for (t = 0; t < m.t90.value * (1 - 1e-9);
					    t += h)
						ok90 &= norm_out(&rp, vars[k],
						    m.ss.value, t) < 0.9;
				}
				/* the first dense-grid maximum above 1 */
				h = 2e-4;
				tpk = -1;
				ypk = yp = ypp = norm_out(&rp, vars[k],
				    m.ss.value, 0);
				for (t = h; t < 6; t += h) {
					y = norm_out(&rp, vars[k], m.ss.value, t);
					if (t > h && yp > ypp && yp >= y &&
					    yp > 1 + 1e-8) {
						tpk = t - h;
						ypk = yp;
						break;
					}
					ypp = yp;
					yp = y;
				}
				if (tpk < 0)
					okpk &= m.tpeak.none != NULL ||
					    m.overshoot.value < 1e-8;
				else
					okpk &= m.tpeak.none == NULL &&
					    fabs(m.tpeak.value - tpk) <= h &&
					    m.peak.value / m.ss.value >=
					    ypk * (1 - 1e-12) &&
					    m.peak.value / m.ss.value - ypk < 1e-6;
			}
		}
	}
	tap_ok(n > 40 && nosc > 10 && nreal > 0, "metrics sweep: %d outputs, "
	    "%d oscillatory and %d real-mode cases", n, nosc, nreal);
	tap_ok(ok90, "metrics sweep: t90 is the first 90%% crossing");
	tap_ok(okpk, "metrics sweep: the peak is the first maximum above ss");
}

/* resp_grid equals resp_at, a delay between samples included. */
static void
test_grid(void)
{
	struct law l;
	struct resp rp;
	const char *why = "";
	double b[2501], r[2501], a[2501], bb, rr, aa, err, sc;
	int i, c;

	for (c = 0; c < 3; c++) {
		l = mklaw(LAW_CONST, 0.3);
		if (c == 1)
			l.delay = 0.1234;
		if (c == 2) {
			l.delay = 0.0555;
			l.lag = 0.08;
			l.kr = 0.05;
		}
		resp_init(&rp, &T1, &l, 25, MDL_DEG, &why);
		resp_grid(&rp, 0.001, 2501, b, r, a);
		err = sc = 0;
		for (i = 0; i < 2501; i++) {
			resp_at(&rp, i * 0.001, &bb, &rr, &aa);
			err = fmax(err, fabs(rr - r[i]) / 0.08 + fabs(aa - a[i]) / 2 +
			    fabs(bb - b[i]) / 0.01);
		}
		(void)sc;
		tap_ok(err < 1e-11, "grid = closed form, case %d (err %.1e)", c, err);
	}
}

/*
 * The 4-way unrolled grid loop equals its plain one-sample-a-step form:
 * grid lengths that are and are not multiples of four, a delay that
 * falls inside a block of four, a lag, feedback, and a diverging
 * response held beyond tmax.
 */
static void
test_grid_plain(void)
{
	static const size_t ns[] = { 1, 2, 3, 4, 5, 7, 8, 9, 2501 };
	struct law l;
	struct resp rp;
	const char *why = "";
	double b[2501], r[2501], a[2501], err, sc;
	double pb[2501], pr[2501], pa[2501];
	size_t i, j;
	int c, bad;

	for (c = 0; c < 5; c++) {
		l = mklaw(LAW_CONST, 0.3);
		if (c == 1)
			l.delay = 0.0025;	/* between samples 2 and 3 */
		if (c == 2)
			l.lag = 0.08;
		if (c == 3) {
			l.delay = 0.0555;
			l.lag = 0.08;
			l.kr = 0.05;
		}
		if (c == 4)
			l.kr = -0.3;	/* grows: held beyond tmax */
		resp_init(&rp, &T1, &l, c == 4 ? 40 : 25, MDL_DEG, &why);
		bad = 0;
		for (j = 0; j < sizeof(ns) / sizeof(ns[0]); j++) {
			resp_grid(&rp, c == 4 ? 0.05 : 0.001, ns[j], b, r, a);
			resp_grid_plain(&rp, c == 4 ? 0.05 : 0.001, ns[j], pb,
			    pr,
			    pa);
			err = sc = 0;
			for (i = 0; i < ns[j]; i++)
				sc = fmax(sc,
				    fabs(a[i]) + fabs(r[i]) + fabs(b[i]));
			for (i = 0; i < ns[j]; i++)
				err = fmax(err, (fabs(a[i] - pa[i]) +
				    fabs(r[i] - pr[i]) + fabs(b[i] - pb[i])) /
				    (sc > 0 ? sc : 1));
			if (!(err < 1e-12)) {
				bad = 1;
				printf("# case %d, n = %zu: rel. difference "
				    "%.3g\n", c, ns[j], err);
			}
		}
		tap_ok(!bad, "unrolled grid = plain grid, case %d, 9 lengths",
		    c);
	}
	tap_ok(rp.tmax < 2500 * 0.05,
	    "the diverging case is held beyond tmax = %.3g s",
	    rp.tmax);
}

int
main(void)
{
	test_vs_rk4();
	test_delay_shift();
	test_freq();
	test_metrics();
	test_metrics_edges();
	test_metrics_sweep();
	test_grid();
	test_grid_plain();
	return (tap_done());
}
