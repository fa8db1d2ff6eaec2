/*
 * driver.c -- a driver in the loop on the ISO 3888 courses: a single
 * point preview driver steering the car (linear or Fiala tyre, any
 * steer law) along a course's reference line, integrated with the
 * car's own equations (nl_deriv) by the model's one integrator (ode.c),
 * the driver's steer a state of its own; the cone test and the peaks
 * found on the integrator's dense output; and the fastest clean speed.
 *
 * Beyond the paper, which is open loop throughout.
 */

#include <math.h>

#include "model/model.h"
#include "model/model_int.h"

#define DRV_NX		(NL_NX + 1)	/* the car's state and the driver's df */
#define DRV_DF		NL_NX
#define DRV_HMIN	1e-12		/* smallest step [s] */
#define DRV_STEPS_MAX	200000L		/* most steps of one run */
#define DRV_HIST	2048		/* steps of df kept for the rear delay */
#define DRV_SPAN	3.0		/* a run gives up after this many times
					   the time of the course at u [s] */
#define DRV_GRID	0.25		/* the fastest clean speed's grid [m/s] */
#define DRV_RTOL	1e-8		/* relative error of a step: peaks to 1e-7 */

/* Absolute tolerances: angles and rates [rad, rad/s], positions [m]. */
static const double drv_atol[DRV_NX] = { 1e-12, 1e-12, 1e-12, 1e-9, 1e-9,
					 1e-12, 1e-12 };

/* The driver of the defaults: T_p 0.4 s, T_d 0.1 s, G of the car. */
void
driver_init(struct driver *d)
{
	d->Tp = DRIVER_TP;
	d->Td = DRIVER_TD;
	d->G = NAN;
}

/* Check a driver. */
int
driver_validate(const struct driver *d, const char **why)
{
	if (!(d->Tp >= DRIVER_TP_MIN && d->Tp <= DRIVER_TP_MAX)) {
		*why = "the preview time T_p must be between 0.05 and 3 s";
		return (-1);
	}
	if (!(d->Td >= DRIVER_TD_MIN && d->Td <= DRIVER_TD_MAX)) {
		*why = "the driver's lag T_d must be between 0.01 and 2 s";
		return (-1);
	}
	if (!isnan(d->G) && !(d->G > 0 && d->G <= DRIVER_G_MAX)) {
		*why = "the driver's gain G must be > 0 and at most 100 rad/m";
		return (-1);
	}
	return (0);
}

/*
 * The gain at speed u: G if given, else that of the circle through the
 * point; fails where the car's own is not positive.
 */
static int
driver_gain(const struct driver *d, const struct veh_params *v, double u,
    double *G, const char **why)
{
	double s;

	if (!isnan(d->G)) {
		*G = d->G;
		return (0);
	}
	/* the steer of the circle through the preview point, for this K */
	s = u * d->Tp;
	*G = 2 * (veh_L(v) + veh_K(v) * u * u / MDL_G) / (s * s);
	if (!(*G > 0)) {
		*why = "the driver's gain 2 (L + K u^2/g) / (u T_p)^2 is not "
		    "positive above u_crit: give G";
		return (-1);
	}
	return (0);
}

/* A closed-loop run under way. */
struct drv_run {
	const struct course *c;
	const struct driver *d;
	struct nl_car car;
	double u, G;
	/* the driver's df over the last DRV_HIST steps, for the delay */
	int nh, h0;			/* steps kept, the oldest */
	double ht0[DRV_HIST], hh[DRV_HIST], hc[DRV_HIST][5];
	double hx0;			/* df before the first step */
	struct ode_dp od, prev;		/* this step and the one before */
	int has_prev;
};

/* The driver's df at time t from the steps kept (0 before t = 0). */
static double
drv_hist(const struct drv_run *r, double t)
{
	const double *c;
	double th, th1;
	int lo, hi, m, i;

	if (r->nh == 0 || t <= r->ht0[r->h0])
		return (r->hx0);
	/* the last step starting at or before t */
	lo = 0;
	hi = r->nh - 1;
	while (lo < hi) {
		m = (lo + hi + 1) / 2;
		if (r->ht0[(r->h0 + m) % DRV_HIST] <= t)
			lo = m;
		else
			hi = m - 1;
	}
	i = (r->h0 + lo) % DRV_HIST;
	c = r->hc[i];
	th = r->hh[i] > 0 ? (t - r->ht0[i]) / r->hh[i] : 0;
	if (th > 1)
		th = 1;
	th1 = 1 - th;
	return (c[0] + th * (c[1] + th1 * (c[2] + th * (c[3] + th1 * c[4]))));
}

/* Keep the df of the step just taken. */
static void
drv_keep(struct drv_run *r)
{
	int i, j;

	if (r->nh < DRV_HIST)
		i = (r->h0 + r->nh++) % DRV_HIST;
	else {
		i = r->h0;
		r->h0 = (r->h0 + 1) % DRV_HIST;
	}
	r->ht0[i] = r->od.t0;
	r->hh[i] = r->od.h;
	for (j = 0; j < 5; j++)
		r->hc[i][j] = r->od.rc[j][DRV_DF];
}

/* The preview error e_p at state x. */
static double
drv_ep(const struct drv_run *r, const double *x)
{
	double s = r->u * r->d->Tp;

	return (course_yref(r->c, x[NL_X] + s * cos(x[NL_PSI])) -
	    (x[NL_Y] + s * sin(x[NL_PSI])));
}

/* The derivative of the closed loop. */
static void
drv_eval(const struct drv_run *r, double t, const double *x, double *dx,
    struct nl_out *out)
{
	double cmd, dfd, d;

	/* T_d df' = G e_p - df, the demand held within the steer's lock */
	cmd = r->G * drv_ep(r, x);
	cmd = fmax(-MDL_DF_MAX, fmin(MDL_DF_MAX, cmd));
	dx[DRV_DF] = (cmd - x[DRV_DF]) / r->d->Td;
	d = r->car.l->delay;
	dfd = d > 0 ? (t - d <= 0 ? 0 : drv_hist(r, t - d)) : x[DRV_DF];
	nl_deriv(&r->car, x, x[DRV_DF], dfd, dx, out);
}

static void
drv_fn(double t, const double *x, double *dx, const void *p)
{
	drv_eval(p, t, x, dx, NULL);
}

/* The state at t in this step or the one before. */
static void
drv_state(const struct drv_run *r, double t, double *x)
{
	if (r->has_prev && t < r->od.t0)
		ode_dense(&r->prev, t, x);
	else
		ode_dense(&r->od, t, x);
}

/* The pose and the outputs whose peaks are kept, for the course's scan. */
static void
drv_pose(const void *p, double t, struct course_pose *q)
{
	const struct drv_run *r = p;
	struct nl_out out;
	double x[DRV_NX], dx[DRV_NX];

	drv_state(r, t, x);
	drv_eval(r, t, x, dx, &out);
	q->x = x[NL_X];
	q->y = x[NL_Y];
	q->psi = x[NL_PSI];
	q->extra[0] = x[DRV_DF];
	q->extra[1] = out.dr;
	q->extra[2] = x[NL_BETA];
	q->extra[3] = x[NL_R];
	q->extra[4] = out.Ay;
}

/* Write sample i at time t. */
static void
drv_store(const struct drv_run *r, const struct driver_out *o, size_t i,
    double t, const double *x)
{
	const struct drive_out *d = &o->d;
	struct nl_out out;
	double dx[DRV_NX];

	drv_eval(r, t, x, dx, &out);
	if (d->t != NULL)
		d->t[i] = t;
	if (d->df != NULL)
		d->df[i] = x[DRV_DF];
	if (d->dr != NULL)
		d->dr[i] = out.dr;
	if (d->beta != NULL)
		d->beta[i] = x[NL_BETA];
	if (d->r != NULL)
		d->r[i] = x[NL_R];
	if (d->Ay != NULL)
		d->Ay[i] = out.Ay;
	if (d->psi != NULL)
		d->psi[i] = x[NL_PSI];
	if (d->x != NULL)
		d->x[i] = x[NL_X];
	if (d->y != NULL)
		d->y[i] = x[NL_Y];
	if (o->yref != NULL)
		o->yref[i] = course_yref(r->c, x[NL_X]);
	if (o->ep != NULL)
		o->ep[i] = drv_ep(r, x);
}

/* The longest a run may last at u [s]. */
static double
drv_tmax(const struct course *c, double u)
{
	return (DRV_SPAN * (c->length + 2 * COURSE_RUN) / u);
}

/* How many samples a run writes at most. */
size_t
driver_samples(const struct course *c, double u, double dt)
{
	if (!(u >= MDL_U_MIN) || !(dt > 0))
		return (0);
	return ((size_t)(drv_tmax(c, u) / dt) + 2);
}

/* The time in the last step where X reaches xe, by bisection. */
static double
drv_end_time(const struct drv_run *r, double xe)
{
	double a = r->od.t0, b = r->od.t, m, x[DRV_NX];
	int i;

	for (i = 0; i < 60; i++) {
		m = (a + b) / 2;
		ode_dense(&r->od, m, x);
		if (x[NL_X] < xe)
			a = m;
		else
			b = m;
	}
	return (b);
}

/* Drive the course: see model.h. */
int
driver_run(const struct course *c, const struct driver *d,
    const struct veh_params *v, const struct tyre *ty, const struct law *l,
    double u, double dt, const struct driver_out *o, size_t *np,
    struct driver_metrics *m, const char **why)
{
	struct drv_run r;	/* about 115 kB: the history of df */
	struct course_scan sc;
	double x0[DRV_NX], xs[DRV_NX], h, tend, tmax, xe, ts, dl;
	size_t i, cap;
	long nsteps;
	int k, done;

	if (driver_validate(d, why) == -1 ||
	    nl_init(&r.car, v, ty, l, u, 0, why) == -1 ||
	    driver_gain(d, v, u, &r.G, why) == -1)
		return (-1);
	if (!(dt > 0) || !(dt <= 1)) {
		*why = "the sample step must be > 0 and at most 1 s";
		return (-1);
	}
	cap = driver_samples(c, u, dt);
	if (o != NULL && cap > o->d.cap) {
		*why = "more samples than the arrays hold";
		return (-1);
	}
	r.c = c;
	r.d = d;
	r.u = u;
	r.nh = r.h0 = 0;
	r.hx0 = 0;
	r.has_prev = 0;
	for (k = 0; k < DRV_NX; k++)
		x0[k] = 0;
	x0[NL_X] = -COURSE_RUN;
	xe = c->length + COURSE_RUN;
	tmax = drv_tmax(c, u);
	dl = l->delay;
	ode_start(&r.od, drv_fn, &r, DRV_NX, DRV_RTOL, drv_atol, 0, x0);
	r.od.t0 = 0;
	r.od.h = 0;
	for (k = 0; k < DRV_NX; k++) {
		r.od.rc[0][k] = x0[k];
		r.od.rc[1][k] = r.od.rc[2][k] = r.od.rc[3][k] =
		    r.od.rc[4][k] = 0;
	}
	course_scan_start(&sc, c, drv_pose, &r, 5, 0);
	if (o != NULL)
		drv_store(&r, o, 0, 0, x0);
	i = 1;
	h = 1e-3;
	nsteps = 0;
	done = 0;
	while (!done) {
		/* a step no longer than the delay: df(t - delay) is known */
		tend = dl > 0 ? fmin(tmax, r.od.t + dl) : tmax;
		r.prev = r.od;
		r.has_prev = nsteps > 0;
		if (++nsteps > DRV_STEPS_MAX ||
		    ode_step(&r.od, tend, &h, DRV_HMIN) == -1) {
			*why = "the integration stalls: the car leaves every "
			    "reasonable state";
			return (-1);
		}
		drv_keep(&r);
		ts = r.od.t;
		if (r.od.x[NL_X] >= xe) {
			ts = drv_end_time(&r, xe);
			done = 1;
		} else if (r.od.t >= tmax)
			done = 1;
		course_scan_to(&sc, ts);
		for (; o != NULL; i++) {
			double t = i * dt;

			if (t > ts || i >= cap - 1)
				break;
			ode_dense(&r.od, t, xs);
			drv_store(&r, o, i, t, xs);
		}
		if (done && o != NULL) {
			ode_dense(&r.od, ts, xs);
			if ((i - 1) * dt < ts)
				drv_store(&r, o, i++, ts, xs);
		}
		for (k = 0; k < DRV_NX; k++)
			if (!isfinite(r.od.x[k])) {
				*why = "the response grows without bound";
				return (-1);
			}
	}
	if (np != NULL)
		*np = o != NULL ? i : 0;
	ode_dense(&r.od, ts, xs);
	m->pk = sc.pk;
	m->hits = course_hits(&sc.pk, &m->mask);
	m->reached = xs[NL_X] >= xe * (1 - 1e-12);
	m->passed = m->hits == 0 && m->reached;
	m->dev_max = sc.pk.dev;
	m->df_peak = sc.pk.extra[0];
	m->dr_peak = sc.pk.extra[1];
	m->beta_peak = sc.pk.extra[2];
	m->r_peak = sc.pk.extra[3];
	m->Ay_peak = sc.pk.extra[4];
	m->G = r.G;
	m->t_end = ts;
	m->nsteps = nsteps;
	return (0);
}

/* The fastest clean speed: see model.h. */
int
driver_fastest(const struct course *c, const struct driver *d,
    const struct veh_params *v, const struct tyre *ty, const struct law *l,
    double u0, double u1, driver_progress_fn progress, void *arg,
    struct driver_fastest *f, const char **why)
{
	struct driver_metrics m;
	double u;
	int i, n;

	if (!(u0 >= MDL_U_MIN) || !(u1 >= u0) || !(u1 <= DRIVER_U_MAX)) {
		*why = "the speeds must have U0 >= 1 m/s, U1 >= U0 and "
		    "U1 <= 100 m/s";
		return (-1);
	}
	f->u = NAN;
	f->u_fail = NAN;
	f->runs = 0;
	f->why_fail = NULL;
	n = (int)floor((u1 - u0) / DRV_GRID + 1e-9);
	for (i = 0; i <= n; i++) {
		u = u0 + DRV_GRID * i;
		if (progress != NULL)
			progress(arg, u, i, n + 1);
		f->runs++;
		if (driver_run(c, d, v, ty, l, u, 1, NULL, NULL, &m,
		    why) == -1) {
			f->u_fail = u;
			f->why_fail = *why;
			break;
		}
		if (!m.passed) {
			f->u_fail = u;
			f->fail = m;
			break;
		}
		f->u = u;
	}
	return (0);
}
