/*
 * test_tyre.c -- unit tests of the saturating tyre and the car on it:
 * the Fiala force and its limit cases, the slip angle with compliance,
 * the handling diagram and the steady state against closed forms, the
 * largest steady lateral acceleration, every refusal, and the nonlinear
 * drive against an independent integration written here (classical RK4
 * at a fine step, the force written out again, the compliance solved
 * by bisection), and against the exact linear drive for the linear tyre.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"
#include "tests/fixture.h"
#include "tests/tap.h"

#define G	9.81
#define DEG	MDL_DEG
#define HRK	1e-4	/* RK4 step [s] */
#define DT	0.01	/* drive sample step [s] */

static void
test_force(void)
{
	double C = 61170, W = 1360 * G * 1.427 / 2.54, mu = 0.9, asl, a, f;
	double d, e, e0, mus;
	int i, ok;

	asl = 3 * mu * W / C;
	tap_abs(tyre_fiala(C, W, mu, 0), 0, 0, "force: 0 at zero slip");
	tap_rel(tyre_fiala_slope(C, W, mu, 0), -C, 1e-15,
	    "force: slope -C at zero slip, the paper's (2)");
	d = 1e-7;
	tap_rel((tyre_fiala(C, W, mu, d) - tyre_fiala(C, W, mu, -d)) / (2 * d),
	    -C, 1e-6, "force: its difference quotient at 0 is -C");
	tap_rel(tyre_fiala(C, W, mu, asl), -mu * W, 1e-14,
	    "force: -mu W at alpha_sl");
	tap_rel(tyre_fiala(C, W, mu, asl * (1 - 1e-9)), -mu * W, 1e-12,
	    "force: continuous at alpha_sl");
	tap_abs(tyre_fiala_slope(C, W, mu, asl * (1 - 1e-6)), 0, C * 1e-10,
	    "force: slope falls to 0 at alpha_sl");
	tap_rel(tyre_fiala(C, W, mu, 0.5), -mu * W, 0,
	    "force: -mu W beyond alpha_sl");
	tap_rel(tyre_fiala(C, W, mu, -0.5), mu * W, 0,
	    "force: +mu W for a large negative slip");
	for (ok = 1, i = -50; i <= 50; i++) {
		a = 1.2 * asl * i / 50;
		f = tyre_fiala(C, W, mu, a);
		if (fabs(f - ref_force(C, W, mu, a)) > 1e-9 * mu * W ||
		    f != -tyre_fiala(C, W, mu, -a) ||
		    fabs(f) > mu * W * (1 + 1e-15))
			ok = 0;
		/* the slope against a difference quotient */
		d = 1e-6 * asl;
		if (fabs(a) + d < asl && fabs(tyre_fiala_slope(C, W, mu, a) -
		    (tyre_fiala(C, W, mu, a + d) - tyre_fiala(C, W, mu, a - d)) /
		    (2 * d)) > 1e-6 * C)
			ok = 0;
	}
	tap_ok(ok, "force: the cubic is mu W (1 - (1 - |a|/a_sl)^3), odd, "
	    "bounded by mu W, its slope the derivative, at 101 slips");
	/* mu -> infinity: the linear tyre, the gap falling as |Fy|/(mu W) */
	a = 2 * DEG;
	e0 = NAN;
	for (ok = 1, i = 0; i <= 6; i++) {
		mus = mu * pow(10, i);
		e = (tyre_fiala(C, W, mus, a) + C * a) / (C * a);
		if (!(e > 0) || (i > 0 && fabs(e / e0 - 0.1) > 0.01))
			ok = 0;
		e0 = e;
	}
	tap_ok(ok && e < 1e-6, "force: as mu grows it tends to -C alpha, "
	    "the relative gap falling as 1/mu (%.3g at mu = %g)", e, mus);
	d = C * a / (mus * W);
	tap_rel(e, d / 3, 1e-5,
	    "force: the gap is (C alpha / W) / (3 mu) to first order");
}

static void
test_axle(void)
{
	struct veh_params v = T1;
	struct tyre ty = mktyre(TYRE_FIALA, 0.8, 0.9);
	double al, fy, ral, rfy, x, W;
	int i, sat, ok;

	v.Cf = 0.25 * DEG / 1000;
	v.Cr = 0.1 * DEG / 1000;
	W = veh_Wf(&v);
	for (ok = 1, i = -40; i <= 40; i++) {
		x = 0.25 * i / 40;
		tyre_axle(&v, &ty, 0, x, &al, &fy, &sat);
		ral = ref_slip(v.Caf, W, 0.8, v.Cf, x, &rfy);
		if (fabs(al - ral) > 1e-12 || fabs(al - x - v.Cf * fy) >
		    1e-12 || fabs(fy - rfy) > 1e-6)
			ok = 0;
		if (sat != (fabs(al) >= 3 * 0.8 * W / v.Caf))
			ok = 0;
	}
	tap_ok(ok, "axle: with compliance alpha = x + C_f Fy(alpha) to "
	    "1e-12 rad, as bisection finds it, at 81 slips into sliding");
	tyre_axle(&v, &ty, 0, -0.5, &al, &fy, &sat);
	tap_ok(sat && fy == 0.8 * W, "axle: a large slip slides at mu W");
	tap_rel(al, -0.5 + v.Cf * 0.8 * W, 1e-14,
	    "axle: sliding, the compliance steer is C_f mu W");
	v.Cf = 0;
	tyre_axle(&v, &ty, 0, 0.02, &al, &fy, &sat);
	tap_ok(al == 0.02 && fy == tyre_fiala(v.Caf, W, 0.8, 0.02),
	    "axle: without compliance the slip is x itself");
	ty.kind = TYRE_LINEAR;
	v.Cf = 0.25 * DEG / 1000;
	tyre_axle(&v, &ty, 0, 0.3, &al, &fy, &sat);
	tap_rel(fy, -veh_Caf_eff(&v) * 0.3, 1e-15,
	    "axle: the linear tyre gives (5a) with C'af of (6a), unbounded");
	tap_ok(!sat, "axle: the linear tyre never slides");
}

/* --------------------------------------------------------- steady state */

/* H = 3 mu K (1 - (1 - (Ay/g)/mu)^(1/3)), equal mu, no compliance. */
static double
closed_H(const struct veh_params *v, double mu, double y)
{
	double s = y < 0 ? -1 : 1;

	return (s * 3 * mu * veh_K(v) * (1 - cbrt(1 - fabs(y) / mu)));
}

static void
test_handling(void)
{
	struct veh_params v = T1;
	struct tyre ty = mktyre(TYRE_FIALA, 1.0, 1.0), tl;
	struct tyre_point pt, p1, p2;
	const char *why;
	double y, mu, r0, r1, K = veh_K(&T1);
	int i, ok;

	for (ok = 1, i = -19; i <= 19; i++) {
		y = 0.05 * i;
		if (tyre_handling(&v, &ty, y, &pt, &why) == -1 ||
		    fabs(pt.H - closed_H(&v, 1.0, y)) > 1e-12)
			ok = 0;
	}
	tap_ok(ok, "handling: equal mu, no compliance: H = 3 mu K (1 - (1 - "
	    "(Ay/g)/mu)^(1/3)) at 39 levels to 1e-12 rad");
	tyre_handling(&v, &ty, 0.9, &pt, &why);
	tap_rel(pt.Fyf, veh_Wf(&v) * 0.9, 1e-15, "handling: Fyf = Wf Ay/g");
	tap_rel(pt.Fyr, veh_Wr(&v) * 0.9, 1e-15, "handling: Fyr = Wr Ay/g");
	tap_rel(tyre_fiala(v.Caf, veh_Wf(&v), 1, pt.af), pt.Fyf, 1e-12,
	    "handling: the front slip angle carries Fyf");
	tap_rel(tyre_fiala(v.Car, veh_Wr(&v), 1, pt.ar), pt.Fyr, 1e-12,
	    "handling: the rear slip angle carries Fyr");
	/* K_local against a difference quotient of H */
	for (ok = 1, i = 0; i < 9; i++) {
		y = 0.1 * i;
		tyre_handling(&v, &ty, y, &pt, &why);
		tyre_handling(&v, &ty, y + 1e-6, &p1, &why);
		tyre_handling(&v, &ty, y - 1e-6, &p2, &why);
		if (fabs(pt.K_local - (p1.H - p2.H) / 2e-6) > 1e-6 * K)
			ok = 0;
	}
	tap_ok(ok, "handling: K_local is dH/d(Ay/g) at 9 levels");
	tyre_handling(&v, &ty, 0, &pt, &why);
	tap_rel(pt.K_local, K, 1e-14, "handling: K_local = K at Ay = 0");
	/* the difference from K Ay/g falls as (Ay/g)/mu: 1/3 of it here */
	for (ok = 1, mu = 0.25; mu <= 2; mu *= 2) {
		ty.mu_f = ty.mu_r = mu;
		tyre_handling(&v, &ty, 1e-3 * mu, &pt, &why);
		r0 = (pt.H - K * 1e-3 * mu) / (K * 1e-3 * mu) / 1e-3;
		tyre_handling(&v, &ty, 1e-4 * mu, &pt, &why);
		r1 = (pt.H - K * 1e-4 * mu) / (K * 1e-4 * mu) / 1e-4;
		if (fabs(r0 - 1.0 / 3) > 1e-3 || fabs(r1 - 1.0 / 3) > 1e-4)
			ok = 0;
	}
	tap_ok(ok, "handling: H / (K Ay/g) - 1 = (Ay/g)/(3 mu) to first "
	    "order, mu 0.25 to 2");
	/* compliance adds C_f Fyf - C_r Fyr */
	v.Cf = 0.25 * DEG / 1000;
	v.Cr = 0.1 * DEG / 1000;
	ty.mu_f = ty.mu_r = 1;
	tyre_handling(&v, &ty, 0.7, &pt, &why);
	tap_rel(pt.H, closed_H(&T1, 1, 0.7) + v.Cf * veh_Wf(&v) * 0.7 -
	    v.Cr * veh_Wr(&v) * 0.7, 1e-12,
	    "handling: compliance adds C_f Fyf - C_r Fyr");
	tyre_handling(&v, &ty, 0, &pt, &why);
	tap_rel(pt.K_local, veh_K(&v), 1e-14,
	    "handling: with compliance K_local = K of (11) at Ay = 0");
	tl = mktyre(TYRE_LINEAR, 1, 1);
	tyre_handling(&v, &tl, 1.7, &pt, &why);
	tap_rel(pt.H, veh_K(&v) * 1.7, 1e-14,
	    "handling: the linear tyre gives H = K Ay/g at any Ay");
	REFUSED(tyre_handling(&v, &ty, 1.0, &pt, &why),
	    "handling: Ay/g = mu refused (%s)", why);
	ty.mu_r = 0.8;
	REFUSED(tyre_handling(&v, &ty, -0.85, &pt, &why),
	    "handling: beyond the rear's mu refused (%s)", why);
	tap_ok(strstr(why, "rear") != NULL, "handling: ... naming the rear");
	tap_ok(tyre_limit(&T1, &ty) == -1 && (ty.mu_r = 1.2,
	    tyre_limit(&T1, &ty) == 1) && (ty.mu_r = 1,
	    tyre_limit(&T1, &ty) == 1) && tyre_limit(&T1, &tl) == 0,
	    "handling: the limit: rear with mu_r < mu_f, front with mu_f < "
	    "mu_r, front for Table 1 at equal mu (K > 0), none linear");
}

static void
test_steady(void)
{
	struct veh_params v = T1;
	struct tyre ty = mktyre(TYRE_FIALA, 1, 1), tl;
	struct law l = mklaw(LAW_FRONT, 0), lz = mklaw(LAW_ZS, 0);
	struct veh_steady st, sl;
	struct mdl_opt o;
	const char *why;
	double u = 25, L = veh_L(&T1), df, y, Kl, top, ymax;
	int i, ok;

	for (ok = 1, i = 1; i <= 12; i++) {
		df = i * 0.5 * DEG;
		if (tyre_steady(&v, &ty, &l, u, df, &st, NULL, &why) == -1) {
			ok = 0;
			break;
		}
		y = st.Ay / G;
		/* (df - dr) - L/R = H, front steer only */
		if (fabs(df - L * st.r / u - closed_H(&v, 1, y)) > 1e-12 ||
		    fabs(st.Ay - u * st.r) > 1e-12 || fabs(st.R - u / st.r) >
		    1e-9 * fabs(st.R))
			ok = 0;
	}
	tap_ok(ok, "steady: df - L/R = 3 mu K (1 - (1 - (Ay/g)/mu)^(1/3)) "
	    "for df 0.5 to 6 deg at 25 m/s");
	/* beta from the front axle too: alpha_f = beta + a r/u - df */
	tyre_steady(&v, &ty, &l, u, 3 * DEG, &st, &Kl, &why);
	{
		struct tyre_point pt;

		tyre_handling(&v, &ty, st.Ay / G, &pt, &why);
		tap_abs(st.beta + v.a * st.r / u - 3 * DEG, pt.af, 1e-12,
		    "steady: beta agrees with the front slip angle");
		tap_rel(Kl, pt.K_local, 1e-14,
		    "steady: K_local is the diagram's slope there");
	}
	/* the linear tyre is veh_steady() */
	tl = mktyre(TYRE_LINEAR, 1, 1);
	tyre_steady(&v, &tl, &lz, u, 2 * DEG, &st, &Kl, &why);
	veh_steady(&v, &lz, u, 2 * DEG, &sl, &why);
	tap_ok(st.r == sl.r && st.beta == sl.beta && Kl == veh_K(&v),
	    "steady: the linear tyre gives veh_steady() and K");
	/* small steer: the Fiala steady state tends to the linear one */
	tyre_steady(&v, &ty, &lz, u, 1e-4 * DEG, &st, NULL, &why);
	veh_steady(&v, &lz, u, 1e-4 * DEG, &sl, &why);
	tap_rel(st.r, sl.r, 1e-5, "steady: at 1e-4 deg the Fiala yaw rate "
	    "is the linear one");
	tap_abs(st.beta, 0, 1e-5 * L * st.r / u, "steady: ... and zero "
	    "sideslip holds there (%.3g rad)", st.beta);
	/* the zero-sideslip law leaves sideslip at 0.8 g */
	for (df = 1 * DEG; df < 20 * DEG; df += 0.01 * DEG)
		if (tyre_steady(&v, &ty, &lz, u, df, &st, NULL, &why) == -1 ||
		    st.Ay / G >= 0.8)
			break;
	tap_ok(st.Ay / G >= 0.8 && fabs(st.beta) > 0.1 * DEG,
	    "steady: zero sideslip law at 0.8 g leaves beta = %.3f deg",
	    st.beta / DEG);
	/* limit understeer: the front's mu bounds it */
	tyre_Ay_max(&v, &ty, &l, u, &o, &why);
	tap_ok(o.none == NULL && o.value == 1.0,
	    "Ay_max: Table 1 at mu 1 reaches 1 g (%.6g)", o.value);
	REFUSED(tyre_steady(&v, &ty, &l, u, 20 * DEG, &st, NULL, &why),
	    "steady: 20 deg is beyond the front's limit (%s)", why);
	tap_ok(strstr(why, "front") != NULL, "steady: ... naming the front");
	/* limit oversteer: mu_r < mu_f spins before mu_r */
	ty.mu_r = 0.7;
	tyre_Ay_max(&v, &ty, &l, u, &o, &why);
	ymax = o.value;
	tap_ok(o.none == NULL && ymax < 0.7 && ymax > 0.5,
	    "Ay_max: mu_r = 0.7 spins below 0.7 g (%.6g)", ymax);
	{
		struct tyre_point pt;

		tyre_handling(&v, &ty, ymax, &pt, &why);
		tap_abs(pt.K_local + L / (u * u) * G, 0, 1e-9,
		    "Ay_max: there dH/d(Ay/g) = -g L/u^2, the top of df(Ay)");
		top = pt.H + L * ymax * G / (u * u);
	}
	i = tyre_steady(&v, &ty, &l, u, top * (1 - 1e-6), &st, NULL, &why);
	tap_ok(i == 0 && fabs(st.Ay / G - ymax) < 1e-2,
	    "steady: just below the top a steady turn at %.4f g",
	    st.Ay / G);
	REFUSED(tyre_steady(&v, &ty, &l, u, top * (1 + 1e-6), &st, NULL,
	    &why), "steady: just above it none (%s)", why);
	tap_ok(strstr(why, "rear") != NULL && strstr(why, "spin") != NULL,
	    "steady: ... the rear's limit, a spin");
	/* at low speed the top comes close to mu_r */
	tyre_Ay_max(&v, &ty, &l, 5, &o, &why);
	tap_ok(o.value > ymax && o.value < 0.7,
	    "Ay_max: at 5 m/s nearer mu_r (%.6g)", o.value);
	/* the none cases */
	tyre_Ay_max(&v, &tl, &l, u, &o, &why);
	tap_ok(o.none != NULL, "Ay_max: none for the linear tyre (%s)",
	    o.none);
	REFUSED(tyre_steady(&v, &ty, &l, u, 0, &st, NULL, &why),
	    "steady: none straight ahead (%s)", why);
	{
		struct law l1 = mklaw(LAW_CONST, 1);

		REFUSED(tyre_steady(&v, &ty, &l1, u, DEG, &st, NULL, &why),
		    "steady: none for k = 1 (%s)", why);
	}
	v.Car = 41000;	/* the oversteer preset: u_crit about 35 m/s */
	ty.mu_r = 1;
	REFUSED(tyre_steady(&v, &ty, &l, 40, DEG, &st, NULL, &why),
	    "steady: none above u_crit (%s)", why);
	tyre_Ay_max(&v, &ty, &l, 40, &o, &why);
	tap_ok(o.none != NULL, "Ay_max: none above u_crit (%s)", o.none);
	ty.mu_f = 3;
	REFUSED(tyre_steady(&v, &ty, &l, 20, DEG, &st, NULL, &why),
	    "steady: mu_f = 3 refused (%s)", why);
	ty.mu_f = 0.05;
	REFUSED(tyre_Ay_max(&v, &ty, &l, 20, &o, &why),
	    "Ay_max: mu_f = 0.05 refused (%s)", why);
}

static void
test_linear_range(void)
{
	struct veh_params v = T1;
	struct tyre ty = mktyre(TYRE_FIALA, 1, 1);
	struct tyre_point pt;
	struct mdl_opt o;
	const char *why;
	double K = veh_K(&T1), x;

	tyre_linear_range(&v, &ty, &o, &why);
	tyre_handling(&v, &ty, o.value, &pt, &why);
	tap_rel(pt.K_local, 1.1 * K, 1e-9,
	    "linear range: K_local = 1.1 K at its end, %.4f g", o.value);
	/* H' = K (1 - x/mu)^(-2/3) = 1.1 K: x = mu (1 - 1.1^(-3/2)) */
	x = 1 - pow(1.1, -1.5);
	tap_rel(o.value, x, 1e-9, "linear range: = mu (1 - 1.1^(-3/2)) "
	    "for equal mu, no compliance");
	ty.kind = TYRE_LINEAR;
	tyre_linear_range(&v, &ty, &o, &why);
	tap_ok(o.none != NULL, "linear range: none for the linear tyre (%s)",
	    o.none);
	ty.kind = TYRE_FIALA;
	v.Car = v.Caf * v.a / v.b;
	tyre_linear_range(&v, &ty, &o, &why);
	tap_ok(o.none != NULL, "linear range: none for K = 0 (%s)", o.none);
}

/* --------------------------------------------- the drive, independently */

/* The whole car written out again. */
struct ref {
	struct veh_params v;
	struct tyre ty;
	const struct law *l;
	struct drive_man m;
	double u, df;
	double kc;	/* a driver's gain on yaw rate error, or 0 */
	double rc;	/* its yaw rate target [rad/s] */
};

/* The front steer at t on the piece that holds tm (tm: mid-step). */
static double
ref_df(const struct ref *o, double t, double tm)
{
	double w;

	if (tm < 0)
		return (0);
	switch (o->m.shape) {
	case DRIVE_STEP:
		return (o->df);
	case DRIVE_LANE:
		w = 2 * MDL_PI / o->m.T;
		return (tm < o->m.T ? o->df * sin(w * t) : 0);
	case DRIVE_SINE:
		w = 2 * MDL_PI * o->m.f;
		return (tm < o->m.n / o->m.f ? o->df * sin(w * t) : 0);
	default:
		abort();
	}
}

static void
ref_rhs(const struct ref *o, double t, double tm, const double s[6],
    double ds[6], double *Ay)
{
	double df, ff, dr, k, kL, af, ar, fyf, fyr, u = o->u;
	const char *why;

	df = o->kc != 0 ? o->kc * (o->rc - s[1]) : ref_df(o, t, tm);
	ff = ref_df(o, t - o->l->delay, tm - o->l->delay);
	if (ff != 0) {
		if (law_ratio(o->l, &o->v, u, ff, &k, &kL, &why) != 0)
			abort();
		ff *= k;
	}
	if (o->l->lag > 0) {
		ds[5] = (ff - s[5]) / o->l->lag;
		ff = s[5];
	} else
		ds[5] = 0;
	dr = ff + o->l->kr * s[1];
	if (o->ty.kind == TYRE_FIALA) {
		af = ref_slip(o->v.Caf, veh_Wf(&o->v), o->ty.mu_f, o->v.Cf,
		    s[0] + o->v.a * s[1] / u - df, &fyf);
		ar = ref_slip(o->v.Car, veh_Wr(&o->v), o->ty.mu_r, o->v.Cr,
		    s[0] - o->v.b * s[1] / u - dr, &fyr);
	} else {
		fyf = veh_Caf_eff(&o->v) * (df - s[0] - o->v.a * s[1] / u);
		fyr = veh_Car_eff(&o->v) * (dr - s[0] + o->v.b * s[1] / u);
	}
	(void)af;
	(void)ar;
	ds[0] = (fyf + fyr) / (o->v.M * u) - s[1];
	ds[1] = (o->v.a * fyf - o->v.b * fyr) / o->v.I;
	ds[2] = s[1];
	ds[3] = u * cos(s[2] + s[0]);
	ds[4] = u * sin(s[2] + s[0]);
	if (Ay != NULL)
		*Ay = (fyf + fyr) / o->v.M;
}

static void
ref_step(const struct ref *o, double t, double s[6], double h)
{
	double k1[6], k2[6], k3[6], k4[6], y[6], tm = t + h / 2;
	int i;

	ref_rhs(o, t, tm, s, k1, NULL);
	for (i = 0; i < 6; i++)
		y[i] = s[i] + h / 2 * k1[i];
	ref_rhs(o, t + h / 2, tm, y, k2, NULL);
	for (i = 0; i < 6; i++)
		y[i] = s[i] + h / 2 * k2[i];
	ref_rhs(o, t + h / 2, tm, y, k3, NULL);
	for (i = 0; i < 6; i++)
		y[i] = s[i] + h * k3[i];
	ref_rhs(o, t + h, tm, y, k4, NULL);
	for (i = 0; i < 6; i++)
		s[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

/* nl_deriv() against the car written out, sliding at the rear. */
static void
test_deriv(void)
{
	struct ref o;
	struct nl_car c;
	struct nl_out out;
	struct law l = mklaw(LAW_CONST, -0.1);
	const char *why;
	double x[NL_NX] = { 0.2, 0.4, 0.3, 10, 2, 0 }, dx[NL_NX], ds[6], ay;
	double s[6] = { 0.2, 0.4, 0.3, 10, 2, 0 };
	int i, ok;

	memset(&o, 0, sizeof o);
	o.v = T1;
	o.v.Cf = 0.25 * DEG / 1000;
	o.ty = mktyre(TYRE_FIALA, 1, 0.6);
	o.l = &l;
	o.u = 20;
	o.df = 4 * DEG;
	o.m.shape = DRIVE_STEP;
	nl_init(&c, &o.v, &o.ty, &l, 20, 4 * DEG, &why);
	nl_deriv(&c, x, 4 * DEG, 4 * DEG, dx, &out);
	ref_rhs(&o, 1, 1, s, ds, &ay);
	for (ok = 1, i = 0; i < 5; i++)
		if (fabs(dx[i] - ds[i]) > 1e-9 * (fabs(ds[i]) + 1e-3))
			ok = 0;
	tap_ok(ok && fabs(out.Ay - ay) < 1e-9,
	    "deriv: the derivative and Ay are the car's written out");
	tap_ok(out.sat_r && !out.sat_f && out.Fyr == -0.6 * veh_Wr(&T1),
	    "deriv: at beta 0.2 rad, r 0.4 rad/s the rear slides at mu_r Wr");
	tap_rel(out.dr, -0.4 * DEG, 1e-15, "deriv: dr = k df");
}

/* A drive's samples. */
struct run {
	size_t n, cap;
	double *buf, *t, *df, *dr, *beta, *r, *Ay, *psi, *x, *y;
	struct drive_metrics met;
	int rc;
	const char *why;
};

static void
run_alloc(struct run *R, size_t cap, struct drive_out *o)
{
	R->cap = o->cap = cap;
	R->buf = calloc(9 * cap, sizeof(double));
	o->t = R->t = R->buf;
	o->df = R->df = R->buf + cap;
	o->dr = R->dr = R->buf + 2 * cap;
	o->beta = R->beta = R->buf + 3 * cap;
	o->r = R->r = R->buf + 4 * cap;
	o->Ay = R->Ay = R->buf + 5 * cap;
	o->psi = R->psi = R->buf + 6 * cap;
	o->x = R->x = R->buf + 7 * cap;
	o->y = R->y = R->buf + 8 * cap;
	R->why = "";
}

/* A closed-loop driver: steer on the yaw rate error. */
static double
driver(const void *p, double t, const double *x)
{
	const struct ref *o = p;

	(void)t;
	return (x == NULL ? 0 : o->kc * (o->rc - x[NL_R]));
}

/*
 * Drive with the model and by RK4 at HRK: every sample on the RK4 grid,
 * the states and Ay to tol of their peaks, the path to tol of its
 * length, the peaks to tol.
 */
static void
check_rk4(const char *name, const struct ref *o, double span, double tol)
{
	struct run R;
	struct drive_out out;
	struct nl_car c;
	double s[6], ds[6], ay, pk[3], e[5], sc[5], want[5], got[5];
	double ya[2][3], vx[2], v, den;
	double kt[DRIVE_KNOTS];
	size_t step, nstep, every, i;
	int k, nk;

	if (o->kc == 0) {
		run_alloc(&R, drive_samples(&o->m, o->l, o->df, span, DT),
		    &out);
		R.rc = drive_run_tyre(&o->v, &o->ty, o->l, o->u, o->df, &o->m,
		    span, DT, &out, &R.n, &R.met, &R.why);
	} else {
		run_alloc(&R, (size_t)lround(span / DT) + 1, &out);
		kt[0] = 0;
		kt[1] = span;
		nk = 2;
		R.rc = nl_init(&c, &o->v, &o->ty, o->l, o->u, 0, &R.why);
		if (R.rc == 0)
			R.rc = nl_run(&c, driver, o, kt, nk, DT, &out, &R.n,
			    &R.met, &R.why);
	}
	if (!tap_ok(R.rc == 0 && R.n == (size_t)lround(span / DT) + 1,
	    "%s: runs on %zu samples (%s)", name, R.n, R.why)) {
		free(R.buf);
		return;
	}
	memset(s, 0, sizeof s);
	memset(e, 0, sizeof e);
	pk[0] = pk[1] = pk[2] = 0;
	/* |beta| and |r| at the last three RK4 points, and the vertex of
	 * the parabola through them at each maximum between */
	memset(ya, 0, sizeof ya);
	vx[0] = vx[1] = 0;
	nstep = (size_t)lround(span / HRK);
	every = (size_t)lround(DT / HRK);
	for (step = 0; step <= nstep; step++) {
		ref_rhs(o, step * HRK, step * HRK + HRK / 2, s, ds, &ay);
		pk[0] = fmax(pk[0], fabs(s[0]));
		pk[1] = fmax(pk[1], fabs(s[1]));
		pk[2] = fmax(pk[2], fabs(ay));
		for (k = 0; k < 2; k++) {
			den = ya[0][k] - 2 * ya[1][k] + fabs(s[k]);
			if (step >= 2 && ya[1][k] >= ya[0][k] &&
			    ya[1][k] >= fabs(s[k]) && den < 0) {
				v = ya[1][k] - (fabs(s[k]) - ya[0][k]) *
				    (fabs(s[k]) - ya[0][k]) / (8 * den);
				vx[k] = fmax(vx[k], v);
			}
			vx[k] = fmax(vx[k], fabs(s[k]));
			ya[0][k] = ya[1][k];
			ya[1][k] = fabs(s[k]);
		}
		if (step > 0) {
			ref_rhs(o, step * HRK, step * HRK - HRK / 2, s, ds, &ay);
			pk[2] = fmax(pk[2], fabs(ay));
			ref_rhs(o, step * HRK, step * HRK + HRK / 2, s, ds, &ay);
		}
		if (step % every == 0) {
			i = step / every;
			want[0] = s[0];
			want[1] = s[1];
			want[2] = ay;
			want[3] = s[3];
			want[4] = s[4];
			got[0] = R.beta[i];
			got[1] = R.r[i];
			got[2] = R.Ay[i];
			got[3] = R.x[i];
			got[4] = R.y[i];
			for (k = 0; k < 5; k++)
				e[k] = fmax(e[k], fabs(got[k] - want[k]));
		}
		if (step < nstep)
			ref_step(o, step * HRK, s, HRK);
	}
	sc[0] = pk[0];
	sc[1] = pk[1];
	sc[2] = pk[2];
	sc[3] = sc[4] = o->u * span;
	tap_ok(e[0] <= tol * sc[0] && e[1] <= tol * sc[1] &&
	    e[2] <= tol * sc[2] && e[3] <= tol * sc[3] && e[4] <= tol * sc[4],
	    "%s: beta, r, Ay, x, y agree with RK4 at every sample to %g of "
	    "their peaks (%.2g %.2g %.2g %.2g %.2g)", name, tol, e[0] / sc[0],
	    e[1] / sc[1], e[2] / sc[2], e[3] / sc[3], e[4] / sc[4]);
	tap_rel(R.met.beta_peak, pk[0], tol, "%s: beta peak %.6f deg", name,
	    pk[0] / DEG);
	tap_rel(R.met.r_peak, pk[1], tol, "%s: r peak", name);
	tap_rel(R.met.Ay_peak, pk[2], tol, "%s: Ay peak %.6f g", name,
	    pk[2] / G);
	tap_abs(R.met.y_end, s[4], tol * o->u * span, "%s: end of the path",
	    name);
	/* the peaks between the steps too: not just near a sample */
	tap_rel(R.met.beta_peak, vx[0], 1e-8, "%s: beta peak to 1e-8, "
	    "refined between steps", name);
	tap_rel(R.met.r_peak, vx[1], 1e-8, "%s: r peak to 1e-8", name);
	free(R.buf);
}

static void
test_drive(void)
{
	struct ref o;
	struct law lf = mklaw(LAW_FRONT, 0), lz = mklaw(LAW_ZS, 0);
	struct law lh = mklaw(LAW_HONDA, 0), ld = mklaw(LAW_CONST, 0.2);
	struct law lk = mklaw(LAW_FRONT, 0);

	memset(&o, 0, sizeof o);
	o.v = T1;
	o.ty = mktyre(TYRE_FIALA, 1, 1);
	o.l = &lf;
	o.u = 25;
	o.df = 4 * DEG;
	o.m.shape = DRIVE_LANE;
	o.m.T = 4;
	check_rk4("lane 4 s, 4 deg, mu 1", &o, 6, 1e-6);
	o.ty.mu_r = 0.8;
	o.df = 3 * DEG;
	o.m.T = 2;
	check_rk4("lane 2 s, 3 deg, mu_r 0.8: rear slides", &o, 4, 1e-6);
	o.v.Cf = 0.25 * DEG / 1000;
	o.v.Cr = 0.1 * DEG / 1000;
	o.l = &lz;
	o.m.shape = DRIVE_STEP;
	o.df = 2 * DEG;
	check_rk4("step 2 deg, compliance, zero sideslip", &o, 3, 1e-6);
	o.l = &lh;
	o.m.shape = DRIVE_SINE;
	o.m.f = 0.5;
	o.m.n = 2;
	o.df = 5 * DEG;
	check_rk4("sine 0.5 Hz, 5 deg, Honda law", &o, 5, 1e-6);
	ld.delay = 0.05;
	ld.lag = 0.1;
	ld.kr = 0.05;
	o.l = &ld;
	o.m.shape = DRIVE_LANE;
	o.m.T = 3;
	check_rk4("lane 3 s, delay, lag, feedback", &o, 5, 1e-6);
	/* a driver closing the loop on the yaw rate */
	o.v = T1;
	o.ty = mktyre(TYRE_FIALA, 0.9, 0.9);
	o.l = &lk;
	o.kc = 0.5;
	o.rc = 0.35;
	check_rk4("a driver on the yaw rate, state feedback", &o, 3, 1e-6);
	/* the linear tyre through the same code */
	o.kc = 0;
	o.ty.kind = TYRE_LINEAR;
	o.m.shape = DRIVE_LANE;
	o.m.T = 2;
	o.df = 3 * DEG;
	check_rk4("linear tyre, lane 2 s", &o, 4, 1e-6);
	/* a steer law on it: the samples by quadrature, the peaks between */
	o.l = &lh;
	o.m.shape = DRIVE_SINE;
	o.m.f = 0.5;
	o.m.n = 2;
	check_rk4("linear tyre, sine 0.5 Hz, Honda law", &o, 5, 1e-6);
}

/* A manoeuvre as a signal, written here. */
struct lane_sig {
	double df, T;
};

static double
lane(const void *p, double t, const double *x)
{
	const struct lane_sig *s = p;

	(void)x;
	return (t >= 0 && t < s->T ? s->df * sin(2 * MDL_PI * t / s->T) : 0);
}

static void
test_nl_linear(void)
{
	struct run A, B;
	struct drive_out oa, ob;
	struct drive_man m;
	struct nl_car c;
	struct lane_sig sg;
	struct tyre tl = mktyre(TYRE_LINEAR, 1, 1);
	struct law l = mklaw(LAW_ZS, 0);
	double kt[DRIVE_KNOTS], e[3], pk[3];
	size_t i, cap;
	int nk;

	memset(&m, 0, sizeof m);
	m.shape = DRIVE_LANE;
	m.T = 2.5;
	l.delay = 0.03;
	cap = drive_samples(&m, &l, 2 * DEG, 5, DT);
	run_alloc(&A, cap, &oa);
	run_alloc(&B, cap, &ob);
	A.rc = drive_run(&T1, &l, 30, 2 * DEG, &m, 5, DT, &oa, &A.n, &A.met,
	    &A.why);
	nk = drive_knots(&m, &l, 2 * DEG, 5, kt);
	sg.df = 2 * DEG;
	sg.T = 2.5;
	B.rc = nl_init(&c, &T1, &tl, &l, 30, 2 * DEG, &B.why);
	if (B.rc == 0)
		B.rc = nl_run(&c, lane, &sg, kt, nk, DT, &ob, &B.n, &B.met,
		    &B.why);
	if (!tap_ok(A.rc == 0 && B.rc == 0 && A.n == B.n,
	    "nl_run: linear tyre, delayed zero-sideslip lane change runs "
	    "(%s %s)", A.why, B.why))
		goto out;
	e[0] = e[1] = e[2] = pk[0] = pk[1] = pk[2] = 0;
	for (i = 0; i < A.n; i++) {
		e[0] = fmax(e[0], fabs(A.beta[i] - B.beta[i]));
		e[1] = fmax(e[1], fabs(A.r[i] - B.r[i]));
		e[2] = fmax(e[2], fabs(A.Ay[i] - B.Ay[i]));
		pk[0] = fmax(pk[0], fabs(A.beta[i]));
		pk[1] = fmax(pk[1], fabs(A.r[i]));
		pk[2] = fmax(pk[2], fabs(A.Ay[i]));
	}
	tap_ok(e[0] < 1e-8 * pk[0] && e[1] < 1e-8 * pk[1] &&
	    e[2] < 1e-8 * pk[2] && A.t[A.n - 1] == B.t[B.n - 1],
	    "nl_run: the linear tyre matches the exact drive to 1e-8 of the "
	    "peaks (%.2g %.2g %.2g)", e[0] / pk[0], e[1] / pk[1],
	    e[2] / pk[2]);
	tap_rel(B.met.r_peak, A.met.r_peak, 1e-7,
	    "nl_run: the r peak, on the dense output, is the exact one");
	tap_rel(B.met.Ay_peak, A.met.Ay_peak, 1e-7, "nl_run: the Ay peak");
	tap_abs(B.met.y_end, A.met.y_end, 1e-6, "nl_run: the lateral offset "
	    "at the end, %.4f m", A.met.y_end);
out:
	free(A.buf);
	free(B.buf);
}

/* The drive tends to its steady state, and spins beyond the limit. */
static void
test_drive_steady(void)
{
	struct run R;
	struct drive_out o;
	struct drive_man m;
	struct tyre ty = mktyre(TYRE_FIALA, 1, 0.8);
	struct law l = mklaw(LAW_FRONT, 0);
	struct veh_steady st;
	struct mdl_opt am;
	const char *why;
	double top, df;
	struct tyre_point pt;

	memset(&m, 0, sizeof m);
	m.shape = DRIVE_STEP;
	tyre_Ay_max(&T1, &ty, &l, 20, &am, &why);
	tyre_handling(&T1, &ty, am.value, &pt, &why);
	top = pt.H + veh_L(&T1) * am.value * G / (20 * 20);
	df = 0.9 * top;
	tyre_steady(&T1, &ty, &l, 20, df, &st, NULL, &why);
	run_alloc(&R, drive_samples(&m, &l, df, 20, 0.05), &o);
	R.rc = drive_run_tyre(&T1, &ty, &l, 20, df, &m, 20, 0.05, &o, &R.n,
	    &R.met, &R.why);
	tap_ok(R.rc == 0, "step below the limit runs (%s)", R.why);
	tap_rel(R.r[R.n - 1], st.r, 1e-8, "step at 90%% of the top steer "
	    "settles on the steady yaw rate");
	tap_rel(R.beta[R.n - 1], st.beta, 1e-8, "... and its sideslip");
	df = 1.05 * top;
	R.rc = drive_run_tyre(&T1, &ty, &l, 20, df, &m, 20, 0.05, &o, &R.n,
	    &R.met, &R.why);
	tap_ok(R.rc == 0 && fabs(R.beta[R.n - 1]) > 30 * DEG,
	    "step at 105%% of the top steer spins: beta %.0f deg at 20 s",
	    R.beta[R.n - 1] / DEG);
	free(R.buf);
	REFUSED(drive_run_tyre(&T1, &ty, &l, 20, 50 * DEG, &m, 20, 0.05,
	    &o, &R.n, &R.met, &why), "drive: 50 deg refused (%s)", why);
	ty.mu_r = 0;
	REFUSED(drive_run_tyre(&T1, &ty, &l, 20, DEG, &m, 20, 0.05,
	    &o, &R.n, &R.met, &why), "drive: mu_r = 0 refused (%s)", why);
}

int
main(void)
{
	test_force();
	test_axle();
	test_handling();
	test_steady();
	test_linear_range();
	test_deriv();
	test_drive();
	test_nl_linear();
	test_drive_steady();
	return (tap_done());
}
