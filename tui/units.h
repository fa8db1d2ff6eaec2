/*
 * units.h -- strict number parsing and the units accepted on input.
 *
 * Every number a person types goes through units_number(): plain decimal
 * notation only, independent of the locale, finite, neither overflowing
 * nor underflowing.  A unit word converts the number to SI; each unit
 * belongs to one dimension, so "set u 3 kg" is refused by name.
 */

#ifndef STEERLAB_UNITS_H
#define STEERLAB_UNITS_H

#include <stddef.h>

enum unit_dim {
	UNIT_NONE,		/* a pure number */
	UNIT_MASS,		/* kg */
	UNIT_LENGTH,		/* m */
	UNIT_INERTIA,		/* kg m^2 */
	UNIT_STIFFNESS,		/* N/rad */
	UNIT_COMPLIANCE,	/* rad/N */
	UNIT_SPEED,		/* m/s */
	UNIT_ANGLE,		/* rad */
	UNIT_TIME,		/* s */
	UNIT_FREQ,		/* Hz */
	UNIT_RATE,		/* rad/s: yaw rate, an eigenvalue */
	UNIT_ACCEL,		/* m/s^2 */
	UNIT_GRADIENT,		/* rad/g: an understeer gradient, a test slope */
	UNIT_FORCE,		/* N: a tyre's side force */
	UNIT_ANGACCEL,		/* rad/s^2: a yaw acceleration */
	UNIT_CURVATURE		/* 1/m: the curvature 1/R of a turn */
};

struct unit {
	const char *name;	/* as typed and shown: "km/h" */
	enum unit_dim dim;
	double si;	/* the SI value of one of this unit */
};

/*
 * Parse s as a decimal number: optional sign, digits with an optional
 * point, optional exponent.  Refuses empty text, trailing characters,
 * nan, inf, hexadecimal, and values that overflow or underflow a double
 * (including to a denormal).  Returns 0, or -1 with *why a short static
 * reason ("junk after the number").
 */
int units_number(const char *s, double *v, const char **why);
/*
 * The length of the number at the start of s by units_number()'s grammar,
 * or 0 with *why saying why there is none ("not a number", "hexadecimal
 * numbers are not accepted"): for parsers that meet numbers inside longer
 * text (lesson expressions).  Copy that many bytes and give them to
 * units_number() for the value; what follows is the caller's ("2e"
 * spans "2").
 */
size_t units_number_span(const char *s, const char **why);

/* The SI unit of dim as written in save files ("kg m^2"; "-" for none). */
const char *units_si(enum unit_dim dim);
/* The unit called name (case-insensitive) of dimension dim, or NULL. */
const struct unit *units_find(enum unit_dim dim, const char *name);
/* The i-th unit of the table, or NULL past the end (for completion). */
const struct unit *units_at(int i);
/* The units of dim as an allocated list: "m/s, km/h, mph". */
char *units_list(enum unit_dim dim);

#endif /* STEERLAB_UNITS_H */
