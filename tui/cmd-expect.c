/*
 * cmd-expect.c -- expect NAME VALUE TOL: check a parameter or readout
 * against an expected value.  TOL is absolute, in the quantity's display
 * unit, or relative with a % sign ("0.5%").  VALUE may be "none" for a
 * quantity that should not exist, and yes or no for stable.  Both numbers
 * are printed either way; a failed expectation is an error, so batch mode
 * exits 1.
 */

#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "fmt.h"
#include "param.h"
#include "readout.h"
#include "units.h"
#include "util.h"

#define EXPECT_DIGITS	6	/* significant digits in the report */

static enum cmd_retval cmd_expect_exec(struct session *, int, char **,
			    struct out *, char **);

const struct cmd_entry cmd_expect_entry = {
	.name = "expect",
	.alias = NULL,
	.lower = 3,
	.upper = 3,
	.usage = "NAME VALUE TOL",
	.help = "check that a parameter or readout is VALUE within TOL (or N%)",
	.exec = cmd_expect_exec,
	.complete = { CMD_C_PARAM | CMD_C_READOUT }
};

/* Parse the tolerance: a number >= 0, or a percentage. */
static int
cmd_expect_tol(const char *arg, double *tol, int *percent, char **cause)
{
	const char *why;
	char *num, *e;
	size_t len;
	int rv;

	len = strlen(arg);
	*percent = len > 0 && arg[len - 1] == '%';
	num = xstrndup(arg, *percent ? len - 1 : len);
	rv = units_number(num, tol, &why);
	free(num);
	if (rv != 0 || *tol < 0.0) {
		e = fmt_escape(arg, len);
		xasprintf(cause, "TOL must be a number >= 0, or a percentage "
		    "like 1%% (got \"%s\"%s%s)", e, rv != 0 ? ": " : "",
		    rv != 0 ? why : "");
		free(e);
		return (-1);
	}
	return (0);
}

/* Compare a quantity with what is expected. */
static enum cmd_retval
cmd_expect_exec(struct session *s, int argc, char **argv, struct out *o,
    char **cause)
{
	const struct param *p;
	const struct readout *r = NULL;
	const char *unit, *none = NULL, *why;
	char got[FMT_NUMLEN + 64], want[FMT_NUMLEN], tolbuf[FMT_NUMLEN];
	char *e, *wantstr;
	double v = 0.0, w = 0.0, tol, lim;
	int percent, have, want_none = 0, isbool = 0, pass;

	(void)argc;
	if ((p = param_find(argv[1])) != NULL) {
		v = param_get(p, s);
		unit = p->unit;
		have = 1;
	} else if ((r = readout_find(argv[1])) != NULL) {
		have = readout_value(r, s, &v, &none) == 0;
		unit = r->unit;
		isbool = r->type == READOUT_BOOL;
	} else {
		e = fmt_escape(argv[1], strlen(argv[1]));
		xasprintf(cause, "unknown name: %s (a parameter or a readout; "
		    "show lists them)", e);
		free(e);
		return (CMD_ERROR);
	}

	if (strcmp(argv[2], "none") == 0)
		want_none = 1;
	else if (isbool && strcmp(argv[2], "yes") == 0)
		w = 1.0;
	else if (isbool && strcmp(argv[2], "no") == 0)
		w = 0.0;
	else if (units_number(argv[2], &w, &why) != 0) {
		e = fmt_escape(argv[2], strlen(argv[2]));
		xasprintf(cause, "VALUE must be a number%s or none (got "
		    "\"%s\": %s)", isbool ? ", yes, no" : "", e, why);
		free(e);
		return (CMD_ERROR);
	}
	if (cmd_expect_tol(argv[3], &tol, &percent, cause) != 0)
		return (CMD_ERROR);

	/* What we have, for the report. */
	if (!have)
		snprintf(got, sizeof got, "none (%s)", none);
	else if (isbool)
		snprintf(got, sizeof got, "%s", v != 0.0 ? "yes" : "no");
	else {
		fmt_num_digits(want, v, EXPECT_DIGITS);
		snprintf(got, sizeof got, "%s%s%s", want, *unit != '\0' ?
		    " " : "", unit);
	}

	if (want_none) {
		pass = !have;
		wantstr = xstrdup("none");
	} else if (isbool) {
		pass = have && v == w;
		wantstr = xstrdup(w != 0.0 ? "yes" : "no");
	} else {
		lim = percent ? fabs(w) * tol / 100.0 : tol;
		pass = have && fabs(v - w) <= lim;
		fmt_num_digits(want, w, EXPECT_DIGITS);
		fmt_num_digits(tolbuf, tol, EXPECT_DIGITS);
		xasprintf(&wantstr, "%s +- %s%s%s%s", want, tolbuf,
		    percent ? "%" : "", !percent && *unit != '\0' ? " " : "",
		    percent ? "" : unit);
	}

	if (pass)
		out_printf(o, "pass: %s = %s (expected %s)\n", argv[1], got,
		    wantstr);
	else
		xasprintf(cause, "FAIL: %s = %s (expected %s)", argv[1], got,
		    wantstr);
	free(wantstr);
	return (pass ? CMD_OK : CMD_ERROR);
}
