/*
 * cmd-handling.c -- handling: Pacejka's handling diagram, Ay/g against
 * (df - dr) - L/R, the property of the car and its tyres that the
 * understeer gradient K is the slope of at Ay = 0; with --front, df - L/R
 * instead, where the steer laws differ.  Beside it the linear line of
 * the paper's K, the current steady turn, the axle that saturates first
 * and the lateral acceleration up to which K describes the car.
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

#define HANDLING_N	21	/* levels of Ay/g */
#define HANDLING_LIN	1.0	/* top of the levels for the linear tyre [g] */

static enum cmd_retval cmd_handling_exec(struct session *, int, char **,
			    struct out *, char **);

const struct cmd_entry cmd_handling_entry = {
	.name = "handling",
	.alias = NULL,
	.lower = 0,
	.upper = -1,
	.usage = "[--front] [--vs LAW]... [--size WxH] [--ascii] [--no-plot] "
	    "[--ylim LO HI] [--title TEXT]",
	.help = "the handling diagram: Ay/g against (df - dr) - L/R, to the "
	    "limit",
	.exec = cmd_handling_exec,
	.complete = { CMD_C_WORDS },
	.words = "--front"
};

/*
 * The arguments without --front, in a new array (the words stay the
 * caller's); *front is set if it was there.
 */
static char **
handling_front(int argc, char **argv, int *nargc, int *front)
{
	char **v;
	int i;

	v = xcalloc((size_t)argc + 1, sizeof *v);
	*front = 0;
	for (i = *nargc = 0; i < argc; i++) {
		if (i > 0 && strcmp(argv[i], "--front") == 0)
			*front = 1;
		else
			v[(*nargc)++] = argv[i];
	}
	return (v);
}

/* The levels' top: the first axle's limit, or 1 g. */
double
cmd_handling_top(const struct tyre *ty)
{
	if (ty->kind != TYRE_FIALA)
		return (HANDLING_LIN);
	return (fmin(ty->mu_f, ty->mu_r));
}

/*
 * Fill the columns: Ay/g, H, K_local, the linear K Ay/g, the Ay/g of the
 * linear line at the plotted x, and with --front each law's df - L/R.
 */
static int
handling_fill(struct dataset *ds, const struct session *s,
    const struct tyre *ty, const struct calc_opts *o, int front, double y0,
    double y1, char **cause)
{
	struct tyre_point pt;
	struct tyre lin;
	const char *why;
	double y, K, L, df, slope, *x;
	size_t i;
	int l, lim;

	K = veh_K(&s->veh);
	L = veh_L(&s->veh);
	tyre_init(&lin);
	slope = K;
	if (front) {
		/* the linear car's d(df - L/R)/d(Ay/g), (27) with k_L */
		if (tyre_front_steer(&s->veh, &lin, &o->law[0], s->u, 1e-3, &df,
		    &why) != 0) {
			xasprintf(cause, "law %s: %s", o->lawname[0], why);
			return (-1);
		}
		slope = (df - L * 1e-3 * MDL_G / (s->u * s->u)) / 1e-3;
	}
	for (i = 0; i < ds->n; i++) {
		y = y0 + (y1 - y0) * (double)i / (double)(ds->n - 1);
		/* the limit itself slides: the last row a hair below it */
		lim = ty->kind == TYRE_FIALA && y >= cmd_handling_top(ty);
		if (lim)
			y = cmd_handling_top(ty) * (1 - 1e-12);
		if (tyre_handling(&s->veh, ty, y, &pt, &why) != 0) {
			xasprintf(cause, "at Ay/g = %g: %s", y, why);
			return (-1);
		}
		ds->col[0].v[i] = y;
		ds->col[1].v[i] = pt.H / MDL_DEG;
		/* K_local grows without end at the limit: none there */
		ds->col[2].v[i] = lim ? NAN : pt.K_local / MDL_DEG;
		ds->col[3].v[i] = K * y / MDL_DEG;
		for (l = 0; front && l < o->nlaw; l++) {
			if (tyre_front_steer(&s->veh, ty, &o->law[l], s->u, y,
			    &df, &why) != 0)
				ds->col[5 + l].v[i] = NAN;
			else
				ds->col[5 + l].v[i] = (df - L * y * MDL_G /
				    (s->u * s->u)) / MDL_DEG;
		}
		/* the linear line through the plotted x */
		x = ds->col[front ? 5 : 1].v;
		ds->col[4].v[i] = slope != 0 ? x[i] * MDL_DEG / slope : NAN;
		/* drawn within the diagram, where x still grows */
		if (lim || !(ds->col[4].v[i] <= y1) || !(ds->col[4].v[i] >= y0))
			ds->col[4].v[i] = NAN;
	}
	return (0);
}

/* Print the table. */
static void
handling_table(struct out *out, const struct dataset *ds)
{
	char buf[FMT_NUMLEN], unit[32];
	size_t i, j;

	for (j = 0; j < ds->ncol; j++) {
		if (j == 4)
			continue;
		out_printf(out, "%*s", j == 0 ? 7 : 11, ds->col[j].name);
	}
	out_printf(out, "\n");
	for (j = 0; j < ds->ncol; j++) {
		if (j == 4)
			continue;
		snprintf(unit, sizeof unit, "[%s]", ds->col[j].unit);
		out_printf(out, "%*s", j == 0 ? 7 : 11, unit);
	}
	out_printf(out, "\n");
	for (i = 0; i < ds->n; i++) {
		for (j = 0; j < ds->ncol; j++) {
			if (j == 4)
				continue;
			if (isnan(ds->col[j].v[i]))
				snprintf(buf, sizeof buf, "none");
			else
				fmt_num(buf, ds->col[j].v[i]);
			out_printf(out, "%*s", j == 0 ? 7 : 11, buf);
		}
		out_printf(out, "\n");
	}
}

/* The lines under the table: the limit, where K holds, the turn now. */
static void
handling_notes(struct out *out, const struct session *s,
    const struct tyre *ty, const struct calc_opts *o)
{
	struct mdl_opt lr, am;
	const char *why;
	char b1[FMT_NUMLEN], b2[FMT_NUMLEN], b3[FMT_NUMLEN], b4[FMT_NUMLEN];

	switch (tyre_limit(&s->veh, ty)) {
	case 1:
		out_printf(out, "limit understeer: the front axle saturates "
		    "first, at Ay/g = mu_f = %s\n", fmt_num(b1, ty->mu_f));
		break;
	case -1:
		out_printf(out, "limit oversteer: the rear axle saturates "
		    "first, by Ay/g = mu_r = %s: a spin\n", fmt_num(b1,
		    ty->mu_r));
		break;
	default:
		out_printf(out, "%s\n", ty->kind == TYRE_FIALA ?
		    "neutral at the limit: both axles saturate together" :
		    "linear tyre: H = K Ay/g at every Ay, no limit (set tyre "
		    "fiala for a saturating one)");
		break;
	}
	if (tyre_Ay_max(&s->veh, ty, &o->law[0], s->u, &am, &why) == 0 &&
	    am.none == NULL)
		out_printf(out, "largest steady Ay at u = %s m/s: Ay_max = %s "
		    "g\n", fmt_num(b1, s->u), fmt_num(b2, am.value));
	if (tyre_linear_range(&s->veh, ty, &lr, &why) == 0) {
		if (lr.none == NULL)
			out_printf(out, "the linear K = %s deg/g is within 10%% "
			    "of K_local up to Ay/g = %s\n", fmt_num(b1,
			    veh_K(&s->veh) / MDL_DEG), fmt_num(b2, lr.value));
		else
			out_printf(out, "K against K_local: %s\n", lr.none);
	}
	if (s->ro_ok && s->ro.Ay_ss.none == NULL)
		out_printf(out, "now (df = %s deg, u = %s m/s): Ay/g = %s, "
		    "K_local = %s deg/g (dashed)\n", fmt_num(b1, s->df /
		    MDL_DEG), fmt_num(b2, s->u), fmt_num(b3,
		    fabs(s->ro.Ay_ss.value) / MDL_G), fmt_num(b4,
		    s->ro.K_local.value / MDL_DEG));
	else
		out_printf(out, "now (df = %s deg): no steady turn: %s\n",
		    fmt_num(b1, s->df / MDL_DEG), s->ro_ok ?
		    s->ro.Ay_ss.none : s->ro_why);
}

/*
 * The diagram at n levels of Ay/g from y0 to y1, printed with its notes
 * and plotted unless --no-plot; kept as the last dataset.
 */
static enum cmd_retval
handling_run(struct session *s, struct calc_opts *o, int front, double y0,
    double y1, int n, struct out *out, char **cause)
{
	struct dataset *ds;
	struct tyre ty;
	char title[256], name[96], tt[64], b1[FMT_NUMLEN];
	double hl[1];
	int l, p, nhl;

	session_tyre(s, &ty);
	session_tyre_text(s, tt, sizeof tt);
	if (front)
		snprintf(title, sizeof title, "handling: df - L/R, law %s, u = "
		    "%s m/s%s", o->lawname[0], fmt_num(b1, s->u), tt);
	else
		snprintf(title, sizeof title, "handling: (df - dr) - L/R%s", tt);
	ds = dataset_new(DATASET_HANDLING, (size_t)n, s, title);
	ds->xcol = dataset_add(ds, "Ay/g", "-", "Ay/g");
	dataset_add(ds, "H", "deg", "(df - dr) - L/R");
	dataset_add(ds, "K_local", "deg/g", "K_local");
	dataset_add(ds, "K*Ay/g", "deg", "linear, K");
	dataset_add(ds, "Ay/g_lin", "-", "linear");
	for (l = 0; front && l < o->nlaw; l++) {
		calc_colname(name, sizeof name, "df-L/R", l == 0 ? NULL :
		    o->lawname[l]);
		dataset_add(ds, name, "deg", o->lawname[l]);
	}
	if (handling_fill(ds, s, &ty, o, front, y0, y1, cause) != 0) {
		dataset_free(ds);
		calc_opts_free(o);
		return (CMD_ERROR);
	}
	/* Ay/g up, the steer across: the x column of the panel is H */
	p = dataset_add_panel(ds, "Ay/g", 0);
	ds->panel[p].xcol = front ? 5 : 1;
	dataset_panel_add(ds, p, 0);
	dataset_panel_add(ds, p, 4);
	out_printf(out, "%s\n", title);
	handling_table(out, ds);
	handling_notes(out, s, &ty, o);
	nhl = 0;
	if (s->ro_ok && s->ro.Ay_ss.none == NULL)
		hl[nhl++] = fabs(s->ro.Ay_ss.value) / MDL_G;
	if (!o->noplot && calc_plot(ds, p, o, out, hl, nhl, nhl > 0 ?
	    "dashed: the steady turn now" : NULL, cause) != 0) {
		dataset_free(ds);
		calc_opts_free(o);
		return (CMD_ERROR);
	}
	return (calc_finish(s, ds, -1, o, out, cause));
}

/* Compute, print and keep the handling diagram. */
static enum cmd_retval
cmd_handling_exec(struct session *s, int argc, char **argv,
    struct out *out, char **cause)
{
	struct calc_opts o;
	struct tyre ty;
	enum cmd_retval rv;
	char **v;
	int front, n;

	v = handling_front(argc, argv, &n, &front);
	if (calc_parse(s, n, v, CALC_OPT_PLOT | (front ? CALC_OPT_VS : 0), &o,
	    cause) != 0) {
		free(v);
		return (CMD_ERROR);
	}
	if (o.npos > 0) {
		xasprintf(cause, "too many arguments; usage: %s %s",
		    cmd_handling_entry.name, cmd_handling_entry.usage);
		calc_opts_free(&o);
		free(v);
		return (CMD_ERROR);
	}
	session_tyre(s, &ty);
	rv = handling_run(s, &o, front, 0, cmd_handling_top(&ty), HANDLING_N,
	    out, cause);
	free(v);
	return (rv);
}

/* sweep Ay FROM TO N [g]: the diagram's table, df - L/R for each law. */
enum cmd_retval
cmd_handling_sweep(struct session *s, int argc, char **argv,
    struct out *out, char **cause)
{
	struct calc_opts o;
	struct tyre ty;
	double y0, y1, top;
	const char *why;
	int n;

	if (calc_parse(s, argc, argv, CALC_OPT_PLOT | CALC_OPT_VS, &o,
	    cause) != 0)
		return (CMD_ERROR);
	if (o.npos < 4 || o.npos > 5 || (o.npos == 5 &&
	    strcmp(o.pos[4], "g") != 0)) {
		xasprintf(cause, "usage: sweep Ay FROM TO N [g]");
		goto fail;
	}
	session_tyre(s, &ty);
	top = ty.kind == TYRE_FIALA ? fmin(ty.mu_f, ty.mu_r) : 2.0;
	if (units_number(o.pos[1], &y0, &why) != 0 ||
	    units_number(o.pos[2], &y1, &why) != 0 || !(y0 >= 0) ||
	    !(y1 > y0) || !(y1 < top || (ty.kind != TYRE_FIALA && y1 <= top))) {
		xasprintf(cause, "sweep Ay: FROM and TO must be numbers with 0 "
		    "<= FROM < TO %s %g g (%s)", ty.kind == TYRE_FIALA ? "<" :
		    "<=", top, ty.kind == TYRE_FIALA ? "the first axle's limit, "
		    "min(mu_f, mu_r)" : "the range of the linear tyre here");
		goto fail;
	}
	n = atoi(o.pos[3]);
	if (n < 2 || n > 500 || strspn(o.pos[3], "0123456789") !=
	    strlen(o.pos[3])) {
		xasprintf(cause, "sweep Ay: N must be a whole number from 2 to "
		    "500");
		goto fail;
	}
	return (handling_run(s, &o, 1, y0, y1, n, out, cause));
fail:
	calc_opts_free(&o);
	return (CMD_ERROR);
}
