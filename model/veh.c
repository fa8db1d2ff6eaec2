/*
 * veh.c -- the vehicle: validation of its parameters, the derived
 * quantities of the paper (6a, 6b, 11, 42), the state-space form of the
 * equations of motion (7), and the steady turn (8), (9).
 */

#include <math.h>

#include "model/model.h"
#include "model/model_int.h"

/* Is x finite and > 0? */
static int
positive(double x)
{
	return (isfinite(x) && x > 0);
}

/* Check that every parameter is finite and in range. */
int
veh_validate(const struct veh_params *v, const char **why)
{
	if (!positive(v->M))
		*why = "M (mass) must be finite and > 0 kg";
	else if (!positive(v->a))
		*why = "a (cg to front axle) must be finite and > 0 m";
	else if (!positive(v->b))
		*why = "b (cg to rear axle) must be finite and > 0 m";
	else if (!positive(v->I))
		*why = "I (yaw inertia) must be finite and > 0 kg m^2";
	else if (!positive(v->Caf))
		*why = "Caf (front cornering stiffness) must be finite and > 0 N/rad";
	else if (!positive(v->Car))
		*why = "Car (rear cornering stiffness) must be finite and > 0 N/rad";
	else if (!isfinite(v->Cf) || v->Cf < 0)
		*why = "Cf (front steering compliance) must be finite and >= 0 rad/N";
	else if (!isfinite(v->Cr) || v->Cr < 0)
		*why = "Cr (rear steering compliance) must be finite and >= 0 rad/N";
	else
		return (0);
	return (-1);
}

/* Check a forward speed against the low-speed limit. */
int
veh_validate_speed(double u, const char **why)
{
	if (!isfinite(u) || u < MDL_U_MIN) {
		*why = "u (speed) must be finite and >= 1 m/s: the linear model "
		    "does not hold near standstill";
		return (-1);
	}
	return (0);
}

/* Check a front steer amplitude. */
int
veh_validate_steer(double df, const char **why)
{
	if (!isfinite(df) || fabs(df) > MDL_DF_MAX) {
		*why = "front steer must be finite and at most 45 deg either way";
		return (-1);
	}
	return (0);
}

/* The wheelbase L = a + b [m]. */
double
veh_L(const struct veh_params *v)
{
	return (v->a + v->b);
}

/* The static front axle load Wf = M g b / L [N]. */
double
veh_Wf(const struct veh_params *v)
{
	return (v->M * MDL_G * v->b / veh_L(v));
}

/* The static rear axle load Wr = M g a / L [N]. */
double
veh_Wr(const struct veh_params *v)
{
	return (v->M * MDL_G * v->a / veh_L(v));
}

/* (6a) The effective front stiffness C'af = Caf / (1 + Caf C_f) [N/rad]. */
double
veh_Caf_eff(const struct veh_params *v)
{
	return (v->Caf / (1 + v->Caf * v->Cf));
}

/* (6b) The effective rear stiffness C'ar = Car / (1 + Car C_r) [N/rad]. */
double
veh_Car_eff(const struct veh_params *v)
{
	return (v->Car / (1 + v->Car * v->Cr));
}

/* (11) The understeer gradient K = Wf/C'af - Wr/C'ar [rad per g]. */
double
veh_K(const struct veh_params *v)
{
	return (veh_Wf(v) / veh_Caf_eff(v) - veh_Wr(v) / veh_Car_eff(v));
}

/* (42) Q = b C'ar / (a C'af) [-]. */
double
veh_Q(const struct veh_params *v)
{
	return (v->b * veh_Car_eff(v) / (v->a * veh_Caf_eff(v)));
}

/*
 * Write (7) as x' = A x + bf delta_f + br delta_r at speed u, with the
 * yaw-rate feedback delta_r += kr r folded into the r column of A.
 */
void
sys_build(const struct veh_params *v, const struct law *l, double u,
    struct sys *sy)
{
	double	c1, c2, mu;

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
	double	q;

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
	double	b0, b1, s0, s1;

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
	double	u, c1, c2, x[2], dr;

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
		*why = "unstable at this speed (at or above u_crit): no steady turn";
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

/* Closed-form steady turn for steer df at speed u, (8), (9), (28). */
int
veh_steady(const struct veh_params *v, const struct law *l, double u,
    double df, struct veh_steady *st, const char **why)
{
	struct sys	sy;
	double		k, kL;

	if (law_check_args(v, l, u, df, why) == -1)
		return (-1);
	if (law_ratio(l, v, u, df, &k, &kL, why) == -1)
		return (-1);
	sys_build(v, l, u, &sy);
	return (steady_sys(v, l, &sy, k, df, st, why));
}
