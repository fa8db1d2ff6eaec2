/*
 * view-course.c -- an ISO 3888 course in the car view, once the last
 * drive was of one (:drive iso3888-1): the cones, the reference line and
 * the car animated through them, a touched side in another pen, and the
 * figures of each law's run below.
 *
 * The course is driven again whenever the state changes, so an edit
 * redraws the run at once; the animation only moves the time.  Every
 * number comes from driver_run() through crs_compute().
 */

#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"

#include "tui/course.h"
#include "tui/dataset.h"
#include "tui/fmt.h"
#include "tui/plot.h"
#include "tui/util.h"
#include "view.h"

int
view_course_on(const struct scr *scr)
{
	return (scr->s->course_last && scr->s->course != NULL);
}

/* Has the state changed since the run was driven? */
static int
crs_stale(const struct scr *scr, const struct tyre *ty)
{
	const struct scr_crs *cr = &scr->crs;
	const struct session *s = scr->s;

	return (!cr->have || memcmp(&cr->key.veh, &s->veh, sizeof s->veh) != 0 ||
	    cr->tyre.kind != ty->kind || cr->tyre.mu_f != ty->mu_f ||
	    cr->tyre.mu_r != ty->mu_r ||
	    memcmp(&cr->key.law, &s->law, sizeof s->law) != 0 ||
	    cr->key.u != s->u || cr->W != s->W ||
	    memcmp(&cr->spec, &s->course->spec, sizeof cr->spec) != 0 ||
	    cr->ref != scr->show_ref);
}

/* Drive the course again if the state changed; 0 if there is a run. */
static int
crs_update(struct scr *scr)
{
	struct scr_crs *cr = &scr->crs;
	struct session *s = scr->s;
	struct law laws[2];
	struct tyre ty;
	char names[2][DRV_LAWNAME], *cause = NULL;
	int n;

	session_tyre(s, &ty);
	if (!crs_stale(scr, &ty))
		return (0);
	view_course_free(scr);
	cr->key.veh = s->veh;
	cr->key.law = s->law;
	cr->key.u = s->u;
	cr->W = s->W;
	cr->tyre = ty;
	cr->spec = s->course->spec;
	cr->ref = scr->show_ref;
	n = view_car_laws(scr, laws, names);
	if (crs_compute(&cr->set, &cr->spec, &s->veh, &ty, s->W, s->u, n,
	    laws, names, &cause) != 0) {
		snprintf(cr->why, sizeof cr->why, "%s", cause);
		free(cause);
		return (-1);
	}
	cr->have = 1;
	if (scr->car_t > cr->set.run[0].met.t_end)
		scr->car_t = 0;
	return (0);
}

void
view_course_path_draw(struct scr *scr, struct scr_pane_win *pw)
{
	struct scr_crs *cr = &scr->crs;
	struct plot_grid g;
	attr_t role[PLOT_MAX_SERIES];
	char title[96], *cause = NULL;
	int rc, i, n;

	if (crs_update(scr) != 0) {
		view_pane_error(pw, "no run: ", cr->why);
		return;
	}
	snprintf(title, sizeof title, "%s, %s line%s",
	    course_name(cr->spec.kind), course_line_name(cr->spec.line),
	    scr->car_paused ? " (paused)" : "");
	n = cr->set.nlaw;
	for (i = 0; i < PLOT_MAX_SERIES; i++)
		role[i] = crt_attr(CRT_FRAME);
	role[0] = crt_attr(CRT_CURVE);
	if (n > 1)
		role[1] = crt_attr(CRT_REF);
	role[n] = crt_attr(CRT_REF);		/* the reference line */
	role[n + 1] = crt_attr(CRT_FRAME);	/* the cones */
	role[n + 2] = crt_attr(CRT_ERROR);	/* a touched side, if any */
	rc = crs_path_plot(&cr->set, view_plot_width(scr, pw), pw->h,
	    scr->ascii, title, scr->car_t, &g, &cause);
	view_grid_show(pw, &g, rc, cause, role, n + 4);
}

/* One line of the figures, in the attribute given. */
static void
crs_line(struct scr_pane_win *pw, int *row, attr_t attr, const char *line)
{
	wattrset(pw->win, attr);
	mvwaddstr(pw->win, (*row)++, 1, "");
	crt_addstr(pw->win, line, pw->w - 2);
}

void
view_course_figures_draw(struct scr *scr, struct scr_pane_win *pw)
{
	struct scr_crs *cr = &scr->crs;
	char line[256], sides[96], b[6][FMT_NUMLEN];
	int j, row;

	if (crs_update(scr) != 0) {
		view_pane_error(pw, "no run: ", cr->why);
		return;
	}
	row = 0;
	snprintf(line, sizeof line, "t = %4.1f of %4.1f s, G = %s rad/m",
	    scr->car_t, cr->set.run[0].met.t_end,
	    fmt_num(b[0], cr->set.run[0].met.G));
	crs_line(pw, &row, crt_attr(CRT_HEAD), line);
	/* four lines a law, each short enough for the half-width pane */
	for (j = 0; j < cr->set.nlaw && row + 4 <= pw->h; j++) {
		const struct driver_metrics *m = &cr->set.run[j].met;

		crs_sides(m->mask, sides, sizeof sides);
		snprintf(line, sizeof line, "%s: %s, gates_hit %d (%s)",
		    cr->set.run[j].lawname, m->passed ? "passed" :
		    "not passed", m->hits, sides);
		crs_line(pw, &row, crt_attr(m->passed ? CRT_CURVE :
		    CRT_ERROR), line);
		snprintf(line, sizeof line, " dev_max %s m, df %s deg",
		    fmt_num(b[0], m->dev_max),
		    fmt_num(b[1], m->df_peak * MDL_DEG_PER_RAD));
		crs_line(pw, &row, crt_attr(CRT_NORMAL), line);
		snprintf(line, sizeof line, " dr %s deg, beta %s deg",
		    fmt_num(b[2], m->dr_peak * MDL_DEG_PER_RAD),
		    fmt_num(b[3], m->beta_peak * MDL_DEG_PER_RAD));
		crs_line(pw, &row, crt_attr(CRT_NORMAL), line);
		snprintf(line, sizeof line, " r %s deg/s, Ay %s g",
		    fmt_num(b[4], m->r_peak * MDL_DEG_PER_RAD),
		    fmt_num(b[5], m->Ay_peak / MDL_G));
		crs_line(pw, &row, crt_attr(CRT_NORMAL), line);
	}
}

double
view_course_span(struct scr *scr)
{
	if (crs_update(scr) != 0)
		return (-1);
	return (scr->crs.set.run[0].met.t_end);
}

void
view_course_free(struct scr *scr)
{
	if (scr->crs.have)
		crs_free(&scr->crs.set);
	scr->crs.have = 0;
}
