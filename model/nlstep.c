/*
 * nlstep.c -- the step response on either tyre: what step and the
 * screen's live plots show.  The linear tyre keeps the exact response
 * of (7) (resp.c); the saturating tyre has no closed form, so the
 * nonlinear car of nldrive.c is integrated by ode.c's error-controlled
 * pair and sampled, and its metrics (the 90% time and the first peak
 * above the steady state) are searched on the integrator's dense output
 * as it goes: a bisection for the 90% crossing, a golden section for
 * the peak.  The steady state is tyre_steady()'s, the same the readouts
 * show.
 */

#include <math.h>

#include "model/model.h"
#include "model/model_int.h"

#define BISECT		60	/* bisection steps of the 90% time */
#define GOLDEN		40	/* golden-section steps of a peak */

/* The car under the step on one piece of time. */
struct nls {
	const struct nl_car *c;
	double df;	/* front steer [rad] */
	double dfd;	/* the front steer a delay ago on this piece [rad] */
};

static void
nls_fn(double t, const double *x, double *dx, const void *p)
{
	const struct nls *s = p;

	(void)t;
	nl_deriv(s->c, x, s->df, s->dfd, dx, NULL);
}

/* The outputs at state x, indexed by enum resp_var. */
static void
nls_y(const struct nls *s, const double *x, double y[3])
{
	struct nl_out out;
	double dx[NL_NX];

	nl_deriv(s->c, x, s->df, s->dfd, dx, &out);
	y[RESP_BETA] = x[NL_BETA];
	y[RESP_R] = x[NL_R];
	y[RESP_AY] = out.Ay;
}

/* What the metrics search keeps of the outputs as the steps go. */
struct watch {
	struct nls s;			/* the car and its steer */
	const struct ode_dp *cur;	/* the step just taken */
	const struct ode_dp *prev;	/* the one before, in this piece, or NULL */
	int want[3];		/* a nonzero steady state to measure against */
	double ss[3];		/* the steady state */
	int t90_done[3], pk_done[3];
	double t90[3], tpk[3], pk[3];
	double tp[2];		/* the last two points' times, older first */
	double zp[3][2];	/* their outputs over the steady state */
	int np;			/* points seen in this piece */
};

/* Output i over its steady state at time t, from the dense output. */
static double
watch_z(const struct watch *w, double t, int i)
{
	double x[NL_NX], y[3];

	if (w->prev != NULL && t < w->cur->t0)
		ode_dense(w->prev, t, x);
	else
		ode_dense(w->cur, t, x);
	nls_y(&w->s, x, y);
	return (y[i] / w->ss[i]);
}

/* The time in [lo, hi] where output i, below 0.9 at lo, reaches it. */
static double
watch_t90(const struct watch *w, double lo, double hi, int i)
{
	double mid;
	int k;

	for (k = 0; k < BISECT && hi - lo > 0; k++) {
		mid = (lo + hi) / 2;
		if (watch_z(w, mid, i) >= 0.9)
			hi = mid;
		else
			lo = mid;
	}
	return (hi);
}

/* Output i of a watch at a time, for the peak finder. */
struct watch_at {
	const struct watch *w;
	int i;
};

static double
watch_zfn(double t, const void *arg)
{
	const struct watch_at *at = arg;

	return (watch_z(at->w, t, at->i));
}

/* The maximum of output i over [lo, hi] by golden section: its time. */
static double
watch_peak(const struct watch *w, double lo, double hi, int i, double *zmax)
{
	struct watch_at at = { w, i };

	return (mdl_golden(watch_zfn, &at, lo, hi, GOLDEN, zmax));
}

/*
 * Take the outputs y at time t, the next point of the piece: the first
 * at or above 90% of the steady state ends the search for the 90% time
 * (bisected from the point before), the first that falls after a point
 * above the steady state that rose brackets the first peak.
 */
static void
watch_point(struct watch *w, double t, const double y[3])
{
	double z, zmax;
	int i;

	for (i = 0; i < 3; i++) {
		if (!w->want[i])
			continue;
		z = y[i] / w->ss[i];
		if (!w->t90_done[i] && z >= 0.9) {
			w->t90_done[i] = 1;
			w->t90[i] = w->np == 0 ? t : watch_t90(w, w->tp[1], t,
			    i);
		}
		if (!w->pk_done[i] && w->np >= 2 && w->zp[i][1] > 1 &&
		    w->zp[i][1] >= w->zp[i][0] && z < w->zp[i][1]) {
			w->pk_done[i] = 1;
			w->tpk[i] = watch_peak(w, w->tp[0], t, i, &zmax);
			w->pk[i] = fmax(zmax, w->zp[i][1]) * w->ss[i];
		}
		w->zp[i][0] = w->zp[i][1];
		w->zp[i][1] = z;
	}
	w->tp[0] = w->tp[1];
	w->tp[1] = t;
	w->np++;
}

/* Write sample j of state x. */
static void
nls_store(const struct nls *s, const double *x, size_t j, double *beta,
    double *r, double *Ay)
{
	double y[3];

	nls_y(s, x, y);
	if (beta != NULL)
		beta[j] = y[RESP_BETA];
	if (r != NULL)
		r[j] = y[RESP_R];
	if (Ay != NULL)
		Ay[j] = y[RESP_AY];
}

/*
 * Integrate the step over [0, (n - 1) dt], sampling and watching; the
 * pieces are split at the law's delay.
 */
static int
nls_integrate(const struct nl_car *c, double df, double dt, size_t n,
    double *beta, double *r, double *Ay, struct watch *w, const char **why)
{
	struct ode_dp od, prev;
	struct nls *s = &w->s;
	double kt[3], x[NL_NX], xs[NL_NX], y[3], T, h, tq, ts;
	long nsteps;
	size_t j;
	int nk, p, q, k, last;

	T = (double)(n - 1) * dt;
	kt[0] = 0;
	nk = 1;
	if (c->l->delay > 0 && c->l->delay < T)
		kt[nk++] = c->l->delay;
	kt[nk++] = T;
	for (k = 0; k < NL_NX; k++)
		x[k] = 0;
	s->c = c;
	s->df = df;
	h = 1e-3;
	nsteps = 0;
	j = 0;
	for (p = 1; p < nk; p++) {
		last = p == nk - 1;
		s->dfd = c->l->delay > 0 && kt[p - 1] < c->l->delay ? 0 : df;
		ode_start(&od, nls_fn, s, NL_NX, NL_RTOL, nl_atol, kt[p - 1],
		    x);
		/* the samples at the knot: the values just after it */
		for (; j < n && (double)j * dt <= kt[p - 1]; j++)
			nls_store(s, x, j, beta, r, Ay);
		w->cur = &od;
		w->prev = NULL;
		w->np = 0;
		nls_y(s, x, y);
		watch_point(w, kt[p - 1], y);
		while (od.t < kt[p]) {
			if (++nsteps > NL_STEPS_MAX ||
			    ode_step(&od, kt[p], &h, NL_HMIN) == -1) {
				*why = "the integration stalls: the car "
				    "leaves every reasonable state";
				return (-1);
			}
			for (q = 1; q <= 4; q++) {
				tq = q == 4 ? od.t : od.t0 + od.h * q / 4;
				ode_dense(&od, tq, xs);
				nls_y(s, q == 4 ? od.x : xs, y);
				watch_point(w, tq, y);
			}
			for (; j < n; j++) {
				ts = (double)j * dt;
				if (ts > od.t || (!last && ts >= kt[p]))
					break;
				if (ts == od.t)
					nls_store(s, od.x, j, beta, r, Ay);
				else {
					ode_dense(&od, ts, xs);
					nls_store(s, xs, j, beta, r, Ay);
				}
			}
			prev = od;
			w->prev = &prev;
		}
		for (k = 0; k < NL_NX; k++)
			x[k] = od.x[k];
	}
	for (; j < n; j++)
		nls_store(s, x, j, beta, r, Ay);
	for (k = 0; k < NL_NX; k++) {
		if (!isfinite(x[k])) {
			*why = "the response grows without bound";
			return (-1);
		}
	}
	return (0);
}

/* The linear tyre: the exact response of (7). */
static int
nls_linear(const struct veh_params *v, const struct law *l, double u,
    double df, double dt, size_t n, double *beta, double *r, double *Ay,
    struct nl_step *st, const char **why)
{
	struct resp R;
	int i;

	if (resp_init(&R, v, l, u, df, why) == -1)
		return (-1);
	resp_grid(&R, dt, n, beta, r, Ay);
	for (i = 0; i < 3; i++) {
		if (resp_metrics(&R, (enum resp_var)i, &st->m[i], why) == -1)
			return (-1);
	}
	st->bounded = R.stable;
	return (0);
}

/* The step response on a tyre: see model.h. */
int
nl_step_run(const struct veh_params *v, const struct tyre *ty,
    const struct law *l, double u, double df, double dt, size_t n,
    double *beta, double *r, double *Ay, struct nl_step *st,
    const char **why)
{
	struct nl_car c;
	struct veh_steady ss;
	struct watch w;
	struct resp_metrics *m;
	const char *none, *swhy = NULL;
	int i, have_ss;

	if (tyre_validate(ty, why) == -1)
		return (-1);
	if (n < 2 || !(dt > 0) || !isfinite(dt) || !((double)(n - 1) * dt <=
	    DRIVE_SPAN_MAX)) {
		*why = "a step response needs two samples or more, a step > 0 "
		    "and a time span of at most 600 s";
		return (-1);
	}
	if (ty->kind != TYRE_FIALA)
		return (nls_linear(v, l, u, df, dt, n, beta, r, Ay, st, why));
	if (nl_init(&c, v, ty, l, u, df, why) == -1)
		return (-1);
	have_ss = tyre_steady(v, ty, l, u, df, &ss, NULL, &swhy) == 0;
	for (i = 0; i < 3; i++) {
		w.ss[i] = !have_ss ? 0 : i == RESP_BETA ? ss.beta :
		    i == RESP_R ? ss.r : ss.Ay;
		w.want[i] = have_ss && w.ss[i] != 0 && isfinite(w.ss[i]);
		w.t90_done[i] = w.pk_done[i] = 0;
		w.t90[i] = w.tpk[i] = w.pk[i] = 0;
	}
	if (nls_integrate(&c, df, dt, n, beta, r, Ay, &w, why) == -1)
		return (-1);
	st->bounded = 1;
	for (i = 0; i < 3; i++) {
		m = &st->m[i];
		m->ss.value = w.ss[i];
		m->ss.none = have_ss ? NULL : swhy;
		none = !have_ss ? swhy : !w.want[i] ?
		    "the steady-state value is zero" : NULL;
		m->t90.value = w.t90[i];
		m->t90.none = none != NULL ? none : w.t90_done[i] ? NULL :
		    "does not reach 90% of its steady state within the time "
		    "span";
		if (none == NULL && !w.pk_done[i])
			none = "no overshoot: the response does not pass its "
			    "steady state within the time span";
		m->tpeak.value = w.tpk[i];
		m->peak.value = w.pk[i];
		m->overshoot.value = none != NULL ? 0 :
		    (w.pk[i] - w.ss[i]) / w.ss[i];
		m->tpeak.none = m->peak.none = m->overshoot.none = none;
	}
	return (0);
}
