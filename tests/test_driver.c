/*
 * test_driver.c -- unit tests of the driver in the loop on the ISO 3888
 * courses: runs against a closed loop written out again here and
 * integrated by classical RK4 at a fine fixed step (the car of (7), or
 * on Fiala's tyre, the rear law with its delay, lag and feedback, the
 * preview driver and its lag), each peak to 1e-6 of itself; the gain of
 * the circle through the preview point; the steer's lock; the fastest
 * clean speed where the answer is known; and the refusals.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"
#include "tests/fixture.h"
#include "tests/tap.h"

#define DEG	MDL_DEG
#define H	2e-4	/* RK4 step [s] */
#define NX	7	/* beta, r, psi, X, Y, q, df */

/* ------------------------------------------------ an independent model */

struct ref {
	struct veh_params v;
	struct law l;
	struct course c;
	double u, Tp, Td, G;
	double k;		/* the law's ratio at u */
	int fiala;
	double mu;
	double *hist;		/* df at each step, for the delay */
	double *hdot;		/* and its rate */
	long nh;
};

/* A Fiala axle force on slip angle al, stiffness C, load W. */
static double
fiala(double C, double W, double mu, double al)
{
	double asl = 3 * mu * W / C, q;

	if (fabs(al) >= asl)
		return (-mu * W * (al > 0 ? 1 : -1));
	q = 1 - fabs(al) / asl;
	return (-mu * W * (1 - q * q * q) * (al > 0 ? 1 : -1));
}

/* The blend of the reference line, written again. */
static double
ref_yref(const struct ref *o, double x)
{
	const struct course_lane *a, *b;
	double x0, x1, s;
	int i;

	for (i = 0; i < 2; i++) {
		a = &o->c.lane[i];
		b = &o->c.lane[i + 1];
		x0 = a->x1 - o->c.E;
		x1 = b->x0 + o->c.E;
		if (x <= x0)
			return (a->yc);
		if (x < x1) {
			s = (x - x0) / (x1 - x0);
			return (a->yc + (b->yc - a->yc) *
			    (1 - cos(MDL_PI * s)) / 2);
		}
	}
	return (o->c.lane[2].yc);
}

/* df at time t before the step now at index n, by cubic Hermite. */
static double
ref_past(const struct ref *o, double t)
{
	long i;
	double s, y0, y1, d0, d1;

	if (t <= 0)
		return (0);
	i = (long)floor(t / H);
	if (i >= o->nh - 1)
		i = o->nh - 2;
	s = t / H - i;
	y0 = o->hist[i];
	y1 = o->hist[i + 1];
	d0 = o->hdot[i] * H;
	d1 = o->hdot[i + 1] * H;
	return ((2 * s * s * s - 3 * s * s + 1) * y0 +
	    (s * s * s - 2 * s * s + s) * d0 +
	    (-2 * s * s * s + 3 * s * s) * y1 + (s * s * s - s * s) * d1);
}

/* The closed loop's derivative; dr and Ay out. */
static void
ref_f(const struct ref *o, double t, const double *x, double *dx,
    double *drp, double *ayp)
{
	const struct veh_params *v = &o->v;
	double u = o->u, s, ep, cmd, dfd, g, dr, af, ar, Fyf, Fyr, Wf, Wr;

	s = u * o->Tp;
	ep = ref_yref(o, x[3] + s * cos(x[2])) - (x[4] + s * sin(x[2]));
	cmd = o->G * ep;
	if (cmd > 45 * DEG)
		cmd = 45 * DEG;
	if (cmd < -45 * DEG)
		cmd = -45 * DEG;
	dx[6] = (cmd - x[6]) / o->Td;
	dfd = o->l.delay > 0 ? ref_past(o, t - o->l.delay) : x[6];
	g = o->k * dfd;
	dr = (o->l.lag > 0 ? x[5] : g) + o->l.kr * x[1];
	af = x[0] + v->a * x[1] / u - x[6];
	ar = x[0] - v->b * x[1] / u - dr;
	if (o->fiala) {
		Wf = v->M * MDL_G * v->b / (v->a + v->b);
		Wr = v->M * MDL_G * v->a / (v->a + v->b);
		Fyf = fiala(v->Caf, Wf, o->mu, af);
		Fyr = fiala(v->Car, Wr, o->mu, ar);
	} else {
		/* with compliance: C' of (6) */
		Fyf = -v->Caf / (1 + v->Caf * v->Cf) * af;
		Fyr = -v->Car / (1 + v->Car * v->Cr) * ar;
	}
	dx[0] = (Fyf + Fyr) / (v->M * u) - x[1];
	dx[1] = (v->a * Fyf - v->b * Fyr) / v->I;
	dx[2] = x[1];
	dx[3] = u * cos(x[2] + x[0]);
	dx[4] = u * sin(x[2] + x[0]);
	dx[5] = o->l.lag > 0 ? (g - x[5]) / o->l.lag : 0;
	if (drp != NULL)
		*drp = dr;
	if (ayp != NULL)
		*ayp = (Fyf + Fyr) / v->M;
}

struct refpk {
	double df, dr, beta, r, Ay, dev, t_end, y_end;
	double pen[COURSE_SIDES];
};

/* Keep the cone depths of one pose. */
static void
ref_cones(const struct ref *o, const double *x, struct refpk *p)
{
	const struct course *c = &o->c;
	double cx, cy, xc, yc, ys, v;
	int k, s;

	for (k = 0; k < 4; k++) {
		cx = k < 2 ? c->front : -c->rear;
		cy = (k == 0 || k == 3) ? c->W / 2 : -c->W / 2;
		xc = x[3] + cx * cos(x[2]) - cy * sin(x[2]);
		yc = x[4] + cx * sin(x[2]) + cy * cos(x[2]);
		for (s = 0; s < COURSE_SIDES; s++) {
			if (xc < c->lane[s / 2].x0 || xc > c->lane[s / 2].x1)
				continue;
			ys = course_side_y(c, s);
			v = s % 2 == 0 ? yc - ys : ys - yc;
			if (v > p->pen[s])
				p->pen[s] = v;
		}
	}
}

/* RK4 from x = -20 m to 20 m past the course; the peaks of the samples. */
static void
ref_run(struct ref *o, struct refpk *p)
{
	double x[NX], k1[NX], k2[NX], k3[NX], k4[NX], y[NX], t, dr, ay, xe;
	double xp[NX], tp;
	long n, nmax;
	int i, s;

	memset(x, 0, sizeof(x));
	x[3] = -20;
	xe = o->c.length + 20;
	memset(p, 0, sizeof(*p));
	for (s = 0; s < COURSE_SIDES; s++)
		p->pen[s] = -HUGE_VAL;
	nmax = (long)(3 * (o->c.length + 40) / o->u / H) + 2;
	o->hist = malloc(nmax * sizeof(double));
	o->hdot = malloc(nmax * sizeof(double));
	t = 0;
	for (n = 0; n < nmax - 1; n++) {
		ref_f(o, t, x, k1, &dr, &ay);
		o->hist[n] = x[6];
		o->hdot[n] = k1[6];
		o->nh = n + 1;
		p->df = fmax(p->df, fabs(x[6]));
		p->dr = fmax(p->dr, fabs(dr));
		p->beta = fmax(p->beta, fabs(x[0]));
		p->r = fmax(p->r, fabs(x[1]));
		p->Ay = fmax(p->Ay, fabs(ay));
		if (x[3] >= 0 && x[3] <= o->c.length)
			p->dev = fmax(p->dev, fabs(x[4] - ref_yref(o, x[3])));
		ref_cones(o, x, p);
		if (x[3] >= xe)
			break;
		/* the next df is needed by the stages only a delay back */
		o->hist[n + 1] = x[6] + H * k1[6];
		o->hdot[n + 1] = k1[6];
		o->nh = n + 1;
		for (i = 0; i < NX; i++)
			y[i] = x[i] + H / 2 * k1[i];
		ref_f(o, t + H / 2, y, k2, NULL, NULL);
		for (i = 0; i < NX; i++)
			y[i] = x[i] + H / 2 * k2[i];
		ref_f(o, t + H / 2, y, k3, NULL, NULL);
		for (i = 0; i < NX; i++)
			y[i] = x[i] + H * k3[i];
		ref_f(o, t + H, y, k4, NULL, NULL);
		memcpy(xp, x, sizeof(x));
		tp = t;
		for (i = 0; i < NX; i++)
			x[i] += H / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
		t += H;
		if (x[3] >= xe) {
			/* the end, by linear interpolation within the step */
			p->t_end = tp + H * (xe - xp[3]) / (x[3] - xp[3]);
			p->y_end = xp[4] + (x[4] - xp[4]) * (xe - xp[3]) /
			    (x[3] - xp[3]);
		}
	}
	free(o->hist);
	free(o->hdot);
}

/* Set up the reference for a car, law, course and speed. */
static void
ref_init(struct ref *o, const struct veh_params *v, const struct law *l,
    enum course_kind ck, double u, double Tp, double Td, int fiala,
    double mu)
{
	double kL;
	const char *why;

	memset(o, 0, sizeof(*o));
	o->v = *v;
	o->l = *l;
	o->u = u;
	o->Tp = Tp;
	o->Td = Td;
	o->fiala = fiala;
	o->mu = mu;
	course_init(&o->c, ck, COURSE_CENTRE, v, 1.7, &why);
	law_ratio(l, v, u, 0, &o->k, &kL, &why);
	/* the gain written again: (L + K u^2/g), K of (11) */
	o->G = 2 * (v->a + v->b + (v->M * MDL_G * v->b / (v->a + v->b) /
	    (v->Caf / (1 + v->Caf * v->Cf)) - v->M * MDL_G * v->a /
	    (v->a + v->b) / (v->Car / (1 + v->Car * v->Cr))) * u * u /
	    MDL_G) / (u * Tp * u * Tp);
}

/* One run against the reference: each peak to 1e-6 of itself. */
static void
check_run(const char *name, const struct veh_params *v, const struct law *l,
    enum course_kind ck, double u, int fiala, double mu)
{
	struct ref o;
	struct refpk p;
	struct course c;
	struct driver d;
	struct tyre ty;
	struct driver_metrics m;
	const char *why;
	int s, rv;

	ref_init(&o, v, l, ck, u, 0.4, 0.1, fiala, mu);
	ref_run(&o, &p);
	course_init(&c, ck, COURSE_CENTRE, v, 1.7, &why);
	driver_init(&d);
	tyre_init(&ty);
	if (fiala) {
		ty.kind = TYRE_FIALA;
		ty.mu_f = ty.mu_r = mu;
	}
	rv = driver_run(&c, &d, v, &ty, l, u, 0.01, NULL, NULL, &m, &why);
	if (!tap_ok(rv == 0, "%s: runs (%s)", name, rv == 0 ? "" : why))
		return;
	tap_rel(m.G, o.G, 1e-12, "%s: G = 2 (L + K u^2/g)/(u Tp)^2", name);
	tap_rel(m.df_peak, p.df, 1e-6, "%s: df_peak %.4f deg", name,
	    p.df / DEG);
	if (p.dr > 0)
		tap_rel(m.dr_peak, p.dr, 1e-6, "%s: dr_peak %.4f deg", name,
		    p.dr / DEG);
	else
		tap_abs(m.dr_peak, 0, 0, "%s: dr_peak 0", name);
	tap_rel(m.beta_peak, p.beta, 1e-6, "%s: beta_peak %.4f deg", name,
	    p.beta / DEG);
	tap_rel(m.r_peak, p.r, 1e-6, "%s: r_peak %.4f deg/s", name,
	    p.r / DEG);
	tap_rel(m.Ay_peak, p.Ay, 1e-6, "%s: Ay_peak %.4f g", name,
	    p.Ay / MDL_G);
	tap_rel(m.dev_max, p.dev, 1e-6, "%s: dev_max %.4f m", name, p.dev);
	tap_abs(m.t_end, p.t_end, 1e-6, "%s: ends at %.4f s", name, p.t_end);
	for (s = 0; s < COURSE_SIDES; s++)
		tap_abs(m.pk.pen[s], p.pen[s], 1e-3, "%s: %s at %.4f m", name,
		    course_side_name(s), p.pen[s]);
	tap_ok(m.reached && m.passed == (m.hits == 0), "%s: %d sides "
	    "touched, %s", name, m.hits, m.passed ? "passed" : "not passed");
}

/* The closed loop against the reference, laws and tyres. */
static void
test_runs(void)
{
	struct law l;

	law_init(&l, LAW_FRONT);
	check_run("front, 3888-1, 15 m/s", &T1, &l, COURSE_3888_1, 15, 0, 1);
	law_init(&l, LAW_ZS);
	check_run("zs, 3888-1, 20 m/s", &T1, &l, COURSE_3888_1, 20, 0, 1);
	check_run("zs, 3888-2, 12 m/s", &T1, &l, COURSE_3888_2, 12, 0, 1);
	l = mklaw(LAW_CONST, 0.2);
	l.lag = 0.08;
	l.kr = 0.05;
	check_run("const 0.2 lag kr, 3888-2", &T1, &l, COURSE_3888_2, 14, 0,
	    1);
	l = mklaw(LAW_CONST, -0.3);
	l.delay = 0.05;
	check_run("const -0.3 delay 0.05", &T1, &l, COURSE_3888_1, 16, 0, 1);
	law_init(&l, LAW_FRONT);
	check_run("front on Fiala mu 1", &T1, &l, COURSE_3888_1, 16.5, 1, 1);
	law_init(&l, LAW_ZS);
	check_run("zs on Fiala mu 0.8", &T1, &l, COURSE_3888_1, 14, 1, 0.8);
}

/* The lock: a driver with a huge gain never passes 45 deg. */
static void
test_lock(void)
{
	struct course c;
	struct driver d;
	struct tyre ty;
	struct law l;
	struct driver_metrics m;
	const char *why;

	course_init(&c, COURSE_3888_1, COURSE_CENTRE, &T1, 1.7, &why);
	driver_init(&d);
	d.G = 90;
	d.Td = 0.01;
	tyre_init(&ty);
	law_init(&l, LAW_FRONT);
	tap_ok(driver_run(&c, &d, &T1, &ty, &l, 5, 0.01, NULL, NULL, &m,
	    &why) == 0, "a wild driver runs");
	tap_ok(m.df_peak <= 45 * DEG * (1 + 1e-12) && m.df_peak > 40 * DEG,
	    "its steer stops at 45 deg (%.6f deg)", m.df_peak / DEG);
}

/* The fastest clean speed where it is known. */
static void
test_fastest(void)
{
	struct course c;
	struct driver d;
	struct tyre ty;
	struct law l;
	struct driver_fastest f;
	struct driver_metrics m;
	const char *why;
	double u;

	course_init(&c, COURSE_3888_1, COURSE_CENTRE, &T1, 1.7, &why);
	driver_init(&d);
	tyre_init(&ty);
	law_init(&l, LAW_FRONT);
	/* by the runs themselves: the last clean grid speed before a touch */
	for (u = 10; u <= 40; u += 0.25) {
		driver_run(&c, &d, &T1, &ty, &l, u, 1, NULL, NULL, &m, &why);
		if (!m.passed)
			break;
	}
	tap_ok(driver_fastest(&c, &d, &T1, &ty, &l, 10, 40, NULL, NULL, &f,
	    &why) == 0, "fastest runs");
	tap_abs(f.u, u - 0.25, 1e-12, "fastest %.2f m/s: the grid speed "
	    "before the first touch", f.u);
	tap_abs(f.u_fail, u, 1e-12, "and the first touch at %.2f m/s", u);
	tap_ok(f.runs == (int)((u - 10) / 0.25 + 1.5),
	    "the search stops at the first touch (%d runs)", f.runs);
	/* a range that is clean throughout gives its top */
	tap_ok(driver_fastest(&c, &d, &T1, &ty, &l, 10, 11.1, NULL, NULL, &f,
	    &why) == 0 && f.u == 11 && isnan(f.u_fail),
	    "clean throughout 10-11.1: 11 m/s on the grid");
	/* a car too wide for lane A never starts clean */
	course_init(&c, COURSE_3888_1, COURSE_CENTRE, &T1, 3.0, &why);
	c.lane[0].w = 2.9;	/* narrower than the body */
	tap_ok(driver_fastest(&c, &d, &T1, &ty, &l, 10, 20, NULL, NULL, &f,
	    &why) == 0 && isnan(f.u) && f.u_fail == 10 && f.runs == 1,
	    "a body wider than lane A: none, failing at once");
	tap_ok(f.fail.mask & 3, "it touches lane A's lines");
}

/* Refusals. */
static void
test_refusals(void)
{
	struct course c;
	struct driver d;
	struct tyre ty;
	struct law l;
	struct driver_metrics m;
	struct driver_fastest f;
	const char *why;
	struct veh_params v = T1;

	course_init(&c, COURSE_3888_1, COURSE_CENTRE, &T1, 1.7, &why);
	tyre_init(&ty);
	law_init(&l, LAW_FRONT);
	driver_init(&d);
	d.Tp = 0.01;
	REFUSED(driver_run(&c, &d, &T1, &ty, &l, 20, 0.01, NULL, NULL, &m,
	    &why), "T_p 0.01 s refused (%s)", why);
	driver_init(&d);
	d.Td = 0;
	REFUSED(driver_validate(&d, &why), "T_d 0 refused (%s)", why);
	d.Td = 0.1;
	d.G = -1;
	REFUSED(driver_validate(&d, &why), "G < 0 refused (%s)", why);
	driver_init(&d);
	REFUSED(driver_run(&c, &d, &T1, &ty, &l, 0.5, 0.01, NULL, NULL, &m,
	    &why), "u 0.5 m/s refused (%s)", why);
	REFUSED(driver_fastest(&c, &d, &T1, &ty, &l, 20, 10, NULL, NULL, &f,
	    &why), "U1 < U0 refused (%s)", why);
	/* oversteer above u_crit: the car's own gain is negative */
	v.Car = 41000;
	REFUSED(driver_run(&c, &d, &v, &ty, &l, 40, 0.01, NULL, NULL, &m,
	    &why), "no gain of its own above u_crit (%s)", why);
}

int
main(void)
{
	test_runs();
	test_lock();
	test_fastest();
	test_refusals();
	return (tap_done());
}
