/*
 * law.c -- the rear/front steer laws: the ratio k = delta_r / delta_f
 * and the local ratio k_L = d delta_r / d delta_f (24) of each law, the
 * monotone cubic interpolation of the user tables, their validation, and
 * the phase-lag law, solved on the frequency response of sys.c.
 */

#include <math.h>

#include "model/model.h"
#include "model/model_int.h"

/*
 * The Honda amplitude law, front deg -> rear deg: a teaching curve shaped
 * to the paper's description of its Figure 1 (k about 0.55 at small
 * angles, through zero to counter-phase), with the published Prelude
 * figures at the ends (at most 1.5 deg in phase, 5.3 deg counter-phase at
 * full lock).  It is not measured Honda data.
 */
static const double honda_front[] = {
	0, 1, 2, 3, 4, 6, 8, 10, 12, 16, 20, 25, 30
};
static const double honda_rear[] = {
	0, 0.55, 1.0, 1.3, 1.45, 1.5, 1.2, 0.6, 0, -1.4, -2.8, -4.3, -5.3
};

/*
 * An illustrative speed-sensing curve, u [m/s] -> k: counter-phase at
 * parking speeds, through zero near 10 m/s (about 35 km/h, where the 1988
 * speed-sensing systems are described as changing phase), in phase above.
 * The levels are illustrative, not any maker's data.
 */
static const double speed_u[] = { 2, 10, 20, 30 };
static const double speed_k[] = { -0.3, 0, 0.15, 0.25 };

/* Fill *l with a law of the given kind and its default settings. */
void
law_init(struct law *l, enum law_kind kind)
{
	const struct law_entry *e = law_entry_of(kind);
	int i;

	l->kind = kind;
	l->k = 0;
	l->f_eq = MDL_F_EQ;
	l->n = 0;
	for (i = 0; i < LAW_TABLE_MAX; i++)
		l->x[i] = l->y[i] = 0;
	l->delay = l->lag = l->kr = 0;
	if (e != NULL && e->points == LAW_PTS_STEER) {
		l->n = sizeof(honda_front) / sizeof(honda_front[0]);
		for (i = 0; i < l->n; i++) {
			l->x[i] = honda_front[i] * MDL_DEG;
			l->y[i] = honda_rear[i] * MDL_DEG;
		}
	} else if (e != NULL && e->points == LAW_PTS_SPEED) {
		l->n = sizeof(speed_u) / sizeof(speed_u[0]);
		for (i = 0; i < l->n; i++) {
			l->x[i] = speed_u[i];
			l->y[i] = speed_k[i];
		}
	}
}

/* Check a table: size, finite values, x strictly increasing. */
static int
table_validate(const struct law *l, const char **why)
{
	int i;

	if (l->n < 2 || l->n > LAW_TABLE_MAX) {
		*why = "a table needs 2 to 32 points";
		return (-1);
	}
	for (i = 0; i < l->n; i++) {
		if (!isfinite(l->x[i]) || !isfinite(l->y[i])) {
			*why = "table values must be finite";
			return (-1);
		}
		if (i > 0 && !(l->x[i] > l->x[i - 1])) {
			*why = "table x values must be strictly increasing";
			return (-1);
		}
	}
	return (0);
}

/* Check a steer table: it starts at the origin, angles within 90 deg. */
static int
steer_table_validate(const struct law *l, const char **why)
{
	int i;

	if (table_validate(l, why) == -1)
		return (-1);
	if (l->x[0] != 0 || l->y[0] != 0) {
		*why = "a steer table starts at the origin (0 -> 0): it is odd "
		    "in the front angle";
		return (-1);
	}
	for (i = 0; i < l->n; i++) {
		if (l->x[i] > MDL_PI / 2 || fabs(l->y[i]) > MDL_PI / 2) {
			*why = "steer table angles must be within 90 deg";
			return (-1);
		}
	}
	return (0);
}

/* Check a speed table: speeds >= 0, |k| within LAW_K_MAX. */
static int
speed_table_validate(const struct law *l, const char **why)
{
	int i;

	if (table_validate(l, why) == -1)
		return (-1);
	for (i = 0; i < l->n; i++) {
		if (l->x[i] < 0 || fabs(l->y[i]) > LAW_K_MAX) {
			*why = "a speed table needs speeds >= 0 m/s and |k| <= 10";
			return (-1);
		}
	}
	return (0);
}

/* Check the argument of a law (k, f_eq), by what its row says it takes. */
static int
arg_validate(const struct law *l, enum law_arg arg, const char **why)
{
	switch (arg) {
	case LAW_ARG_NONE:
		break;
	case LAW_ARG_RATIO:
		if (!isfinite(l->k) || fabs(l->k) > LAW_K_MAX) {
			*why = "k must be finite and between -10 and 10";
			return (-1);
		}
		break;
	case LAW_ARG_FREQ:
		if (!isfinite(l->f_eq) || l->f_eq < LAW_F_EQ_MIN ||
		    l->f_eq > LAW_F_EQ_MAX) {
			*why = "f_eq (phase law frequency) must be between 0.01 "
			    "and 20 Hz";
			return (-1);
		}
		break;
	}
	return (0);
}

/* Check a law's settings and table. */
int
law_validate(const struct law *l, const char **why)
{
	const struct law_entry *e;

	if ((e = law_entry_of(l->kind)) == NULL) {
		*why = "unknown steer law";
		return (-1);
	}
	if (arg_validate(l, e->arg, why) == -1)
		return (-1);
	switch (e->points) {
	case LAW_PTS_NONE:
		break;
	case LAW_PTS_SPEED:
		if (speed_table_validate(l, why) == -1)
			return (-1);
		break;
	case LAW_PTS_STEER:
		if (steer_table_validate(l, why) == -1)
			return (-1);
		break;
	}
	if (!isfinite(l->delay) || l->delay < 0 || l->delay > LAW_DELAY_MAX) {
		*why = "delay must be between 0 and 2 s";
		return (-1);
	}
	if (!isfinite(l->lag) || l->lag < 0 || l->lag > LAW_LAG_MAX) {
		*why = "lag must be between 0 and 2 s";
		return (-1);
	}
	if (!isfinite(l->kr) || fabs(l->kr) > LAW_KR_MAX) {
		*why = "kr (yaw-rate feedback) must be between -5 and 5 s";
		return (-1);
	}
	return (0);
}

/* Validate everything a model call takes. */
int
law_check_args(const struct veh_params *v, const struct law *l, double u,
    double df, const char **why)
{
	if (veh_validate(v, why) == -1 || veh_validate_speed(u, why) == -1 ||
	    veh_validate_steer(df, why) == -1 || law_validate(l, why) == -1)
		return (-1);
	return (0);
}

/* Does k depend on speed? */
int
law_speed_dependent(const struct law *l)
{
	const struct law_entry *e = law_entry_of(l->kind);

	return (e != NULL && (e->flags & LAW_F_SPEED) != 0);
}

/* Does the law ever steer the rear wheels? */
int
law_steers_rear(const struct law *l)
{
	const struct law_entry *e = law_entry_of(l->kind);

	return (e == NULL || (e->flags & LAW_F_ZERO) == 0 || l->kr != 0);
}

/* (1) Sano's zero-sideslip ratio at speed u. */
double
law_zs_k(const struct veh_params *v, double u)
{
	double L, u2;

	L = veh_L(v);
	u2 = u * u;
	return ((-v->b + v->M * v->a * u2 / (veh_Car_eff(v) * L)) /
	    (v->a + v->M * v->b * u2 / (veh_Caf_eff(v) * L)));
}

/* Sign of x as -1, 0, 1. */
static int
sgn(double x)
{
	return ((x > 0) - (x < 0));
}

/*
 * The Fritsch-Carlson (PCHIP) slope at knot i of a table; odd says the
 * table continues as an odd function below x[0] = 0.
 */
static double
pchip_slope(const double *x, const double *y, int n, int i, int odd)
{
	double h0, h1, d0, d1, w1, w2, m;

	if (n == 2)
		return ((y[1] - y[0]) / (x[1] - x[0]));
	if (i == 0 && odd)
		return ((y[1] - y[0]) / (x[1] - x[0]));	/* mirror slope equals it */
	if (i == 0 || i == n - 1) {
		/* The one-sided three-point end formula, kept shape-preserving. */
		if (i == 0) {
			h0 = x[1] - x[0];
			h1 = x[2] - x[1];
			d0 = (y[1] - y[0]) / h0;
			d1 = (y[2] - y[1]) / h1;
		} else {
			h0 = x[n - 1] - x[n - 2];
			h1 = x[n - 2] - x[n - 3];
			d0 = (y[n - 1] - y[n - 2]) / h0;
			d1 = (y[n - 2] - y[n - 3]) / h1;
		}
		m = ((2 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
		if (sgn(m) != sgn(d0))
			m = 0;
		else if (sgn(d0) != sgn(d1) && fabs(m) > 3 * fabs(d0))
			m = 3 * d0;
		return (m);
	}
	h0 = x[i] - x[i - 1];
	h1 = x[i + 1] - x[i];
	d0 = (y[i] - y[i - 1]) / h0;
	d1 = (y[i + 1] - y[i]) / h1;
	if (d0 * d1 <= 0)
		return (0);
	w1 = 2 * h1 + h0;
	w2 = h1 + 2 * h0;
	return ((w1 + w2) / (w1 / d0 + w2 / d1));
}

/* The table value and slope at xv, end values held outside. */
static void
pchip_eval(const double *x, const double *y, int n, int odd, double xv,
    double *yv, double *dy)
{
	double h, t, m0, m1;
	int lo, hi, mid;

	if (xv <= x[0]) {
		*yv = y[0];
		*dy = odd && xv == x[0] ? pchip_slope(x, y, n, 0, odd) : 0;
		return;
	}
	if (xv >= x[n - 1]) {
		*yv = y[n - 1];
		*dy = 0;
		return;
	}
	lo = 0;
	hi = n - 1;
	while (hi - lo > 1) {
		mid = (lo + hi) / 2;
		if (x[mid] <= xv)
			lo = mid;
		else
			hi = mid;
	}
	h = x[hi] - x[lo];
	t = (xv - x[lo]) / h;
	m0 = pchip_slope(x, y, n, lo, odd);
	m1 = pchip_slope(x, y, n, hi, odd);
	/* The cubic Hermite basis on [x_lo, x_hi]. */
	*yv = (1 + 2 * t) * (1 - t) * (1 - t) * y[lo] +
	    t * (1 - t) * (1 - t) * h * m0 +
	    t * t * (3 - 2 * t) * y[hi] + t * t * (t - 1) * h * m1;
	*dy = (6 * t * t - 6 * t) * (y[lo] - y[hi]) / h +
	    (3 * t * t - 4 * t + 1) * m0 + (3 * t * t - 2 * t) * m1;
}

/*
 * The phase-lag law at the speed of sy: the k in [LAW_PHASE_KMIN,
 * LAW_PHASE_KMAX] for which r and Ay = u (jw beta + r) have the same
 * phase at f_eq.  Ay / r = u (1 + jw beta / r) is then real and
 * positive: Re(beta conj r) = 0 with Re(Ay conj r) > 0.  beta and r are
 * linear in k, so g(k) = Re(beta conj r) is a quadratic whose roots are
 * found exactly; of two admissible roots the smaller |k| is taken.
 */
static int
law_phase_k(const struct law *l, const struct sys *sy, double *k,
    const char **why)
{
	double w, b0[2], r0[2], b1[2], r1[2], c0, c1, c2, disc, q, root[2];
	double best, bt[2], rt[2], re;
	int i, nroot, found;

	w = 2 * MDL_PI * (l->f_eq > 0 ? l->f_eq : MDL_F_EQ);
	freq_sys(sy, l, 0, w, b0, r0);
	freq_sys(sy, l, 1, w, b1, r1);
	b1[0] -= b0[0];
	b1[1] -= b0[1];
	r1[0] -= r0[0];
	r1[1] -= r0[1];
	c0 = b0[0] * r0[0] + b0[1] * r0[1];
	c1 = b0[0] * r1[0] + b0[1] * r1[1] + b1[0] * r0[0] + b1[1] * r0[1];
	c2 = b1[0] * r1[0] + b1[1] * r1[1];
	nroot = 0;
	if (fabs(c2) <= 1e-14 * (fabs(c1) + fabs(c0))) {
		if (c1 != 0)
			root[nroot++] = -c0 / c1;
	} else {
		disc = c1 * c1 - 4 * c2 * c0;
		if (disc >= 0) {
			q = -(c1 + (c1 >= 0 ? 1 : -1) * sqrt(disc)) / 2;
			root[nroot++] = q / c2;
			if (q != 0)
				root[nroot++] = c0 / q;
		}
	}
	found = 0;
	best = 0;
	for (i = 0; i < nroot; i++) {
		if (!(root[i] >= LAW_PHASE_KMIN && root[i] <= LAW_PHASE_KMAX))
			continue;
		bt[0] = b0[0] + root[i] * b1[0];
		bt[1] = b0[1] + root[i] * b1[1];
		rt[0] = r0[0] + root[i] * r1[0];
		rt[1] = r0[1] + root[i] * r1[1];
		/* Re(Ay conj r) / u = |r|^2 - w Im(beta conj r) */
		re = rt[0] * rt[0] + rt[1] * rt[1] -
		    w * (bt[1] * rt[0] - bt[0] * rt[1]);
		if (!(re > 0))
			continue;
		if (!found || fabs(root[i]) < fabs(best))
			best = root[i];
		found = 1;
	}
	if (!found) {
		*why = "phase law: no k in [-1, 1] makes the phase lags of r "
		    "and Ay equal at f_eq at this speed";
		return (-1);
	}
	*k = best;
	return (0);
}

/* ------------------------------------------- each kind's k(u, df), (24) */

/* front: no rear steer. */
static int
ratio_front(const struct law *l, const struct veh_params *v, double u,
    double df, double *k, double *kL, const char **why)
{
	(void)l, (void)v, (void)u, (void)df, (void)why;
	*k = *kL = 0;
	return (0);
}

/* const: the ratio given. */
static int
ratio_const(const struct law *l, const struct veh_params *v, double u,
    double df, double *k, double *kL, const char **why)
{
	(void)v, (void)u, (void)df, (void)why;
	*k = *kL = l->k;
	return (0);
}

/* zs: (1), zero steady-state sideslip at every speed. */
static int
ratio_zs(const struct law *l, const struct veh_params *v, double u,
    double df, double *k, double *kL, const char **why)
{
	(void)l, (void)df, (void)why;
	*k = *kL = law_zs_k(v, u);
	return (0);
}

/* A speed table: k against u. */
static int
ratio_speed_table(const struct law *l, const struct veh_params *v,
    double u, double df, double *k, double *kL, const char **why)
{
	double slope;

	(void)v, (void)df, (void)why;
	pchip_eval(l->x, l->y, l->n, 0, u, k, &slope);
	*kL = *k;
	return (0);
}

/* A steer table (honda, steer-table): rear against front angle. */
static int
ratio_steer_table(const struct law *l, const struct veh_params *v,
    double u, double df, double *k, double *kL, const char **why)
{
	double rear, slope, a;

	(void)v, (void)u, (void)why;
	/* Odd in df: evaluate at |df| and carry the sign. */
	a = fabs(df);
	if (a < 1e-12) {
		*k = *kL = pchip_slope(l->x, l->y, l->n, 0, 1);
		return (0);
	}
	pchip_eval(l->x, l->y, l->n, 1, a, &rear, &slope);
	*k = rear / a;
	*kL = slope;
	return (0);
}

/* phase: the k of equal phase lags at f_eq, at this speed. */
static int
ratio_phase(const struct law *l, const struct veh_params *v, double u,
    double df, double *k, double *kL, const char **why)
{
	struct sys sy;

	(void)df;
	sys_build(v, l, u, &sy);
	if (law_phase_k(l, &sy, k, why) == -1)
		return (-1);
	*kL = *k;
	return (0);
}

/*
 * The kinds of law.  The Honda curve is a table of rear against front
 * steer like a steer table's, but fixed: not given, shown or saved.
 */
const struct law_entry law_table[] = {
	[LAW_FRONT] = { "front", LAW_FRONT, "",
	    "front steer only: k = 0",
	    LAW_F_ZERO, LAW_ARG_NONE, LAW_PTS_NONE, 0, NULL, ratio_front },
	[LAW_CONST] = { "const", LAW_CONST, "K",
	    "constant ratio k of rear to front steer",
	    0, LAW_ARG_RATIO, LAW_PTS_NONE, 0, NULL, ratio_const },
	[LAW_ZS] = { "zs", LAW_ZS, "",
	    "zero steady-state sideslip at every speed, equation (1)",
	    LAW_F_SPEED, LAW_ARG_NONE, LAW_PTS_NONE, 0, NULL, ratio_zs },
	[LAW_HONDA] = { "honda", LAW_HONDA, "",
	    "Honda's amplitude law: in phase at small steer, counter phase at "
	    "large",
	    LAW_F_STEER, LAW_ARG_NONE, LAW_PTS_STEER, 0,
	    "the Honda curve is a teaching curve shaped to Figure 1, not "
	    "measured data", ratio_steer_table },
	[LAW_PHASE] = { "phase", LAW_PHASE, "[F [Hz]]",
	    "k(u) that makes the phase lags of yaw rate and lateral "
	    "acceleration equal at F Hz",
	    LAW_F_SPEED, LAW_ARG_FREQ, LAW_PTS_NONE, MDL_U_MIN, NULL,
	    ratio_phase },
	[LAW_SPEED_TABLE] = { "speed-table", LAW_SPEED_TABLE,
	    "U1:K1 U2:K2 ...",
	    "k against speed: points of speed [m/s] and ratio, held beyond the "
	    "ends",
	    LAW_F_SPEED | LAW_F_USER, LAW_ARG_NONE, LAW_PTS_SPEED, 0, NULL,
	    ratio_speed_table },
	[LAW_STEER_TABLE] = { "steer-table", LAW_STEER_TABLE,
	    "DF1:DR1 DF2:DR2 ...",
	    "rear against front steer angle [deg], odd in the front angle",
	    LAW_F_STEER | LAW_F_USER, LAW_ARG_NONE, LAW_PTS_STEER, 0, NULL,
	    ratio_steer_table },
	[LAW_NKINDS] = { NULL, LAW_NKINDS, NULL, NULL, 0, LAW_ARG_NONE,
	    LAW_PTS_NONE, 0, NULL, NULL }
};

/* A row for every kind and no more: the array is one longer than that. */
typedef char law_table_size_check[sizeof law_table / sizeof law_table[0] ==
    LAW_NKINDS + 1 ? 1 : -1];

/* The row of a kind, or NULL. */
const struct law_entry *
law_entry_of(enum law_kind kind)
{
	if ((int)kind < 0 || kind >= LAW_NKINDS || law_table[kind].ratio == NULL)
		return (NULL);
	return (&law_table[kind]);
}

/* The ratio k and the local ratio k_L (24) at speed u and front steer df. */
int
law_ratio(const struct law *l, const struct veh_params *v, double u,
    double df, double *k, double *kL, const char **why)
{
	const struct law_entry *e;

	if ((e = law_entry_of(l->kind)) == NULL) {
		*why = "unknown steer law";
		return (-1);
	}
	return (e->ratio(l, v, u, df, k, kL, why));
}
