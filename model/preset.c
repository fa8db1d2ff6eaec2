/*
 * preset.c -- named vehicles, each with where its numbers come from.
 * Stiffnesses are per axle (both tyres), as in the paper.
 */

#include <stddef.h>

#include "model/model.h"

#define DEG_PER_KN	(MDL_DEG / 1000)	/* deg/kN in rad/N */

/* The table of presets, ending with a NULL name. */
const struct veh_preset veh_presets[] = {
	{ "table1",
	  "the paper's typical vehicle: understeer, K = 2.64 deg/g",
	  "SAE 880643 (Bernard, Vanderploeg, Shannan 1988), Table 1; the paper "
	  "gives no steering compliance, so C_f = C_r = 0",
	  { 1360, 1.113, 1.427, 2500, 61170, 76470, 0, 0 } },
	{ "table1-comp",
	  "Table 1 with lateral-force steering compliance front and rear",
	  "constructed: Table 1 plus compliance steer of 0.25 deg/kN front "
	  "and 0.1 deg/kN rear, magnitudes picked for teaching (not from the "
	  "paper or a measured car); (6a), (6b) turn them into C'af, C'ar",
	  { 1360, 1.113, 1.427, 2500, 61170, 76470,
	    0.25 * DEG_PER_KN, 0.1 * DEG_PER_KN } },
	{ "oversteer",
	  "Table 1 with soft rear tyres: oversteer, u_crit about 35 m/s",
	  "constructed: Table 1 with the rear axle cornering stiffness cut "
	  "from 76470 to 41000 N/rad (as with much softer or under-inflated "
	  "rear tyres), which gives K = -1.15 deg/g; not a measured car",
	  { 1360, 1.113, 1.427, 2500, 61170, 41000, 0, 0 } },
	{ "abe",
	  "the textbook exercise car of M. Abe: understeer, K = 1.68 deg/g",
	  "M. Abe, Vehicle Handling Dynamics, exercise car as used in public "
	  "MATLAB exercise sets: m = 1500 kg, I = 2500 kg m^2, lf = 1.1 m, "
	  "lr = 1.6 m, 55 and 60 kN/rad per tyre, doubled here for the axle",
	  { 1500, 1.1, 1.6, 2500, 110000, 120000, 0, 0 } },
	{ "civic-si",
	  "a 2012 Honda Civic Si from published test-derived data: K = 5.5 deg/g",
	  "kktse.github.io linear single-track series: a = 0.996 m, b = 1.624 m, "
	  "m = 1450 kg, I = 2345 kg m^2, cornering compliances D_f = 9.6, "
	  "D_r = 4.1 deg/g, turned into axle stiffnesses C = W_axle / D (the "
	  "compliance steer is inside D, so C_f = C_r = 0)",
	  { 1450, 0.996, 1.624, 2345, 52623, 75568, 0, 0 } },
	{ NULL, NULL, NULL, { 0, 0, 0, 0, 0, 0, 0, 0 } }
};

/* Are two strings equal?  (The library keeps to <math.h>.) */
static int
same(const char *a, const char *b)
{
	while (*a != '\0' && *a == *b) {
		a++;
		b++;
	}
	return (*a == *b);
}

/* The preset called name, or NULL. */
const struct veh_preset *
veh_preset_find(const char *name)
{
	const struct veh_preset *p;

	if (name == NULL)
		return (NULL);
	for (p = veh_presets; p->name != NULL; p++) {
		if (same(p->name, name))
			return (p);
	}
	return (NULL);
}
