/*
 * view-plot.c -- the yaw-rate and lateral-acceleration step responses.
 *
 * The model gives the response on a time grid (nl_step_run(): the exact
 * one of (7) on the linear tyre, the integrated nonlinear car on the
 * saturating one); this file picks the time span, converts to display
 * units, and hands
 * the curves to plot_render, colouring each cell by the curve that owns
 * it.  Under the current response goes the front-steer response of the
 * same car at the same speed and step, and the newest pinned car (p, or
 * the pin command: its own vehicle, tyre and law) at that speed and step
 * too, for comparison.  Above
 * u_crit the linear curves grow without bound, so the plot is clipped
 * at a few times the stable levels and says so.
 */

#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"

#include "tui/dataset.h"
#include "tui/pin.h"
#include "tui/plot.h"
#include "tui/util.h"
#include "view.h"

#define PLOT_PTS	1025	/* samples per curve, at most */
#define VIEW_PLOT_GAP	2	/* blank columns between a plot and the next pane */

enum { CURVE_NOW, CURVE_REF, CURVE_PIN, CURVE_N };

/* The samples of one plot, on the stack of the frame that draws it. */
struct plot_samples {
	double t[PLOT_PTS];
	double y[CURVE_N][PLOT_PTS];
};

/* The smallest 1-2-5 number at or above x. */
static double
plot_nice(double x)
{
	double p, m;

	p = pow(10.0, floor(log10(x)));
	m = x / p;
	if (m <= 1.0)
		return (p);
	if (m <= 2.0)
		return (2.0 * p);
	if (m <= 5.0)
		return (5.0 * p);
	return (10.0 * p);
}

/*
 * The time span: about five times the slowest time constant of (7),
 * from the model's eigenvalues, rounded to a 1-2-5 number of seconds.
 */
static double
plot_span(const struct session *s)
{
	double slow;

	if (!s->ro_ok)
		return (2.0);
	slow = fabs(s->ro.eig_re[0]) < fabs(s->ro.eig_re[1]) ?
	    fabs(s->ro.eig_re[0]) : fabs(s->ro.eig_re[1]);
	if (!s->ro.stable || slow < 1e-3)
		return (2.0);
	return (fmin(20.0, fmax(0.5, plot_nice(5.0 / slow))));
}

double
view_plot_span(const struct scr *scr)
{
	return (scr->s->t_end > 0.0 ? scr->s->t_end : plot_span(scr->s));
}

/* The curve of the session with law l. */
static void
plot_curve(const struct session *s, const struct law *l, struct scr_curve *c)
{
	c->veh = s->veh;
	session_tyre(s, &c->ty);
	c->law = *l;
	c->u = s->u;
	c->df = s->df;
}

/*
 * Sample curve c's output var into y, in display units, and say whether
 * it stays bounded; -1 with *why if there is no response.
 */
static int
plot_sample(const struct scr_curve *c, enum resp_var var, double dt,
    size_t n, double *y, int *bounded, const char **why)
{
	struct nl_step st;
	size_t i;

	if (nl_step_run(&c->veh, &c->ty, &c->law, c->u, c->df, dt, n, NULL,
	    var == RESP_R ? y : NULL, var == RESP_R ? NULL : y, &st,
	    why) != 0)
		return (-1);
	for (i = 0; i < n; i++)
		y[i] *= var == RESP_R ? MDL_DEG_PER_RAD : 1 / MDL_G;
	*bounded = st.bounded;
	return (0);
}

/* The largest magnitude of y[0..n-1]. */
static double
plot_maxabs(const double *y, size_t n)
{
	double m = 0.0;
	size_t i;

	for (i = 0; i < n; i++)
		if (isfinite(y[i]) && fabs(y[i]) > m)
			m = fabs(y[i]);
	return (m);
}

/* Draw a rendered plot into a pane, each cell in its owner's colour. */
void
view_grid_draw(struct scr_pane_win *pw, const struct plot_grid *g,
    const attr_t *role, int nseries)
{
	const char *p, *run;
	int row, col, owner, len;

	for (row = 0; row < g->height && row < pw->h; row++) {
		p = g->line[row];
		wmove(pw->win, row, 0);
		col = 0;
		while (*p != '\0' && col < g->width && col < pw->w) {
			owner = g->owner[row * g->width + col];
			run = p;
			do {
				len = 1;
				if ((unsigned char)*p >= 0xc0)
					while (((unsigned char)p[len] & 0xc0) ==
					    0x80)
						len++;
				p += len;
				col++;
			} while (*p != '\0' && col < g->width && col < pw->w &&
			    g->owner[row * g->width + col] == owner);
			wattrset(pw->win, owner == 0 || owner > nseries ?
			    crt_attr(CRT_FRAME) : role[owner - 1]);
			waddnstr(pw->win, run, (int)(p - run));
		}
	}
}

int
view_car_laws(const struct scr *scr, struct law laws[2],
    char names[2][DRV_LAWNAME])
{
	const struct session *s = scr->s;

	laws[0] = s->law;
	calc_law_name(&s->law, names[0], sizeof names[0]);
	/* the reference, unless the law is front steer already */
	if (!scr->show_ref || !law_steers_rear(&s->law))
		return (1);
	law_init(&laws[1], LAW_FRONT);
	snprintf(names[1], DRV_LAWNAME, "front");
	return (2);
}

void
view_pane_error(struct scr_pane_win *pw, const char *what, const char *why)
{
	wattrset(pw->win, crt_attr(CRT_ERROR));
	mvwaddstr(pw->win, pw->h / 2, 1, what);
	crt_addstr(pw->win, why, pw->w - 2 - (int)strlen(what));
}

void
view_grid_show(struct scr_pane_win *pw, struct plot_grid *g, int rc,
    char *cause, const attr_t *role, int nseries)
{
	if (rc != 0) {
		view_pane_error(pw, "", cause);
		free(cause);
		return;
	}
	view_grid_draw(pw, g, role, nseries);
	plot_free(g);
}

/* Render spec and draw it into pw, or say in the pane why it cannot be. */
void
view_plot_show(struct scr_pane_win *pw, const struct plot_spec *spec,
    const attr_t *role)
{
	struct plot_spec less = *spec;
	struct plot_grid g;
	char *cause = NULL;
	int rc;

	rc = plot_render(&less, &g, &cause);
	while (rc != 0 && less.note != NULL) {
		/* A short pane gives up the note before the plot. */
		free(cause);
		cause = NULL;
		less.note = NULL;
		rc = plot_render(&less, &g, &cause);
	}
	if (rc != 0) {
		wattrset(pw->win, crt_attr(CRT_ERROR));
		mvwaddstr(pw->win, 0, 0, "");
		crt_addstr(pw->win, cause, pw->w);
		free(cause);
		return;
	}
	view_grid_draw(pw, &g, role, spec->nseries);
	plot_free(&g);
}

/* Start spec as a plot that fills pw, in the screen's character set. */
void
view_plot_spec(const struct scr *scr, const struct scr_pane_win *pw,
    struct plot_spec *spec, const char *title, const char *xlabel,
    const char *ylabel)
{
	plot_spec_init(spec, view_plot_width(scr, pw), pw->h, scr->ascii,
	    title, xlabel, ylabel);
}

/* The plot's width: blank columns keep its text off the pane beside it. */
int
view_plot_width(const struct scr *scr, const struct scr_pane_win *pw)
{
	return (pw->x + pw->w < scr->cols ? pw->w - VIEW_PLOT_GAP : pw->w);
}

int
view_plot_pin(struct scr *scr)
{
	struct session *s = scr->s;
	char *cause = NULL;
	int replaced;

	if (s->npins > 0) {
		(void)pin_remove(s, s->pins[s->npins - 1].label, &cause);
		free(cause);
		return (0);
	}
	if (pin_add(s, NULL, &replaced, &cause) == NULL) {
		scr_set_status(scr, 1, "cannot pin: %s", cause);
		free(cause);
		return (-1);
	}
	return (1);
}

/*
 * Sample the curves into ps and, when one grows without bound, clip
 * spec to a few times the stable levels; ref is NULL when not shown.
 * Returns whether the current curve is bounded, or -1 with *why when it
 * has no response (a reference or pinned curve without one is left out:
 * *have_ref and *have_pin say which are drawn).
 */
static int
plot_clip(const struct scr *scr, struct plot_samples *ps,
    const struct scr_curve *now, const struct scr_curve *ref,
    enum resp_var var, double dt, size_t n, struct plot_spec *spec,
    int *have_ref, int *have_pin, const char **why)
{
	const char *w2;
	double lim;
	int b_now, b_ref = 1, b_pin = 1;

	if (plot_sample(now, var, dt, n, ps->y[CURVE_NOW], &b_now, why) != 0)
		return (-1);
	lim = 0.0;
	*have_ref = ref != NULL && plot_sample(ref, var, dt, n,
	    ps->y[CURVE_REF], &b_ref, &w2) == 0;
	if (*have_ref && b_ref)
		lim = fmax(lim, plot_maxabs(ps->y[CURVE_REF], n));
	*have_pin = scr->pinned && plot_sample(&scr->pin, var, dt, n,
	    ps->y[CURVE_PIN], &b_pin, &w2) == 0;
	if (*have_pin && b_pin)
		lim = fmax(lim, plot_maxabs(ps->y[CURVE_PIN], n));
	if (b_now)
		lim = fmax(lim, plot_maxabs(ps->y[CURVE_NOW], n));
	else if (lim == 0.0)
		lim = plot_maxabs(ps->y[CURVE_NOW], n / 3 + 1);
	lim = lim > 0.0 ? 3.0 * lim : 1.0;
	if (!b_now || (*have_ref && !b_ref) || (*have_pin && !b_pin)) {
		/* A step from rest goes the way of the steer. */
		spec->clip = 1;
		spec->ymin = scr->s->df >= 0.0 ? 0.0 : -lim;
		spec->ymax = scr->s->df >= 0.0 ? lim : 0.0;
	}
	return (b_now);
}

/*
 * Put the sampled curves in spec, current first so that it is drawn on
 * top, each with its colour in role, and the steady-state line.
 */
static void
plot_series_add(const struct scr *scr, const struct plot_samples *ps,
    enum resp_var var, size_t n, int have_ref, int have_pin,
    struct plot_spec *spec, attr_t *role)
{
	const struct session *s = scr->s;

	spec->nseries = 0;
	spec->series[spec->nseries] = (struct plot_series){ ps->t,
	    ps->y[CURVE_NOW], n, law_steers_rear(&s->law) ? "4WS" :
	    "front" };
	role[spec->nseries++] = crt_attr(CRT_CURVE);
	if (have_pin) {
		spec->series[spec->nseries] = (struct plot_series){ ps->t,
		    ps->y[CURVE_PIN], n, s->pins[s->npins - 1].label };
		role[spec->nseries++] = crt_attr(CRT_PIN);
	}
	if (have_ref) {
		spec->series[spec->nseries] = (struct plot_series){ ps->t,
		    ps->y[CURVE_REF], n, "front only" };
		role[spec->nseries++] = crt_attr(CRT_REF);
	}
	/*
	 * The steady state of the current law, from the readouts: a dashed
	 * line without a label, which would hide the curve where it settles
	 * (r_ss and Ay_ss give the value beside the plots).
	 */
	if (s->ro_ok && var == RESP_R && s->ro.r_ss.none == NULL) {
		spec->nhlines = 1;
		spec->hline[0] = s->ro.r_ss.value * MDL_DEG_PER_RAD;
		spec->hlabel[0] = "";
	} else if (s->ro_ok && var == RESP_AY && s->ro.Ay_ss.none == NULL) {
		spec->nhlines = 1;
		spec->hline[0] = s->ro.Ay_ss.value / MDL_G;
		spec->hlabel[0] = "";
	}
}

void
view_plot_draw(struct scr *scr, struct scr_pane_win *pw, enum resp_var var)
{
	struct session *s = scr->s;
	struct plot_samples samples, *ps = &samples;
	struct plot_spec spec;
	struct scr_curve now, ref;
	struct law front;
	const char *why;
	attr_t role[PLOT_MAX_SERIES];
	double T, dt;
	size_t n, i;
	int bounded, show_ref, have_ref, have_pin;

	werase(pw->win);
	memset(&spec, 0, sizeof spec);
	spec.width = view_plot_width(scr, pw);
	spec.height = pw->h;
	spec.ascii = scr->ascii;
	spec.xlabel = "t [s]";
	if (var == RESP_R) {
		spec.title = "yaw rate r";
		spec.ylabel = "r [deg/s]";
	} else {
		spec.title = "lateral acceleration Ay";
		spec.ylabel = "Ay [g]";
	}

	T = view_plot_span(scr);
	n = (size_t)(2 * pw->w + 1);
	if (n > PLOT_PTS)
		n = PLOT_PTS;
	dt = T / (double)(n - 1);
	for (i = 0; i < n; i++)
		ps->t[i] = (double)i * dt;

	plot_curve(s, &s->law, &now);
	law_init(&front, LAW_FRONT);
	plot_curve(s, &front, &ref);
	show_ref = scr->show_ref && law_steers_rear(&s->law);
	/* The newest pin: its car at the speed and step of the moment. */
	scr->pinned = s->npins > 0;
	if (scr->pinned) {
		const struct pin *p = &s->pins[s->npins - 1];

		scr->pin.veh = p->veh;
		pin_tyre(p, &scr->pin.ty);
		scr->pin.law = p->law;
		scr->pin.u = s->u;
		scr->pin.df = s->df;
	}
	bounded = plot_clip(scr, ps, &now, show_ref ? &ref : NULL, var, dt, n,
	    &spec, &have_ref, &have_pin, &why);
	if (bounded == -1) {
		wattrset(pw->win, crt_attr(CRT_ERROR));
		mvwprintw(pw->win, pw->h / 2, 1, "no response: ");
		crt_addstr(pw->win, why, pw->w - 15);
		return;
	}
	plot_series_add(scr, ps, var, n, have_ref, have_pin, &spec, role);
	if (!bounded)
		spec.note = "UNSTABLE: grows without bound, clipped";
	/*
	 * With more than one curve, the legend takes the title's place on
	 * the top row (the y label names the quantity), so that the curves
	 * keep every other row.
	 */
	if (spec.nseries > 1)
		spec.title = NULL;

	view_plot_show(pw, &spec, role);
}
