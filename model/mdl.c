/*
 * mdl.c -- the readouts: everything the simulator shows for one vehicle,
 * law, speed and step in one call (mdl_update, or mdl_update_at for the
 * phase lags at a chosen frequency), and the characteristic
 * and critical speeds (29), (33), (35) with their numeric forms, and the
 * steady turn veh_steady() of a vehicle and law.
 */

#include <math.h>

#include "model/model.h"
#include "model/model_int.h"

/* The speed-dependent radius ratio R(u) / R(0) - 2, for the root finder. */
struct uc_arg {
	const struct veh_params	*v;
	const struct law	*l;
	double			 df;
	double			 R0;	/* very-low-speed radius [m] */
	const char		*why;	/* set when the law fails */
};

/* R(u) / R0 - 2 from the simulated steady state; NAN if none. */
static double
uc_fn(double u, const void *arg)
{
	const struct uc_arg	*a = arg;
	struct sys		 sy;
	double			 k, kL, x[2];
	const char		*why;

	if (law_ratio(a->l, a->v, u, a->df, &k, &kL, &why) == -1)
		return (NAN);
	sys_build(a->v, a->l, u, &sy);
	if (sys_steady(&sy, a->df, k * a->df, x) == -1 || x[1] == 0)
		return (NAN);
	return (u / x[1] / a->R0 - 2);
}

/* Characteristic speed for a ratio k that is known when k is speed-free. */
int
uchar_sys(const struct veh_params *v, const struct law *l, double df,
    double k, struct mdl_opt *o, const char **why)
{
	struct uc_arg	a;
	struct mdl_opt	uc;
	double		K, k0, kL, top, lo, hi, flo, fhi;

	o->value = 0;
	o->none = NULL;
	if (l->kind == LAW_ZS && l->kr == 0) {
		/* (33) u_char = sqrt(g a / (Wf / C'af)) */
		o->value = sqrt(MDL_G * v->a / (veh_Wf(v) / veh_Caf_eff(v)));
		return (0);
	}
	if (!law_speed_dependent(l) && l->kr == 0) {
		K = veh_K(v);
		if (fabs(1 - k) < 1e-12)
			o->none = "k = 1: no yaw, no turn radius";
		else if (K <= 0)
			o->none = "oversteer or neutral (K <= 0): the radius "
			    "never doubles";
		else
			o->value = sqrt(MDL_G * veh_L(v) / K);	/* (29) */
		return (0);
	}
	if (df == 0) {
		o->none = "no front steer: no turn radius";
		return (0);
	}
	/* The definition: R(u) = 2 R(0), R(0) = L / (df (1 - k(0))). */
	if (law_ratio(l, v, l->kind == LAW_PHASE ? MDL_U_MIN : 0, df, &k0, &kL,
	    why) == -1) {
		o->none = "the law has no k at low speed, so no low-speed radius";
		return (0);
	}
	if (fabs(1 - k0) < 1e-12) {
		o->none = "k = 1 at low speed: no turn radius";
		return (0);
	}
	a.v = v;
	a.l = l;
	a.df = df;
	a.R0 = veh_L(v) / (df * (1 - k0));
	ucrit_sys(v, l, &uc);
	top = uc.none == NULL ? fmin(uc.value, MDL_U_SEARCH) : MDL_U_SEARCH;
	lo = MDL_U_MIN;
	flo = uc_fn(lo, &a);
	if (!isfinite(flo)) {
		o->none = "no steady turn at 1 m/s";
		return (0);
	}
	if (flo >= 0) {
		o->none = "the radius is already twice its low-speed value at 1 m/s";
		return (0);
	}
	for (; lo < top; lo = hi, flo = fhi) {
		hi = fmin(lo + 2, top);
		if (hi >= top && uc.none == NULL)
			hi = top * (1 - 1e-9);
		fhi = uc_fn(hi, &a);
		if (!isfinite(fhi))
			break;
		if (fhi >= 0) {
			o->value = mdl_root(uc_fn, &a, lo, hi, flo, fhi);
			return (0);
		}
		if (hi >= top * (1 - 1e-9))
			break;
	}
	o->none = "the radius does not double at any stable speed up to 150 m/s";
	return (0);
}

/* Characteristic speed: (29), (33) for zero sideslip, else by search. */
int
mdl_uchar(const struct veh_params *v, const struct law *l, double df,
    struct mdl_opt *o, const char **why)
{
	double	k, kL;

	if (veh_validate(v, why) == -1 || veh_validate_steer(df, why) == -1 ||
	    law_validate(l, why) == -1)
		return (-1);
	k = kL = 0;
	if (!law_speed_dependent(l) &&
	    law_ratio(l, v, MDL_U_MIN, df, &k, &kL, why) == -1)
		return (-1);
	return (uchar_sys(v, l, df, k, o, why));
}

/* Critical speed: (35), or the closed-loop stability limit with feedback. */
int
mdl_ucrit(const struct veh_params *v, const struct law *l, double df,
    struct mdl_opt *o, const char **why)
{
	(void)df;
	if (veh_validate(v, why) == -1 || law_validate(l, why) == -1)
		return (-1);
	ucrit_sys(v, l, o);
	return (0);
}

/* Set an optional number. */
static void
opt_set(struct mdl_opt *o, double value, const char *none)
{
	o->value = none == NULL ? value : 0;
	o->none = none;
}

/* Compute every readout at the phase-lag frequency MDL_F_EQ. */
int
mdl_update(const struct veh_params *v, const struct law *l, double u,
    double df, struct mdl_readouts *ro, const char **why)
{
	return (mdl_update_at(v, l, u, df, MDL_F_EQ, ro, why));
}

/* Compute every readout, the phase lags at f_lag: one call per change. */
int
mdl_update_at(const struct veh_params *v, const struct law *l, double u,
    double df, double f_lag, struct mdl_readouts *ro, const char **why)
{
	struct resp		rp;
	struct sys		sy;
	struct veh_steady	st;
	const char		*nss;
	double			w, beta[2], r[2], ay[2], m, k0;

	if (!isfinite(f_lag) || f_lag <= 0 || f_lag > 1000) {
		*why = "the phase-lag frequency must be > 0 and at most 1000 Hz";
		return (-1);
	}
	if (resp_init(&rp, v, l, u, df, why) == -1)
		return (-1);
	sys_build(v, l, u, &sy);
	ro->k = rp.k;
	ro->kL = rp.kL;
	ro->Caf_eff = veh_Caf_eff(v);
	ro->Car_eff = veh_Car_eff(v);
	ro->L = veh_L(v);
	ro->Wf = veh_Wf(v);
	ro->Wr = veh_Wr(v);
	ro->K = veh_K(v);
	ro->Q = veh_Q(v);

	/* Steady state: (8), (9), (28), closed loop with feedback. */
	if (steady_sys(v, l, &sy, rp.k, df, &st, &nss) == -1) {
		opt_set(&ro->R, 0, nss);
		if (rp.has_ss) {
			/* straight ahead or k = 1: the numbers exist, the radius does not */
			opt_set(&ro->r_ss, rp.xss[1], NULL);
			opt_set(&ro->Ay_ss, u * rp.xss[1], NULL);
			opt_set(&ro->beta_ss, rp.xss[0], NULL);
		} else {
			opt_set(&ro->r_ss, 0, nss);
			opt_set(&ro->Ay_ss, 0, nss);
			opt_set(&ro->beta_ss, 0, nss);
		}
	} else {
		opt_set(&ro->r_ss, st.r, NULL);
		opt_set(&ro->Ay_ss, st.Ay, NULL);
		opt_set(&ro->beta_ss, st.beta, NULL);
		opt_set(&ro->R, st.R, NULL);
	}

	/*
	 * (36) t* = r_ss / m, m = dr/dt at 0+ (37): a delayed or lagged rear
	 * steer does not act at 0+, so there k counts as 0 in 1 - Q k.
	 */
	k0 = rp.rear == RESP_REAR_WITH_FRONT ? rp.k : 0;
	if (!rp.has_ss)
		opt_set(&ro->tstar, 0, "no steady state: unstable at this speed");
	else if (df == 0)
		opt_set(&ro->tstar, 0, "no front steer");
	else if (1 - ro->Q * k0 <= 0)
		opt_set(&ro->tstar, 0, "1 - Qk <= 0: the first yaw motion is "
		    "zero or reversed");
	else if (rp.xss[1] == 0)
		opt_set(&ro->tstar, 0, "the steady yaw rate is zero");
	else {
		m = (v->a * ro->Caf_eff * df - v->b * ro->Car_eff * k0 * df) / v->I;
		opt_set(&ro->tstar, rp.xss[1] / m, NULL);
	}

	if (uchar_sys(v, l, df, rp.k, &ro->uchar, why) == -1)
		return (-1);
	ucrit_sys(v, l, &ro->ucrit);

	resp_t90(&rp, RESP_R, &ro->t90_r);
	resp_t90(&rp, RESP_AY, &ro->t90_Ay);

	ro->eig_re[0] = rp.lre[0];
	ro->eig_re[1] = rp.lre[1];
	ro->eig_im[0] = rp.lim[0];
	ro->eig_im[1] = rp.lim[1];
	ro->stable = rp.stable;
	if (rp.stable) {
		opt_set(&ro->wn, sqrt(rp.det), NULL);
		opt_set(&ro->zeta, -rp.s / sqrt(rp.det), NULL);
	} else {
		opt_set(&ro->wn, 0, "unstable: no natural frequency");
		opt_set(&ro->zeta, 0, "unstable: no damping ratio");
	}

	ro->f_lag = f_lag;
	w = 2 * MDL_PI * ro->f_lag;
	freq_sys(&sy, l, rp.k, w, beta, r);
	ay[0] = u * (r[0] - w * beta[1]);
	ay[1] = u * (r[1] + w * beta[0]);
	ro->fr.f = ro->f_lag;
	ro->fr.beta_gain = hypot(beta[0], beta[1]);
	ro->fr.beta_phase = atan2(beta[1], beta[0]);
	ro->fr.r_gain = hypot(r[0], r[1]);
	ro->fr.r_phase = atan2(r[1], r[0]);
	ro->fr.ay_gain = hypot(ay[0], ay[1]);
	ro->fr.ay_phase = atan2(ay[1], ay[0]);
	ro->lag_r = -ro->fr.r_phase;
	ro->lag_Ay = -ro->fr.ay_phase;
	return (0);
}

/* Closed-form steady turn for steer df at speed u, (8), (9), (28). */
int
veh_steady(const struct veh_params *v, const struct law *l, double u,
    double df, struct veh_steady *st, const char **why)
{
	struct sys	sy;
	double		k, kL;

	if (law_check_args(v, l, u, df, why) == -1)
		return (-1);
	if (law_ratio(l, v, u, df, &k, &kL, why) == -1)
		return (-1);
	sys_build(v, l, u, &sy);
	return (steady_sys(v, l, &sy, k, df, st, why));
}
