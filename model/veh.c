/*
 * veh.c -- the vehicle: validation of its parameters, the derived
 * quantities of the paper (6a, 6b, 11, 42).  It calls no other file of
 * the model: the state-space form (7) built on it is sys.c's.
 */

#include <math.h>

#include "model/model.h"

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

/*
 * (11) The understeer gradient K = Wf/C'af - Wr/C'ar [rad per g].  A
 * car whose two terms agree to within rounding (a C'af = b C'ar: the
 * M = 1400, a = 1, b = 1.5, Caf = 60000, Car = 40000 car) is exactly
 * neutral: the difference left by rounding, some 1e-17 rad per g, would
 * otherwise read as a faint oversteer with u_crit near 1e9 m/s.  The
 * tolerance, 1e-14 of the terms, is some 50 units in the last place.
 */
double
veh_K(const struct veh_params *v)
{
	double f, r;

	f = veh_Wf(v) / veh_Caf_eff(v);
	r = veh_Wr(v) / veh_Car_eff(v);
	return (fabs(f - r) <= 1e-14 * (f + r) ? 0 : f - r);
}

/*
 * (17) At constant speed u, L/R = L Ay / u^2, so L/R grows by g L / u^2
 * per g of lateral acceleration [rad per g]: what a constant-speed test
 * subtracts from its steer slope to get K.
 */
double
veh_LR_slope(const struct veh_params *v, double u)
{
	return (MDL_G * veh_L(v) / (u * u));
}

/* (42) Q = b C'ar / (a C'af) [-]. */
double
veh_Q(const struct veh_params *v)
{
	return (v->b * veh_Car_eff(v) / (v->a * veh_Caf_eff(v)));
}

/*
 * The static margin: how far the neutral-steer point lies behind the cg,
 * over the wheelbase [-].  A side force at the neutral-steer point, x_n
 * = L C'ar / (C'af + C'ar) behind the front axle, turns the car neither
 * way; SM = (x_n - a) / L = (b C'ar - a C'af) / ((C'af + C'ar) L), and
 * since K = M g (b C'ar - a C'af) / (L C'af C'ar), (11),
 *	SM = K C'af C'ar / (M g (C'af + C'ar)):
 * positive for an understeering car, of K's sign always (and exactly 0
 * where K is).
 */
double
veh_SM(const struct veh_params *v)
{
	double c1, c2;

	if (veh_K(v) == 0)
		return (0);
	c1 = veh_Caf_eff(v);
	c2 = veh_Car_eff(v);
	return ((v->b * c2 - v->a * c1) / ((c1 + c2) * veh_L(v)));
}
