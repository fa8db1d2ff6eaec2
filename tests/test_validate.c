/*
 * test_validate.c -- unit tests of the model library's refusals: every
 * vehicle and law validation failure, each with its own reason, every
 * entry point refusing bad input and saying why, and the presets (each
 * valid, described and sourced; table1 is Table 1).
 */

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "model/model.h"
#include "tests/fixture.h"
#include "tests/tap.h"

/* Every vehicle validation failure, each with its own reason. */
static void
test_validation(void)
{
	static const char *seen[64];
	struct veh_params v;
	const char *why;
	double bad[3] = { 0, -1, NAN };
	double *f[8];
	const char *names[8] = { "M", "a", "b", "I", "Caf", "Car",
				    "Cf", "Cr" };
	int i, j, nseen, fails, distinct;

	nseen = 0;
	tap_ok(veh_validate(&T1, &why) == 0, "Table 1 is valid");
	for (i = 0; i < 8; i++) {
		v = T1;
		f[0] = &v.M;
		f[1] = &v.a;
		f[2] = &v.b;
		f[3] = &v.I;
		f[4] = &v.Caf;
		f[5] = &v.Car;
		f[6] = &v.Cf;
		f[7] = &v.Cr;
		for (j = 0; j < 3; j++) {
			if (i >= 6 && j == 0)
				continue;	/* compliance may be 0 */
			*f[i] = bad[j];
			why = NULL;
			fails = veh_validate(&v, &why) == -1;
			tap_ok(fails && why != NULL &&
			    strncmp(why, names[i], strlen(names[i])) == 0,
			    "%s = %g refused: %s", names[i], bad[j],
			    why ? why : "(no reason)");
			if (fails && why != NULL && j == 1)
				seen[nseen++] = why;
		}
		*f[i] = INFINITY;
		REFUSED(veh_validate(&v, &why), "%s = inf refused", names[i]);
	}
	distinct = 1;
	for (i = 0; i < nseen; i++)
		for (j = 0; j < i; j++)
			distinct &= strcmp(seen[i], seen[j]) != 0;
	tap_ok(distinct && nseen == 8, "each parameter has its own reason");
	v = T1;
	v.Cf = 0;
	tap_ok(veh_validate(&v, &why) == 0, "Cf = 0 allowed");
	i = veh_validate_speed(0.5, &why);
	tap_ok(i == -1 && strstr(why, "1 m/s") != NULL, "u = 0.5 refused: %s",
	    why);
	REFUSED(veh_validate_speed(NAN, &why), "u = NaN refused");
	REFUSED(veh_validate_speed(INFINITY, &why), "u = inf refused");
	tap_ok(veh_validate_speed(MDL_U_MIN, &why) == 0, "u = 1 m/s allowed");
	REFUSED(veh_validate_steer(NAN, &why), "df = NaN refused");
	REFUSED(veh_validate_steer(50 * MDL_DEG, &why), "df = 50 deg refused");
	tap_ok(veh_validate_steer(-45 * MDL_DEG, &why) == 0,
	    "df = -45 deg allowed");
}

/* Every law validation failure. */
static void
test_law_validation(void)
{
	struct law l;
	const char *why;

	l = mklaw(LAW_CONST, NAN);
	REFUSED(law_validate(&l, &why), "k = NaN refused: %s", why);
	l.k = 11;
	REFUSED(law_validate(&l, &why), "k = 11 refused: %s", why);
	l = mklaw(LAW_HONDA, 0);
	l.n = 1;
	REFUSED(law_validate(&l, &why), "a 1-point table refused: %s", why);
	l.n = 33;
	REFUSED(law_validate(&l, &why), "a 33-point table refused");
	l = mklaw(LAW_STEER_TABLE, 0);
	l.x[3] = l.x[2];
	REFUSED(law_validate(&l, &why), "non-increasing x refused: %s", why);
	l = mklaw(LAW_STEER_TABLE, 0);
	l.y[0] = 0.01;
	REFUSED(law_validate(&l, &why), "steer table off the origin "
	    "refused: %s", why);
	l = mklaw(LAW_STEER_TABLE, 0);
	l.y[4] = NAN;
	REFUSED(law_validate(&l, &why), "NaN in a table refused: %s", why);
	l = mklaw(LAW_STEER_TABLE, 0);
	l.x[12] = 2;
	REFUSED(law_validate(&l, &why), "steer angle > 90 deg refused: %s",
	    why);
	law_init(&l, LAW_SPEED_TABLE);
	l.x[0] = -1;
	REFUSED(law_validate(&l, &why), "negative table speed refused: %s",
	    why);
	law_init(&l, LAW_SPEED_TABLE);
	l.y[1] = 20;
	REFUSED(law_validate(&l, &why), "table k = 20 refused");
	l = mklaw(LAW_PHASE, 0);
	l.f_eq = 0;
	REFUSED(law_validate(&l, &why), "f_eq = 0 refused: %s", why);
	l.f_eq = 30;
	REFUSED(law_validate(&l, &why), "f_eq = 30 Hz refused");
	l = mklaw(LAW_FRONT, 0);
	l.delay = -0.1;
	REFUSED(law_validate(&l, &why), "delay < 0 refused: %s", why);
	l.delay = 3;
	REFUSED(law_validate(&l, &why), "delay 3 s refused");
	l.delay = 0;
	l.lag = -1;
	REFUSED(law_validate(&l, &why), "lag < 0 refused: %s", why);
	l.lag = NAN;
	REFUSED(law_validate(&l, &why), "lag NaN refused");
	l.lag = 0;
	l.kr = 6;
	REFUSED(law_validate(&l, &why), "kr = 6 refused: %s", why);
	l.kr = 0;
	l.kind = (enum law_kind)42;
	REFUSED(law_validate(&l, &why), "unknown law refused: %s", why);
}

/* Every entry point refuses bad input and says why. */
static void
test_entry_refusals(void)
{
	struct veh_params v;
	struct law l;
	struct mdl_readouts ro;
	struct resp rp;
	struct freq_point fp;
	const char *why;
	int i;

	l = mklaw(LAW_FRONT, 0);
	v = T1;
	v.M = -1;
	why = NULL;
	i = mdl_update(&v, &l, 25, MDL_DEG, &ro, &why);
	tap_ok(i == -1 && why != NULL, "mdl_update refuses a bad vehicle: %s",
	    why ? why : "(no reason)");
	REFUSED(resp_init(&rp, &T1, &l, 0, MDL_DEG, &why),
	    "resp_init refuses u = 0");
	REFUSED(freq_at(&T1, &l, 25, MDL_DEG, -1, &fp, &why),
	    "freq_at refuses f < 0: %s", why);
	REFUSED(freq_at(&T1, &l, 25, MDL_DEG, NAN, &fp, &why),
	    "freq_at refuses f = NaN");
}

/* Presets: valid, documented, findable. */
static void
test_presets(void)
{
	const struct veh_preset *p;
	const char *why = "";
	int n, ok, comp;

	n = 0;
	ok = 1;
	comp = 0;
	for (p = veh_presets; p->name != NULL; p++) {
		n++;
		ok &= veh_validate(&p->p, &why) == 0 && p->desc[0] != '\0' &&
		    strlen(p->source) > 20 && veh_preset_find(p->name) == p;
		comp |= p->p.Cf > 0 || p->p.Cr > 0;
	}
	tap_ok(n >= 3 && ok, "%d presets, each valid, described and sourced", n);
	tap_ok(comp, "a preset has steering compliance");
	p = veh_preset_find("table1");
	tap_ok(p != NULL && memcmp(&p->p, &T1, sizeof(T1)) == 0,
	    "table1 is Table 1");
	tap_ok(veh_preset_find("nosuch") == NULL, "unknown preset: NULL");
}

int
main(void)
{
	test_validation();
	test_law_validation();
	test_entry_refusals();
	test_presets();
	return (tap_done());
}
