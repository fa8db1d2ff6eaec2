/*
 * param.c -- the parameter table and the one place that sets a parameter.
 *
 * Ranges are generous bounds on a road vehicle, wide enough for every
 * preset and lesson but narrow enough to keep the model away from
 * meaningless corners (a 1 g car, a 1 km wheelbase).
 */

#include "config.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"

#include "fmt.h"
#include "param.h"
#include "util.h"

#define OFF(f)	offsetof(struct session, f)

/* The words of the tyre choice, in the order of enum tyre_kind. */
static const char *const tyre_words[] = { "linear", "fiala", NULL };

const struct param param_table[] = {
	{ "M", "mass", "kg", UNIT_MASS, 1.0,
	  100.0, 100000.0, 10.0, 100.0,
	  "vehicle mass", OFF(veh.M), 1, 1, "(7a) (11)", NULL },
	{ "a", "cg to front axle", "m", UNIT_LENGTH, 1.0,
	  0.1, 10.0, 0.01, 0.1,
	  "distance from the centre of gravity to the front axle",
	  OFF(veh.a), 1, 1, "(7) (11)", NULL },
	{ "b", "cg to rear axle", "m", UNIT_LENGTH, 1.0,
	  0.1, 10.0, 0.01, 0.1,
	  "distance from the centre of gravity to the rear axle",
	  OFF(veh.b), 1, 1, "(7) (11)", NULL },
	{ "I", "yaw inertia", "kg m^2", UNIT_INERTIA, 1.0,
	  10.0, 1000000.0, 10.0, 100.0,
	  "yaw moment of inertia about the centre of gravity",
	  OFF(veh.I), 1, 1, "(7b)", NULL },
	{ "Caf", "front cornering stiffness", "N/rad", UNIT_STIFFNESS, 1.0,
	  1000.0, 10000000.0, 500.0, 5000.0,
	  "cornering stiffness of the front axle (both tyres)",
	  OFF(veh.Caf), 1, 1, "(2a) (6a)", NULL },
	{ "Car", "rear cornering stiffness", "N/rad", UNIT_STIFFNESS, 1.0,
	  1000.0, 10000000.0, 500.0, 5000.0,
	  "cornering stiffness of the rear axle (both tyres)",
	  OFF(veh.Car), 1, 1, "(2b) (6b)", NULL },
	{ "Cf", "front steer compliance", "rad/N", UNIT_COMPLIANCE, 1.0,
	  0.0, 0.001, 1e-7, 1e-6,
	  "front steer angle per newton of front lateral force",
	  OFF(veh.Cf), 1, 1, "(4a) (6a)", NULL },
	{ "Cr", "rear steer compliance", "rad/N", UNIT_COMPLIANCE, 1.0,
	  0.0, 0.001, 1e-7, 1e-6,
	  "rear steer angle per newton of rear lateral force",
	  OFF(veh.Cr), 1, 1, "(4b) (6b)", NULL },
	{ "u", "speed", "m/s", UNIT_SPEED, 1.0,
	  MDL_U_MIN, 100.0, 0.5, 5.0,
	  "forward speed", OFF(u), 0, 1, "(7)", NULL },
	{ "df", "front steer step", "deg", UNIT_ANGLE, MDL_DEG,
	  -45.0, 45.0, 0.1, 1.0,
	  "amplitude of the front steer step (road wheel angle)",
	  OFF(df), 0, 1, "(7)", NULL },
	{ "W", "vehicle width", "m", UNIT_LENGTH, 1.0,
	  COURSE_W_MIN, COURSE_W_MAX, 0.01, 0.1,
	  "width of the body, for the ISO 3888 courses (beyond the paper)",
	  OFF(W), 1, 4, "", NULL },
	{ "f_lag", "phase-lag frequency", "Hz", UNIT_FREQ, 1.0,
	  0.01, 20.0, 0.1, 1.0,
	  "steer frequency at which the readouts lag_r and lag_Ay are taken",
	  OFF(f_lag), 0, 2, "", NULL },
	{ "t_end", "end of the time axis", "s", UNIT_TIME, 1.0,
	  0.0, 100.0, 0.5, 1.0,
	  "end of the step plots' time axis, the same at every speed; "
	  "0: each plot chooses its own",
	  OFF(t_end), 0, 3, "", NULL },
	{ "tyre", "tyre model", "", UNIT_NONE, 1.0,
	  0.0, 1.0, 1.0, 1.0,
	  "the tyre of both axles: linear, the paper's (2), whose force grows "
	  "without end, or fiala, Fiala's brush tyre, which saturates at "
	  "mu W (beyond the paper: where the linear analysis ends)",
	  OFF(tyre), 0, 5, "(2)", tyre_words },
	{ "mu_f", "front friction", "", UNIT_NONE, 1.0,
	  TYRE_MU_MIN, TYRE_MU_MAX, 0.01, 0.1,
	  "peak friction coefficient of the front tyres on the road: the "
	  "front axle's force is at most mu_f Wf (the fiala tyre only)",
	  OFF(mu_f), 0, 5, "", NULL },
	{ "mu_r", "rear friction", "", UNIT_NONE, 1.0,
	  TYRE_MU_MIN, TYRE_MU_MAX, 0.01, 0.1,
	  "peak friction coefficient of the rear tyres on the road: the rear "
	  "axle's force is at most mu_r Wr (the fiala tyre only)",
	  OFF(mu_r), 0, 5, "", NULL },
	{ NULL, NULL, NULL, UNIT_NONE, 0.0, 0.0, 0.0, 0.0, 0.0, NULL, 0, 0, 0, NULL,
	  NULL }
};

/* Look a parameter up by its exact name. */
const struct param *
param_find(const char *name)
{
	const struct param *p;

	for (p = param_table; p->name != NULL; p++)
		if (strcmp(p->name, name) == 0)
			return (p);
	return (NULL);
}

/* The SI field of p in s. */
static double *
param_field(const struct param *p, struct session *s)
{
	return ((double *)((char *)s + p->off));
}

/* Read p from s in its display unit. */
double
param_get(const struct param *p, const struct session *s)
{
	const double *f = (const double *)((const char *)s + p->off);

	return (*f / p->scale);
}

/* The word of a choice's value. */
static const char *
param_word(const struct param *p, double v)
{
	int i;

	for (i = 0; p->choice[i] != NULL; i++)
		if (v == i)
			return (p->choice[i]);
	return ("?");
}

/* Format p's value with its unit (a choice: its word). */
char *
param_format(const struct param *p, const struct session *s)
{
	if (p->choice != NULL)
		return (xstrdup(param_word(p, param_get(p, s))));
	return (fmt_value(param_get(p, s), p->unit));
}

/* The range of p in words. */
char *
param_range(const struct param *p)
{
	char lo[FMT_NUMLEN], hi[FMT_NUMLEN];
	char *r, *t;
	int i;

	if (p->choice != NULL) {
		r = xstrdup(p->choice[0]);
		for (i = 1; p->choice[i] != NULL; i++) {
			xasprintf(&t, "%s%s%s", r, p->choice[i + 1] == NULL ?
			    " or " : ", ", p->choice[i]);
			free(r);
			r = t;
		}
		return (r);
	}
	xasprintf(&r, "between %s and %s%s%s", fmt_num_digits(lo, p->min, 6),
	    fmt_num_digits(hi, p->max, 6), *p->unit != '\0' ? " " : "",
	    p->unit);
	return (r);
}

/*
 * Set p to v (in p's display unit), check the range and the vehicle, and
 * recompute the readouts.  On error returns -1 with *cause allocated
 * ("M must be between 100 and 100000 kg (got -5)") and s unchanged.
 * given, if not NULL, is how the value was typed, for the message.
 */
static int
param_set(const struct param *p, struct session *s, double v,
    const char *given, char **cause)
{
	struct session t;
	char buf[FMT_NUMLEN], *range;
	const char *why;

	if (!isfinite(v) || v < p->min || v > p->max ||
	    (p->choice != NULL && v != floor(v))) {
		range = param_range(p);
		if (given == NULL)
			given = fmt_num_digits(buf, v, 6);
		xasprintf(cause, "%s must be %s (got %s)", p->name, range,
		    given);
		free(range);
		return (-1);
	}

	t = *s;
	*param_field(p, &t) = v * p->scale;
	if (p->vehicle && veh_validate(&t.veh, &why) != 0) {
		xasprintf(cause, "%s = %s %s refused: %s", p->name,
		    given != NULL ? given : fmt_num_digits(buf, v, 6), p->unit, why);
		return (-1);
	}
	if (veh_validate_speed(t.u, &why) != 0 ||
	    veh_validate_steer(t.df, &why) != 0) {
		xasprintf(cause, "%s refused: %s", p->name, why);
		return (-1);
	}

	*param_field(p, s) = v * p->scale;
	if (p->vehicle)
		s->preset[0] = '\0';
	s->dirty = 1;
	session_update(s);
	return (0);
}

/* Parse a typed value and unit for p, then set it. */
int
param_set_text(const struct param *p, struct session *s, const char *text,
    const char *unit, char **cause)
{
	const struct unit *un;
	char *range, *list, *given, *etext;
	const char *why;
	double v;
	int rv, i;

	if (p->choice != NULL) {
		for (i = 0; p->choice[i] != NULL; i++)
			if (strcmp(text, p->choice[i]) == 0)
				return (param_set(p, s, i, text, cause));
		if (units_number(text, &v, &why) != 0) {
			range = param_range(p);
			etext = fmt_escape(text, strlen(text));
			xasprintf(cause, "%s must be %s (got \"%s\")", p->name,
			    range, etext);
			free(etext);
			free(range);
			return (-1);
		}
	}
	if (units_number(text, &v, &why) != 0) {
		range = param_range(p);
		etext = fmt_escape(text, strlen(text));
		xasprintf(cause, "%s must be a number %s (got \"%s\": %s)",
		    p->name, range, etext, why);
		free(etext);
		free(range);
		return (-1);
	}
	if (unit == NULL || strcmp(unit, p->unit) == 0)
		return (param_set(p, s, v, text, cause));

	if ((un = units_find(p->dim, unit)) == NULL) {
		list = units_list(p->dim);
		etext = fmt_escape(unit, strlen(unit));
		xasprintf(cause, "unknown unit for %s: %s (use %s)", p->name,
		    etext, list);
		free(etext);
		free(list);
		return (-1);
	}
	xasprintf(&given, "%s %s", text, un->name);
	rv = param_set(p, s, v * un->si / p->scale, given, cause);
	free(given);
	return (rv);
}

/* Every parameter name, as an allocated "M, a, b, ..." for messages. */
char *
param_names(void)
{
	const struct param *p;
	size_t len = 1;
	char *s;

	for (p = param_table; p->name != NULL; p++)
		len += strlen(p->name) + 2;
	s = xmalloc(len);
	*s = '\0';
	for (p = param_table; p->name != NULL; p++) {
		if (p != param_table)
			strcat(s, ", ");
		strcat(s, p->name);
	}
	return (s);
}
