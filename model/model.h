/*
 * model.h -- the linear two-degree-of-freedom vehicle with four-wheel
 * steering of SAE paper 880643 (Bernard, Vanderploeg, Shannan, 1988).
 *
 * This is the one public header of the model library.  The library is pure
 * C99 on <math.h>: no I/O, no globals, no allocation, no exit().  Every
 * function takes its inputs by const pointer, writes its results to memory
 * the caller owns, and returns 0 on success or -1 with *why set to a static
 * string naming what was wrong.  Numbers are SI throughout: angles in rad,
 * speeds in m/s, stiffnesses in N/rad, compliances in rad/N.  Equation
 * numbers in the comments, (1) to (42), are the paper's.
 *
 * Sections: vehicle (veh_), steer laws (law_), time responses (resp_),
 * frequency responses (freq_), virtual tests (vtest_), and the full set
 * of readouts (mdl_).
 */

#ifndef STEERLAB_MODEL_H
#define STEERLAB_MODEL_H

#include <stddef.h>

#define MDL_G		9.81	/* gravity [m/s^2], as in the paper */
#define MDL_U_MIN	1.0	/* lowest speed the model accepts [m/s] */

/*
 * An optional number: value is meaningful only when none is NULL;
 * otherwise none says in a few words why the quantity does not exist
 * ("understeer: K > 0", "unstable above u_crit").
 */
struct mdl_opt {
	double		 value;
	const char	*none;
};

/* ---------------------------------------------------------------- vehicle */

struct veh_params {
	double	M;	/* mass [kg] */
	double	a;	/* cg to front axle [m] */
	double	b;	/* cg to rear axle [m] */
	double	I;	/* yaw moment of inertia [kg m^2] */
	double	Caf;	/* front axle cornering stiffness C_alpha_f [N/rad] */
	double	Car;	/* rear axle cornering stiffness C_alpha_r [N/rad] */
	double	Cf;	/* front lateral-force steering compliance C_f [rad/N] */
	double	Cr;	/* rear lateral-force steering compliance C_r [rad/N] */
};

/* Check that every parameter is finite and in range (> 0, or >= 0 for C_f, C_r). */
int	veh_validate(const struct veh_params *, const char **why);
/* Check a forward speed: finite and >= MDL_U_MIN. */
int	veh_validate_speed(double u, const char **why);

double	veh_L(const struct veh_params *);	/* wheelbase a + b [m] */
double	veh_Wf(const struct veh_params *);	/* front static load M g b / L [N] */
double	veh_Wr(const struct veh_params *);	/* rear static load M g a / L [N] */
double	veh_Caf_eff(const struct veh_params *);	/* (6a) C'af = Caf / (1 + Caf C_f) */
double	veh_Car_eff(const struct veh_params *);	/* (6b) C'ar = Car / (1 + Car C_r) */
double	veh_K(const struct veh_params *);	/* (11) K = Wf/C'af - Wr/C'ar [rad per g] */
double	veh_Q(const struct veh_params *);	/* (42) Q = b C'ar / (a C'af) */

/* ------------------------------------------------------------- steer laws */

#define LAW_TABLE_MAX	32

enum law_kind {
	LAW_FRONT,		/* front steer only: k = 0 */
	LAW_CONST,		/* constant ratio k */
	LAW_ZS,			/* Sano's zero steady-state sideslip, (1) */
	LAW_HONDA,		/* Honda amplitude law: rear angle against front angle */
	LAW_SPEED_TABLE,	/* user table of k against speed */
	LAW_STEER_TABLE,	/* user table of rear against front steer angle */
	LAW_PHASE		/* k(u) equalising the phase lags of r and Ay */
};

/*
 * A rear/front steer law.  The feed-forward part gives delta_r = k delta_f
 * with k = k(u, delta_f); the optional dynamics (beyond the paper) act on
 * that feed-forward path, and kr adds yaw-rate feedback:
 *	delta_r(t) = k * lag(delta_f(t - delay)) + kr * r(t).
 * Tables hold x strictly increasing; steer tables are odd in delta_f and
 * pass through the origin.  Outside a table the end value is held.
 */
struct law {
	enum law_kind	kind;
	double		k;		/* ratio for LAW_CONST [-] */
	double		f_eq;		/* LAW_PHASE: frequency of equal lags [Hz] */
	int		n;		/* number of table points */
	double		x[LAW_TABLE_MAX];	/* speed [m/s] or front angle [rad] */
	double		y[LAW_TABLE_MAX];	/* ratio [-] or rear angle [rad] */
	double		delay;		/* pure delay of the rear path [s], 0: none */
	double		lag;		/* first-order lag time constant [s], 0: none */
	double		kr;		/* yaw-rate feedback gain [rad per rad/s] */
};

/* Fill *l with a law of the given kind and its default settings. */
void	law_init(struct law *, enum law_kind);
/* Check a law's settings and table. */
int	law_validate(const struct law *, const char **why);
/* Does k depend on speed (zs, speed table, phase law)? */
int	law_speed_dependent(const struct law *);
/*
 * The ratio k = delta_r / delta_f and the local ratio k_L = d delta_r /
 * d delta_f, (24), at speed u and front steer df.  At df = 0 an amplitude
 * law gives its small-angle slope for both.
 */
int	law_ratio(const struct law *, const struct veh_params *, double u,
	    double df, double *k, double *kL, const char **why);
/* (1) Sano's zero-sideslip ratio at speed u. */
double	law_zs_k(const struct veh_params *, double u);

/* ------------------------------------------------------ steady state (8-9) */

struct veh_steady {
	double	k;	/* ratio used [-] */
	double	r;	/* yaw rate [rad/s] */
	double	Ay;	/* lateral acceleration [m/s^2] */
	double	beta;	/* sideslip [rad] */
	double	R;	/* turn radius [m]; +inf is never returned: see why */
};

/*
 * Closed-form steady turn for steer df at speed u: (8) r, (9) Ay, beta
 * from (7a), R = u / r (28).  Fails where there is no steady state
 * (k = 1: no yaw; u >= u_crit: unstable).
 */
int	veh_steady(const struct veh_params *, const struct law *, double u,
	    double df, struct veh_steady *, const char **why);

/* ------------------------------------------------------- time responses */

enum resp_var {
	RESP_BETA,	/* sideslip [rad] */
	RESP_R,		/* yaw rate [rad/s] */
	RESP_AY		/* lateral acceleration u (dbeta/dt + r) [m/s^2] */
};

/*
 * A linear system (7) prepared for one vehicle, law, speed and step
 * amplitude, so that its exact step response can be evaluated at any time.
 * The fields are the library's; callers only pass the struct around.
 */
struct resp {
	double	u, df, dr;		/* speed [m/s], step amplitudes [rad] */
	double	A[2][2];		/* state matrix, feedback included */
	double	bf[2], br[2];		/* input columns for delta_f and delta_r */
	double	delay, lag;		/* rear-path dynamics [s] */
	double	lre[2], lim[2];		/* eigenvalues of A */
	double	xss[2];			/* steady state of beta, r, if stable */
	int	stable;			/* both eigenvalues in the left half plane */
	int	has_ss;			/* a steady state exists */
	double	scratch[16];		/* precomputed terms of the solution */
};

/* Prepare the step response of (7) to delta_f = df, delta_r = k df. */
int	resp_init(struct resp *, const struct veh_params *, const struct law *,
	    double u, double df, const char **why);
/* The exact response at time t >= 0: any output pointer may be NULL. */
void	resp_at(const struct resp *, double t, double *beta, double *r,
	    double *Ay);
/* Derivatives at time t (dbeta/dt, dr/dt); at t = 0+ dr/dt is (37). */
void	resp_rate_at(const struct resp *, double t, double *dbeta, double *dr);
/*
 * The exact response at t = i dt for i = 0 .. n-1, stepped with the
 * transition matrix e^{A dt}: a few multiply-adds a sample, no
 * integration error.  Any output array may be NULL.
 */
void	resp_grid(const struct resp *, double dt, size_t n, double *beta,
	    double *r, double *Ay);

struct resp_metrics {
	struct mdl_opt	ss;		/* steady-state value */
	struct mdl_opt	t90;		/* first time at 90% of ss [s]; 0 if it starts there */
	struct mdl_opt	tpeak;		/* time of the first peak [s] */
	struct mdl_opt	peak;		/* value at the first peak */
	struct mdl_opt	overshoot;	/* (peak - ss) / ss [-] */
};

/* ISO 7401 style metrics of one output, found on the closed form. */
int	resp_metrics(const struct resp *, enum resp_var,
	    struct resp_metrics *, const char **why);

/* ----------------------------------------------------- frequency response */

struct freq_point {
	double	f;			/* frequency [Hz] */
	double	r_gain, r_phase;	/* r/delta_f [1/s], phase [rad] */
	double	ay_gain, ay_phase;	/* Ay/delta_f [m/s^2 per rad], phase [rad] */
	double	beta_gain, beta_phase;	/* beta/delta_f [-], phase [rad] */
};

/* Gain and phase of (7) with the law's rear path, at frequency f [Hz]. */
int	freq_at(const struct veh_params *, const struct law *, double u,
	    double df, double f, struct freq_point *, const char **why);

/* ----------------------------------------------------------- virtual tests */

#define VTEST_MAX	64

enum vtest_kind {
	VTEST_RADIUS,	/* constant radius R, speed varied (15), (18) */
	VTEST_SPEED,	/* constant speed U, steer varied (17), (19), (27) */
	VTEST_STEER	/* constant front steer DF, speed varied (Figure 6) */
};

struct vtest_row {
	double	ay_g;	/* Ay/g [-] */
	double	u;	/* speed [m/s] */
	double	df;	/* front steer [rad] */
	double	dr;	/* rear steer [rad] */
	double	kL;	/* local ratio at this point [-] */
	double	L_R;	/* L/R [rad] */
};

struct vtest_result {
	enum vtest_kind		kind;
	double			arg;		/* R [m], U [m/s] or DF [rad] */
	int			n;
	struct vtest_row	row[VTEST_MAX];
	double			slope_df;	/* fitted d delta_f / d(Ay/g) [rad] */
	double			slope_net;	/* fitted d(delta_f - delta_r) / d(Ay/g) [rad] */
	double			slope_LR;	/* fitted d(L/R) / d(Ay/g) [rad] */
	double			K_fit;		/* K recovered from the test [rad per g] */
	double			K_11;		/* K from (11), for comparison */
};

/* Run a virtual test at n levels of Ay/g from 0 to ay_max, on the model. */
int	vtest_run(const struct veh_params *, const struct law *,
	    enum vtest_kind, double arg, int n, double ay_max,
	    struct vtest_result *, const char **why);

/* ------------------------------------------------------------- readouts */

/* Every readout the simulator shows, for one vehicle, law, u and df. */
struct mdl_readouts {
	double		k, kL;		/* ratio and local ratio (24) [-] */
	double		Caf_eff, Car_eff;	/* (6a), (6b) [N/rad] */
	double		L, Wf, Wr;	/* [m], [N], [N] */
	double		K;		/* (11) [rad per g] */
	double		Q;		/* (42) [-] */
	struct mdl_opt	tstar;		/* (36)-(41) [s] */
	struct mdl_opt	uchar;		/* (29), (33) or numeric [m/s] */
	struct mdl_opt	ucrit;		/* (35), or closed loop with feedback [m/s] */
	struct mdl_opt	r_ss;		/* (8) [rad/s] */
	struct mdl_opt	Ay_ss;		/* (9) [m/s^2] */
	struct mdl_opt	beta_ss;	/* [rad] */
	struct mdl_opt	R;		/* (28) [m] */
	struct mdl_opt	t90_r, t90_Ay;	/* 90% response times [s] */
	struct mdl_opt	wn, zeta;	/* natural frequency [rad/s], damping [-] */
	double		eig_re[2], eig_im[2];	/* eigenvalues of (7) [1/s] */
	int		stable;
};

/* Compute every readout: one call per change of state. */
int	mdl_update(const struct veh_params *, const struct law *, double u,
	    double df, struct mdl_readouts *, const char **why);

/* Characteristic speed: (29), (33) for zero sideslip, else by search. */
int	mdl_uchar(const struct veh_params *, const struct law *, double df,
	    struct mdl_opt *, const char **why);
/* Critical speed: (35), or the closed-loop stability limit with feedback. */
int	mdl_ucrit(const struct veh_params *, const struct law *, double df,
	    struct mdl_opt *, const char **why);

#endif /* STEERLAB_MODEL_H */
