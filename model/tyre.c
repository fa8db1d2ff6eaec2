/*
 * tyre.c -- the saturating tyre beside the paper's linear one: Fiala's
 * brush force, an axle's slip angle with compliance (implicit once the
 * force saturates), and the steady state it gives: Pacejka's handling
 * diagram, its local slope, the largest steady lateral acceleration
 * and the steady turn at a given steer.
 *
 * The steady state needs no integration: with beta' = r' = 0 each axle
 * carries its static share of the lateral force, so Ay fixes both
 * forces, the forces fix the slip angles (the Fiala force inverts in
 * closed form), and the slip angles fix the steer, (df - dr) - L/R = H.
 */

#include <math.h>

#include "model/model.h"
#include "model/model_int.h"

#define AY_SCAN	256	/* steps of the scan for the stable branch */

/* The paper's tyre. */
void
tyre_init(struct tyre *ty)
{
	ty->kind = TYRE_LINEAR;
	ty->mu_f = ty->mu_r = 1.0;
}

/* Check a tyre's settings. */
int
tyre_validate(const struct tyre *ty, const char **why)
{
	if (ty->kind != TYRE_LINEAR && ty->kind != TYRE_FIALA) {
		*why = "tyre must be linear or fiala";
		return (-1);
	}
	if (!isfinite(ty->mu_f) || ty->mu_f < TYRE_MU_MIN ||
	    ty->mu_f > TYRE_MU_MAX) {
		*why = "mu_f (front friction) must be between 0.1 and 2";
		return (-1);
	}
	if (!isfinite(ty->mu_r) || ty->mu_r < TYRE_MU_MIN ||
	    ty->mu_r > TYRE_MU_MAX) {
		*why = "mu_r (rear friction) must be between 0.1 and 2";
		return (-1);
	}
	return (0);
}

/* Fiala's force. */
double
tyre_fiala(double C, double W, double mu, double al)
{
	double muw, a;

	muw = mu * W;
	a = fabs(al);
	if (a >= 3 * muw / C)
		return (al > 0 ? -muw : muw);
	return (-C * al + C * C * al * a / (3 * muw) -
	    C * C * C * al * al * al / (27 * muw * muw));
}

/* Its slope. */
double
tyre_fiala_slope(double C, double W, double mu, double al)
{
	double muw, a;

	muw = mu * W;
	a = fabs(al);
	if (a >= 3 * muw / C)
		return (0);
	return (-C + 2 * C * C * a / (3 * muw) -
	    C * C * C * al * al / (9 * muw * muw));
}

/* One axle's constants. */
struct axle {
	double C;	/* the tyre's stiffness [N/rad] */
	double W;	/* static load [N] */
	double mu;	/* [-] */
	double cc;	/* compliance [rad/N] */
	int fiala;
};

static void
axle_get(const struct veh_params *v, const struct tyre *ty, int rear,
    struct axle *ax)
{
	ax->C = rear ? v->Car : v->Caf;
	ax->W = rear ? veh_Wr(v) : veh_Wf(v);
	ax->mu = rear ? ty->mu_r : ty->mu_f;
	ax->cc = rear ? v->Cr : v->Cf;
	ax->fiala = ty->kind == TYRE_FIALA;
}

/* The slip angle alpha = x + cc Fy(alpha), and its force. */
static double
axle_slip(const struct axle *ax, double x, double *fy)
{
	double al, lo, hi, g, dg, step, f;
	int i;

	/* (4) with (2): alpha (1 + C cc) = x, the linear solution */
	al = x / (1 + ax->C * ax->cc);
	if (!ax->fiala) {
		*fy = -ax->C * al;
		return (al);
	}
	if (ax->cc == 0) {
		*fy = tyre_fiala(ax->C, ax->W, ax->mu, x);
		return (x);
	}
	/* |Fy| <= mu W brackets the root; g rises with slope >= 1 */
	lo = x - ax->cc * ax->mu * ax->W;
	hi = x + ax->cc * ax->mu * ax->W;
	for (i = 0; i < 200; i++) {
		f = tyre_fiala(ax->C, ax->W, ax->mu, al);
		g = al - ax->cc * f - x;
		if (g > 0)
			hi = al;
		else if (g < 0)
			lo = al;
		else
			break;
		dg = 1 - ax->cc * tyre_fiala_slope(ax->C, ax->W, ax->mu, al);
		step = g / dg;
		if (!(al - step > lo && al - step < hi))
			step = al - (lo + hi) / 2;
		al -= step;
		/* the error after a Newton step is far below the step */
		if (fabs(step) <= 1e-13 || hi - lo <= 1e-12)
			break;
	}
	*fy = tyre_fiala(ax->C, ax->W, ax->mu, al);
	return (al);
}

/* One axle's slip angle and force. */
void
tyre_axle(const struct veh_params *v, const struct tyre *ty, int rear,
    double x, double *alpha, double *Fy, int *sat)
{
	struct axle ax;
	double fy, al;

	axle_get(v, ty, rear, &ax);
	al = axle_slip(&ax, x, &fy);
	if (alpha != NULL)
		*alpha = al;
	if (Fy != NULL)
		*Fy = fy;
	if (sat != NULL)
		*sat = ax.fiala && fabs(al) >= 3 * ax.mu * ax.W / ax.C;
}

/* The tyres at one instant on a tyre model, and which axles slide. */
int
tyre_tyres(const struct veh_params *v, const struct tyre *ty, double u,
    double beta, double r, double df, double dr, struct veh_tyres *t,
    int *sat_f, int *sat_r, const char **why)
{
	double al;

	if (sat_f != NULL)
		*sat_f = 0;
	if (sat_r != NULL)
		*sat_r = 0;
	if (tyre_validate(ty, why) == -1)
		return (-1);
	if (ty->kind != TYRE_FIALA)
		return (veh_tyres(v, u, beta, r, df, dr, t, why));
	if (veh_validate(v, why) == -1 || veh_validate_speed(u, why) == -1)
		return (-1);
	if (!isfinite(beta) || !isfinite(r) || !isfinite(df) ||
	    !isfinite(dr)) {
		*why = "the state must be finite";
		return (-1);
	}
	t->vf = beta + v->a * r / u;
	t->vr = beta - v->b * r / u;
	/* (3) with (4): alpha = v - w, the wheel turned back by C Fy */
	tyre_axle(v, ty, 0, t->vf - df, &al, &t->Fyf, sat_f);
	t->af = -al;
	t->wf = df - v->Cf * t->Fyf;
	tyre_axle(v, ty, 1, t->vr - dr, &al, &t->Fyr, sat_r);
	t->ar = -al;
	t->wr = dr - v->Cr * t->Fyr;
	return (0);
}

/*
 * The slip angle that carries force fy (|fy| < mu W), and the local
 * stiffness -dFy/dalpha there.  1 - (1 - f)^(1/3) is taken as
 * -expm1(log1p(-f) / 3), exact to rounding even for tiny f.
 */
static double
axle_inverse(const struct axle *ax, double fy, double *cl)
{
	double f, s, asl, al;

	if (!ax->fiala) {
		*cl = ax->C;
		return (-fy / ax->C);
	}
	f = fabs(fy) / (ax->mu * ax->W);
	asl = 3 * ax->mu * ax->W / ax->C;
	s = -expm1(log1p(-f) / 3);
	al = fy > 0 ? -asl * s : asl * s;
	/* dFy/dalpha = -C (1 - |alpha|/alpha_sl)^2 = -C (1 - f)^(2/3) */
	*cl = ax->C * exp(log1p(-f) * 2 / 3);
	return (al);
}

/* The handling diagram at Ay/g = ay_g. */
int
tyre_handling(const struct veh_params *v, const struct tyre *ty,
    double ay_g, struct tyre_point *pt, const char **why)
{
	struct axle f, r;
	double cf, cr;

	if (veh_validate(v, why) == -1 || tyre_validate(ty, why) == -1)
		return (-1);
	if (!isfinite(ay_g)) {
		*why = "Ay/g must be finite";
		return (-1);
	}
	axle_get(v, ty, 0, &f);
	axle_get(v, ty, 1, &r);
	if (f.fiala && fabs(ay_g) >= ty->mu_f) {
		*why = "beyond the front axle's limit: Ay/g >= mu_f";
		return (-1);
	}
	if (r.fiala && fabs(ay_g) >= ty->mu_r) {
		*why = "beyond the rear axle's limit: Ay/g >= mu_r";
		return (-1);
	}
	pt->ay_g = ay_g;
	pt->Fyf = f.W * ay_g;
	pt->Fyr = r.W * ay_g;
	pt->af = axle_inverse(&f, pt->Fyf, &cf);
	pt->ar = axle_inverse(&r, pt->Fyr, &cr);
	pt->H = pt->ar - pt->af + f.cc * pt->Fyf - r.cc * pt->Fyr;
	/* d alpha / d(Ay/g) = -W / C_local */
	pt->K_local = f.W * (1 / cf + f.cc) - r.W * (1 / cr + r.cc);
	return (0);
}

/* Which axle saturates first. */
int
tyre_limit(const struct veh_params *v, const struct tyre *ty)
{
	double d;

	if (ty->kind != TYRE_FIALA)
		return (0);
	if (ty->mu_f != ty->mu_r)
		return (ty->mu_f < ty->mu_r ? 1 : -1);
	/* both reach mu together: W / C_local ~ (W / C) (1 - f)^(-2/3) */
	d = veh_Wf(v) / v->Caf - veh_Wr(v) / v->Car;
	return (d > 0 ? 1 : d < 0 ? -1 : 0);
}

/* The top of the range of Ay/g where steady states exist. */
static double
ay_top(const struct tyre *ty)
{
	return (fmin(ty->mu_f, ty->mu_r));
}

/* |K_local - K| - 0.1 |K| at Ay/g = y, for the root finder. */
struct lin_arg {
	const struct veh_params *v;
	const struct tyre *ty;
	double K;
};

static double
lin_fn(double y, const void *p)
{
	const struct lin_arg *la = p;
	struct tyre_point pt;
	const char *why;

	if (tyre_handling(la->v, la->ty, y, &pt, &why) == -1)
		return (HUGE_VAL);
	return (fabs(pt.K_local - la->K) - 0.1 * fabs(la->K));
}

/* Where the linear K stops describing the car. */
int
tyre_linear_range(const struct veh_params *v, const struct tyre *ty,
    struct mdl_opt *o, const char **why)
{
	struct lin_arg la;
	double top, y0, y1, f0, f1;
	int i;

	if (veh_validate(v, why) == -1 || tyre_validate(ty, why) == -1)
		return (-1);
	o->value = NAN;
	o->none = NULL;
	if (ty->kind != TYRE_FIALA) {
		o->none = "linear tyre: K holds at every Ay";
		return (0);
	}
	la.v = v;
	la.ty = ty;
	la.K = veh_K(v);
	if (la.K == 0) {
		o->none = "K = 0: no 10% of it to stay within";
		return (0);
	}
	top = ay_top(ty);
	y0 = 0;
	f0 = lin_fn(0, &la);
	for (i = 1; i <= AY_SCAN; i++) {
		y1 = top * i / AY_SCAN;
		/* the end itself has K_local infinite: approach it */
		if (i == AY_SCAN)
			y1 = top * (1 - 1e-12);
		f1 = lin_fn(y1, &la);
		if (f1 >= 0) {
			o->value = mdl_root(lin_fn, &la, y0, y1, f0, f1);
			return (0);
		}
		y0 = y1;
		f0 = f1;
	}
	o->value = top;
	return (0);
}

/* The speed term of F: L/u^2 + kr/u [rad per m/s^2]. */
static double
speed_term(const struct veh_params *v, const struct law *l, double u)
{
	return (veh_L(v) / (u * u) + l->kr / u);
}

/* F(Ay) = H(Ay) + c Ay and its slope at Ay/g = y. */
struct f_arg {
	const struct veh_params *v;
	const struct tyre *ty;
	double c;	/* speed term [rad per m/s^2] */
	double rhs;	/* for the root: F - rhs */
	int slope;	/* the root of the slope, not of F - rhs */
};

static double
f_fn(double y, const void *p)
{
	const struct f_arg *fa = p;
	struct tyre_point pt;
	const char *why;

	if (tyre_handling(fa->v, fa->ty, y, &pt, &why) == -1)
		return (fa->slope ? -HUGE_VAL : HUGE_VAL);
	if (fa->slope)
		return (pt.K_local + fa->c * MDL_G);
	return (pt.H + fa->c * MDL_G * y - fa->rhs);
}

/*
 * The top of the stable branch, Ay/g in (0, top]: where F' first falls
 * to zero, or top.  *spin is set if F' does (the rear goes first).
 * Fails if F' <= 0 at Ay = 0 already: unstable straight running.
 */
static int
branch_top(const struct veh_params *v, const struct tyre *ty,
    const struct law *l, double u, double *ymax, int *spin)
{
	struct f_arg fa;
	double top, y0, y1, s0, s1;
	int i;

	fa.v = v;
	fa.ty = ty;
	fa.c = speed_term(v, l, u);
	fa.rhs = 0;
	fa.slope = 1;
	top = ay_top(ty);
	y0 = 0;
	s0 = f_fn(0, &fa);
	*spin = 0;
	if (!(s0 > 0))
		return (-1);
	for (i = 1; i <= AY_SCAN; i++) {
		y1 = i == AY_SCAN ? top * (1 - 1e-12) : top * i / AY_SCAN;
		s1 = f_fn(y1, &fa);
		if (s1 <= 0) {
			*ymax = mdl_root(f_fn, &fa, y0, y1, s0, s1);
			*spin = 1;
			return (0);
		}
		y0 = y1;
		s0 = s1;
	}
	*ymax = top;
	return (0);
}

/* Is the linearised car stable at this steady state (local stiffnesses)? */
static int
steady_stable(const struct veh_params *v, const struct law *l, double u,
    const struct tyre_point *pt, const struct tyre *ty)
{
	struct axle f, r;
	double cf, cr, a11, a12, a21, a22;

	axle_get(v, ty, 0, &f);
	axle_get(v, ty, 1, &r);
	axle_inverse(&f, pt->Fyf, &cf);
	axle_inverse(&r, pt->Fyr, &cr);
	/* the local effective stiffnesses, as (6) */
	cf = cf / (1 + cf * f.cc);
	cr = cr / (1 + cr * r.cc);
	/* (7) with them, dr = ... + kr r */
	a11 = -(cf + cr) / (v->M * u);
	a12 = -1 - (v->a * cf - v->b * cr) / (v->M * u * u) +
	    cr * l->kr / (v->M * u);
	a21 = -(v->a * cf - v->b * cr) / v->I;
	a22 = -(v->a * v->a * cf + v->b * v->b * cr) / (v->I * u) -
	    v->b * cr * l->kr / v->I;
	return (a11 + a22 < 0 && a11 * a22 - a12 * a21 > 0);
}

/* The largest steady lateral acceleration at speed u. */
int
tyre_Ay_max(const struct veh_params *v, const struct tyre *ty,
    const struct law *l, double u, struct mdl_opt *o, const char **why)
{
	double y;
	int spin;

	if (veh_validate(v, why) == -1 || tyre_validate(ty, why) == -1 ||
	    veh_validate_speed(u, why) == -1 || law_validate(l, why) == -1)
		return (-1);
	o->value = NAN;
	o->none = NULL;
	if (ty->kind != TYRE_FIALA)
		o->none = "linear tyre: no limit";
	else if (branch_top(v, ty, l, u, &y, &spin) == -1)
		o->none = "unstable at this speed: no steady turn";
	else
		o->value = y;
	return (0);
}

/* The steady turn for steer df at speed u. */
int
tyre_steady(const struct veh_params *v, const struct tyre *ty,
    const struct law *l, double u, double df, struct veh_steady *st,
    double *K_local, const char **why)
{
	struct f_arg fa;
	struct tyre_point pt;
	struct sys sy;
	double k, kL, rhs, ymax, y, f0, f1;
	int spin;

	if (law_check_args(v, l, u, df, why) == -1 ||
	    tyre_validate(ty, why) == -1 ||
	    law_ratio(l, v, u, df, &k, &kL, why) == -1)
		return (-1);
	if (ty->kind != TYRE_FIALA) {
		/* veh_steady(), which is mdl.c's */
		sys_build(v, l, u, &sy);
		if (steady_sys(v, l, &sy, k, df, st, why) == -1)
			return (-1);
		if (K_local != NULL)
			*K_local = veh_K(v);
		return (0);
	}
	if (df == 0) {
		*why = "no front steer: the car runs straight, no turn";
		return (-1);
	}
	if (fabs(1 - k) < 1e-12) {
		*why = "k = 1: rear steer equals front steer, the car crabs "
		    "sideways without yawing (no steady turn)";
		return (-1);
	}
	if (branch_top(v, ty, l, u, &ymax, &spin) == -1) {
		*why = l->kr == 0 ? "unstable at this speed (at or above "
		    "u_crit): no steady turn" : "the closed loop is unstable "
		    "at this speed: no steady turn";
		return (-1);
	}
	/* F is odd: solve for |Ay| */
	rhs = df * (1 - k);
	fa.v = v;
	fa.ty = ty;
	fa.c = speed_term(v, l, u);
	fa.rhs = fabs(rhs);
	fa.slope = 0;
	f0 = -fa.rhs;
	f1 = f_fn(spin ? ymax : ymax * (1 - 1e-12), &fa);
	if (!(f1 > 0)) {
		/* F' turns down only as the rear's local stiffness fades */
		if (spin)
			*why = "beyond the rear axle's limit: no steady "
			    "turn, the car spins";
		else
			*why = "beyond the front axle's limit: the front "
			    "slides, no steady turn below Ay/g = mu_f";
		return (-1);
	}
	y = mdl_root(f_fn, &fa, 0, spin ? ymax : ymax * (1 - 1e-12), f0, f1);
	if (rhs < 0)
		y = -y;
	if (tyre_handling(v, ty, y, &pt, why) == -1)
		return (-1);
	if (!steady_stable(v, l, u, &pt, ty)) {
		*why = "the closed loop is unstable at this speed: no steady "
		    "turn";
		return (-1);
	}
	st->k = k;
	st->Ay = y * MDL_G;
	st->r = st->Ay / u;
	st->dr = k * df + l->kr * st->r;
	/* (3b) with (4b): alpha_r = beta - b r/u - dr + C_r Fyr */
	st->beta = pt.ar + v->b * st->r / u + st->dr - v->Cr * pt.Fyr;
	if (st->r == 0) {
		*why = "no steady yaw: the car does not turn";
		return (-1);
	}
	st->R = u / st->r;
	if (K_local != NULL)
		*K_local = pt.K_local;
	return (0);
}

/* Set an optional readout. */
static void
opt_set(struct mdl_opt *o, double v, const char *none)
{
	o->value = none == NULL ? v : NAN;
	o->none = none;
}

/* The readouts that depend on the tyre. */
int
tyre_readouts(const struct veh_params *v, const struct tyre *ty,
    const struct law *l, double u, double df, struct mdl_readouts *ro,
    const char **why)
{
	struct veh_steady st;
	struct mdl_opt am;
	const char *none;
	double Kl;

	if (tyre_validate(ty, why) == -1 ||
	    tyre_Ay_max(v, ty, l, u, &am, why) == -1)
		return (-1);
	opt_set(&ro->Ay_max, am.value * MDL_G, am.none);
	if (ty->kind != TYRE_FIALA) {
		opt_set(&ro->K_local, ro->K, NULL);
		return (0);
	}
	none = ro->k_none;
	if (none == NULL && tyre_steady(v, ty, l, u, df, &st, &Kl,
	    &none) == -1 && none == NULL)
		none = "no steady turn";
	opt_set(&ro->r_ss, st.r, none);
	opt_set(&ro->Ay_ss, st.Ay, none);
	opt_set(&ro->beta_ss, st.beta, none);
	opt_set(&ro->R, st.R, none);
	opt_set(&ro->K_local, Kl, none);
	return (0);
}

/* df (1 - k(df)) - c, for the root finder of tyre_front_steer(). */
struct fs_arg {
	const struct veh_params *v;
	const struct law *l;
	double u, c;
};

static double
fs_fn(double df, const void *p)
{
	const struct fs_arg *fa = p;
	double k, kL;
	const char *why;

	if (law_ratio(fa->l, fa->v, fa->u, df, &k, &kL, &why) == -1)
		return (NAN);
	return (df * (1 - k) - fa->c);
}

/* The front steer of the steady turn at Ay/g = ay_g. */
int
tyre_front_steer(const struct veh_params *v, const struct tyre *ty,
    const struct law *l, double u, double ay_g, double *df,
    const char **why)
{
	struct tyre_point pt;
	struct fs_arg fa;
	double a, b, fa0, fb;
	int i;

	if (law_check_args(v, l, u, 0, why) == -1 ||
	    tyre_handling(v, ty, ay_g, &pt, why) == -1)
		return (-1);
	fa.v = v;
	fa.l = l;
	fa.u = u;
	/* (df - dr) - L/R = H with dr = k df + kr r, r = Ay / u */
	fa.c = pt.H + (veh_L(v) / (u * u) + l->kr / u) * ay_g * MDL_G;
	if (fa.c == 0) {
		*df = 0;
		return (0);
	}
	/* the first change of sign from 0 towards the sign of c */
	a = 0;
	fa0 = -fa.c;
	for (i = 1; i <= AY_SCAN; i++) {
		b = (fa.c > 0 ? MDL_DF_MAX : -MDL_DF_MAX) * i / AY_SCAN;
		fb = fs_fn(b, &fa);
		if (isnan(fb)) {
			*why = "the law has no k at this speed";
			return (-1);
		}
		if ((fb > 0) != (fa0 > 0) || fb == 0) {
			*df = mdl_root(fs_fn, &fa, a, b, fa0, fb);
			return (0);
		}
		a = b;
		fa0 = fb;
	}
	*why = "no front steer within 45 deg gives this turn under the law";
	return (-1);
}
