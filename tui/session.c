/*
 * session.c -- the starting state and the readouts of the current state.
 */

#include "config.h"

#include <math.h>

#include <stdio.h>
#include <string.h>

#include "model/model.h"

#include "session.h"
#include "util.h"

/* Start where the paper starts: Table 1, front steer, 25 m/s, 1 deg. */
void
session_init(struct session *s)
{
	const struct veh_preset *p;

	memset(s, 0, sizeof *s);
	if ((p = veh_preset_find("table1")) == NULL)
		fatal("the table1 vehicle is missing from the preset table");
	s->veh = p->p;
	snprintf(s->preset, sizeof s->preset, "%s", p->name);
	law_init(&s->law, LAW_FRONT);
	s->u = 25.0;
	s->df = MDL_DEG;
	s->f_lag = MDL_F_EQ;
	s->t_end = 0.0;		/* the plots choose their span */
	s->W = COURSE_W_DEF;
	s->u_fastest = NAN;
	s->tyre = TYRE_LINEAR;	/* the paper's tyre */
	s->mu_f = s->mu_r = 1.0;
	session_update(s);
}

/* Recompute every readout; on failure keep the model's reason. */
void
session_update(struct session *s)
{
	struct tyre ty;
	const char *why = NULL;

	session_tyre(s, &ty);
	if (mdl_update_at(&s->veh, &s->law, s->u, s->df, s->f_lag, &s->ro,
	    &why) == 0 && tyre_readouts(&s->veh, &ty, &s->law, s->u, s->df,
	    &s->ro, &why) == 0) {
		s->ro_ok = 1;
		s->ro_why = NULL;
	} else {
		s->ro_ok = 0;
		s->ro_why = why != NULL ? why : "the model gave no readouts";
	}
}

/* The session's tyre. */
void
session_tyre(const struct session *s, struct tyre *ty)
{
	ty->kind = s->tyre >= 1 ? TYRE_FIALA : TYRE_LINEAR;
	ty->mu_f = s->mu_f;
	ty->mu_r = s->mu_r;
}

/* The tyre for a title. */
void
session_tyre_text(const struct session *s, char *buf, size_t len)
{
	if (s->tyre < 1) {
		snprintf(buf, len, "%s", "");
		return;
	}
	snprintf(buf, len, ", fiala tyres, mu_f = %.3g, mu_r = %.3g", s->mu_f,
	    s->mu_r);
}
