/*
 * nldrive.c -- the car on saturating tyres in time: its derivative for
 * a given front steer, and its integration under any steer signal, open
 * loop (a manoeuvre's shape) or closed (a driver steering on the state).
 *
 * The equations are the paper's (7) before the tyre is made linear:
 * M u (beta' + r) = Fyf + Fyr, I r' = a Fyf - b Fyr, each axle's force
 * from its slip angle with compliance (tyre_axle()).  They have no
 * closed form, so they are integrated by the error-controlled pair of
 * ode.c, piece by piece between the times where the steer changes form,
 * and sampled and searched for peaks on its dense output.
 */

#include <math.h>

#include "model/model.h"
#include "model/model_int.h"

#define GOLDEN		40	/* golden-section steps of a peak */

/* Absolute tolerances: angles and rates [rad, rad/s], positions [m]. */
const double nl_atol[NL_NX] = { 1e-12, 1e-12, 1e-12, 1e-9, 1e-9, 1e-12 };

/* Prepare the car. */
int
nl_init(struct nl_car *c, const struct veh_params *v, const struct tyre *ty,
    const struct law *l, double u, double df, const char **why)
{
	double kL;

	if (law_check_args(v, l, u, df, why) == -1 ||
	    tyre_validate(ty, why) == -1)
		return (-1);
	c->v = v;
	c->ty = ty;
	c->l = l;
	c->u = u;
	c->k = 0;
	c->amp = l->kind == LAW_HONDA || l->kind == LAW_STEER_TABLE;
	if (!c->amp && law_ratio(l, v, u, df, &c->k, &kL, why) == -1)
		return (-1);
	return (0);
}

/* The law's rear angle (feed-forward part) for front angle dfd. */
static double
rear_ff(const struct nl_car *c, double dfd)
{
	double k, kL;
	const char *why;

	if (!c->amp)
		return (c->k * dfd);
	if (dfd == 0 || law_ratio(c->l, c->v, c->u, dfd, &k, &kL, &why) == -1)
		return (0);
	return (k * dfd);
}

/* The derivative of the state. */
void
nl_deriv(const struct nl_car *c, const double x[NL_NX], double df,
    double dfd, double dx[NL_NX], struct nl_out *out)
{
	const struct veh_params *v = c->v;
	double u = c->u, g, dr, af, ar, fyf, fyr, th;
	int sf, sr;

	g = rear_ff(c, dfd);
	dr = (c->l->lag > 0 ? x[NL_Q] : g) + c->l->kr * x[NL_R];
	/* (3) with (4): the slip angles less the compliance steer */
	tyre_axle(v, c->ty, 0, x[NL_BETA] + v->a * x[NL_R] / u - df, &af,
	    &fyf, &sf);
	tyre_axle(v, c->ty, 1, x[NL_BETA] - v->b * x[NL_R] / u - dr, &ar,
	    &fyr, &sr);
	dx[NL_BETA] = (fyf + fyr) / (v->M * u) - x[NL_R];
	dx[NL_R] = (v->a * fyf - v->b * fyr) / v->I;
	dx[NL_PSI] = x[NL_R];
	th = x[NL_PSI] + x[NL_BETA];
	dx[NL_X] = u * cos(th);
	dx[NL_Y] = u * sin(th);
	dx[NL_Q] = c->l->lag > 0 ? (g - x[NL_Q]) / c->l->lag : 0;
	if (out == NULL)
		return;
	out->df = df;
	out->dr = dr;
	out->af = af;
	out->ar = ar;
	out->Fyf = fyf;
	out->Fyr = fyr;
	out->Ay = (fyf + fyr) / v->M;
	out->sat_f = sf;
	out->sat_r = sr;
}

/* A run: the car, its signal, and the piece [a, b] being stepped. */
struct nlr {
	const struct nl_car *c;
	nl_steer sig;
	const void *arg;
	double a, bl;	/* the piece; bl: just before its end */
};

/*
 * The derivative at t, with the steer taken on the piece: at its end
 * the value just before (a jump at b belongs to the next piece).
 */
static void
nlr_eval(const struct nlr *r, double t, const double *x, double *dx,
    struct nl_out *out)
{
	double tc, df, dfd, d;

	tc = t < r->bl ? t : r->bl;
	if (tc < r->a)
		tc = r->a;
	df = r->sig(r->arg, tc, x);
	d = r->c->l->delay;
	if (d > 0)
		dfd = tc - d < 0 ? 0 : r->sig(r->arg, tc - d, NULL);
	else
		dfd = df;
	nl_deriv(r->c, x, df, dfd, dx, out);
}

static void
nlr_fn(double t, const double *x, double *dx, const void *p)
{
	nlr_eval(p, t, x, dx, NULL);
}

/* The three outputs whose peaks are kept. */
static void
nlr_outputs(const struct nlr *r, double t, const double *x, double y[3],
    struct nl_out *out)
{
	double dx[NL_NX];

	nlr_eval(r, t, x, dx, out);
	y[0] = x[NL_BETA];
	y[1] = x[NL_R];
	y[2] = out->Ay;
}

/* Output i at time t in the last step, from the dense output. */
static double
dense_y(const struct nlr *r, const struct ode_dp *o, double t, int i)
{
	struct nl_out out;
	double x[NL_NX], y[3];

	ode_dense(o, t, x);
	nlr_outputs(r, t, x, y, &out);
	return (fabs(y[i]));
}

/* |y_i| at a time, of step oa before ts and of step ob from ts on. */
struct dense_at {
	const struct nlr *r;
	const struct ode_dp *oa, *ob;
	double ts;
	int i;
};

static double
dense_fn(double t, const void *arg)
{
	const struct dense_at *at = arg;

	return (dense_y(at->r, t < at->ts ? at->oa : at->ob, t, at->i));
}

/*
 * The largest |y_i| on [lo, hi] by golden section on the dense output:
 * of step oa before ts, of step ob from ts on (a bracket may span the
 * boundary of two steps).
 */
static double
golden(const struct nlr *r, const struct ode_dp *oa, const struct ode_dp *ob,
    double ts, double lo, double hi, int i)
{
	struct dense_at at = { r, oa, ob, ts, i };
	double v;

	mdl_golden(dense_fn, &at, lo, hi, GOLDEN, &v);
	return (v);
}

/*
 * The peak search across the steps of one piece: a step whose end was
 * the largest of its quarter points, near the best so far, is kept
 * until the next shows whether the peak lies across their boundary.
 */
struct pkst {
	struct ode_dp prev;	/* that step */
	int pend[3];		/* output i waits on the next step */
	int first;		/* no step taken yet on this piece */
};

/*
 * Search the step just taken for peaks of |beta|, |r|, |Ay|: the
 * outputs at its quarter points (y0: at its start, y4: at its end).  An
 * inner point above both its neighbours and near the best so far is
 * refined by golden section on the dense output between them.  Where
 * the largest is the step's end, the peak may lie just past it: the
 * next step decides, and if its first quarter point is lower the peak
 * is refined across the two (at a piece's end, on the last quarter);
 * the start of a piece's first step is refined on its first quarter.
 */
static void
step_peaks(const struct nlr *r, const struct ode_dp *o, const double y0[3],
    const double y4[3], double best[3], struct pkst *ps)
{
	struct nl_out out;
	double yq[5][3], x[NL_NX], t, h, prev;
	int i, j, jm, near, keep;

	h = o->h;
	for (i = 0; i < 3; i++) {
		yq[0][i] = fabs(y0[i]);
		yq[4][i] = fabs(y4[i]);
	}
	for (j = 1; j < 4; j++) {
		t = o->t0 + h * j / 4;
		ode_dense(o, t, x);
		nlr_outputs(r, t, x, yq[j], &out);
		for (i = 0; i < 3; i++)
			yq[j][i] = fabs(yq[j][i]);
	}
	keep = 0;
	for (i = 0; i < 3; i++) {
		if (ps->pend[i]) {
			ps->pend[i] = 0;
			if (yq[1][i] <= yq[0][i])
				best[i] = fmax(best[i], golden(r, &ps->prev, o,
				    o->t0, ps->prev.t0 + ps->prev.h * 3 / 4,
				    o->t0 + h / 4, i));
		}
		for (jm = 0, j = 1; j < 5; j++)
			if (yq[j][i] > yq[jm][i])
				jm = j;
		prev = best[i];
		best[i] = fmax(best[i], yq[jm][i]);
		/* a peak between the quarter points is within h^2 of them */
		near = yq[jm][i] >= prev * (1 - 1e-3);
		if (!near)
			continue;
		if (jm == 4) {
			ps->pend[i] = keep = 1;
			continue;
		}
		if (jm == 0 && ps->first)
			best[i] = fmax(best[i], golden(r, o, o, o->t0, o->t0,
			    o->t0 + h / 4, i));
		else if (jm > 0)
			best[i] = fmax(best[i], golden(r, o, o, o->t0,
			    o->t0 + h * (jm - 1) / 4, o->t0 + h * (jm + 1) / 4, i));
	}
	if (keep)
		ps->prev = *o;
	ps->first = 0;
}

/* At the end of a piece: a peak waiting on a next step is in the last. */
static void
piece_peaks(const struct nlr *r, double best[3], struct pkst *ps)
{
	const struct ode_dp *o = &ps->prev;
	int i;

	for (i = 0; i < 3; i++) {
		if (!ps->pend[i])
			continue;
		ps->pend[i] = 0;
		best[i] = fmax(best[i], golden(r, o, o, o->t0,
		    o->t0 + o->h * 3 / 4, o->t0 + o->h, i));
	}
}

/* Write sample i at time t of state x. */
static void
nl_store(const struct nlr *r, const struct drive_out *o, size_t i, double t,
    const double *x, double best[3])
{
	struct nl_out out;
	double y[3];
	int j;

	nlr_outputs(r, t, x, y, &out);
	for (j = 0; j < 3; j++)
		best[j] = fmax(best[j], fabs(y[j]));
	if (o->t != NULL)
		o->t[i] = t;
	if (o->df != NULL)
		o->df[i] = out.df;
	if (o->dr != NULL)
		o->dr[i] = out.dr;
	if (o->beta != NULL)
		o->beta[i] = x[NL_BETA];
	if (o->r != NULL)
		o->r[i] = x[NL_R];
	if (o->Ay != NULL)
		o->Ay[i] = out.Ay;
	if (o->psi != NULL)
		o->psi[i] = x[NL_PSI];
	if (o->x != NULL)
		o->x[i] = x[NL_X];
	if (o->y != NULL)
		o->y[i] = x[NL_Y];
}

/* Integrate the car under a steer signal: see model.h. */
int
nl_run(const struct nl_car *c, nl_steer sig, const void *arg,
    const double *kt, int nk, double dt, const struct drive_out *o,
    size_t *np, struct drive_metrics *met, const char **why)
{
	struct nlr r;
	struct ode_dp od;
	struct pkst ps;
	struct nl_out out;
	double x[NL_NX], xs[NL_NX], best[3], y0[3], y1[3], h, hs, a, b, ts;
	size_t i, j, ns, n;
	long nsteps;
	int p, k;

	if (nk < 2 || kt[0] != 0 || !(dt > 0)) {
		*why = "a run needs knots from 0 to its end and a step > 0";
		return (-1);
	}
	for (n = 1, p = 1; p < nk; p++) {
		if (!(kt[p] > kt[p - 1]) || !isfinite(kt[p])) {
			*why = "the knots must increase";
			return (-1);
		}
		n += drive_steps(kt[p] - kt[p - 1], dt);
	}
	if (n > o->cap) {
		*why = "more samples than the arrays hold";
		return (-1);
	}
	r.c = c;
	r.sig = sig;
	r.arg = arg;
	for (k = 0; k < NL_NX; k++)
		x[k] = 0;
	best[0] = best[1] = best[2] = 0;
	h = 1e-3;
	nsteps = 0;
	for (i = 0, p = 1; p < nk; p++) {
		a = kt[p - 1];
		b = kt[p];
		r.a = a;
		r.bl = b - 1e-12 * (b - a);
		ns = drive_steps(b - a, dt);
		hs = (b - a) / ns;
		/* the values just after the knot, over the last sample */
		nl_store(&r, o, i, a, x, best);
		nlr_outputs(&r, a, x, y0, &out);
		ode_start(&od, nlr_fn, &r, NL_NX, NL_RTOL, nl_atol, a, x);
		ps.pend[0] = ps.pend[1] = ps.pend[2] = 0;
		ps.first = 1;
		j = 1;
		while (od.t < b) {
			if (++nsteps > NL_STEPS_MAX ||
			    ode_step(&od, b, &h, NL_HMIN) == -1) {
				*why = "the integration stalls: the car "
				    "leaves every reasonable state";
				return (-1);
			}
			nlr_outputs(&r, od.t, od.x, y1, &out);
			step_peaks(&r, &od, y0, y1, best, &ps);
			for (k = 0; k < 3; k++)
				y0[k] = y1[k];
			for (; j <= ns; j++) {
				ts = j == ns ? b : a + j * hs;
				if (ts > od.t)
					break;
				if (ts == od.t)
					nl_store(&r, o, i + j, ts, od.x, best);
				else {
					ode_dense(&od, ts, xs);
					nl_store(&r, o, i + j, ts, xs, best);
				}
			}
		}
		piece_peaks(&r, best, &ps);
		i += ns;
		for (k = 0; k < NL_NX; k++)
			x[k] = od.x[k];
	}
	*np = n;
	met->x_end = x[NL_X];
	met->y_end = x[NL_Y];
	met->psi_end = x[NL_PSI];
	met->beta_peak = best[0];
	met->r_peak = best[1];
	met->Ay_peak = best[2];
	if (!isfinite(met->x_end) || !isfinite(met->y_end) ||
	    !isfinite(met->psi_end) || !isfinite(met->Ay_peak)) {
		*why = "the response grows without bound";
		return (-1);
	}
	return (0);
}

/* A manoeuvre's shape as a steer signal. */
struct shape_sig {
	const struct drive_man *m;
	double df;
};

static double
shape_steer(const void *p, double t, const double *x)
{
	const struct shape_sig *s = p;

	(void)x;
	return (drive_df_at(s->m, s->df, t));
}

/* drive_run() with a tyre. */
int
drive_run_tyre(const struct veh_params *v, const struct tyre *ty,
    const struct law *l, double u, double df, const struct drive_man *m,
    double span, double dt, const struct drive_out *o, size_t *np,
    struct drive_metrics *met, const char **why)
{
	struct nl_car c;
	struct shape_sig s;
	double kt[DRIVE_KNOTS];
	int nk;

	if (tyre_validate(ty, why) == -1)
		return (-1);
	if (ty->kind != TYRE_FIALA)
		return (drive_run(v, l, u, df, m, span, dt, o, np, met, why));
	if (law_check_args(v, l, u, df, why) == -1 ||
	    drive_validate(m, why) == -1)
		return (-1);
	if (drive_samples(m, l, df, span, dt) == 0) {
		*why = "the time span must be > 0 and at most 600 s, "
		    "in at most 10^7 steps";
		return (-1);
	}
	if (nl_init(&c, v, ty, l, u, df, why) == -1)
		return (-1);
	s.m = m;
	s.df = df;
	nk = drive_knots(m, l, df, span, kt);
	return (nl_run(&c, shape_steer, &s, kt, nk, dt, o, np, met, why));
}
