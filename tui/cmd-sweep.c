/*
 * cmd-sweep.c -- sweep: the readouts k, t*, t90_r, t90_Ay, r_ss and
 * Ay_ss, and the rear steer angle dr = k df, then the steady-state gains
 * per unit df and the poles' wn and zeta, over a range of front steer
 * steps df or of speeds u, as two tables and a plot of one or more
 * columns (the paper's Figures 1, 8a and 8b, k against speed for the
 * zero-sideslip law, and the yaw-rate gain peaking at u_char).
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

#define SWEEP_NMAX	500	/* most points in a sweep */
#define SWEEP_NCOL	12
#define SWEEP_NMAIN	7	/* the columns of the first table; then the gains */

static enum cmd_retval cmd_sweep_exec(struct session *, int, char **,
			    struct out *, char **);

const struct cmd_entry cmd_sweep_entry = {
	.name = "sweep",
	.alias = NULL,
	.lower = 4,
	.upper = -1,
	.usage = "df|u FROM TO N [UNIT] [--plot COL[,COL...]] [--vs LAW]... "
	    "[--size WxH] [--ascii] [--no-plot] [--ylim LO HI] [--title TEXT] "
	    "| "
	    "Ay FROM TO N [g] [--vs LAW]...",
	.help = "tabulate k, t*, t90_r, t90_Ay, r_ss, Ay_ss, dr and the gains "
	    "over a range of df or u",
	.exec = cmd_sweep_exec,
	.complete = { CMD_C_WORDS },
	.words = "df u Ay"
};

/* The columns of a sweep, in the order of sweep_cols. */
enum { COL_K, COL_TSTAR, COL_T90R, COL_T90AY, COL_RSS, COL_AYSS, COL_DR,
	COL_RGAIN, COL_AYGAIN, COL_BGAIN, COL_WN, COL_ZETA };

/* The columns of a sweep: name, unit, display scale from SI. */
static const struct {
	const char *name;
	const char *unit;
	double scale;
} sweep_cols[SWEEP_NCOL] = {
	{ "k", "-", 1 },
	{ "t*", "s", 1 },
	{ "t90_r", "s", 1 },
	{ "t90_Ay", "s", 1 },
	{ "r_ss", "deg/s", 1 / MDL_DEG },
	{ "Ay_ss", "g", 1 / MDL_G },
	{ "dr", "deg", 1 / MDL_DEG },
	{ "rgain", "1/s", 1 },		/* r_ss / df */
	{ "Aygain", "g/deg", MDL_DEG / MDL_G },	/* Ay_ss / df */
	{ "bgain", "-", 1 },		/* beta_ss / df */
	{ "wn", "rad/s", 1 },
	{ "zeta", "-", 1 },
};

/* The column a name (or alias) names, or -1. */
static int
sweep_colfind(const char *s)
{
	int i;

	if (strcmp(s, "tstar") == 0)
		return (COL_TSTAR);
	for (i = 0; i < SWEEP_NCOL; i++) {
		if (strcmp(s, sweep_cols[i].name) == 0)
			return (i);
	}
	return (-1);
}

/* Parse the --plot list into column numbers; returns how many. */
static int
sweep_parse_series(const char *s, int *cols, char **cause)
{
	char *copy, *p, *next;
	int n = 0, c;

	copy = xstrdup(s);
	for (p = copy; p != NULL; p = next) {
		if ((next = strchr(p, ',')) != NULL)
			*next++ = '\0';
		if ((c = sweep_colfind(p)) < 0) {
			n = calc_bad(cause, "unknown column ", p, "; allowed "
			    "are k, t*, t90_r, t90_Ay, r_ss, Ay_ss, dr, rgain, "
			    "Aygain, bgain, wn, zeta");
			break;
		}
		if (n == SWEEP_NCOL)
			break;
		cols[n++] = c;
		if (n > 1 && strcmp(sweep_cols[c].unit,
		    sweep_cols[cols[0]].unit) != 0) {
			xasprintf(cause, "--plot: %s [%s] and %s [%s] have "
			    "different units and cannot share a plot",
			    sweep_cols[cols[0]].name, sweep_cols[cols[0]].unit,
			    sweep_cols[c].name, sweep_cols[c].unit);
			n = -1;
			break;
		}
	}
	free(copy);
	return (n);
}

/* Store one readout, NaN where it does not exist; keep the first reason. */
static void
sweep_store(double *v, const struct mdl_opt *m, double scale,
    const char **why)
{
	if (m->none != NULL) {
		*v = NAN;
		if (*why == NULL)
			*why = m->none;
	} else
		*v = m->value * scale;
}

/* Has a column before j the same reason as column j? */
static int
sweep_seen(const char *const *why, int j)
{
	int i;

	for (i = 0; i < j; i++)
		if (why[i] != NULL && strcmp(why[i], why[j]) == 0)
			return (1);
	return (0);
}

/* Print columns [j0, j1) of the session law's table: names, units, rows. */
static void
sweep_block(struct out *out, const struct dataset *ds, size_t c0, int j0,
    int j1)
{
	char buf[FMT_NUMLEN], unit[32];
	const struct dataset_col *xc = &ds->col[ds->xcol];
	size_t i;
	int j, xw = 9, cw = 10;

	/*
	 * Narrower columns where the output is narrower than the table; a
	 * column is one wider than the longest number (-0.03411), so that
	 * two numbers never run together.
	 */
	if (out->width > 0 && xw + (j1 - j0) * cw > out->width) {
		xw = 8;
		cw = 9;
	}
	out_printf(out, "%*s", xw, xc->name);
	for (j = j0; j < j1; j++)
		out_printf(out, "%*s", cw, sweep_cols[j].name);
	out_printf(out, "\n");
	snprintf(unit, sizeof unit, "[%s]", xc->unit);
	out_printf(out, "%*s", xw, unit);
	for (j = j0; j < j1; j++) {
		snprintf(unit, sizeof unit, "[%s]", sweep_cols[j].unit);
		out_printf(out, "%*s", cw, unit);
	}
	out_printf(out, "\n");
	for (i = 0; i < ds->n; i++) {
		out_printf(out, "%*s", xw, fmt_num(buf, xc->v[i]));
		for (j = j0; j < j1; j++)
			out_printf(out, "%*s", cw,
			    fmt_num(buf, ds->col[c0 + (size_t)j].v[i]));
		out_printf(out, "\n");
	}
}

/* One line per reason among columns [j0, j1), naming every column it blanks. */
static void
sweep_reasons(struct out *out, const char *const *why, int j0, int j1)
{
	int i, j;

	for (j = j0; j < j1; j++) {
		if (why[j] == NULL || sweep_seen(why + j0, j - j0))
			continue;
		out_printf(out, "  %s", sweep_cols[j].name);
		for (i = j + 1; i < j1; i++)
			if (why[i] != NULL && strcmp(why[i], why[j]) == 0)
				out_printf(out, ", %s", sweep_cols[i].name);
		out_printf(out, " none: %s\n", why[j]);
	}
}

/*
 * Print the table of the session's law, then its gains: r_ss, Ay_ss and
 * beta_ss per unit df, wn and zeta.
 */
static void
sweep_table(struct out *out, const struct dataset *ds, size_t c0,
    const char *const *why)
{
	sweep_block(out, ds, c0, 0, SWEEP_NMAIN);
	sweep_reasons(out, why, 0, SWEEP_NMAIN);
	out_printf(out, "\ngains (per unit df) and the poles' wn, zeta:\n");
	sweep_block(out, ds, c0, SWEEP_NMAIN, SWEEP_NCOL);
	sweep_reasons(out, why, SWEEP_NMAIN, SWEEP_NCOL);
}

/* Print the plotted columns side by side for every law. */
static void
sweep_compare(struct out *out, const struct dataset *ds,
    const struct dataset_panel *pp)
{
	char buf[FMT_NUMLEN], head[32];
	const struct dataset_col *xc = &ds->col[ds->xcol];
	size_t i;
	int j;

	snprintf(head, sizeof head, "%s [%s]", xc->name, xc->unit);
	out_printf(out, "%12s", head);
	for (j = 0; j < pp->ny; j++)
		out_printf(out, " %15.15s", ds->col[pp->y[j]].label);
	out_printf(out, "\n");
	for (i = 0; i < ds->n; i++) {
		out_printf(out, "%12s", fmt_num(buf, xc->v[i]));
		for (j = 0; j < pp->ny; j++)
			out_printf(out, " %15s",
			    fmt_num(buf, ds->col[pp->y[j]].v[i]));
		out_printf(out, "\n");
	}
}

/* A sweep: what it runs over, and the columns it computed. */
struct sweep {
	const char *var;	/* "df" or "u" */
	int byu;		/* over the speed, else the steer */
	double from, to;	/* the range [m/s or rad] */
	int n;			/* points */
	int cols[SWEEP_NCOL];	/* the plotted columns */
	int ncols;
	size_t c0[DATASET_MAX_LAWS];			/* first column of each law */
	const char *none[DATASET_MAX_LAWS][SWEEP_NCOL];	/* why not */
};

/* Read the sweep's variable, range, count, unit and --plot columns. */
static int
sweep_parse(const struct calc_opts *o, struct sweep *sw, char **cause)
{
	const struct unit *un;
	const char *why;
	char b1[FMT_NUMLEN], b2[FMT_NUMLEN];

	if (o->npos < 4 || o->npos > 5) {
		xasprintf(cause, "expected df or u, FROM, TO, N and an "
		    "optional unit; usage: %s %s", cmd_sweep_entry.name,
		    cmd_sweep_entry.usage);
		return (-1);
	}
	sw->var = o->pos[0];
	if (strcmp(sw->var, "u") == 0)
		sw->byu = 1;
	else if (strcmp(sw->var, "df") == 0)
		sw->byu = 0;
	else
		return (calc_bad(cause, "cannot sweep ", sw->var,
		    "; allowed are df and u"));
	if (calc_number(o->pos[1], &sw->from, "sweep FROM", cause) != 0 ||
	    calc_number(o->pos[2], &sw->to, "sweep TO", cause) != 0 ||
	    (sw->n = calc_count(o->pos[3], 2, SWEEP_NMAX, "sweep N",
	    cause)) < 0)
		return (-1);
	if ((un = calc_unit(sw->byu ? UNIT_SPEED : UNIT_ANGLE,
	    o->npos == 5 ? o->pos[4] : sw->byu ? "m/s" : "deg", sw->var,
	    cause)) == NULL)
		return (-1);
	if (!(sw->from < sw->to)) {
		xasprintf(cause, "sweep FROM must be below TO (got %s to %s)",
		    fmt_num(b1, sw->from), fmt_num(b2, sw->to));
		return (-1);
	}
	sw->from *= un->si;
	sw->to *= un->si;
	if (sw->byu && veh_validate_speed(sw->from, &why) != 0) {
		xasprintf(cause, "sweep u from %s m/s: %s",
		    fmt_num(b1, sw->from), why);
		return (-1);
	}
	sw->ncols = 1;
	sw->cols[0] = sw->byu ? COL_K : COL_T90R;
	if (o->series != NULL &&
	    (sw->ncols = sweep_parse_series(o->series, sw->cols, cause)) < 0)
		return (-1);
	if (sw->ncols * o->nlaw > PLOT_MAX_SERIES) {
		xasprintf(cause, "--plot: %d columns for %d laws make more "
		    "than %d curves", sw->ncols, o->nlaw, PLOT_MAX_SERIES);
		return (-1);
	}
	return (0);
}

/* The sweep's dataset: the x column and seven columns for every law. */
static struct dataset *
sweep_new(const struct session *s, const struct calc_opts *o,
    struct sweep *sw)
{
	struct dataset *ds;
	char title[256], name[96], label[96], b1[FMT_NUMLEN],
	    b2[FMT_NUMLEN], b3[FMT_NUMLEN];
	double show = sw->byu ? 1 : MDL_DEG;	/* SI per shown unit */
	int j, l;

	snprintf(title, sizeof title, "sweep of %s from %s to %s %s: law %s, "
	    "%s = %s %s", sw->var, fmt_num(b1, sw->from / show),
	    fmt_num(b2, sw->to / show), sw->byu ? "m/s" : "deg",
	    o->lawname[0], sw->byu ? "df" : "u",
	    fmt_num(b3, sw->byu ? s->df / MDL_DEG : s->u),
	    sw->byu ? "deg" : "m/s");
	ds = dataset_new(DATASET_SWEEP, (size_t)sw->n, s, title);
	ds->xcol = dataset_add(ds, sw->var, sw->byu ? "m/s" : "deg", sw->var);
	for (l = 0; l < o->nlaw; l++) {
		sw->c0[l] = ds->ncol;
		for (j = 0; j < SWEEP_NCOL; j++) {
			calc_colname(name, sizeof name, sweep_cols[j].name,
			    l == 0 ? NULL : o->lawname[l]);
			snprintf(label, sizeof label, "%s%s%s",
			    sw->ncols > 1 ? sweep_cols[j].name : "",
			    sw->ncols > 1 ? ", " : "", o->lawname[l]);
			dataset_add(ds, name, sweep_cols[j].unit, label);
			sw->none[l][j] = NULL;
		}
	}
	return (ds);
}

/* Compute every row of the sweep for every law. */
static int
sweep_fill(struct dataset *ds, const struct session *s,
    const struct calc_opts *o, struct sweep *sw, char **cause)
{
	struct mdl_readouts ro;
	struct tyre ty;
	const char *why;
	char b1[FMT_NUMLEN];
	double x, u, df, *xv, v[SWEEP_NCOL];
	size_t i;
	int j, l;

	session_tyre(s, &ty);
	xv = dataset_col(ds, ds->xcol);
	for (i = 0; i < (size_t)sw->n; i++) {
		x = sw->from + (sw->to - sw->from) * (double)i /
		    (double)(sw->n - 1);
		xv[i] = sw->byu ? x : x / MDL_DEG;
		u = sw->byu ? x : s->u;
		df = sw->byu ? s->df : x;
		for (l = 0; l < o->nlaw; l++) {
			if (mdl_update(&s->veh, &o->law[l], u, df, &ro,
			    &why) != 0 || tyre_readouts(&s->veh, &ty,
			    &o->law[l], u, df, &ro, &why) != 0) {
				xasprintf(cause, "law %s at %s = %s %s: %s",
				    o->lawname[l], sw->var, fmt_num(b1, xv[i]),
				    sw->byu ? "m/s" : "deg", why);
				return (-1);
			}
			/* a row where the law has no k is none; the sweep goes on */
			v[COL_K] = ro.k;
			if (ro.k_none != NULL && sw->none[l][COL_K] == NULL)
				sw->none[l][COL_K] = ro.k_none;
			/* the rear steer of the steady turn: k df + kr r_ss */
			v[COL_DR] = ro.k * df;
			if (o->law[l].kr != 0)
				v[COL_DR] += ro.r_ss.none == NULL ?
				    o->law[l].kr * ro.r_ss.value : NAN;
			v[COL_DR] *= sweep_cols[COL_DR].scale;
			if (!isfinite(v[COL_DR]) && sw->none[l][COL_DR] == NULL)
				sw->none[l][COL_DR] = ro.k_none != NULL ?
				    ro.k_none : ro.r_ss.none;
			sweep_store(&v[COL_TSTAR], &ro.tstar, 1,
			    &sw->none[l][COL_TSTAR]);
			sweep_store(&v[COL_T90R], &ro.t90_r, 1,
			    &sw->none[l][COL_T90R]);
			sweep_store(&v[COL_T90AY], &ro.t90_Ay, 1,
			    &sw->none[l][COL_T90AY]);
			sweep_store(&v[COL_RSS], &ro.r_ss,
			    sweep_cols[COL_RSS].scale, &sw->none[l][COL_RSS]);
			sweep_store(&v[COL_AYSS], &ro.Ay_ss,
			    sweep_cols[COL_AYSS].scale, &sw->none[l][COL_AYSS]);
			/* the gains: per unit df, none with no front steer */
			sweep_store(&v[COL_RGAIN], &ro.r_ss, 1 / df,
			    &sw->none[l][COL_RGAIN]);
			sweep_store(&v[COL_AYGAIN], &ro.Ay_ss,
			    sweep_cols[COL_AYGAIN].scale / df,
			    &sw->none[l][COL_AYGAIN]);
			sweep_store(&v[COL_BGAIN], &ro.beta_ss, 1 / df,
			    &sw->none[l][COL_BGAIN]);
			sweep_store(&v[COL_WN], &ro.wn, 1, &sw->none[l][COL_WN]);
			sweep_store(&v[COL_ZETA], &ro.zeta, 1,
			    &sw->none[l][COL_ZETA]);
			if (df == 0) {
				v[COL_RGAIN] = v[COL_AYGAIN] = v[COL_BGAIN] =
				    NAN;
				for (j = COL_RGAIN; j <= COL_BGAIN; j++)
					if (sw->none[l][j] == NULL)
						sw->none[l][j] = "no front "
						    "steer: no gain per df";
			}
			for (j = 0; j < SWEEP_NCOL; j++)
				ds->col[sw->c0[l] + (size_t)j].v[i] = v[j];
		}
	}
	return (0);
}

/* Add the panel of the plotted columns of every law; its index. */
static int
sweep_panel(struct dataset *ds, const struct calc_opts *o,
    const struct sweep *sw)
{
	char ylabel[64];
	int j, l, p;

	if (sw->ncols == 1)
		snprintf(ylabel, sizeof ylabel, "%s [%s]",
		    sweep_cols[sw->cols[0]].name,
		    sweep_cols[sw->cols[0]].unit);
	else
		snprintf(ylabel, sizeof ylabel, "[%s]",
		    sweep_cols[sw->cols[0]].unit);
	p = dataset_add_panel(ds, ylabel, 0);
	for (l = 0; l < o->nlaw; l++) {
		for (j = 0; j < sw->ncols; j++)
			dataset_panel_add(ds, p, sw->c0[l] +
			    (size_t)sw->cols[j]);
	}
	return (p);
}

/* Print the session law's table, then the plotted columns by law. */
static void
sweep_print(struct out *out, const struct dataset *ds,
    const struct calc_opts *o, const struct sweep *sw, int p)
{
	int j, l;

	out_printf(out, "%s\n", ds->title);
	sweep_table(out, ds, sw->c0[0], sw->none[0]);
	if (o->nlaw == 1)
		return;
	out_printf(out, "\nby law:\n");
	sweep_compare(out, ds, &ds->panel[p]);
	for (l = 1; l < o->nlaw; l++) {
		for (j = 0; j < sw->ncols; j++) {
			if (sw->none[l][sw->cols[j]] != NULL)
				out_printf(out, "  %s.%s none: %s\n",
				    sweep_cols[sw->cols[j]].name,
				    o->lawname[l], sw->none[l][sw->cols[j]]);
		}
	}
}

/* Compute, print and keep a sweep. */
static enum cmd_retval
cmd_sweep_exec(struct session *s, int argc, char **argv, struct out *out,
    char **cause)
{
	struct calc_opts o;
	struct sweep sw;
	struct dataset *ds;
	int p;

	if (argc > 1 && strcmp(argv[1], "Ay") == 0)
		return (cmd_handling_sweep(s, argc, argv, out, cause));
	if (calc_parse(s, argc, argv, CALC_OPT_PLOT | CALC_OPT_VS |
	    CALC_OPT_SERIES, &o, cause) != 0)
		return (CMD_ERROR);
	if (sweep_parse(&o, &sw, cause) != 0) {
		calc_opts_free(&o);
		return (CMD_ERROR);
	}
	ds = sweep_new(s, &o, &sw);
	if (sweep_fill(ds, s, &o, &sw, cause) != 0) {
		dataset_free(ds);
		calc_opts_free(&o);
		return (CMD_ERROR);
	}
	p = sweep_panel(ds, &o, &sw);
	sweep_print(out, ds, &o, &sw, p);
	return (calc_finish(s, ds, p, &o, out, cause));
}
