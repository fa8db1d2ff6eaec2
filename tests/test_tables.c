/*
 * test_tables.c -- a walk over every table a contributor adds a row to:
 * each parameter accepts its minimum and maximum and refuses a hair
 * beyond; each field of the save file came in a format this build
 * writes, and the formats before it hold the fields they always held;
 * each parameter and each law comes back the same through save and
 * load, and each law through the law command's parse, format and parse;
 * each readout has its own field and shows what the model's own
 * function gives; each kind of law is a row that agrees with itself.
 */

#include "config.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"
#include "tests/tap.h"
#include "tui/lawtext.h"
#include "tui/param.h"
#include "tui/readout.h"
#include "tui/session.h"
#include "tui/statefile.h"

/*
 * The fields each format has held.  A format never changes once
 * released: a reader of format N refuses a field it does not know, so a
 * new field takes format STATEFILE_VERSION + 1 and a line here.
 */
static const struct {
	const char *name;
	int since;
} formats[] = {
	{ "preset", 1 }, { "M", 1 }, { "a", 1 }, { "b", 1 }, { "I", 1 },
	{ "Caf", 1 }, { "Car", 1 }, { "Cf", 1 }, { "Cr", 1 }, { "u", 1 },
	{ "df", 1 }, { "law", 1 }, { "law.k", 1 }, { "law.f_eq", 1 },
	{ "law.delay", 1 }, { "law.lag", 1 }, { "law.kr", 1 }, { "law.x", 1 },
	{ "law.y", 1 },
	{ "f_lag", 2 },
	{ "t_end", 3 },
	{ "W", 4 },
	{ "tyre", 5 }, { "mu_f", 5 }, { "mu_r", 5 },
};
#define NFORMATS	(sizeof formats / sizeof formats[0])

/* The value of p in s, in its display unit, straight from the session. */
static double
field(const struct param *p, const struct session *s)
{
	return (*(const double *)((const char *)s + p->off) / p->scale);
}

/* Set p to v through set's own path; 0 if accepted. */
static int
set_value(const struct param *p, struct session *s, double v)
{
	char text[64], *cause = NULL;
	int rv;

	snprintf(text, sizeof text, "%.17g", v);
	rv = param_set_text(p, s, text, NULL, &cause);
	free(cause);
	return (rv);
}

/* Every parameter takes its ends and refuses a little beyond them. */
static void
test_param_ranges(void)
{
	const struct param *p;
	struct session s;
	double eps, before;

	for (p = param_table; p->name != NULL; p++) {
		eps = 1e-6 * (p->max - p->min);
		tap_ok(p->min < p->max && eps > 0, "%s: min %g < max %g",
		    p->name, p->min, p->max);
		session_init(&s);
		tap_ok(set_value(p, &s, p->min) == 0 &&
		    field(p, &s) == p->min, "%s: set to its min %g", p->name,
		    p->min);
		session_init(&s);
		tap_ok(set_value(p, &s, p->max) == 0 &&
		    field(p, &s) == p->max, "%s: set to its max %g", p->name,
		    p->max);
		session_init(&s);
		before = field(p, &s);
		tap_ok(set_value(p, &s, p->min - eps) != 0 &&
		    field(p, &s) == before, "%s: %.9g (min - eps) refused, "
		    "value kept", p->name, p->min - eps);
		tap_ok(set_value(p, &s, p->max + eps) != 0 &&
		    field(p, &s) == before, "%s: %.9g (max + eps) refused, "
		    "value kept", p->name, p->max + eps);
		tap_ok(p->fine > 0 && p->coarse >= p->fine &&
		    p->coarse <= p->max - p->min, "%s: steps %g, %g fit the "
		    "range", p->name, p->fine, p->coarse);
		tap_ok(p->saved >= 0 && p->saved <= STATEFILE_VERSION,
		    "%s: saved since format %d, and this build writes %d",
		    p->name, p->saved, STATEFILE_VERSION);
	}
}

/* The format a field came in, by the list above; 0 if not there. */
static int
format_of(const char *name)
{
	size_t i;

	for (i = 0; i < NFORMATS; i++)
		if (strcmp(formats[i].name, name) == 0)
			return (formats[i].since);
	return (0);
}

/* Each field's format is one this build writes and the one it came in. */
static void
test_formats(void)
{
	const char *name;
	size_t i, n;
	int since, want;

	since = 0;

	for (i = 0; (name = statefile_field(i, &since)) != NULL; i++) {
		tap_ok(since >= 1 && since <= STATEFILE_VERSION,
		    "field %s: since format %d, and this build writes %d",
		    name, since, STATEFILE_VERSION);
		want = format_of(name);
		if (want != 0)
			tap_ok(since == want, "field %s: since format %d, as "
			    "released (got %d)", name, want, since);
		else
			tap_ok(since > formats[NFORMATS - 1].since,
			    "field %s is new: format %d came out without it, "
			    "so it needs a later one (got %d)", name,
			    formats[NFORMATS - 1].since, since);
	}
	for (i = 0; i < NFORMATS; i++) {
		want = 0;
		for (n = 0; (name = statefile_field(n, &since)) != NULL; n++)
			if (strcmp(name, formats[i].name) == 0)
				want = 1;
		tap_ok(want, "released field %s (format %d) is still written",
		    formats[i].name, formats[i].since);
	}
}

/* Save s, load it into a fresh session; 0 and *t on success. */
static int
save_load(const struct session *s, struct session *t, char **cause)
{
	char *text;
	int rv;

	text = statefile_format(s);
	session_init(t);
	law_init(&t->law, LAW_FRONT);
	rv = statefile_parse(t, "test", text, strlen(text), cause);
	free(text);
	return (rv);
}

/* Is b within rel of a (0: the same double)? */
static int
near(double a, double b, double rel)
{
	return (a == b || fabs(a - b) <= rel * fabs(a));
}

/*
 * Are two laws the same in everything their kind uses?  rel: 0 for the
 * save file, which holds SI values; a few ulps for the law command,
 * whose steer tables are in degrees.
 */
static int
law_same(const struct law *a, const struct law *b, double rel, char *what,
    size_t len)
{
	int i;

	snprintf(what, len, "the same");
	if (a->kind != b->kind)
		return (snprintf(what, len, "kind %d, not %d", b->kind,
		    a->kind), 0);
	if (a->k != b->k || a->f_eq != b->f_eq)
		return (snprintf(what, len, "k %.17g f_eq %.17g, not %.17g "
		    "%.17g", b->k, b->f_eq, a->k, a->f_eq), 0);
	if (a->delay != b->delay || a->lag != b->lag || a->kr != b->kr)
		return (snprintf(what, len, "delay, lag or kr changed"), 0);
	if (a->n != b->n)
		return (snprintf(what, len, "%d points, not %d", b->n, a->n),
		    0);
	for (i = 0; i < a->n; i++)
		if (!near(a->x[i], b->x[i], rel) || !near(a->y[i], b->y[i], rel))
			return (snprintf(what, len, "point %d %.17g:%.17g, not "
			    "%.17g:%.17g", i, b->x[i], b->y[i], a->x[i],
			    a->y[i]), 0);
	return (1);
}

/*
 * A law of kind e away from its defaults in everything it takes: its
 * number, its table (when the user gives one), its delay, lag and
 * feedback.
 */
static void
odd_law(const struct law_entry *e, struct law *l)
{
	int i;

	law_init(l, e->kind);
	switch (e->arg) {
	case LAW_ARG_NONE:
		break;
	case LAW_ARG_RATIO:
		l->k = 0.3141592653589793;
		break;
	case LAW_ARG_FREQ:
		l->f_eq = 2.718281828459045;
		break;
	}
	if (e->flags & LAW_F_USER)
		for (i = 0; i < l->n; i++)
			l->y[i] *= 0.7071067811865476;
	l->delay = 0.0123;
	l->lag = 0.0456;
	l->kr = 0.0789;
}

/* Every parameter and every law comes back through save and load. */
static void
test_save_load(void)
{
	const struct param *p;
	const struct law_entry *e;
	struct session s, t;
	struct law l;
	char *cause, what[160];
	double v, start;
	int ok;

	for (p = param_table; p->name != NULL; p++) {
		if (p->saved == 0)
			continue;
		session_init(&s);
		start = field(p, &s);
		/* a value neither the default nor an end, with every bit */
		v = p->min + (p->max - p->min) * 0.3183098861837907;
		if (p->choice != NULL)	/* a choice: the word other than its start */
			v = start == p->min ? p->max : p->min;
		if (set_value(p, &s, v) != 0) {
			/* the vehicle refused it: try near the default */
			v = start * 1.0618 + 1e-3 * (p->max - p->min);
			set_value(p, &s, v);
		}
		tap_ok(field(p, &s) != start, "%s: set away from its start "
		    "%.17g", p->name, start);
		cause = NULL;
		ok = save_load(&s, &t, &cause) == 0;
		tap_ok(ok && field(p, &t) == field(p, &s), "%s: %.17g survives "
		    "save and load%s%s", p->name, field(p, &s), cause != NULL ?
		    ": " : "", cause != NULL ? cause : "");
		free(cause);
	}
	for (e = law_table; e->name != NULL; e++) {
		session_init(&s);
		odd_law(e, &l);
		s.law = l;
		session_update(&s);
		cause = NULL;
		ok = save_load(&s, &t, &cause) == 0 &&
		    law_same(&s.law, &t.law, 0, what, sizeof what);
		tap_ok(ok,
		    "law %s survives save and load: %s", e->name,
		    cause != NULL ? cause : what);
		free(cause);
	}
}

/* Split a law command's text into words, in place; their number. */
static int
split(char *text, char **argv, int max)
{
	char *w;
	int argc = 0;

	for (w = strtok(text, " "); w != NULL && argc < max;
	    w = strtok(NULL, " "))
		argv[argc++] = w;
	return (argc);
}

/*
 * Parse the text of a law command's law into *l; 0, or -1 with *cause.
 */
static int
parse_text(const char *text, struct law *l, char **cause)
{
	char *copy, *argv[2 * LAW_TABLE_MAX + 16];
	int argc, rv;

	copy = strdup(text);
	argc = split(copy, argv, (int)(sizeof argv / sizeof argv[0]));
	*cause = NULL;
	rv = lawtext_parse(argc, argv, l, cause);
	free(copy);
	return (rv);
}

/* Every law comes back through the law command: format, parse, again. */
static void
test_law_text(void)
{
	const struct law_entry *e;
	struct law l, m, n;
	char *text, *again, *cause, what[160];
	int ok;

	for (e = law_table; e->name != NULL; e++) {
		odd_law(e, &l);
		text = lawtext_format(&l, 17);
		ok = parse_text(text, &m, &cause) == 0 &&
		    law_same(&l, &m, 1e-15, what, sizeof what);
		tap_ok(ok, "law %s: \"%s\" parses back: %s", e->name, text,
		    cause != NULL ? cause : what);
		free(cause);
		if (ok) {
			again = lawtext_format(&m, 17);
			ok = parse_text(again, &n, &cause) == 0 &&
			    law_same(&m, &n, 1e-15, what, sizeof what);
			tap_ok(ok, "law %s: format, parse, format, parse is "
			    "stable: %s", e->name, cause != NULL ? cause : what);
			free(cause);
			free(again);
		}
		free(text);
	}
}

/* Each kind is the row of its index and agrees with itself. */
static void
test_law_rows(void)
{
	const struct law_entry *e;
	struct law l;
	const char *why = "";
	int i, n = 0;

	for (i = 0; law_table[i].name != NULL; i++) {
		e = &law_table[i];
		n++;
		tap_ok((int)e->kind == i && law_entry_of(e->kind) == e &&
		    e->ratio != NULL && e->args != NULL && e->text != NULL,
		    "law row %d (%s) is kind %d, complete", i, e->name,
		    (int)e->kind);
		tap_ok(lawtext_find(e->name) == e, "law %s: found by its name",
		    e->name);
		tap_ok(((e->flags & LAW_F_USER) == 0 ||
		    e->points != LAW_PTS_NONE) &&
		    (e->points != LAW_PTS_STEER || (e->flags & LAW_F_STEER)) &&
		    (e->points != LAW_PTS_SPEED || (e->flags & LAW_F_SPEED)) &&
		    ((e->flags & LAW_F_ZERO) == 0 || (e->arg == LAW_ARG_NONE &&
		    e->points == LAW_PTS_NONE)),
		    "law %s: its flags, number and table agree", e->name);
		law_init(&l, e->kind);
		tap_ok(law_validate(&l, &why) == 0, "law %s: its defaults are "
		    "valid (%s)", e->name, why);
		tap_ok(law_speed_dependent(&l) == ((e->flags & LAW_F_SPEED) !=
		    0), "law %s: speed dependent as its row says", e->name);
	}
	tap_ok(n == LAW_NKINDS, "law_table has a row for each of the %d kinds "
	    "(got %d)", LAW_NKINDS, n);
	tap_ok(law_entry_of(LAW_NKINDS) == NULL &&
	    law_entry_of((enum law_kind)-1) == NULL,
	    "no row for a value that is no kind");
}

/* The model's own value of a readout, in its display unit. */
struct ro_truth {
	const char *name;
	int (*fn)(const struct session *, double *);
};

/* Each function gives one readout from the model's public functions. */
static int
tr_k(const struct session *s, double *v)
{
	double kL;
	const char *why;

	return (law_ratio(&s->law, &s->veh, s->u, s->df, v, &kL, &why));
}

static int
tr_kL(const struct session *s, double *v)
{
	double k;
	const char *why;

	return (law_ratio(&s->law, &s->veh, s->u, s->df, &k, v, &why));
}

static int
tr_K(const struct session *s, double *v)
{
	*v = veh_K(&s->veh) * MDL_DEG_PER_RAD;
	return (0);
}

static int
tr_SM(const struct session *s, double *v)
{
	*v = veh_SM(&s->veh);
	return (0);
}

static int
tr_Q(const struct session *s, double *v)
{
	*v = veh_Q(&s->veh);
	return (0);
}

static int
tr_tstar(const struct session *s, double *v)
{
	struct resp rp;
	double dbeta, dr;
	const char *why;

	if (resp_init(&rp, &s->veh, &s->law, s->u, s->df, &why) != 0 ||
	    !rp.has_ss)
		return (-1);
	resp_rate_at(&rp, 0, &dbeta, &dr);
	*v = rp.xss[1] / dr;	/* (36) t* = r_ss / (dr/dt at 0+) */
	return (*v > 0 ? 0 : -1);
}

static int
tr_opt(const struct mdl_opt *o, double mul, double *v)
{
	if (o->none != NULL)
		return (-1);
	*v = o->value * mul;
	return (0);
}

static int
tr_uchar(const struct session *s, double *v)
{
	struct mdl_opt o;
	const char *why;

	if (mdl_uchar(&s->veh, &s->law, s->df, &o, &why) != 0)
		return (-1);
	return (tr_opt(&o, 1, v));
}

static int
tr_ucrit(const struct session *s, double *v)
{
	struct mdl_opt o;
	const char *why;

	if (mdl_ucrit(&s->veh, &s->law, s->df, &o, &why) != 0)
		return (-1);
	return (tr_opt(&o, 1, v));
}

/* The steady turn, for the four that come from it. */
static int
steady(const struct session *s, struct veh_steady *st)
{
	const char *why;

	struct tyre ty;

	session_tyre(s, &ty);
	return (tyre_steady(&s->veh, &ty, &s->law, s->u, s->df, st, NULL,
	    &why));
}

static int
tr_K_local(const struct session *s, double *v)
{
	struct veh_steady st;
	struct tyre ty;
	const char *why;
	double Kl;

	session_tyre(s, &ty);
	if (ty.kind == TYRE_LINEAR) {
		*v = veh_K(&s->veh) * MDL_DEG_PER_RAD;
		return (0);
	}
	if (tyre_steady(&s->veh, &ty, &s->law, s->u, s->df, &st, &Kl,
	    &why) != 0)
		return (-1);
	*v = Kl * MDL_DEG_PER_RAD;
	return (0);
}

static int
tr_Ay_max(const struct session *s, double *v)
{
	struct tyre ty;
	struct mdl_opt o;
	const char *why;

	session_tyre(s, &ty);
	if (tyre_Ay_max(&s->veh, &ty, &s->law, s->u, &o, &why) != 0)
		return (-1);
	return (tr_opt(&o, 1, v));
}

static int
tr_r_ss(const struct session *s, double *v)
{
	struct veh_steady st;

	if (steady(s, &st) != 0)
		return (-1);
	*v = st.r * MDL_DEG_PER_RAD;
	return (0);
}

static int
tr_Ay_ss(const struct session *s, double *v)
{
	struct veh_steady st;

	if (steady(s, &st) != 0)
		return (-1);
	*v = st.Ay / MDL_G;
	return (0);
}

static int
tr_beta_ss(const struct session *s, double *v)
{
	struct veh_steady st;

	if (steady(s, &st) != 0)
		return (-1);
	*v = st.beta * MDL_DEG_PER_RAD;
	return (0);
}

static int
tr_R(const struct session *s, double *v)
{
	struct veh_steady st;

	if (steady(s, &st) != 0)
		return (-1);
	*v = st.R;
	return (0);
}

/* The ISO metrics of one output of the step. */
static int
metric_t90(const struct session *s, enum resp_var var, double *v)
{
	struct resp rp;
	struct resp_metrics m;
	const char *why;

	if (resp_init(&rp, &s->veh, &s->law, s->u, s->df, &why) != 0 ||
	    resp_metrics(&rp, var, &m, &why) != 0)
		return (-1);
	return (tr_opt(&m.t90, 1, v));
}

static int
tr_t90_r(const struct session *s, double *v)
{
	return (metric_t90(s, RESP_R, v));
}

static int
tr_t90_Ay(const struct session *s, double *v)
{
	return (metric_t90(s, RESP_AY, v));
}

/* The eigenvalues of (7), from the prepared step response. */
static int
eig(const struct session *s, struct resp *rp)
{
	const char *why;

	return (resp_init(rp, &s->veh, &s->law, s->u, s->df, &why));
}

static int
tr_wn(const struct session *s, double *v)
{
	struct resp rp;

	if (eig(s, &rp) != 0 || !rp.stable)
		return (-1);
	/* the product of the eigenvalues, real or a conjugate pair */
	*v = sqrt(rp.lre[0] * rp.lre[1] - rp.lim[0] * rp.lim[1]);
	return (0);
}

static int
tr_zeta(const struct session *s, double *v)
{
	struct resp rp;
	double wn;

	if (eig(s, &rp) != 0 || !rp.stable || tr_wn(s, &wn) != 0)
		return (-1);
	*v = -(rp.lre[0] + rp.lre[1]) / (2 * wn);
	return (0);
}

static int
tr_stable(const struct session *s, double *v)
{
	struct resp rp;

	if (eig(s, &rp) != 0)
		return (-1);
	*v = rp.stable != 0;
	return (0);
}

/* Minus the phase of r/df or Ay/df at f_lag [deg]. */
static int
lag(const struct session *s, int ay, double *v)
{
	struct freq_point fp;
	const char *why;

	if (freq_at(&s->veh, &s->law, s->u, s->df, s->f_lag, &fp, &why) != 0)
		return (-1);
	*v = -(ay ? fp.ay_phase : fp.r_phase) * MDL_DEG_PER_RAD;
	return (0);
}

static int
tr_lag_r(const struct session *s, double *v)
{
	return (lag(s, 0, v));
}

static int
tr_lag_Ay(const struct session *s, double *v)
{
	return (lag(s, 1, v));
}

static int
tr_L(const struct session *s, double *v)
{
	*v = veh_L(&s->veh);
	return (0);
}

static int
tr_Wf(const struct session *s, double *v)
{
	*v = veh_Wf(&s->veh);
	return (0);
}

static int
tr_Wr(const struct session *s, double *v)
{
	*v = veh_Wr(&s->veh);
	return (0);
}

static int
tr_Caf_eff(const struct session *s, double *v)
{
	*v = veh_Caf_eff(&s->veh);
	return (0);
}

static int
tr_Car_eff(const struct session *s, double *v)
{
	*v = veh_Car_eff(&s->veh);
	return (0);
}

/*
 * Every readout by its name and the model function that gives it.  A new
 * readout needs a line here: the test fails until it has one.
 */
static const struct ro_truth truths[] = {
	{ "k", tr_k }, { "k_L", tr_kL }, { "K", tr_K }, { "Q", tr_Q },
	{ "SM", tr_SM },
	{ "t*", tr_tstar }, { "u_char", tr_uchar }, { "u_crit", tr_ucrit },
	{ "r_ss", tr_r_ss }, { "Ay_ss", tr_Ay_ss }, { "beta_ss", tr_beta_ss },
	{ "R", tr_R }, { "t90_r", tr_t90_r }, { "t90_Ay", tr_t90_Ay },
	{ "wn", tr_wn }, { "zeta", tr_zeta }, { "stable", tr_stable },
	{ "lag_r", tr_lag_r }, { "lag_Ay", tr_lag_Ay }, { "L", tr_L },
	{ "Wf", tr_Wf }, { "Wr", tr_Wr }, { "Caf_eff", tr_Caf_eff },
	{ "Car_eff", tr_Car_eff }, { "K_local", tr_K_local },
	{ "Ay_max", tr_Ay_max },
};
#define NTRUTHS	(sizeof truths / sizeof truths[0])

/* The states the readouts are compared in: the laws and speeds differ. */
static void
state(struct session *s, int i)
{
	const struct veh_preset *p;

	session_init(s);
	switch (i) {
	case 0:		/* Table 1, front steer, 25 m/s, 1 deg */
		break;
	case 1:
		law_init(&s->law, LAW_CONST);
		s->law.k = 0.3;
		s->u = 15;
		s->df = 2 * MDL_DEG;
		s->f_lag = 0.7;
		break;
	case 2:
		law_init(&s->law, LAW_ZS);
		s->u = 33;
		break;
	case 3:
		if ((p = veh_preset_find("oversteer")) != NULL)
			s->veh = p->p;
		law_init(&s->law, LAW_HONDA);
		s->u = 12;
		s->df = 5 * MDL_DEG;
		break;
	case 4:		/* fiala tyres, the rear first: a turn near its limit */
		s->tyre = TYRE_FIALA;
		s->mu_r = 0.8;
		s->df = 2.5 * MDL_DEG;
		break;
	case 5:		/* the same beyond the rear's limit: no steady turn */
		s->tyre = TYRE_FIALA;
		s->mu_r = 0.8;
		s->df = 6 * MDL_DEG;
		break;
	}
	session_update(s);
}
#define NSTATES	6

/* Each readout has its own field and shows the model function's value. */
static void
test_readouts(void)
{
	const struct readout *r, *q;
	struct session s;
	const char *none;
	double got, want;
	size_t i;
	int j, found, rv, wrv;

	for (r = readout_table; r->name != NULL; r++) {
		for (q = readout_table; q != r; q++)
			if (q->off == r->off)
				break;
		tap_ok(q == r, "readout %s has a field of its own (offset "
		    "%zu; %s has it too)", r->name, r->off, q != r ? q->name :
		    "none");
		tap_ok(readout_find(r->name) == r, "readout %s: found by its "
		    "name", r->name);
		found = 0;
		for (i = 0; i < NTRUTHS; i++) {
			if (strcmp(truths[i].name, r->name) != 0)
				continue;
			found = 1;
			for (j = 0; j < NSTATES; j++) {
				state(&s, j);
				rv = readout_value(r, &s, &got, &none);
				wrv = truths[i].fn(&s, &want);
				if (rv != 0 || wrv != 0) {
					tap_ok(rv != 0 && wrv != 0,
					    "readout %s in state %d: none "
					    "where the model has none (%s)",
					    r->name, j, rv != 0 ? none :
					    "it has a value");
					continue;
				}
				tap_rel(got, want, 1e-9, "readout %s in state "
				    "%d: %.10g, the model's value", r->name, j,
				    got);
			}
		}
		tap_ok(found, "readout %s has its model function in "
		    "test_tables.c", r->name);
	}
}

int
main(void)
{
	test_param_ranges();
	test_formats();
	test_save_load();
	test_law_text();
	test_law_rows();
	test_readouts();
	return (tap_done());
}
