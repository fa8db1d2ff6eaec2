/*
 * ode.c -- the model's one integrator for equations with no closed
 * form: the Dormand-Prince 5(4) pair (seven stages, the last the first
 * of the next step), the step controlled on the embedded fourth-order
 * error, and the continuous extension of Hairer, Norsett and Wanner
 * (Solving ODEs I, II.6), so that samples and peaks between steps cost
 * no extra derivatives.
 */

#include <math.h>

#include "model/model_int.h"

/* The tableau. */
static const double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
static const double a21 = 1.0 / 5;
static const double a31 = 3.0 / 40, a32 = 9.0 / 40;
static const double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
static const double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187,
    a53 = 64448.0 / 6561, a54 = -212.0 / 729;
static const double a61 = 9017.0 / 3168, a62 = -355.0 / 33,
    a63 = 46732.0 / 5247, a64 = 49.0 / 176, a65 = -5103.0 / 18656;
static const double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192,
    a75 = -2187.0 / 6784, a76 = 11.0 / 84;
/* the fifth-order weights less the fourth-order ones */
static const double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920,
    e5 = -17253.0 / 339200, e6 = 22.0 / 525, e7 = -1.0 / 40;
/* the dense output */
static const double d1 = -12715105075.0 / 11282082432.0,
    d3 = 87487479700.0 / 32700410799.0, d4 = -10690763975.0 / 1880347072.0,
    d5 = 701980252875.0 / 199316789632.0, d6 = -1453857185.0 / 822651844.0,
    d7 = 69997945.0 / 29380423.0;

/* Start at t with state x. */
void
ode_start(struct ode_dp *o, ode_fn f, const void *arg, int n, double rtol,
    const double *atol, double t, const double *x)
{
	int i;

	o->f = f;
	o->arg = arg;
	o->n = n;
	o->rtol = rtol;
	o->atol = atol;
	o->t = o->t0 = t;
	o->h = 0;
	for (i = 0; i < n; i++)
		o->x[i] = x[i];
	f(t, o->x, o->dx, arg);
	o->nf = 1;
}

/* One step, retried with smaller h until accepted. */
int
ode_step(struct ode_dp *o, double tend, double *hp, double hmin)
{
	double k2[ODE_NMAX], k3[ODE_NMAX], k4[ODE_NMAX], k5[ODE_NMAX];
	double k6[ODE_NMAX], k7[ODE_NMAX], y[ODE_NMAX], x1[ODE_NMAX];
	double *k1 = o->dx, h, t, err, e, sc, fac, dy;
	int i, n = o->n, last;

	t = o->t;
	h = *hp;
	for (;;) {
		last = 0;
		if (h >= (tend - t) * (1 - 1e-12)) {
			h = tend - t;
			last = 1;
		}
		if (!(h >= hmin) && !last)
			return (-1);
		for (i = 0; i < n; i++)
			y[i] = o->x[i] + h * a21 * k1[i];
		o->f(t + c2 * h, y, k2, o->arg);
		for (i = 0; i < n; i++)
			y[i] = o->x[i] + h * (a31 * k1[i] + a32 * k2[i]);
		o->f(t + c3 * h, y, k3, o->arg);
		for (i = 0; i < n; i++)
			y[i] = o->x[i] + h * (a41 * k1[i] + a42 * k2[i] +
			    a43 * k3[i]);
		o->f(t + c4 * h, y, k4, o->arg);
		for (i = 0; i < n; i++)
			y[i] = o->x[i] + h * (a51 * k1[i] + a52 * k2[i] +
			    a53 * k3[i] + a54 * k4[i]);
		o->f(t + c5 * h, y, k5, o->arg);
		for (i = 0; i < n; i++)
			y[i] = o->x[i] + h * (a61 * k1[i] + a62 * k2[i] +
			    a63 * k3[i] + a64 * k4[i] + a65 * k5[i]);
		o->f(t + h, y, k6, o->arg);
		for (i = 0; i < n; i++)
			x1[i] = o->x[i] + h * (a71 * k1[i] + a73 * k3[i] +
			    a74 * k4[i] + a75 * k5[i] + a76 * k6[i]);
		o->f(t + h, x1, k7, o->arg);
		o->nf += 6;
		/* the largest error against each component's tolerance */
		err = 0;
		for (i = 0; i < n; i++) {
			e = h * (e1 * k1[i] + e3 * k3[i] + e4 * k4[i] +
			    e5 * k5[i] + e6 * k6[i] + e7 * k7[i]);
			sc = o->atol[i] + o->rtol * fmax(fabs(o->x[i]),
			    fabs(x1[i]));
			e = fabs(e) / sc;
			if (!(e <= err))
				err = e;
			if (isnan(err))
				break;
		}
		if (!isfinite(err)) {
			if (!(h > hmin))
				return (-1);
			h /= 10;
			continue;
		}
		fac = err == 0 ? 5 : 0.9 * pow(err, -0.2);
		fac = fmin(5, fmax(0.2, fac));
		if (err <= 1)
			break;
		if (last && h < hmin)
			return (-1);
		h *= fmin(1, fac);
	}
	for (i = 0; i < n; i++) {
		dy = x1[i] - o->x[i];
		o->rc[0][i] = o->x[i];
		o->rc[1][i] = dy;
		o->rc[2][i] = h * k1[i] - dy;
		o->rc[3][i] = dy - h * k7[i] - o->rc[2][i];
		o->rc[4][i] = h * (d1 * k1[i] + d3 * k3[i] + d4 * k4[i] +
		    d5 * k5[i] + d6 * k6[i] + d7 * k7[i]);
		o->x[i] = x1[i];
		o->dx[i] = k7[i];
	}
	o->t0 = t;
	o->h = h;
	o->t = last ? tend : t + h;
	/* a step cut short to land on tend says little of the next */
	*hp = last && fac > 1 ? fmax(*hp, h) : h * fac;
	return (0);
}

/* The dense output at t in the last step. */
void
ode_dense(const struct ode_dp *o, double t, double *x)
{
	double th, th1;
	int i;

	th = o->h > 0 ? (t - o->t0) / o->h : 0;
	th1 = 1 - th;
	for (i = 0; i < o->n; i++)
		x[i] = o->rc[0][i] + th * (o->rc[1][i] + th1 * (o->rc[2][i] +
		    th * (o->rc[3][i] + th1 * o->rc[4][i])));
}
