/*
 * param.h -- the parameters a student can set, as data: one row per
 * parameter with its name, label, display unit, range, steps and help.
 * set, show, expect, completion, the TUI editor and the man page all walk
 * param_table[].
 *
 * Values cross this interface in the display unit (kg, m, deg, m/s...);
 * the session holds SI.  param_get() and param_set_text() convert with
 * the row's scale: SI = display * scale.  A choice (the tyre: linear or
 * fiala) is held as the index of its word, so that every parameter is
 * one double; it is typed and shown as the word (or typed as the index).
 */

#ifndef STEERLAB_PARAM_H
#define STEERLAB_PARAM_H

#include <stddef.h>

#include "session.h"
#include "units.h"

struct param {
	const char *name;	/* as typed: "Caf" */
	const char *label;	/* for the TUI: "front cornering stiffness" */
	const char *unit;	/* display unit: "N/rad" */
	enum unit_dim dim;	/* which input units are accepted */
	double scale;		/* SI value of one display unit */
	double min, max;	/* allowed range [display unit] */
	double fine, coarse;	/* TUI steps [display unit] */
	const char *text;	/* one line of help */
	size_t off;		/* offset of the SI double in struct session */
	int vehicle;		/* part of the vehicle (clears the preset name) */
	int saved;		/* in save files since format N; 0: never */
	const char *eq;		/* the paper's equations it enters, or "" */
	const char *const *choice;	/* a choice: its words, NULL-ended, the
					   value the index of one; NULL: a number */
};

/* Every parameter, ended by a row whose name is NULL. */
extern const struct param param_table[];

/* The parameter called name (exact, case-sensitive), or NULL. */
const struct param *param_find(const char *name);
/* The value of p in s, in p's display unit. */
double param_get(const struct param *p, const struct session *s);
/* An allocated "1360 kg" for p in s. */
char *param_format(const struct param *p, const struct session *s);
/*
 * Parse text (a number) and an optional unit word for p, and set it.
 * unit may be NULL.  The range and the vehicle are checked and the
 * readouts recomputed.  On error returns -1 with *cause allocated
 * ("M must be between 100 and 100000 kg (got -5)"), naming the value
 * and range, and s unchanged.
 */
int param_set_text(const struct param *p, struct session *s,
	    const char *text, const char *unit, char **cause);
/* Every parameter name as an allocated "M, a, b, ...". */
char *param_names(void);
/* The allowed range of p as an allocated "between 100 and 100000 kg". */
char *param_range(const struct param *p);

#endif /* STEERLAB_PARAM_H */
