/*
 * lesson-expr.c -- the expression language of let:, expect:, until: and
 * the {EXPR} parts of commands and texts: arithmetic over numbers, the session's
 * parameters and readouts (in SI), earlier let: values, comparisons with
 * a tolerance joined by "and" and "or", and functions that run the model
 * (a response at a time, a virtual test's fitted slope, eigenvalues, a
 * frequency response, a root found by bisection).  Everything the
 * expressions see comes from the model; nothing is computed twice here.
 */

#include "config.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"

#include "lesson-int.h"
#include "tui/drive.h"
#include "tui/signals.h"
#include "tui/units.h"
#include "tui/util.h"

#define EXPR_DEPTH	64	/* deepest nesting of parentheses and calls */
#define EXPR_NUMLEN	64	/* longest number written in an expression */
#define VTEST_LEVELS	11	/* Ay/g levels of a virtual test */
#define VTEST_AYMAX	0.5	/* highest Ay/g of a virtual test, as in the paper */

static const char *const cmp_names[] = { "<", "<=", ">", ">=", "==", "!=" };

/* ------------------------------------------------------------ names */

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
static int b_W(struct evalctx *c, double *v) { *v = c->s->veh.M * MDL_G; return (0); }

/* The metrics of the last drive, the session's law (SI). */
static int
b_drive(struct evalctx *c, const char *name, double *v)
{
	const struct drive_metrics *m;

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

static const struct builtin builtins[] = {
	{ "g", b_g, NULL }, { "pi", b_pi, NULL }, { "deg", b_deg, NULL },
	{ "W", b_W, NULL },
	{ "x_end", b_x_end, NULL }, { "y_end", b_y_end, NULL },
	{ "psi_end", b_psi_end, NULL }, { "beta_peak", b_beta_peak, NULL },
	{ "r_peak", b_r_peak, NULL }, { "Ay_peak", b_Ay_peak, NULL },
	{ "kL", NULL, "k_L" }, { "tstar", NULL, "t*" }, { "t_star", NULL, "t*" },
	{ NULL, NULL, NULL }
};

/* What name stands for: 0 with *ref filled, or -1 for no such name. */
static int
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
static int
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
static int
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
		return (-1);
	}
	if (readout_value(ref->ro, c->s, &x, &none) != 0) {
		xasprintf(&c->cause, "%s does not exist here (%s)", name, none);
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
	{ "rdot_at", 1, 3, fn_rdot_at, "rdot_at(t [, u [, df]])", 1, "" },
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
static const struct func *
func_find(const char *name)
{
	const struct func *f;

	for (f = funcs; f->name != NULL; f++) {
		if (strcmp(f->name, name) == 0)
			return (f);
	}
	return (NULL);
}

/* ------------------------------------------------------- parsing exprs */

/* The state of parsing one expression. */
struct xparse {
	const char *s;		/* the whole text */
	const char *p;		/* where we are */
	struct lesson *l;	/* for names of earlier let: lines */
	int nbound;
	const char *bound[EXPR_BOUND];
	size_t blen[EXPR_BOUND];
	int depth;	/* nesting, against EXPR_DEPTH */
	char *cause;
};

static struct node *xp_expr(struct xparse *);

/* Skip blanks. */
static void
xp_skip(struct xparse *x)
{
	while (*x->p == ' ' || *x->p == '\t')
		x->p++;
}

/* Fail with a message naming the column. */
static struct node *
xp_fail(struct xparse *x, const char *fmt, const char *arg)
{
	char *msg;

	if (x->cause == NULL) {
		xasprintf(&msg, fmt, arg);
		xasprintf(&x->cause, "%s (at column %d of the expression)",
		    msg, (int)(x->p - x->s) + 1);
		free(msg);
	}
	return (NULL);
}

/* A new node. */
static struct node *
node_new(enum node_kind kind)
{
	struct node *n = xcalloc(1, sizeof *n);

	n->kind = kind;
	return (n);
}

void
expr_free(struct node *n)
{
	int i;

	if (n == NULL)
		return;
	for (i = 0; i < EXPR_ARGS; i++)
		expr_free(n->arg[i]);
	free(n->name);
	free(n);
}

int
lesson_var_find(const struct lesson *l, const char *name, size_t len)
{
	int i;

	for (i = 0; i < l->nvars; i++) {
		if (strlen(l->var[i].name) == len &&
		    strncmp(l->var[i].name, name, len) == 0)
			return (i);
	}
	return (-1);
}

/* Does the next thing read as the keyword w (a whole word)? */
static int
xp_word(struct xparse *x, const char *w)
{
	size_t len = strlen(w);

	xp_skip(x);
	if (strncmp(x->p, w, len) == 0 &&
	    !isalnum((unsigned char)x->p[len]) && x->p[len] != '_') {
		x->p += len;
		return (1);
	}
	return (0);
}

/* An identifier at x->p: its length, 0 if none. */
static size_t
xp_ident(struct xparse *x)
{
	const char *q = x->p;

	if (!isalpha((unsigned char)*q) && *q != '_')
		return (0);
	while (isalnum((unsigned char)*q) || *q == '_')
		q++;
	return ((size_t)(q - x->p));
}

/*
 * A number: digits with an optional point and exponent, found and read
 * by units_number_span() and units_number() as every number a person
 * types is.
 */
static struct node *
xp_number(struct xparse *x)
{
	const char *q, *why;
	char text[EXPR_NUMLEN];
	struct node *n;
	size_t len;
	double v;

	if ((len = units_number_span(x->p, &why)) == 0)
		return (xp_fail(x, "bad number: %s", why));
	if (len >= sizeof text)
		return (xp_fail(x, "bad number%s", ": too long"));
	memcpy(text, x->p, len);
	text[len] = '\0';
	if (units_number(text, &v, &why) != 0)
		return (xp_fail(x, "bad number: %s", why));
	q = x->p + len;
	if (isalpha((unsigned char)*q) || *q == '_' || *q == '.')
		return (xp_fail(x, "junk after a number%s", ""));
	x->p = q;
	n = node_new(N_NUM);
	n->num = v;
	return (n);
}

/* A call: the arguments in parentheses after a function name. */
static struct node *
xp_call(struct xparse *x, const char *name, size_t len)
{
	char fname[64];
	const struct func *f;
	struct node *n;
	size_t vlen;

	if (len >= sizeof fname)
		return (xp_fail(x, "name too long%s", ""));
	memcpy(fname, name, len);
	fname[len] = '\0';
	x->p++;		/* '(' */
	if (strcmp(fname, "solve") == 0 || strcmp(fname, "exists") == 0) {
		xp_skip(x);
		if ((vlen = xp_ident(x)) == 0)
			return (xp_fail(x, "%s: the first argument is a name",
			    fname));
		n = node_new(fname[0] == 's' ? N_SOLVE : N_EXISTS);
		n->name = xstrndup(x->p, vlen);
		if (n->kind == N_EXISTS) {
			x->p += vlen;
			xp_skip(x);
			if (builtin_find(n->name, &n->ref) != 0 ||
			    *x->p != ')') {
				expr_free(n);
				return (xp_fail(x, "exists(NAME): NAME is a "
				    "readout such as u_crit%s", ""));
			}
			x->p++;
			return (n);
		}
		if (builtin_known(n->name) ||
		    lesson_var_find(x->l, x->p, vlen) >= 0 ||
		    x->nbound == EXPR_BOUND) {
			expr_free(n);
			return (xp_fail(x, "solve: pick a new name for the "
			    "unknown, not %s", "a readout or a let: name"));
		}
		x->bound[x->nbound] = x->p;
		x->blen[x->nbound] = vlen;
		x->p += vlen;
		for (n->nargs = 0; n->nargs < 3; n->nargs++) {
			xp_skip(x);
			if (*x->p != ',') {
				expr_free(n);
				return (xp_fail(x, "solve(NAME, LO, HI, EXPR): "
				    "expected ','%s", ""));
			}
			x->p++;
			if (n->nargs == 2)
				x->nbound++;
			n->arg[n->nargs] = xp_expr(x);
			if (n->nargs == 2)
				x->nbound--;
			if (n->arg[n->nargs] == NULL) {
				expr_free(n);
				return (NULL);
			}
		}
		xp_skip(x);
		if (*x->p != ')') {
			expr_free(n);
			return (xp_fail(x, "solve: expected ')'%s", ""));
		}
		x->p++;
		return (n);
	}
	if ((f = func_find(fname)) == NULL)
		return (xp_fail(x, "unknown function %s", fname));
	n = node_new(N_CALL);
	n->fn = f;
	xp_skip(x);
	if (*x->p != ')') {
		for (;;) {
			if (n->nargs == EXPR_ARGS) {
				expr_free(n);
				return (xp_fail(x, "too many arguments: %s",
				    f->usage));
			}
			if ((n->arg[n->nargs++] = xp_expr(x)) == NULL) {
				expr_free(n);
				return (NULL);
			}
			xp_skip(x);
			if (*x->p != ',')
				break;
			x->p++;
		}
	}
	if (*x->p != ')') {
		expr_free(n);
		return (xp_fail(x, "expected ')' or ','%s", ""));
	}
	x->p++;
	if (n->nargs < f->lower || n->nargs > f->upper) {
		expr_free(n);
		return (xp_fail(x, "wrong number of arguments: %s", f->usage));
	}
	return (n);
}

/* primary := NUMBER | NAME | NAME(ARGS) | (EXPR) */
static struct node *
xp_primary(struct xparse *x)
{
	struct node *n;
	const char *name;
	char buf[64];
	size_t len;
	int i;

	xp_skip(x);
	if (x->depth >= EXPR_DEPTH)
		return (xp_fail(x, "the expression is nested too deeply%s", ""));
	if (*x->p == '(') {
		x->p++;
		x->depth++;
		n = xp_expr(x);
		x->depth--;
		if (n == NULL)
			return (NULL);
		xp_skip(x);
		if (*x->p != ')') {
			expr_free(n);
			return (xp_fail(x, "expected ')'%s", ""));
		}
		x->p++;
		return (n);
	}
	if (isdigit((unsigned char)*x->p) || *x->p == '.')
		return (xp_number(x));
	if ((len = xp_ident(x)) == 0) {
		if (*x->p == '\0')
			return (xp_fail(x, "the expression ends too soon%s",
			    ""));
		return (xp_fail(x, "unexpected '%.1s'", x->p));
	}
	name = x->p;
	x->p += len;
	if (*x->p == '(') {
		x->depth++;
		n = xp_call(x, name, len);
		x->depth--;
		return (n);
	}
	for (i = x->nbound - 1; i >= 0; i--) {
		if (x->blen[i] == len && strncmp(x->bound[i], name, len) == 0)
			break;
	}
	if (i >= 0 || lesson_var_find(x->l, name, len) >= 0) {
		n = node_new(N_VAR);
		n->name = xstrndup(name, len);
		return (n);
	}
	snprintf(buf, sizeof buf, "%.*s", (int)len, name);
	if (func_find(buf) != NULL)
		return (xp_fail(x, "%s is a function: write it with "
		    "arguments in ()", buf));
	n = node_new(N_BUILTIN);
	if (builtin_find(buf, &n->ref) != 0) {
		free(n);
		x->p = name;
		return (xp_fail(x, "unknown name %s (not a parameter, readout "
		    "or earlier let:)", buf));
	}
	n->name = xstrdup(buf);
	return (n);
}

/* power := primary [^ unary] */
static struct node *
xp_unary(struct xparse *x);
static struct node *
xp_power(struct xparse *x)
{
	struct node *n, *p;

	if ((n = xp_primary(x)) == NULL)
		return (NULL);
	xp_skip(x);
	if (*x->p != '^')
		return (n);
	x->p++;
	p = node_new(N_BIN);
	p->op = '^';
	p->arg[0] = n;
	x->depth++;
	p->arg[1] = x->depth > EXPR_DEPTH ? xp_fail(x, "the expression is "
	    "nested too deeply%s", "") : xp_unary(x);
	x->depth--;
	if (p->arg[1] == NULL) {
		expr_free(p);
		return (NULL);
	}
	return (p);
}

/* unary := -unary | +unary | power */
static struct node *
xp_unary(struct xparse *x)
{
	struct node *n;

	xp_skip(x);
	if (*x->p == '-' || *x->p == '+') {
		int neg = *x->p == '-';

		x->p++;
		if (x->depth >= EXPR_DEPTH)
			return (xp_fail(x, "the expression is nested too "
			    "deeply%s", ""));
		x->depth++;
		n = xp_unary(x);
		x->depth--;
		if (n == NULL)
			return (NULL);
		if (neg) {
			struct node *m = node_new(N_NEG);

			m->arg[0] = n;
			n = m;
		}
		return (n);
	}
	return (xp_power(x));
}

/* A left-associative chain of binary operators from ops. */
static struct node *
xp_chain(struct xparse *x, const char *ops, struct node *(*sub)(struct xparse *))
{
	struct node *n, *b;

	if ((n = sub(x)) == NULL)
		return (NULL);
	for (;;) {
		xp_skip(x);
		if (*x->p == '\0' || strchr(ops, *x->p) == NULL)
			return (n);
		b = node_new(N_BIN);
		b->op = *x->p++;
		b->arg[0] = n;
		if ((b->arg[1] = sub(x)) == NULL) {
			expr_free(b);
			return (NULL);
		}
		n = b;
	}
}

/* term := unary { (*|/) unary } */
static struct node *
xp_term(struct xparse *x)
{
	return (xp_chain(x, "*/", xp_unary));
}

/* expr := term { (+|-) term } */
static struct node *
xp_expr(struct xparse *x)
{
	return (xp_chain(x, "+-", xp_term));
}

/* A comparison operator at x->p, or -1. */
static int
xp_cmpop(struct xparse *x)
{
	static const struct {
		const char *s;
		int op;
	} ops[] = {
		{ "<=", OP_LE }, { ">=", OP_GE }, { "==", OP_EQ },
		{ "!=", OP_NE }, { "<", OP_LT }, { ">", OP_GT }
	};
	size_t i;

	xp_skip(x);
	for (i = 0; i < sizeof ops / sizeof ops[0]; i++) {
		if (strncmp(x->p, ops[i].s, strlen(ops[i].s)) == 0) {
			x->p += strlen(ops[i].s);
			return (ops[i].op);
		}
	}
	return (-1);
}

/* cmp := expr OP expr [within TOL [%]] */
static struct node *
xp_cmp(struct xparse *x)
{
	struct node *n, *c;
	int op;

	if ((n = xp_expr(x)) == NULL)
		return (NULL);
	if ((op = xp_cmpop(x)) < 0) {
		expr_free(n);
		return (xp_fail(x, "expected a comparison (==, <, >, <=, >=, "
		    "!=)%s", ""));
	}
	c = node_new(N_CMP);
	c->op = op;
	c->arg[0] = n;
	if ((c->arg[1] = xp_expr(x)) == NULL) {
		expr_free(c);
		return (NULL);
	}
	if (xp_word(x, "within")) {
		if ((c->arg[2] = xp_expr(x)) == NULL) {
			expr_free(c);
			return (NULL);
		}
		xp_skip(x);
		if (*x->p == '%') {
			c->rel = 1;
			x->p++;
		}
	}
	if ((op == OP_EQ || op == OP_NE) && c->arg[2] == NULL) {
		expr_free(c);
		return (xp_fail(x, "== and != need a tolerance: "
		    "... within TOL or ... within PERCENT%%%s", ""));
	}
	if (c->arg[2] != NULL && op != OP_EQ && op != OP_NE) {
		expr_free(c);
		return (xp_fail(x, "within goes with == or != only%s", ""));
	}
	return (c);
}

/* conj := cmp { and cmp } */
static struct node *
xp_conj(struct xparse *x)
{
	struct node *n, *a;

	if ((n = xp_cmp(x)) == NULL)
		return (NULL);
	while (xp_word(x, "and")) {
		a = node_new(N_AND);
		a->arg[0] = n;
		if ((a->arg[1] = xp_cmp(x)) == NULL) {
			expr_free(a);
			return (NULL);
		}
		n = a;
	}
	return (n);
}

/* cond := conj { or conj } */
static struct node *
xp_cond(struct xparse *x)
{
	struct node *n, *a;

	if ((n = xp_conj(x)) == NULL)
		return (NULL);
	while (xp_word(x, "or")) {
		a = node_new(N_OR);
		a->arg[0] = n;
		if ((a->arg[1] = xp_conj(x)) == NULL) {
			expr_free(a);
			return (NULL);
		}
		n = a;
	}
	return (n);
}

struct node *
expr_parse(struct lesson *l, const char *text, int cond, char **cause)
{
	struct xparse x;
	struct node *n;

	memset(&x, 0, sizeof x);
	x.s = x.p = text;
	x.l = l;
	n = cond ? xp_cond(&x) : xp_expr(&x);
	if (n != NULL) {
		xp_skip(&x);
		if (*x.p != '\0') {
			expr_free(n);
			n = xp_fail(&x, "unexpected '%.1s'", x.p);
		}
	}
	if (n == NULL)
		*cause = x.cause;
	return (n);
}

int
expr_name_taken(const char *name)
{
	static const char *const words[] = {
		"within", "and", "or", "solve", "exists", NULL
	};
	int i;

	for (i = 0; words[i] != NULL; i++) {
		if (strcmp(words[i], name) == 0)
			return (1);
	}
	return (builtin_known(name) || func_find(name) != NULL);
}

int
expr_sources(const struct lesson *l, const struct node *n)
{
	int i, src = 0, v;

	if (n == NULL)
		return (0);
	switch (n->kind) {
	case N_BUILTIN:
		if (n->ref.ro != NULL)
			src = SRC_READOUT;
		else if (n->ref.par != NULL || strcmp(n->name, "W") == 0)
			src = SRC_PARAM;
		break;
	case N_VAR:
		v = lesson_var_find(l, n->name, strlen(n->name));
		src = v >= 0 ? l->var[v].src : 0;	/* a solve() unknown: 0 */
		break;
	case N_CALL:
		src = n->fn->sim ? SRC_SIM : 0;
		break;
	default:
		break;
	}
	for (i = 0; i < EXPR_ARGS; i++)
		src |= expr_sources(l, n->arg[i]);
	return (src);
}

int
expr_same(const struct node *a, const struct node *b)
{
	int i;

	if (a == NULL || b == NULL)
		return (a == b);
	if (a->kind != b->kind || a->op != b->op || a->num != b->num ||
	    a->fn != b->fn || a->nargs != b->nargs ||
	    (a->name == NULL) != (b->name == NULL) ||
	    (a->name != NULL && strcmp(a->name, b->name) != 0))
		return (0);
	for (i = 0; i < EXPR_ARGS; i++) {
		if (!expr_same(a->arg[i], b->arg[i]))
			return (0);
	}
	return (1);
}

const char *
expr_unit(const struct lesson *l, const struct node *n)
{
	const char *a, *b;
	int v;

	switch (n->kind) {
	case N_BUILTIN:
		if (n->ref.ro != NULL)
			return (n->ref.ro->unit);
		return (n->ref.par != NULL ? n->ref.par->unit : "");
	case N_VAR:
		v = lesson_var_find(l, n->name, strlen(n->name));
		return (v >= 0 && l->var[v].unit != NULL ? l->var[v].unit : "");
	case N_CALL:
		return (n->fn->unit);
	case N_NEG:
		return (expr_unit(l, n->arg[0]));
	case N_BIN:
		a = expr_unit(l, n->arg[0]);
		b = expr_unit(l, n->arg[1]);
		if ((n->op == '+' || n->op == '-') && strcmp(a, b) == 0)
			return (a);
		if ((n->op == '*' || n->op == '/') && n->arg[1]->kind == N_NUM)
			return (a);
		if (n->op == '*' && n->arg[0]->kind == N_NUM)
			return (b);
		return ("");
	default:
		return ("");
	}
}

const struct unit *
lesson_unit(const char *name)
{
	const struct unit *u;
	int i;

	for (i = 0; (u = units_at(i)) != NULL; i++) {
		if (strcmp(u->name, name) == 0)
			return (u);
	}
	return (NULL);
}

const char *
expr_cmp_name(int op)
{
	return (op >= 0 && op <= OP_NE ? cmp_names[op] : "?");
}

/* ---------------------------------------------------------- evaluation */

/* The value of a let: or solve() variable. */
static int
eval_var(struct evalctx *c, const char *name, double *v)
{
	int i;

	for (i = c->nbound - 1; i >= 0; i--) {
		if (strcmp(c->bname[i], name) == 0) {
			*v = c->bval[i];
			return (0);
		}
	}
	i = lesson_var_find(c->l, name, strlen(name));
	if (i < 0 || !c->l->var[i].set) {
		xasprintf(&c->cause, "%s has no value yet (its let: line has "
		    "not run)", name);
		return (-1);
	}
	*v = c->l->var[i].value;
	return (0);
}

/* Evaluate f(x) for solve(), with the unknown bound to x. */
static int
eval_bound(struct evalctx *c, const struct node *n, double x, double *v)
{
	int rv;

	c->bname[c->nbound] = n->name;
	c->bval[c->nbound] = x;
	c->nbound++;
	rv = expr_eval(c, n->arg[2], v);
	c->nbound--;
	return (rv);
}

/* solve(X, LO, HI, F): the X in [LO, HI] where F = 0, by bisection. */
static int
eval_solve(struct evalctx *c, const struct node *n, double *v)
{
	double lo, hi, flo, fhi, mid, fmid;
	int i;

	if (c->nbound == EXPR_BOUND) {
		xasprintf(&c->cause, "solve: nested too deeply");
		return (-1);
	}
	if (expr_eval(c, n->arg[0], &lo) != 0 ||
	    expr_eval(c, n->arg[1], &hi) != 0)
		return (-1);
	if (!(lo < hi)) {
		xasprintf(&c->cause, "solve: need LO < HI (got %g, %g)", lo, hi);
		return (-1);
	}
	if (eval_bound(c, n, lo, &flo) != 0 || eval_bound(c, n, hi, &fhi) != 0)
		return (-1);
	if ((flo > 0) == (fhi > 0) && flo != 0 && fhi != 0) {
		xasprintf(&c->cause, "solve: no sign change of the expression "
		    "between %s = %g (%g) and %g (%g)", n->name, lo, flo, hi,
		    fhi);
		return (-1);
	}
	for (i = 0; i < 200 && hi - lo > 1e-13 * (fabs(lo) + fabs(hi)); i++) {
		mid = 0.5 * (lo + hi);
		if (eval_bound(c, n, mid, &fmid) != 0)
			return (-1);
		if (fmid == 0) {
			lo = hi = mid;
			break;
		}
		if ((fmid > 0) == (flo > 0)) {
			lo = mid;
			flo = fmid;
		} else
			hi = mid;
	}
	*v = 0.5 * (lo + hi);
	return (0);
}

/* Evaluate a binary operator. */
static int
eval_bin(struct evalctx *c, int op, double x, double y, double *v)
{
	switch (op) {
	case '+':
		*v = x + y;
		break;
	case '-':
		*v = x - y;
		break;
	case '*':
		*v = x * y;
		break;
	case '/':
		if (y == 0) {
			xasprintf(&c->cause, "division by zero");
			return (-1);
		}
		*v = x / y;
		break;
	default:
		*v = pow(x, y);
		break;
	}
	if (!isfinite(*v)) {
		xasprintf(&c->cause, "result out of range (%g %c %g)", x, op, y);
		return (-1);
	}
	return (0);
}

/* Evaluate a comparison: 1 true, 0 false. */
static int
eval_cmp(struct evalctx *c, const struct node *n, double *v)
{
	double x, y, tol = 0, d;

	if (expr_eval(c, n->arg[0], &x) != 0 ||
	    expr_eval(c, n->arg[1], &y) != 0)
		return (-1);
	if (n->arg[2] != NULL && expr_eval(c, n->arg[2], &tol) != 0)
		return (-1);
	if (n->rel)
		tol = fabs(y) * tol / 100;
	d = fabs(x - y);
	switch (n->op) {
	case OP_LT:
		*v = x < y;
		break;
	case OP_LE:
		*v = x <= y;
		break;
	case OP_GT:
		*v = x > y;
		break;
	case OP_GE:
		*v = x >= y;
		break;
	case OP_EQ:
		*v = d <= tol;
		break;
	default:
		*v = d > tol;
		break;
	}
	return (0);
}

int
expr_eval(struct evalctx *c, const struct node *n, double *v)
{
	double a[EXPR_ARGS], x;
	int i;

	/* A crafted expression must not hold the session: bound its work. */
	if (++c->work > EXPR_WORK_MAX) {
		if (c->cause == NULL)
			xasprintf(&c->cause, "too much work: a step's "
			    "expressions may evaluate at most %d terms",
			    EXPR_WORK_MAX);
		return (-1);
	}
	if ((c->work & 1023) == 0 && signals_interrupted()) {
		if (c->cause == NULL)
			xasprintf(&c->cause, "interrupted");
		return (-1);
	}
	switch (n->kind) {
	case N_NUM:
		*v = n->num;
		return (0);
	case N_BUILTIN:
		return (builtin_eval(c, n->name, &n->ref, v));
	case N_VAR:
		return (eval_var(c, n->name, v));
	case N_NEG:
		if (expr_eval(c, n->arg[0], &x) != 0)
			return (-1);
		*v = -x;
		return (0);
	case N_BIN:
		if (expr_eval(c, n->arg[0], &a[0]) != 0 ||
		    expr_eval(c, n->arg[1], &a[1]) != 0)
			return (-1);
		return (eval_bin(c, n->op, a[0], a[1], v));
	case N_CALL:
		c->work += EXPR_CALL_WORK;	/* a model run costs more */
		for (i = 0; i < n->nargs; i++) {
			if (expr_eval(c, n->arg[i], &a[i]) != 0)
				return (-1);
		}
		if (n->fn->fn(c, a, n->nargs, v) != 0)
			return (-1);
		if (!isfinite(*v)) {
			xasprintf(&c->cause, "%s: no finite value here",
			    n->fn->name);
			return (-1);
		}
		return (0);
	case N_SOLVE:
		return (eval_solve(c, n, v));
	case N_EXISTS:
		if (builtin_eval(c, n->name, &n->ref, &x) == 0) {
			*v = 1;
			return (0);
		}
		free(c->cause);
		c->cause = NULL;
		if (!c->s->ro_ok)
			return (builtin_eval(c, n->name, &n->ref, &x));
		*v = 0;
		return (0);
	case N_CMP:
		return (eval_cmp(c, n, v));
	case N_AND:
		if (expr_eval(c, n->arg[0], &a[0]) != 0 ||
		    expr_eval(c, n->arg[1], &a[1]) != 0)
			return (-1);
		*v = a[0] != 0 && a[1] != 0;
		return (0);
	case N_OR:
		if (expr_eval(c, n->arg[0], &a[0]) != 0 ||
		    expr_eval(c, n->arg[1], &a[1]) != 0)
			return (-1);
		*v = a[0] != 0 || a[1] != 0;
		return (0);
	}
	return (-1);
}

