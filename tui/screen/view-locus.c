/*
 * view-locus.c -- the poles and the yaw-rate gain against speed, drawn
 * live in place of the step responses: the root locus of the car and
 * law from 1 to 60 m/s in one pane, with the poles at the current speed
 * highlighted so that they move as u changes, and the steady-state gain
 * r_ss/df against speed in the other, where it peaks at u_char.
 *
 * The locus is the locus command's (tui/locus.c); under the current law
 * goes front steer's, while the reference is shown and the law steers
 * the rear: a feed-forward law's poles lie on it, feedback moves them.
 */

#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "model/model.h"

#include "tui/fmt.h"
#include "tui/locus.h"
#include "tui/plot.h"
#include "tui/util.h"
#include "view.h"

#define GAIN_PTS	119	/* speeds of the gain curve: every 0.5 m/s */

/* The laws drawn: the session's, and front steer as the reference. */
static int
locus_laws(const struct scr *scr, struct law laws[2],
    char names[][LCS_LAWNAME])
{
	laws[0] = scr->s->law;
	/* named as the step responses name it, not "law" */
	snprintf(names[0], LCS_LAWNAME, "%s", law_steers_rear(&scr->s->law) ?
	    "4WS" : "front");
	if (!scr->show_ref || !law_steers_rear(&scr->s->law))
		return (1);
	law_init(&laws[1], LAW_FRONT);
	snprintf(names[1], LCS_LAWNAME, "front");
	return (2);
}

/* The root locus, the poles at u highlighted. */
static void
locus_poles(struct scr *scr, struct scr_pane_win *pw)
{
	struct lcs_set set;
	struct plot_grid g;
	struct law laws[2];
	char names[2][LCS_LAWNAME], *cause = NULL;
	attr_t role[PLOT_MAX_SERIES];
	int nlaw, i;

	nlaw = locus_laws(scr, laws, names);
	if (lcs_compute(&set, &scr->s->veh, LCS_U0, LCS_U1, LCS_N,
	    scr->s->df, nlaw, laws, names, NULL, &cause) != 0) {
		view_pane_error(pw, "no locus: ", cause);
		free(cause);
		return;
	}
	for (i = 0; i < PLOT_MAX_SERIES; i++)
		role[i] = crt_attr(CRT_FRAME);
	role[0] = role[nlaw] = crt_attr(CRT_CURVE);
	if (nlaw > 1)
		role[1] = role[nlaw + 1] = crt_attr(CRT_REF);
	if (lcs_plot(&set, view_plot_width(scr, pw), pw->h, scr->ascii,
	    "poles against speed", scr->s->u, NULL, &g, &cause) != 0) {
		lcs_free(&set);
		view_pane_error(pw, "no locus: ", cause);
		free(cause);
		return;
	}
	view_grid_draw(pw, &g, role, PLOT_MAX_SERIES);
	plot_free(&g);
	lcs_free(&set);
}

/* r_ss/df [1/s] of law l at speed u, NaN where there is no steady turn. */
static double
locus_gain(const struct session *s, const struct law *l, double u)
{
	struct mdl_readouts ro;
	const char *why;

	if (mdl_update(&s->veh, l, u, s->df, &ro, &why) != 0 ||
	    ro.r_ss.none != NULL || s->df == 0)
		return (NAN);
	return (ro.r_ss.value / s->df);
}

/* The yaw-rate gain against speed, u and u_char marked. */
static void
locus_gains(struct scr *scr, struct scr_pane_win *pw)
{
	double us[GAIN_PTS], gy[2][GAIN_PTS];
	struct plot_spec spec;
	struct plot_mark mk[2];
	struct mdl_opt uc;
	struct law laws[2];
	char names[2][LCS_LAWNAME], note[96], b1[FMT_NUMLEN];
	attr_t role[PLOT_MAX_SERIES];
	const char *why;
	int nlaw, i, j, nmk;

	nlaw = locus_laws(scr, laws, names);
	for (i = 0; i < GAIN_PTS; i++) {
		us[i] = LCS_U0 + (LCS_U1 - LCS_U0) * i / (GAIN_PTS - 1);
		for (j = 0; j < nlaw; j++)
			gy[j][i] = locus_gain(scr->s, &laws[j], us[i]);
	}
	view_plot_spec(scr, pw, &spec, "yaw-rate gain", "u [m/s]",
	    "r_ss/df [1/s]");
	for (j = 0; j < nlaw; j++) {
		spec.series[j] = (struct plot_series){ us, gy[j], GAIN_PTS,
		    names[j] };
		role[j] = crt_attr(j == 0 ? CRT_CURVE : CRT_REF);
	}
	spec.nseries = nlaw;
	nmk = 0;
	mk[nmk++] = (struct plot_mark){ scr->s->u,
	    locus_gain(scr->s, &laws[0], scr->s->u), "@", "u", 0 };
	if (mdl_uchar(&scr->s->veh, &laws[0], scr->s->df, &uc, &why) == 0 &&
	    uc.none == NULL) {
		mk[nmk++] = (struct plot_mark){ uc.value,
		    locus_gain(scr->s, &laws[0], uc.value), "C", "u_char", 0 };
		snprintf(note, sizeof note, "@ u; C u_char = %s m/s (x: step "
		    "responses)", fmt_num(b1, uc.value));
	} else
		snprintf(note, sizeof note, "@ u; no u_char (x: step "
		    "responses)");
	spec.marks = mk;
	spec.nmarks = nmk;
	spec.note = note;
	view_plot_show(pw, &spec, role);
}

/* Draw the locus (gains = 0) or the yaw-rate gain (gains = 1). */
void
view_locus_draw(struct scr *scr, struct scr_pane_win *pw, int gains)
{
	werase(pw->win);
	if (gains)
		locus_gains(scr, pw);
	else
		locus_poles(scr, pw);
}
