/*
 * cmd-course.c -- drive iso3888-1|iso3888-2: the preview driver on an
 * ISO 3888 course for the session's law and any --vs laws, the cones
 * touched and the peaks, the path among the cones, and the fastest
 * clean speed.  Reached through the drive command.
 */

#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "model/model.h"

#include "cmd.h"
#include "course.h"
#include "dataset.h"
#include "fmt.h"
#include "session.h"
#include "util.h"

#define COURSE_HEIGHT	20	/* default plot height [rows] */
#define FAST_U0		10.0	/* default search from [m/s] */
#define FAST_U1		60.0	/* and to */

/* What the words beyond calc_parse's options asked for. */
struct crs_args {
	struct crs_spec spec;
	int fastest;
	double u0, u1;
};

/* Is the word a number (a value of an option, not the next option)? */
static int
crs_isnum(const char *w)
{
	return (w[0] != '\0' && strchr("0123456789.+-", w[0]) != NULL &&
	    strncmp(w, "--", 2) != 0);
}

/*
 * Take --driver TP TD [G], --fastest [U0 U1] and --line centre|margin
 * out of argv; what is left goes to calc_parse.
 */
static int
crs_take(int argc, char **argv, struct crs_args *a, int *nleft,
    char **left, char **cause)
{
	int i, n;
	double g;

	memset(a, 0, sizeof *a);
	a->spec.line = COURSE_CENTRE;
	driver_init(&a->spec.drv);
	a->u0 = FAST_U0;
	a->u1 = FAST_U1;
	for (n = 0, i = 0; i < argc; i++) {
		if (strcmp(argv[i], "--driver") == 0) {
			if (i + 2 >= argc) {
				xasprintf(cause, "--driver needs TP TD [G]: "
				    "the preview time and the lag [s], and "
				    "the gain [rad/m]");
				return (-1);
			}
			if (calc_number(argv[i + 1], &a->spec.drv.Tp,
			    "--driver TP", cause) != 0 ||
			    calc_number(argv[i + 2], &a->spec.drv.Td,
			    "--driver TD", cause) != 0)
				return (-1);
			i += 2;
			if (i + 1 < argc && crs_isnum(argv[i + 1])) {
				if (calc_number(argv[i + 1], &g,
				    "--driver G", cause) != 0)
					return (-1);
				a->spec.drv.G = g;
				i++;
			}
			continue;
		}
		if (strcmp(argv[i], "--fastest") == 0) {
			a->fastest = 1;
			if (i + 1 < argc && crs_isnum(argv[i + 1])) {
				if (i + 2 >= argc || !crs_isnum(argv[i + 2])) {
					xasprintf(cause, "--fastest takes no "
					    "speeds or two, U0 U1 [m/s]");
					return (-1);
				}
				if (calc_number(argv[i + 1], &a->u0,
				    "--fastest U0", cause) != 0 ||
				    calc_number(argv[i + 2], &a->u1,
				    "--fastest U1", cause) != 0)
					return (-1);
				if (!(a->u0 >= MDL_U_MIN && a->u1 >= a->u0 &&
				    a->u1 <= DRIVER_U_MAX)) {
					xasprintf(cause, "--fastest U0 U1: the "
					    "speeds must have %g <= U0 <= U1 <= "
					    "%g m/s (got %g to %g)", MDL_U_MIN,
					    DRIVER_U_MAX, a->u0, a->u1);
					return (-1);
				}
				i += 2;
			}
			continue;
		}
		if (strcmp(argv[i], "--line") == 0) {
			if (i + 1 < argc && strcmp(argv[i + 1], "centre") == 0)
				a->spec.line = COURSE_CENTRE;
			else if (i + 1 < argc &&
			    strcmp(argv[i + 1], "margin") == 0)
				a->spec.line = COURSE_MARGIN;
			else {
				xasprintf(cause, "--line needs centre (the "
				    "lanes' centres, the standard's) or margin "
				    "(the cg only as far as the lanes' edges "
				    "require)");
				return (-1);
			}
			i++;
			continue;
		}
		left[n++] = argv[i];
	}
	*nleft = n;
	return (0);
}

/* Print the figures of each law as NAME = VALUE UNIT. */
static void
crs_metrics(struct out *out, const struct crs_set *cs)
{
	char name[96], b1[FMT_NUMLEN], sides[96];
	int j, k;

	for (j = 0; j < cs->nlaw; j++) {
		const struct driver_metrics *m = &cs->run[j].met;
		const char *law = j == 0 ? NULL : cs->run[j].lawname;
		const struct {
			const char *name;
			double v;
			const char *unit;
		} row[6] = {
			{ "dev_max", m->dev_max, "m" },
			{ "df_peak", m->df_peak * MDL_DEG_PER_RAD, "deg" },
			{ "dr_peak", m->dr_peak * MDL_DEG_PER_RAD, "deg" },
			{ "beta_peak", m->beta_peak * MDL_DEG_PER_RAD, "deg" },
			{ "r_peak", m->r_peak * MDL_DEG_PER_RAD, "deg/s" },
			{ "Ay_peak", m->Ay_peak / MDL_G, "g" },
		};

		crs_sides(m->mask, sides, sizeof sides);
		calc_colname(name, sizeof name, "gates_hit", law);
		out_printf(out, "%s = %d (%s)\n", name, m->hits, sides);
		calc_colname(name, sizeof name, "passed", law);
		out_printf(out, "%s = %s%s\n", name, m->passed ? "yes" : "no",
		    m->reached ? "" : " (the car never reached the end)");
		for (k = 0; k < 6; k++) {
			calc_colname(name, sizeof name, row[k].name, law);
			out_printf(out, "%s = %s %s\n", name,
			    fmt_num(b1, row[k].v), row[k].unit);
		}
	}
}

/* The dataset of a run: every quantity of every law, y_ref and e_p. */
static struct dataset *
crs_dataset(const struct session *s, const struct crs_set *cs,
    const char *title)
{
	static const struct {
		const char *name, *unit;
		double scale;
	} extra[2] = { { "y_ref", "m", 1 }, { "e_p", "m", 1 } };
	struct dataset *ds;
	char name[96];
	size_t n, i, c0;
	int j, k, p;

	n = cs->run[0].n;
	for (j = 1; j < cs->nlaw; j++)
		if (cs->run[j].n < n)
			n = cs->run[j].n;
	ds = dataset_new(DATASET_DRIVE, n, s, title);
	ds->course = 1;
	ds->crs = cs->c;
	ds->drv = cs->spec.drv;
	for (j = 0; j < cs->nlaw; j++)
		ds->cmet[j] = cs->run[j].met;
	ds->xcol = dataset_add(ds, "t", "s", "t");
	for (i = 0; i < ds->n; i++)
		ds->col[ds->xcol].v[i] = cs->run[0].v[DRV_T][i];
	for (j = 0; j < cs->nlaw; j++) {
		const struct crs_run *r = &cs->run[j];

		for (k = DRV_DF; k < CRS_NVAR; k++) {
			const char *nm = k < DRV_NVAR ? drv_vars[k].name :
			    extra[k - DRV_NVAR].name;
			const char *un = k < DRV_NVAR ? drv_vars[k].unit :
			    extra[k - DRV_NVAR].unit;
			double sc = k < DRV_NVAR ? drv_vars[k].scale :
			    extra[k - DRV_NVAR].scale;

			calc_colname(name, sizeof name, nm,
			    j == 0 ? NULL : r->lawname);
			c0 = dataset_add(ds, name, un, r->lawname);
			for (i = 0; i < ds->n; i++)
				ds->col[c0].v[i] = sc * crs_value(r, k,
				    ds->col[ds->xcol].v[i]);
		}
	}
	p = dataset_add_panel(ds, "y [m]", 0);
	ds->panel[p].xcol = (int)(1 + DRV_X - DRV_DF);
	ds->panel[p].equal = 1;
	for (j = 0; j < cs->nlaw; j++)
		dataset_panel_add(ds, p, (size_t)(1 + j * (CRS_NVAR - 1) +
		    DRV_Y - DRV_DF));
	return (ds);
}

/*
 * The progress line of a long search, on a terminal's stderr once a
 * second is past (not under the full screen, whose terminal it is).
 */
struct crs_progress {
	int on;
	const char *law;
	struct timespec t0;
	int shown;
};

static void
crs_progress(void *arg, double u, int i, int n)
{
	struct crs_progress *p = arg;
	struct timespec now;
	char b1[FMT_NUMLEN];

	if (!p->on)
		return;
	clock_gettime(CLOCK_MONOTONIC, &now);
	if (!p->shown && (now.tv_sec - p->t0.tv_sec) +
	    (now.tv_nsec - p->t0.tv_nsec) * 1e-9 < 1)
		return;
	p->shown = 1;
	fprintf(stderr, "\rfastest: law %s, u = %s m/s (%d of at most %d) ",
	    p->law, fmt_num(b1, u), i + 1, n);
	fflush(stderr);
}

/* --fastest: the search for each law. */
static enum cmd_retval
crs_fastest(struct session *s, const struct crs_args *a,
    const struct calc_opts *o, struct out *out, char **cause)
{
	struct course c;
	struct tyre ty;
	struct driver_fastest f;
	struct crs_progress pr;
	char name[96], b1[FMT_NUMLEN], b2[FMT_NUMLEN], sides[96];
	const char *why;
	int j;

	if (course_init(&c, a->spec.kind, a->spec.line, &s->veh, s->W,
	    &why) != 0) {
		xasprintf(cause, "%s", why);
		return (CMD_ERROR);
	}
	session_tyre(s, &ty);
	out_printf(out, "fastest clean run: %s, %s line, driver T_p = %s s, "
	    "T_d = %s s, speeds %s to %s m/s by 0.25\n",
	    course_name(a->spec.kind), course_line_name(a->spec.line),
	    fmt_num(b1, a->spec.drv.Tp), fmt_num(b2, a->spec.drv.Td),
	    fmt_num(name, a->u0), fmt_num(sides, a->u1));
	pr.on = !s->opts.screen && isatty(STDERR_FILENO);
	clock_gettime(CLOCK_MONOTONIC, &pr.t0);
	for (j = 0; j < o->nlaw; j++) {
		pr.law = o->lawname[j];
		pr.shown = 0;
		if (driver_fastest(&c, &a->spec.drv, &s->veh, &ty, &o->law[j],
		    a->u0, a->u1, crs_progress, &pr, &f, &why) != 0) {
			xasprintf(cause, "%s", why);
			return (CMD_ERROR);
		}
		if (pr.shown)
			fprintf(stderr, "\r\033[K");
		pr.shown = 0;
		calc_colname(name, sizeof name, "u_fastest",
		    j == 0 ? NULL : o->lawname[j]);
		if (j == 0)
			s->u_fastest = f.u;
		if (isnan(f.u))
			out_printf(out, "%s = none (not clean at %s m/s)\n",
			    name, fmt_num(b1, a->u0));
		else
			out_printf(out, "%s = %s m/s (%s km/h)\n", name,
			    fmt_num(b1, f.u), fmt_num(b2, f.u * 3.6));
		if (isnan(f.u_fail))
			out_printf(out, "# law %s: clean up to U1; the search "
			    "ends there\n", o->lawname[j]);
		else if (f.why_fail != NULL)
			out_printf(out, "# law %s: at %s m/s the run does not "
			    "finish: %s\n", o->lawname[j],
			    fmt_num(b1, f.u_fail), f.why_fail);
		else {
			crs_sides(f.fail.mask, sides, sizeof sides);
			out_printf(out, "# law %s: at %s m/s it touches %s\n",
			    o->lawname[j], fmt_num(b1, f.u_fail),
			    f.fail.hits > 0 ? sides :
			    "nothing but never reaches the end");
		}
	}
	return (CMD_OK);
}

/* The variable a --plot word names, or -1. */
static int
crs_var_of(const char *w)
{
	static const int vars[] = { DRV_DF, DRV_R, DRV_AY, DRV_BETA };
	size_t i;

	for (i = 0; i < sizeof vars / sizeof vars[0]; i++)
		if (strcmp(w, drv_vars[vars[i]].name) == 0)
			return (vars[i]);
	return (-1);
}

/* Panel p of ds: variable k of every law against time. */
static void
crs_panel(struct dataset *ds, int p, const struct crs_set *cs, int k)
{
	char ylabel[64];
	int j;

	snprintf(ylabel, sizeof ylabel, "%s [%s]", drv_vars[k].name,
	    drv_vars[k].unit);
	free(ds->panel[p].ylabel);
	ds->panel[p].ylabel = xstrdup(ylabel);
	for (j = 0; j < cs->nlaw; j++)
		dataset_panel_add(ds, p, (size_t)(1 + j * (CRS_NVAR - 1) +
		    k - DRV_DF));
}

/* drive iso3888-1|iso3888-2 ... */
enum cmd_retval
cmd_course_exec(struct session *s, int argc, char **argv, struct out *out,
    char **cause)
{
	struct crs_args a;
	struct calc_opts o;
	struct crs_set *cs;
	struct dataset *ds;
	struct plot_grid g;
	struct tyre ty;
	char **left, title[320], b1[FMT_NUMLEN], b2[FMT_NUMLEN];
	char b3[FMT_NUMLEN], b4[FMT_NUMLEN], b5[FMT_NUMLEN];
	const char *why;
	enum cmd_retval rv;
	int nleft, w, h, p;

	left = xcalloc((size_t)argc + 1, sizeof *left);
	if (crs_take(argc, argv, &a, &nleft, left, cause) != 0 ||
	    calc_parse(s, nleft, left, CALC_OPT_PLOT | CALC_OPT_VS |
	    CALC_OPT_SERIES, &o, cause) != 0) {
		free(left);
		return (CMD_ERROR);
	}
	if (o.npos != 1 || crs_parse_kind(o.pos[0], &a.spec.kind,
	    cause) != 0) {
		if (o.npos != 1)
			xasprintf(cause, "drive %s takes no other word", o.pos[0]);
		calc_opts_free(&o);
		free(left);
		return (CMD_ERROR);
	}
	if (driver_validate(&a.spec.drv, &why) != 0) {
		xasprintf(cause, "%s", why);
		calc_opts_free(&o);
		free(left);
		return (CMD_ERROR);
	}
	free(left);
	if (a.fastest) {
		rv = crs_fastest(s, &a, &o, out, cause);
		calc_opts_free(&o);
		return (rv);
	}
	if (o.series != NULL && strcmp(o.series, "path") != 0 &&
	    crs_var_of(o.series) < 0) {
		calc_bad(cause, "unknown plot ", o.series, "; allowed are "
		    "path, df, r, Ay, beta");
		calc_opts_free(&o);
		return (CMD_ERROR);
	}
	cs = xcalloc(1, sizeof *cs);
	session_tyre(s, &ty);
	if (crs_compute(cs, &a.spec, &s->veh, &ty, s->W, s->u, o.nlaw, o.law,
	    o.lawname, cause) != 0) {
		free(cs);
		calc_opts_free(&o);
		return (CMD_ERROR);
	}
	snprintf(title, sizeof title, "drive: %s, %s line, law %s, u = %s m/s, "
	    "W = %s m, driver T_p = %s s, T_d = %s s, G = %s rad/m",
	    course_name(a.spec.kind), course_line_name(a.spec.line),
	    o.lawname[0], fmt_num(b1, s->u), fmt_num(b2, s->W),
	    fmt_num(b3, a.spec.drv.Tp), fmt_num(b4, a.spec.drv.Td),
	    fmt_num(b5, cs->run[0].met.G));
	ds = crs_dataset(s, cs, title);
	out_printf(out, "%s\n", title);
	drv_law_notes(out, o.law, o.nlaw);
	if (!o.noplot) {
		calc_size(&o, out, COURSE_HEIGHT, &w, &h);
		if (o.series == NULL || strcmp(o.series, "path") == 0) {
			if (crs_path_plot(cs, w, h, o.ascii || out->ascii,
			    o.title, NAN, &g, cause) != 0)
				goto fail;
			calc_print_grid(out, &g);
		} else {
			p = dataset_add_panel(ds, "", 0);
			crs_panel(ds, p, cs, crs_var_of(o.series));
			if (calc_plot(ds, p, &o, out, NULL, 0, NULL,
			    cause) != 0)
				goto fail;
		}
	}
	crs_metrics(out, cs);
	if (s->course != NULL) {
		crs_free(s->course);
		free(s->course);
	}
	s->course = cs;
	s->course_last = 1;
	return (calc_finish(s, ds, -1, &o, out, cause));
fail:
	dataset_free(ds);
	crs_free(cs);
	free(cs);
	calc_opts_free(&o);
	return (CMD_ERROR);
}
