/*
 * units.c -- strict number parsing and the unit table.
 *
 * Numbers are checked against a small grammar before strtod() sees them,
 * so that "0x1p3", "nan", "inf" and "12abc" are refused whatever the C
 * library would accept.  steerlab sets only LC_CTYPE from the
 * environment, so strtod()'s point is '.'; the point is still mapped to
 * the locale's, so that a library that sets LC_NUMERIC can never change
 * what "1.5" means.  Commands, save files and lesson expressions all
 * read their numbers here.
 */

#include "config.h"

#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <locale.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "model/model.h"

#include "units.h"
#include "util.h"

static const struct unit units_table[] = {
	{ "kg",		UNIT_MASS,	 1.0 },
	{ "t",		UNIT_MASS,	 1000.0 },
	{ "m",		UNIT_LENGTH,	 1.0 },
	{ "cm",		UNIT_LENGTH,	 0.01 },
	{ "mm",		UNIT_LENGTH,	 0.001 },
	{ "km",		UNIT_LENGTH,	 1000.0 },
	{ "kg m^2",	UNIT_INERTIA,	 1.0 },
	{ "kg*m^2",	UNIT_INERTIA,	 1.0 },
	{ "kgm^2",	UNIT_INERTIA,	 1.0 },
	{ "N/rad",	UNIT_STIFFNESS,	 1.0 },
	{ "N/deg",	UNIT_STIFFNESS,	 MDL_DEG_PER_RAD },
	{ "kN/rad",	UNIT_STIFFNESS,	 1000.0 },
	{ "kN/deg",	UNIT_STIFFNESS,	 1000.0 * MDL_DEG_PER_RAD },
	{ "rad/N",	UNIT_COMPLIANCE, 1.0 },
	{ "deg/N",	UNIT_COMPLIANCE, MDL_DEG },
	{ "rad/kN",	UNIT_COMPLIANCE, 0.001 },
	{ "deg/kN",	UNIT_COMPLIANCE, MDL_DEG / 1000.0 },
	{ "m/s",	UNIT_SPEED,	 1.0 },
	{ "km/h",	UNIT_SPEED,	 1.0 / 3.6 },
	{ "kph",	UNIT_SPEED,	 1.0 / 3.6 },
	{ "mph",	UNIT_SPEED,	 0.44704 },
	{ "rad",	UNIT_ANGLE,	 1.0 },
	{ "deg",	UNIT_ANGLE,	 MDL_DEG },
	{ "s",		UNIT_TIME,	 1.0 },
	{ "ms",		UNIT_TIME,	 0.001 },
	{ "Hz",		UNIT_FREQ,	 1.0 },
	{ "rad/s",	UNIT_RATE,	 1.0 },
	{ "1/s",	UNIT_RATE,	 1.0 },
	{ "deg/s",	UNIT_RATE,	 MDL_DEG },
	{ "m/s^2",	UNIT_ACCEL,	 1.0 },
	{ "g",		UNIT_ACCEL,	 MDL_G },
	{ "rad/g",	UNIT_GRADIENT,	 1.0 },
	{ "deg/g",	UNIT_GRADIENT,	 MDL_DEG },
	{ "N",		UNIT_FORCE,	 1.0 },
	{ "kN",		UNIT_FORCE,	 1000.0 },
	{ "rad/s^2",	UNIT_ANGACCEL,	 1.0 },
	{ "deg/s^2",	UNIT_ANGACCEL,	 MDL_DEG },
	{ "1/m",	UNIT_CURVATURE,	 1.0 },
	{ "1/km",	UNIT_CURVATURE,	 0.001 },
};
#define NUNITS	(sizeof units_table / sizeof units_table[0])

/*
 * Scan the decimal grammar at the start of s: the length of the number
 * (0 when there is none), whether its mantissa is nonzero, and *why when
 * the text is a number the grammar refuses (nan, inf, hexadecimal).
 */
static size_t
units_scan(const char *s, int *nonzero, const char **why)
{
	const char *p = s, *e;
	int digits = 0;

	*nonzero = 0;
	*why = "not a number";
	if (*p == '+' || *p == '-')
		p++;
	if (strncasecmp(p, "nan", 3) == 0 || strncasecmp(p, "inf", 3) == 0) {
		*why = "not a finite number";
		return (0);
	}
	if (p[0] == '0' && (p[1] == 'x' || p[1] == 'X')) {
		*why = "hexadecimal numbers are not accepted";
		return (0);
	}
	for (; isdigit((unsigned char)*p); p++, digits++)
		if (*p != '0')
			*nonzero = 1;
	if (*p == '.') {
		for (p++; isdigit((unsigned char)*p); p++, digits++)
			if (*p != '0')
				*nonzero = 1;
	}
	if (digits == 0)
		return (0);
	if (*p == 'e' || *p == 'E') {
		e = p + 1;
		if (*e == '+' || *e == '-')
			e++;
		if (isdigit((unsigned char)*e)) {
			while (isdigit((unsigned char)*e))
				e++;
			p = e;
		}
	}
	*why = "junk after the number";
	return ((size_t)(p - s));
}

size_t
units_number_span(const char *s, const char **why)
{
	int nonzero;

	return (units_scan(s, &nonzero, why));
}

/* Parse a strict decimal number, whatever the locale. */
int
units_number(const char *s, double *v, const char **why)
{
	const char *dp;
	char *copy, *end, *q;
	size_t dplen, n;
	double x;
	int nonzero;

	if (s == NULL || *s == '\0') {
		*why = "empty";
		return (-1);
	}
	n = units_scan(s, &nonzero, why);
	if (n == 0 || s[n] != '\0')
		return (-1);

	/* Spell the point the way this locale's strtod() wants it. */
	dp = localeconv()->decimal_point;
	if (dp == NULL || *dp == '\0')
		dp = ".";
	dplen = strlen(dp);
	copy = xmalloc(n * dplen + 1);
	for (q = copy; *s != '\0'; s++) {
		if (*s == '.') {
			memcpy(q, dp, dplen);
			q += dplen;
		} else
			*q++ = *s;
	}
	*q = '\0';

	errno = 0;
	x = strtod(copy, &end);
	if (*end != '\0') {
		free(copy);
		*why = "not a number";
		return (-1);
	}
	free(copy);
	if (!isfinite(x) || (errno == ERANGE && fabs(x) >= 1.0)) {
		*why = "too large";
		return (-1);
	}
	if (nonzero && (x == 0.0 || errno == ERANGE || fabs(x) < DBL_MIN)) {
		*why = "too small: it underflows to zero";
		return (-1);
	}
	*v = x == 0.0 ? 0.0 : x;	/* no negative zero */
	return (0);
}

/* Find a unit of one dimension by name. */
const struct unit *
units_find(enum unit_dim dim, const char *name)
{
	size_t i;

	for (i = 0; i < NUNITS; i++) {
		if (units_table[i].dim == dim &&
		    strcasecmp(units_table[i].name, name) == 0)
			return (&units_table[i]);
	}
	return (NULL);
}

/* The SI unit of a dimension: its first row of factor 1. */
const char *
units_si(enum unit_dim dim)
{
	size_t i;

	for (i = 0; i < NUNITS; i++) {
		if (units_table[i].dim == dim && units_table[i].si == 1.0)
			return (units_table[i].name);
	}
	return ("-");
}

/* Walk the unit table. */
const struct unit *
units_at(int i)
{
	if (i < 0 || (size_t)i >= NUNITS)
		return (NULL);
	return (&units_table[i]);
}

/* List the units of one dimension, for messages. */
char *
units_list(enum unit_dim dim)
{
	size_t i, len = 0;
	char *s;

	for (i = 0; i < NUNITS; i++)
		if (units_table[i].dim == dim)
			len += strlen(units_table[i].name) + 2;
	s = xmalloc(len + 1);
	*s = '\0';
	for (i = 0; i < NUNITS; i++) {
		if (units_table[i].dim != dim)
			continue;
		if (*s != '\0')
			strcat(s, ", ");
		strcat(s, units_table[i].name);
	}
	if (*s == '\0')
		strcpy(s, "none");
	return (s);
}
