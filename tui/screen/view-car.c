/*
 * view-car.c -- the path and the car, in place of the step responses
 * (the c key): the path of the manoeuvre chosen with :drive (a 4 s lane
 * change until one is) for the current law and, under it, the
 * front-steer reference, with the car animated along both; beside it the
 * car from above at the same instant, its wheels, velocities, slip
 * angles and side forces, an axle at its limit (on the fiala tyre) in
 * the pen of the UNSTABLE flag with its force marked.
 *
 * When the last drive was of an ISO 3888 course (:drive iso3888-1),
 * the view runs the course instead (view-course.c).
 *
 * The drive is computed again whenever the state or the manoeuvre
 * changes, so an edit redraws the path at once; the animation only
 * moves the time.  Every number comes from drive_run_tyre() and
 * tyre_tyres().
 */

#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"

#include "tui/dataset.h"
#include "tui/fmt.h"
#include "tui/manoeuvre.h"
#include "tui/plot.h"
#include "tui/util.h"
#include "view.h"

#define CAR_STEP	0.1	/* time per frame and per Left/Right [s] */
#define CAR_LANE_T	4.0	/* the manoeuvre before any :drive [s] */

/* The manoeuvre to show: the last drive's, or a lane change. */
static void
car_choice(const struct session *s, struct drive_man *m, double *time)
{
	if (s->drive != NULL) {
		*m = s->drive->man;
		*time = s->drive->time;
		return;
	}
	memset(m, 0, sizeof *m);
	m->shape = DRIVE_LANE;
	m->T = CAR_LANE_T;
	*time = 0;
}

/* Drive again if the state or the manoeuvre changed; 0 if there is a drive. */
static int
car_update(struct scr *scr)
{
	struct scr_car *cv = &scr->cv;
	struct session *s = scr->s;
	struct drive_man m;
	struct law laws[2];
	struct tyre ty;
	char names[2][DRV_LAWNAME], *cause = NULL;
	double time;
	int n;

	car_choice(s, &m, &time);
	cv->set.equal = s->drive != NULL && s->drive->equal;
	session_tyre(s, &ty);
	if (cv->have && memcmp(&cv->key.veh, &s->veh, sizeof s->veh) == 0 &&
	    cv->tyre.kind == ty.kind && cv->tyre.mu_f == ty.mu_f &&
	    cv->tyre.mu_r == ty.mu_r &&
	    memcmp(&cv->key.law, &s->law, sizeof s->law) == 0 &&
	    cv->key.u == s->u && cv->key.df == s->df &&
	    memcmp(&cv->man, &m, sizeof m) == 0 && cv->time == time &&
	    cv->ref == scr->show_ref)
		return (0);
	if (cv->have)
		drv_free(&cv->set);
	cv->have = 0;
	cv->key.veh = s->veh;
	cv->key.law = s->law;
	cv->key.u = s->u;
	cv->key.df = s->df;
	cv->man = m;
	cv->time = time;
	cv->ref = scr->show_ref;
	n = view_car_laws(scr, laws, names);
	cv->tyre = ty;
	if (drv_compute(&cv->set, &s->veh, &ty, s->u, s->df, &m,
	    drv_span(&m, s->df, time), n, laws, names, NULL, NULL, &cause) != 0) {
		snprintf(cv->why, sizeof cv->why, "%s", cause);
		free(cause);
		return (-1);
	}
	cv->have = 1;
	drv_set_scale(&cv->set, &cv->scale);
	if (scr->car_t > cv->set.span)
		scr->car_t = 0;
	return (0);
}

void
view_car_path_draw(struct scr *scr, struct scr_pane_win *pw)
{
	struct scr_car *cv = &scr->cv;
	struct plot_grid g;
	attr_t role[PLOT_MAX_SERIES];
	char title[96], what[64], *cause = NULL;
	int rc;

	werase(pw->win);
	if (view_course_on(scr)) {
		view_course_path_draw(scr, pw);
		return;
	}
	if (car_update(scr) != 0) {
		view_pane_error(pw, "no drive: ", cv->why);
		return;
	}
	drv_describe(&cv->set.man, what, sizeof what);
	snprintf(title, sizeof title, "%s%s", what, scr->car_paused ?
	    " (paused)" : "");
	role[0] = role[cv->set.nlaw] = crt_attr(CRT_CURVE);
	role[1] = role[cv->set.nlaw + 1] = crt_attr(CRT_REF);
	rc = drv_path_plot(&cv->set, view_plot_width(scr, pw), pw->h,
	    scr->ascii, title, scr->car_t, &g, &cause);
	view_grid_show(pw, &g, rc, cause, role, 2 * cv->set.nlaw);
}

void
view_car_draw(struct scr *scr, struct scr_pane_win *pw)
{
	struct scr_car *cv = &scr->cv;
	struct plot_grid g;
	struct drv_car c;
	attr_t role[PLOT_MAX_SERIES];
	char title[64], *cause = NULL;
	int rc, i;

	werase(pw->win);
	if (view_course_on(scr)) {
		view_course_figures_draw(scr, pw);
		return;
	}
	if (car_update(scr) != 0) {
		view_pane_error(pw, "no drive: ", cv->why);
		return;
	}
	if (drv_car_at(&cv->set, scr->car_t, &c, &cause) != 0) {
		view_pane_error(pw, "", cause);
		free(cause);
		return;
	}
	/* fixed widths: a frame changes only the cells that move */
	snprintf(title, sizeof title, "t = %4.1f s", scr->car_t);
	for (i = 0; i < PLOT_MAX_SERIES; i++)
		role[i] = crt_attr(CRT_FRAME);
	role[2] = crt_attr(CRT_CURVE);	/* the velocity */
	role[5] = crt_attr(CRT_PIN);	/* the forces */
	role[6] = crt_attr(CRT_UNSTABLE);	/* an axle at its limit */
	rc = drv_car_plot(&c, &cv->set.veh, cv->set.u, &cv->scale,
	    view_plot_width(scr, pw), pw->h, scr->ascii, title, 1, &g, &cause);
	view_grid_show(pw, &g, rc, cause, role, DRV_CAR_NSERIES);
}

/* Move the time by dt, round the span. */
static void
car_move(struct scr *scr, double dt)
{
	struct scr_car *cv = &scr->cv;
	double span;

	if (view_course_on(scr)) {
		if ((span = view_course_span(scr)) < 0)
			return;
	} else {
		if (car_update(scr) != 0)
			return;
		span = cv->set.span;
	}
	scr->car_t += dt;
	/* to a whole number of steps, so that rounding does not creep in */
	scr->car_t = floor(scr->car_t / CAR_STEP + 0.5) * CAR_STEP;
	if (scr->car_t > span + 1e-9)
		scr->car_t = 0;
	else if (scr->car_t < -1e-9)
		scr->car_t = floor(span / CAR_STEP + 1e-9) * CAR_STEP;
	scr_mark(scr, PANE_PLOT_R);
	scr_mark(scr, PANE_PLOT_AY);
}

void
view_car_tick(struct scr *scr)
{
	if (scr->car && !scr->car_paused)
		car_move(scr, CAR_STEP);
}

void
view_car_step(struct scr *scr, int dir)
{
	scr->car_paused = 1;
	car_move(scr, dir * CAR_STEP);
}

int
view_car_frame_ms(void)
{
	return ((int)(CAR_STEP * 1000 + 0.5));
}

void
view_car_free(struct scr *scr)
{
	if (scr->cv.have)
		drv_free(&scr->cv.set);
	scr->cv.have = 0;
	view_course_free(scr);
}
