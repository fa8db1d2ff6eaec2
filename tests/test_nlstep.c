/*
 * test_nlstep.c -- unit tests of the step response on a tyre
 * (nl_step_run()): on the linear tyre it is the exact response of (7)
 * sample for sample; on the Fiala tyre it agrees with the linear one for
 * a small step, the difference falling in proportion to the step, and
 * for a large step it agrees with an independent integration written
 * here (classical RK4 at a fine step, the force written out again, the
 * compliance solved by bisection) to 1e-6 of each output's peak; it
 * settles on the nonlinear steady state the readouts give, its metrics
 * lie where the samples say, and it has none where no steady state is.
 * And the tyres at an instant on either tyre (tyre_tyres()), which the
 * car view draws, an axle at its limit marked.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"
#include "tests/fixture.h"
#include "tests/tap.h"

#define DEG	MDL_DEG
#define HRK	1e-4	/* RK4 step [s] */
#define NS	1001	/* samples of a response */

/* ------------------------------------------------- the car written out */

/* The force at alpha = x + cc F(alpha), alpha found by bisection. */
static double
ref_axle(double C, double W, double mu, double cc, double x)
{
	double fy;

	ref_slip(C, W, mu, cc, x, &fy);
	return (fy);
}

/* A car on Fiala tyres under a front step of df from rest at t = 0. */
struct ref {
	struct veh_params v;
	struct tyre ty;
	struct law l;	/* LAW_FRONT or LAW_CONST, with delay, lag, kr */
	double u, df;
};

/*
 * The derivative of (beta, r, q) at time t, with the step's delayed
 * copy taken at tm (mid-step, so that a jump at the delay falls on a
 * step boundary); *Ay the lateral acceleration.
 */
static void
ref_rhs(const struct ref *o, double tm, const double s[3], double ds[3],
    double *Ay)
{
	const struct veh_params *v = &o->v;
	double g, dr, fyf, fyr, Wf, Wr, L, u = o->u;

	L = v->a + v->b;
	Wf = v->M * 9.81 * v->b / L;
	Wr = v->M * 9.81 * v->a / L;
	g = tm >= o->l.delay ? o->l.k * o->df : 0;
	if (o->l.lag > 0) {
		ds[2] = (g - s[2]) / o->l.lag;
		g = s[2];
	} else
		ds[2] = 0;
	dr = g + o->l.kr * s[1];
	fyf = ref_axle(v->Caf, Wf, o->ty.mu_f, v->Cf,
	    s[0] + v->a * s[1] / u - o->df);
	fyr = ref_axle(v->Car, Wr, o->ty.mu_r, v->Cr,
	    s[0] - v->b * s[1] / u - dr);
	ds[0] = (fyf + fyr) / (v->M * u) - s[1];
	ds[1] = (v->a * fyf - v->b * fyr) / v->I;
	*Ay = (fyf + fyr) / v->M;
}

/* One RK4 step from t. */
static void
ref_step(const struct ref *o, double t, double s[3], double h)
{
	double k1[3], k2[3], k3[3], k4[3], y[3], ay, tm = t + h / 2;
	int i;

	ref_rhs(o, tm, s, k1, &ay);
	for (i = 0; i < 3; i++)
		y[i] = s[i] + h / 2 * k1[i];
	ref_rhs(o, tm, y, k2, &ay);
	for (i = 0; i < 3; i++)
		y[i] = s[i] + h / 2 * k2[i];
	ref_rhs(o, tm, y, k3, &ay);
	for (i = 0; i < 3; i++)
		y[i] = s[i] + h * k3[i];
	ref_rhs(o, tm, y, k4, &ay);
	for (i = 0; i < 3; i++)
		s[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

/* A response's samples. */
struct samp {
	double beta[NS], r[NS], Ay[NS];
	struct nl_step st;
	int rc;
	const char *why;
};

static void
run(struct samp *S, const struct veh_params *v, const struct tyre *ty,
    const struct law *l, double u, double df, double dt)
{
	S->why = "";
	S->rc = nl_step_run(v, ty, l, u, df, dt, NS, S->beta, S->r, S->Ay,
	    &S->st, &S->why);
}

/* The largest magnitude of y. */
static double
peak(const double *y)
{
	double m = 0;
	int i;

	for (i = 0; i < NS; i++)
		m = fmax(m, fabs(y[i]));
	return (m);
}

/* The largest difference of a and b over the peak of b. */
static double
reldiff(const double *a, const double *b)
{
	double e = 0;
	int i;

	for (i = 0; i < NS; i++)
		e = fmax(e, fabs(a[i] - b[i]));
	return (e / peak(b));
}

/* ------------------------------------------------------------- the tests */

/* The linear tyre is resp_grid() and resp_metrics(), to the bit. */
static void
test_linear(void)
{
	static struct samp S;
	struct tyre ty = mktyre(TYRE_LINEAR, 1, 1);
	struct law l = mklaw(LAW_CONST, -0.2);
	struct veh_params v;
	struct resp R;
	struct resp_metrics m;
	double b[NS], r[NS], a[NS];
	const char *why;
	int i, same;

	l.delay = 0.05;
	run(&S, &T1, &ty, &l, 25, 2 * DEG, 0.0025);
	tap_ok(S.rc == 0, "linear tyre: the step runs (%s)", S.why);
	resp_init(&R, &T1, &l, 25, 2 * DEG, &why);
	resp_grid(&R, 0.0025, NS, b, r, a);
	for (same = 1, i = 0; i < NS; i++)
		same = same && b[i] == S.beta[i] && r[i] == S.r[i] &&
		    a[i] == S.Ay[i];
	tap_ok(same, "linear tyre: every sample is resp_grid()'s");
	resp_metrics(&R, RESP_R, &m, &why);
	tap_ok(m.ss.value == S.st.m[RESP_R].ss.value &&
	    m.peak.value == S.st.m[RESP_R].peak.value &&
	    m.t90.value == S.st.m[RESP_R].t90.value && S.st.bounded,
	    "linear tyre: the metrics are resp_metrics()'s");
	v = T1;
	v.Car = 30000;	/* oversteer: u_crit near 31 m/s */
	run(&S, &v, &ty, &l, 60, 2 * DEG, 0.0025);
	tap_ok(S.rc == 0 && !S.st.bounded && S.st.m[RESP_R].ss.none != NULL,
	    "linear tyre above u_crit: unbounded, no steady state (%s)",
	    S.st.m[RESP_R].ss.none);
}

/*
 * A small step on the Fiala tyre is the linear one: the difference
 * relative to the peak falls in proportion to the step (the force
 * departs from -C alpha by C^2 alpha^2 / (3 mu W), relatively).
 */
static void
test_small(void)
{
	static struct samp L, F1, F2;
	struct tyre tl = mktyre(TYRE_LINEAR, 1, 1);
	struct tyre tf = mktyre(TYRE_FIALA, 1, 1);
	struct law l = mklaw(LAW_FRONT, 0);
	double e1[3], e2[3];

	run(&L, &T1, &tl, &l, 25, 0.1 * DEG, 0.0025);
	run(&F1, &T1, &tf, &l, 25, 0.1 * DEG, 0.0025);
	tap_ok(L.rc == 0 && F1.rc == 0, "0.1 deg step runs on both tyres");
	e1[0] = reldiff(F1.r, L.r);
	e1[1] = reldiff(F1.Ay, L.Ay);
	e1[2] = reldiff(F1.beta, L.beta);
	tap_ok(e1[0] < 1e-2 && e1[1] < 1e-2 && e1[2] < 1e-2,
	    "0.1 deg: fiala = linear within 1%% of the peak (%.1e %.1e "
	    "%.1e)", e1[0], e1[1], e1[2]);
	tap_ok(e1[0] > 1e-5, "... but not identical (%.1e)", e1[0]);
	run(&L, &T1, &tl, &l, 25, 0.05 * DEG, 0.0025);
	run(&F2, &T1, &tf, &l, 25, 0.05 * DEG, 0.0025);
	e2[0] = reldiff(F2.r, L.r);
	e2[1] = reldiff(F2.Ay, L.Ay);
	e2[2] = reldiff(F2.beta, L.beta);
	tap_ok(fabs(e2[0] / e1[0] - 0.5) < 0.05 &&
	    fabs(e2[1] / e1[1] - 0.5) < 0.05 &&
	    fabs(e2[2] / e1[2] - 0.5) < 0.05, "half the step, half the "
	    "relative difference (%.3f %.3f %.3f)", e2[0] / e1[0],
	    e2[1] / e1[1], e2[2] / e1[2]);
}

/*
 * A large step against RK4: every sample on the RK4 grid (dt a multiple
 * of HRK) within 1e-6 of each output's peak.
 */
static void
check_rk4(const char *name, const struct ref *o, double dt, double ref_lin)
{
	static struct samp F;
	struct tyre tl = mktyre(TYRE_LINEAR, 1, 1);
	static struct samp L;
	double s[3] = { 0, 0, 0 }, ds[3], ay, e[3] = { 0, 0, 0 }, t;
	long i, k, per;

	run(&F, &o->v, &o->ty, &o->l, o->u, o->df, dt);
	tap_ok(F.rc == 0, "%s: runs (%s)", name, F.why);
	per = lround(dt / HRK);
	for (i = 0; i < NS; i++) {
		if (i > 0)
			for (k = 0; k < per; k++) {
				t = ((i - 1) * per + k) * HRK;
				ref_step(o, t, s, HRK);
			}
		/* the output just after: its delayed input taken at t+ */
		ref_rhs(o, i * dt + HRK / 2, s, ds, &ay);
		e[0] = fmax(e[0], fabs(s[0] - F.beta[i]));
		e[1] = fmax(e[1], fabs(s[1] - F.r[i]));
		e[2] = fmax(e[2], fabs(ay - F.Ay[i]));
	}
	tap_ok(e[0] <= 1e-6 * peak(F.beta) && e[1] <= 1e-6 * peak(F.r) &&
	    e[2] <= 1e-6 * peak(F.Ay), "%s: = RK4 to 1e-6 of the peaks "
	    "(%.1e %.1e %.1e)", name, e[0] / peak(F.beta), e[1] / peak(F.r),
	    e[2] / peak(F.Ay));
	run(&L, &o->v, &tl, &o->l, o->u, o->df, dt);
	tap_ok(reldiff(F.r, L.r) > ref_lin, "%s: differs from the linear "
	    "tyre's by %.0f%% of its yaw-rate peak", name,
	    100 * reldiff(F.r, L.r));
}

static void
test_rk4(void)
{
	struct ref o;

	o.v = T1;
	o.ty = mktyre(TYRE_FIALA, 1, 1);
	o.l = mklaw(LAW_FRONT, 0);
	o.u = 25;
	o.df = 6 * DEG;
	check_rk4("6 deg step, front steer", &o, 0.003, 0.2);
	o.ty = mktyre(TYRE_FIALA, 0.9, 0.7);
	o.l = mklaw(LAW_CONST, 0.2);
	o.l.delay = 0.1;
	o.l.lag = 0.05;
	o.l.kr = 0.02;
	o.v.Cf = 2e-6;
	o.v.Cr = 1e-6;
	o.u = 20;
	o.df = -5 * DEG;
	check_rk4("-5 deg step, const 0.2, delay, lag, kr, compliance, "
	    "mu 0.9/0.7", &o, 0.003, 0.1);
}

/* A step settles on the steady state the readouts give, metrics on it. */
static void
test_steady(void)
{
	static struct samp F;
	struct tyre ty = mktyre(TYRE_FIALA, 1, 1);
	struct law l = mklaw(LAW_FRONT, 0);
	struct mdl_readouts ro;
	const struct resp_metrics *m;
	const char *why;
	double df = 6 * DEG, y, z, y0, y1;
	int i, ok;

	run(&F, &T1, &ty, &l, 25, df, 0.03);
	tap_ok(F.rc == 0 && F.st.bounded, "6 deg over 30 s runs, bounded "
	    "(%s)", F.why);
	ok = mdl_update_at(&T1, &l, 25, df, MDL_F_EQ, &ro, &why) == 0 &&
	    tyre_readouts(&T1, &ty, &l, 25, df, &ro, &why) == 0;
	tap_ok(ok && ro.r_ss.none == NULL && ro.Ay_ss.none == NULL &&
	    ro.beta_ss.none == NULL, "the readouts have a steady state");
	tap_rel(F.st.m[RESP_R].ss.value, ro.r_ss.value, 1e-12,
	    "steady r is the readout r_ss");
	tap_rel(F.st.m[RESP_AY].ss.value, ro.Ay_ss.value, 1e-12,
	    "steady Ay is the readout Ay_ss");
	tap_rel(F.st.m[RESP_BETA].ss.value, ro.beta_ss.value, 1e-12,
	    "steady beta is the readout beta_ss");
	tap_rel(F.r[NS - 1], ro.r_ss.value, 1e-7, "r settles on r_ss");
	tap_rel(F.Ay[NS - 1], ro.Ay_ss.value, 1e-7, "Ay settles on Ay_ss");
	tap_rel(F.beta[NS - 1], ro.beta_ss.value, 1e-7,
	    "beta settles on beta_ss");
	tap_ok(fabs(ro.Ay_ss.value / 9.81 - 0.2 * 6) > 0.1,
	    "... which is not the linear tyre's (%.3f g)",
	    ro.Ay_ss.value / 9.81);

	/* the metrics: the samples around them say the same */
	m = &F.st.m[RESP_R];
	tap_ok(m->t90.none == NULL && m->peak.none == NULL,
	    "r has a 90%% time and a peak");
	i = (int)floor(m->t90.value / 0.03);
	y0 = F.r[i] / m->ss.value;
	y1 = F.r[i + 1] / m->ss.value;
	tap_ok(y0 < 0.9 && y1 >= 0.9, "t90 = %.4f s falls between the "
	    "samples that cross 90%% (%.4f %.4f)", m->t90.value, y0, y1);
	for (y = 0, i = 0; i < NS; i++) {
		if (i * 0.03 > m->tpeak.value + 0.2)
			break;
		y = fmax(y, F.r[i]);
	}
	tap_ok(m->peak.value >= y && m->peak.value - y < 1e-3 * y,
	    "the r peak %.6g is at or just above the samples' %.6g",
	    m->peak.value, y);
	z = (m->peak.value - m->ss.value) / m->ss.value;
	tap_rel(m->overshoot.value, z, 1e-12, "overshoot = (peak - ss) / ss");
}

/* No steady state beyond the rear limit: none, with the readouts' reason. */
static void
test_none(void)
{
	static struct samp F;
	struct tyre ty = mktyre(TYRE_FIALA, 1, 0.6);
	struct law l = mklaw(LAW_FRONT, 0);
	struct mdl_readouts ro;
	const char *why;
	int i, fin;

	run(&F, &T1, &ty, &l, 25, 8 * DEG, 0.004);
	tap_ok(F.rc == 0 && F.st.bounded, "8 deg on mu_r 0.6: runs (%s)",
	    F.why);
	mdl_update_at(&T1, &l, 25, 8 * DEG, MDL_F_EQ, &ro, &why);
	tyre_readouts(&T1, &ty, &l, 25, 8 * DEG, &ro, &why);
	tap_ok(ro.r_ss.none != NULL && F.st.m[RESP_R].ss.none != NULL &&
	    strcmp(ro.r_ss.none, F.st.m[RESP_R].ss.none) == 0,
	    "no steady state, for the reason the readout gives (%s)",
	    F.st.m[RESP_R].ss.none);
	tap_ok(F.st.m[RESP_AY].t90.none != NULL &&
	    F.st.m[RESP_BETA].peak.none != NULL, "and no metrics");
	for (fin = 1, i = 0; i < NS; i++)
		fin = fin && isfinite(F.beta[i]) && isfinite(F.r[i]);
	tap_ok(fin && fabs(F.beta[NS - 1]) > 20 * DEG,
	    "the car spins: beta %.0f deg at 4 s", F.beta[NS - 1] / DEG);
}

/*
 * The tyres at an instant (the car view's): veh_tyres() on the linear
 * tyre, never sliding; on the Fiala tyre the force written out, the
 * wheel turned back by the compliance, and an axle said to slide exactly
 * where its slip angle reaches alpha_sl = 3 mu W / C, where its force is
 * mu W.
 */
static void
test_tyres(void)
{
	struct tyre tl = mktyre(TYRE_LINEAR, 1, 1);
	struct tyre tf = mktyre(TYRE_FIALA, 0.7, 1);
	struct veh_tyres a, b;
	struct veh_params v = T1;
	const char *why;
	double Wf, Wr, asf, asr, fyf, fyr, x;
	int sf, sr, same;

	v.Cf = 2e-6;
	v.Cr = 1e-6;
	Wf = v.M * 9.81 * v.b / (v.a + v.b);
	Wr = v.M * 9.81 * v.a / (v.a + v.b);
	asf = 3 * 0.7 * Wf / v.Caf;
	asr = 3 * 1.0 * Wr / v.Car;
	veh_tyres(&v, 20, -2 * DEG, 0.3, 10 * DEG, 1 * DEG, &a, &why);
	sf = sr = 7;
	tap_ok(tyre_tyres(&v, &tl, 20, -2 * DEG, 0.3, 10 * DEG, 1 * DEG, &b,
	    &sf, &sr, &why) == 0, "tyre_tyres: linear runs (%s)", why);
	same = memcmp(&a, &b, sizeof a) == 0;
	tap_ok(same && sf == 0 && sr == 0, "linear: veh_tyres() to the bit, "
	    "no axle slides");
	/* front beyond its limit, rear within */
	tap_ok(tyre_tyres(&v, &tf, 20, -2 * DEG, 0.3, 20 * DEG, 0, &b, &sf,
	    &sr, &why) == 0, "tyre_tyres: fiala runs (%s)", why);
	fyf = ref_axle(v.Caf, Wf, 0.7, v.Cf, b.vf - 20 * DEG);
	fyr = ref_axle(v.Car, Wr, 1.0, v.Cr, b.vr);
	tap_rel(b.Fyf, fyf, 1e-9, "fiala: Fyf is the force written out");
	tap_rel(b.Fyr, fyr, 1e-9, "fiala: Fyr is the force written out");
	tap_rel(b.vf, -2 * DEG + v.a * 0.3 / 20, 1e-12, "vf = beta + a r/u");
	tap_rel(b.wf, 20 * DEG - v.Cf * b.Fyf, 1e-12,
	    "the wheel turned back by C_f Fyf");
	tap_rel(b.af, b.wf - b.vf, 1e-9, "af = wf - vf");
	tap_ok(sf && fabs(b.af) >= asf && !sr && fabs(b.ar) < asr,
	    "the front slides (af %.2f >= %.2f deg), the rear does not "
	    "(%.2f < %.2f)", b.af / DEG, asf / DEG, b.ar / DEG, asr / DEG);
	tap_rel(b.Fyf, 0.7 * Wf, 1e-12, "a sliding front carries mu_f Wf");
	/* just either side of the front's limit: no compliance there */
	v.Cf = 0;
	x = -2 * DEG + v.a * 0.3 / 20;	/* vf: df = vf + alpha_sl slides */
	tyre_tyres(&v, &tf, 20, -2 * DEG, 0.3, x + asf * (1 - 1e-9), 0, &b,
	    &sf, &sr, &why);
	tap_ok(!sf, "alpha a hair below alpha_sl: not sliding");
	tyre_tyres(&v, &tf, 20, -2 * DEG, 0.3, x + asf * (1 + 1e-9), 0, &b,
	    &sf, &sr, &why);
	tap_ok(sf, "a hair beyond: sliding");
	REFUSED(tyre_tyres(&v, &tf, 0.5, 0, 0, DEG, 0, &b, &sf, &sr, &why),
	    "tyre_tyres: u = 0.5 refused (%s)", why);
	tf.mu_f = 0;
	REFUSED(tyre_tyres(&v, &tf, 20, 0, 0, DEG, 0, &b, &sf, &sr, &why),
	    "tyre_tyres: mu_f = 0 refused (%s)", why);
}

static void
test_refused(void)
{
	struct tyre ty = mktyre(TYRE_FIALA, 1, 1);
	struct law l = mklaw(LAW_FRONT, 0);
	struct nl_step st;
	double y[4];
	const char *why;

	REFUSED(nl_step_run(&T1, &ty, &l, 25, DEG, 0.01, 1, y, y, y, &st,
	    &why), "one sample refused (%s)", why);
	REFUSED(nl_step_run(&T1, &ty, &l, 25, DEG, 0, 4, y, y, y, &st,
	    &why), "dt = 0 refused (%s)", why);
	REFUSED(nl_step_run(&T1, &ty, &l, 25, DEG, 300, 4, y, y, y, &st,
	    &why), "a span of 900 s refused (%s)", why);
	ty.mu_r = 5;
	REFUSED(nl_step_run(&T1, &ty, &l, 25, DEG, 0.01, 4, y, y, y, &st,
	    &why), "mu_r = 5 refused (%s)", why);
	ty.mu_r = 1;
	REFUSED(nl_step_run(&T1, &ty, &l, -1, DEG, 0.01, 4, y, y, y, &st,
	    &why), "u = -1 refused (%s)", why);
}

int
main(void)
{
	test_linear();
	test_small();
	test_rk4();
	test_steady();
	test_none();
	test_tyres();
	test_refused();
	return (tap_done());
}
