/*
 * fixture.h -- what the model's unit tests share: the car of the paper's
 * Table 1 written out (not read from the presets, which are checked
 * against it), a preset by name, a law of one kind with its ratio set,
 * a tyre of one kind, the Fiala force and its slip with compliance
 * written out again for the tests' own integrations, and REFUSED.
 */

#ifndef STEERLAB_TESTS_FIXTURE_H
#define STEERLAB_TESTS_FIXTURE_H

#include <math.h>
#include <stdio.h>

#include "model/model.h"

/* Check that a call is refused; the message is formatted after the call. */
#define REFUSED(call, ...) do {						\
	int refused_ = (call) == -1;				\
	tap_ok(refused_, __VA_ARGS__);					\
} while (0)

static const struct veh_params T1 = {
	1360, 1.113, 1.427, 2500, 61170, 76470, 0, 0
};

/* A law of a kind with k set. */
static inline struct law
mklaw(enum law_kind kind, double k)
{
	struct law l;

	law_init(&l, kind);
	l.k = k;
	return (l);
}

/* The preset's parameters, or Table 1 if it is missing (and say so). */
static inline struct veh_params
preset(const char *name)
{
	const struct veh_preset *p;

	p = veh_preset_find(name);
	if (p == NULL) {
		printf("# preset %s missing\n", name);
		return (T1);
	}
	return (p->p);
}

/* A tyre of a kind with its friction coefficients. */
static inline struct tyre
mktyre(enum tyre_kind kind, double mu_f, double mu_r)
{
	struct tyre ty;

	ty.kind = kind;
	ty.mu_f = mu_f;
	ty.mu_r = mu_r;
	return (ty);
}

/* |Fy| = mu W (1 - (1 - |alpha| / alpha_sl)^3), opposite to alpha. */
static inline double
ref_force(double C, double W, double mu, double al)
{
	double asl, x, f;

	asl = 3 * mu * W / C;
	x = fabs(al) / asl;
	f = x >= 1 ? mu * W : mu * W * (1 - (1 - x) * (1 - x) * (1 - x));
	return (al > 0 ? -f : al < 0 ? f : 0);
}

/* alpha = x + cc F(alpha) by bisection to rounding; *fy its force. */
static inline double
ref_slip(double C, double W, double mu, double cc, double x, double *fy)
{
	double lo, hi, m;
	int i;

	lo = x - cc * mu * W - 1e-9;
	hi = x + cc * mu * W + 1e-9;
	for (i = 0; i < 200 && hi - lo > 0; i++) {
		m = (lo + hi) / 2;
		if (m == lo || m == hi)
			break;
		if (m - cc * ref_force(C, W, mu, m) - x > 0)
			hi = m;
		else
			lo = m;
	}
	m = (lo + hi) / 2;
	*fy = ref_force(C, W, mu, m);
	return (m);
}

#endif /* STEERLAB_TESTS_FIXTURE_H */
