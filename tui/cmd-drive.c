/*
 * cmd-drive.c -- drive: a manoeuvre beyond the step (a sine, a lane
 * change, a ramp, or the step itself) for the session's law and any --vs
 * laws: the path of the cg on the road with the car drawn along it, or
 * one quantity against time, and where each car ends up and its peaks.
 */

#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"

#include "cmd.h"
#include "course.h"
#include "dataset.h"
#include "fmt.h"
#include "manoeuvre.h"
#include "util.h"

#define DRIVE_HEIGHT	20	/* default plot height [rows] */

static enum cmd_retval cmd_drive_exec(struct session *, int, char **,
			    struct out *, char **);

const struct cmd_entry cmd_drive_entry = {
	.name = "drive",
	.alias = NULL,
	.lower = 0,
	.upper = -1,
	.usage = "step | sine F [Hz] [N] | lane-change [T [s]] | "
	    "ramp RATE [deg/s] [--time T] [--vs LAW]... "
	    "[--plot path|r|Ay|beta|psi|df|dr] [--equal] [--size WxH] "
	    "[--ascii] [--no-plot] [--ylim LO HI] [--title TEXT] | iso3888-1 | "
	    "iso3888-2 "
	    "[--driver TP TD [G]] [--line centre|margin] [--fastest [U0 U1]] "
	    "[--vs LAW]... [--plot path|df|r|Ay|beta]",
	.help = "drive a manoeuvre: the path on the road, where the car "
	    "ends up and its peaks; or an ISO 3888 course of cones with a "
	    "preview driver that follows the lanes' centres (conservative: "
	    "real drivers use the lanes' widths)",
	.exec = cmd_drive_exec,
	.complete = { CMD_C_WORDS },
	.words = "step sine lane-change ramp iso3888-1 iso3888-2"
};

/* The plots --plot names, as a bit per drv_var (DRV_T: the path). */
static int
drive_select(const char *list, int *sel, char **cause)
{
	const char *p, *e;
	size_t len;
	int k, found;

	*sel = 0;
	for (p = list;; p = e + 1) {
		e = strchr(p, ',');
		len = e != NULL ? (size_t)(e - p) : strlen(p);
		found = 0;
		if (len == 4 && strncmp(p, "path", 4) == 0) {
			*sel |= 1 << DRV_T;
			found = 1;
		}
		for (k = DRV_DF; k <= DRV_PSI && !found; k++) {
			if (strlen(drv_vars[k].name) == len &&
			    strncmp(p, drv_vars[k].name, len) == 0) {
				*sel |= 1 << k;
				found = 1;
			}
		}
		if (!found) {
			calc_bad(cause, "unknown plot ", list, "; allowed are "
			    "path, r, Ay, beta, psi, df, dr (or several, "
			    "comma-separated)");
			return (-1);
		}
		if (e == NULL)
			return (0);
	}
}

/* Warn of each law that leaves the car unstable: its path is a spin. */
static void
drive_unstable(struct out *out, const struct session *s,
    const struct calc_opts *o)
{
	char why[128];
	int j;

	for (j = 0; j < o->nlaw; j++)
		if (drv_unstable(&o->veh[j], &o->law[j], s->u, 0, why,
		    sizeof why))
			out_printf(out, "warning: %s %s is %s: the car spins, "
			    "its path is not the manoeuvre\n",
			    calc_row_kind(o, j), o->lawname[j], why);
}

/* Print the end point and the peaks of each law as NAME = VALUE UNIT. */
static void
drive_metrics(struct out *out, const struct drv_set *set)
{
	char name[96], b1[FMT_NUMLEN];
	int j, k;

	for (j = 0; j < set->nlaw; j++) {
		const struct drive_metrics *m = &set->run[j].met;
		const struct {
			const char *name;
			double v;
			const char *unit;
		} row[6] = {
			{ "x_end", m->x_end, "m" },
			{ "y_end", m->y_end, "m" },
			{ "psi_end", m->psi_end * MDL_DEG_PER_RAD, "deg" },
			{ "beta_peak", m->beta_peak * MDL_DEG_PER_RAD, "deg" },
			{ "r_peak", m->r_peak * MDL_DEG_PER_RAD, "deg/s" },
			{ "Ay_peak", m->Ay_peak / MDL_G, "g" },
		};

		for (k = 0; k < 6; k++) {
			calc_colname(name, sizeof name, row[k].name,
			    j == 0 ? NULL : set->run[j].lawname);
			out_printf(out, "%s = %s %s\n", name,
			    fmt_num(b1, row[k].v), row[k].unit);
		}
	}
}

/* The dataset of a drive: every quantity of every law, and its panels. */
static struct dataset *
drive_dataset(const struct session *s, const struct drv_set *set,
    const char *title, int sel)
{
	struct dataset *ds;
	char name[96], ylabel[64];
	size_t n, i, c0;
	int j, k, p;

	/* laws share the time grid unless their delays cut it apart */
	n = set->run[0].n;
	for (j = 1; j < set->nlaw; j++)
		if (set->run[j].n != n)
			n = 0;
	ds = dataset_new(DATASET_DRIVE, n > 0 ? n : set->run[0].n, s, title);
	ds->drive = 1;
	ds->man = set->man;
	ds->span = set->span;
	for (j = 0; j < set->nlaw; j++)
		ds->met[j] = set->run[j].met;
	ds->xcol = dataset_add(ds, "t", "s", "t");
	for (i = 0; i < ds->n; i++)
		ds->col[ds->xcol].v[i] = set->run[0].v[DRV_T][i];
	for (j = 0; j < set->nlaw; j++) {
		const struct drv_run *r = &set->run[j];

		for (k = DRV_DF; k < DRV_NVAR; k++) {
			calc_colname(name, sizeof name, drv_vars[k].name,
			    j == 0 ? NULL : r->lawname);
			c0 = dataset_add(ds, name, drv_vars[k].unit,
			    r->lawname);
			for (i = 0; i < ds->n; i++)
				ds->col[c0].v[i] = drv_vars[k].scale *
				    (n > 0 ? r->v[k][i] : drv_value(r,
				    (enum drv_var)k, ds->col[ds->xcol].v[i]));
		}
	}
	/* the columns of law j's quantity k */
#define COL(j, k)	((size_t)(1 + (j) * (DRV_NVAR - 1) + (k) - DRV_DF))
	for (k = DRV_T; k <= DRV_PSI && ds->npanel < DATASET_MAX_PANELS;
	    k++) {
		if (!(sel & (1 << k)))
			continue;
		if (k == DRV_T) {
			p = dataset_add_panel(ds, "y [m]", 0);
			ds->panel[p].xcol = (int)COL(0, DRV_X);
			ds->panel[p].equal = 1;
			for (j = 0; j < set->nlaw; j++)
				dataset_panel_add(ds, p, COL(j, DRV_Y));
			continue;
		}
		snprintf(ylabel, sizeof ylabel, "%s [%s]", drv_vars[k].name,
		    drv_vars[k].unit);
		p = dataset_add_panel(ds, ylabel, 0);
		for (j = 0; j < set->nlaw; j++)
			dataset_panel_add(ds, p, COL(j, k));
	}
#undef COL
	return (ds);
}

/* Print the plots selected. */
static int
drive_plots(const struct drv_set *set, const struct dataset *ds,
    const struct calc_opts *o, struct out *out, char **cause)
{
	struct plot_grid g;
	int p, w, h;

	for (p = 0; p < ds->npanel; p++) {
		if (!ds->panel[p].equal) {
			if (calc_plot(ds, p, o, out, NULL, 0, NULL, cause) != 0)
				return (-1);
			continue;
		}
		calc_size(o, out, DRIVE_HEIGHT, &w, &h);
		if (drv_path_plot(set, w, h, o->ascii || out->ascii, o->title,
		    NAN, &g, cause) != 0)
			return (-1);
		calc_print_grid(out, &g);
	}
	return (0);
}

/* Drive, print, and keep the drive for car, export and the screen. */
static enum cmd_retval
cmd_drive_exec(struct session *s, int argc, char **argv, struct out *out,
    char **cause)
{
	struct calc_opts o;
	struct drive_man man;
	struct drv_set *set;
	struct tyre ty;
	struct dataset *ds;
	char title[256], what[64], tt[64];
	char b1[FMT_NUMLEN], b2[FMT_NUMLEN], b3[FMT_NUMLEN];
	int sel;

	if (argc >= 2 && strncmp(argv[1], "iso3888", 7) == 0)
		return (cmd_course_exec(s, argc, argv, out, cause));
	if (calc_parse(s, argc, argv, CALC_OPT_PLOT | CALC_OPT_VS |
	    CALC_OPT_TIME | CALC_OPT_SERIES | CALC_OPT_EQUAL | CALC_OPT_CARS,
	    &o, cause) != 0)
		return (CMD_ERROR);
	sel = 1 << DRV_T;
	if (drv_parse(o.npos, o.pos, &man, cause) < 0 ||
	    (o.series != NULL && drive_select(o.series, &sel, cause) != 0)) {
		calc_opts_free(&o);
		return (CMD_ERROR);
	}
	set = xcalloc(1, sizeof *set);
	session_tyre(s, &ty);
	if (drv_compute(set, &s->veh, &ty, s->u, s->df, &man, drv_span(&man,
	    s->df, o.time), o.nlaw, o.law, o.lawname, o.veh, o.tyre,
	    cause) != 0) {
		free(set);
		calc_opts_free(&o);
		return (CMD_ERROR);
	}
	set->time = o.time;
	set->equal = o.equal;
	drv_describe(&man, what, sizeof what);
	session_tyre_text(s, tt, sizeof tt);
	snprintf(title, sizeof title, "drive: %s, law %s%s, u = %s m/s, df = "
	    "%s deg, 0 to %s s", what, o.lawname[0], tt, fmt_num(b1, s->u),
	    fmt_num(b2, s->df * MDL_DEG_PER_RAD), fmt_num(b3, set->span));
	ds = drive_dataset(s, set, title, sel);
	out_printf(out, "%s\n", title);
	drv_law_notes(out, o.law, o.nlaw);
	drive_unstable(out, s, &o);
	if (!o.noplot && drive_plots(set, ds, &o, out, cause) != 0) {
		dataset_free(ds);
		drv_free(set);
		free(set);
		calc_opts_free(&o);
		return (CMD_ERROR);
	}
	drive_metrics(out, set);
	if (s->drive != NULL) {
		drv_free(s->drive);
		free(s->drive);
	}
	s->drive = set;
	s->course_last = 0;
	return (calc_finish(s, ds, -1, &o, out, cause));
}
