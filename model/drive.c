/*
 * drive.c -- manoeuvres beyond the step: the front steer follows a step,
 * a sine, a lane change or a ramp, the rear follows the law with its
 * delay, lag and yaw-rate feedback, and the cg's path on the road is
 * integrated from the heading and the sideslip.
 *
 * On each piece of time where the inputs keep one form, (7) with the
 * heading psi' = r and the lag state is a linear system driven by a
 * constant, a line or a sine.  Those inputs are themselves the solution
 * of a small linear system (the exosystem: 1' = 0, t' = 1, or the
 * rotation of (sin wt, cos wt)), so the augmented state z obeys z' = M z
 * with no input at all and one step of h is z <- e^{Mh} z, exactly.
 * e^{Mh} is found once per piece by scaling and squaring a Taylor series.
 */

#include <math.h>

#include "model/model.h"
#include "model/model_int.h"

/*
 * The augmented state, always of NZ entries so that a step is a fixed
 * few multiply-adds (a state a drive does not use stays 0).
 */
#define NZ	6
#define IB	0	/* beta [rad] */
#define IR	1	/* r [rad/s] */
#define IP	2	/* psi [rad] */
#define IQ	3	/* the lag's output, the rear feed-forward [rad] */
#define IE	4	/* the exosystem: 1 (and t), or sin wt and cos wt */

/* The inputs of a manoeuvre, piece by piece, in the exosystem's basis. */
struct shape {
	int sine;	/* the basis is (sin wt, cos wt), else (1, t) */
	double w;	/* [rad/s] */
	int np;		/* pieces: [t0[i], t0[i+1]) */
	double t0[2];
	double c[2][2];	/* df on piece i is c[i] . basis */
};

/* The state of one drive. */
struct drv {
	const struct veh_params *v;
	const struct law *l;
	struct shape sh;
	struct sys sy;
	double u, df, k, delay;
	int simple;		/* the rear input is simple too */
	int lag;		/* the rear path has a lag */
	double cf[2], cg[2];	/* front, delayed front on this piece */
};

/* Check a manoeuvre's settings. */
int
drive_validate(const struct drive_man *m, const char **why)
{
	switch (m->shape) {
	case DRIVE_STEP:
		return (0);
	case DRIVE_SINE:
		if (!isfinite(m->f) || m->f <= 0 || m->f > DRIVE_F_MAX) {
			*why = "the sine's frequency must be > 0 and at most "
			    "20 Hz";
			return (-1);
		}
		if (m->n < 1 || m->n > DRIVE_N_MAX) {
			*why = "the number of sine periods must be 1 to 100";
			return (-1);
		}
		return (0);
	case DRIVE_LANE:
		if (!isfinite(m->T) || m->T < DRIVE_T_MIN ||
		    m->T > DRIVE_T_MAX) {
			*why = "the lane change must last 0.1 to 60 s";
			return (-1);
		}
		return (0);
	case DRIVE_RAMP:
		if (!isfinite(m->rate) || m->rate <= 0 ||
		    m->rate > DRIVE_RATE_MAX) {
			*why = "the steer rate must be > 0 and at most "
			    "2000 deg/s";
			return (-1);
		}
		return (0);
	}
	*why = "unknown manoeuvre";
	return (-1);
}

/* How long the manoeuvre itself lasts. */
double
drive_length(const struct drive_man *m, double df)
{
	switch (m->shape) {
	case DRIVE_SINE:
		return (m->n / m->f);
	case DRIVE_LANE:
		return (m->T);
	case DRIVE_RAMP:
		return (fabs(df) / m->rate);
	default:
		return (0);
	}
}

/* The pieces of the manoeuvre with amplitude df. */
static void
shape_init(const struct drive_man *m, double df, struct shape *sh)
{
	double t1;

	sh->np = 1;
	sh->t0[0] = sh->t0[1] = 0;
	sh->c[0][0] = sh->c[0][1] = sh->c[1][0] = sh->c[1][1] = 0;
	sh->sine = 0;
	sh->w = 0;
	switch (m->shape) {
	case DRIVE_STEP:
		sh->c[0][0] = df;
		return;
	case DRIVE_RAMP:
		t1 = drive_length(m, df);
		sh->c[0][1] = df >= 0 ? m->rate : -m->rate;
		if (t1 > 0) {
			sh->np = 2;
			sh->t0[1] = t1;
			sh->c[1][0] = df;
		}
		return;
	default:
		sh->sine = 1;
		sh->w = 2 * MDL_PI / (m->shape == DRIVE_LANE ? m->T : 1 / m->f);
		sh->np = 2;
		sh->t0[1] = drive_length(m, df);
		sh->c[0][0] = df;	/* df sin(wt), then 0 */
		return;
	}
}

/* The basis of the exosystem at time t. */
static void
shape_basis(const struct shape *sh, double t, double e[2])
{
	if (sh->sine) {
		e[0] = sin(sh->w * t);
		e[1] = cos(sh->w * t);
	} else {
		e[0] = 1;
		e[1] = t;
	}
}

/*
 * The coefficients of delta_f(t - d) in the basis at time t, on the
 * piece that holds t - d (zero before the manoeuvre starts).
 */
static void
shape_coef(const struct shape *sh, double t, double d, double c[2])
{
	const double *p;
	double cw, sw;
	int i;

	c[0] = c[1] = 0;
	if (t - d < 0)
		return;
	for (i = sh->np - 1; i > 0 && t - d < sh->t0[i]; i--)
		;
	p = sh->c[i];
	if (d == 0) {
		c[0] = p[0];
		c[1] = p[1];
	} else if (sh->sine) {
		/* sin w(t-d) = cos wd sin wt - sin wd cos wt, and so on */
		cw = cos(sh->w * d);
		sw = sin(sh->w * d);
		c[0] = p[0] * cw + p[1] * sw;
		c[1] = -p[0] * sw + p[1] * cw;
	} else {
		c[0] = p[0] - p[1] * d;
		c[1] = p[1];
	}
}

/* The front steer at time t (0 before the start). */
static double
shape_val(const struct shape *sh, double t)
{
	double c[2], e[2];

	shape_coef(sh, t, 0, c);
	shape_basis(sh, t, e);
	return (c[0] * e[0] + c[1] * e[1]);
}

/* The front steer of the manoeuvre at time t. */
double
drive_df_at(const struct drive_man *m, double df, double t)
{
	struct shape sh;

	shape_init(m, df, &sh);
	return (shape_val(&sh, t));
}

/*
 * The times where an input changes form, 0 and span included, sorted:
 * the starts of the pieces, and the same delayed for the rear.
 */
static int
knots(const struct shape *sh, double delay, double span,
    double kt[DRIVE_KNOTS])
{
	double c[2 * 2 + 2], x;
	int nc, i, j, nk;

	nc = 0;
	c[nc++] = span;
	for (i = 1; i < sh->np; i++)
		c[nc++] = sh->t0[i];
	if (delay > 0) {
		for (i = 0; i < sh->np; i++)
			c[nc++] = sh->t0[i] + delay;
	}
	kt[0] = 0;
	nk = 1;
	for (i = 0; i < nc; i++) {
		x = c[i];
		/* too close to 0 or past the end: not a piece of its own */
		if (!(x > 1e-12 * span) || x > span * (1 + 1e-12))
			continue;
		if (x > span)
			x = span;
		for (j = nk; j > 0 && kt[j - 1] > x; j--)
			kt[j] = kt[j - 1];
		kt[j] = x;
		nk++;
	}
	/* drop near-duplicates, keeping span last */
	for (i = j = 1; i < nk; i++) {
		if (kt[i] - kt[j - 1] <= 1e-12 * span) {
			if (kt[i] == span)
				kt[j - 1] = span;
			continue;
		}
		kt[j++] = kt[i];
	}
	return (j);
}

/* The number of steps of a piece of length len. */
static size_t
steps(double len, double dt)
{
	double m;

	m = ceil(len / dt * (1 - 1e-12));
	return (m < 1 ? 1 : (size_t)m);
}

/* Are span and dt usable? */
static int
span_ok(double span, double dt)
{
	return (isfinite(span) && span > 0 && span <= DRIVE_SPAN_MAX &&
	    isfinite(dt) && dt > 0 && span / dt <= 1e7);
}

/* The number of samples drive_run() writes. */
size_t
drive_samples(const struct drive_man *m, const struct law *l, double df,
    double span, double dt)
{
	struct shape sh;
	double kt[DRIVE_KNOTS];
	const char *why;
	size_t n;
	int nk, i;

	if (drive_validate(m, &why) == -1 || !span_ok(span, dt) ||
	    !isfinite(l->delay) || l->delay < 0)
		return (0);
	shape_init(m, df, &sh);
	nk = knots(&sh, l->delay, span, kt);
	for (n = 1, i = 1; i < nk; i++)
		n += steps(kt[i] - kt[i - 1], dt);
	return (n);
}

/* ------------------------------------------------ the matrix exponential */

/* C = A B; C may not be A or B. */
static void
mat_mul(double A[NZ][NZ], double B[NZ][NZ], double C[NZ][NZ])
{
	double s;
	int i, j, k;

	for (i = 0; i < NZ; i++)
		for (j = 0; j < NZ; j++) {
			for (s = 0, k = 0; k < NZ; k++)
				s += A[i][k] * B[k][j];
			C[i][j] = s;
		}
}

/* The infinity norm. */
static double
mat_norm(double A[NZ][NZ])
{
	double s, m;
	int i, j;

	for (m = 0, i = 0; i < NZ; i++) {
		for (s = 0, j = 0; j < NZ; j++)
			s += fabs(A[i][j]);
		if (s > m)
			m = s;
	}
	return (m);
}

/*
 * E = e^{M h}: the Taylor series of e^{X}, X = M h / 2^s with |X| <=
 * 1/2, summed until its terms vanish against the sum, then squared s
 * times.
 */
static void
mat_exp(double M[NZ][NZ], double h, double E[NZ][NZ])
{
	double X[NZ][NZ], T[NZ][NZ], W[NZ][NZ], nx, sc;
	int s, i, j, k;

	nx = mat_norm(M) * h;
	for (s = 0, sc = h; nx > 0.5 && s < 1000; s++) {
		nx /= 2;
		sc /= 2;
	}
	for (i = 0; i < NZ; i++)
		for (j = 0; j < NZ; j++) {
			X[i][j] = M[i][j] * sc;
			T[i][j] = E[i][j] = i == j;
		}
	for (k = 1; k < 40; k++) {
		mat_mul(T, X, W);
		for (i = 0; i < NZ; i++)
			for (j = 0; j < NZ; j++) {
				T[i][j] = W[i][j] / k;
				E[i][j] += T[i][j];
			}
		if (mat_norm(T) <= 1e-18 * mat_norm(E))
			break;
	}
	for (; s > 0; s--) {
		mat_mul(E, E, W);
		for (i = 0; i < NZ; i++)
			for (j = 0; j < NZ; j++)
				E[i][j] = W[i][j];
	}
}

/* ------------------------------------------------------------- the drive */

/* The rear angle the steer-angle law asks for at front angle df. */
static double
rear_of(const struct drv *d, double df)
{
	double k, kL;
	const char *why;

	if (df == 0 || law_ratio(d->l, d->v, d->u, df, &k, &kL, &why) == -1)
		return (0);
	return (k * df);
}

/* The generator M of the piece [a, b], and the front inputs on it. */
static void
piece_build(struct drv *d, double a, double b, double M[NZ][NZ])
{
	const struct sys *sy = &d->sy;
	double tm, g;
	int i, j, e;

	tm = (a + b) / 2;
	shape_coef(&d->sh, tm, 0, d->cf);
	shape_coef(&d->sh, tm, d->delay, d->cg);
	for (i = 0; i < NZ; i++)
		for (j = 0; j < NZ; j++)
			M[i][j] = 0;
	for (i = 0; i < 2; i++) {
		M[i][IB] = sy->A[i][0];
		M[i][IR] = sy->A[i][1];
	}
	M[IP][IR] = 1;
	if (d->lag) {
		M[IB][IQ] = sy->br[0];
		M[IR][IQ] = sy->br[1];
		M[IQ][IQ] = -1 / d->l->lag;
	}
	e = IE;
	for (j = 0; j < 2; j++) {
		M[IB][e + j] = sy->bf[0] * d->cf[j];
		M[IR][e + j] = sy->bf[1] * d->cf[j];
		if (!d->simple)
			continue;
		g = d->k * d->cg[j];
		if (d->lag)
			M[IQ][e + j] = g / d->l->lag;
		else {
			M[IB][e + j] += sy->br[0] * g;
			M[IR][e + j] += sy->br[1] * g;
		}
	}
	if (d->sh.sine) {
		M[e][e + 1] = d->sh.w;
		M[e + 1][e] = -d->sh.w;
	} else
		M[e + 1][e] = 1;
}

/* The outputs of state z at time t with the current piece's inputs. */
struct smp {
	double df, drff, dr, beta, r, Ay;
};

static void
sample(const struct drv *d, const double z[NZ], double t, struct smp *o)
{
	const struct sys *sy = &d->sy;
	const double *e = z + IE;
	double bd;

	o->df = d->cf[0] * e[0] + d->cf[1] * e[1];
	if (d->lag)
		o->drff = z[IQ];
	else if (d->simple)
		o->drff = d->k * (d->cg[0] * e[0] + d->cg[1] * e[1]);
	else
		o->drff = rear_of(d, t - d->delay < 0 ? 0 :
		    shape_val(&d->sh, t - d->delay));
	o->beta = z[IB];
	o->r = z[IR];
	o->dr = o->drff + d->l->kr * z[IR];
	bd = sy->A[0][0] * z[IB] + sy->A[0][1] * z[IR] + sy->bf[0] * o->df +
	    sy->br[0] * o->drff;
	o->Ay = d->u * (bd + z[IR]);
}

/*
 * The largest magnitude of one output: each sample is pushed in turn, a
 * sample where an input jumps (a knot) marked, and the value just before
 * a jump offered too.  The largest sample is kept with its neighbours;
 * at the end, if they lie on one smooth stretch, the peak is refined by
 * the parabola through the three.
 */
struct peak {
	double prev;		/* the sample before */
	int kprev;		/* it is at a knot */
	double best;		/* the largest |sample| */
	double ya, yb, yc;	/* the best sample yb and its neighbours */
	int ok;		/* 0: no left neighbour on its stretch, 1: no
			   right one yet, 2: all three */
	int want;	/* the next sample is yc */
	double ext;	/* the largest |extremum| between samples, exact; -1: none found this way */
};

/* Push the sample y; knot: the inputs change form at it (or left: the
 * value just before a knot, ending the stretch). */
static void
peak_push(struct peak *pk, double y, int knot, int left)
{
	if (pk->want) {
		pk->want = 0;
		if (!knot || left) {
			pk->yc = y;
			pk->ok = 2;
		}
	}
	if (fabs(y) > pk->best) {
		pk->best = fabs(y);
		pk->ya = pk->prev;
		pk->yb = y;
		pk->ok = !knot && !left && !pk->kprev;
		pk->want = pk->ok;
	}
	if (!left) {
		pk->prev = y;
		pk->kprev = knot;
	}
}

/*
 * The peak: the largest of the samples and of the exact extrema between
 * them where those were found (see xpk_step), else the best sample
 * refined by the parabola through it and its neighbours.
 */
static double
peak_value(const struct peak *pk)
{
	double den, v;

	if (pk->ext >= 0)
		return (pk->ext > pk->best ? pk->ext : pk->best);
	if (pk->ok != 2 || fabs(pk->ya) > pk->best || fabs(pk->yc) > pk->best)
		return (pk->best);
	den = pk->ya - 2 * pk->yb + pk->yc;
	if (den == 0 || (pk->yb > 0) != (den < 0))
		return (pk->best);
	v = fabs(pk->yb - (pk->yc - pk->ya) * (pk->yc - pk->ya) / (8 * den));
	return (v > pk->best ? v : pk->best);
}

/* e^{i delta} as (c, s): by series while delta is small (no libm call). */
static inline void
rot(double dl, double *c, double *s)
{
	double d2;

	if (fabs(dl) >= 0.02) {
		*c = cos(dl);
		*s = sin(dl);
		return;
	}
	/* the first terms left out are below 1e-18 */
	d2 = dl * dl;
	*c = 1 - d2 * (1.0 / 2 - d2 * (1.0 / 24 - d2 * (1.0 / 720)));
	*s = dl * (1 - d2 * (1.0 / 6 - d2 * (1.0 / 120 - d2 * (1.0 / 5040))));
}

/* The path of the cg: where it is, and its direction e^{i theta}. */
struct path {
	double x, y;	/* [m] */
	double th, thd;	/* theta = psi + beta and its rate Ay / u */
	double ec, es;	/* cos theta, sin theta */
};

/*
 * One step of h to angle th1 with rate thd1 (its value just before the
 * end of the step), uh6 = u h / 6: Simpson's rule on u e^{i theta}, theta at mid-step
 * from the cubic Hermite interpolant.
 */
static void
path_step(struct path *pa, double uh6, double h, double th1, double thd1)
{
	double thm, cm, sm, c1, s1, xm, ym, x1, y1;

	thm = (pa->th + th1) * 0.5 + h * (pa->thd - thd1) * 0.125;
	rot(thm - pa->th, &cm, &sm);
	rot(th1 - pa->th, &c1, &s1);
	xm = pa->ec * cm - pa->es * sm;
	ym = pa->es * cm + pa->ec * sm;
	x1 = pa->ec * c1 - pa->es * s1;
	y1 = pa->es * c1 + pa->ec * s1;
	pa->x += uh6 * (pa->ec + 4 * xm + x1);
	pa->y += uh6 * (pa->es + 4 * ym + y1);
	pa->ec = x1;
	pa->es = y1;
	pa->th = th1;
	pa->thd = thd1;
}

/* Write sample i. */
static void
store(const struct drive_out *o, size_t i, double t, const struct smp *s,
    const double z[NZ], const struct path *pa)
{
	if (o->t != NULL)
		o->t[i] = t;
	if (o->df != NULL)
		o->df[i] = s->df;
	if (o->dr != NULL)
		o->dr[i] = s->dr;
	if (o->beta != NULL)
		o->beta[i] = s->beta;
	if (o->r != NULL)
		o->r[i] = s->r;
	if (o->Ay != NULL)
		o->Ay[i] = s->Ay;
	if (o->psi != NULL)
		o->psi[i] = z[IP];
	if (o->x != NULL)
		o->x[i] = pa->x;
	if (o->y != NULL)
		o->y[i] = pa->y;
}

/* Push a sample's three outputs to their peaks. */
static void
peaks_push(struct peak pk[3], const struct smp *s, int knot, int left)
{
	const double y[3] = { s->beta, s->r, s->Ay };
	int i;

	for (i = 0; i < 3; i++)
		peak_push(&pk[i], y[i], knot, left);
}

/*
 * The exact peaks.  Where every input is simple, each output y (beta, r,
 * Ay) on a piece is c . z(t) with z(t) = e^{M (t - t0)} z(t0), so its
 * rate is (c M) . z: the largest |y| over a step is at an end of the
 * step (a sample, or the value just before or after a corner of the
 * input, which the samples hold) or at a root of the rate inside it.  A
 * step is cut into m sub-steps short against the fastest motion of the
 * piece (rho hs <= 1/2, rho the largest |eigenvalue| of M: the car's
 * poles, the lag's, the sine's frequency), so that the rate changes sign
 * at most once in each; where it does, the root is found on the Taylor
 * series of y about the sub-step's start, whose terms d_n = c M^n z
 * fall off like (rho hs)^n / n!.
 */
#define XPK_N		24	/* Taylor terms: (1/2)^24 / 24! is far below rounding */
#define XPK_SUB_MAX	4096	/* most sub-steps of a step */

struct xpk {
	int m;			/* sub-steps a step is cut into */
	double hs;		/* their length [s] */
	double Es[NZ][NZ];	/* e^{M hs}, when m > 1 */
	double c[3][NZ];	/* beta, r and Ay as c . z */
	double g[3][NZ];	/* their rates, c M */
};

/* The Taylor coefficients of y about a sub-step's start, for the root finder. */
struct xpk_poly {
	double y[XPK_N + 1];	/* d_n / n! */
};

/* y'(tau), the polynomial's derivative. */
static double
xpk_rate(double tau, const void *arg)
{
	const struct xpk_poly *q = arg;
	double s;
	int n;

	for (s = 0, n = XPK_N; n >= 1; n--)
		s = s * tau + n * q->y[n];
	return (s);
}

/* y(tau). */
static double
xpk_val(const struct xpk_poly *q, double tau)
{
	double s;
	int n;

	for (s = 0, n = XPK_N; n >= 0; n--)
		s = s * tau + q->y[n];
	return (s);
}

/* Prepare the rows and the sub-steps of a piece with generator M, steps of h. */
static void
xpk_init(const struct drv *d, double M[NZ][NZ], double h, struct xpk *x)
{
	double re[2], im[2], rho, m;
	int i, j, o;

	sys_eig(&d->sy, re, im);
	rho = fmax(hypot(re[0], im[0]), hypot(re[1], im[1]));
	if (d->lag)
		rho = fmax(rho, 1 / d->l->lag);
	if (d->sh.sine)
		rho = fmax(rho, d->sh.w);
	m = ceil(h * rho / 0.5);
	x->m = m < 1 ? 1 : m > XPK_SUB_MAX ? XPK_SUB_MAX : (int)m;
	x->hs = h / x->m;
	if (x->m > 1)
		mat_exp(M, x->hs, x->Es);
	for (o = 0; o < 3; o++)
		for (j = 0; j < NZ; j++)
			x->c[o][j] = 0;
	x->c[0][IB] = 1;
	x->c[1][IR] = 1;
	/* Ay = u (beta' + r), beta' = (M z)_IB */
	for (j = 0; j < NZ; j++)
		x->c[2][j] = d->u * (M[IB][j] + (j == IR));
	for (o = 0; o < 3; o++)
		for (j = 0; j < NZ; j++) {
			x->g[o][j] = 0;
			for (i = 0; i < NZ; i++)
				x->g[o][j] += x->c[o][i] * M[i][j];
		}
}

/* a . b over the state */
static double
dot(const double a[NZ], const double b[NZ])
{
	return (a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] +
	    a[4] * b[4] + a[5] * b[5]);
}

/* The extremum of output o in the sub-step from z, where its rate changes sign. */
static double
xpk_root(double M[NZ][NZ], const struct xpk *x, int o, const double z[NZ],
    double ra, double rb)
{
	struct xpk_poly q;
	double w[NZ], wn[NZ], f, tau;
	int n, i, j;

	for (i = 0; i < NZ; i++)
		w[i] = z[i];
	for (f = 1, n = 0; n <= XPK_N; n++) {
		q.y[n] = dot(x->c[o], w) / f;
		f *= n + 1;
		for (i = 0; i < NZ; i++)
			for (wn[i] = 0, j = 0; j < NZ; j++)
				wn[i] += M[i][j] * w[j];
		for (i = 0; i < NZ; i++)
			w[i] = wn[i];
	}
	tau = mdl_root(xpk_rate, &q, 0, x->hs, ra, rb);
	return (fabs(xpk_val(&q, tau)));
}

/*
 * Offer the extrema of the three outputs over one step, from state z to
 * zn (the next sample's state), to their peaks.
 */
static void
xpk_step(double M[NZ][NZ], const struct xpk *x, const double z[NZ],
    const double zn[NZ], struct peak pk[3])
{
	double za[NZ], zb[NZ], ra, rb, y;
	int i, j, k, o;

	for (i = 0; i < NZ; i++)
		za[i] = z[i];
	for (k = 0; k < x->m; k++) {
		for (i = 0; i < NZ; i++) {
			if (k == x->m - 1)
				zb[i] = zn[i];
			else
				for (zb[i] = 0, j = 0; j < NZ; j++)
					zb[i] += x->Es[i][j] * za[j];
		}
		for (o = 0; o < 3; o++) {
			ra = dot(x->g[o], za);
			rb = dot(x->g[o], zb);
			if ((ra > 0 && rb < 0) || (ra < 0 && rb > 0)) {
				y = xpk_root(M, x, o, za, ra, rb);
				if (y > pk[o].ext)
					pk[o].ext = y;
			}
			y = fabs(dot(x->c[o], zb));
			if (k < x->m - 1 && y > pk[o].ext)
				pk[o].ext = y;
		}
		for (i = 0; i < NZ; i++)
			za[i] = zb[i];
	}
}

/*
 * The Gauss-Legendre terms of a piece for the steer-angle rear input g:
 * 3 points on each of NSUB equal parts of the step (the law's table is
 * a cubic only between its knots, so its second derivative jumps there
 * and a single rule would lose its order), V[q] = w_q e^{M (h - tau_q)}
 * Bg at the nodes tau[q].
 */
#define NSUB	8
#define NG	(3 * NSUB)

static void
gauss_init(const struct drv *d, double M[NZ][NZ], double h,
    double tau[NG], double V[NG][NZ])
{
	static const double x[3] = { -0.7745966692414834, 0,
				    0.7745966692414834 };
	static const double w[3] = { 5.0 / 18, 8.0 / 18, 5.0 / 18 };
	double E[NZ][NZ], bg[NZ], hs;
	int q, i, j;

	for (i = 0; i < NZ; i++)
		bg[i] = 0;
	if (d->lag)
		bg[IQ] = 1 / d->l->lag;
	else {
		bg[IB] = d->sy.br[0];
		bg[IR] = d->sy.br[1];
	}
	hs = h / NSUB;
	for (q = 0; q < NG; q++) {
		tau[q] = hs * (q / 3 + (1 + x[q % 3]) / 2);
		mat_exp(M, h - tau[q], E);
		for (i = 0; i < NZ; i++) {
			V[q][i] = 0;
			for (j = 0; j < IE; j++)
				V[q][i] += w[q % 3] * hs * E[i][j] * bg[j];
		}
	}
}

/*
 * A steer law's peaks between samples, which the samples alone leave
 * within (w h)^3 of it: the largest sample of output o on a piece
 * (index jb, with both neighbours on it) is driven again from the state
 * zb at its left neighbour, at time t0, over the two steps about it in
 * FINE sub-steps each, with the same quadrature; the largest |y| of
 * those is refined by the parabola through it and its neighbours.
 */
#define FINE	16

struct fine {
	double E[NZ][NZ];	/* e^{M hs}, hs = h / FINE */
	double V[NG][NZ];	/* the quadrature of a sub-step */
	double tau[NG];
	double hs;
};

static void
fine_init(struct drv *d, double M[NZ][NZ], double h, struct fine *f)
{
	f->hs = h / FINE;
	mat_exp(M, f->hs, f->E);
	gauss_init(d, M, f->hs, f->tau, f->V);
}

static double
fine_peak(struct drv *d, const struct fine *f, const double zb[NZ],
    double t0, int o)
{
	struct smp s;
	double z[NZ], zn[NZ], y[2 * FINE + 1], t, g, v, den;
	int j, q, r, c, jm;

	for (r = 0; r < NZ; r++)
		z[r] = zb[r];
	for (jm = 0, j = 0; j <= 2 * FINE; j++) {
		t = t0 + j * f->hs;
		if (j > 0) {
			for (r = 0; r < NZ; r++)
				for (zn[r] = 0, c = 0; c < NZ; c++)
					zn[r] += f->E[r][c] * z[c];
			for (q = 0; q < NG; q++) {
				g = rear_of(d, shape_val(&d->sh, t - f->hs +
				    f->tau[q] - d->delay));
				for (r = 0; r < IE; r++)
					zn[r] += f->V[q][r] * g;
			}
			for (r = 0; r < NZ; r++)
				z[r] = zn[r];
		}
		sample(d, z, t, &s);
		y[j] = fabs(o == 0 ? s.beta : o == 1 ? s.r : s.Ay);
		if (y[j] > y[jm])
			jm = j;
	}
	v = y[jm];
	if (jm > 0 && jm < 2 * FINE) {
		den = y[jm - 1] - 2 * y[jm] + y[jm + 1];
		if (den < 0)
			v = fmax(v, y[jm] - (y[jm + 1] - y[jm - 1]) *
			    (y[jm + 1] - y[jm - 1]) / (8 * den));
	}
	return (v);
}

/* A drive under way: what one piece hands on to the next. */
struct run {
	double zs[2][NZ];	/* two states, swapped every step */
	double *z;		/* the state now, in zs */
	struct path pa;
	struct peak pk[3];	/* of beta, r and Ay */
	size_t i;		/* the sample last written */
};

/* At rest at time 0, before the first sample. */
static void
run_init(struct run *rn)
{
	int i;

	rn->z = rn->zs[0];
	for (i = 0; i < NZ; i++)
		rn->z[i] = 0;
	rn->pa.x = rn->pa.y = rn->pa.th = 0;
	rn->pa.ec = 1;
	rn->pa.es = 0;
	for (i = 0; i < 3; i++) {
		rn->pk[i].prev = rn->pk[i].best = rn->pk[i].ya =
		    rn->pk[i].yb = rn->pk[i].yc = 0;
		rn->pk[i].kprev = 1;
		rn->pk[i].ok = rn->pk[i].want = 0;
		rn->pk[i].ext = -1;
	}
	rn->i = 0;
}

/*
 * Step across the piece [a, b] in equal steps of at most dt, writing the
 * samples from the one just after the knot a (over the last one written,
 * at the same time) to b.
 */
static void
run_piece(struct run *rn, struct drv *d, const struct drive_out *o,
    double a, double b, double dt)
{
	struct smp s;
	struct xpk xp;
	struct fine fn;
	double M[NZ][NZ], E[NZ][NZ], V[NG][NZ], tau[NG];
	double zb[3][NZ], was[3];
	double *z, *zn, *zt, h, t, g, iu, uh6;
	size_t i, j, ns, jb[3];
	int r, q, nf;

	ns = steps(b - a, dt);
	h = (b - a) / ns;
	iu = 1 / d->u;
	uh6 = d->u * h / 6;
	piece_build(d, a, b, M);
	mat_exp(M, h, E);
	if (!d->simple)
		gauss_init(d, M, h, tau, V);
	else
		xpk_init(d, M, h, &xp);
	z = rn->z;
	zn = z == rn->zs[0] ? rn->zs[1] : rn->zs[0];
	i = rn->i;
	shape_basis(&d->sh, a, z + IE);
	/* the values just after the knot */
	sample(d, z, a, &s);
	rn->pa.thd = s.Ay * iu;
	store(o, i, a, &s, z, &rn->pa);
	peaks_push(rn->pk, &s, 1, 0);
	jb[0] = jb[1] = jb[2] = 0;
	for (j = 1; j <= ns; j++) {
		/* the exosystem moves on its own: its rows see only itself */
		for (r = 0; r < IE; r++)
			zn[r] = E[r][0] * z[0] + E[r][1] * z[1] +
			    E[r][2] * z[2] + E[r][3] * z[3] +
			    E[r][4] * z[4] + E[r][5] * z[5];
		for (; r < NZ; r++)
			zn[r] = E[r][4] * z[4] + E[r][5] * z[5];
		if (!d->simple) {
			t = a + (j - 1) * h;
			for (q = 0; q < NG; q++) {
				g = rear_of(d, shape_val(&d->sh,
				    t + tau[q] - d->delay));
				for (r = 0; r < IE; r++)
					zn[r] += V[q][r] * g;
			}
		}
		if (d->simple)
			xpk_step(M, &xp, z, zn, rn->pk);
		zt = z;
		z = zn;
		zn = zt;
		t = j == ns ? b : a + j * h;
		sample(d, z, t, &s);
		path_step(&rn->pa, uh6, h, z[IP] + z[IB], s.Ay * iu);
		store(o, ++i, t, &s, z, &rn->pa);
		for (q = 0; q < 3; q++)
			was[q] = rn->pk[q].best;
		peaks_push(rn->pk, &s, 0, j == ns);
		/* a steer law's new best sample: the state before it, zn */
		for (q = 0; q < 3 && !d->simple; q++) {
			if (rn->pk[q].best == was[q])
				continue;
			jb[q] = j < ns ? j : 0;
			for (r = 0; r < NZ; r++)
				zb[q][r] = zn[r];
		}
	}
	for (nf = 0, q = 0; q < 3; q++) {
		if (jb[q] == 0)
			continue;
		if (nf++ == 0)
			fine_init(d, M, h, &fn);
		g = fine_peak(d, &fn, zb[q], a + (jb[q] - 1) * h, q);
		if (g > rn->pk[q].ext)
			rn->pk[q].ext = g;
	}
	rn->z = z;
	rn->i = i;
}

/* Drive the manoeuvre: see model.h. */
int
drive_run(const struct veh_params *v, const struct law *l, double u,
    double df, const struct drive_man *m, double span, double dt,
    const struct drive_out *o, size_t *np, struct drive_metrics *met,
    const char **why)
{
	struct drv d;
	struct run rn;
	double kt[DRIVE_KNOTS], kL;
	size_t n;
	int nk, p;

	if (law_check_args(v, l, u, df, why) == -1 ||
	    drive_validate(m, why) == -1)
		return (-1);
	if (!span_ok(span, dt)) {
		*why = "the time span must be > 0 and at most 600 s, "
		    "in at most 10^7 steps";
		return (-1);
	}
	n = drive_samples(m, l, df, span, dt);
	if (n > o->cap) {
		*why = "more samples than the arrays hold";
		return (-1);
	}
	if (law_ratio(l, v, u, df, &d.k, &kL, why) == -1)
		return (-1);
	d.v = v;
	d.l = l;
	d.u = u;
	d.df = df;
	d.delay = l->delay;
	shape_init(m, df, &d.sh);
	d.simple = m->shape == DRIVE_STEP ||
	    (law_entry_of(l->kind)->flags & LAW_F_STEER) == 0;
	d.lag = l->lag > 0;
	sys_build(v, l, u, &d.sy);
	run_init(&rn);
	for (p = 0; p < 3; p++)
		rn.pk[p].ext = d.simple ? 0 : -1;
	nk = knots(&d.sh, d.delay, span, kt);
	for (p = 1; p < nk; p++)
		run_piece(&rn, &d, o, kt[p - 1], kt[p], dt);
	*np = n;
	met->x_end = rn.pa.x;
	met->y_end = rn.pa.y;
	met->psi_end = rn.z[IP];
	met->beta_peak = peak_value(&rn.pk[0]);
	met->r_peak = peak_value(&rn.pk[1]);
	met->Ay_peak = peak_value(&rn.pk[2]);
	if (!isfinite(rn.pa.x) || !isfinite(rn.pa.y) || !isfinite(rn.z[IP]) ||
	    !isfinite(met->Ay_peak)) {
		*why = "the response grows without bound: the car is "
		    "unstable at this speed";
		return (-1);
	}
	return (0);
}

/* The tyres at one instant, (2)-(6). */
int
veh_tyres(const struct veh_params *v, double u, double beta, double r,
    double df, double dr, struct veh_tyres *ty, const char **why)
{
	if (veh_validate(v, why) == -1 || veh_validate_speed(u, why) == -1)
		return (-1);
	if (!isfinite(beta) || !isfinite(r) || !isfinite(df) ||
	    !isfinite(dr)) {
		*why = "the state must be finite";
		return (-1);
	}
	ty->vf = beta + v->a * r / u;
	ty->vr = beta - v->b * r / u;
	ty->Fyf = veh_Caf_eff(v) * (df - ty->vf);
	ty->Fyr = veh_Car_eff(v) * (dr - ty->vr);
	ty->wf = df - v->Cf * ty->Fyf;
	ty->wr = dr - v->Cr * ty->Fyr;
	ty->af = ty->Fyf / v->Caf;
	ty->ar = ty->Fyr / v->Car;
	return (0);
}

/* The knots of a manoeuvre, for nl_run(). */
int
drive_knots(const struct drive_man *m, const struct law *l, double df,
    double span, double kt[DRIVE_KNOTS])
{
	struct shape sh;

	shape_init(m, df, &sh);
	return (knots(&sh, l->delay, span, kt));
}

/* The number of steps of a piece, for nl_run(). */
size_t
drive_steps(double len, double dt)
{
	return (steps(len, dt));
}
