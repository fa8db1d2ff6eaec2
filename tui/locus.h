/*
 * locus.h -- the root locus as the faces of steerlab show it: the poles
 * of the car under up to four laws at evenly spaced speeds, with the
 * characteristic and critical speeds and the poles there, and its plot
 * in the complex plane (Re across, Im up) with marks labelled with
 * speeds, the current speed highlighted and u_char and u_crit marked.
 *
 * The locus command and the full screen's locus view both go through
 * these, so they show the same numbers the same way.
 */

#ifndef STEERLAB_LOCUS_H
#define STEERLAB_LOCUS_H

#include "model/model.h"
#include "plot.h"

#define LCS_MAX_LAWS	4	/* the session's law and three --vs laws */
#define LCS_LAWNAME	64
#define LCS_U0		1.0	/* default speeds [m/s] */
#define LCS_U1		60.0
#define LCS_N		60

/* One law's locus. */
struct lcs_run {
	struct law law;
	struct veh_params veh;		/* its car: the set's, or a pinned one */
	char lawname[LCS_LAWNAME];
	struct mdl_poles *p;		/* at each of the set's n speeds */
	struct mdl_opt uchar, ucrit;	/* [m/s] */
	struct mdl_poles at_uchar;	/* the poles there, if uchar exists */
	struct mdl_poles at_ucrit;	/* and at ucrit */
};

/* The loci of up to LCS_MAX_LAWS laws over one range of speeds. */
struct lcs_set {
	struct veh_params veh;
	double u0, u1;	/* speed range [m/s] */
	int n;		/* speeds */
	double df;	/* front steer, for u_char of an amplitude law [rad] */
	int nlaw;
	struct lcs_run run[LCS_MAX_LAWS];
};

/*
 * Compute the loci at n speeds from u0 to u1 for each law, with u_char
 * and u_crit and the poles there.  On failure *cause names the law and
 * the set holds nothing to free.
 */
int lcs_compute(struct lcs_set *, const struct veh_params *, double u0,
	    double u1, int n, double df, int nlaw, const struct law *laws,
	    char names[][LCS_LAWNAME], const struct veh_params *vehs,
	    char **cause);
void lcs_free(struct lcs_set *);
/* Pole i of p as text: "-3.876", "-3.876 + 4.125i". */
void lcs_pole_text(const struct mdl_poles *, int i, char *buf, size_t size);
/*
 * The plot of the set: each law's two branches as series j (the upper,
 * labelled, and the lag's pole) and nlaw + j (the lower), then the
 * imaginary axis where there is room; a mark
 * every so many m/s labelled with its speed (the session law's only),
 * the poles at speed u (NaN: none) highlighted, at u_char and u_crit
 * marked, the lag's pole where a law has one, the real axis dashed.
 * title may be NULL; ylim, if not NULL, fixes Im to [ylim[0], ylim[1]].
 */
int lcs_plot(const struct lcs_set *, int width, int height, int ascii,
	    const char *title, double u, const double *ylim,
	    struct plot_grid *, char **cause);

#endif /* STEERLAB_LOCUS_H */
