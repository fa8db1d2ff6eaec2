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
 *
 * The branches and their errors, with eps = 2^-53 = 1.1e-16:
 *  - p > 0, qt >= 1/4: sinh(qt) from e^{(s+q)t} - e^{(s-q)t}.  The
 *    difference of the two exponentials loses a relative
 *    coth(qt) <= coth(1/4) = 4.1 eps at most.
 *  - |z| < 1/16, z = p t^2 (so sqrt|p| t < 1/4, the rest of the p > 0
 *    case and the slow oscillations): cosh(sqrt z) = sum z^n / (2n)! and
 *    sinh(sqrt z) / sqrt z = sum z^n / (2n+1)!, n = 0..8.  The terms fall
 *    by at least 1/16 / (2n+1)(2n+2) each, so the tail is within 1% of
 *    its first term: below z^9 / 18! < 2.3e-27 for cosh and z^9 / 19! <
 *    1.2e-28 for sinh/sqrt z, against sums near 1 (>= cos 1/4 = 0.97).
 *    Six terms would reach eps (4.3e-20); eight cost nothing more.
 *  - otherwise p < 0 and sqrt(-p) t >= 1/4: cos and sin, with no
 *    cancellation.
 */
static void
mx_exp(double s, double p, double t, double *ec, double *es)
{
	double q, z, e1, e2, c, sn, tc, ts, est;
	int n;

	if (t == 0) {
		*ec = 1;
		*es = 0;
		return;
	}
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
	double x;

	x = (l - mu) * t;
	if (mu == 0)
		return (x >= 1 ? (exp(x) - 1) / l : x == 0 ? t : expm1(x) / l);
	if (x >= 1)
		return ((exp(l * t) - exp(mu * t)) / (l - mu));
	if (x == 0)
		return (t * exp(mu * t));
	return (exp(mu * t) * expm1(x) / (l - mu));
}

/*
 * G(t) = int_0^t e^{A r} e^{mu (t - r)} dr = gm I + gd P, the response to
 * an input e^{mu t} (mu = 0: to a step), without dividing by a small
 * det(A - mu I).  With N = A - mu I = P + sn I, sn = s - mu, and
 * dn = det N = sn^2 - p, G = e^{mu t} sum_n t^{n+1} / (n+1)! N^n, and
 * the three branches are:
 *
 *  1. h = t max(|sn|, sqrt|p|, sqrt|dn|) < 1/2: that series, 22 terms.
 *     The eigenvalues of N are sn +- sqrt(p), so |lambda t| <= |sn| t +
 *     sqrt|p| t <= 2h < 1.  In the eigenbasis the I part of term n is at
 *     most t / (n+1)!, so the 22 terms leave less than 1.04 / 23! = 4e-23
 *     of gm ~ t; the P part (a divided difference of lambda^n, at most
 *     n |lambda|^{n-1}) less than 1.05 * 22 / 23! = 9e-22 t^2 of gd ~
 *     t^2 / 2.  17 terms would reach eps; the rest is margin for the
 *     rounding of the recurrence, which stays near eps since no term
 *     exceeds the first.
 *  2. p > 0 and sqrt(p) t >= 1/4: the two real eigenvalues apart, each
 *     mode integrated alone by gfun().
 *  3. Otherwise (N^-1 (E(t) - e^{mu t} I)), dn t^2 is bounded away from
 *     zero, so the division is safe.  Here h >= 1/2, and p t^2 < 1/16
 *     when p > 0 (else branch 2).  If p <= 0, dn = sn^2 + |p| is the
 *     largest of the three, so dn t^2 = h^2 >= 1/4.  If p > 0, sqrt(p) t
 *     < 1/4 cannot be the largest: either sn^2 t^2 >= 1/4 and dn t^2 =
 *     sn^2 t^2 - p t^2 > 0.5^2 - 0.25^2 = 0.1875, or |dn| t^2 >= 1/4,
 *     where dn < 0 would need |dn| = p - sn^2 <= p.  So dn t^2 > 0.19 in
 *     every case: dividing by it magnifies the rounding of E(t) by at
 *     most 1 / 0.19 = 5.3.
 */
static void
mx_int(const struct resp *rp, double t, double mu, double ec, double es,
    double *gm, double *gd)
{
	double s, p, det, sn, dn, h, q, l1, l2, g1, g2, c, al, be, na, sa, sb;
	double em;
	int n;

	if (t == 0) {
		*gm = *gd = 0;
		return;
	}
	s = rp->s;
	p = rp->p;
	det = rp->det;
	sn = s - mu;
	dn = det + mu * (mu - 2 * s);
	/* the largest of |sn|, sqrt|p|, sqrt|dn|, times t, without libm calls */
	h = fabs(sn);
	q = fabs(p) > fabs(dn) ? fabs(p) : fabs(dn);
	if (q > h * h)
		h = sqrt(q);
	h *= t;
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
		em = mu == 0 ? 1 : exp(mu * t);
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
	em = mu == 0 ? 1 : exp(mu * t);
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
	double y0;

	y0 = rp->A[0][0] * v[0] + rp->A[0][1] * v[1];
	y[1] = rp->A[1][0] * v[0] + rp->A[1][1] * v[1];
	y[0] = y0;
}

/*
 * The state, its rate, its second derivative and, if xddd is not NULL,
 * its third at t.  At t = delay the rear step counts as applied unless
 * left is set (the value just before).
 */
static void
ev(const struct resp *rp, double t, int left, double x[2], double xd[2],
    double xdd[2], double xddd[2])
{
	double ec, es, gm, gd, tr, em, v[2], e[2], g[2];

	if (t < 0)
		t = 0;
	if (t > rp->tmax)
		t = rp->tmax;
	mx_exp(rp->s, rp->p, t, &ec, &es);
	mx_int(rp, t, 0, ec, es, &gm, &gd);
	comb(gm, gd, rp->b0, rp->pb0, x);
	comb(ec, es, rp->b0, rp->pb0, xd);
	tr = t - rp->delay;
	if (rp->rear != RESP_REAR_WITH_FRONT &&
	    (tr > 0 || (tr == 0 && !left))) {
		if (rp->delay != 0) {
			mx_exp(rp->s, rp->p, tr, &ec, &es);
			mx_int(rp, tr, 0, ec, es, &gm, &gd);
		}
		comb(gm, gd, rp->b1, rp->pb1, v);
		comb(ec, es, rp->b1, rp->pb1, e);
		if (rp->rear == RESP_REAR_DELAYED) {
			/* a delayed step: the undelayed response shifted */
			x[0] += v[0];
			x[1] += v[1];
			xd[0] += e[0];
			xd[1] += e[1];
			amul(rp, xd, xdd);
			if (xddd != NULL)
				amul(rp, xdd, xddd);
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
		if (xddd != NULL) {
			/* (A - mu I) G = E - e^{mu t} I gives A xdd - mu^2 e^{mu t} b1 */
			amul(rp, xdd, xddd);
			em = rp->mu * rp->mu * exp(rp->mu * tr);
			xddd[0] -= em * rp->b1[0];
			xddd[1] -= em * rp->b1[1];
		}
		return;
	}
	amul(rp, xd, xdd);
	if (xddd != NULL)
		amul(rp, xdd, xddd);
}

/* Prepare the step response of (7) to delta_f = df, delta_r = k df. */
int
resp_init(struct resp *rp, const struct veh_params *v, const struct law *l,
    double u, double df, const char **why)
{
	struct sys sy;
	double k, kL;
	int i;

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
	rp->tmax = rp->lre[0] > 0 ? 600 / rp->lre[0] : HUGE_VAL;
	rp->xss[0] = rp->xss[1] = 0;
	if (rp->has_ss)
		sys_steady(&sy, df, rp->dr, rp->xss);
	if (l->delay == 0 && l->lag == 0) {
		rp->rear = RESP_REAR_WITH_FRONT;
		for (i = 0; i < 2; i++) {
			rp->b0[i] = sy.bf[i] * df + sy.br[i] * rp->dr;
			rp->b1[i] = 0;
		}
	} else {
		rp->rear = l->lag > 0 ? RESP_REAR_LAGGED : RESP_REAR_DELAYED;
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
	double x[2], xd[2], xdd[2];

	ev(rp, t, 0, x, xd, xdd, NULL);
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
	double x[2], xd[2], xdd[2];

	ev(rp, t, 0, x, xd, xdd, NULL);
	if (dbeta != NULL)
		*dbeta = xd[0];
	if (dr != NULL)
		*dr = xd[1];
}

/*
 * Coefficients of one stretch of the grid with constant forcing.  Every
 * output j = 0..3 samples on from a state x, with e the current value of
 * the lag's exponential (0 without a lag), is a linear form
 *	y_j = P0_j x0 + P1_j x1 + C_j - G_j e,
 * so four samples cost a few multiply-adds each and the dependency chain
 * is one state step (F, c, l at j = 4) per four samples.
 */
struct gridseg {
	double P0[3][4], P1[3][4], C[3][4], G[3][4];	/* beta, r, Ay */
	double F[2][2], c[2], l[2];			/* the state four samples on */
	double em1, em4;				/* e^{mu dt}, e^{4 mu dt} */
};

/* One stretch of the grid: samples i0 .. i1-1 from state x and e. */
typedef void	(*gridseg_fn)(const struct gridseg *, double *const out[3],
		    size_t i0, size_t i1, double x[2], double *ep);

/* Fill the coefficients for forcing b (and the lagged b1 when lagged). */
static void
gridseg_init(const struct resp *rp, double dt, const double b[2],
    const double pb[2], int lagged, struct gridseg *g)
{
	double ec, es, gm, gd, t, F[2][2], c[2], l[2], em, wa, wb;
	int j, k;

	/* Ay = u (a00 beta + a01 r + b_beta - b1_beta e + r) */
	wa = rp->u * rp->A[0][0];
	wb = rp->u * (rp->A[0][1] + 1);
	for (j = 0; j <= 4; j++) {
		t = j * dt;
		mx_exp(rp->s, rp->p, t, &ec, &es);
		mx_int(rp, t, 0, ec, es, &gm, &gd);
		F[0][0] = ec + es * (rp->A[0][0] - rp->s);
		F[0][1] = es * rp->A[0][1];
		F[1][0] = es * rp->A[1][0];
		F[1][1] = ec + es * (rp->A[1][1] - rp->s);
		comb(gm, gd, b, pb, c);
		l[0] = l[1] = 0;
		em = 0;
		if (lagged) {
			mx_int(rp, t, rp->mu, ec, es, &gm, &gd);
			comb(gm, gd, rp->b1, rp->pb1, l);
			em = exp(rp->mu * t);
		}
		if (j == 4) {
			for (k = 0; k < 2; k++) {
				g->F[k][0] = F[k][0];
				g->F[k][1] = F[k][1];
				g->c[k] = c[k];
				g->l[k] = l[k];
			}
			g->em4 = em;
			break;
		}
		if (j == 1)
			g->em1 = em;
		for (k = 0; k < 2; k++) {
			g->P0[k][j] = F[k][0];
			g->P1[k][j] = F[k][1];
			g->C[k][j] = c[k];
			g->G[k][j] = l[k];
		}
		g->P0[2][j] = wa * F[0][0] + wb * F[1][0];
		g->P1[2][j] = wa * F[0][1] + wb * F[1][1];
		g->C[2][j] = wa * c[0] + wb * c[1] + rp->u * b[0];
		g->G[2][j] = wa * l[0] + wb * l[1] +
		    (lagged ? rp->u * rp->b1[0] * em : 0);
	}
}

/*
 * Step samples i0 .. i1-1 from state x (at i0) and exponential e into the
 * non-NULL output arrays.
 */
static void
gridseg_run(const struct gridseg *gp, double *const out[3], size_t i0,
    size_t i1, double x[2], double *ep)
{
	struct gridseg g;
	double		*restrict y;
	double x0, x1, e, z0;
	size_t i;
	int j, k, m;

	/* A local copy: the stores below cannot alias it. */
	g = *gp;
	x0 = x[0];
	x1 = x[1];
	e = *ep;
	for (i = i0; i < i1; i += 4) {
		m = i1 - i < 4 ? (int)(i1 - i) : 4;
		for (k = 0; k < 3; k++) {
			if ((y = out[k]) == NULL)
				continue;
			if (m == 4) {
				for (j = 0; j < 4; j++)
					y[i + j] = g.P0[k][j] * x0 +
					    g.P1[k][j] * x1 + g.C[k][j] -
					    g.G[k][j] * e;
			} else {
				for (j = 0; j < m; j++)
					y[i + j] = g.P0[k][j] * x0 +
					    g.P1[k][j] * x1 + g.C[k][j] -
					    g.G[k][j] * e;
			}
		}
		if (m < 4) {
			i += m;
			break;
		}
		z0 = g.F[0][0] * x0 + g.F[0][1] * x1 + g.c[0] - g.l[0] * e;
		x1 = g.F[1][0] * x0 + g.F[1][1] * x1 + g.c[1] - g.l[1] * e;
		x0 = z0;
		e *= g.em4;
	}
	x[0] = x0;
	x[1] = x1;
	*ep = e;
}

/*
 * gridseg_run() without the unrolling: one sample a step, with the
 * coefficients of one step on (j = 1).  It is the plain form of the same
 * recurrence, kept as the reference the unrolled loop is tested against.
 */
static void
gridseg_run_plain(const struct gridseg *g, double *const out[3], size_t i0,
    size_t i1, double x[2], double *ep)
{
	double x0, x1, e, z0;
	size_t i;
	int k;

	x0 = x[0];
	x1 = x[1];
	e = *ep;
	for (i = i0; i < i1; i++) {
		for (k = 0; k < 3; k++)
			if (out[k] != NULL)
				out[k][i] = g->P0[k][0] * x0 +
				    g->P1[k][0] * x1 + g->C[k][0] -
				    g->G[k][0] * e;
		z0 = g->P0[0][1] * x0 + g->P1[0][1] * x1 + g->C[0][1] -
		    g->G[0][1] * e;
		x1 = g->P0[1][1] * x0 + g->P1[1][1] * x1 + g->C[1][1] -
		    g->G[1][1] * e;
		x0 = z0;
		e *= g->em1;
	}
	x[0] = x0;
	x[1] = x1;
	*ep = e;
}

/* The response on t = i dt, each stretch of the grid stepped by run. */
static void
grid(const struct resp *rp, double dt, size_t n, double *beta, double *r,
    double *Ay, gridseg_fn run)
{
	struct gridseg g;
	double *out[3], x[2], xd[2], xdd[2], b[2], pb[2], e, hb, hr, ha;
	size_t isw, i, nall;

	if (n == 0)
		return;
	/* Beyond tmax the response is held (see struct resp). */
	nall = n;
	if ((double)(n - 1) * dt > rp->tmax) {
		n = (size_t)floor(rp->tmax / dt) + 1;
		resp_at(rp, rp->tmax, &hb, &hr, &ha);
		for (i = n; i < nall; i++) {
			if (beta != NULL)
				beta[i] = hb;
			if (r != NULL)
				r[i] = hr;
			if (Ay != NULL)
				Ay[i] = ha;
		}
	}
	out[0] = beta;
	out[1] = r;
	out[2] = Ay;
	x[0] = x[1] = 0;
	e = 0;
	/* The first sample at or after the delay, where the rear comes in. */
	isw = 0;
	if (rp->rear != RESP_REAR_WITH_FRONT) {
		isw = (size_t)ceil(rp->delay / dt);
		while (isw > 0 && (double)(isw - 1) * dt >= rp->delay)
			isw--;
		while ((double)isw * dt < rp->delay)
			isw++;
		if (isw > n)
			isw = n;
	}
	if (isw > 0) {
		gridseg_init(rp, dt, rp->b0, rp->pb0, 0, &g);
		run(&g, out, 0, isw, x, &e);
	}
	if (isw >= n)
		return;
	if (rp->rear != RESP_REAR_WITH_FRONT) {
		/* Re-seed from the closed form at the first sample after the delay. */
		ev(rp, (double)isw * dt, 0, x, xd, xdd, NULL);
		e = rp->rear == RESP_REAR_LAGGED ?
		    exp(rp->mu * ((double)isw * dt - rp->delay)) : 0;
		b[0] = rp->b0[0] + rp->b1[0];
		b[1] = rp->b0[1] + rp->b1[1];
		pb[0] = rp->pb0[0] + rp->pb1[0];
		pb[1] = rp->pb0[1] + rp->pb1[1];
		gridseg_init(rp, dt, b, pb, rp->rear == RESP_REAR_LAGGED, &g);
	} else
		gridseg_init(rp, dt, rp->b0, rp->pb0, 0, &g);
	run(&g, out, isw, n, x, &e);
}

/* The exact response on t = i dt, stepped with the transition matrix. */
void
resp_grid(const struct resp *rp, double dt, size_t n, double *beta,
    double *r, double *Ay)
{
	grid(rp, dt, n, beta, r, Ay, gridseg_run);
}

/* resp_grid() one sample a step, for checking it (model_int.h). */
void
resp_grid_plain(const struct resp *rp, double dt, size_t n, double *beta,
    double *r, double *Ay)
{
	grid(rp, dt, n, beta, r, Ay, gridseg_run_plain);
}

/* ------------------------------------------------------------ metrics */

/* One output normalised by its steady state, for the root finder. */
struct ocall {
	const struct resp *rp;
	enum resp_var var;
	double ss;
	double level;	/* subtracted from y / ss */
	int deriv;	/* 1: d(y/ss)/dt instead */
};

/* The output y, its rate yd and, if ydd is not NULL, its 2nd derivative at t. */
static void
out_at(const struct resp *rp, enum resp_var var, double t, int left,
    double *y, double *yd, double *ydd)
{
	double x[2], xd[2], xdd[2], xddd[2];

	ev(rp, t, left, x, xd, xdd,
	    ydd != NULL && var == RESP_AY ? xddd : NULL);
	switch (var) {
	case RESP_BETA:
		*y = x[0];
		*yd = xd[0];
		if (ydd != NULL)
			*ydd = xdd[0];
		break;
	case RESP_R:
		*y = x[1];
		*yd = xd[1];
		if (ydd != NULL)
			*ydd = xdd[1];
		break;
	default:
		*y = rp->u * (xd[0] + x[1]);
		*yd = rp->u * (xdd[0] + xd[1]);
		if (ydd != NULL)
			*ydd = rp->u * (xddd[0] + xdd[1]);
		break;
	}
}

/* The function of oc at t (y / ss - level, or its rate) and its rate. */
static void
ofd(const struct ocall *oc, double t, double *f, double *fd)
{
	double y, yd, ydd;

	out_at(oc->rp, oc->var, t, 0, &y, &yd, &ydd);
	if (oc->deriv) {
		*f = yd / oc->ss;
		*fd = ydd / oc->ss;
	} else {
		*f = y / oc->ss - oc->level;
		*fd = yd / oc->ss;
	}
}

/*
 * The root of oc's function in [a, b], a < b, given its values fa and fb
 * of opposite signs there (or only their signs, with a first guess x0
 * inside): Newton's method on the exact rate, from x0 or else the secant
 * through the ends, kept inside the bracket (which shrinks with every
 * evaluation) by bisecting when a step would leave it.
 */
static double
oroot(const struct ocall *oc, double a, double b, double fa, double fb,
    double x0)
{
	double x, xn, f, fd, tol;
	int i;

	if (fa == 0)
		return (a);
	if (fb == 0)
		return (b);
	x = x0 > a && x0 < b ? x0 : (a * fb - b * fa) / (fb - fa);
	if (!(x > a && x < b))
		x = (a + b) / 2;
	for (i = 0; i < 100; i++) {
		ofd(oc, x, &f, &fd);
		if (f == 0)
			break;
		if ((f > 0) == (fa > 0)) {
			a = x;
			fa = f;
		} else
			b = x;
		tol = 4e-16 * (fabs(a) + fabs(b)) + 1e-300;
		xn = x - f / fd;
		/* A step down to rounding: x is the root to within it. */
		if (fabs(xn - x) <= tol)
			return (xn > a && xn < b ? xn : x);
		if (!(xn > a && xn < b))
			xn = (a + b) / 2;
		if (b - a <= tol)
			return (xn);
		x = xn;
	}
	return (x);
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
	double a0, a1;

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
	if (rp->rear == RESP_REAR_LAGGED) {
		*fast = fmax(*fast, 1 / rp->lag);
		*slow = fmin(*slow, 1 / rp->lag);
	}
	if (*slow <= 0)
		*slow = 1e-6;
}

/*
 * The first event of oc for a lone step (no delay, no lag) on a stable
 * oscillatory mode, s +- i w.  Every output's rate is then e^{st} (al cos
 * wt + be sin wt), so its extrema are the times where wt - ph = pi/2 mod
 * pi, ph = atan2(be, al), maxima and minima in turn, and between two of
 * them it is monotone: the first 90% crossing lies between the last
 * extremum below 90% and the next, with no other, and the peak is the
 * first maximum (the later ones are alike, scaled by e^{s pi/w}).  al and
 * be come from the rate and its derivative at 0.  Returns 0 and *t (and
 * the peak value *y), -1 if there is no event, 1 when the case is not one
 * of these (use scan()).
 */
static int
scan_osc(struct ocall *oc, double tend, double *tev, double *yev)
{
	const struct resp *rp = oc->rp;
	double w, al, be, z0, t, tp, a, b, fa, fb;
	double y, yd, ydd;
	int j;

	if (rp->rear != RESP_REAR_WITH_FRONT || rp->p >= 0 || !(rp->s < 0))
		return (1);
	w = sqrt(-rp->p);
	if (w < 1e-6 * -rp->s)
		return (1);
	out_at(rp, oc->var, 0, 0, &y, &yd, &ydd);
	al = yd / oc->ss;
	be = (ydd / oc->ss - rp->s * al) / w;
	if (al == 0 && be == 0)
		return (1);
	/* the extrema: w t = z0 + j pi, minima for even j, maxima for odd */
	z0 = atan2(be, al) - MDL_PI / 2;
	j = z0 > 0 ? 0 : (int)floor(-z0 / MDL_PI) + 1;
	if (oc->deriv) {
		if (j % 2 == 0)
			j++;
		t = (z0 + j * MDL_PI) / w;
		if (t > tend)
			return (-1);
		/*
		 * The rate is > 0 up to a quarter period before and < 0 up
		 * to one after: polish t, as computed, by Newton's method.
		 */
		a = t - fmin(MDL_PI / (2 * w), t / 2);
		b = t + MDL_PI / (2 * w);
		t = oroot(oc, a, b, 1, -1, t);
		out_at(rp, oc->var, t, 0, &y, &yd, NULL);
		/* as scan() does, an overshoot at rounding level is none */
		if (!(y / oc->ss - 1 >= 1e-10))
			return (-1);
		*tev = t;
		*yev = y;
		return (0);
	}
	fa = y / oc->ss - oc->level;
	if (fa >= 0)
		return (1);
	a = 0;
	for (;; j++) {
		tp = (z0 + j * MDL_PI) / w;
		t = fmin(tp, tend);
		out_at(rp, oc->var, t, 0, &y, &yd, NULL);
		fb = y / oc->ss - oc->level;
		if (fb >= 0)
			break;
		if (tp >= tend)
			return (-1);
		a = t;
		fa = fb;
	}
	*tev = oroot(oc, a, t, fa, fb, NAN);
	return (0);
}

/*
 * Scan forward for the first event of oc (a sign change of its function
 * from negative to >= 0, or from > 0 to <= 0 for a maximum when deriv is
 * set) and solve for it.  Returns 0 and *t (and the output *y there for
 * a maximum), or -1 if none before the horizon.
 *
 * The constants, with fast and slow the largest and smallest decay rate
 * (scales()) and w the damped frequency:
 *  - the horizon, delay + 40 / slow: after the rear input has come in,
 *    every transient decays at least as e^{-slow t}, and e^{-40} = 4e-18
 *    is below the rounding of y / ss (1e-16), so nothing can cross a
 *    level or peak later unless the transient starts over 10^6 times
 *    the steady state;
 *  - the first step, 0.05 / fast: a twentieth of the fastest time
 *    constant, so that an early event on the fast mode is bracketed;
 *  - the growth, x1.25 a step up to 0.25 / slow (and 1/16 of a period
 *    2 pi / w): the step follows the decaying transient geometrically,
 *    so the scan costs about ln(5 fast / slow) / ln 1.25 + 160 steps
 *    whatever the spread of the time scales, and no step spans two
 *    extrema (half a period apart) or a quarter of the slowest time
 *    constant, where a crossing could hide between two samples;
 *  - the settling test, 1e-10: when y / ss is within 1e-10 of 1 and
 *    its rate (per slow time constant) under 1e-10, any later peak is
 *    below 1e-10, far under what is printed and far above the rounding
 *    of the closed form (1e-15): it is no overshoot.  scan_osc() calls
 *    an overshoot under the same 1e-10 none.
 */
static int
scan(struct ocall *oc, double *tev, double *yev)
{
	const struct resp *rp = oc->rp;
	double fast, slow, w, dt, dtmax, t, tn, tend, fa, fb;
	double y, yd, r;
	int left, nleft, hit, peak, k;

	peak = oc->deriv;
	scales(rp, &fast, &slow, &w);
	tend = rp->delay + 40 / slow;
	if ((k = scan_osc(oc, tend, tev, yev)) != 1)
		return (k);
	dt = 0.05 / fast;
	dtmax = 0.25 / slow;
	if (w > 0)
		dtmax = fmin(dtmax, 2 * MDL_PI / w / 16);
	t = 0;
	left = 0;
	out_at(rp, oc->var, 0, 0, &y, &yd, NULL);
	fa = peak ? yd / oc->ss : y / oc->ss - oc->level;
	while (t < tend) {
		tn = t + dt;
		nleft = 0;
		if (left)
			tn = t;		/* from just before the delay to just after */
		else if (rp->rear != RESP_REAR_WITH_FRONT && t < rp->delay &&
		    tn >= rp->delay) {
			tn = rp->delay;
			nleft = 1;
		}
		out_at(rp, oc->var, tn, nleft, &y, &yd, NULL);
		fb = peak ? yd / oc->ss : y / oc->ss - oc->level;
		hit = peak ? (fa > 0 && fb <= 0) : (fa < 0 && fb >= 0);
		if (hit) {
			/* tn == t: a jump at the delay */
			r = tn == t ? t : oroot(oc, t, tn, fa, fb, NAN);
			if (!peak) {
				*tev = r;
				return (0);
			}
			out_at(rp, oc->var, r, 0, &y, &yd, NULL);
			if (y / oc->ss > 1) {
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
	struct ocall oc;
	double y, yd, t, yv;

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
	out_at(rp, var, 0, 0, &y, &yd, NULL);
	if (y / oc.ss >= 0.9)
		return (0);	/* starts at or above 90%: Figures 8b, 9 */
	if (scan(&oc, &t, &yv) == -1) {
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
	struct ocall oc;
	double t, y;
	const char *none;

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
		if (scan(&oc, &t, &y) == -1)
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
