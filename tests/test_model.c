/*
 * test_model.c -- unit tests of the model library: the paper's numbers
 * for Table 1, its closed forms (steady state, t*, zero sideslip, the
 * speeds, the eigenvalues) against the exact simulation, the amplitude
 * and speed-table laws, the edges of the readouts and the virtual tests.
 * The responses against an independent integration are in test_resp.c,
 * the refusals in test_validate.c.
 */

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "model/model.h"
#include "model/model_int.h"
#include "tests/fixture.h"
#include "tests/tap.h"

/* ------------------------------------------------------------- helpers */

/* (8) written out: r = u (df - dr) / (L + u^2/g (Wf/C'af - Wr/C'ar)). */
static double
r8(const struct veh_params *v, double u, double df, double dr)
{
	double L, c1, c2, Wf, Wr;

	L = v->a + v->b;
	c1 = v->Caf / (1 + v->Caf * v->Cf);
	c2 = v->Car / (1 + v->Car * v->Cr);
	Wf = v->M * MDL_G * v->b / L;
	Wr = v->M * MDL_G * v->a / L;
	return (u * (df - dr) / (L + u * u / MDL_G * (Wf / c1 - Wr / c2)));
}

/* ----------------------------------------------------------------- tests */

/* Table 1: K = 2.64 deg/g, Q, and the zero-sideslip k at 25 m/s. */
static void
test_table1(void)
{
	struct veh_params v;

	tap_abs(veh_K(&T1) / MDL_DEG, 2.64, 0.005,
	    "Table 1: K = 2.64 deg/g (11)");
	tap_abs(veh_Q(&T1), 1.603, 0.001, "Table 1: Q = 1.603 (42)");
	tap_abs(law_zs_k(&T1, 25), 0.386, 0.0005,
	    "Table 1: zero-sideslip k(25 m/s) = 0.386 (1)");
	tap_rel(veh_L(&T1), 2.54, 1e-15, "L = a + b");
	tap_rel(veh_Wf(&T1) + veh_Wr(&T1), 1360 * MDL_G, 1e-14,
	    "Wf + Wr = M g");
	tap_rel(veh_Caf_eff(&T1), T1.Caf, 1e-15, "(6a) no compliance: C'af = Caf");
	v = T1;
	v.Cf = 2e-6;
	v.Cr = 1e-6;
	tap_rel(veh_Caf_eff(&v), 61170 / (1 + 61170 * 2e-6), 1e-15,
	    "(6a) C'af = Caf / (1 + Caf Cf)");
	tap_rel(veh_Car_eff(&v), 76470 / (1 + 76470 * 1e-6), 1e-15,
	    "(6b) C'ar = Car / (1 + Car Cr)");
	tap_ok(veh_K(&v) > veh_K(&T1), "front compliance adds understeer");
}

/* The steady state of the simulated step equals (8) and (9). */
static void
test_steady(void)
{
	struct law laws[4];
	struct resp rp;
	struct veh_steady st;
	const char *why = "", *names[4] = { "front", "k=0.3", "zs",
				    "honda" };
	double us[3] = { 10, 25, 40 }, b, r, a, k, kL, rr;
	int i, j;

	laws[0] = mklaw(LAW_FRONT, 0);
	laws[1] = mklaw(LAW_CONST, 0.3);
	laws[2] = mklaw(LAW_ZS, 0);
	laws[3] = mklaw(LAW_HONDA, 0);
	for (i = 0; i < 4; i++) {
		for (j = 0; j < 3; j++) {
			resp_init(&rp, &T1, &laws[i], us[j], 2 * MDL_DEG, &why);
			resp_at(&rp, 30, &b, &r, &a);
			law_ratio(&laws[i], &T1, us[j], 2 * MDL_DEG, &k, &kL,
			    &why);
			rr = r8(&T1, us[j], 2 * MDL_DEG, k * 2 * MDL_DEG);
			tap_rel(r, rr, 1e-9, "%s, %g m/s: simulated r(30 s) = (8)",
			    names[i], us[j]);
			tap_rel(a, us[j] * rr, 1e-9,
			    "%s, %g m/s: simulated Ay(30 s) = (9)", names[i], us[j]);
			veh_steady(&T1, &laws[i], us[j], 2 * MDL_DEG, &st,
			    &why);
			tap_abs(st.beta, b, 1e-9 * fabs(rr), "%s, %g m/s: beta_ss "
			    "closed form = simulated", names[i], us[j]);
			tap_rel(st.R, us[j] / rr, 1e-12, "%s, %g m/s: R = u / r (28)",
			    names[i], us[j]);
		}
	}
	REFUSED(veh_steady(&T1, &laws[0], 25, 0, &st, &why),
	    "no steady turn with df = 0 (%s)", why);
	laws[1].k = 1;
	i = veh_steady(&T1, &laws[1], 25, MDL_DEG, &st, &why);
	tap_ok(i == -1 && strstr(why, "k = 1") != NULL,
	    "no steady turn with k = 1 (%s)", why);
}

/* The initial yaw acceleration is (37); t* from the simulation is (41). */
static void
test_tstar(void)
{
	struct law l;
	struct resp rp;
	struct mdl_readouts ro;
	const char *why = "";
	double ks[4] = { -0.5, 0, 0.3, 0.55 }, m, m37, r, tbar, t;
	double Q, b, a;
	int i;

	Q = veh_Q(&T1);
	l = mklaw(LAW_FRONT, 0);
	resp_init(&rp, &T1, &l, 25, MDL_DEG, &why);
	resp_rate_at(&rp, 0, NULL, &m);
	resp_at(&rp, 30, NULL, &r, NULL);
	tbar = r / m;
	for (i = 0; i < 4; i++) {
		l = mklaw(LAW_CONST, ks[i]);
		resp_init(&rp, &T1, &l, 25, MDL_DEG, &why);
		resp_rate_at(&rp, 0, &b, &m);
		m37 = (T1.a * T1.Caf * MDL_DEG - T1.b * T1.Car * ks[i]
		    * MDL_DEG) / T1.I;
		tap_rel(m, m37, 1e-12, "k = %g: dr/dt(0+) = (37)", ks[i]);
		/* (38) m = m_bar (1 - Qk) */
		tap_rel(m, T1.a * T1.Caf * MDL_DEG / T1.I * (1 - Q * ks[i]),
		    1e-12,
		    "k = %g: (38) m = m_bar (1 - Qk)", ks[i]);
		resp_at(&rp, 30, NULL, &r, &a);
		t = r / m;
		tap_rel(t, tbar * (1 - ks[i]) / (1 - Q * ks[i]), 1e-9,
		    "k = %g: simulated t* = (41)", ks[i]);
		mdl_update(&T1, &l, 25, MDL_DEG, &ro, &why);
		tap_rel(ro.tstar.value, t, 1e-9, "k = %g: readout t* = r_ss / m",
		    ks[i]);
	}
	l = mklaw(LAW_CONST, 0.7);	/* Q k = 1.12 */
	mdl_update(&T1, &l, 25, MDL_DEG, &ro, &why);
	tap_ok(ro.tstar.none != NULL, "t* is undefined when 1 - Qk <= 0 (%s)",
	    ro.tstar.none ? ro.tstar.none : "defined");
}

/* The zero-sideslip law: beta_ss = 0, -b/a at low speed, 1/Q at high. */
static void
test_zs(void)
{
	struct law l;
	struct resp rp;
	struct mdl_readouts ro;
	struct resp_metrics m;
	const struct veh_preset *pr;
	const char *why = "";
	double b, u, c1, c2;
	int i, nz;

	l = mklaw(LAW_ZS, 0);
	for (i = 0; i < 4; i++) {
		u = 5 + 12 * i;
		resp_init(&rp, &T1, &l, u, MDL_DEG, &why);
		resp_at(&rp, 40, &b, NULL, NULL);
		tap_abs(b, 0, 1e-14, "zs, %g m/s: simulated beta_ss = 0", u);
		resp_metrics(&rp, RESP_BETA, &m, &why);
		tap_ok(m.ss.none == NULL && m.ss.value == 0 &&
		    m.t90.none != NULL && m.overshoot.none != NULL,
		    "zs, %g m/s: beta_ss is exactly 0, so no t90 or overshoot", u);
	}
	for (pr = veh_presets; pr->name != NULL; pr++) {
		for (i = 0, nz = 0; i < 12; i++) {
			u = 3 + 3.5 * i;
			if (mdl_update(&pr->p, &l, u, MDL_DEG, &ro,
			    &why) == 0 &&
			    ro.beta_ss.none == NULL && ro.beta_ss.value != 0)
				nz++;
		}
		tap_ok(nz == 0, "zs, preset %s: beta_ss is exactly 0 at every "
		    "stable speed", pr->name);
	}
	tap_rel(law_zs_k(&T1, 1e-4), -T1.b / T1.a, 1e-8, "zs: k -> -b/a as u -> 0");
	tap_rel(law_zs_k(&T1, 1e5), 1 / veh_Q(&T1), 1e-6,
	    "zs: k -> a C'af / (b C'ar) = 1/Q as u -> inf");
	/* (33) equals the definition: R = 2 R(0) = 2 a / df at u_char (31) */
	mdl_update(&T1, &l, 25, MDL_DEG, &ro, &why);
	c1 = T1.Caf;
	u = ro.uchar.value;
	tap_rel(u, sqrt(T1.a * c1 * 2.54 / (T1.M * T1.b)), 1e-12,
	    "zs: u_char = (32) = (33)");
	resp_init(&rp, &T1, &l, u, MDL_DEG, &why);
	resp_at(&rp, 60, NULL, &b, NULL);
	tap_rel(u / b, 2 * T1.a / MDL_DEG, 1e-8,
	    "zs: at u_char the simulated radius is twice a / df");
	c2 = T1.Car;
	(void)c2;
}

/* u_crit (35): just above it the oversteer car is unstable, just below stable. */
static void
test_ucrit(void)
{
	struct veh_params v;
	struct law l;
	struct mdl_readouts ro;
	struct resp rp;
	struct mdl_opt o;
	const char *why = "";
	static double gb[2501], gr[2501], ga[2501];
	double uc, t, b, r, a;
	int finite, i;

	v = preset("oversteer");
	l = mklaw(LAW_FRONT, 0);
	tap_ok(veh_K(&v) < 0, "the oversteer preset has K < 0");
	mdl_ucrit(&v, &l, MDL_DEG, &o, &why);
	uc = o.value;
	tap_ok(o.none == NULL && uc > 30 && uc < 40,
	    "oversteer preset: u_crit = %.2f m/s in 30..40", uc);
	tap_rel(uc, sqrt(-MDL_G * veh_L(&v) / veh_K(&v)), 1e-14, "(35)");
	mdl_update(&v, &l, uc * 1.01, MDL_DEG, &ro, &why);
	tap_ok(!ro.stable && ro.eig_re[0] > 0, "1%% above u_crit: unstable");
	tap_ok(ro.r_ss.none != NULL && ro.t90_r.none != NULL &&
	    ro.wn.none != NULL, "above u_crit: no steady state, t90, wn");
	mdl_update(&v, &l, uc * 0.99, MDL_DEG, &ro, &why);
	tap_ok(ro.stable && ro.eig_re[0] < 0, "1%% below u_crit: stable");
	mdl_ucrit(&T1, &l, MDL_DEG, &o, &why);
	tap_ok(o.none != NULL, "understeer: no u_crit (%s)", o.none);
	/* never NaN or Inf: at u_crit exactly and well above it */
	finite = 1;
	resp_init(&rp, &v, &l, uc, MDL_DEG, &why);
	for (t = 0; t <= 10; t += 0.01) {
		resp_at(&rp, t, &b, &r, &a);
		finite &= isfinite(b) && isfinite(r) && isfinite(a);
	}
	resp_init(&rp, &v, &l, 2 * uc, MDL_DEG, &why);
	for (t = 0; t <= 10; t += 0.01) {
		resp_at(&rp, t, &b, &r, &a);
		finite &= isfinite(b) && isfinite(r) && isfinite(a);
	}
	tap_ok(finite && !rp.has_ss, "responses stay finite at and above u_crit");
	/* a car diverging at hundreds per second: held, never Inf or NaN */
	l.kr = -3;
	resp_init(&rp, &T1, &l, 10, MDL_DEG, &why);
	resp_grid(&rp, 0.004, 2501, gb, gr, ga);
	finite = rp.lre[0] > 100 && rp.tmax < 10;
	for (i = 0; i < 2501; i++)
		finite &= isfinite(gb[i]) && isfinite(gr[i]) && isfinite(ga[i]);
	resp_at(&rp, 10, &b, &r, &a);
	tap_ok(finite && isfinite(b) && isfinite(r) && isfinite(a) &&
	    r == gr[2500], "growth at %.0f/s: held beyond tmax = %.2f s, finite",
	    rp.lre[0], rp.tmax);
}

/* A feed-forward k does not move the eigenvalues; feedback does. */
static void
test_eig(void)
{
	static const char *what[] = { "front", "const 0.5", "zs", "honda",
	    "const -0.4 with delay and lag" };
	struct law l[5];
	struct mdl_readouts ro0, ro;
	const char *why = "";
	double dev;
	int i;

	l[0] = mklaw(LAW_FRONT, 0);
	l[1] = mklaw(LAW_CONST, 0.5);
	l[2] = mklaw(LAW_ZS, 0);
	l[3] = mklaw(LAW_HONDA, 0);
	l[4] = mklaw(LAW_CONST, -0.4);
	l[4].delay = 0.05;
	l[4].lag = 0.1;
	mdl_update(&T1, &l[0], 25, 2 * MDL_DEG, &ro0, &why);
	for (i = 1; i < 5; i++) {
		mdl_update(&T1, &l[i], 25, 2 * MDL_DEG, &ro, &why);
		dev = fabs(ro.eig_re[0] - ro0.eig_re[0]) +
		    fabs(ro.eig_im[0] - ro0.eig_im[0]) +
		    fabs(ro.eig_re[1] - ro0.eig_re[1]) +
		    fabs(ro.eig_im[1] - ro0.eig_im[1]);
		tap_ok(dev == 0, "feed-forward %s: eigenvalues unchanged",
		    what[i]);
	}
	l[1].kr = 0.1;
	mdl_update(&T1, &l[1], 25, 2 * MDL_DEG, &ro, &why);
	tap_ok(fabs(ro.eig_re[0] - ro0.eig_re[0]) > 0.1,
	    "yaw-rate feedback moves the eigenvalues (%.3f -> %.3f)",
	    ro0.eig_re[0], ro.eig_re[0]);
}

/* The feedback eigenvalues are roots of the characteristic polynomial. */
static void
test_feedback_poly(void)
{
	struct veh_params v;
	struct law l;
	struct mdl_readouts ro;
	struct mdl_opt o;
	const char *why = "";
	double krs[3] = { 0.2, -0.05, -0.3 }, u, M, a, b, I, c1, c2;
	double p2, p1, p0, re, im, pr, pi, scale, kr;
	int i, j;

	v = preset("table1-comp");
	c1 = v.Caf / (1 + v.Caf * v.Cf);
	c2 = v.Car / (1 + v.Car * v.Cr);
	M = v.M;
	a = v.a;
	b = v.b;
	I = v.I;
	u = 30;
	for (i = 0; i < 3; i++) {
		kr = krs[i];
		l = mklaw(LAW_CONST, 0.2);
		l.kr = kr;
		mdl_update(&v, &l, u, MDL_DEG, &ro, &why);
		/*
		 * det [[M u s + c1 + c2, M u + (a c1 - b c2)/u - c2 kr],
		 *      [a c1 - b c2,     I s + (a^2 c1 + b^2 c2)/u + b c2 kr]]
		 */
		p2 = M * u * I;
		p1 = M * u * ((a * a * c1 + b * b * c2) / u + b * c2 * kr) +
		    (c1 + c2) * I;
		p0 = (c1 + c2) * ((a * a * c1 + b * b * c2) / u + b * c2 * kr) -
		    (a * c1 - b * c2) * (M * u + (a * c1 - b * c2) / u - c2 * kr);
		for (j = 0; j < 2; j++) {
			re = ro.eig_re[j];
			im = ro.eig_im[j];
			pr = p2 * (re * re - im * im) + p1 * re + p0;
			pi = p2 * 2 * re * im + p1 * im;
			scale = p2 * (re * re + im * im) + fabs(p1) *
			    hypot(re, im) + fabs(p0);
			tap_ok(hypot(pr, pi) <= 1e-12 * scale,
			    "kr = %g: eigenvalue %d is a root of the closed-loop "
			    "polynomial (rel. %.1e)", kr, j, hypot(pr, pi) / scale);
		}
		tap_rel(ro.eig_re[0] + ro.eig_re[1], -p1 / p2, 1e-12,
		    "kr = %g: eigenvalue sum = -p1/p2", kr);
	}
	/* closed-loop u_crit: the speed where p0 crosses zero */
	l = mklaw(LAW_FRONT, 0);
	l.kr = -0.05;
	mdl_ucrit(&T1, &l, MDL_DEG, &o, &why);
	tap_ok(o.none == NULL, "negative kr makes Table 1 unstable at speed");
	if (o.none == NULL) {
		mdl_update(&T1, &l, o.value * (1 - 1e-6), MDL_DEG, &ro, &why);
		i = ro.stable;
		mdl_update(&T1, &l, o.value * (1 + 1e-6), MDL_DEG, &ro, &why);
		tap_ok(i && !ro.stable, "closed-loop u_crit = %.4f m/s: "
		    "stable just below, unstable just above", o.value);
	}
}

/* The Honda table: knots, monotone pieces, odd symmetry, slopes, ends. */
static void
test_honda(void)
{
	static const double fd[] = { 0, 1, 2, 3, 4, 6, 8, 10, 12, 16, 20,
				    25, 30 };
	static const double rd[] = { 0, 0.55, 1.0, 1.3, 1.45, 1.5, 1.2,
				    0.6, 0, -1.4, -2.8, -4.3, -5.3 };
	struct law l;
	const char *why = "";
	double k, kL, kn, kLn, x, y, lo, hi, h, yp, ym;
	int i, j, knots, mono, odd, slope;

	l = mklaw(LAW_HONDA, 0);
	tap_ok(l.n == 13 && law_validate(&l, &why) == 0, "honda table preloaded");
	knots = 1;
	for (i = 1; i < 13; i++) {
		law_ratio(&l, &T1, 25, fd[i] * MDL_DEG, &k, &kL, &why);
		knots &= fabs(k * fd[i] - rd[i]) < 1e-12;
	}
	tap_ok(knots, "honda: passes through every knot");
	law_ratio(&l, &T1, 25, 0, &k, &kL, &why);
	tap_rel(k, 0.55, 1e-12, "honda: k(0) = small-angle slope 0.55");
	tap_rel(kL, 0.55, 1e-12, "honda: k_L(0) = small-angle slope 0.55");
	mono = odd = slope = 1;
	for (i = 0; i < 12; i++) {
		lo = fmin(rd[i], rd[i + 1]);
		hi = fmax(rd[i], rd[i + 1]);
		for (j = 1; j < 20; j++) {
			x = (fd[i] + (fd[i + 1] - fd[i]) * j / 20) * MDL_DEG;
			law_ratio(&l, &T1, 25, x, &k, &kL, &why);
			y = k * x / MDL_DEG;
			mono &= y >= lo - 1e-12 && y <= hi + 1e-12;
			law_ratio(&l, &T1, 25, -x, &kn, &kLn, &why);
			odd &= fabs(kn - k) < 1e-14 && fabs(kLn - kL) < 1e-12;
			h = 1e-6;
			law_ratio(&l, &T1, 25, x + h, &kn, &kLn, &why);
			yp = kn * (x + h);
			law_ratio(&l, &T1, 25, x - h, &kn, &kLn, &why);
			ym = kn * (x - h);
			slope &= fabs((yp - ym) / (2 * h) - kL) < 1e-6;
		}
	}
	tap_ok(mono, "honda: no overshoot between knots (monotone cubic)");
	tap_ok(odd, "honda: k and k_L are even in df (rear angle odd)");
	tap_ok(slope, "honda: k_L = d delta_r / d delta_f (24)");
	law_ratio(&l, &T1, 25, 40 * MDL_DEG, &k, &kL, &why);
	tap_ok(fabs(k * 40 + 5.3) < 1e-12 && kL == 0,
	    "honda: end value held beyond 30 deg");
}

/* A speed table: knots, held ends, numeric u_char against (29) and (33). */
static void
test_speed_table(void)
{
	struct veh_params v;
	struct law l, lz;
	struct mdl_opt o, oz;
	const char *why = "";
	double k, kL;
	int i;

	law_init(&l, LAW_SPEED_TABLE);
	tap_ok(law_validate(&l, &why) == 0 && law_speed_dependent(&l),
	    "speed table: default valid and speed dependent");
	law_ratio(&l, &T1, 0.5, MDL_DEG, &k, &kL, &why);
	tap_rel(k, l.y[0], 1e-15, "speed table: first value held below");
	law_ratio(&l, &T1, 90, MDL_DEG, &k, &kL, &why);
	tap_rel(k, l.y[l.n - 1], 1e-15, "speed table: last value held above");
	/* constant table: the numeric u_char is (29) */
	l.n = 2;
	l.x[0] = 1;
	l.x[1] = 100;
	l.y[0] = l.y[1] = 0.3;
	mdl_uchar(&T1, &l, MDL_DEG, &o, &why);
	tap_rel(o.value, sqrt(MDL_G * 2.54 / veh_K(&T1)), 1e-9,
	    "numeric u_char of a flat table = (29)");
	/* the zs law sampled finely: the numeric u_char approaches (33) */
	l.n = 32;
	for (i = 0; i < 32; i++) {
		l.x[i] = i * 1.0;
		l.y[i] = law_zs_k(&T1, l.x[i]);
	}
	lz = mklaw(LAW_ZS, 0);
	mdl_uchar(&T1, &l, MDL_DEG, &o, &why);
	mdl_uchar(&T1, &lz, MDL_DEG, &oz, &why);
	tap_rel(o.value, oz.value, 1e-3,
	    "numeric u_char of a sampled zs table = (33) (%.4f vs %.4f)",
	    o.value, oz.value);
	l = mklaw(LAW_FRONT, 0);
	mdl_uchar(&T1, &l, MDL_DEG, &o, &why);
	tap_rel(o.value, sqrt(MDL_G * 2.54 / veh_K(&T1)), 1e-14,
	    "front steer: u_char = (29)");
	v = preset("oversteer");
	mdl_uchar(&v, &l, MDL_DEG, &o, &why);
	tap_ok(o.none != NULL, "oversteer: no u_char (%s)", o.none ? o.none : "");
}

/* ------------------------------------------------------ edges of the model */

/*
 * t* needs the first yaw motion to head for the steady state: r_ss and
 * dr/dt(0+) of one sign, (1 - k)(1 - Qk) > 0 without feedback.
 */
static void
test_tstar_sign(void)
{
	struct veh_params v;
	struct mdl_readouts ro;
	struct law l;
	const char *why = "";
	double m;

	/* oversteer preset, k = 1.1: 1 - Qk > 0 but 1 - k < 0, reversed */
	v = preset("oversteer");
	l = mklaw(LAW_CONST, 1.1);
	mdl_update(&v, &l, 25, MDL_DEG, &ro, &why);
	tap_ok(1 - ro.Q * 1.1 > 0 && ro.tstar.none != NULL,
	    "oversteer, k = 1.1: 1 - Qk = %.3f > 0, yet no t* (%s)",
	    1 - ro.Q * 1.1, ro.tstar.none ? ro.tstar.none : "-");
	/* Table 1, k = 1.2: both factors negative, t* = r_ss / m = 0.03631 s */
	l = mklaw(LAW_CONST, 1.2);
	mdl_update(&T1, &l, 25, MDL_DEG, &ro, &why);
	m = (T1.a * T1.Caf - T1.b * T1.Car * 1.2) * MDL_DEG / T1.I;
	tap_ok(ro.tstar.none == NULL && ro.r_ss.none == NULL &&
	    ro.r_ss.value < 0 && m < 0, "Table 1, k = 1.2: r_ss and dr/dt(0+) "
	    "both < 0, t* exists");
	tap_abs(ro.tstar.value, 0.03631, 0.000005,
	    "Table 1, k = 1.2: t* = r_ss / dr/dt(0+) = 0.03631 s");
	tap_rel(ro.tstar.value, ro.r_ss.value / m, 1e-12,
	    "Table 1, k = 1.2: t* = r_ss / m (37)");
	tap_abs(ro.t90_r.value, 0.0371, 0.00005,
	    "Table 1, k = 1.2: t90_r = 0.0371 s, near t*");
}

/* The phase law without a k blanks only what needs k. */
static void
test_phase_nok(void)
{
	struct mdl_readouts ro;
	struct law l;
	const char *why = "";
	int rc;

	law_init(&l, LAW_PHASE);
	rc = mdl_update(&T1, &l, 2, MDL_DEG, &ro, &why);
	tap_ok(rc == 0 && ro.k_none != NULL, "phase law at 2 m/s: readouts, "
	    "no k (%s)", ro.k_none ? ro.k_none : "-");
	tap_abs(ro.K / MDL_DEG, 2.640, 0.0005, "phase law at 2 m/s: K = 2.640 deg/g");
	tap_abs(ro.Q, 1.603, 0.0005, "phase law at 2 m/s: Q = 1.603");
	tap_abs(ro.L, 2.54, 0.0005, "phase law at 2 m/s: L = 2.54 m");
	tap_abs(ro.Wf, 7495, 0.5, "phase law at 2 m/s: Wf = 7495 N");
	tap_ok(ro.stable, "phase law at 2 m/s: stable");
	tap_abs(ro.wn.value, 47.28, 0.005, "phase law at 2 m/s: wn = 47.28 rad/s");
	tap_ok(isnan(ro.k) && isnan(ro.lag_r) && ro.r_ss.none != NULL &&
	    ro.R.none != NULL && ro.tstar.none != NULL &&
	    ro.t90_r.none != NULL, "phase law at 2 m/s: k, lags, r_ss, R, "
	    "t*, t90 are none");
}

/* R(u) / R0 at fixed df, from the simulated steady state. */
static double
radius_ratio(const struct veh_params *v, const struct law *l, double u,
    double R0)
{
	struct veh_steady st;
	const char *why = "";

	if (veh_steady(v, l, u, MDL_DEG, &st, &why) == -1)
		return (NAN);
	return (st.R / R0);
}

/* u_char: the first doubling of the radius, at a stable speed with a k. */
static void
test_uchar_edges(void)
{
	struct veh_params v;
	struct mdl_opt o, uc;
	struct law l;
	const char *why = "";
	double R0, k, kL;
	int gap;

	/* a table whose k is 0.6 only between 3 and 5 m/s */
	law_init(&l, LAW_SPEED_TABLE);
	l.n = 3;
	l.x[0] = 3, l.x[1] = 4, l.x[2] = 5;
	l.y[0] = 0, l.y[1] = 0.6, l.y[2] = 0;
	mdl_uchar(&T1, &l, MDL_DEG, &o, &why);
	tap_abs(o.none == NULL ? o.value : 0, 3.568, 0.0005,
	    "speed table 3:0 4:0.6 5:0: u_char = 3.568 m/s");
	R0 = (T1.a + T1.b) / MDL_DEG;
	tap_rel(radius_ratio(&T1, &l, o.value, R0), 2, 1e-9,
	    "speed table: R(u_char) = 2 R0");
	tap_ok(radius_ratio(&T1, &l, o.value * 0.999, R0) < 2,
	    "speed table: R < 2 R0 just below u_char (the first doubling)");

	/*
	 * The phase law has no u_char whatever its dynamics: its k has no
	 * limit at standstill.  At 20 Hz it has a k at 1 m/s, with and
	 * without feedback, and still no u_char.
	 */
	law_init(&l, LAW_PHASE);
	l.f_eq = 2.6;
	l.delay = 0.2;
	l.kr = -0.05;
	mdl_uchar(&T1, &l, MDL_DEG, &o, &why);
	tap_ok(o.none != NULL, "phase law 2.6 Hz, delay 0.2 s, kr = -0.05: "
	    "no u_char (%s)", o.none ? o.none : "found");
	l.f_eq = 20;
	l.delay = 0;
	for (gap = 0; gap < 2; gap++) {
		l.kr = gap ? 0.1 : 0;
		mdl_uchar(&T1, &l, MDL_DEG, &o, &why);
		tap_ok(o.none != NULL && law_ratio(&l, &T1, MDL_U_MIN, MDL_DEG,
		    &k, &kL, &why) == 0, "phase law 20 Hz, kr = %g: a k at 1 "
		    "m/s, and no u_char", l.kr);
	}

	/* zs with feedback -5: 1 - k_zs = 0 is a pole of R, not a root */
	v = preset("oversteer");
	law_init(&l, LAW_ZS);
	l.kr = -5;
	mdl_uchar(&v, &l, MDL_DEG, &o, &why);
	tap_ok(o.none != NULL, "oversteer, zs, feedback -5: no u_char (%s)",
	    o.none ? o.none : "-");

	/* (33) above u_crit: no steady turn there */
	v.M = 1000, v.a = 1.5, v.b = 1, v.I = 1500;
	v.Caf = 150000, v.Car = 30000, v.Cf = v.Cr = 0;
	law_init(&l, LAW_ZS);
	mdl_ucrit(&v, &l, MDL_DEG, &uc, &why);
	mdl_uchar(&v, &l, MDL_DEG, &o, &why);
	tap_abs(uc.value, 12.01, 0.005, "zs on an oversteering car: u_crit = "
	    "12.01 m/s");
	tap_abs(sqrt(MDL_G * v.a / (veh_Wf(&v) / veh_Caf_eff(&v))), 23.72,
	    0.005, "zs on an oversteering car: (33) gives 23.72 m/s");
	tap_ok(o.none != NULL, "zs on an oversteering car: (33) = 23.72 m/s "
	    "lies above u_crit, no u_char (%s)", o.none ? o.none : "-");
}

/* A virtual test whose slow rows have no k: those rows none, K still found. */
static void
test_vtest_nok(void)
{
	struct vtest_result res;
	struct law l;
	const char *why = "";
	int i, nnone, rc;

	law_init(&l, LAW_PHASE);
	rc = vtest_run(&T1, &l, VTEST_RADIUS, 10, 11, 0.5, &res, &why);
	for (i = nnone = 0; rc == 0 && i < res.n; i++)
		nnone += res.row[i].none != NULL;
	tap_ok(rc == 0 && nnone == 3 && res.row[0].none != NULL &&
	    isnan(res.row[0].df) && res.row[3].none == NULL,
	    "phase law, constant radius 10 m: the 3 rows below 4 m/s are none");
	tap_rel(res.K_fit, res.K_11, 1e-6, "phase law, constant radius: K "
	    "from the other rows by (18)");
}

/* An exactly neutral car: K = 0, no u_crit, no u_char. */
static void
test_neutral(void)
{
	struct veh_params v = { 1400, 1, 1.5, 2200, 60000, 40000, 0, 0 };
	struct mdl_readouts ro;
	struct law l;
	const char *why = "";

	law_init(&l, LAW_FRONT);
	mdl_update(&v, &l, 25, MDL_DEG, &ro, &why);
	tap_ok(ro.K == 0, "a C'af = b C'ar: K is exactly 0 (got %g)", ro.K);
	tap_ok(ro.ucrit.none != NULL && strstr(ro.ucrit.none, "neutral"),
	    "neutral car: no u_crit (%s)", ro.ucrit.none ? ro.ucrit.none : "-");
	tap_ok(ro.uchar.none != NULL, "neutral car: no u_char");
	/* neutral steer: the radius is the kinematic L / df at every speed */
	tap_rel(ro.R.value, (v.a + v.b) / MDL_DEG, 1e-12,
	    "neutral car: R = L / df at 25 m/s");
}

/* The virtual tests recover K. */
static void
test_vtest(void)
{
	struct veh_params v;
	struct law l;
	struct vtest_result res;
	struct veh_steady st;
	const char *why = "";
	double K, kL;
	int i, ok;

	K = veh_K(&T1);
	l = mklaw(LAW_FRONT, 0);
	tap_ok(vtest_run(&T1, &l, VTEST_RADIUS, 100, 8, 0.5, &res, &why) == 0,
	    "constant radius runs");
	tap_rel(res.K_fit, K, 1e-9, "constant radius, front: K by (15)");
	tap_rel(res.slope_df, K, 1e-9, "constant radius, front: slope of df = K");
	ok = 1;
	for (i = 0; i < res.n; i++) {
		veh_steady(&T1, &l, res.row[i].u, res.row[i].df, &st, &why);
		ok &= fabs(st.Ay / MDL_G - res.row[i].ay_g) < 1e-12 &&
		    fabs(res.row[i].ay_g - 0.5 * (i + 1) / 8) < 1e-9;
	}
	tap_ok(ok, "constant radius: the rows are steady states at the levels");
	vtest_run(&T1, &l, VTEST_SPEED, 25, 8, 0.5, &res, &why);
	tap_rel(res.K_front, K, 1e-9, "constant speed, front: K by (17)");
	tap_rel(res.slope_LR, MDL_G * 2.54 / 625, 1e-9, "(16) (L/R)' = g L / u^2");
	l = mklaw(LAW_ZS, 0);
	vtest_run(&T1, &l, VTEST_SPEED, 25, 8, 0.5, &res, &why);
	tap_rel(res.K_fit, K, 1e-9, "constant speed, zs: K by (19)");
	tap_rel(res.K_27, K, 1e-9, "constant speed, zs: K by (27)");
	tap_rel(res.slope_df * (1 - law_zs_k(&T1, 25)), MDL_G * 2.54 / 625 + K,
	    1e-9, "Figure 5: zs slope of df is (gL/u^2 + K) / (1 - k_L)");
	tap_ok(fabs(res.K_front - K) > 0.01,
	    "constant speed, zs: reading df alone does not give K");
	l = mklaw(LAW_HONDA, 0);
	vtest_run(&T1, &l, VTEST_STEER, 2.5 * MDL_DEG, 8, 0.3, &res, &why);
	tap_rel(-res.slope_LR, K, 1e-9, "Figure 6: constant steer, honda: "
	    "(L/R)' = -K");
	law_ratio(&l, &T1, 25, 2.5 * MDL_DEG, &res.kL_mean, &kL, &why);
	l = mklaw(LAW_FRONT, 0);
	vtest_run(&T1, &l, VTEST_STEER, 2.5 * MDL_DEG, 8, 0.3, &res, &why);
	tap_rel(res.K_fit, K, 1e-9, "Figure 6: constant steer, front: K");
	l = mklaw(LAW_HONDA, 0);
	vtest_run(&T1, &l, VTEST_SPEED, 25, 10, 0.6, &res, &why);
	tap_rel(res.K_fit, K, 1e-9, "constant speed, honda: K by (19)");
	l = mklaw(LAW_CONST, 0.2);
	l.kr = 0.1;
	vtest_run(&T1, &l, VTEST_RADIUS, 80, 6, 0.4, &res, &why);
	tap_rel(res.K_fit, K, 1e-9, "constant radius with feedback: K by (18)");
	l = mklaw(LAW_FRONT, 0);
	REFUSED(vtest_run(&T1, &l, VTEST_STEER, 1 * MDL_DEG, 8, 1.5, &res,
	    &why),
	    "constant steer: unreachable level refused (%s)", why);
	REFUSED(vtest_run(&T1, &l, VTEST_RADIUS, 0.01, 8, 0.5, &res, &why),
	    "constant radius below 1 m/s refused (%s)", why);
	REFUSED(vtest_run(&T1, &l, VTEST_SPEED, 25, 1, 0.5, &res, &why),
	    "one level refused (%s)", why);
	REFUSED(vtest_run(&T1, &l, VTEST_SPEED, 25, 8, 3, &res, &why),
	    "ay_max 3 g refused (%s)", why);
	v = preset("oversteer");
	REFUSED(vtest_run(&v, &l, VTEST_SPEED, 40, 8, 0.5, &res, &why),
	    "test above u_crit refused (%s)", why);
}

int
main(void)
{
	test_table1();
	test_steady();
	test_tstar();
	test_zs();
	test_ucrit();
	test_eig();
	test_feedback_poly();
	test_honda();
	test_speed_table();
	test_tstar_sign();
	test_phase_nok();
	test_uchar_edges();
	test_neutral();
	test_vtest_nok();
	test_vtest();
	return (tap_done());
}
