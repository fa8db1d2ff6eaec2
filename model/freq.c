/*
 * freq.c -- the frequency response of (7) with the law's rear path at
 * a given frequency, for a vehicle, law and speed (the arithmetic is
 * freq_sys() in sys.c, which the phase law shares).
 */

#include <math.h>

#include "model/model.h"
#include "model/model_int.h"

/* Gain and phase of (7) with the law's rear path, at frequency f [Hz]. */
int
freq_at(const struct veh_params *v, const struct law *l, double u,
    double df, double f, struct freq_point *fp, const char **why)
{
	struct sys sy;
	double k, kL, w, beta[2], r[2], ay[2];

	if (law_check_args(v, l, u, df, why) == -1)
		return (-1);
	if (!isfinite(f) || f <= 0 || f > 1000) {
		*why = "frequency must be > 0 and at most 1000 Hz";
		return (-1);
	}
	if (law_ratio(l, v, u, df, &k, &kL, why) == -1)
		return (-1);
	sys_build(v, l, u, &sy);
	w = 2 * MDL_PI * f;
	freq_sys(&sy, l, k, w, beta, r);
	ay[0] = u * (r[0] - w * beta[1]);
	ay[1] = u * (r[1] + w * beta[0]);
	fp->f = f;
	fp->beta_gain = hypot(beta[0], beta[1]);
	fp->beta_phase = atan2(beta[1], beta[0]);
	fp->r_gain = hypot(r[0], r[1]);
	fp->r_phase = atan2(r[1], r[0]);
	fp->ay_gain = hypot(ay[0], ay[1]);
	fp->ay_phase = atan2(ay[1], ay[0]);
	return (0);
}
