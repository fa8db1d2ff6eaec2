/*
 * freq.c -- the frequency response of (7) with the law's rear path, and
 * the phase-lag law built on it.  Complex numbers are kept as pairs
 * (re, im) so that the library needs nothing beyond <math.h>.
 */

#include <math.h>

#include "model/model.h"
#include "model/model_int.h"

/* z = a b */
static void
cmul(const double a[2], const double b[2], double z[2])
{
	double	re;

	re = a[0] * b[0] - a[1] * b[1];
	z[1] = a[0] * b[1] + a[1] * b[0];
	z[0] = re;
}

/* z = a / b */
static void
cdiv(const double a[2], const double b[2], double z[2])
{
	double	d, re;

	d = b[0] * b[0] + b[1] * b[1];
	re = (a[0] * b[0] + a[1] * b[1]) / d;
	z[1] = (a[1] * b[0] - a[0] * b[1]) / d;
	z[0] = re;
}

/*
 * beta and r per unit delta_f at angular frequency w for ratio k:
 * (jw I - A)^-1 (bf + k D(jw) br), D the rear path's delay and lag.
 */
void
freq_sys(const struct sys *sy, const struct law *l, double k, double w,
    double beta[2], double r[2])
{
	double	D[2], lagc[2], one[2], B0[2], B1[2], m00[2], m11[2], det[2];
	double	t1[2], t2[2], a01[2], a10[2];

	/* D(jw) = e^{-jw delay} / (1 + jw lag) */
	D[0] = cos(w * l->delay);
	D[1] = -sin(w * l->delay);
	lagc[0] = 1;
	lagc[1] = w * l->lag;
	cdiv(D, lagc, D);
	one[0] = k * D[0];
	one[1] = k * D[1];
	B0[0] = sy->bf[0] + one[0] * sy->br[0];
	B0[1] = one[1] * sy->br[0];
	B1[0] = sy->bf[1] + one[0] * sy->br[1];
	B1[1] = one[1] * sy->br[1];
	m00[0] = -sy->A[0][0];
	m00[1] = w;
	m11[0] = -sy->A[1][1];
	m11[1] = w;
	cmul(m00, m11, det);
	det[0] -= sy->A[0][1] * sy->A[1][0];
	a01[0] = sy->A[0][1];
	a10[0] = sy->A[1][0];
	a01[1] = a10[1] = 0;
	/* beta = ((jw - A11) B0 + A01 B1) / det */
	cmul(m11, B0, t1);
	cmul(a01, B1, t2);
	t1[0] += t2[0];
	t1[1] += t2[1];
	cdiv(t1, det, beta);
	/* r = (A10 B0 + (jw - A00) B1) / det */
	cmul(a10, B0, t1);
	cmul(m00, B1, t2);
	t1[0] += t2[0];
	t1[1] += t2[1];
	cdiv(t1, det, r);
}

/* Gain and phase of (7) with the law's rear path, at frequency f [Hz]. */
int
freq_at(const struct veh_params *v, const struct law *l, double u,
    double df, double f, struct freq_point *fp, const char **why)
{
	struct sys	sy;
	double		k, kL, w, beta[2], r[2], ay[2];

	if (law_check_args(v, l, u, df, why) == -1)
		return (-1);
	if (!isfinite(f) || f <= 0 || f > 1000) {
		*why = "frequency must be > 0 and at most 1000 Hz";
		return (-1);
	}
	if (law_ratio(l, v, u, df, &k, &kL, why) == -1)
		return (-1);
	sys_build(v, l, u, &sy);
	w = 2 * MDL_PI * f;
	freq_sys(&sy, l, k, w, beta, r);
	ay[0] = u * (r[0] - w * beta[1]);
	ay[1] = u * (r[1] + w * beta[0]);
	fp->f = f;
	fp->beta_gain = hypot(beta[0], beta[1]);
	fp->beta_phase = atan2(beta[1], beta[0]);
	fp->r_gain = hypot(r[0], r[1]);
	fp->r_phase = atan2(r[1], r[0]);
	fp->ay_gain = hypot(ay[0], ay[1]);
	fp->ay_phase = atan2(ay[1], ay[0]);
	return (0);
}

/*
 * The phase-lag law at the speed of sy: the k in [LAW_PHASE_KMIN,
 * LAW_PHASE_KMAX] for which r and Ay = u (jw beta + r) have the same
 * phase at f_eq.  Ay / r = u (1 + jw beta / r) is then real and
 * positive: Re(beta conj r) = 0 with Re(Ay conj r) > 0.  beta and r are
 * linear in k, so g(k) = Re(beta conj r) is a quadratic whose roots are
 * found exactly; of two admissible roots the smaller |k| is taken.
 */
int
law_phase_k(const struct law *l, const struct sys *sy, double *k,
    const char **why)
{
	double	w, b0[2], r0[2], b1[2], r1[2], c0, c1, c2, disc, q, root[2];
	double	best, bt[2], rt[2], re;
	int	i, nroot, found;

	w = 2 * MDL_PI * (l->f_eq > 0 ? l->f_eq : MDL_F_EQ);
	freq_sys(sy, l, 0, w, b0, r0);
	freq_sys(sy, l, 1, w, b1, r1);
	b1[0] -= b0[0];
	b1[1] -= b0[1];
	r1[0] -= r0[0];
	r1[1] -= r0[1];
	c0 = b0[0] * r0[0] + b0[1] * r0[1];
	c1 = b0[0] * r1[0] + b0[1] * r1[1] + b1[0] * r0[0] + b1[1] * r0[1];
	c2 = b1[0] * r1[0] + b1[1] * r1[1];
	nroot = 0;
	if (fabs(c2) <= 1e-14 * (fabs(c1) + fabs(c0))) {
		if (c1 != 0)
			root[nroot++] = -c0 / c1;
	} else {
		disc = c1 * c1 - 4 * c2 * c0;
		if (disc >= 0) {
			q = -(c1 + (c1 >= 0 ? 1 : -1) * sqrt(disc)) / 2;
			root[nroot++] = q / c2;
			if (q != 0)
				root[nroot++] = c0 / q;
		}
	}
	found = 0;
	best = 0;
	for (i = 0; i < nroot; i++) {
		if (!(root[i] >= LAW_PHASE_KMIN && root[i] <= LAW_PHASE_KMAX))
			continue;
		bt[0] = b0[0] + root[i] * b1[0];
		bt[1] = b0[1] + root[i] * b1[1];
		rt[0] = r0[0] + root[i] * r1[0];
		rt[1] = r0[1] + root[i] * r1[1];
		/* Re(Ay conj r) / u = |r|^2 - w Im(beta conj r) */
		re = rt[0] * rt[0] + rt[1] * rt[1] -
		    w * (bt[1] * rt[0] - bt[0] * rt[1]);
		if (!(re > 0))
			continue;
		if (!found || fabs(root[i]) < fabs(best))
			best = root[i];
		found = 1;
	}
	if (!found) {
		*why = "phase law: no k in [-1, 1] makes the phase lags of r "
		    "and Ay equal at f_eq at this speed";
		return (-1);
	}
	*k = best;
	return (0);
}
