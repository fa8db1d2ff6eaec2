/*
 * readout.c -- the readout table: what each number means and where the
 * model keeps it.
 */

#include "config.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"

#include "fmt.h"
#include "readout.h"
#include "util.h"

#define OFF(f)	offsetof(struct mdl_readouts, f)

const struct readout readout_table[] = {
	{ "k", "steer ratio", "", "(20)",
	  "The ratio k = delta_r / delta_f of rear to front steer angle that "
	  "the steer law gives at the current speed and front steer. Positive "
	  "k steers the rear wheels the same way as the front (in phase), "
	  "negative k the opposite way (counter phase); front steer only has "
	  "k = 0.",
	  READOUT_KDOUBLE, OFF(k), 1.0 },
	{ "k_L", "local steer ratio", "", "(24)",
	  "The local, incremental ratio k_L = d delta_r / d delta_f: how much "
	  "more rear steer a little more front steer brings. It equals k for "
	  "a law that is linear in the steer angle (front, constant, zero "
	  "sideslip) and differs from k for the Honda law, whose rear angle "
	  "bends over at large front angles. The slope of a constant-speed "
	  "test is divided by 1 - k_L, not 1 - k, (27).",
	  READOUT_KDOUBLE, OFF(kL), 1.0 },
	{ "K", "understeer gradient", "deg/g", "(11)",
	  "The understeer gradient K = Wf/C'af - Wr/C'ar: the extra steer, "
	  "beyond the geometric L/R, needed per g of lateral acceleration "
	  "(10). K > 0 is understeer, K < 0 oversteer, K = 0 neutral steer. "
	  "It is a property of the vehicle alone: rear steer does not change "
	  "K, it changes what the driver must do to get a given turn. With "
	  "the fiala tyre this is the linearised value at Ay = 0; K_local is "
	  "the slope at the current turn.",
	  READOUT_DOUBLE, OFF(K), MDL_DEG_PER_RAD },
	{ "Q", "response-time factor", "", "(42)",
	  "Q = b C'ar / (a C'af) decides how rear steer changes the response "
	  "time (41): with Q > 1 (an understeering car) in-phase rear steer "
	  "slows the yaw response, with Q < 1 it quickens it, and at Q = 1 "
	  "t* does not depend on k. With the fiala tyre it is the linearised "
	  "value at Ay = 0.",
	  READOUT_DOUBLE, OFF(Q), 1.0 },
	{ "SM", "static margin", "", "",
	  "The static margin: how far the neutral-steer point lies behind "
	  "the cg, over the wheelbase L. A side force at the neutral-steer "
	  "point, L C'ar / (C'af + C'ar) behind the front axle, turns the "
	  "car neither way, so SM = (b C'ar - a C'af) / ((C'af + C'ar) L). "
	  "It has K's sign, K = M g SM (C'af + C'ar) / (C'af C'ar): positive "
	  "for an understeering car (the point behind the cg), negative for "
	  "an oversteering one, 0 for neutral steer. Like K it is the "
	  "vehicle's alone: rear steer does not move it.",
	  READOUT_DOUBLE, OFF(SM), 1.0 },
	{ "t*", "response time", "s", "(36)-(41)",
	  "The yaw response time t* = r_ss / m, where m is the slope of the "
	  "yaw rate just after the step (37): the time the yaw rate would "
	  "take to reach steady state if it kept its first rate of rise. "
	  "With rear steer t* = t*_front (1 - k) / (1 - Q k). It has a "
	  "meaning only when the first yaw motion heads for the steady "
	  "state, r_ss and m of one sign: (1 - k)(1 - Q k) > 0 (both factors "
	  "may be negative, as past k = 1). Otherwise the yaw rate starts "
	  "with zero slope or the wrong way and t* is none. A delayed or "
	  "lagged rear steer does not act at the start, so there m is the "
	  "front-steer slope. With the fiala tyre it is the linearised value "
	  "at Ay = 0.",
	  READOUT_OPT, OFF(tstar), 1.0 },
	{ "u_char", "characteristic speed", "m/s", "(29), (33)",
	  "The characteristic speed: the speed at which, for a fixed front "
	  "steer, the turn radius is twice its very-low-speed radius. For a "
	  "law whose k does not depend on speed it is sqrt(g L / K) (29); for "
	  "zero sideslip it is sqrt(g a / (Wf/C'af)) (33), much lower, and "
	  "holds only below u_crit, where there is a steady turn. With a "
	  "speed-free k only an understeering vehicle has one. For speed "
	  "tables and yaw-rate feedback it is the first speed at which the "
	  "radius doubles, searched over the stable speeds where the law has "
	  "a k; a radius that jumps through infinity (where the steady yaw "
	  "rate changes sign) is not a doubling. The phase law has none, "
	  "with or without delay, lag or feedback: its k is a root of a "
	  "phase condition at f_eq that has no limit at standstill, so there "
	  "is no low-speed radius to double. For a speed-free k, u_char is "
	  "also where the yaw-rate gain r_ss/df peaks against speed (the SAE "
	  "definition): sweep u 1 60 60 --plot rgain shows it. With the "
	  "fiala tyre it is the linearised value at Ay = 0.",
	  READOUT_OPT, OFF(uchar), 1.0 },
	{ "u_crit", "critical speed", "m/s", "(35)",
	  "The critical speed sqrt(-g L / K) of an oversteering vehicle (35): "
	  "the steady-state steering sensitivity grows without bound as the "
	  "speed approaches it, and above it the vehicle is unstable. An "
	  "understeering or neutral vehicle has none (with yaw-rate feedback "
	  "the closed-loop limit is used). With the fiala tyre it is the "
	  "linearised value at Ay = 0.",
	  READOUT_OPT, OFF(ucrit), 1.0 },
	{ "r_ss", "steady yaw rate", "deg/s", "(8)",
	  "The steady-state yaw rate after the step: r = u (delta_f - "
	  "delta_r) / (L + K u^2 / g) (8). Zero when k = 1 (the car crabs "
	  "without yawing); none where there is no steady state (above the "
	  "critical speed). With the fiala tyre it is the steady turn of the "
	  "saturating tyres, where each axle carries Wf Ay/g and Wr Ay/g: "
	  "none beyond the front axle's limit (Ay/g would reach mu_f) or the "
	  "rear's (the car spins).",
	  READOUT_OPT, OFF(r_ss), MDL_DEG_PER_RAD },
	{ "Ay_ss", "steady lateral acceleration", "g", "(9)",
	  "The steady-state lateral acceleration u r of (9), in units of g.",
	  READOUT_OPT, OFF(Ay_ss), 1.0 / MDL_G },
	{ "beta_ss", "steady sideslip", "deg", "(7a)",
	  "The steady-state sideslip angle of the centre of gravity, from "
	  "(7a) in steady state. The zero-sideslip law makes it zero at every "
	  "speed; with front steer it changes sign near the speed "
	  "sqrt(b C'ar L / (M a)).",
	  READOUT_OPT, OFF(beta_ss), MDL_DEG_PER_RAD },
	{ "R", "turn radius", "m", "(28)",
	  "The steady turn radius R = u / r_ss, (28).",
	  READOUT_OPT, OFF(R), 1.0 },
	{ "t90_r", "yaw-rate response time", "s", "",
	  "The time the yaw rate takes to first reach 90% of its steady "
	  "value after the step, as in Figures 7 to 9 of the paper. With the "
	  "fiala tyre it stays the linearised value at Ay = 0 (step and "
	  "drive step show the saturating response and its t90).",
	  READOUT_OPT, OFF(t90_r), 1.0 },
	{ "t90_Ay", "lateral-acceleration response time", "s", "",
	  "The time the lateral acceleration takes to first reach 90% of its "
	  "steady value. Zero when the response starts at or above 90%, as "
	  "it does with strong in-phase rear steer: the rear tyres act at "
	  "once (Figures 8b and 9). With the fiala tyre it stays the "
	  "linearised value at Ay = 0 (step shows the saturating response "
	  "and its t90).",
	  READOUT_OPT, OFF(t90_Ay), 1.0 },
	{ "wn", "natural frequency", "rad/s", "(7)",
	  "The undamped natural frequency of the two-degree-of-freedom "
	  "system (7), feedback included: the square root of the product of "
	  "its eigenvalues, det A. It exists wherever det A > 0, for an "
	  "unstable pair too; where a real pole lies at or right of 0 with "
	  "the other left of it (det A <= 0, above u_crit) it is none.",
	  READOUT_OPT, OFF(wn), 1.0 },
	{ "zeta", "damping ratio", "", "(7)",
	  "The damping ratio of (7). Below 1 the free motion oscillates; at "
	  "or above 1 its two modes are real. That alone does not rule out "
	  "overshoot: the yaw rate and Ay have a numerator zero, which can "
	  "make a well-damped step response overshoot (the oversteer preset "
	  "at 4 m/s with law const 0.9: zeta = 1.013, yet r overshoots by "
	  "19.9%). step prints the overshoot itself. zeta = -(tr A / 2) / wn "
	  "where wn exists: below 0 the pair is unstable (between -1 and 0 "
	  "a growing oscillation, as feedback can make it), none where wn "
	  "is none. locus shows it against speed.",
	  READOUT_OPT, OFF(zeta), 1.0 },
	{ "stable", "stable", "", "(7)",
	  "Whether both eigenvalues of (7) lie in the left half plane, so "
	  "that the response settles to a steady state.",
	  READOUT_BOOL, OFF(stable), 1.0 },
	{ "lag_r", "yaw-rate phase lag", "deg", "(7)",
	  "How far the yaw rate lags a sinusoidal front steer at the "
	  "frequency f_lag (a parameter, 1 Hz unless set), once the start "
	  "has died away: minus the phase of r/df, the transfer function of "
	  "(7) with the law's rear path at s = j 2 pi f_lag (freq prints it "
	  "over a band), between -180 and 180 deg. It grows with speed for "
	  "front steer.",
	  READOUT_KDOUBLE, OFF(lag_r), MDL_DEG_PER_RAD },
	{ "lag_Ay", "lateral-acceleration phase lag", "deg", "(7)",
	  "How far the lateral acceleration lags a sinusoidal front steer at "
	  "f_lag: minus the phase of Ay/df. With front steer it is below "
	  "lag_r at low speed and far above it at high speed; the phase law "
	  "(law phase F) chooses k to make the two equal at F, so they agree "
	  "here when f_lag = F. Zero sideslip does not simply make Ay lead: "
	  "at low speed its rear steer is counter-phase and Ay lags (on "
	  "Table 1 at 1 Hz by 12.8, 19.2 and 24.8 deg at 3, 5 and 10 m/s, "
	  "more than with front steer); it leads (a negative lag) only from "
	  "about 22 m/s on.",
	  READOUT_KDOUBLE, OFF(lag_Ay), MDL_DEG_PER_RAD },
	{ "L", "wheelbase", "m", "",
	  "The wheelbase L = a + b.",
	  READOUT_DOUBLE, OFF(L), 1.0 },
	{ "Wf", "front axle load", "N", "",
	  "The static front axle load Wf = M g b / L.",
	  READOUT_DOUBLE, OFF(Wf), 1.0 },
	{ "Wr", "rear axle load", "N", "",
	  "The static rear axle load Wr = M g a / L.",
	  READOUT_DOUBLE, OFF(Wr), 1.0 },
	{ "Caf_eff", "effective front stiffness", "N/rad", "(6a)",
	  "The effective front cornering stiffness C'af = Caf / (1 + Caf Cf), "
	  "lowered by steering compliance (6a).",
	  READOUT_DOUBLE, OFF(Caf_eff), 1.0 },
	{ "Car_eff", "effective rear stiffness", "N/rad", "(6b)",
	  "The effective rear cornering stiffness C'ar = Car / (1 + Car Cr), "
	  "(6b).",
	  READOUT_DOUBLE, OFF(Car_eff), 1.0 },
	{ "K_local", "local understeer gradient", "deg/g", "(10), (11)",
	  "The slope of the handling diagram, d((df - dr) - L/R) / d(Ay/g), "
	  "at the steady turn of the current u and df: the understeer "
	  "gradient the car has there. With the linear tyre it is K at every "
	  "Ay; with the fiala tyre it equals K at Ay = 0 and departs from it "
	  "as an axle nears its limit: it grows without end where the front "
	  "saturates first (limit understeer) and falls through -g L/u^2, "
	  "where the car spins, where the rear does. None where there is no "
	  "steady turn.",
	  READOUT_OPT, OFF(K_local), MDL_DEG_PER_RAD },
	{ "Ay_max", "largest steady lateral acceleration", "g", "",
	  "The largest steady lateral acceleration at this speed with the "
	  "fiala tyre: the top of the stable steady turns from Ay = 0. It is "
	  "min(mu_f, mu_r) when the front axle saturates first (the car "
	  "ploughs wider at the limit), and lower, and lower still at high "
	  "speed, when the rear does: beyond it there is no steady turn and "
	  "the car spins. None for the linear tyre, whose force has no limit "
	  "(lesson 01's sweep reaches 7 g).",
	  READOUT_OPT, OFF(Ay_max), 1.0 / MDL_G },
	{ NULL, NULL, NULL, NULL, NULL, READOUT_DOUBLE, 0, 0.0 }
};

/* Look a readout up by its exact name. */
const struct readout *
readout_find(const char *name)
{
	const struct readout *r;

	for (r = readout_table; r->name != NULL; r++)
		if (strcmp(r->name, name) == 0)
			return (r);
	return (NULL);
}

/* Fetch a readout's value in its display unit, or why it has none. */
int
readout_value(const struct readout *r, const struct session *s, double *v,
    const char **none)
{
	const char *base = (const char *)&s->ro + r->off;
	const struct mdl_opt *o;

	if (!s->ro_ok) {
		*none = s->ro_why != NULL ? s->ro_why : "no readouts";
		return (-1);
	}
	switch (r->type) {
	case READOUT_KDOUBLE:
		if (s->ro.k_none != NULL) {
			*none = s->ro.k_none;
			return (-1);
		}
		*v = *(const double *)base * r->mul;
		break;
	case READOUT_DOUBLE:
		*v = *(const double *)base * r->mul;
		break;
	case READOUT_OPT:
		o = (const struct mdl_opt *)base;
		if (o->none != NULL) {
			*none = o->none;
			return (-1);
		}
		*v = o->value * r->mul;
		break;
	case READOUT_BOOL:
		*v = *(const int *)base != 0;
		break;
	}
	if (!isfinite(*v)) {
		*none = "not a finite number";
		return (-1);
	}
	return (0);
}

/* Format a readout as the show command prints it. */
char *
readout_format(const struct readout *r, const struct session *s)
{
	const char *none;
	double v = 0.0;

	if (readout_value(r, s, &v, &none) != 0)
		return (fmt_none(none));
	if (r->type == READOUT_BOOL)
		return (xstrdup(v != 0.0 ? "yes" : "no"));
	return (fmt_value_sig(v, r->unit));
}
