/*
 * locus.c -- the poles against speed: the eigenvalues of (7) with the
 * yaw-rate feedback folded in, and the lag's pole where the rear path has
 * one, at one speed or at evenly spaced speeds (the root locus).  A
 * feed-forward law (its k, its delay) moves no pole: only the feedback
 * does, and the lag adds one of its own that does not move with speed.
 */

#include <math.h>

#include "model/model.h"
#include "model/model_int.h"

/* The poles at speed u. */
int
mdl_poles(const struct veh_params *v, const struct law *l, double u,
    struct mdl_poles *po, const char **why)
{
	struct sys sy;

	if (veh_validate(v, why) == -1 || veh_validate_speed(u, why) == -1 ||
	    law_validate(l, why) == -1)
		return (-1);
	sys_build(v, l, u, &sy);
	po->u = u;
	sys_eig(&sy, po->re, po->im);
	sys_wn_zeta(&sy, &po->wn, &po->zeta);
	po->stable = sys_stable(&sy);
	po->n = 2;
	if (l->lag > 0) {
		po->re[2] = -1 / l->lag;	/* k / (1 + lag s) */
		po->im[2] = 0;
		po->n = 3;
	}
	return (0);
}

/* The poles at n speeds from u0 to u1. */
int
mdl_locus(const struct veh_params *v, const struct law *l, double u0,
    double u1, int n, struct mdl_poles *out, const char **why)
{
	int i;

	if (veh_validate_speed(u0, why) == -1 ||
	    veh_validate_speed(u1, why) == -1)
		return (-1);
	if (!(u1 > u0)) {
		*why = "the last speed must be above the first";
		return (-1);
	}
	if (n < 2 || n > LOCUS_MAX) {
		*why = "the number of speeds must be 2 to 1000";
		return (-1);
	}
	for (i = 0; i < n; i++)
		if (mdl_poles(v, l, i == n - 1 ? u1 : u0 + (u1 - u0) * i /
		    (n - 1), &out[i], why) == -1)
			return (-1);
	return (0);
}
