/*
 * lesson-func.c -- what the names of the expression language stand for:
 * the built-in names (constants, the vehicle's weight, the metrics of
 * the last drive, other spellings of readouts) beside the parameters and
 * readouts, and the function table: mathematics, and the functions that
 * run the model (a response at a time, a virtual test's fitted slope,
 * eigenvalues, a frequency response).  Everything they give comes from
 * the model; nothing is computed twice here.
 */

#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"

#include "lesson-int.h"
#include "tui/course.h"
#include "tui/manoeuvre.h"
#include "tui/units.h"
#include "tui/util.h"

#define VTEST_LEVELS	11	/* Ay/g levels of a virtual test */
#define VTEST_AYMAX	0.5	/* highest Ay/g of a virtual test, as in the paper */

/*
 * The names an expression may use besides its own: every parameter of
 * param_table[] and every readout of readout_table[], both in SI, and the
 * built-ins below: constants, the vehicle's weight, and spellings of
 * readouts whose table name is not a name here (t*) or that lessons
 * have long used (kL), and the metrics of the last drive.
 */
static int b_g(struct evalctx *c, double *v) { (void)c; *v = MDL_G; return (0); }
static int b_pi(struct evalctx *c, double *v) { (void)c; *v = MDL_PI; return (0); }
static int b_deg(struct evalctx *c, double *v) { (void)c; *v = MDL_PI / 180; return (0); }

/*
 * The figures of the last drive of a course, the session's law (SI;
 * passed 1 or 0), the driver's preview time and lag it was run with, and
 * the last --fastest speed.
 */
static int
b_course(struct evalctx *c, const char *name, double *v)
{
	const struct driver_metrics *m;

	if (strcmp(name, "u_fastest") == 0) {
		if (isnan(c->s->u_fastest)) {
			xasprintf(&c->cause, "u_fastest: no clean speed yet: "
			    "run drive iso3888-1 --fastest first");
			return (-1);
		}
		*v = c->s->u_fastest;
		return (0);
	}
	if (c->s->course == NULL) {
		xasprintf(&c->cause, "%s: no course driven yet: run drive "
		    "iso3888-1 first", name);
		return (-1);
	}
	m = &c->s->course->run[0].met;
	if (strcmp(name, "gates_hit") == 0)
		*v = m->hits;
	else if (strcmp(name, "passed") == 0)
		*v = m->passed;
	else if (strcmp(name, "dev_max") == 0)
		*v = m->dev_max;
	else if (strcmp(name, "df_peak") == 0)
		*v = m->df_peak;
	else if (strcmp(name, "dr_peak") == 0)
		*v = m->dr_peak;
	else if (strcmp(name, "beta_peak") == 0)
		*v = m->beta_peak;
	else if (strcmp(name, "r_peak") == 0)
		*v = m->r_peak;
	else if (strcmp(name, "Ay_peak") == 0)
		*v = m->Ay_peak;
	else if (strcmp(name, "T_p") == 0)
		*v = c->s->course->spec.drv.Tp;
	else if (strcmp(name, "T_d") == 0)
		*v = c->s->course->spec.drv.Td;
	else
		return (-1);
	return (0);
}
static int b_gates_hit(struct evalctx *c, double *v) { return (b_course(c, "gates_hit", v)); }
static int b_passed(struct evalctx *c, double *v) { return (b_course(c, "passed", v)); }
static int b_dev_max(struct evalctx *c, double *v) { return (b_course(c, "dev_max", v)); }
static int b_df_peak(struct evalctx *c, double *v) { return (b_course(c, "df_peak", v)); }
static int b_dr_peak(struct evalctx *c, double *v) { return (b_course(c, "dr_peak", v)); }
static int b_u_fastest(struct evalctx *c, double *v) { return (b_course(c, "u_fastest", v)); }
static int b_T_p(struct evalctx *c, double *v) { return (b_course(c, "T_p", v)); }
static int b_T_d(struct evalctx *c, double *v) { return (b_course(c, "T_d", v)); }

/* The metrics of the last drive, the session's law (SI). */
static int
b_drive(struct evalctx *c, const char *name, double *v)
{
	const struct drive_metrics *m;

	if (c->s->course_last && c->s->course != NULL &&
	    b_course(c, name, v) == 0)
		return (0);
	if (c->s->drive == NULL) {
		xasprintf(&c->cause, "%s: no drive yet: run drive first", name);
		return (-1);
	}
	m = &c->s->drive->run[0].met;
	if (strcmp(name, "x_end") == 0)
		*v = m->x_end;
	else if (strcmp(name, "y_end") == 0)
		*v = m->y_end;
	else if (strcmp(name, "psi_end") == 0)
		*v = m->psi_end;
	else if (strcmp(name, "beta_peak") == 0)
		*v = m->beta_peak;
	else if (strcmp(name, "r_peak") == 0)
		*v = m->r_peak;
	else
		*v = m->Ay_peak;
	return (0);
}
static int b_x_end(struct evalctx *c, double *v) { return (b_drive(c, "x_end", v)); }
static int b_y_end(struct evalctx *c, double *v) { return (b_drive(c, "y_end", v)); }
static int b_psi_end(struct evalctx *c, double *v) { return (b_drive(c, "psi_end", v)); }
static int b_beta_peak(struct evalctx *c, double *v) { return (b_drive(c, "beta_peak", v)); }
static int b_r_peak(struct evalctx *c, double *v) { return (b_drive(c, "r_peak", v)); }
static int b_Ay_peak(struct evalctx *c, double *v) { return (b_drive(c, "Ay_peak", v)); }

/*
 * dr: the rear steer angle delta_r = k delta_f, (20), at the state now.
 * The model keeps k, not the product, so the lessons name it here: a
 * goal on it reads "dr = 0.55 deg; wanted -1 deg", not a bare number.
 */

static int
b_dr(struct evalctx *c, double *v)
{
	session_update(c->s);
	if (!c->s->ro_ok || c->s->ro.k_none != NULL) {
		xasprintf(&c->cause, "dr does not exist here (%s)",
		    !c->s->ro_ok ? (c->s->ro_why != NULL ? c->s->ro_why :
		    "no readouts") : c->s->ro.k_none);
		snprintf(c->missing, sizeof c->missing, "no rear steer angle "
		    "dr: %s", !c->s->ro_ok ? "the model gives none" :
		    c->s->ro.k_none);
		return (-1);
	}
	*v = c->s->ro.k * c->s->df;
	return (0);
}

static const struct builtin builtins[] = {
	{ "g", b_g, NULL, "g" }, { "pi", b_pi, NULL, "" },
	{ "deg", b_deg, NULL, "deg" },
	{ "x_end", b_x_end, NULL, "m" }, { "y_end", b_y_end, NULL, "m" },
	{ "psi_end", b_psi_end, NULL, "deg" },
	{ "beta_peak", b_beta_peak, NULL, "deg" },
	{ "r_peak", b_r_peak, NULL, "deg/s" },
	{ "Ay_peak", b_Ay_peak, NULL, "g" },
	{ "gates_hit", b_gates_hit, NULL, "" },
	{ "passed", b_passed, NULL, "" },
	{ "dev_max", b_dev_max, NULL, "m" },
	{ "df_peak", b_df_peak, NULL, "deg" },
	{ "dr_peak", b_dr_peak, NULL, "deg" },
	{ "u_fastest", b_u_fastest, NULL, "m/s" },
	{ "T_p", b_T_p, NULL, "s" }, { "T_d", b_T_d, NULL, "s" },
	{ "dr", b_dr, NULL, "deg" },
	{ "kL", NULL, "k_L", "" }, { "tstar", NULL, "t*", "" },
	{ "t_star", NULL, "t*", "" },
	{ NULL, NULL, NULL, NULL }
};

const char *
builtin_unit(const char *name)
{
	const struct builtin *b;

	for (b = builtins; b->name != NULL; b++) {
		if (strcmp(b->name, name) == 0)
			return (b->unit);
	}
	return ("");
}

/* What name stands for: 0 with *ref filled, or -1 for no such name. */
int
builtin_find(const char *name, struct nameref *ref)
{
	const struct builtin *b;

	memset(ref, 0, sizeof *ref);
	for (b = builtins; b->name != NULL; b++) {
		if (strcmp(b->name, name) != 0)
			continue;
		if (b->readout != NULL)
			ref->ro = readout_find(b->readout);
		else
			ref->bi = b;
		return (ref->ro != NULL || ref->bi != NULL ? 0 : -1);
	}
	if ((ref->par = param_find(name)) != NULL ||
	    (ref->ro = readout_find(name)) != NULL)
		return (0);
	return (-1);
}

/* Is name a parameter, readout or built-in? */
int
builtin_known(const char *name)
{
	struct nameref ref;

	return (builtin_find(name, &ref) == 0);
}

/*
 * The SI value of a name (written as name) in the current state: a
 * parameter as the session holds it, a readout of the state as it is now,
 * or an error when the readout does not exist here.
 */
int
builtin_eval(struct evalctx *c, const char *name, const struct nameref *ref,
    double *v)
{
	const char *none;
	double x;

	if (ref->bi != NULL)
		return (ref->bi->get(c, v));
	if (ref->par != NULL) {
		*v = *(const double *)((const char *)c->s + ref->par->off);
		return (0);
	}
	session_update(c->s);
	if (!c->s->ro_ok) {
		xasprintf(&c->cause, "%s: no readouts for this state (%s)",
		    name, c->s->ro_why != NULL ? c->s->ro_why : "unknown");
		snprintf(c->missing, sizeof c->missing, "%s has no value: %s",
		    name, c->s->ro_why != NULL ? c->s->ro_why :
		    "the model gives none");
		return (-1);
	}
	if (readout_value(ref->ro, c->s, &x, &none) != 0) {
		xasprintf(&c->cause, "%s does not exist here (%s)", name, none);
		snprintf(c->missing, sizeof c->missing, "no %s %s: %s",
		    ref->ro->label, name, none);
		return (-1);
	}
	*v = x / ref->ro->mul;
	return (0);
}

/* ------------------------------------------------ functions of the model */

/* Fail a function with a message from the model. */
static int
fn_fail(struct evalctx *c, const char *what, const char *why)
{
	xasprintf(&c->cause, "%s: %s", what, why != NULL ? why : "failed");
	return (-1);
}

/* Speed and steer from optional arguments v[first], v[first + 1]. */
static int
fn_state(struct evalctx *c, const char *what, const double *v, int argc,
    int first, double *u, double *df)
{
	const char *why;

	*u = argc > first ? v[first] : c->s->u;
	*df = argc > first + 1 ? v[first + 1] : c->s->df;
	if (veh_validate_speed(*u, &why) != 0)
		return (fn_fail(c, what, why));
	return (0);
}

/* The step response prepared at the requested speed and steer. */
static int
fn_resp(struct evalctx *c, const char *what, const double *v, int argc,
    struct resp *rp)
{
	const char *why;
	double u, df;

	if (!isfinite(v[0]) || v[0] < 0) {
		xasprintf(&c->cause, "%s: the time must be >= 0 s", what);
		return (-1);
	}
	if (fn_state(c, what, v, argc, 1, &u, &df) != 0)
		return (-1);
	if (resp_init(rp, &c->s->veh, &c->s->law, u, df, &why) != 0)
		return (fn_fail(c, what, why));
	return (0);
}

/* r_at(t [,u [,df]]): yaw rate of the step response at time t [rad/s]. */
static int
fn_r_at(struct evalctx *c, const double *v, int argc, double *res)
{
	struct resp rp;

	if (fn_resp(c, "r_at", v, argc, &rp) != 0)
		return (-1);
	resp_at(&rp, v[0], NULL, res, NULL);
	return (0);
}

/* Ay_at(t [,u [,df]]): lateral acceleration at time t [m/s^2]. */
static int
fn_Ay_at(struct evalctx *c, const double *v, int argc, double *res)
{
	struct resp rp;

	if (fn_resp(c, "Ay_at", v, argc, &rp) != 0)
		return (-1);
	resp_at(&rp, v[0], NULL, NULL, res);
	return (0);
}

/* beta_at(t [,u [,df]]): sideslip at time t [rad]. */
static int
fn_beta_at(struct evalctx *c, const double *v, int argc, double *res)
{
	struct resp rp;

	if (fn_resp(c, "beta_at", v, argc, &rp) != 0)
		return (-1);
	resp_at(&rp, v[0], res, NULL, NULL);
	return (0);
}

/* rdot_at(t [,u [,df]]): yaw acceleration at time t [rad/s^2]. */
static int
fn_rdot_at(struct evalctx *c, const double *v, int argc, double *res)
{
	struct resp rp;

	if (fn_resp(c, "rdot_at", v, argc, &rp) != 0)
		return (-1);
	resp_rate_at(&rp, v[0], NULL, res);
	return (0);
}

/* betadot_at(t [,u [,df]]): sideslip rate at time t [rad/s]. */
static int
fn_betadot_at(struct evalctx *c, const double *v, int argc, double *res)
{
	struct resp rp;

	if (fn_resp(c, "betadot_at", v, argc, &rp) != 0)
		return (-1);
	resp_rate_at(&rp, v[0], res, NULL);
	return (0);
}

/* Every readout at a speed and steer, for the functions below. */
static int
fn_readouts(struct evalctx *c, const char *what, const double *v, int argc,
    int first, struct mdl_readouts *ro)
{
	const char *why;
	double u, df;

	if (fn_state(c, what, v, argc, first, &u, &df) != 0)
		return (-1);
	if (mdl_update(&c->s->veh, &c->s->law, u, df, ro, &why) != 0)
		return (fn_fail(c, what, why));
	return (0);
}

/* An optional readout's value, or an error naming why it is missing. */
static int
fn_opt(struct evalctx *c, const char *what, const struct mdl_opt *o,
    double *res)
{
	if (o->none != NULL) {
		xasprintf(&c->cause, "%s: does not exist here (%s)", what,
		    o->none);
		snprintf(c->missing, sizeof c->missing, "%s has no value: %s",
		    what, o->none);
		return (-1);
	}
	*res = o->value;
	return (0);
}

/* The eigenvalue part named by the first argument (1 or 2). */
static int
fn_eig(struct evalctx *c, const char *what, const double *v, int argc,
    int im, double *res)
{
	struct mdl_readouts ro;
	int i = (int)v[0];

	if (v[0] != 1 && v[0] != 2) {
		xasprintf(&c->cause, "%s: the first argument is 1 or 2", what);
		return (-1);
	}
	if (fn_readouts(c, what, v, argc, 1, &ro) != 0)
		return (-1);
	*res = im ? ro.eig_im[i - 1] : ro.eig_re[i - 1];
	return (0);
}

/* eig_re(i [,u [,df]]): real part of eigenvalue i of (7) [1/s]. */
static int
fn_eig_re(struct evalctx *c, const double *v, int argc, double *res)
{
	return (fn_eig(c, "eig_re", v, argc, 0, res));
}

/* eig_im(i [,u [,df]]): imaginary part of eigenvalue i of (7) [1/s]. */
static int
fn_eig_im(struct evalctx *c, const double *v, int argc, double *res)
{
	return (fn_eig(c, "eig_im", v, argc, 1, res));
}

/* k_at([u [,df]]): the law's ratio delta_r / delta_f. */
static int
fn_k_at(struct evalctx *c, const double *v, int argc, double *res)
{
	const char *why;
	double u, df, kL;

	if (fn_state(c, "k_at", v, argc, 0, &u, &df) != 0)
		return (-1);
	if (law_ratio(&c->s->law, &c->s->veh, u, df, res, &kL, &why) != 0)
		return (fn_fail(c, "k_at", why));
	return (0);
}

/* kL_at([u [,df]]): the law's local ratio d delta_r / d delta_f (24). */
static int
fn_kL_at(struct evalctx *c, const double *v, int argc, double *res)
{
	const char *why;
	double u, df, k;

	if (fn_state(c, "kL_at", v, argc, 0, &u, &df) != 0)
		return (-1);
	if (law_ratio(&c->s->law, &c->s->veh, u, df, &k, res, &why) != 0)
		return (fn_fail(c, "kL_at", why));
	return (0);
}

/* t90r_at([u [,df]]): 90% yaw-rate response time [s]. */
static int
fn_t90r_at(struct evalctx *c, const double *v, int argc, double *res)
{
	struct mdl_readouts ro;

	if (fn_readouts(c, "t90r_at", v, argc, 0, &ro) != 0)
		return (-1);
	return (fn_opt(c, "t90r_at", &ro.t90_r, res));
}

/* t90ay_at([u [,df]]): 90% lateral-acceleration response time [s]. */
static int
fn_t90ay_at(struct evalctx *c, const double *v, int argc, double *res)
{
	struct mdl_readouts ro;

	if (fn_readouts(c, "t90ay_at", v, argc, 0, &ro) != 0)
		return (-1);
	return (fn_opt(c, "t90ay_at", &ro.t90_Ay, res));
}

/* tstar_at([u [,df]]): the approximate response time t* (36) [s]. */
static int
fn_tstar_at(struct evalctx *c, const double *v, int argc, double *res)
{
	struct mdl_readouts ro;

	if (fn_readouts(c, "tstar_at", v, argc, 0, &ro) != 0)
		return (-1);
	return (fn_opt(c, "tstar_at", &ro.tstar, res));
}

/* Run a virtual test of the session's car and law. */
static int
fn_vtest(struct evalctx *c, const char *what, enum vtest_kind kind,
    double arg, struct vtest_result *vr)
{
	const char *why;

	if (vtest_run(&c->s->veh, &c->s->law, kind, arg, VTEST_LEVELS,
	    VTEST_AYMAX, vr, &why) != 0)
		return (fn_fail(c, what, why));
	return (0);
}

/* The virtual-test functions: kind, and which fitted number. */
enum vt_field { VT_DF, VT_NET, VT_LR, VT_K };

/* One virtual-test number. */
static int
fn_vt(struct evalctx *c, const char *what, enum vtest_kind kind,
    enum vt_field f, double arg, double *res)
{
	struct vtest_result vr;

	if (fn_vtest(c, what, kind, arg, &vr) != 0)
		return (-1);
	switch (f) {
	case VT_DF:
		*res = vr.slope_df;
		break;
	case VT_NET:
		*res = vr.slope_net;
		break;
	case VT_LR:
		*res = vr.slope_LR;
		break;
	case VT_K:
		*res = vr.K_fit;
		break;
	}
	return (0);
}

#define VTFN(n, kind, f)						\
	static int fn_##n(struct evalctx *c, const double *v, int argc,	\
	    double *res)						\
	{ (void)argc; return (fn_vt(c, #n, kind, f, v[0], res)); }
VTFN(speedtest, VTEST_SPEED, VT_DF)
VTFN(speedtest_net, VTEST_SPEED, VT_NET)
VTFN(speedtest_K, VTEST_SPEED, VT_K)
VTFN(radiustest, VTEST_RADIUS, VT_DF)
VTFN(radiustest_net, VTEST_RADIUS, VT_NET)
VTFN(radiustest_LR, VTEST_RADIUS, VT_LR)
VTFN(radiustest_K, VTEST_RADIUS, VT_K)
VTFN(steertest, VTEST_STEER, VT_LR)
VTFN(steertest_K, VTEST_STEER, VT_K)
#undef VTFN

/* A frequency-response point at f [Hz] and an optional speed. */
static int
fn_freq(struct evalctx *c, const char *what, const double *v, int argc,
    struct freq_point *fp)
{
	const char *why;
	double u, df;

	if (!isfinite(v[0]) || v[0] <= 0) {
		xasprintf(&c->cause, "%s: the frequency must be > 0 Hz", what);
		return (-1);
	}
	if (fn_state(c, what, v, argc, 1, &u, &df) != 0)
		return (-1);
	if (freq_at(&c->s->veh, &c->s->law, u, df, v[0], fp, &why) != 0)
		return (fn_fail(c, what, why));
	return (0);
}

#define FREQFN(n, field)						\
	static int fn_##n(struct evalctx *c, const double *v, int argc,	\
	    double *res)						\
	{ struct freq_point fp;						\
	  if (fn_freq(c, #n, v, argc, &fp) != 0) return (-1);		\
	  *res = fp.field; return (0); }
FREQFN(rgain, r_gain)
FREQFN(rphase, r_phase)
FREQFN(aygain, ay_gain)
FREQFN(ayphase, ay_phase)
FREQFN(betagain, beta_gain)
FREQFN(betaphase, beta_phase)
#undef FREQFN

/* Check a math function's result. */
static int
fn_math(struct evalctx *c, const char *what, double x, double *res)
{
	if (!isfinite(x)) {
		xasprintf(&c->cause, "%s: result out of range", what);
		return (-1);
	}
	*res = x;
	return (0);
}

#define MATH1(n, expr)							\
	static int fn_##n(struct evalctx *c, const double *v, int argc,	\
	    double *res)						\
	{ (void)argc; return (fn_math(c, #n, expr, res)); }
MATH1(abs, fabs(v[0]))
MATH1(sqrt, v[0] >= 0 ? sqrt(v[0]) : NAN)
MATH1(exp, exp(v[0]))
MATH1(log, v[0] > 0 ? log(v[0]) : NAN)
MATH1(sin, sin(v[0]))
MATH1(cos, cos(v[0]))
MATH1(tan, tan(v[0]))
MATH1(atan, atan(v[0]))
MATH1(atan2, atan2(v[0], v[1]))
#undef MATH1

/* min(x, y, ...) */
static int
fn_min(struct evalctx *c, const double *v, int argc, double *res)
{
	int i;

	(void)c;
	*res = v[0];
	for (i = 1; i < argc; i++)
		*res = v[i] < *res ? v[i] : *res;
	return (0);
}

/* max(x, y, ...) */
static int
fn_max(struct evalctx *c, const double *v, int argc, double *res)
{
	int i;

	(void)c;
	*res = v[0];
	for (i = 1; i < argc; i++)
		*res = v[i] > *res ? v[i] : *res;
	return (0);
}

static const struct func funcs[] = {
	{ "abs", 1, 1, fn_abs, "abs(x)", 0, "" },
	{ "sqrt", 1, 1, fn_sqrt, "sqrt(x)", 0, "" },
	{ "exp", 1, 1, fn_exp, "exp(x)", 0, "" },
	{ "log", 1, 1, fn_log, "log(x)", 0, "" },
	{ "sin", 1, 1, fn_sin, "sin(x)", 0, "" },
	{ "cos", 1, 1, fn_cos, "cos(x)", 0, "" },
	{ "tan", 1, 1, fn_tan, "tan(x)", 0, "" },
	{ "atan", 1, 1, fn_atan, "atan(x)", 0, "" },
	{ "atan2", 2, 2, fn_atan2, "atan2(y, x)", 0, "" },
	{ "min", 1, EXPR_ARGS, fn_min, "min(x, y, ...)", 0, "" },
	{ "max", 1, EXPR_ARGS, fn_max, "max(x, y, ...)", 0, "" },
	{ "r_at", 1, 3, fn_r_at, "r_at(t [, u [, df]])", 1, "deg/s" },
	{ "Ay_at", 1, 3, fn_Ay_at, "Ay_at(t [, u [, df]])", 1, "g" },
	{ "beta_at", 1, 3, fn_beta_at, "beta_at(t [, u [, df]])", 1, "deg" },
	{ "rdot_at", 1, 3, fn_rdot_at, "rdot_at(t [, u [, df]])", 1, "deg/s^2" },
	{ "betadot_at", 1, 3, fn_betadot_at, "betadot_at(t [, u [, df]])", 1, "deg/s" },
	{ "eig_re", 1, 3, fn_eig_re, "eig_re(1|2 [, u [, df]])", 1, "1/s" },
	{ "eig_im", 1, 3, fn_eig_im, "eig_im(1|2 [, u [, df]])", 1, "1/s" },
	{ "k_at", 0, 2, fn_k_at, "k_at([u [, df]])", 0, "" },
	{ "kL_at", 0, 2, fn_kL_at, "kL_at([u [, df]])", 0, "" },
	{ "t90r_at", 0, 2, fn_t90r_at, "t90r_at([u [, df]])", 1, "s" },
	{ "t90ay_at", 0, 2, fn_t90ay_at, "t90ay_at([u [, df]])", 1, "s" },
	{ "tstar_at", 0, 2, fn_tstar_at, "tstar_at([u [, df]])", 0, "s" },
	{ "speedtest", 1, 1, fn_speedtest, "speedtest(U)", 1, "deg/g" },
	{ "speedtest_net", 1, 1, fn_speedtest_net, "speedtest_net(U)", 1, "deg/g" },
	{ "speedtest_K", 1, 1, fn_speedtest_K, "speedtest_K(U)", 1, "deg/g" },
	{ "radiustest", 1, 1, fn_radiustest, "radiustest(R)", 1, "deg/g" },
	{ "radiustest_net", 1, 1, fn_radiustest_net, "radiustest_net(R)", 1, "deg/g" },
	{ "radiustest_LR", 1, 1, fn_radiustest_LR, "radiustest_LR(R)", 1, "deg/g" },
	{ "radiustest_K", 1, 1, fn_radiustest_K, "radiustest_K(R)", 1, "deg/g" },
	{ "steertest", 1, 1, fn_steertest, "steertest(DF)", 1, "deg/g" },
	{ "steertest_K", 1, 1, fn_steertest_K, "steertest_K(DF)", 1, "deg/g" },
	{ "rgain", 1, 3, fn_rgain, "rgain(f [, u [, df]])", 1, "1/s" },
	{ "rphase", 1, 3, fn_rphase, "rphase(f [, u [, df]])", 1, "deg" },
	{ "aygain", 1, 3, fn_aygain, "aygain(f [, u [, df]])", 1, "" },
	{ "ayphase", 1, 3, fn_ayphase, "ayphase(f [, u [, df]])", 1, "deg" },
	{ "betagain", 1, 3, fn_betagain, "betagain(f [, u [, df]])", 1, "" },
	{ "betaphase", 1, 3, fn_betaphase, "betaphase(f [, u [, df]])", 1, "deg" },
	{ NULL, 0, 0, NULL, NULL, 0, NULL }
};

/* Find a function by name. */
const struct func *
func_find(const char *name)
{
	const struct func *f;

	for (f = funcs; f->name != NULL; f++) {
		if (strcmp(f->name, name) == 0)
			return (f);
	}
	return (NULL);
}
