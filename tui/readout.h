/*
 * readout.h -- the readouts as data: for each quantity the model computes
 * (struct mdl_readouts), its name, display unit, the paper's equation, a
 * paragraph explaining it, and where to find it.  show, expect, the TUI
 * panel and its explain key, and reports all walk readout_table[].
 */

#ifndef STEERLAB_READOUT_H
#define STEERLAB_READOUT_H

#include <stddef.h>

#include "session.h"

enum readout_type {
	READOUT_DOUBLE,		/* a double that always exists */
	READOUT_KDOUBLE,	/* a double that exists where the law has a k */
	READOUT_OPT,		/* a struct mdl_opt */
	READOUT_BOOL		/* an int shown as yes/no */
};

struct readout {
	const char *name;	/* as typed: "u_char" */
	const char *label;	/* for the TUI: "characteristic speed" */
	const char *unit;	/* display unit, "" for a pure number */
	const char *eq;		/* the paper's equation: "(29), (33)" or "" */
	const char *text;	/* one paragraph of explanation */
	enum readout_type type;
	size_t off;	/* offset in struct mdl_readouts */
	double mul;	/* display = SI * mul */
};

/* Every readout, ended by a row whose name is NULL. */
extern const struct readout readout_table[];

/* The readout called name (exact, case-sensitive), or NULL. */
const struct readout *readout_find(const char *name);
/*
 * The value of r in s, in r's display unit (a yes/no gives 1 or 0).
 * Returns 0, or -1 with *none a short reason when the value does not
 * exist (or the model gave no readouts at all).
 */
int readout_value(const struct readout *r, const struct session *s,
	    double *v, const char **none);
/* An allocated "2.643 deg/g", "yes", or "none (understeer: K > 0)". */
char *readout_format(const struct readout *r, const struct session *s);

#endif /* STEERLAB_READOUT_H */
