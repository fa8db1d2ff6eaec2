/*
 * view-handling.c -- the handling diagram, drawn live in place of the
 * step responses: Pacejka's diagram, Ay/g up against (df - dr) - L/R, a
 * property of the car and its tyres, with the paper's linear line K Ay/g
 * beside it and the current steady turn marked, in one pane; in the
 * other df - L/R at the current speed, where the steer laws differ,
 * under the current law and (while the reference is shown and the law
 * steers the rear) front steer.  Each says in its note what the model
 * says of the limit: which axle saturates first, up to what Ay/g the
 * linear K holds, the largest steady Ay.  Every number is the model's
 * (tyre_handling, tyre_front_steer and the readouts); what is here is
 * sampling, units and drawing, as the handling command does it.
 */

#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"

#include "tui/cmd.h"
#include "tui/fmt.h"
#include "tui/plot.h"
#include "tui/util.h"
#include "view.h"

#define HND_PTS		61	/* levels of Ay/g */

/* Level i of Ay/g; the limit itself slides, so the last a hair below. */
static double
hnd_level(const struct tyre *ty, int i)
{
	double y = cmd_handling_top(ty) * i / (HND_PTS - 1);

	if (ty->kind == TYRE_FIALA && i == HND_PTS - 1)
		y *= 1 - 1e-12;
	return (y);
}

/* The |Ay|/g of the steady turn now, or -1 where there is none. */
static double
hnd_now(const struct session *s)
{
	if (!s->ro_ok || s->ro.Ay_ss.none != NULL)
		return (-1);
	return (fabs(s->ro.Ay_ss.value) / MDL_G);
}

/* The diagram H against Ay/g, the linear line and the turn now. */
static void
hnd_diagram(struct scr *scr, struct scr_pane_win *pw)
{
	double ay[HND_PTS], h[HND_PTS], lin[HND_PTS];
	const struct session *s = scr->s;
	struct tyre_point pt;
	struct plot_spec spec;
	struct plot_mark mk;
	struct tyre ty;
	attr_t role[PLOT_MAX_SERIES];
	const char *why;
	double K, y;
	int i;

	session_tyre(s, &ty);
	K = veh_K(&s->veh);
	for (i = 0; i < HND_PTS; i++) {
		ay[i] = hnd_level(&ty, i);
		if (tyre_handling(&s->veh, &ty, ay[i], &pt, &why) != 0) {
			view_pane_error(pw, "no diagram: ", why);
			return;
		}
		h[i] = pt.H * MDL_DEG_PER_RAD;
		lin[i] = K * ay[i] * MDL_DEG_PER_RAD;
	}
	view_plot_spec(scr, pw, &spec, "handling diagram",
	    "(df - dr) - L/R [deg]", "Ay/g");
	spec.series[0] = (struct plot_series){ h, ay, HND_PTS, "car" };
	role[0] = crt_attr(CRT_CURVE);
	spec.nseries = 1;
	if (ty.kind == TYRE_FIALA) {
		spec.series[1] = (struct plot_series){ lin, ay, HND_PTS,
		    "K Ay/g" };
		role[1] = crt_attr(CRT_REF);
		spec.nseries = 2;
	}
	if ((y = hnd_now(s)) >= 0 &&
	    tyre_handling(&s->veh, &ty, y, &pt, &why) == 0) {
		mk = (struct plot_mark){ pt.H * MDL_DEG_PER_RAD, y, "@",
		    "now", 0 };
		spec.marks = &mk;
		spec.nmarks = 1;
	}
	switch (tyre_limit(&s->veh, &ty)) {
	case 1:
		spec.note = "limit understeer: front first";
		break;
	case -1:
		spec.note = "limit oversteer: rear first, spins";
		break;
	default:
		spec.note = ty.kind == TYRE_FIALA ? "neutral: both at once" :
		    "linear tyre: H = K Ay/g, no limit";
		break;
	}
	if (spec.nseries > 1)
		spec.title = NULL;
	view_plot_show(pw, &spec, role);
}

/* df - L/R at speed u for law l at each level; NaN where none. */
static void
hnd_front(const struct session *s, const struct tyre *ty,
    const struct law *l, const double *ay, double *x)
{
	double df, L = veh_L(&s->veh);
	const char *why;
	int i;

	for (i = 0; i < HND_PTS; i++) {
		if (tyre_front_steer(&s->veh, ty, l, s->u, ay[i], &df,
		    &why) != 0)
			x[i] = NAN;
		else
			x[i] = (df - L * ay[i] * MDL_G / (s->u * s->u)) *
			    MDL_DEG_PER_RAD;
	}
}

/* df - L/R against Ay/g for the law and front steer, the turn now. */
static void
hnd_steer(struct scr *scr, struct scr_pane_win *pw)
{
	double ay[HND_PTS], x[2][HND_PTS];
	const struct session *s = scr->s;
	struct plot_spec spec;
	struct plot_mark mk;
	struct mdl_opt lr;
	struct tyre ty;
	struct law front;
	attr_t role[PLOT_MAX_SERIES];
	const char *why;
	char note[96], b1[FMT_NUMLEN], b2[FMT_NUMLEN];
	double y;
	int i, n;

	session_tyre(s, &ty);
	for (i = 0; i < HND_PTS; i++)
		ay[i] = hnd_level(&ty, i);
	hnd_front(s, &ty, &s->law, ay, x[0]);
	view_plot_spec(scr, pw, &spec, "df - L/R at u", "df - L/R [deg]",
	    "Ay/g");
	spec.series[0] = (struct plot_series){ x[0], ay, HND_PTS,
	    law_steers_rear(&s->law) ? "4WS" : "front" };
	role[0] = crt_attr(CRT_CURVE);
	n = 1;
	if (scr->show_ref && law_steers_rear(&s->law)) {
		law_init(&front, LAW_FRONT);
		hnd_front(s, &ty, &front, ay, x[1]);
		spec.series[n] = (struct plot_series){ x[1], ay, HND_PTS,
		    "front only" };
		role[n++] = crt_attr(CRT_REF);
	}
	spec.nseries = n;
	if ((y = hnd_now(s)) >= 0) {
		mk = (struct plot_mark){ (fabs(s->df) - veh_L(&s->veh) * y *
		    MDL_G / (s->u * s->u)) * MDL_DEG_PER_RAD, y, "@", "now",
		    0 };
		spec.marks = &mk;
		spec.nmarks = 1;
	}
	if (ty.kind != TYRE_FIALA)
		snprintf(note, sizeof note, "linear tyre: K at every Ay");
	else if (tyre_linear_range(&s->veh, &ty, &lr, &why) == 0 &&
	    lr.none == NULL)
		snprintf(note, sizeof note, "K within 10%% to %s g",
		    fmt_num(b1, lr.value));
	else
		snprintf(note, sizeof note, "K = 0: no 10%% range");
	if (s->ro_ok && s->ro.Ay_max.none == NULL)
		snprintf(note + strlen(note), sizeof note - strlen(note),
		    "; Ay_max %s g", fmt_num(b2, s->ro.Ay_max.value / MDL_G));
	spec.note = note;
	if (spec.nseries > 1)
		spec.title = NULL;
	view_plot_show(pw, &spec, role);
}

/* Draw the diagram (steer = 0) or df - L/R at u (steer = 1). */
void
view_handling_draw(struct scr *scr, struct scr_pane_win *pw, int steer)
{
	werase(pw->win);
	if (steer)
		hnd_steer(scr, pw);
	else
		hnd_diagram(scr, pw);
}
