/*
 * cmd-test.c -- test: the paper's virtual test procedures (constant
 * radius, constant speed, constant steer) run on the model at Ay/g from 0
 * to 0.5, with the fitted slopes and the understeer gradient K each test
 * recovers, shown next to K from (11) (Figures 5 and 6).
 */

#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"

#include "cmd.h"
#include "dataset.h"
#include "fmt.h"
#include "units.h"
#include "util.h"

#define TEST_N		11	/* levels of Ay/g, evenly spaced in (0, top] */
#define TEST_AYMAX	0.5	/* highest Ay/g */
#define TEST_NCOL	7
#define TEST_AYSTEP	0.01	/* a lowered top Ay/g is a multiple of this */

static enum cmd_retval cmd_test_exec(struct session *, int, char **,
			    struct out *, char **);

const struct cmd_entry cmd_test_entry = {
	.name = "test",
	.alias = NULL,
	.lower = 2,
	.upper = -1,
	.usage = "constant-radius R [m] | constant-speed U [m/s] | "
	    "constant-steer DF [deg] [--plot df|dr|net|LR] [--vs LAW]... "
	    "[--size WxH] [--ascii] [--no-plot] [--ylim LO HI] [--title TEXT]",
	.help = "run a virtual test procedure and recover K from it",
	.exec = cmd_test_exec,
	.complete = { CMD_C_WORDS },
	.words = "constant-radius constant-speed constant-steer"
};

/* The procedures: names, the held quantity and its unit. */
static const struct {
	const char *name;
	const char *alias;
	enum vtest_kind kind;
	const char *held;	/* words for the title */
	const char *sym;
	enum unit_dim dim;
	const char *unit;	/* default unit */
	double show;		/* display unit per SI unit */
	int plot;		/* default plotted column */
} test_kinds[] = {
	{ "constant-radius", "radius", VTEST_RADIUS, "constant radius", "R",
	    UNIT_LENGTH, "m", 1, 2 },
	{ "constant-speed", "speed", VTEST_SPEED, "constant speed", "U",
	    UNIT_SPEED, "m/s", 1, 2 },
	{ "constant-steer", "steer", VTEST_STEER, "constant front steer",
	    "DF", UNIT_ANGLE, "deg", 1 / MDL_DEG, 5 },
};

/* The columns of a test. */
static const struct {
	const char *name;
	const char *unit;
	const char *words;
} test_cols[TEST_NCOL] = {
	{ "Ay", "g", "lateral acceleration Ay/g" },
	{ "u", "m/s", "speed" },
	{ "df", "deg", "front steer" },
	{ "dr", "deg", "rear steer" },
	{ "df-dr", "deg", "net steer" },
	{ "L/R", "deg", "L/R" },
	{ "k_L", "-", "local ratio (24)" },
};

/* The column a --plot name names, or -1. */
static int
test_colfind(const char *s)
{
	if (strcmp(s, "df") == 0)
		return (2);
	if (strcmp(s, "dr") == 0)
		return (3);
	if (strcmp(s, "net") == 0 || strcmp(s, "df-dr") == 0)
		return (4);
	if (strcmp(s, "LR") == 0 || strcmp(s, "L/R") == 0)
		return (5);
	return (-1);
}

/* Fill the columns of law l from a test result. */
static void
test_fill(struct dataset *ds, size_t c0, const struct vtest_result *res)
{
	const struct vtest_row *w;
	int i;

	for (i = 0; i < res->n; i++) {
		w = &res->row[i];
		ds->col[c0 + 0].v[i] = w->ay_g;
		ds->col[c0 + 1].v[i] = w->u;
		ds->col[c0 + 2].v[i] = w->df / MDL_DEG;
		ds->col[c0 + 3].v[i] = w->dr / MDL_DEG;
		ds->col[c0 + 4].v[i] = (w->df - w->dr) / MDL_DEG;
		ds->col[c0 + 5].v[i] = w->L_R / MDL_DEG;
		ds->col[c0 + 6].v[i] = w->kL;
	}
}

/* Print the table of one law's test. */
static void
test_table(struct out *out, const struct vtest_result *res)
{
	char b[TEST_NCOL][FMT_NUMLEN], unit[16];
	const struct vtest_row *w;
	int i, j;

	for (j = 0; j < TEST_NCOL; j++)
		out_printf(out, "%10s", test_cols[j].name);
	out_printf(out, "\n");
	for (j = 0; j < TEST_NCOL; j++) {
		snprintf(unit, sizeof unit, "[%s]", test_cols[j].unit);
		out_printf(out, "%10s", unit);
	}
	out_printf(out, "\n");
	for (i = 0; i < res->n; i++) {
		w = &res->row[i];
		out_printf(out, "%10s%10s%10s%10s%10s%10s%10s\n",
		    fmt_num(b[0], w->ay_g), fmt_num(b[1], w->u),
		    fmt_num(b[2], w->df / MDL_DEG),
		    fmt_num(b[3], w->dr / MDL_DEG),
		    fmt_num(b[4], (w->df - w->dr) / MDL_DEG),
		    fmt_num(b[5], w->L_R / MDL_DEG), fmt_num(b[6], w->kL));
	}
}

/*
 * Does k_L stay the same over the rows that exist (so (27) applies as
 * one line)?  Its value in *kL.
 */
static int
test_kL_const(const struct vtest_result *res, double *kL)
{
	int i, n;

	for (i = n = 0; i < res->n; i++) {
		if (res->row[i].none != NULL)
			continue;
		if (n++ == 0)
			*kL = res->row[i].kL;
		else if (fabs(res->row[i].kL - *kL) > 1e-9)
			return (0);
	}
	return (n > 0);
}

/*
 * Write "A - B = D" for a difference of two slopes as the derivations
 * state it: a term within rounding of zero (a fitted slope of a
 * quantity held fixed, some 1e-15) is written 0, and a negative B as
 * "+ |B|", so that the terms shown add up to the difference shown.
 */
static char *
test_diff(char *buf, size_t len, double a, double b)
{
	char b1[FMT_NUMLEN], b2[FMT_NUMLEN], b3[FMT_NUMLEN];
	double tiny = 1e-9 * (fabs(a) + fabs(b));

	if (fabs(a) <= tiny)
		a = 0;
	if (fabs(b) <= tiny)
		b = 0;
	snprintf(buf, len, "%s %s %s = %s", fmt_num(b1, a), b < 0 ? "+" : "-",
	    fmt_num(b2, fabs(b)), fmt_num(b3, a - b));
	return (buf);
}

/*
 * Explain how the test gave K: the slopes and the equation used.  The
 * rear wheels steer unless the law is front steer without feedback:
 * yaw-rate feedback adds kr r to the rear steer even when k = 0, so
 * then only the net steer df - dr of (18) and (19) gives K, and (27),
 * which takes dr = k_L df, does not hold.
 */
static void
test_explain(struct out *out, const struct vtest_result *res,
    const struct veh_params *veh, const struct law *law)
{
	char b1[FMT_NUMLEN], b2[FMT_NUMLEN], b3[FMT_NUMLEN], b4[FMT_NUMLEN];
	char d[4 * FMT_NUMLEN + 16];
	double sdf = res->slope_df / MDL_DEG, snet = res->slope_net / MDL_DEG;
	double slr = res->slope_LR / MDL_DEG, gl, kL = 0;
	int front = !law_steers_rear(law), i;

	/* the slope of a quantity the test holds is zero but for rounding */
	if (fabs(slr) <= 1e-9 * (fabs(sdf) + fabs(snet)))
		slr = 0;
	if (fabs(snet) <= 1e-9 * (fabs(sdf) + fabs(slr)))
		snet = 0;
	if (fabs(sdf) <= 1e-9 * (fabs(snet) + fabs(slr)))
		sdf = 0;
	out_printf(out, "slopes fitted against Ay/g [deg/g]: d(df) = %s, "
	    "d(df-dr) = %s, d(L/R) = %s\n", fmt_num(b1, sdf),
	    fmt_num(b2, snet), fmt_num(b3, slr));
	switch (res->kind) {
	case VTEST_RADIUS:
		out_printf(out, "  radius held, so L/R is fixed: by %s, "
		    "K = d(%s) - d(L/R) = %s\n", front ? "(15)" : "(18)",
		    front ? "df" : "df-dr", test_diff(d, sizeof d,
		    front ? sdf : snet, slr));
		break;
	case VTEST_SPEED:
		gl = veh_LR_slope(veh, res->arg) / MDL_DEG;
		out_printf(out, "  speed held, so d(L/R) = gL/u^2 = %s: by %s, "
		    "K = d(%s) - gL/u^2 = %s\n", fmt_num(b1, gl),
		    front ? "(17)" : "(19)", front ? "df" : "df-dr",
		    test_diff(d, sizeof d, front ? sdf : snet, gl));
		if (!front && law->kr == 0 && test_kL_const(res, &kL)) {
			out_printf(out, "  and by (27), with k_L = %s: K = d(df) "
			    "(1 - k_L) - gL/u^2 = %s x %s - %s = %s\n",
			    fmt_num(b1, kL), fmt_num(b2, sdf),
			    fmt_num(b3, 1 - kL), fmt_num(b4, gl),
			    fmt_num(d, sdf * (1 - kL) - gl));
		} else if (!front && law->kr != 0)
			out_printf(out, "  (27) does not apply: with feedback "
			    "the rear steer is k df + kr r, not k_L df\n");
		break;
	case VTEST_STEER:
		out_printf(out, "  front steer held: by %s, K = d(df-dr) - "
		    "d(L/R) = %s\n", front ? "(12)" : "(18)",
		    test_diff(d, sizeof d, snet, slr));
		if (fabs(snet) < 1e-6)
			out_printf(out, "  net steer fixed: L/R %s with the "
			    "slope -K = %s deg/g (Figure 6)\n", slr > 0 ?
			    "rises" : "falls", fmt_num(b1, slr));
		else
			out_printf(out, "  the rear steer changes along the "
			    "test: d(L/R) = %s deg/g is not -K\n",
			    fmt_num(b1, slr));
		break;
	}
	for (i = 0; i < res->n; i++)
		if (res->row[i].none != NULL) {
			out_printf(out, "  rows with none are left out of the "
			    "fits: %s\n", res->row[i].none);
			break;
		}
	out_printf(out, "  K from this test = %s deg/g;  K from (11), "
	    "Wf/C'af - Wr/C'ar = %s deg/g\n", fmt_num(b1, res->K_fit /
	    MDL_DEG), fmt_num(b2, res->K_11 / MDL_DEG));
}

/*
 * Run the test of every law to a top level of aymax; -1 when all ran,
 * else the index of the first law that failed, with *why.
 */
static int
test_run_all(const struct session *s, const struct calc_opts *o,
    enum vtest_kind kind, double arg, double aymax,
    struct vtest_result *res, const char **why)
{
	int l;

	for (l = 0; l < o->nlaw; l++) {
		if (vtest_run(&s->veh, &o->law[l], kind, arg, TEST_N, aymax,
		    &res[l], why) != 0)
			return (l);
	}
	return (-1);
}

/*
 * Say why a constant-steer test with this law stops short of Ay/g =
 * TEST_AYMAX: what (18) gives at the top speed of the test, and for a
 * law whose k does not change with speed the limit (df - dr)/K that an
 * understeering car approaches only as the speed grows without bound.
 */
static void
test_steer_short(struct out *out, const struct session *s,
    const struct law *law, const char *lawname, double df)
{
	struct mdl_readouts ro;
	struct mdl_opt uc;
	const char *why;
	char b1[FMT_NUMLEN], b2[FMT_NUMLEN], b3[FMT_NUMLEN], b4[FMT_NUMLEN];
	double top, r, net, lr, K;

	out_printf(out, "  law %s does not reach Ay/g = %g at this steer.\n",
	    lawname, TEST_AYMAX);
	if (mdl_ucrit(&s->veh, law, df, &uc, &why) != 0)
		return;
	top = uc.none == NULL ? fmin(uc.value * (1 - 1e-9), MDL_U_SEARCH) :
	    MDL_U_SEARCH;
	if (mdl_update(&s->veh, law, top, df, &ro, &why) != 0 ||
	    ro.r_ss.none != NULL)
		return;
	r = ro.r_ss.value;
	net = df - ro.k * df - law->kr * r;
	lr = ro.L * r / top;
	K = ro.K;
	if (top < MDL_U_SEARCH)
		out_printf(out, "  Just below u_crit = %s m/s, ", fmt_num(b1,
		    uc.value));
	else
		out_printf(out, "  At %s m/s, the test's top speed, ", fmt_num(b1,
		    top));
	if (K <= 0) {
		out_printf(out, "Ay/g = %s.\n", fmt_num(b1, ro.Ay_ss.value /
		    MDL_G));
		return;
	}
	out_printf(out, "(18) gives Ay/g = (df - dr - L/R)/K\n"
	    "  = (%s - %s deg)/(%s deg/g) = %s.\n", fmt_num(b1, net / MDL_DEG),
	    fmt_num(b2, lr / MDL_DEG), fmt_num(b3, K / MDL_DEG),
	    fmt_num(b4, ro.Ay_ss.value / MDL_G));
	if (!law_speed_dependent(law))
		out_printf(out, "  Faster still L/R -> 0, but Ay/g only "
		    "approaches (df - dr)/K = %s.\n", fmt_num(b1, net / K));
}

/* A test as asked for: the procedure, its value and the plotted column. */
struct test_spec {
	int t;		/* index in test_kinds */
	double arg;	/* the held value, SI */
	int col;	/* the plotted column */
	double aymax;	/* the highest Ay/g the test runs to */
};

/* Read the procedure, its value and unit, and the --plot column. */
static int
test_parse(const struct calc_opts *o, struct test_spec *ts, char **cause)
{
	const struct unit *un;
	char b1[FMT_NUMLEN];
	int t;

	if (o->npos < 2 || o->npos > 3) {
		xasprintf(cause, "expected a procedure and its value; "
		    "usage: %s %s",
		    cmd_test_entry.name, cmd_test_entry.usage);
		return (-1);
	}
	for (t = 0; t < 3; t++) {
		if (strcmp(o->pos[0], test_kinds[t].name) == 0 ||
		    strcmp(o->pos[0], test_kinds[t].alias) == 0)
			break;
	}
	if (t == 3)
		return (calc_bad(cause, "unknown test ", o->pos[0], "; allowed "
		    "are constant-radius R, constant-speed U, constant-steer "
		    "DF"));
	ts->t = t;
	if (calc_number(o->pos[1], &ts->arg, test_kinds[t].sym, cause) != 0)
		return (-1);
	if ((un = calc_unit(test_kinds[t].dim, o->npos == 3 ? o->pos[2] :
	    test_kinds[t].unit, test_kinds[t].sym, cause)) == NULL)
		return (-1);
	ts->arg *= un->si;
	if (!(ts->arg > 0)) {
		xasprintf(cause, "%s must be > 0 %s (got %s)",
		    test_kinds[t].sym, test_kinds[t].unit,
		    fmt_num(b1, ts->arg * test_kinds[t].show));
		return (-1);
	}
	ts->col = test_kinds[t].plot;
	if (o->series != NULL && (ts->col = test_colfind(o->series)) < 0)
		return (calc_bad(cause, "unknown column ", o->series,
		    "; allowed are df, dr, net (df-dr), LR (L/R)"));
	return (0);
}

/*
 * Run the test of every law into res, setting ts->aymax.  At constant
 * steer an understeering car has a top Ay/g it reaches only at infinite
 * speed; then the test stops at the highest level every law reaches (to
 * TEST_AYSTEP), found by bisection.
 */
static int
test_run(const struct session *s, const struct calc_opts *o,
    struct test_spec *ts, struct vtest_result *res, char **cause)
{
	const char *why, *firstwhy = NULL;
	char b1[FMT_NUMLEN];
	double lo, hi;
	int l;

	ts->aymax = TEST_AYMAX;
	l = test_run_all(s, o, test_kinds[ts->t].kind, ts->arg, ts->aymax,
	    res, &why);
	if (l >= 0 && test_kinds[ts->t].kind == VTEST_STEER) {
		firstwhy = why;
		lo = 0;
		hi = TEST_AYMAX;
		while (hi - lo > TEST_AYSTEP / 4) {
			if (test_run_all(s, o, VTEST_STEER, ts->arg,
			    (lo + hi) / 2, res, &why) < 0)
				lo = (lo + hi) / 2;
			else
				hi = (lo + hi) / 2;
		}
		ts->aymax = floor(lo / TEST_AYSTEP + 1e-9) * TEST_AYSTEP;
		if (ts->aymax < TEST_AYSTEP) {
			xasprintf(cause, "%s test with law %s: at %s deg even "
			    "Ay/g = %g is not reached at any stable speed up "
			    "to %g m/s (raise the steer)",
			    test_kinds[ts->t].name, o->lawname[l],
			    fmt_num(b1, ts->arg / MDL_DEG), TEST_AYSTEP,
			    MDL_U_SEARCH);
			return (-1);
		}
		l = test_run_all(s, o, VTEST_STEER, ts->arg, ts->aymax, res,
		    &why);
	}
	if (l >= 0) {
		xasprintf(cause, "%s test with law %s: %s",
		    test_kinds[ts->t].name, o->lawname[l],
		    firstwhy != NULL ? firstwhy : why);
		return (-1);
	}
	return (0);
}

/* The test's dataset, with the panel of the plotted column as panel 0. */
static struct dataset *
test_dataset(const struct session *s, const struct calc_opts *o,
    const struct test_spec *ts, const struct vtest_result *res)
{
	struct dataset *ds;
	char title[256], name[96], ylabel[64], b1[FMT_NUMLEN];
	size_t c0[DATASET_MAX_LAWS];
	int j, l, p;

	snprintf(title, sizeof title, "%s test, %s = %s %s: law %s",
	    test_kinds[ts->t].held, test_kinds[ts->t].sym,
	    fmt_num(b1, ts->arg * test_kinds[ts->t].show),
	    test_kinds[ts->t].unit, o->lawname[0]);
	ds = dataset_new(DATASET_TEST, (size_t)res[0].n, s, title);
	for (l = 0; l < o->nlaw; l++) {
		c0[l] = ds->ncol;
		for (j = 0; j < TEST_NCOL; j++) {
			calc_colname(name, sizeof name, test_cols[j].name,
			    l == 0 ? NULL : o->lawname[l]);
			dataset_add(ds, name, test_cols[j].unit,
			    o->lawname[l]);
		}
		if (res[l].n == res[0].n)
			test_fill(ds, c0[l], &res[l]);
		else {
			for (j = 0; j < TEST_NCOL; j++)
				dataset_fill_nan(ds, c0[l] + (size_t)j);
		}
	}
	ds->xcol = 0;
	snprintf(ylabel, sizeof ylabel, "%s [%s]", test_cols[ts->col].name,
	    test_cols[ts->col].unit);
	p = dataset_add_panel(ds, ylabel, 0);
	for (l = 0; l < o->nlaw; l++)
		dataset_panel_add(ds, p, c0[l] + (size_t)ts->col);
	return (ds);
}

/* Print the title, why a test stops short, and each law's table. */
static void
test_print(struct out *out, const struct session *s,
    const struct calc_opts *o, const struct test_spec *ts,
    const struct dataset *ds, const struct vtest_result *res)
{
	struct vtest_result short1;
	const char *why;
	char b1[FMT_NUMLEN];
	int l;

	out_printf(out, "%s, Ay/g from 0 to %g\n", ds->title, ts->aymax);
	if (ts->aymax < TEST_AYMAX) {
		for (l = 0; l < o->nlaw; l++) {
			if (vtest_run(&s->veh, &o->law[l], VTEST_STEER,
			    ts->arg, TEST_N, TEST_AYMAX, &short1, &why) != 0)
				test_steer_short(out, s, &o->law[l],
				    o->lawname[l], ts->arg);
		}
		out_printf(out, "  The test runs to Ay/g = %g, the highest "
		    "level %s at %s deg.\n", ts->aymax, o->nlaw > 1 ?
		    "all laws reach" : "it reaches", fmt_num(b1, ts->arg /
		    MDL_DEG));
	}
	for (l = 0; l < o->nlaw; l++) {
		if (l > 0)
			out_printf(out, "\nthe same test, law %s\n",
			    o->lawname[l]);
		test_table(out, &res[l]);
		test_explain(out, &res[l], &s->veh, &o->law[l]);
	}
}

/* Run, print and keep a virtual test. */
static enum cmd_retval
cmd_test_exec(struct session *s, int argc, char **argv, struct out *out,
    char **cause)
{
	struct calc_opts o;
	struct test_spec ts;
	struct vtest_result *res;
	struct dataset *ds;

	if (calc_parse(s, argc, argv, CALC_OPT_PLOT | CALC_OPT_VS |
	    CALC_OPT_SERIES, &o, cause) != 0)
		return (CMD_ERROR);
	if (test_parse(&o, &ts, cause) != 0) {
		calc_opts_free(&o);
		return (CMD_ERROR);
	}
	res = xcalloc((size_t)o.nlaw, sizeof *res);
	if (test_run(s, &o, &ts, res, cause) != 0) {
		free(res);
		calc_opts_free(&o);
		return (CMD_ERROR);
	}
	ds = test_dataset(s, &o, &ts, res);
	test_print(out, s, &o, &ts, ds, res);
	free(res);
	return (calc_finish(s, ds, 0, &o, out, cause));
}
