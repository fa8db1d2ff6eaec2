/*
 * fixture.h -- what the model's unit tests share: the car of the paper's
 * Table 1 written out (not read from the presets, which are checked
 * against it), a preset by name, a law of one kind with its ratio set,
 * and REFUSED.
 */

#ifndef STEERLAB_TESTS_FIXTURE_H
#define STEERLAB_TESTS_FIXTURE_H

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

#endif /* STEERLAB_TESTS_FIXTURE_H */
