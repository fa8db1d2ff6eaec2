/*
 * vtest.c -- the paper's virtual tests run on the model: constant
 * radius (15), (18), constant speed (17), (19), (27) and constant steer
 * (Figure 6).  Each test point is the simulated steady state -A^-1 B of
 * (7), not the closed form (8), so that the two can be compared.
 */

#include <math.h>

#include "model/model.h"
#include "model/model_int.h"

/* One steady test point. */
struct pt {
	double u, df, k, kL, dr, r;
};

/* The steady state at (u, df); -1 if it is unstable, -2 if the law has no k. */
static int
point(const struct veh_params *v, const struct law *l, double u, double df,
    struct pt *pt, const char **why)
{
	struct sys sy;
	double x[2];

	if (law_ratio(l, v, u, df, &pt->k, &pt->kL, why) == -1)
		return (-2);
	sys_build(v, l, u, &sy);
	if (!sys_stable(&sy)) {
		*why = "a test point lies at an unstable speed (at or above "
		    "u_crit)";
		return (-1);
	}
	sys_steady(&sy, df, pt->k * df, x);
	pt->u = u;
	pt->df = df;
	pt->r = x[1];
	pt->dr = pt->k * df + l->kr * x[1];
	return (0);
}

/* Is the car with this law unstable at speed u? */
static int
unstable(const struct veh_params *v, const struct law *l, double u)
{
	struct sys sy;

	sys_build(v, l, u, &sy);
	return (!sys_stable(&sy));
}

struct fn_arg {
	const struct veh_params *v;
	const struct law *l;
	double fixed;	/* u or df held */
	double target;	/* Ay [m/s^2] */
	int vary_u;
};

/* Steady Ay minus the target, with df or u varied. */
static double
ay_fn(double x, const void *arg)
{
	const struct fn_arg *a = arg;
	struct pt pt;
	const char *why;

	if (a->vary_u) {
		if (point(a->v, a->l, x, a->fixed, &pt, &why) == -1)
			return (NAN);
		return (x * pt.r - a->target);
	}
	if (point(a->v, a->l, a->fixed, x, &pt, &why) == -1)
		return (NAN);
	return (a->fixed * pt.r - a->target);
}

/*
 * Scan [lo, hi] in n steps for the first rise through 0 and solve.  A
 * speed where the law has no k (the phase law) is skipped; the scan
 * stops where the car becomes unstable.
 */
static int
first_root(const struct fn_arg *a, double lo, double hi, int n, double *x)
{
	double x0, x1, f0, f1;
	int i;

	x0 = lo;
	f0 = ay_fn(x0, a);
	for (i = 1; i <= n; i++) {
		x1 = lo + (hi - lo) * i / n;
		f1 = ay_fn(x1, a);
		if (!isfinite(f1) && (!a->vary_u || unstable(a->v, a->l, x1)))
			return (-1);
		if (isfinite(f0) && f0 < 0 && f1 >= 0) {
			*x = mdl_root(ay_fn, a, x0, x1, f0, f1);
			return (0);
		}
		x0 = x1;
		f0 = f1;
	}
	return (-1);
}

/* A row at Ay/g = ay and speed u where the law has no k. */
static void
row_none(struct vtest_row *w, double ay, double u, const char *why)
{
	w->none = why;
	w->ay_g = ay;
	w->u = u;
	w->df = w->dr = w->kL = w->L_R = NAN;
}

/* The least-squares slope of y against x. */
static double
slope(const double *x, const double *y, int n)
{
	double mx, my, sxy, sxx;
	int i;

	mx = my = 0;
	for (i = 0; i < n; i++) {
		mx += x[i];
		my += y[i];
	}
	mx /= n;
	my /= n;
	sxy = sxx = 0;
	for (i = 0; i < n; i++) {
		sxy += (x[i] - mx) * (y[i] - my);
		sxx += (x[i] - mx) * (x[i] - mx);
	}
	return (sxy / sxx);
}

/* Check the arguments of a virtual test; 0, or -1 with *why. */
static int
vtest_check(const struct veh_params *v, const struct law *l,
    enum vtest_kind kind, double arg, int n, double ay_max, const char **why)
{
	if (veh_validate(v, why) == -1 || law_validate(l, why) == -1)
		return (-1);
	if (n < 2 || n > VTEST_MAX) {
		*why = "a virtual test needs 2 to 64 levels";
		return (-1);
	}
	if (!isfinite(ay_max) || ay_max <= 0 || ay_max > 2) {
		*why = "the top Ay level must be > 0 and at most 2 g";
		return (-1);
	}
	switch (kind) {
	case VTEST_RADIUS:
		if (!isfinite(arg) || arg <= 0 || arg > 10000) {
			*why = "the test radius must be > 0 and at most 10000 m";
			return (-1);
		}
		break;
	case VTEST_SPEED:
		if (veh_validate_speed(arg, why) == -1)
			return (-1);
		break;
	case VTEST_STEER:
		if (veh_validate_steer(arg, why) == -1)
			return (-1);
		if (!(arg > 0)) {
			*why = "the constant-steer test needs a front steer > 0";
			return (-1);
		}
		break;
	default:
		*why = "unknown virtual test";
		return (-1);
	}
	return (0);
}

/*
 * The speed *u and front steer *df at which the test reaches lateral
 * acceleration target [m/s^2], and the steady state there in *pt: 0, -1
 * with *why, or -2 with *why when the law has no k at the test's speed
 * (the row is none).
 */
static int
vtest_level(const struct veh_params *v, const struct law *l,
    enum vtest_kind kind, double arg, double target, double *u, double *df,
    struct pt *pt, const char **why)
{
	struct fn_arg fa;
	struct mdl_opt uc;
	double top;
	int rc;

	fa.v = v;
	fa.l = l;
	fa.target = target;
	if (kind == VTEST_STEER) {
		*df = arg;
		fa.fixed = *df;
		fa.vary_u = 1;
		ucrit_sys(v, l, &uc);
		top = uc.none == NULL ? fmin(uc.value * (1 - 1e-9),
		    MDL_U_SEARCH) : MDL_U_SEARCH;
		if (first_root(&fa, MDL_U_MIN, top, 300, u) == -1) {
			*why = "constant-steer test: an Ay level is not "
			    "reached at any stable speed (lower the top "
			    "level or raise the steer)";
			return (-1);
		}
	} else {
		*u = kind == VTEST_SPEED ? arg : sqrt(target * arg);
		if (*u < MDL_U_MIN) {
			*why = "constant-radius test: the lowest Ay level "
			    "needs a speed under 1 m/s (radius too small)";
			return (-1);
		}
		fa.fixed = *u;
		fa.vary_u = 0;
		rc = point(v, l, *u, 0, pt, why);
		if (rc != 0)
			return (rc);
		if (first_root(&fa, 0, MDL_DF_MAX, 180, df) == -1) {
			*why = "an Ay level needs more than 45 deg of "
			    "front steer";
			return (-1);
		}
	}
	return (point(v, l, *u, *df, pt, why) != 0 ? -1 : 0);
}

/* Run a virtual test at n levels of Ay/g in (0, ay_max], on the model. */
int
vtest_run(const struct veh_params *v, const struct law *l,
    enum vtest_kind kind, double arg, int n, double ay_max,
    struct vtest_result *res, const char **why)
{
	struct pt pt;
	double ay, u, df, L, x[VTEST_MAX], yd[VTEST_MAX];
	double yn[VTEST_MAX], yl[VTEST_MAX], sum;
	const char *nok = NULL;
	int i, m, rc;

	if (vtest_check(v, l, kind, arg, n, ay_max, why) != 0)
		return (-1);
	L = veh_L(v);
	res->kind = kind;
	res->arg = arg;
	res->n = n;
	m = 0;
	sum = 0;
	for (i = 0; i < n; i++) {
		ay = ay_max * (i + 1) / n;
		rc = vtest_level(v, l, kind, arg, ay * MDL_G, &u, &df, &pt,
		    why);
		if (rc == -2) {
			/* no k at this speed: the row is none */
			row_none(&res->row[i], ay, u, *why);
			nok = *why;
			continue;
		}
		if (rc != 0)
			return (-1);
		res->row[i].none = NULL;
		res->row[i].ay_g = u * pt.r / MDL_G;
		res->row[i].u = u;
		res->row[i].df = df;
		res->row[i].dr = pt.dr;
		res->row[i].kL = pt.kL;
		res->row[i].L_R = L * pt.r / u;
		x[m] = res->row[i].ay_g;
		yd[m] = df;
		yn[m] = df - pt.dr;
		yl[m] = res->row[i].L_R;
		sum += pt.kL;
		m++;
	}
	/* the fits are over the rows that exist */
	if (m < 2) {
		*why = m < n ? nok : "fewer than two test points";
		return (-1);
	}
	res->slope_df = slope(x, yd, m);
	res->slope_net = slope(x, yn, m);
	res->slope_LR = slope(x, yl, m);
	res->kL_mean = sum / m;
	/* (18): K = (df - dr)' - (L/R)'; (15), (17) read df alone; (27) */
	res->K_fit = res->slope_net - res->slope_LR;
	res->K_front = res->slope_df - res->slope_LR;
	res->K_27 = res->slope_df * (1 - res->kL_mean) - res->slope_LR;
	res->K_11 = veh_K(v);
	return (0);
}
