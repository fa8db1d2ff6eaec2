/*
 * num.c -- the one root finder of the model: the Illinois variant of
 * regula falsi on a bracket, which keeps the bracket of bisection and
 * converges superlinearly on the smooth closed forms it is given; and
 * the one peak finder, a golden section, that refines a maximum seen
 * between samples of an integration on its dense output.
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

/*
 * The largest value of f on [lo, hi] by steps of golden section, for
 * f with one maximum there: its argument, and the value in *vmax.  Each
 * step narrows the bracket by 0.618 at the cost of one value of f.
 */
double
mdl_golden(mdl_fn f, const void *arg, double lo, double hi, int steps,
    double *vmax)
{
	double g, p, q, fp, fq;
	int k;

	g = (sqrt(5.0) - 1) / 2;
	p = hi - g * (hi - lo);
	q = lo + g * (hi - lo);
	fp = f(p, arg);
	fq = f(q, arg);
	for (k = 0; k < steps; k++) {
		if (fp > fq) {
			hi = q;
			q = p;
			fq = fp;
			p = hi - g * (hi - lo);
			fp = f(p, arg);
		} else {
			lo = p;
			p = q;
			fp = fq;
			q = lo + g * (hi - lo);
			fq = f(q, arg);
		}
	}
	*vmax = fmax(fp, fq);
	return (fp > fq ? p : q);
}
