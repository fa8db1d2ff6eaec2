/*
 * num.c -- the one root finder of the model: the Illinois variant of
 * regula falsi on a bracket, which keeps the bracket of bisection and
 * converges superlinearly on the smooth closed forms it is given.
 */

#include <math.h>

#include "model/model_int.h"

/* A root of f in [a, b], given f(a) = fa and f(b) = fb of opposite signs. */
double
mdl_root(mdl_fn f, const void *arg, double a, double b, double fa, double fb)
{
	double c, cprev, fc, tol;
	int i, side;

	if (fa == 0)
		return (a);
	if (fb == 0)
		return (b);
	side = 0;
	c = a;
	for (i = 0; i < 100; i++) {
		cprev = c;
		c = (a * fb - b * fa) / (fb - fa);
		if (!(c > fmin(a, b) && c < fmax(a, b)))
			c = (a + b) / 2;
		tol = 4e-16 * (fabs(a) + fabs(b)) + 1e-300;
		/* Stop when the bracket or the step is down to rounding. */
		if (fabs(b - a) <= tol || (i > 0 && fabs(c - cprev) <= tol))
			break;
		fc = f(c, arg);
		if (fc == 0)
			break;
		if ((fc > 0) == (fb > 0)) {
			b = c;
			fb = fc;
			if (side == -1)
				fa /= 2;
			side = -1;
		} else {
			a = c;
			fa = fc;
			if (side == 1)
				fb /= 2;
			side = 1;
		}
	}
	return (c);
}
