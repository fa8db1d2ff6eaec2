/*
 * resp.c -- the exact step response of (7): the closed-form matrix
 * exponential of the 2x2 state matrix and its integrals, responses at
 * any time and on a uniform grid, and the ISO 7401 style metrics found
 * by root search on the closed form.
 *
 * Notation: s = tr A / 2, p = s^2 - det A, P = A - s I, so P^2 = p I and
 * every function of A is c I + d P.  The eigenvalues are s +- sqrt(p).
 */

#include <math.h>

#include "model/model.h"
#include "model/model_int.h"

/*
 * E(t) = e^{At} = ec I + es P: e^{st} (cosh(qt) I + sinh(qt)/q P) with
 * q = sqrt(p), as exponentials when qt is not small (no overflow of
 * cosh), as cos and sin when p < 0, and by its series near p t^2 = 0.
 */
static void
mx_exp(double s, double p, double t, double *ec, double *es)
{
	double	q, z, e1, e2, c, sn, tc, ts, est;
	int	n;

	if (p > 0 && (q = sqrt(p)) * t >= 0.25) {
		e1 = exp((s + q) * t);
		e2 = exp((s - q) * t);
		*ec = (e1 + e2) / 2;
		*es = (e1 - e2) / (2 * q);
		return;
	}
	est = exp(s * t);
	z = p * t * t;
	if (fabs(z) < 0.0625) {
		/* cosh(sqrt z) = sum z^n/(2n)!, sinh(sqrt z)/sqrt z = sum z^n/(2n+1)! */
		c = sn = tc = ts = 1;
		for (n = 1; n <= 8; n++) {
			tc *= z / ((2 * n - 1) * (2 * n));
			ts *= z / ((2 * n) * (2 * n + 1));
			c += tc;
			sn += ts;
		}
		*ec = est * c;
		*es = est * t * sn;
		return;
	}
	q = sqrt(-p);
	*ec = est * cos(q * t);
	*es = est * sin(q * t) / q;
}

/* (e^{lt} - e^{mu t}) / (l - mu), t e^{mu t} when l = mu; mu <= 0. */
static double
gfun(double l, double mu, double t)
{
	double	x;

	x = (l - mu) * t;
	if (x >= 1)
		return ((exp(l * t) - exp(mu * t)) / (l - mu));
	if (x == 0)
		return (t * exp(mu * t));
	return (exp(mu * t) * expm1(x) / (l - mu));
}

/*
 * G(t) = int_0^t e^{A r} e^{mu (t - r)} dr = gm I + gd P, the response to
 * an input e^{mu t} (mu = 0: to a step), without dividing by a small
 * det(A - mu I): by series when (A - mu I) t is small, by the real
 * eigenvalues when they are well apart, else (det(A - mu I) t^2 >= 0.19
 * there) as (A - mu I)^-1 (E(t) - e^{mu t} I).
 */
static void
mx_int(const struct resp *rp, double t, double mu, double ec, double es,
    double *gm, double *gd)
{
	double	s, p, det, sn, dn, h, q, l1, l2, g1, g2, c, al, be, na, sa, sb;
	double	em;
	int	n;

	s = rp->s;
	p = rp->p;
	det = rp->det;
	sn = s - mu;
	dn = det + mu * (mu - 2 * s);
	h = fmax(fabs(sn), fmax(sqrt(fabs(p)), sqrt(fabs(dn)))) * t;
	if (h < 0.5) {
		/* sum t^{n+1}/(n+1)! N^n, N = A - mu I, N^n = al I + be N */
		al = 1;
		be = 0;
		sa = sb = 0;
		c = t;
		for (n = 0; n < 22; n++) {
			sa += c * al;
			sb += c * be;
			na = -dn * be;
			be = al + 2 * sn * be;
			al = na;
			c *= t / (n + 2);
		}
		em = exp(mu * t);
		*gm = em * (sa + sn * sb);
		*gd = em * sb;
		return;
	}
	if (p > 0 && (q = sqrt(p)) * t >= 0.25) {
		if (s < 0) {
			l2 = s - q;
			l1 = det / l2;
		} else {
			l1 = s + q;
			l2 = det / l1;
		}
		g1 = gfun(l1, mu, t);
		g2 = gfun(l2, mu, t);
		*gm = (g1 + g2) / 2;
		*gd = (g1 - g2) / (l1 - l2);
		return;
	}
	em = exp(mu * t);
	*gm = (sn * (ec - em) - p * es) / dn;
	*gd = (sn * es - (ec - em)) / dn;
}

/* y = c v + d P v for a vector v with Pv = P v. */
static void
comb(double c, double d, const double v[2], const double pv[2], double y[2])
{
	y[0] = c * v[0] + d * pv[0];
	y[1] = c * v[1] + d * pv[1];
}

/* y = A v */
static void
amul(const struct resp *rp, const double v[2], double y[2])
{
	double	y0;

	y0 = rp->A[0][0] * v[0] + rp->A[0][1] * v[1];
	y[1] = rp->A[1][0] * v[0] + rp->A[1][1] * v[1];
	y[0] = y0;
}

/*
 * The state, its rate and its second derivative at t.  At t = delay the
 * rear step counts as applied unless left is set (the value just before).
 */
static void
ev(const struct resp *rp, double t, int left, double x[2], double xd[2],
    double xdd[2])
{
	double	ec, es, gm, gd, tr, v[2], e[2], g[2];

	if (t < 0)
		t = 0;
	mx_exp(rp->s, rp->p, t, &ec, &es);
	mx_int(rp, t, 0, ec, es, &gm, &gd);
	comb(gm, gd, rp->b0, rp->pb0, x);
	comb(ec, es, rp->b0, rp->pb0, xd);
	tr = t - rp->delay;
	if (rp->rear != 0 && (tr > 0 || (tr == 0 && !left))) {
		if (rp->delay != 0) {
			mx_exp(rp->s, rp->p, tr, &ec, &es);
			mx_int(rp, tr, 0, ec, es, &gm, &gd);
		}
		comb(gm, gd, rp->b1, rp->pb1, v);
		comb(ec, es, rp->b1, rp->pb1, e);
		if (rp->rear == 1) {
			/* a delayed step: the undelayed response shifted */
			x[0] += v[0];
			x[1] += v[1];
			xd[0] += e[0];
			xd[1] += e[1];
			amul(rp, xd, xdd);
			return;
		}
		/*
		 * A lagged step b1 (1 - e^{mu t}): the step response minus the
		 * response G b1 to e^{mu t}; its rate is -mu G b1 and the rate
		 * of that -mu (E + mu G) b1.
		 */
		mx_int(rp, tr, rp->mu, ec, es, &gm, &gd);
		comb(gm, gd, rp->b1, rp->pb1, g);
		x[0] += v[0] - g[0];
		x[1] += v[1] - g[1];
		amul(rp, xd, xdd);
		xd[0] -= rp->mu * g[0];
		xd[1] -= rp->mu * g[1];
		xdd[0] -= rp->mu * (e[0] + rp->mu * g[0]);
		xdd[1] -= rp->mu * (e[1] + rp->mu * g[1]);
		return;
	}
	amul(rp, xd, xdd);
}

/* Prepare the step response of (7) to delta_f = df, delta_r = k df. */
int
resp_init(struct resp *rp, const struct veh_params *v, const struct law *l,
    double u, double df, const char **why)
{
	struct sys	sy;
	double		k, kL;
	int		i;

	if (law_check_args(v, l, u, df, why) == -1)
		return (-1);
	if (law_ratio(l, v, u, df, &k, &kL, why) == -1)
		return (-1);
	sys_build(v, l, u, &sy);
	rp->u = u;
	rp->df = df;
	rp->k = k;
	rp->kL = kL;
	rp->dr = k * df;
	for (i = 0; i < 2; i++) {
		rp->A[i][0] = sy.A[i][0];
		rp->A[i][1] = sy.A[i][1];
		rp->bf[i] = sy.bf[i];
		rp->br[i] = sy.br[i];
	}
	rp->delay = l->delay;
	rp->lag = l->lag;
	rp->s = sy.s;
	rp->p = sy.p;
	rp->det = sy.det;
	rp->mu = l->lag > 0 ? -1 / l->lag : 0;
	sys_eig(&sy, rp->lre, rp->lim);
	rp->stable = sys_stable(&sy);
	rp->has_ss = rp->stable;
	rp->xss[0] = rp->xss[1] = 0;
	if (rp->has_ss)
		sys_steady(&sy, df, rp->dr, rp->xss);
	if (l->delay == 0 && l->lag == 0) {
		rp->rear = 0;
		for (i = 0; i < 2; i++) {
			rp->b0[i] = sy.bf[i] * df + sy.br[i] * rp->dr;
			rp->b1[i] = 0;
		}
	} else {
		rp->rear = l->lag > 0 ? 2 : 1;
		for (i = 0; i < 2; i++) {
			rp->b0[i] = sy.bf[i] * df;
			rp->b1[i] = sy.br[i] * rp->dr;
		}
	}
	/* P v = (A - s I) v */
	rp->pb0[0] = (rp->A[0][0] - rp->s) * rp->b0[0] + rp->A[0][1] * rp->b0[1];
	rp->pb0[1] = rp->A[1][0] * rp->b0[0] + (rp->A[1][1] - rp->s) * rp->b0[1];
	rp->pb1[0] = (rp->A[0][0] - rp->s) * rp->b1[0] + rp->A[0][1] * rp->b1[1];
	rp->pb1[1] = rp->A[1][0] * rp->b1[0] + (rp->A[1][1] - rp->s) * rp->b1[1];
	return (0);
}

/* The exact response at time t. */
void
resp_at(const struct resp *rp, double t, double *beta, double *r, double *Ay)
{
	double	x[2], xd[2], xdd[2];

	ev(rp, t, 0, x, xd, xdd);
	if (beta != NULL)
		*beta = x[0];
	if (r != NULL)
		*r = x[1];
	if (Ay != NULL)
		*Ay = rp->u * (xd[0] + x[1]);
}

/* Derivatives at time t; at t = 0+ dr/dt is (37). */
void
resp_rate_at(const struct resp *rp, double t, double *dbeta, double *dr)
{
	double	x[2], xd[2], xdd[2];

	ev(rp, t, 0, x, xd, xdd);
	if (dbeta != NULL)
		*dbeta = xd[0];
	if (dr != NULL)
		*dr = xd[1];
}

/* The exact response on t = i dt, stepped with the transition matrix. */
void
resp_grid(const struct resp *rp, double dt, size_t n, double *beta,
    double *r, double *Ay)
{
	double	ec, es, gm, gd, F00, F01, F10, F11, g0, g1, h0, h1, l0, l1;
	double	x0, x1, y0, em, e, u, a00, a01, bb, x[2], xd[2], xdd[2];
	double	c[2], cp[2];
	size_t	i, isw;

	if (n == 0)
		return;
	mx_exp(rp->s, rp->p, dt, &ec, &es);
	mx_int(rp, dt, 0, ec, es, &gm, &gd);
	/* e^{A dt} = ec I + es P */
	F00 = ec + es * (rp->A[0][0] - rp->s);
	F01 = es * rp->A[0][1];
	F10 = es * rp->A[1][0];
	F11 = ec + es * (rp->A[1][1] - rp->s);
	comb(gm, gd, rp->b0, rp->pb0, c);
	g0 = c[0];
	g1 = c[1];
	comb(gm, gd, rp->b1, rp->pb1, cp);
	h0 = cp[0];
	h1 = cp[1];
	l0 = l1 = 0;
	em = 1;
	if (rp->rear == 2) {
		mx_int(rp, dt, rp->mu, ec, es, &gm, &gd);
		comb(gm, gd, rp->b1, rp->pb1, c);
		l0 = c[0];
		l1 = c[1];
		em = exp(rp->mu * dt);
	}
	u = rp->u;
	a00 = rp->A[0][0];
	a01 = rp->A[0][1];
	/* The first sample at or after the delay, where the rear comes in. */
	isw = 0;
	if (rp->rear != 0) {
		isw = (size_t)ceil(rp->delay / dt);
		while (isw > 0 && (double)(isw - 1) * dt >= rp->delay)
			isw--;
		while ((double)isw * dt < rp->delay)
			isw++;
	}
	x0 = x1 = 0;
	i = 0;
	bb = rp->b0[0];
	for (; i < n && i < isw; i++) {
		if (beta != NULL)
			beta[i] = x0;
		if (r != NULL)
			r[i] = x1;
		if (Ay != NULL)
			Ay[i] = u * (a00 * x0 + a01 * x1 + bb + x1);
		y0 = F00 * x0 + F01 * x1 + g0;
		x1 = F10 * x0 + F11 * x1 + g1;
		x0 = y0;
	}
	if (i >= n)
		return;
	if (rp->rear != 0) {
		/* Re-seed from the closed form just after the delay. */
		ev(rp, (double)i * dt, 0, x, xd, xdd);
		x0 = x[0];
		x1 = x[1];
		e = rp->rear == 2 ? exp(rp->mu * ((double)i * dt - rp->delay)) : 0;
		g0 += h0;
		g1 += h1;
	} else
		e = 0;
	for (; i < n; i++) {
		if (beta != NULL)
			beta[i] = x0;
		if (r != NULL)
			r[i] = x1;
		if (Ay != NULL)
			Ay[i] = u * (a00 * x0 + a01 * x1 + bb +
			    rp->b1[0] * (1 - e) + x1);
		y0 = F00 * x0 + F01 * x1 + g0 - l0 * e;
		x1 = F10 * x0 + F11 * x1 + g1 - l1 * e;
		x0 = y0;
		e *= em;
	}
}

/* ------------------------------------------------------------ metrics */

/* One output normalised by its steady state, for the root finder. */
struct ocall {
	const struct resp	*rp;
	enum resp_var		 var;
	double			 ss;
	double			 level;	/* subtracted from y / ss */
	int			 deriv;	/* 1: d(y/ss)/dt instead */
};

/* The output y, its rate yd, at t. */
static void
out_at(const struct resp *rp, enum resp_var var, double t, int left,
    double *y, double *yd)
{
	double	x[2], xd[2], xdd[2];

	ev(rp, t, left, x, xd, xdd);
	switch (var) {
	case RESP_BETA:
		*y = x[0];
		*yd = xd[0];
		break;
	case RESP_R:
		*y = x[1];
		*yd = xd[1];
		break;
	default:
		*y = rp->u * (xd[0] + x[1]);
		*yd = rp->u * (xdd[0] + xd[1]);
		break;
	}
}

/* y / ss - level, or its rate. */
static double
ofn(double t, const void *arg)
{
	const struct ocall	*oc = arg;
	double			 y, yd;

	out_at(oc->rp, oc->var, t, 0, &y, &yd);
	return (oc->deriv ? yd / oc->ss : y / oc->ss - oc->level);
}

/* The steady value of an output; 0 if none. */
static double
out_ss(const struct resp *rp, enum resp_var var)
{
	switch (var) {
	case RESP_BETA:
		return (rp->xss[0]);
	case RESP_R:
		return (rp->xss[1]);
	default:
		return (rp->u * rp->xss[1]);
	}
}

/* The time scales of the response: fastest rate, slowest rate, oscillation. */
static void
scales(const struct resp *rp, double *fast, double *slow, double *w)
{
	double	a0, a1;

	if (rp->lim[0] != 0) {
		*fast = hypot(rp->lre[0], rp->lim[0]);
		*slow = fabs(rp->lre[0]);
		*w = fabs(rp->lim[0]);
	} else {
		a0 = fabs(rp->lre[0]);
		a1 = fabs(rp->lre[1]);
		*fast = fmax(a0, a1);
		*slow = fmin(a0, a1);
		*w = 0;
	}
	if (rp->rear == 2) {
		*fast = fmax(*fast, 1 / rp->lag);
		*slow = fmin(*slow, 1 / rp->lag);
	}
	if (*slow <= 0)
		*slow = 1e-6;
}

/*
 * Scan forward for the first event of oc (a sign change of ofn from
 * negative to >= 0, or from > 0 to <= 0 for a maximum when peak is set)
 * and solve for it.  Returns 0 and *t, or -1 if none before the horizon.
 */
static int
scan(struct ocall *oc, int peak, double *tev, double *yev)
{
	const struct resp	*rp = oc->rp;
	double			 fast, slow, w, dt, dtmax, t, tn, tend, fa, fb;
	double			 y, yd, r;
	int			 left, nleft, hit;

	scales(rp, &fast, &slow, &w);
	dt = 0.05 / fast;
	dtmax = 0.25 / slow;
	if (w > 0)
		dtmax = fmin(dtmax, 2 * MDL_PI / w / 16);
	tend = rp->delay + 40 / slow;
	t = 0;
	left = 0;
	out_at(rp, oc->var, 0, 0, &y, &yd);
	fa = peak ? yd / oc->ss : y / oc->ss - oc->level;
	while (t < tend) {
		tn = t + dt;
		nleft = 0;
		if (left)
			tn = t;		/* from just before the delay to just after */
		else if (rp->rear != 0 && t < rp->delay && tn >= rp->delay) {
			tn = rp->delay;
			nleft = 1;
		}
		out_at(rp, oc->var, tn, nleft, &y, &yd);
		fb = peak ? yd / oc->ss : y / oc->ss - oc->level;
		hit = peak ? (fa > 0 && fb <= 0) : (fa < 0 && fb >= 0);
		if (hit) {
			/* tn == t: a jump at the delay */
			r = tn == t ? t : mdl_root(ofn, oc, t, tn, fa, fb);
			out_at(rp, oc->var, r, 0, &y, &yd);
			if (!peak || y / oc->ss > 1) {
				*tev = r;
				*yev = y;
				return (0);
			}
		}
		/* Settled: nothing more can happen above rounding. */
		if (peak && t > rp->delay && fabs(y / oc->ss - 1) < 1e-10 &&
		    fabs(yd / oc->ss) / slow < 1e-10)
			break;
		if (tn > t)
			dt = fmin(dt * 1.25, dtmax);
		t = tn;
		left = nleft;
		fa = fb;
	}
	return (-1);
}

/* The 90% time alone, as mdl_update needs it. */
int
resp_t90(const struct resp *rp, enum resp_var var, struct mdl_opt *o)
{
	struct ocall	oc;
	double		y, yd, t, yv;

	o->value = 0;
	o->none = NULL;
	if (!rp->has_ss) {
		o->none = "no steady state: unstable at this speed";
		return (0);
	}
	oc.rp = rp;
	oc.var = var;
	oc.ss = out_ss(rp, var);
	oc.level = 0.9;
	oc.deriv = 0;
	if (oc.ss == 0 || !isfinite(oc.ss)) {
		o->none = "the steady-state value is zero";
		return (0);
	}
	out_at(rp, var, 0, 0, &y, &yd);
	if (y / oc.ss >= 0.9)
		return (0);	/* starts at or above 90%: Figures 8b, 9 */
	if (scan(&oc, 0, &t, &yv) == -1) {
		o->none = "does not reach 90% of its steady state";
		return (0);
	}
	o->value = t;
	return (0);
}

/* ISO 7401 style metrics of one output, found on the closed form. */
int
resp_metrics(const struct resp *rp, enum resp_var var,
    struct resp_metrics *m, const char **why)
{
	struct ocall	oc;
	double		t, y;
	const char	*none;

	if (var != RESP_BETA && var != RESP_R && var != RESP_AY) {
		*why = "unknown response variable";
		return (-1);
	}
	resp_t90(rp, var, &m->t90);
	m->ss.value = out_ss(rp, var);
	m->ss.none = rp->has_ss ? NULL : "no steady state: unstable at this speed";
	m->tpeak.value = m->peak.value = m->overshoot.value = 0;
	none = NULL;
	if (!rp->has_ss)
		none = m->ss.none;
	else if (m->ss.value == 0)
		none = "the steady-state value is zero";
	else {
		oc.rp = rp;
		oc.var = var;
		oc.ss = m->ss.value;
		oc.level = 0;
		oc.deriv = 1;
		if (scan(&oc, 1, &t, &y) == -1)
			none = "no overshoot: the response never passes its "
			    "steady state";
		else {
			m->tpeak.value = t;
			m->peak.value = y;
			m->overshoot.value = (y - m->ss.value) / m->ss.value;
		}
	}
	m->tpeak.none = m->peak.none = m->overshoot.none = none;
	return (0);
}
