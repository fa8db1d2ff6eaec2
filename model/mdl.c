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

/*
 * The characteristic speed by its definition, R(u) = 2 R0 at fixed df,
 * for the laws with no closed form.  R itself jumps from +inf to -inf
 * where the steady yaw rate passes through zero (a law that steers the
 * rear as far as the front, 1 - k = 0), so R - 2 R0 changes sign there
 * without a root.  The search therefore follows the curvature instead:
 *	c(u) = R0 / R(u) - 1/2 = R0 r(u) / u - 1/2,
 * continuous wherever a steady turn exists, zero exactly where the
 * radius is twice R0, and -1/2 (no sign change) at a pole of R.
 */
struct uc_arg {
	const struct veh_params *v;
	const struct law *l;
	double df;
	double R0;	/* very-low-speed radius [m] */
};

/* c(u) from the simulated steady state: 0, or 1 without k, 2 unstable. */
static int
uc_eval(const struct uc_arg *a, double u, double *c)
{
	struct sys sy;
	double k, kL, x[2];
	const char *why;

	*c = NAN;
	if (law_ratio(a->l, a->v, u, a->df, &k, &kL, &why) == -1)
		return (1);
	sys_build(a->v, a->l, u, &sy);
	if (!sys_stable(&sy) || sys_steady(&sy, a->df, k * a->df, x) == -1)
		return (2);
	*c = a->R0 * x[1] / u - 0.5;
	return (0);
}

/* c(u) for the root finder; NAN where there is no steady turn. */
static double
uc_fn(double u, const void *arg)
{
	double c;

	uc_eval(arg, u, &c);
	return (c);
}

/*
 * The next speed of the search after u: UC_STEP on, or sooner a knot of
 * a speed table or the middle between two, so that k, which is monotone
 * between knots, is sampled at least once between any two of them.
 */
#define UC_STEP	0.5	/* [m/s] */

static double
uc_next(const struct law *l, double u)
{
	double n, m;
	int i;

	n = u + UC_STEP;
	if (law_entry_of(l->kind)->points == LAW_PTS_SPEED)
		for (i = 0; i < l->n; i++) {
			if (l->x[i] > u && l->x[i] < n)
				n = l->x[i];
			m = i + 1 < l->n ? (l->x[i] + l->x[i + 1]) / 2 : 0;
			if (m > u && m < n)
				n = m;
		}
	return (fmin(n, MDL_U_SEARCH));
}

/* Characteristic speed for a ratio k that is known when k is speed-free. */
static int
uchar_sys(const struct veh_params *v, const struct law *l, double df,
    double k, struct mdl_opt *o, const char **why)
{
	struct uc_arg a;
	struct mdl_opt uc;
	double K, k0, kL, lo, hi, flo, fhi, root;
	int seen;

	o->value = 0;
	o->none = NULL;
	/* The one closed form a kind has for u_char: zs's, (33). */
	if (l->kind == LAW_ZS && l->kr == 0) {
		/*
		 * (33) u_char = sqrt(g a / (Wf / C'af)).  It is the speed
		 * where (8) with k = k_zs(u) gives twice the radius; above
		 * u_crit (an oversteering car) there is no steady turn to
		 * have that radius.
		 */
		o->value = sqrt(MDL_G * v->a / (veh_Wf(v) / veh_Caf_eff(v)));
		ucrit_sys(v, l, &uc);
		if (uc.none == NULL && o->value >= uc.value) {
			o->value = 0;
			o->none = "(33) lies above u_crit, where there is no "
			    "steady turn: the radius never doubles";
		}
		return (0);
	}
	if (!law_speed_dependent(l) && l->kr == 0) {
		K = veh_K(v);
		if (fabs(1 - k) < 1e-12)
			o->none = "k = 1: no yaw, no turn radius";
		else if (K == 0)
			o->none = "neutral steer (K = 0): the radius does not "
			    "change with speed";
		else if (K < 0)
			o->none = "oversteer (K < 0): the radius shrinks with "
			    "speed and never doubles";
		else
			o->value = sqrt(MDL_G * veh_L(v) / K);	/* (29) */
		return (0);
	}
	if (df == 0) {
		o->none = "no front steer: no turn radius";
		return (0);
	}
	/*
	 * A law whose k has no limit at standstill (the phase law, whose k
	 * is a root of a phase condition at f_eq: below a few m/s there is
	 * usually none, and where there is one at 1 m/s it is no limit)
	 * has no very-low-speed radius to double: none, whatever its
	 * delay, lag or feedback.
	 */
	if (law_entry_of(l->kind)->u_min > 0) {
		o->none = "the phase law's k has no limit at standstill, so "
		    "there is no low-speed radius to double (sweep u --plot "
		    "rgain shows where r/df peaks)";
		return (0);
	}
	/* The definition: R(u) = 2 R(0), R(0) = L / (df (1 - k(0))). */
	if (law_ratio(l, v, 0, df, &k0, &kL, why) == -1) {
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
	lo = MDL_U_MIN;
	seen = 1 << uc_eval(&a, lo, &flo);
	if (flo <= 0) {
		o->none = "the radius is already twice its low-speed value at "
		    "1 m/s";
		return (0);
	}
	/*
	 * Every sign change of c between two neighbouring speeds that both
	 * have a steady turn; the first that is a root (not a jump of the
	 * phase law from one root k to the other) is u_char.  Speeds with
	 * no k, or unstable, are skipped.
	 */
	while (lo < MDL_U_SEARCH) {
		hi = uc_next(l, lo);
		seen |= 1 << uc_eval(&a, hi, &fhi);
		if (isfinite(flo) && isfinite(fhi) && (flo > 0) != (fhi > 0)) {
			root = mdl_root(uc_fn, &a, lo, hi, flo, fhi);
			if (fabs(uc_fn(root, &a)) < 1e-9) {
				o->value = root;
				return (0);
			}
		}
		lo = hi;
		flo = fhi;
	}
	/* seen: bit 0 a steady turn, bit 1 a speed with no k, bit 2 unstable */
	if (seen & 1)
		o->none = "the radius does not double at any stable speed up "
		    "to 150 m/s";
	else if (seen == 4)
		o->none = "unstable at every speed up to 150 m/s: no steady turn";
	else
		o->none = "no steady turn at any speed up to 150 m/s (the law "
		    "has no k or the car is unstable)";
	return (0);
}

/* Characteristic speed: (29), (33) for zero sideslip, else by search. */
int
mdl_uchar(const struct veh_params *v, const struct law *l, double df,
    struct mdl_opt *o, const char **why)
{
	double k, kL;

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

/* The readouts that need k, none for the reason why. */
static void
no_k(struct mdl_readouts *ro, const char *why)
{
	ro->k_none = why;
	ro->k = ro->kL = NAN;
	opt_set(&ro->tstar, 0, why);
	opt_set(&ro->r_ss, 0, why);
	opt_set(&ro->Ay_ss, 0, why);
	opt_set(&ro->beta_ss, 0, why);
	opt_set(&ro->R, 0, why);
	opt_set(&ro->t90_r, 0, why);
	opt_set(&ro->t90_Ay, 0, why);
	ro->fr.r_gain = ro->fr.r_phase = NAN;
	ro->fr.ay_gain = ro->fr.ay_phase = NAN;
	ro->fr.beta_gain = ro->fr.beta_phase = NAN;
	ro->lag_r = ro->lag_Ay = NAN;
}

/*
 * (36) t* = r_ss / m, m = dr/dt at 0+ (37), the first slope of the yaw
 * rate.  It is a time only when that first motion heads for the steady
 * state, r_ss and m of one sign.  Without feedback r_ss = u (1 - k) df /
 * (L + u^2 K / g), whose denominator is positive wherever the car is
 * stable, and m = m_bar (1 - Q k) with m_bar = a C'af df / I (38), so
 * the rule is (1 - k)(1 - Q k) > 0, not 1 - Q k > 0 alone: past k = 1
 * both factors are negative and t* exists (Table 1, k = 1.2: t* =
 * 0.03631 s, r_ss and m both negative), while the oversteering preset
 * with k = 1.1 has 1 - Q k > 0 > 1 - k and its yaw rate starts the wrong
 * way.  A delayed or lagged rear steer does not act at 0+, so there k
 * counts as 0 in m (not in r_ss); yaw-rate feedback adds kr r, which is
 * zero at 0+.  The sign test on r_ss and m covers every case.
 */
static void
tstar(const struct veh_params *v, const struct law *l,
    const struct resp *rp, struct mdl_readouts *ro)
{
	double k0, m;

	k0 = rp->rear == RESP_REAR_WITH_FRONT ? rp->k : 0;
	m = (v->a * ro->Caf_eff - v->b * ro->Car_eff * k0) * rp->df / v->I;
	if (!rp->has_ss)
		opt_set(&ro->tstar, 0, "no steady state: unstable at this speed");
	else if (rp->df == 0)
		opt_set(&ro->tstar, 0, "no front steer");
	else if (rp->xss[1] == 0)
		opt_set(&ro->tstar, 0, "the steady yaw rate is zero");
	else if (m == 0)
		opt_set(&ro->tstar, 0, "1 - Qk = 0: the yaw rate starts with "
		    "zero slope");
	else if (rp->xss[1] / m < 0)
		opt_set(&ro->tstar, 0, l->kr == 0 && k0 == rp->k ?
		    "(1 - k)(1 - Qk) < 0: the first yaw motion is away from "
		    "the steady turn" : "the first yaw motion is away from the "
		    "steady turn (r_ss and dr/dt at 0+ differ in sign)");
	else
		opt_set(&ro->tstar, rp->xss[1] / m, NULL);
}

/*
 * Compute every readout, the phase lags at f_lag: one call per change.
 * Where the law has no k (the phase law at a speed where no k equalises
 * the lags) what depends on k is none and says why; the vehicle's
 * numbers and those of A (stability, eigenvalues, u_crit, u_char) stay.
 */
int
mdl_update_at(const struct veh_params *v, const struct law *l, double u,
    double df, double f_lag, struct mdl_readouts *ro, const char **why)
{
	struct resp rp;
	struct sys sy;
	struct veh_steady st;
	const char *nss, *nok;
	double w, beta[2], r[2], ay[2], k, kL;

	if (!isfinite(f_lag) || f_lag <= 0 || f_lag > 1000) {
		*why = "the phase-lag frequency must be > 0 and at most 1000 Hz";
		return (-1);
	}
	if (law_check_args(v, l, u, df, why) == -1)
		return (-1);
	sys_build(v, l, u, &sy);
	ro->Caf_eff = veh_Caf_eff(v);
	ro->Car_eff = veh_Car_eff(v);
	ro->L = veh_L(v);
	ro->Wf = veh_Wf(v);
	ro->Wr = veh_Wr(v);
	ro->K = veh_K(v);
	ro->Q = veh_Q(v);

	/* A alone: eigenvalues, stability, wn, zeta, the two speeds. */
	sys_eig(&sy, ro->eig_re, ro->eig_im);
	ro->stable = sys_stable(&sy);
	sys_wn_zeta(&sy, &ro->wn, &ro->zeta);
	ro->SM = veh_SM(v);
	ro->f_lag = f_lag;
	ro->fr.f = f_lag;
	k = 0;
	nok = NULL;
	if (law_ratio(l, v, u, df, &k, &kL, &nok) == -1)
		k = 0;
	if (uchar_sys(v, l, df, k, &ro->uchar, why) == -1)
		return (-1);
	ucrit_sys(v, l, &ro->ucrit);
	if (nok != NULL) {
		no_k(ro, nok);
		return (0);
	}

	if (resp_init(&rp, v, l, u, df, why) == -1)
		return (-1);
	ro->k_none = NULL;
	ro->k = rp.k;
	ro->kL = rp.kL;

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
	tstar(v, l, &rp, ro);
	resp_t90(&rp, RESP_R, &ro->t90_r);
	resp_t90(&rp, RESP_AY, &ro->t90_Ay);

	w = 2 * MDL_PI * ro->f_lag;
	freq_sys(&sy, l, rp.k, w, beta, r);
	ay[0] = u * (r[0] - w * beta[1]);
	ay[1] = u * (r[1] + w * beta[0]);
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
	struct sys sy;
	double k, kL;

	if (law_check_args(v, l, u, df, why) == -1)
		return (-1);
	if (law_ratio(l, v, u, df, &k, &kL, why) == -1)
		return (-1);
	sys_build(v, l, u, &sy);
	return (steady_sys(v, l, &sy, k, df, st, why));
}
