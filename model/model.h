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
 * frequency responses (freq_), virtual tests (vtest_), manoeuvres
 * (drive_), and the full set of readouts (mdl_).
 */

#ifndef STEERLAB_MODEL_H
#define STEERLAB_MODEL_H

#include <stddef.h>

#define MDL_PI		3.14159265358979323846
#define MDL_DEG		(MDL_PI / 180)	/* one degree [rad] */
#define MDL_DEG_PER_RAD	(180 / MDL_PI)	/* one radian [deg] */
#define MDL_G		9.81	/* gravity [m/s^2], as in the paper */
#define MDL_U_MIN	1.0	/* lowest speed the model accepts [m/s] */
#define MDL_U_SEARCH	150.0	/* top of the speed searches (u_char, u_crit) [m/s] */
#define MDL_DF_MAX	(45 * MDL_DEG)	/* largest front steer, 45 deg [rad] */
#define MDL_F_EQ	1.0	/* default phase-lag frequency: the phase law's, the readouts' [Hz] */

/*
 * The low-speed limit.  Equations (3) and (7) divide by u: the slip
 * angles beta + a r / u and beta - b r / u, the damping terms
 * (C'af + C'ar) / (M u) and the 1/u^2 coupling all grow without bound as
 * the car slows, so near standstill the eigenvalues of (7) run off to
 * -infinity and the tyre slip angles are no longer small: the linear tyre
 * (2) and the small-angle geometry stop describing the car, which then
 * follows the kinematic (Ackermann) path R = L / (delta_f - delta_r) of
 * (13).  Tyre lag (relaxation length), ignored by the paper, also matters
 * more and more there.  The model therefore refuses u < MDL_U_MIN; the
 * "very low speed" limits of the paper (radius L / delta, k -> -b/a for
 * zero sideslip) are taken as limits of the formulas, not simulated.
 */

/*
 * An optional number: value is meaningful only when none is NULL;
 * otherwise none says in a few words why the quantity does not exist
 * ("understeer: K > 0", "unstable above u_crit").
 */
struct mdl_opt {
	double value;
	const char *none;
};

/* ---------------------------------------------------------------- vehicle */

struct veh_params {
	double M;	/* mass [kg] */
	double a;	/* cg to front axle [m] */
	double b;	/* cg to rear axle [m] */
	double I;	/* yaw moment of inertia [kg m^2] */
	double Caf;	/* front axle cornering stiffness C_alpha_f [N/rad] */
	double Car;	/* rear axle cornering stiffness C_alpha_r [N/rad] */
	double Cf;	/* front lateral-force steering compliance C_f [rad/N] */
	double Cr;	/* rear lateral-force steering compliance C_r [rad/N] */
};

/* Check that every parameter is finite and in range (> 0, or >= 0 for C_f, C_r). */
int veh_validate(const struct veh_params *, const char **why);
/* Check a forward speed: finite and >= MDL_U_MIN (see the low-speed limit). */
int veh_validate_speed(double u, const char **why);
/* Check a front steer amplitude: finite and |df| <= MDL_DF_MAX. */
int veh_validate_steer(double df, const char **why);

double veh_L(const struct veh_params *);	/* wheelbase a + b [m] */
double veh_Wf(const struct veh_params *);	/* front static load M g b / L [N] */
double veh_Wr(const struct veh_params *);	/* rear static load M g a / L [N] */
double veh_Caf_eff(const struct veh_params *);	/* (6a) C'af = Caf / (1 + Caf C_f) */
double veh_Car_eff(const struct veh_params *);	/* (6b) C'ar = Car / (1 + Car C_r) */
double veh_K(const struct veh_params *);	/* (11) K = Wf/C'af - Wr/C'ar [rad per g] */
double veh_Q(const struct veh_params *);	/* (42) Q = b C'ar / (a C'af) */
/* (17) d(L/R) / d(Ay/g) at constant speed u: g L / u^2 [rad per g]. */
double veh_LR_slope(const struct veh_params *, double u);
/* Static margin: the neutral-steer point behind the cg over L, of K's sign [-]. */
double veh_SM(const struct veh_params *);

/* A named vehicle: Table 1 and a few documented others (preset.c). */
struct veh_preset {
	const char *name;	/* what "preset NAME" takes */
	const char *desc;	/* one line */
	const char *source;	/* where the numbers come from */
	struct veh_params p;
};

extern const struct veh_preset veh_presets[];	/* ends with a NULL name */
/* The preset called name, or NULL. */
const struct veh_preset *veh_preset_find(const char *name);

/* ------------------------------------------------------------- steer laws */

#define LAW_TABLE_MAX	32
#define LAW_K_MAX	10.0	/* largest |k| of a constant or speed-table law [-] */
#define LAW_DELAY_MAX	2.0	/* longest rear-path delay [s] */
#define LAW_LAG_MAX	2.0	/* longest rear-path lag time constant [s] */
#define LAW_KR_MAX	5.0	/* largest |kr| of the yaw-rate feedback [s] */
#define LAW_F_EQ_MIN	0.01	/* LAW_PHASE frequency range [Hz] */
#define LAW_F_EQ_MAX	20.0
#define LAW_PHASE_KMIN	(-1.0)	/* LAW_PHASE looks for k in this bracket [-] */
#define LAW_PHASE_KMAX	1.0

/*
 * The kinds of law, in the order the panel and help list them.  What
 * each one is (its name, arguments, table, what its k depends on) is a
 * row of law_table[]; code asks the row, not the kind.
 */
enum law_kind {
	LAW_FRONT,		/* front steer only: k = 0 */
	LAW_CONST,		/* constant ratio k */
	LAW_ZS,			/* Sano's zero steady-state sideslip, (1) */
	LAW_HONDA,		/* Honda amplitude law: rear angle against front angle */
	LAW_PHASE,		/* k(u) equalising the phase lags of r and Ay */
	LAW_SPEED_TABLE,	/* user table of k against speed */
	LAW_STEER_TABLE,	/* user table of rear against front steer angle */
	LAW_NKINDS		/* not a law: how many there are */
};

/*
 * A rear/front steer law.  The feed-forward part gives delta_r = k delta_f
 * with k = k(u, delta_f); the optional dynamics (beyond the paper) act on
 * that feed-forward path, and kr adds yaw-rate feedback:
 *	delta_r(t) = k * lag(delta_f(t - delay)) + kr * r(t).
 * Tables hold x strictly increasing and are interpolated by the
 * Fritsch-Carlson monotone cubic (PCHIP): no overshoot between knots.
 * Outside a table the end value is held.  A steer table (LAW_STEER_TABLE,
 * LAW_HONDA) gives the rear angle against the front angle for df >= 0,
 * starts at the origin (x[0] = y[0] = 0) and is extended as an odd
 * function to df < 0.  A speed table gives k against u.
 *
 * LAW_HONDA is preloaded by law_init() with a teaching curve shaped to the
 * paper's description of its Figure 1 (about 0.55 at small angles, through
 * zero near 12 deg to counter-phase), with the published Prelude figures
 * at the ends (1.5 deg in phase at most, 5.3 deg counter-phase at lock).
 * It is not measured Honda data.
 *
 * LAW_PHASE, in the spirit of Takiguchi et al. (whose criterion the paper
 * names only in words): at each speed, the k in [LAW_PHASE_KMIN,
 * LAW_PHASE_KMAX] for which r and Ay have the same phase lag at f_eq.
 * Re(beta conj(r)) = 0 there, which is quadratic in k, so the roots are
 * found exactly; of two, the smaller |k| is taken.
 *
 * The rear-path dynamics act on the feed-forward part only: delay is a
 * pure time delay, lag a first-order lag k / (1 + lag s).  kr feeds the
 * yaw rate back to the rear wheels; it is folded into the state matrix of
 * (7) and so, unlike any feed-forward law, moves the eigenvalues.
 */
struct law {
	enum law_kind kind;
	double k;			/* ratio for LAW_CONST [-] */
	double f_eq;			/* LAW_PHASE: frequency of equal lags [Hz] */
	int n;				/* number of table points */
	double x[LAW_TABLE_MAX];	/* speed [m/s] or front angle [rad] */
	double y[LAW_TABLE_MAX];	/* ratio [-] or rear angle [rad] */
	double delay;			/* pure delay of the rear path [s], 0: none */
	double lag;			/* first-order lag time constant [s], 0: none */
	double kr;			/* yaw-rate feedback gain [rad per rad/s] */
};

/*
 * Fill *l with a law of the given kind and its default settings: k = 0,
 * f_eq = MDL_F_EQ, no dynamics; LAW_HONDA and LAW_STEER_TABLE get the
 * Honda curve, LAW_SPEED_TABLE an illustrative speed-sensing curve
 * (counter-phase below about 10 m/s, in phase above).
 */
void law_init(struct law *, enum law_kind);
/* Check a law's settings and table. */
int law_validate(const struct law *, const char **why);
/*
 * The ratio k = delta_r / delta_f and the local ratio k_L = d delta_r /
 * d delta_f, (24), at speed u and front steer df.  At df = 0 an amplitude
 * law gives its small-angle slope for both.
 */
int law_ratio(const struct law *, const struct veh_params *, double u,
	    double df, double *k, double *kL, const char **why);
typedef int	(*law_ratio_fn)(const struct law *, const struct veh_params *,
		    double u, double df, double *k, double *kL,
		    const char **why);

/* What a law's k depends on, and what it is (law_entry.flags). */
#define LAW_F_SPEED	0x1	/* k changes with the speed u */
#define LAW_F_STEER	0x2	/* k changes with the front steer angle */
#define LAW_F_ZERO	0x4	/* k = 0: the rear wheels steer only by feedback */
#define LAW_F_USER	0x8	/* its table is the user's: given, shown, saved */

/* The one number a law takes after its name, if any. */
enum law_arg {
	LAW_ARG_NONE,
	LAW_ARG_RATIO,		/* k, required: "const K" [-] */
	LAW_ARG_FREQ		/* f_eq, optional: "phase [F [Hz]]" [Hz] */
};

/* What a law's table x[], y[] holds, if it has one. */
enum law_points {
	LAW_PTS_NONE,
	LAW_PTS_SPEED,		/* x speed [m/s], y ratio k [-] */
	LAW_PTS_STEER		/* x front, y rear angle [rad], odd in df */
};

/*
 * A kind of law: everything the parser, the save file, the panel, help
 * and the report know of it, and its k(u, df).  Adding a law is a row of
 * law_table[] (law.c) and its ratio function.
 */
struct law_entry {
	const char *name;	/* "speed-table": the law command's, the file's */
	enum law_kind kind;	/* its index in law_table[] */
	const char *args;	/* usage of its arguments: "U1:K1 U2:K2 ..." */
	const char *text;	/* one line of help */
	int flags;		/* LAW_F_* */
	enum law_arg arg;
	enum law_points points;
	double u_min;		/* lowest speed where it has a k [m/s]; > 0: no u_char */
	const char *note;	/* NULL, or a caution wherever it is used */
	law_ratio_fn ratio;	/* k and k_L at u and df */
};

/* Every kind, indexed by enum law_kind, ended by a row with a NULL name. */
extern const struct law_entry law_table[];
/* The row of a kind, or NULL for a value that is no kind. */
const struct law_entry *law_entry_of(enum law_kind);
/* Does k depend on speed (zs, speed table, phase law)? */
int law_speed_dependent(const struct law *);
/* Does the law ever steer the rear wheels (not front steer alone)? */
int law_steers_rear(const struct law *);
/* (1) Sano's zero-sideslip ratio at speed u (u = 0 gives -b/a). */
double law_zs_k(const struct veh_params *, double u);

/* ------------------------------------------------------ steady state (8-9) */

struct veh_steady {
	double k;	/* feed-forward ratio used [-] */
	double dr;	/* rear steer in the steady turn, feedback included [rad] */
	double r;	/* yaw rate [rad/s] */
	double Ay;	/* lateral acceleration [m/s^2] */
	double beta;	/* sideslip [rad] */
	double R;	/* turn radius u / r, signed like r [m]; +inf is never returned: see why */
};

/*
 * Closed-form steady turn for steer df at speed u: (8) r, (9) Ay, beta
 * from (7a), R = u / r (28).  With yaw-rate feedback the closed-loop
 * steady state -A^-1 B of (7) is used instead.  Fails where there is no
 * steady turn (df = 0: straight ahead; k = 1: no yaw; unstable speed).
 */
int veh_steady(const struct veh_params *, const struct law *, double u,
	    double df, struct veh_steady *, const char **why);

/* ------------------------------------------------------- time responses */

enum resp_var {
	RESP_BETA,	/* sideslip [rad] */
	RESP_R,		/* yaw rate [rad/s] */
	RESP_AY		/* lateral acceleration u (dbeta/dt + r) [m/s^2] */
};

/* How the rear steer of a prepared response enters (struct resp). */
enum resp_rear {
	RESP_REAR_WITH_FRONT,	/* no delay or lag: part of the front input b0 */
	RESP_REAR_DELAYED,	/* b1: a step that starts at t = delay */
	RESP_REAR_LAGGED	/* b1: from the delay on, a step through the lag */
};

/*
 * A linear system (7) prepared for one vehicle, law, speed and step
 * amplitude, so that its exact step response can be evaluated at any time.
 * Callers may read the documented fields; the rest are the library's.
 *
 * The solution is closed form: with s = tr A / 2, p = s^2 - det A and
 * P = A - s I (so that P^2 = p I),
 *	e^{At} = e^{st} [cosh(sqrt(p) t) I + sinh(sqrt(p) t)/sqrt(p) P]
 * (cos and sin when p < 0, series near p t^2 = 0), and the response to a
 * step input b is int_0^t e^{A s} ds b, evaluated without dividing by
 * det A so that it stays finite at u_crit.  A delayed rear step is the
 * same response shifted; a lagged one adds the exact response to
 * e^{-t/lag}.  Values at t = 0 (and at the delay) are those just after
 * the step.  An unstable response grows as e^{lre[0] t}; so that it is
 * never Inf or NaN it is held at its value at tmax = 600 / lre[0] (a
 * growth of e^600), far beyond any plotted range unless the car diverges
 * at hundreds per second.
 */
struct resp {
	double u, df, dr;	/* speed [m/s], step amplitudes [rad], dr = k df */
	double k, kL;		/* ratio and local ratio used [-] */
	double A[2][2];		/* state matrix, feedback included */
	double bf[2], br[2];	/* input columns for delta_f and delta_r */
	double delay, lag;	/* rear-path dynamics [s] */
	double lre[2], lim[2];	/* eigenvalues of A [1/s] */
	double xss[2];		/* steady state of beta, r, if has_ss */
	int stable;		/* both eigenvalues in the left half plane */
	int has_ss;		/* a steady state exists (stable) */
	double tmax;		/* responses held beyond: growth e^600 [s] */
	/* the library's: */
	double s, p, det;	/* tr A / 2, s^2 - det A, det A */
	double mu;		/* -1 / lag, or 0 */
	double b0[2], pb0[2];	/* input acting from t = 0, and P b0 */
	double b1[2], pb1[2];	/* delayed or lagged rear input, P b1 */
	enum resp_rear rear;	/* how the rear input enters */
};

/* Prepare the step response of (7) to delta_f = df, delta_r = k df (+ kr r). */
int resp_init(struct resp *, const struct veh_params *, const struct law *,
	    double u, double df, const char **why);
/* The exact response at time t >= 0 (t < 0 is taken as 0): any output pointer may be NULL. */
void resp_at(const struct resp *, double t, double *beta, double *r,
	    double *Ay);
/* Derivatives at time t (dbeta/dt, dr/dt); at t = 0+ dr/dt is (37). */
void resp_rate_at(const struct resp *, double t, double *dbeta, double *dr);
/*
 * The exact response at t = i dt for i = 0 .. n-1, stepped with the
 * transition matrix e^{A dt}: a few multiply-adds a sample, no
 * integration error.  Any output array may be NULL.  A rear delay that
 * falls between samples is handled exactly (the state is re-seeded from
 * the closed form at the first sample after it).
 */
void resp_grid(const struct resp *, double dt, size_t n, double *beta,
	    double *r, double *Ay);

struct resp_metrics {
	struct mdl_opt ss;		/* steady-state value */
	struct mdl_opt t90;		/* first time at 90% of ss [s]; 0 if it starts there */
	struct mdl_opt tpeak;		/* time of the first peak above ss [s] */
	struct mdl_opt peak;		/* value at that peak */
	struct mdl_opt overshoot;	/* (peak - ss) / ss [-] */
};

/*
 * ISO 7401 style metrics of one output, found on the closed form by
 * bracketing (a scan whose step follows the eigenvalues) and a root
 * search, with the response normalised by its steady state (so negative
 * steps work).  The peak is the first local maximum above the steady
 * state; none where there is no steady state, where it is zero, or where
 * the response never passes it (overdamped).
 */
int resp_metrics(const struct resp *, enum resp_var,
	    struct resp_metrics *, const char **why);

/* ----------------------------------------------------- frequency response */

struct freq_point {
	double f;			/* frequency [Hz] */
	double r_gain, r_phase;		/* r/delta_f [1/s], phase [rad] */
	double ay_gain, ay_phase;	/* Ay/delta_f [m/s^2 per rad], phase [rad] */
	double beta_gain, beta_phase;	/* beta/delta_f [-], phase [rad] */
};

/*
 * Gain and phase of (7) with the law's rear path, at frequency f [Hz]:
 * with w = 2 pi f and D(jw) = e^{-jw delay} / (1 + jw lag),
 *	[beta, r]^T = (jw I - A)^-1 (bf + k D(jw) br) delta_f,
 *	Ay = u (jw beta + r),
 * A including the feedback.  Phases are principal values in (-pi, pi]
 * (negative: the output lags); k = k(u, df) for an amplitude law.
 */
int freq_at(const struct veh_params *, const struct law *, double u,
	    double df, double f, struct freq_point *, const char **why);

/* ----------------------------------------------------------- virtual tests */

#define VTEST_MAX	64

enum vtest_kind {
	VTEST_RADIUS,	/* constant radius R, speed varied (15), (18) */
	VTEST_SPEED,	/* constant speed U, steer varied (17), (19), (27) */
	VTEST_STEER	/* constant front steer DF, speed varied (Figure 6) */
};

struct vtest_row {
	const char *none;	/* NULL, or why the law has no k at this row's speed */
	double ay_g;		/* Ay/g [-] */
	double u;		/* speed [m/s] */
	double df;		/* front steer [rad] */
	double dr;		/* rear steer [rad] */
	double kL;		/* local ratio at this point [-] */
	double L_R;		/* L/R [rad] */
};

struct vtest_result {
	enum vtest_kind kind;
	double arg;	/* R [m], U [m/s] or DF [rad] */
	int n;
	struct vtest_row row[VTEST_MAX];
	double slope_df;	/* fitted d delta_f / d(Ay/g) [rad] */
	double slope_net;	/* fitted d(delta_f - delta_r) / d(Ay/g) [rad] */
	double slope_LR;	/* fitted d(L/R) / d(Ay/g) [rad] */
	double K_fit;		/* (15), (18), (19): slope_net - slope_LR [rad per g] */
	double K_front;		/* (15), (17) read on delta_f alone: slope_df - slope_LR */
	double K_27;		/* (27): slope_df (1 - mean k_L) - slope_LR */
	double kL_mean;		/* mean k_L of the rows [-] */
	double K_11;		/* K from (11), for comparison */
};

/*
 * Run a virtual test at n (2 .. VTEST_MAX) levels of Ay/g evenly spaced in
 * (0, ay_max], ay_max <= 2, on the model: each row is the simulated steady
 * state -A^-1 B of (7) (not the closed form (8)), the unknown (speed or
 * steer) found by root search.  The slopes are least-squares fits over
 * the rows.  Every K estimate is K = (delta_f - delta_r)' - (L/R)', the
 * derivative form of (18), read the way each test reads it.  A row whose
 * speed has no k (the phase law) has none set, its level and speed
 * kept and the rest NAN; the fits are over the other rows, and the test
 * fails only when fewer than two remain.
 */
int vtest_run(const struct veh_params *, const struct law *,
	    enum vtest_kind, double arg, int n, double ay_max,
	    struct vtest_result *, const char **why);

/* ------------------------------------------------------------ manoeuvres */

#define DRIVE_F_MAX	20.0	/* highest sine frequency [Hz] */
#define DRIVE_N_MAX	100	/* most sine periods */
#define DRIVE_T_MIN	0.1	/* shortest lane change [s] */
#define DRIVE_T_MAX	60.0	/* longest lane change [s] */
#define DRIVE_RATE_MAX	(2000 * MDL_DEG)	/* fastest steer ramp [rad/s] */
#define DRIVE_SPAN_MAX	600.0	/* longest time span [s] */
#define DRIVE_KNOTS	8	/* most times where the inputs change form */

enum drive_shape {
	DRIVE_STEP,	/* delta_f = df from t = 0 on */
	DRIVE_SINE,	/* df sin(2 pi f t) for n periods, then 0 */
	DRIVE_LANE,	/* one sine period of length T, then 0: a lane change */
	DRIVE_RAMP	/* from 0 at rate up to df, then held */
};

/* A manoeuvre: the shape of the front steer; its amplitude is df. */
struct drive_man {
	enum drive_shape shape;
	double f;	/* DRIVE_SINE: frequency [Hz] */
	int n;		/* DRIVE_SINE: number of full periods */
	double T;	/* DRIVE_LANE: length of the lane change [s] */
	double rate;	/* DRIVE_RAMP: steer rate, > 0 [rad/s] */
};

/*
 * What a drive leaves behind, sample by sample: caller-owned arrays of
 * cap entries each, at least drive_samples().  Any pointer may be NULL.  Angles
 * are in rad, x and y the path of the cg on the road [m] from the origin,
 * heading along x at t = 0; psi is the heading of the body, beta the
 * sideslip, so the cg moves along psi + beta.  dr is the whole rear
 * angle, feedback included.  At a time where an input jumps the values
 * are those just after.
 */
struct drive_out {
	size_t cap;	/* room in each array */
	double *t, *df, *dr, *beta, *r, *Ay, *psi, *x, *y;
};

struct drive_metrics {
	double x_end, y_end;	/* where the cg is at the end [m] */
	double psi_end;		/* heading at the end [rad] */
	double beta_peak;	/* largest |beta| over the span [rad] */
	double r_peak;		/* largest |r| [rad/s] */
	double Ay_peak;		/* largest |Ay| [m/s^2] */
};

/* Check a manoeuvre's settings. */
int drive_validate(const struct drive_man *, const char **why);
/* How long the manoeuvre itself lasts for amplitude df [s]; 0 for a step. */
double drive_length(const struct drive_man *, double df);
/* The front steer of the manoeuvre at time t (0 before t = 0) [rad]. */
double drive_df_at(const struct drive_man *, double df, double t);
/*
 * The number of samples drive_run() writes over [0, span] with steps of
 * at most dt: the span is cut at every time where the front or the
 * delayed rear input changes form, and each piece into equal steps, so
 * that no step straddles a change.  0 if the arguments are out of range.
 */
size_t drive_samples(const struct drive_man *, const struct law *, double df,
	    double span, double dt);
/*
 * Drive the manoeuvre with amplitude df at speed u from straight running
 * at rest: (7) with the law's rear path (delta_r = k lag(delta_f(t -
 * delay)) + kr r), the heading psi' = r and the path x' = u cos(psi +
 * beta), y' = u sin(psi + beta), over [0, span] in steps of at most dt.
 *
 * Where the law's k does not depend on the steer angle (or for a step)
 * every input is a constant, a line or a sine on each piece, and the
 * state (beta, r, psi and the lag) is stepped exactly with the matrix
 * exponential of (7) augmented by the generator of those inputs.  For a
 * steer-angle law (Honda, steer table) the rear input g(delta_f(t -
 * delay)) is not: its part of the variation-of-constants integral is
 * taken by 3-point Gauss-Legendre quadrature on each step, the rest
 * still exact.  The path is Simpson's rule on u e^{i(psi + beta)}, the
 * angle at mid-step from its cubic Hermite interpolant (its rate is
 * Ay / u), with no trigonometric call while the angle turns slowly.
 *
 * The peaks are those of the exact solution, whatever dt: the largest
 * magnitude at the ends of each step (the samples, with the one-sided
 * limits at each corner of the input, where Ay jumps) and at every root
 * of the output's rate inside a step, found on the closed form.  For a
 * steer-angle law, whose rear input is not of closed form, the two steps
 * about each piece's largest sample are driven again in sixteenths with
 * the same quadrature, and the largest of those is refined by a parabola
 * through the three about it (within about 1e-8 of the peak).  Fails if
 * the response overflows (far above u_crit).
 * *n is set to the number of samples written, which is drive_samples().
 */
int drive_run(const struct veh_params *, const struct law *, double u,
	    double df, const struct drive_man *, double span, double dt,
	    const struct drive_out *, size_t *n, struct drive_metrics *,
	    const char **why);

/* The tyres at one instant: what the car view draws. */
struct veh_tyres {
	double vf, vr;		/* directions of the axles' velocities to the body axis [rad] */
	double wf, wr;		/* wheel angles to the body axis, compliance steer included [rad] */
	double af, ar;		/* tyre slip angles w - v [rad] */
	double Fyf, Fyr;	/* axle side forces [N] */
};

/*
 * The slip angles and side forces of (2)-(6) for sideslip beta, yaw
 * rate r and steer angles df, dr at speed u: vf = beta + a r / u,
 * vr = beta - b r / u, Fyf = C'af (df - vf), Fyr = C'ar (dr - vr); the
 * compliance turns the wheels back, wf = df - C_f Fyf, so that the tyre
 * slip angle af = wf - vf = Fyf / Caf (and the same at the rear).
 */
int veh_tyres(const struct veh_params *, double u, double beta, double r,
	    double df, double dr, struct veh_tyres *, const char **why);

/* ---------------------------------------------------------- the root locus */

#define LOCUS_MAX	1000	/* most speeds of a locus */

/* The poles of the car and law at one speed. */
struct mdl_poles {
	double u;			/* speed [m/s] */
	int n;				/* 2, or 3 where the rear path has a lag */
	double re[3], im[3];		/* poles [1/s]: (7)'s pair, larger real part (or +imaginary) first, then the lag's */
	struct mdl_opt wn, zeta;	/* of the pair, as in the readouts (zeta < 0: unstable) */
	int stable;			/* the pair in the open left half plane */
};

/*
 * The poles at speed u: the eigenvalues of the state matrix of (7) with
 * the yaw-rate feedback kr folded in (sys_build), and -1 / lag where the
 * law's rear path has a lag (a pole of its own, fixed, always stable).
 * The feed-forward ratio k and the delay move no pole: a delay e^{-s T}
 * has none.
 */
int mdl_poles(const struct veh_params *, const struct law *, double u,
	    struct mdl_poles *, const char **why);
/* mdl_poles() at n (2 .. LOCUS_MAX) evenly spaced speeds from u0 to u1 > u0. */
int mdl_locus(const struct veh_params *, const struct law *, double u0,
	    double u1, int n, struct mdl_poles *, const char **why);

/* ------------------------------------------------------------- readouts */

/* Every readout the simulator shows, for one vehicle, law, u and df. */
struct mdl_readouts {
	const char *k_none;		/* NULL, or why the law has no k here */
	double k, kL;			/* ratio and local ratio (24) [-], NAN without k */
	double Caf_eff, Car_eff;	/* (6a), (6b) [N/rad] */
	double L, Wf, Wr;		/* [m], [N], [N] */
	double K;			/* (11) [rad per g] */
	double Q;			/* (42) [-] */
	double SM;			/* static margin, veh_SM() [-] */
	struct mdl_opt tstar;		/* (36)-(41) [s] */
	struct mdl_opt uchar;		/* (29), (33) or numeric [m/s] */
	struct mdl_opt ucrit;		/* (35), or closed loop with feedback [m/s] */
	struct mdl_opt r_ss;		/* (8) [rad/s] */
	struct mdl_opt Ay_ss;		/* (9) [m/s^2] */
	struct mdl_opt beta_ss;		/* [rad] */
	struct mdl_opt R;		/* (28) [m] */
	struct mdl_opt t90_r, t90_Ay;	/* 90% response times [s] */
	struct mdl_opt wn, zeta;	/* of A: natural frequency [rad/s], damping [-], zeta < 0 unstable */
	double eig_re[2], eig_im[2];	/* eigenvalues of (7) [1/s] */
	int stable;
	double f_lag;		/* frequency of the phase readouts [Hz] */
	struct freq_point fr;	/* frequency response at f_lag, NAN without k */
	double lag_r, lag_Ay;	/* phase lags of r and Ay at f_lag [rad], > 0: lags */
	struct mdl_opt K_local;	/* slope of the handling diagram at the steady state [rad per g] */
	struct mdl_opt Ay_max;	/* largest steady Ay at u [m/s^2] */
};

/*
 * Compute every readout: one call per change of state.  The phase
 * readouts (fr, lag_r, lag_Ay) are taken at f_lag [Hz], which must be
 * finite, > 0 and at most 1000 Hz; it is independent of the law (the
 * phase law's f_eq is where it equalises the lags, not where they are
 * read).  Where the law has no k at u (the phase law where no k in
 * [-1, 1] equalises the lags) the call succeeds: k_none says why, and
 * every readout that needs k (k, k_L, fr, the lags, the steady state,
 * R, t*, t90) is none or NAN, while those of the vehicle and of A
 * (K, Q, L, loads, eigenvalues, stability, wn, zeta, u_char, u_crit)
 * are given.
 */
int mdl_update_at(const struct veh_params *, const struct law *, double u,
	    double df, double f_lag, struct mdl_readouts *, const char **why);
/* mdl_update_at() with the phase readouts at MDL_F_EQ. */
int mdl_update(const struct veh_params *, const struct law *, double u,
	    double df, struct mdl_readouts *, const char **why);

/*
 * Characteristic speed: (29) for a law whose k does not depend on speed,
 * (33) for zero sideslip (none when it lies above u_crit, where there is
 * no steady turn), else (speed tables, the phase law, feedback) from its
 * definition: the first speed up to MDL_U_SEARCH at which, for fixed df,
 * the radius is twice its very-low-speed value L / (df (1 - k(0))).  The
 * search samples every 0.5 m/s and at every knot of a speed table and
 * between knots, skips speeds where the law has no k or the car is
 * unstable, and follows the curvature R0 / R - 1/2, so that a radius
 * jumping through infinity is not taken for a doubling.  A law whose k
 * has no limit at standstill (law_table's u_min > 0: the phase law) has
 * no low-speed radius, so no u_char, whatever its delay, lag or
 * feedback.
 */
int mdl_uchar(const struct veh_params *, const struct law *, double df,
	    struct mdl_opt *, const char **why);
/*
 * Critical speed: (35) u_crit = sqrt(-g L / K), none for K >= 0; with
 * yaw-rate feedback the lowest speed up to MDL_U_SEARCH where the closed
 * loop loses stability, found by search.
 */
int mdl_ucrit(const struct veh_params *, const struct law *, double df,
	    struct mdl_opt *, const char **why);

/* ------------------------------------------------- the ISO 3888 courses */

#define COURSE_LANES	3
#define COURSE_SIDES	(2 * COURSE_LANES)	/* each lane's left and right line */
#define COURSE_W_DEF	1.7	/* default vehicle width [m] */
#define COURSE_W_MIN	1.0
#define COURSE_W_MAX	3.0
#define COURSE_OVERHANG	0.8	/* body ahead of the front axle, behind the rear [m] */
#define COURSE_RUN	20.0	/* run-in before the course and run-out after it [m] */

enum course_kind {
	COURSE_3888_1,		/* ISO 3888-1, the double lane change, 110 m */
	COURSE_3888_2,		/* ISO 3888-2, the obstacle avoidance, 61 m */
	COURSE_NKINDS
};

/*
 * The line the driver follows.  COURSE_CENTRE is the lanes' centre
 * lines.  COURSE_MARGIN, beyond the standard, moves the cg only as far
 * as the lanes' edges require: in lane A it keeps the centre (where
 * the car starts), in lanes B and C the cg keeps a quarter of the
 * lane's spare width (w - W) / 4 from the line nearer the lane before,
 * half way between the centre and the place where the straight body
 * would touch that line.  Both blend across the gaps in the same way.
 */
enum course_line {
	COURSE_CENTRE,
	COURSE_MARGIN,
	COURSE_NLINES
};

struct course_lane {
	double x0, x1;	/* span along the road [m] */
	double w;	/* width [m] */
	double yc;	/* centre line, y to the left [m] */
	double yref;	/* the reference line's level in the lane [m] */
};

/*
 * A course for a car of width W: x along the road from the course's
 * start, y to the left.  The lanes (ISO 3888-1; ISO 3888-2):
 *	A: 0-15 m, wA = 1.1 W + 0.25, centre 0;
 *	   0-12 m, wA = 1.1 W + 0.25, centre 0;
 *	B: 45-70 m, wB = 1.2 W + 0.25, centre wB / 2 + 3.5;
 *	   25.5-36.5 m, wB = W + 1, centre wA / 2 + 1 + wB / 2;
 *	C: 95-110 m, wC = 1.3 W + 0.25, centre (wC - wA) / 2;
 *	   49-61 m, wC = 3, centre (3 - wA) / 2.
 * The body is the rectangle from a + COURSE_OVERHANG ahead of the cg to
 * b + COURSE_OVERHANG behind it, W wide, turned by the heading psi.
 */
struct course {
	enum course_kind kind;
	enum course_line line;
	double W;		/* vehicle width [m] */
	double front, rear;	/* body ahead of and behind the cg [m] */
	double length;		/* of the course [m] */
	double E;		/* the blends start and end E inside the lanes [m] */
	struct course_lane lane[COURSE_LANES];
};

/* "iso3888-1", "iso3888-2"; NULL past the end. */
const char *course_name(enum course_kind);
/* "centre", "margin"; NULL past the end. */
const char *course_line_name(enum course_line);
/* Lay out a course for the vehicle v of width W [m]. */
int course_init(struct course *, enum course_kind, enum course_line,
	    const struct veh_params *v, double W, const char **why);
/*
 * The reference line y_ref(x): the lane's level inside each lane (that
 * of A before the course, of C after it) and across each gap the blend
 * y0 + (y1 - y0) (1 - cos(pi s)) / 2, s = (x - x0) / (x1 - x0), from E
 * before the gap to E after it (E = 3 m on 3888-1, 0 on 3888-2).
 */
double course_yref(const struct course *, double x);
/* The name of side s: "A left", "A right", "B left", ... */
const char *course_side_name(int s);
/* The lines' y of side s (2 i: lane i's left, 2 i + 1: its right) [m]. */
double course_side_y(const struct course *, int s);

/* A pose of the car on the road, and what else a scan follows. */
#define COURSE_EXTRA	5	/* most other outputs whose peaks are kept */
struct course_pose {
	double x, y, psi;		/* cg [m], heading [rad] */
	double extra[COURSE_EXTRA];	/* outputs whose largest |value| is kept */
};
typedef void	(*course_pose_fn)(const void *arg, double t,
		    struct course_pose *);

/*
 * What a scan found: for each side the deepest a corner of the body went
 * beyond its line while the corner's x lay within the lane (> 0: the
 * side is touched; -HUGE_VAL: no corner was ever within the lane) [m],
 * the largest |y - y_ref(x)| of the cg with x over the course [m], and
 * the largest |extra[i]|.
 */
struct course_peaks {
	double pen[COURSE_SIDES];
	double dev;
	double extra[COURSE_EXTRA];
};

/*
 * A scan of a path, sample by sample.  The path is sampled every
 * COURSE_DS of travel or finer; each local maximum of a figure near
 * the largest so far is refined by golden section between its two
 * neighbouring samples, and each instant where a corner (or the cg)
 * enters or leaves a lane is found by bisection, so that every figure
 * is the path's own to far better than 1 mm.  The library's fields
 * hold the last two samples of each figure.
 */
#define COURSE_DS	0.25	/* longest travel between samples [m] */
#define COURSE_NF	(4 * COURSE_SIDES + 1 + COURSE_EXTRA)

struct course_scan {
	const struct course *c;
	course_pose_fn pose;
	const void *arg;
	int nf;				/* figures followed: corners, dev, extras */
	struct course_peaks pk;		/* the result so far */
	/* the library's: */
	int ns;				/* samples taken */
	double t[2];			/* times of the last two */
	double v[2][COURSE_NF];		/* figures there */
	double w[2][COURSE_NF];		/* where each stands against its window */
	double best[COURSE_NF];
};

/*
 * Start a scan at t0 with nextra (0 .. COURSE_EXTRA) extra outputs
 * followed.  pose() must be valid from t0 on, as far back as the
 * sample before the last one the scan was given.
 */
void course_scan_start(struct course_scan *, const struct course *,
	    course_pose_fn, const void *arg, int nextra, double t0);
/*
 * Sample on from the last sample to t1 (the path smooth there, at
 * least two samples a call) and update sc->pk.
 */
void course_scan_to(struct course_scan *, double t1);
/* The sides touched, as a bit mask (bit s: side s); returns how many. */
int course_hits(const struct course_peaks *, int *mask);

/* ------------------------------------------------------ saturating tyre */

#define TYRE_MU_MIN	0.1	/* lowest peak friction coefficient [-] */
#define TYRE_MU_MAX	2.0	/* highest [-] */

enum tyre_kind {
	TYRE_LINEAR,	/* the paper's (2): Fy = -C alpha without end */
	TYRE_FIALA	/* Fiala's brush tyre: saturates at mu W */
};

/*
 * The tyre model of both axles, beyond the paper.  The linear tyre is
 * (2) and ignores mu.  The Fiala tyre (a brush with a parabolic
 * pressure, in the slip angle itself so that its slope at zero is -C
 * exactly), with the axle's own stiffness C = Caf or Car, its static
 * load W = Wf or Wr and mu = mu_f or mu_r:
 *	alpha_sl = 3 mu W / C
 *	|alpha| < alpha_sl:  Fy = -C alpha + C^2 alpha |alpha| / (3 mu W)
 *	                         - C^3 alpha^3 / (27 mu^2 W^2)
 *	otherwise:           Fy = -mu W sgn(alpha)
 * equivalently |Fy| = mu W (1 - (1 - |alpha| / alpha_sl)^3).
 */
struct tyre {
	enum tyre_kind kind;
	double mu_f;	/* peak friction coefficient, front axle [-] */
	double mu_r;	/* rear axle [-] */
};

/* The paper's tyre: linear, mu_f = mu_r = 1. */
void tyre_init(struct tyre *);
/* Check the kind and that mu_f, mu_r are in [TYRE_MU_MIN, TYRE_MU_MAX]. */
int tyre_validate(const struct tyre *, const char **why);
/* Fiala's force [N] at slip alpha [rad] for stiffness C, load W, friction mu. */
double tyre_fiala(double C, double W, double mu, double alpha);
/* Its slope dFy / dalpha [N/rad]: -C at 0, 0 from alpha_sl on. */
double tyre_fiala_slope(double C, double W, double mu, double alpha);

/*
 * One axle's slip angle and force with compliance, (3)-(4): x is the
 * direction of the axle's velocity less the steer without compliance
 * (beta + a r/u - df at the front, beta - b r/u - dr at the rear), and
 * alpha solves alpha = x + C_f Fy(alpha) (C_r at the rear).  For the
 * Fiala tyre this is implicit; its root is unique (the right side falls
 * as alpha grows) and is found by Newton's method in a bracket to
 * 1e-12 rad.  rear: 0 for the front axle, 1 for the rear.  sat, if not
 * NULL, is set when the axle slides (|alpha| >= alpha_sl).
 */
void tyre_axle(const struct veh_params *, const struct tyre *, int rear,
	    double x, double *alpha, double *Fy, int *sat);

/*
 * The slip angles and side forces of veh_tyres() on a tyre model:
 * veh_tyres() itself on the linear tyre; on the Fiala tyre the axles'
 * velocity directions vf, vr as there, each force and slip angle
 * from tyre_axle() (af = -alpha, so that Fy = Caf af for small angles,
 * as veh_tyres() gives them for the linear tyre), each wheel turned back
 * by its compliance.  sat_f, sat_r (either may be NULL) are set where
 * that axle slides: |alpha| >= alpha_sl on the Fiala tyre, never on the
 * linear one.
 */
int tyre_tyres(const struct veh_params *, const struct tyre *, double u,
	    double beta, double r, double df, double dr, struct veh_tyres *,
	    int *sat_f, int *sat_r, const char **why);

/* A point of the handling diagram: the steady state at one Ay. */
struct tyre_point {
	double ay_g;		/* Ay/g [-] */
	double H;		/* (df - dr) - L/R = alpha_r - alpha_f + C_f Fyf - C_r Fyr [rad] */
	double K_local;		/* dH / d(Ay/g), the local understeer gradient [rad per g] */
	double af, ar;		/* slip angles [rad] */
	double Fyf, Fyr;	/* axle forces Wf Ay/g, Wr Ay/g [N] */
};

/*
 * The handling diagram at Ay/g = ay_g: with beta' = r' = 0 each axle
 * carries its share of the lateral force, Fyf = Wf Ay/g and Fyr = Wr
 * Ay/g, which the Fiala tyre gives at |alpha| = alpha_sl (1 - (1 -
 * |Fy| / (mu W))^(1/3)).  A property of the car and its tyres alone,
 * not of speed or law.  Fails where |ay_g| >= mu_f or mu_r (no steady
 * state: that axle would slide).  For the linear tyre H = K Ay/g.
 */
int tyre_handling(const struct veh_params *, const struct tyre *,
	    double ay_g, struct tyre_point *, const char **why);

/*
 * Which axle saturates first as Ay grows: 1 the front (limit
 * understeer: the car ploughs), -1 the rear (limit oversteer: it
 * spins), 0 both at once with a neutral limit or the linear tyre.
 */
int tyre_limit(const struct veh_params *, const struct tyre *);

/*
 * The largest Ay/g up to which the linear K is within 10% of K_local,
 * searched in [0, min(mu_f, mu_r)); none for the linear tyre (always)
 * and for K = 0 (no relative measure).
 */
int tyre_linear_range(const struct veh_params *, const struct tyre *,
	    struct mdl_opt *, const char **why);

/*
 * The largest steady lateral acceleration at speed u, Ay_max [g]: the
 * top of the stable branch of steady turns from Ay = 0.  With the speed
 * term F(Ay) = H(Ay) + (L/u^2 + kr/u) Ay (the front steer less the
 * rear's feed-forward part, df (1 - k), that holds a steady Ay), it is
 * min(mu_f, mu_r) where F rises all the way (a supremum: the axle is
 * then at its limit), else where F first stops rising (beyond it no
 * steady turn: the car spins).  None for the linear tyre.
 */
int tyre_Ay_max(const struct veh_params *, const struct tyre *,
	    const struct law *, double u, struct mdl_opt *, const char **why);

/*
 * The steady turn for steer df at speed u, as veh_steady() and equal to
 * it for the linear tyre.  For the Fiala tyre beta' = r' = 0 gives
 * Fyf = Wf Ay/g, Fyr = Wr Ay/g, and Ay is the root of F(Ay) = df (1 - k)
 * (see tyre_Ay_max) on the stable branch from Ay = 0; beta follows from
 * the rear slip angle.  Fails where there is none: beyond the front or
 * the rear axle's limit, straight ahead, k = 1, or unstable.  K_local,
 * if not NULL, is set to the handling diagram's slope there.
 */
int tyre_steady(const struct veh_params *, const struct tyre *,
	    const struct law *, double u, double df, struct veh_steady *,
	    double *K_local, const char **why);

/*
 * The front steer df of the steady turn at Ay/g = ay_g under the law at
 * speed u: the root of df (1 - k(df)) = H + (L/u^2 + kr/u) Ay nearest 0
 * (for a law whose k depends on the steer, the first along df).  What
 * handling --front plots, df - L/R, against Ay/g.  Fails beyond an
 * axle's limit (see tyre_handling()) or where no df within 45 deg does.
 */
int tyre_front_steer(const struct veh_params *, const struct tyre *,
	    const struct law *, double u, double ay_g, double *df,
	    const char **why);

/*
 * The readouts that depend on the tyre, over those mdl_update_at() gave
 * for the same vehicle, law, u and df: for the Fiala tyre the steady
 * state (r_ss, Ay_ss, beta_ss, R) from tyre_steady(), none with its
 * reason where there is none; for both K_local and Ay_max (K and none
 * for the linear tyre).  The rest (K, u_char, u_crit, Q, t*, the
 * eigenvalues and phase lags) stay the paper's: linearised at Ay = 0.
 */
int tyre_readouts(const struct veh_params *, const struct tyre *,
	    const struct law *, double u, double df, struct mdl_readouts *,
	    const char **why);

/* ------------------------------------------- the nonlinear vehicle in time */

/* The state of the nonlinear car: nl_deriv() and nl_run(). */
enum {
	NL_BETA,	/* sideslip [rad] */
	NL_R,		/* yaw rate [rad/s] */
	NL_PSI,		/* heading [rad] */
	NL_X,		/* cg along the road [m] */
	NL_Y,		/* cg across the road [m] */
	NL_Q,		/* the lag's output, the rear feed-forward [rad] */
	NL_NX
};

/* One car, tyre, law and speed, prepared by nl_init(). */
struct nl_car {
	const struct veh_params *v;
	const struct tyre *ty;
	const struct law *l;
	double u;	/* [m/s] */
	double k;	/* feed-forward ratio of a law whose k does not depend on the steer */
	int amp;	/* the law's k depends on the steer angle */
};

/* What the car does at one instant, besides its derivative. */
struct nl_out {
	double df;		/* front steer [rad] */
	double dr;		/* rear steer, feedback included [rad] */
	double af, ar;		/* slip angles [rad] */
	double Fyf, Fyr;	/* axle forces [N] */
	double Ay;		/* lateral acceleration (Fyf + Fyr) / M [m/s^2] */
	int sat_f, sat_r;	/* the axle slides */
};

/*
 * Prepare the car at speed u; df is the steer amplitude at which k is
 * taken for a law whose k depends on it only through the amplitude
 * (not the Honda or steer-table law, whose rear angle follows the
 * front angle instant by instant).
 */
int nl_init(struct nl_car *, const struct veh_params *, const struct tyre *,
	    const struct law *, double u, double df, const char **why);
/*
 * The derivative of the state x for front steer df now and dfd = the
 * front steer a delay ago (df itself without delay):
 *	M u (beta' + r) = Fyf + Fyr,  I r' = a Fyf - b Fyr,
 *	psi' = r,  X' = u cos(psi + beta),  Y' = u sin(psi + beta),
 *	q' = (g(dfd) - q) / lag  (0 without lag; then q is unused),
 * where the rear steer is dr = g + kr r (q for g with a lag) and g is the
 * law's rear angle k dfd.  The axle forces are tyre_axle()'s.  For the
 * linear tyre this is (7) exactly.  out may be NULL.
 */
void nl_deriv(const struct nl_car *, const double x[NL_NX], double df,
	    double dfd, double dx[NL_NX], struct nl_out *out);

/*
 * A front steer signal for nl_run(): its value at time t [rad] for
 * state x.  An open-loop signal ignores x; a driver may steer on it.
 * For the law's delay the signal is also asked for past times t - delay
 * with x = NULL: a closed-loop driver must then answer from its own
 * record of what it steered.  Before t = 0 the car runs straight.
 */
typedef double	(*nl_steer)(const void *arg, double t, const double *x);

#define NL_RTOL		1e-10	/* relative tolerance of nl_run() */

/*
 * Integrate the car from straight running at rest over [0, span] with
 * the Dormand-Prince 5(4) pair, its step controlled to a relative error
 * of NL_RTOL a step, and restarted at each of the nk times kt[] where the
 * signal (or its delayed copy) changes form (sorted, 0 first, span last:
 * drive_samples() gives those of a manoeuvre).  Samples are written as
 * drive_run() writes them (each piece cut in equal steps of at most dt,
 * the sample at a knot the value just after) from the integrator's dense
 * output; the peaks are the largest magnitudes of beta, r and Ay
 * over the whole span, each step searched on its dense output.  Fails if
 * a step falls below 1e-12 s or the state stops being finite.
 */
int nl_run(const struct nl_car *, nl_steer, const void *arg,
	    const double *kt, int nk, double dt, const struct drive_out *,
	    size_t *n, struct drive_metrics *, const char **why);

/*
 * drive_run() with a tyre: drive_run() itself for the linear tyre (the
 * exact solution), nl_run() on the manoeuvre's shape for the Fiala tyre.
 */
int drive_run_tyre(const struct veh_params *, const struct tyre *,
	    const struct law *, double u, double df, const struct drive_man *,
	    double span, double dt, const struct drive_out *, size_t *n,
	    struct drive_metrics *, const char **why);
/* The knots of a manoeuvre over [0, span] for nl_run(); returns how many. */
int drive_knots(const struct drive_man *, const struct law *, double df,
	    double span, double kt[DRIVE_KNOTS]);

/* ------------------------------------------------ a driver in the loop */

#define DRIVER_TP	0.4	/* default preview time [s] */
#define DRIVER_TD	0.1	/* default lag of the driver's steer [s] */
#define DRIVER_TP_MIN	0.05
#define DRIVER_TP_MAX	3.0
#define DRIVER_TD_MIN	0.01
#define DRIVER_TD_MAX	2.0
#define DRIVER_G_MAX	100.0	/* largest gain given [rad/m] */
#define DRIVER_U_MAX	100.0	/* top of the fastest-speed search [m/s] */

/*
 * A single-point preview driver.  It looks T_p ahead along the car's
 * heading from the cg, x_p = x + u T_p cos psi, y_p = y + u T_p sin psi,
 * takes the error e_p = y_ref(x_p) - y_p and moves the front steer
 * through a first-order lag, T_d df' = G e_p - df, the demand G e_p held
 * within +-MDL_DF_MAX (so |df| <= 45 deg).  Unless G is given (G NAN) it
 * is the steer of the circle through the preview point for this car's
 * understeer, G = 2 (L + K u^2 / g) / (u T_p)^2 [rad/m], whatever the
 * rear-steer law: a driver used to the car.
 */
struct driver {
	double Tp;	/* preview time [s] */
	double Td;	/* lag [s] */
	double G;	/* gain [rad/m]; NAN: the car's own */
};

void driver_init(struct driver *);
int driver_validate(const struct driver *, const char **why);

/* What a run leaves sample by sample: drive_out's arrays and two more. */
struct driver_out {
	struct drive_out d;	/* t, df, dr, beta, r, Ay, psi, x, y */
	double *yref;		/* y_ref(x) of the cg [m], or NULL */
	double *ep;		/* the preview error e_p [m], or NULL */
};

struct driver_metrics {
	struct course_peaks pk;	/* each side's depth, dev, the peaks */
	int hits;		/* sides touched, 0 to 6 */
	int mask;		/* which: bit s for side s (course_side_name) */
	int reached;		/* the cg reached 20 m past the course */
	int passed;		/* no side touched, and reached */
	double dev_max;		/* largest |y - y_ref(x)| of the cg on the course [m] */
	double df_peak, dr_peak;	/* largest |df|, |dr| [rad] */
	double beta_peak;	/* [rad] */
	double r_peak;		/* [rad/s] */
	double Ay_peak;		/* [m/s^2] */
	double G;		/* the gain used [rad/m] */
	double t_end;		/* when the run ended [s] */
	long nsteps;		/* integrator steps */
};

/* The most samples driver_run() writes at speed u and step dt. */
size_t driver_samples(const struct course *, double u, double dt);
/*
 * Drive the course at constant speed u from x = -COURSE_RUN, y = psi =
 * beta = r = df = 0 until the cg is COURSE_RUN past the course's end
 * (or three times the time that takes, if the car never gets there):
 * the car's equations nl_deriv() with the tyre and the law (delay, lag
 * and feedback on the driver's df), the driver's df' above, integrated
 * together by the Dormand-Prince pair of ode.c at NL_RTOL, each step no
 * longer than the law's delay so that df a delay ago is the dense output
 * of a step already taken.  Samples at t = i dt and at the end, if o is
 * not NULL (driver_samples() entries each).  The cone test and every
 * peak are the course_scan of the dense output.
 */
int driver_run(const struct course *, const struct driver *,
	    const struct veh_params *, const struct tyre *, const struct law *,
	    double u, double dt, const struct driver_out *o, size_t *n,
	    struct driver_metrics *, const char **why);

/* Called before each run of a search: speed, its index, how many at most. */
typedef void	(*driver_progress_fn)(void *arg, double u, int i, int n);

struct driver_fastest {
	double u;		/* the fastest clean speed [m/s]; NAN: none */
	double u_fail;		/* the first speed that failed, NAN: none */
	const char *why_fail;	/* NULL, or why that run did not finish */
	struct driver_metrics fail;	/* that run's, when it finished */
	int runs;		/* runs made */
};

/*
 * The highest speed on the grid u0, u0 + 0.25, ... <= u1 [m/s] such
 * that every grid speed up to it passes; the search stops at the first
 * that does not.
 */
int driver_fastest(const struct course *, const struct driver *,
	    const struct veh_params *, const struct tyre *, const struct law *,
	    double u0, double u1, driver_progress_fn, void *arg,
	    struct driver_fastest *, const char **why);

/* ------------------------------------------ the step response on a tyre */

/* What a step response on a tyre gives besides its samples. */
struct nl_step {
	int bounded;	/* it stays near its levels (no clipping needed) */
	struct resp_metrics m[3];	/* of beta, r, Ay, by enum resp_var */
};

/*
 * The response to a front steer step of df from straight running at
 * speed u, sampled at t = i dt for i = 0 .. n-1 (n >= 2; any array may
 * be NULL), with the metrics of each output.  For the linear tyre this
 * is resp_init(), resp_grid() and resp_metrics(): the exact response of
 * (7), bounded while stable.  For the Fiala tyre it is the nonlinear
 * car of nl_deriv(), integrated as nl_run() integrates it (restarted at
 * the law's delay, where the rear steer jumps: the sample there is the
 * value just after), each sample from the dense output.  Its steady
 * state is tyre_steady()'s (none with its reason where there is none);
 * the 90% time and the first peak above the steady state are searched
 * on the dense output over [0, (n - 1) dt], so none says "within the
 * time span".  It is always bounded: the axle forces are, so nothing
 * grows faster than in proportion to time.
 */
int nl_step_run(const struct veh_params *, const struct tyre *,
	    const struct law *, double u, double df, double dt, size_t n,
	    double *beta, double *r, double *Ay, struct nl_step *,
	    const char **why);

#endif /* STEERLAB_MODEL_H */
