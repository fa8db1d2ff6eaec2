/*
 * manoeuvre.h -- manoeuvres as the faces of steerlab use them: the words of
 * a manoeuvre ("lane-change 4 s"), a drive of one manoeuvre for several
 * laws kept with the state it was computed at, the path plot with the
 * car's outline on it, and the car seen from above at one instant.
 *
 * The drive command, the car command and the full screen's car view all
 * go through these, so they show the same numbers the same way.
 */

#ifndef STEERLAB_MANOEUVRE_H
#define STEERLAB_MANOEUVRE_H

#include <stddef.h>

#include "model/model.h"
#include "plot.h"

#define DRV_MAX_LAWS	4	/* the session's law and three --vs laws */
#define DRV_LAWNAME	64

/* The sampled quantities, in the order of the exported columns. */
enum drv_var {
	DRV_T, DRV_DF, DRV_DR, DRV_R, DRV_AY, DRV_BETA, DRV_PSI, DRV_X, DRV_Y,
	DRV_NVAR
};

/* How a quantity is named and shown. */
struct drv_varinfo {
	const char *name;	/* column and --plot name: "Ay" */
	const char *unit;	/* display unit: "g" */
	double scale;		/* display units per SI unit */
	const char *what;	/* in words: "lateral acceleration" */
};

extern const struct drv_varinfo drv_vars[DRV_NVAR];

/* One law driven through the manoeuvre; samples in SI units. */
struct drv_run {
	struct law law;
	struct veh_params veh;	/* its car: the set's, or a pinned one */
	struct tyre tyre;
	char lawname[DRV_LAWNAME];
	size_t n;
	double *v[DRV_NVAR];
	struct drive_metrics met;
};

/* A drive of one manoeuvre for up to DRV_MAX_LAWS laws. */
struct drv_set {
	struct drive_man man;
	double time;	/* --time as given, 0: the default span */
	double span;	/* [s] */
	struct veh_params veh;
	struct tyre tyre;
	double u, df;	/* [m/s], amplitude [rad] */
	int equal;	/* the path at equal scales (--equal), else y larger */
	int nlaw;
	struct drv_run run[DRV_MAX_LAWS];
};

/*
 * Parse the words of a manoeuvre: step | sine F [Hz] [N] | lane-change
 * [T [s]] | ramp RATE [deg/s|rad/s].  Returns the number of words used
 * (all of them), or -1 with *cause.
 */
int drv_parse(int argc, char **argv, struct drive_man *, char **cause);
/* The manoeuvre in words for a title: "lane change of 4 s". */
void drv_describe(const struct drive_man *, char *buf, size_t size);
/* The time span: time if > 0, else the manoeuvre plus 2 s (a step: 4 s). */
double drv_span(const struct drive_man *, double df, double time);
/*
 * Drive the manoeuvre for each law at the vehicle, speed and amplitude
 * given; law j on vehicle vehs[j] with tyre tys[j] when those are not
 * NULL (a pinned car).  On failure *cause names the law and the set
 * holds nothing.
 */
int drv_compute(struct drv_set *, const struct veh_params *,
	    const struct tyre *, double u, double df,
	    const struct drive_man *, double span, int nlaw,
	    const struct law *laws, char names[][DRV_LAWNAME],
	    const struct veh_params *vehs, const struct tyre *tys,
	    char **cause);
void drv_free(struct drv_set *);
/* Print the note of each kind of law used (the Honda curve's), once. */
struct out;
void drv_law_notes(struct out *, const struct law *, int nlaw);
/*
 * Is the car unstable under the law at speed u?  If so, 1 with buf
 * saying so, with the pole (or pair) right of 0 and u_crit where the
 * speed is above it: "unstable at u = 40 m/s, above u_crit = 35.25 m/s
 * (pole +0.4103 1/s)", brief: without "at u = 40 m/s,", for a plot's
 * note.  A drive there is a spin, not the manoeuvre.
 */
int drv_unstable(const struct veh_params *, const struct law *, double u,
	    int brief, char *buf, size_t size);
/* The value of variable var of run r at time t, by linear interpolation. */
double drv_value(const struct drv_run *, enum drv_var, double t);
/* y at t from n samples at increasing times tt, linearly between them. */
double drv_interp(const double *tt, const double *y, size_t n, double t);

/*
 * The path plot: y against x, drawn larger than x so that the paths fill
 * the plot (the note says how much: "y x8") unless the set asks for
 * equal scales, one path per law, and
 * the car's outline at its heading: every so many metres when tcar is
 * NaN, else once per law at time tcar.  title may be NULL.
 */
int drv_path_plot(const struct drv_set *, int width, int height,
	    int ascii, const char *title, double tcar, struct plot_grid *,
	    char **cause);

/* The car from above at one instant: what is drawn and labelled. */
struct drv_car {
	double t;		/* [s], or NaN for a steady turn */
	double df, dr;		/* steer angles [rad] */
	double beta, r;		/* sideslip [rad], yaw rate [rad/s] */
	struct veh_tyres ty;	/* slip angles and side forces */
	int sat_f, sat_r;	/* the axle slides: at or beyond alpha_sl */
};

/*
 * The car at time t of run 0 of the set (t within its span), or, with
 * set NULL, in the steady turn of the given state.
 */
int drv_car_at(const struct drv_set *, double t, struct drv_car *,
	    char **cause);
int drv_car_steady(const struct veh_params *, const struct tyre *,
	    const struct law *, double u, double df, struct drv_car *,
	    char **cause);
/*
 * Draw the car from above in its own frame (x forward, y to the left):
 * body and axis, wheels at their steer angles, the velocity at the cg at
 * beta, the velocities of the axles at their slip angles to the wheels,
 * the side forces as arrows, all angles drawn enlarged (the factor is in
 * the note) so that a degree can be seen; the legend gives the values.
 * An axle at its limit (sliding, on the fiala tyre) has its wheels drawn
 * as a seventh series and its force marked "!".  compact, for a small
 * pane: no legend, the slip angles and forces in the note and the
 * enlargement (and which axle slides) in the title.
 */
/* How the car is drawn: the enlargement of its angles, the force drawn
 * longest; fixed over a drive so that an animation keeps its scale. */
struct drv_carscale {
	double enlarge;	/* angles drawn this many times [-] */
	double fmax;	/* the side force of the longest arrow [N] */
};

/* The scale for every instant of run 0 of a drive. */
void drv_set_scale(const struct drv_set *, struct drv_carscale *);
#define DRV_CAR_NSERIES	7	/* the car's series; the last: a sliding axle's wheels */
int drv_car_plot(const struct drv_car *, const struct veh_params *,
	    double u, const struct drv_carscale *, int width, int height,
	    int ascii, const char *title, int compact, struct plot_grid *,
	    char **cause);

#endif /* STEERLAB_MANOEUVRE_H */
