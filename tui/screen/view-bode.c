/*
 * view-bode.c -- the frequency response of yaw rate and lateral
 * acceleration to front steer, drawn live in place of the step
 * responses: the gain of r/df and Ay/df in one pane, their phase in the
 * other, from 0.1 to 10 Hz on a logarithmic axis.
 *
 * Every point comes from freq_at(), the closed form of (7) with the
 * law's rear path (delay, lag, feedback included).  Under the current
 * law goes the front-steer response of the same car at the same speed,
 * as in the step plots, while the reference is shown.  Phases are
 * unwrapped from the lowest frequency up, on a grid fine enough that a
 * rear delay of LAW_DELAY_MAX turns the phase by well under half a turn
 * from one sample to the next.  The phase pane's note gives the phase
 * lags at the readouts' frequency, which show calls lag_r and lag_Ay.
 */

#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"

#include "tui/plot.h"
#include "tui/util.h"
#include "view.h"

#define BODE_PTS	1025	/* frequencies per curve */
#define BODE_FLO	0.1	/* band [Hz] */
#define BODE_FHI	10.0

enum { BODE_R, BODE_AY, BODE_REF_R, BODE_REF_AY, BODE_N };

/* Make a phase curve in degrees continuous: no jumps of 360 between samples. */
static void
bode_unwrap(double *v, size_t n)
{
	size_t i;

	for (i = 1; i < n; i++) {
		if (!isfinite(v[i]) || !isfinite(v[i - 1]))
			continue;
		v[i] -= 360.0 * floor((v[i] - v[i - 1] + 180.0) / 360.0);
	}
}

/*
 * Fill yr, yay with the gain in dB of r/df [1/s] and Ay/df [g/deg], or
 * with their phase [deg], for law l at the frequencies f; -1 with *why
 * if the model refuses the state.
 */
static int
bode_sample(const struct session *s, const struct law *l, int phase,
    const double *f, double *yr, double *yay, const char **why)
{
	struct freq_point fp;
	double rg, ag;
	size_t i;

	for (i = 0; i < BODE_PTS; i++) {
		if (freq_at(&s->veh, l, s->u, s->df, f[i], &fp, why) != 0)
			return (-1);
		if (phase) {
			yr[i] = fp.r_phase * MDL_DEG_PER_RAD;
			yay[i] = fp.ay_phase * MDL_DEG_PER_RAD;
			continue;
		}
		rg = fp.r_gain;
		ag = fp.ay_gain / MDL_G / MDL_DEG_PER_RAD;
		yr[i] = rg > 0.0 ? 20.0 * log10(rg) : NAN;
		yay[i] = ag > 0.0 ? 20.0 * log10(ag) : NAN;
	}
	if (phase) {
		bode_unwrap(yr, BODE_PTS);
		bode_unwrap(yay, BODE_PTS);
	}
	return (0);
}

/* Draw the gain (phase = 0) or the phase (phase = 1) Bode plot. */
void
view_bode_draw(struct scr *scr, struct scr_pane_win *pw, int phase)
{
	struct session *s = scr->s;
	struct plot_spec spec;
	struct law front;
	const char *why;
	char note[128];
	attr_t role[PLOT_MAX_SERIES];
	double bode_f[BODE_PTS], bode_y[BODE_N][BODE_PTS];
	size_t i;
	int have_ref;

	werase(pw->win);
	for (i = 0; i < BODE_PTS; i++)
		bode_f[i] = BODE_FLO * pow(BODE_FHI / BODE_FLO,
		    (double)i / (BODE_PTS - 1));
	if (bode_sample(s, &s->law, phase, bode_f, bode_y[BODE_R],
	    bode_y[BODE_AY], &why) != 0) {
		wattrset(pw->win, crt_attr(CRT_ERROR));
		mvwprintw(pw->win, pw->h / 2, 1, "no frequency response: ");
		crt_addstr(pw->win, why, pw->w - 25);
		return;
	}
	law_init(&front, LAW_FRONT);
	/* A front law with feedback differs from the reference too. */
	have_ref = scr->show_ref && law_steers_rear(&s->law) &&
	    bode_sample(s, &front, phase, bode_f, bode_y[BODE_REF_R],
	    bode_y[BODE_REF_AY], &why) == 0;

	memset(&spec, 0, sizeof spec);
	spec.width = view_plot_width(scr, pw);
	spec.height = pw->h;
	spec.ascii = scr->ascii;
	spec.xlog = 1;
	spec.xlabel = "f [Hz]";
	if (phase) {
		/*
		 * No title: the legend goes on the top row, and the frequency
		 * axis keeps a row of its own for its 1, 5 and 10 Hz labels.
		 */
		spec.ylabel = "phase [deg] of r/df, Ay/df";
	} else {
		spec.title = "gain of r/df, Ay/df";
		spec.ylabel = "dB";
	}
	spec.series[0] = (struct plot_series){ bode_f, bode_y[BODE_R],
	    BODE_PTS, "r" };
	role[0] = crt_attr(CRT_CURVE);
	spec.series[1] = (struct plot_series){ bode_f, bode_y[BODE_AY],
	    BODE_PTS, "Ay" };
	role[1] = crt_attr(CRT_PIN);
	spec.nseries = 2;
	if (have_ref) {
		spec.series[2] = (struct plot_series){ bode_f,
		    bode_y[BODE_REF_R], BODE_PTS, "front r" };
		spec.series[3] = (struct plot_series){ bode_f,
		    bode_y[BODE_REF_AY], BODE_PTS, "front Ay" };
		role[2] = role[3] = crt_attr(CRT_REF);
		spec.nseries = 4;
	}
	if (s->ro_ok && !s->ro.stable) {
		snprintf(note, sizeof note, "UNSTABLE: no steady sinusoidal "
		    "response");
		spec.note = note;
	} else if (s->ro_ok && phase && s->ro.k_none != NULL) {
		spec.note = "the law has no k at this speed: no lags";
	} else if (s->ro_ok && phase) {
		snprintf(note, sizeof note, "lag at %g Hz: r %.1f, Ay %.1f deg",
		    s->ro.f_lag, s->ro.lag_r * MDL_DEG_PER_RAD,
		    s->ro.lag_Ay * MDL_DEG_PER_RAD);
		spec.note = note;
	} else if (!phase)
		spec.note = "r/df in 1/s, Ay/df in g/deg";

	view_plot_show(pw, &spec, role);
}
