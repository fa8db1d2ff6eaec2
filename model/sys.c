/*
 * sys.c -- the equations of motion (7) in state-space form for one
 * vehicle, law and speed, and what follows from the state matrix alone:
 * stability and eigenvalues, the steady state -A^-1 B and the steady
 * turn (8), (9), the frequency response (jw I - A)^-1 B, and the speed
 * at which the closed loop loses stability.  It reads the law's
 * settings (feedback gain, delay, lag) but calls no law function, so the
 * laws may be built on it.  Complex numbers are kept as pairs (re, im)
 * so that the library needs nothing beyond <math.h>.
 */

#include <math.h>

#include "model/model.h"
#include "model/model_int.h"

/*
 * Write (7) as x' = A x + bf delta_f + br delta_r at speed u, with the
 * yaw-rate feedback delta_r += kr r folded into the r column of A.
 */
void
sys_build(const struct veh_params *v, const struct law *l, double u,
    struct sys *sy)
{
	double c1, c2, mu;

	c1 = veh_Caf_eff(v);
	c2 = veh_Car_eff(v);
	mu = v->M * u;
	sy->u = u;
	sy->A[0][0] = -(c1 + c2) / mu;
	sy->A[0][1] = -1 - (v->a * c1 - v->b * c2) / (mu * u);
	sy->A[1][0] = -(v->a * c1 - v->b * c2) / v->I;
	sy->A[1][1] = -(v->a * v->a * c1 + v->b * v->b * c2) / (v->I * u);
	sy->bf[0] = c1 / mu;
	sy->bf[1] = v->a * c1 / v->I;
	sy->br[0] = c2 / mu;
	sy->br[1] = -v->b * c2 / v->I;
	if (l != NULL && l->kr != 0) {
		sy->A[0][1] += sy->br[0] * l->kr;
		sy->A[1][1] += sy->br[1] * l->kr;
	}
	sy->s = (sy->A[0][0] + sy->A[1][1]) / 2;
	sy->det = sy->A[0][0] * sy->A[1][1] - sy->A[0][1] * sy->A[1][0];
	sy->p = sy->s * sy->s - sy->det;
}

/* Are both eigenvalues in the open left half plane? */
int
sys_stable(const struct sys *sy)
{
	return (sy->s < 0 && sy->det > 0);
}

/* The eigenvalues of A, the larger real part (or +imaginary) first. */
void
sys_eig(const struct sys *sy, double re[2], double im[2])
{
	double q;

	if (sy->p >= 0) {
		q = sqrt(sy->p);
		/* The smaller root from the product, without cancellation. */
		if (sy->s < 0) {
			re[1] = sy->s - q;
			re[0] = sy->det / re[1];
		} else {
			re[0] = sy->s + q;
			re[1] = re[0] != 0 ? sy->det / re[0] : sy->s - q;
		}
		im[0] = im[1] = 0;
	} else {
		q = sqrt(-sy->p);
		re[0] = re[1] = sy->s;
		im[0] = q;
		im[1] = -q;
	}
}

/*
 * The natural frequency and damping ratio of A, from its characteristic
 * polynomial s^2 - tr A s + det A = s^2 + 2 zeta wn s + wn^2: wn =
 * sqrt(det A), zeta = -(tr A / 2) / wn wherever det A > 0, the poles a
 * complex pair or two real ones of one sign.  An unstable pair has zeta
 * < 0 (complex, growing oscillation: -1 < zeta < 0; two real poles
 * right of 0: zeta <= -1).  Where det A <= 0 a real pole lies at or
 * right of 0 with the other left of it, and the polynomial has no such
 * form.
 */
void
sys_wn_zeta(const struct sys *sy, struct mdl_opt *wn, struct mdl_opt *zeta)
{
	if (sy->det > 0) {
		wn->value = sqrt(sy->det);
		zeta->value = -sy->s / wn->value;
		wn->none = zeta->none = NULL;
		return;
	}
	wn->value = zeta->value = 0;
	wn->none = "a real pole at or right of 0 (det A <= 0): no natural "
	    "frequency";
	zeta->none = "a real pole at or right of 0 (det A <= 0): no damping "
	    "ratio";
}

/*
 * A sum that cancels to within round-off of the size of its terms is
 * zero: the zero-sideslip law makes beta_ss vanish exactly in theory, and
 * a residue of 1e-16 would otherwise be shown and divided by.
 */
static double
snap(double sum, double size)
{
	return (fabs(sum) <= 1e-12 * size ? 0 : sum);
}

/* The steady state x = -A^-1 (bf df + br dr); -1 if A is singular. */
int
sys_steady(const struct sys *sy, double df, double dr, double x[2])
{
	double b0, b1, s0, s1;

	if (sy->det == 0)
		return (-1);
	b0 = sy->bf[0] * df + sy->br[0] * dr;
	b1 = sy->bf[1] * df + sy->br[1] * dr;
	/* |b| of each row, to tell a true zero (zero sideslip) from round-off */
	s0 = fabs(sy->bf[0] * df) + fabs(sy->br[0] * dr);
	s1 = fabs(sy->bf[1] * df) + fabs(sy->br[1] * dr);
	x[0] = -snap(sy->A[1][1] * b0 - sy->A[0][1] * b1,
	    fabs(sy->A[1][1]) * s0 + fabs(sy->A[0][1]) * s1) / sy->det;
	x[1] = -snap(-sy->A[1][0] * b0 + sy->A[0][0] * b1,
	    fabs(sy->A[1][0]) * s0 + fabs(sy->A[0][0]) * s1) / sy->det;
	return (0);
}

/* The steady turn for a prepared system and ratio k (see veh_steady). */
int
steady_sys(const struct veh_params *v, const struct law *l,
    const struct sys *sy, double k, double df, struct veh_steady *st,
    const char **why)
{
	double u, c1, c2, x[2], dr;

	u = sy->u;
	if (df == 0) {
		*why = "no front steer: the car runs straight, no turn";
		return (-1);
	}
	if (fabs(1 - k) < 1e-12) {
		*why = "k = 1: rear steer equals front steer, the car crabs "
		    "sideways without yawing (no steady turn)";
		return (-1);
	}
	if (!sys_stable(sy)) {
		/* with feedback u_crit is where stability is first lost */
		*why = l->kr == 0 ? "unstable at this speed (at or above "
		    "u_crit): no steady turn" : "the closed loop is unstable "
		    "at this speed: no steady turn";
		return (-1);
	}
	st->k = k;
	if (l->kr == 0) {
		c1 = veh_Caf_eff(v);
		c2 = veh_Car_eff(v);
		dr = k * df;
		/* (8) r/u = (df - dr) / (L + (u^2/g) K), (9) Ay = u r */
		st->r = u * (df - dr) / (veh_L(v) + u * u / MDL_G * veh_K(v));
		/* (7a) at rest: (C'af + C'ar) beta + (u M + (a C'af - b C'ar)/u) r = C'af df + C'ar dr */
		st->beta = snap(c1 * df + c2 * dr - (u * v->M + (v->a * c1 -
		    v->b * c2) / u) * st->r, fabs(c1 * df) + fabs(c2 * dr) +
		    fabs((u * v->M + (v->a * c1 - v->b * c2) / u) * st->r)) /
		    (c1 + c2);
	} else {
		sys_steady(sy, df, k * df, x);
		st->beta = x[0];
		st->r = x[1];
		dr = k * df + l->kr * st->r;
	}
	st->dr = dr;
	st->Ay = u * st->r;
	if (st->r == 0) {
		*why = "no steady yaw: the car does not turn";
		return (-1);
	}
	st->R = u / st->r;
	return (0);
}

/* z = a b */
static void
cmul(const double a[2], const double b[2], double z[2])
{
	double re;

	re = a[0] * b[0] - a[1] * b[1];
	z[1] = a[0] * b[1] + a[1] * b[0];
	z[0] = re;
}

/* z = a / b */
static void
cdiv(const double a[2], const double b[2], double z[2])
{
	double d, re;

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
	double D[2], lagc[2], one[2], B0[2], B1[2], m00[2], m11[2], det[2];
	double t1[2], t2[2], a01[2], a10[2];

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

/* The closed-loop stability limit with feedback, or (35). */
void
ucrit_sys(const struct veh_params *v, const struct law *l,
    struct mdl_opt *o)
{
	struct sys sy;
	double K, lo, hi, mid;
	int i;

	o->value = 0;
	o->none = NULL;
	if (l->kr == 0) {
		K = veh_K(v);
		if (K > 0)
			o->none = "understeer (K > 0): stable at every speed";
		else if (K == 0)
			o->none = "neutral steer: stable at every speed";
		else
			o->value = sqrt(-MDL_G * veh_L(v) / K);	/* (35) */
		return;
	}
	sys_build(v, l, MDL_U_MIN, &sy);
	if (!sys_stable(&sy)) {
		o->none = "the closed loop is unstable already at 1 m/s";
		return;
	}
	for (lo = MDL_U_MIN; lo < MDL_U_SEARCH; lo = hi) {
		hi = fmin(lo + 1, MDL_U_SEARCH);
		sys_build(v, l, hi, &sy);
		if (!sys_stable(&sy)) {
			for (i = 0; i < 60; i++) {
				mid = (lo + hi) / 2;
				sys_build(v, l, mid, &sy);
				if (sys_stable(&sy))
					lo = mid;
				else
					hi = mid;
			}
			o->value = (lo + hi) / 2;
			return;
		}
	}
	o->none = "the closed loop is stable at every speed up to 150 m/s";
}
