/*
 * model_int.h -- what the files of the model library share and nobody
 * else needs but the model's own test: the state-space form of (7) for
 * one vehicle, law and speed, its steady state and eigenvalues, and a
 * few numeric helpers.
 */

#ifndef STEERLAB_MODEL_INT_H
#define STEERLAB_MODEL_INT_H

#include "model/model.h"

/* (7) as x' = A x + bf delta_f + br delta_r, x = (beta, r). */
struct sys {
	double u;		/* speed [m/s] */
	double A[2][2];		/* state matrix, yaw-rate feedback folded in */
	double bf[2], br[2];	/* input columns per rad of delta_f, delta_r */
	double s, p, det;	/* tr A / 2, s^2 - det A, det A */
};

/* sys.c: (7) at one speed, and what follows from A alone. */
void sys_build(const struct veh_params *, const struct law *, double u,
	    struct sys *);
int sys_stable(const struct sys *);
void sys_eig(const struct sys *, double re[2], double im[2]);
void sys_wn_zeta(const struct sys *, struct mdl_opt *wn, struct mdl_opt *zeta);
int sys_steady(const struct sys *, double df, double dr, double x[2]);
int steady_sys(const struct veh_params *, const struct law *,
	    const struct sys *, double k, double df, struct veh_steady *,
	    const char **why);
void freq_sys(const struct sys *, const struct law *, double k, double w,
	    double beta[2], double r[2]);
void ucrit_sys(const struct veh_params *, const struct law *,
	    struct mdl_opt *);

/* drive.c: the number of equal steps of at most dt in a piece of length len. */
size_t drive_steps(double len, double dt);

/* law.c */
int law_check_args(const struct veh_params *, const struct law *,
	    double u, double df, const char **why);

/* resp.c, mdl.c */
int resp_t90(const struct resp *, enum resp_var, struct mdl_opt *);
/* resp_grid() without its 4-way unrolling: the reference for its test. */
void resp_grid_plain(const struct resp *, double dt, size_t n,
	    double *beta, double *r, double *Ay);

/* num.c: a function of one variable for the root finder. */
typedef double	(*mdl_fn)(double, const void *);
double mdl_root(mdl_fn, const void *, double a, double b, double fa,
	    double fb);
/* num.c: the maximum of f on [lo, hi] by golden section: its argument. */
double mdl_golden(mdl_fn, const void *, double lo, double hi, int steps,
	    double *vmax);

/*
 * ode.c: one step of the Dormand-Prince 5(4) pair with error control
 * and Hairer's dense output of order 4, for systems of up to ODE_NMAX
 * equations.
 */
#define ODE_NMAX	8

typedef void	(*ode_fn)(double t, const double *x, double *dx,
		    const void *arg);

struct ode_dp {
	ode_fn f;
	const void *arg;
	int n;				/* equations */
	double rtol;			/* relative tolerance */
	const double *atol;		/* absolute tolerances, one each */
	double t;			/* time of x */
	double x[ODE_NMAX];		/* the state */
	double dx[ODE_NMAX];		/* its derivative (first same as last) */
	double t0, h;			/* the last step taken: [t0, t0 + h] */
	double rc[5][ODE_NMAX];		/* its dense output */
	long nf;			/* derivative evaluations */
};

/* Start at t with state x (n equations). */
void ode_start(struct ode_dp *, ode_fn, const void *arg, int n, double rtol,
	    const double *atol, double t, const double *x);
/*
 * Step from o->t towards tend by at most *h, shrinking the step until
 * its error is within tolerance, and set *h to the next step proposed.
 * Lands exactly on tend when it is within reach.  Fails if the step
 * falls below hmin or the state stops being finite.
 */
int ode_step(struct ode_dp *, double tend, double *h, double hmin);
/* The dense output at time t in the last step. */
void ode_dense(const struct ode_dp *, double t, double *x);

/*
 * nldrive.c: how the nonlinear car is integrated, shared with the step
 * response of nlstep.c.
 */
#define NL_HMIN		1e-12		/* smallest step [s] */
#define NL_STEPS_MAX	2000000L	/* most steps of one run */
/* Absolute tolerances of the state (NL_BETA ... NL_Q). */
extern const double nl_atol[];

#endif /* STEERLAB_MODEL_INT_H */
