/*
 * lesson-dim.c -- the dimension of every expression, worked out by unit
 * arithmetic before anything is evaluated: exponents of kg, m and s, as
 * SI counts them, and two flavours SI counts as pure numbers but a
 * student reads as units, the radian and "per g" (an understeer
 * gradient is rad/g).  The exponents decide what may be added or
 * compared (a length never with a time); the flavours only pick the
 * unit a value is shown in (rad/s as deg/s, rad/g as deg/g), so that K,
 * in rad/g, adds to g L/u^2, a plain number, as the paper adds them.
 * A bare number takes the dimension of what it is added to or compared
 * with (its value is SI); in a product it may be a factor (2*r) or a
 * quantity written in SI (M*a*25^2/(Car*L), a speed squared), so what
 * it multiplies is soft: a guess, never refused and shown in no unit of
 * its own (1000*r/u is no rate in deg/s); a one is a one (1/R).  A value whose dimension cannot be told (a
 * prediction with no unit) is shown with none, never a wrong one.
 */

#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lesson-int.h"
#include "tui/util.h"

/* The dimension of each row of the unit table: kg, m, s, rad, per g. */
static const struct {
	enum unit_dim dim;
	signed char e[DIM_NE];
	const char *what;	/* how a message names it */
} dim_table[] = {
	{ UNIT_NONE,		{ 0, 0, 0, 0, 0 },	"a pure number" },
	{ UNIT_MASS,		{ 1, 0, 0, 0, 0 },	"a mass" },
	{ UNIT_LENGTH,		{ 0, 1, 0, 0, 0 },	"a length" },
	{ UNIT_INERTIA,		{ 1, 2, 0, 0, 0 },	"an inertia" },
	{ UNIT_STIFFNESS,	{ 1, 1, -2, -1, 0 },	"a cornering stiffness" },
	{ UNIT_COMPLIANCE,	{ -1, -1, 2, 1, 0 },	"a steer compliance" },
	{ UNIT_SPEED,		{ 0, 1, -1, 0, 0 },	"a speed" },
	{ UNIT_ANGLE,		{ 0, 0, 0, 1, 0 },	"an angle" },
	{ UNIT_TIME,		{ 0, 0, 1, 0, 0 },	"a time" },
	{ UNIT_FREQ,		{ 0, 0, -1, 0, 0 },	"a frequency" },
	{ UNIT_RATE,		{ 0, 0, -1, 1, 0 },	"a rate" },
	{ UNIT_ACCEL,		{ 0, 1, -2, 0, 0 },	"an acceleration" },
	{ UNIT_GRADIENT,	{ 0, 0, 0, 1, -1 },	"a gradient" },
	{ UNIT_FORCE,		{ 1, 1, -2, 0, 0 },	"a force" },
	{ UNIT_ANGACCEL,	{ 0, 0, -2, 1, 0 },	"an angular acceleration" },
	{ UNIT_CURVATURE,	{ 0, -1, 0, 0, 0 },	"a curvature" },
};
#define NDIMS	(sizeof dim_table / sizeof dim_table[0])

/*
 * The units a value of a dimension is shown in when nothing names one,
 * first match first: degrees for angles, g for accelerations, deg/kN for
 * a compliance and 1/km for a curvature, as the lessons speak.
 */
static const char *const dim_shown[] = {
	"kg", "m", "kg m^2", "N/rad", "deg/kN", "m/s", "deg", "s", "1/s",
	"deg/s", "g", "deg/g", "N", "deg/s^2", "1/km", NULL
};

/* The dimension of a unit of the table. */
struct dim
dim_of_unit(const struct unit *u)
{
	struct dim d;
	size_t i;

	memset(&d, 0, sizeof d);
	if (u == NULL)
		return (d);	/* unknown */
	for (i = 0; i < NDIMS; i++) {
		if (dim_table[i].dim == u->dim) {
			d.kind = DIM_KNOWN;
			memcpy(d.e, dim_table[i].e, sizeof d.e);
			d.hint = u;
			break;
		}
	}
	if (strcmp(u->name, "1/s") == 0)
		d.e[DIM_RAD] = 0;	/* an eigenvalue, a gain: no radian */
	return (d);
}

/* The dimension of a unit named as the tables name it; "" a pure number. */
struct dim
dim_of_name(const char *name)
{
	struct dim d;

	if (*name != '\0')
		return (dim_of_unit(lesson_unit(name)));
	memset(&d, 0, sizeof d);
	d.kind = DIM_KNOWN;
	return (d);
}

/* A known dimension of the exponents e. */
static struct dim
dim_make(const signed char *e)
{
	struct dim d;

	memset(&d, 0, sizeof d);
	d.kind = DIM_KNOWN;
	memcpy(d.e, e, sizeof d.e);
	return (d);
}

/* Do a and b have the same exponents: all (flavours too), or kg, m, s? */
static int
dim_same(const signed char *a, const signed char *b, int flavours)
{
	return (memcmp(a, b, flavours ? DIM_NE : DIM_NBASE) == 0);
}

int
dim_agree(const struct dim *a, const struct dim *b)
{
	if (a->kind != DIM_KNOWN || b->kind != DIM_KNOWN)
		return (1);
	return (dim_same(a->e, b->e, 0));
}

/* Is d, flavours and all, the dimension of a row of the unit table? */
static int
dim_named(const struct dim *d)
{
	size_t i;

	for (i = 0; i < NDIMS; i++) {
		if (dim_same(dim_table[i].e, d->e, 1))
			return (1);
	}
	return (0);
}

/* The unit of the table named exactly, of the exponents e, or NULL. */
static const struct unit *
dim_match(const char *name, const signed char *e)
{
	const struct unit *u = lesson_unit(name);
	struct dim d = dim_of_unit(u);

	return (d.kind == DIM_KNOWN && dim_same(d.e, e, 1) ? u : NULL);
}

const char *
dim_unit(const struct dim *d)
{
	const struct unit *u;
	signed char plain[DIM_NE];
	int i, pass;

	if (d->kind != DIM_KNOWN)
		return ("");
	if (d->hint != NULL && dim_match(d->hint->name, d->e) != NULL)
		return (d->hint->name);
	if (d->soft)
		return ("");	/* a guess: no unit rather than a wrong one */
	/*
	 * The flavours as they are, then without them: a radian per metre
	 * is a curvature (SI counts no radian), but a pure number is never
	 * shown in degrees, nor a value per radian without it.
	 */
	memcpy(plain, d->e, sizeof plain);
	if (plain[DIM_RAD] > 0)
		plain[DIM_RAD] = 0;	/* a per-radian stays one: Ay/df */
	plain[DIM_PERG] = 0;
	/* But a length per radian is a radius, an arc over its angle: u/r. */
	if (plain[DIM_RAD] == -1 && dim_same(plain, (signed char [DIM_NE]){
	    0, 1, 0, -1, 0 }, 1))
		plain[DIM_RAD] = 0;
	for (pass = 0; pass < 2; pass++) {
		if (dim_same(pass ? plain : d->e, (signed char [DIM_NE]){ 0 },
		    1))
			return ("");
		for (i = 0; dim_shown[i] != NULL; i++) {
			if ((u = dim_match(dim_shown[i], pass ? plain :
			    d->e)) != NULL)
				return (u->name);
		}
	}
	return ("");
}

const char *
dim_si(const struct dim *d)
{
	size_t i;

	if (d->kind != DIM_KNOWN)
		return ("");
	for (i = 0; i < NDIMS; i++) {
		if (dim_same(dim_table[i].e, d->e, 1))
			return (dim_table[i].dim == UNIT_NONE ? "" :
			    units_si(dim_table[i].dim));
	}
	return ("");
}

void
dim_say(char *buf, size_t len, const struct dim *d, int unit)
{
	const char *names[DIM_NBASE] = { "kg", "m", "s" }, *shown;
	char si[64];
	size_t i, k;
	int pass;

	if (d->kind == DIM_UNKNOWN) {
		snprintf(buf, len, "of no dimension that can be told");
		return;
	}
	if (d->kind == DIM_FREE) {
		snprintf(buf, len, "a plain number");
		return;
	}
	shown = dim_unit(d);
	for (pass = 0; pass < 2; pass++) {
		for (i = 0; i < NDIMS; i++) {
			if (!dim_same(dim_table[i].e, d->e, !pass))
				continue;
			if (unit && *shown != '\0')
				snprintf(buf, len, "%s (%s)", dim_table[i].what,
				    shown);
			else
				snprintf(buf, len, "%s", dim_table[i].what);
			return;
		}
	}
	si[0] = '\0';
	for (i = 0; i < DIM_NBASE; i++) {
		if (d->e[i] == 0)
			continue;
		k = strlen(si);
		snprintf(si + k, sizeof si - k, "%s%s", k > 0 ? " " : "",
		    names[i]);
		if (d->e[i] != 1) {
			k = strlen(si);
			snprintf(si + k, sizeof si - k, "^%d", d->e[i]);
		}
	}
	snprintf(buf, len, "in %s", si);
}

int
dim_pair(const char *ta, const struct dim *a, const char *tb,
    const struct dim *b, char **cause)
{
	char sa[128], sb[128];

	if (a->kind != DIM_KNOWN || b->kind != DIM_KNOWN || a->soft ||
	    b->soft || dim_agree(a, b))
		return (0);
	dim_say(sa, sizeof sa, a, 1);
	dim_say(sb, sizeof sb, b, 1);
	xasprintf(cause, "%s is %s, %s is %s", ta, sa, tb, sb);
	return (-1);
}

/* ------------------------------------------------- dimension of a tree */

/* The state of working out the dimensions of one expression. */
struct dwalk {
	const struct lesson *l;
	const char *text;	/* the expression, for messages */
	int nbound;
	const char *bname[EXPR_BOUND];
	struct dim bdim[EXPR_BOUND];
	char *cause;
};

static struct dim dw_node(struct dwalk *, const struct node *);

/* Refuse a and b of node n (their texts) as of different dimensions. */
static void
dw_clash(struct dwalk *w, const struct node *n, const struct node *na,
    const struct dim *a, const struct node *nb, const struct dim *b)
{
	char sa[128], sb[128];

	if (w->cause != NULL)
		return;
	if (w->text == NULL) {
		w->cause = xstrdup("the dimensions do not agree");
		return;
	}
	dim_say(sa, sizeof sa, a, na->unit == NULL);
	dim_say(sb, sizeof sb, b, nb->unit == NULL);
	xasprintf(&w->cause, "%.*s: %.*s is %s, %.*s is %s", n->len,
	    w->text + n->off, na->len, w->text + na->off, sa, nb->len,
	    w->text + nb->off, sb);
}

/*
 * The dimension of a sum, difference, comparison or choice of a and b,
 * refusing two that differ: a bare number or a guess takes the other's;
 * of two flavours, the one of a side that is a quantity of the table
 * (K + g L/u^2 is a gradient, L + K u^2/g a length).
 */
static struct dim
dw_sum(struct dwalk *w, const struct node *n, const struct node *na,
    struct dim a, const struct node *nb, struct dim b)
{
	if (a.kind == DIM_UNKNOWN || b.kind == DIM_UNKNOWN) {
		a.kind = DIM_UNKNOWN;
		return (a);
	}
	if (a.kind == DIM_FREE || (a.soft && !b.soft))
		return (b);	/* a guess takes the other's, as 2 does */
	if (b.kind == DIM_FREE || (b.soft && !a.soft))
		return (a);
	if (a.soft)
		return (a);	/* two guesses: never refused */
	if (!dim_agree(&a, &b)) {
		dw_clash(w, n, na, &a, nb, &b);
		return (a);
	}
	if (!dim_same(a.e, b.e, 1) && !dim_named(&a)) {
		/*
		 * The flavours of the side that is a quantity of the table
		 * (L + K u^2/g is a length), else none.
		 */
		if (dim_named(&b))
			memcpy(a.e + DIM_NBASE, b.e + DIM_NBASE, DIM_NE -
			    DIM_NBASE);
		else
			a.e[DIM_RAD] = a.e[DIM_PERG] = 0;
		if (a.hint == NULL || dim_match(a.hint->name, a.e) == NULL)
			a.hint = b.hint;
	}
	return (a);
}

/* The dimension of a product (sign 1) or quotient (sign -1). */
static struct dim
dw_product(struct dim a, struct dim b, int sign)
{
	struct dim d;
	int i;

	if (a.kind == DIM_UNKNOWN || b.kind == DIM_UNKNOWN) {
		a.kind = DIM_UNKNOWN;
		return (a);
	}
	if (a.kind == DIM_FREE && b.kind == DIM_FREE) {
		a.one = 0;
		return (a);
	}
	if (b.kind == DIM_FREE) {	/* x * 2, x / 2: 2 may be SI of anything */
		a.soft = 1;
		a.hint = NULL;
		return (a);
	}
	if (a.kind == DIM_FREE && sign > 0) {
		b.soft = 1;
		b.hint = NULL;
		return (b);
	}
	d = dim_make(a.kind == DIM_FREE ? (signed char [DIM_NE]){ 0 } : a.e);
	for (i = 0; i < DIM_NE; i++)
		d.e[i] += sign * b.e[i];
	/* 1/R: a one over a quantity is no guess. */
	d.soft = (a.kind == DIM_FREE && !a.one) || a.soft || b.soft;
	if (!d.soft && a.kind == DIM_KNOWN && a.hint != NULL &&
	    dim_match(a.hint->name, d.e) != NULL)
		d.hint = a.hint;
	return (d);
}

/* A constant number n is (a literal, maybe negated), or 0 when not one. */
static int
dw_constant(const struct node *n, double *v)
{
	if (n->kind == N_NUM && n->unit == NULL) {
		*v = n->num;
		return (1);
	}
	if (n->kind == N_NEG && dw_constant(n->arg[0], v)) {
		*v = -*v;
		return (1);
	}
	return (0);
}

/* The dimension of a raised to b: a rational power keeps it if it can. */
static struct dim
dw_power(struct dim a, const struct node *nb, struct dim b)
{
	struct dim d;
	double p, e;
	int i;

	if (a.kind != DIM_KNOWN)
		return (a);
	if (dim_same(a.e, (signed char [DIM_NE]){ 0 }, 1))
		return (a);	/* a pure number to any power */
	memset(&d, 0, sizeof d);	/* unknown */
	if (b.kind == DIM_UNKNOWN || !dw_constant(nb, &p))
		return (d);
	for (i = 0; i < DIM_NE; i++) {
		e = a.e[i] * p;
		if (e != (int)e && i >= DIM_NBASE)
			e = 0;	/* sqrt(g L/K): a flavour goes, SI has none */
		if (e != (int)e || e > 100 || e < -100)
			return (d);
		d.e[i] = (signed char)e;
	}
	d.kind = DIM_KNOWN;
	d.soft = a.soft;
	return (d);
}

/* The dimension of a call of a function of the table. */
static struct dim
dw_call(struct dwalk *w, const struct node *n)
{
	static const char *const pure[] = {
		"exp", "log", "sin", "cos", "tan", "k_at", "kL_at",
		"betagain", NULL
	};
	struct dim d, a[EXPR_ARGS];
	const char *name = n->fn->name;
	int i;

	for (i = 0; i < n->nargs; i++)
		a[i] = dw_node(w, n->arg[i]);
	if (strcmp(name, "abs") == 0)
		return (a[0]);
	if (strcmp(name, "min") == 0 || strcmp(name, "max") == 0) {
		d = a[0];
		for (i = 1; i < n->nargs; i++)
			d = dw_sum(w, n, n->arg[0], d, n->arg[i], a[i]);
		return (d);
	}
	if (strcmp(name, "atan") == 0 || strcmp(name, "atan2") == 0)
		return (dim_of_name("deg"));
	if (*n->fn->unit != '\0')
		return (dim_of_name(n->fn->unit));
	memset(&d, 0, sizeof d);	/* unknown, unless a pure number */
	for (i = 0; pure[i] != NULL; i++) {
		if (strcmp(name, pure[i]) == 0)
			d.kind = DIM_KNOWN;
	}
	return (d);
}

/* The dimension of node n, refusing what does not agree. */
static struct dim
dw_node(struct dwalk *w, const struct node *n)
{
	struct node half;
	struct dim a, b, d;
	int i, v;

	memset(&d, 0, sizeof d);
	switch (n->kind) {
	case N_NUM:
		if (n->unit != NULL)
			return (dim_of_unit(n->unit));
		d.kind = DIM_FREE;
		d.one = n->num == 1;
		return (d);
	case N_BUILTIN:
		if (n->ref.ro != NULL)
			return (dim_of_name(n->ref.ro->unit));
		if (n->ref.par != NULL)
			return (dim_of_name(n->ref.par->unit));
		d = dim_of_name(builtin_unit(n->name));
		if (strcmp(n->name, "g") == 0)
			d.e[DIM_PERG] = -1;	/* Ay/g counts g: K Ay/g is an angle */
		return (d);
	case N_VAR:
		for (i = w->nbound - 1; i >= 0; i--) {
			if (strcmp(w->bname[i], n->name) == 0)
				return (w->bdim[i]);
		}
		v = lesson_var_find(w->l, n->name, strlen(n->name));
		if (v >= 0)
			return (w->l->var[v].dim);
		return (d);
	case N_NEG:
		return (dw_node(w, n->arg[0]));
	case N_BIN:
		a = dw_node(w, n->arg[0]);
		b = dw_node(w, n->arg[1]);
		if (n->op == '+' || n->op == '-')
			return (dw_sum(w, n, n->arg[0], a, n->arg[1], b));
		if (n->op == '*' || n->op == '/')
			return (dw_product(a, b, n->op == '*' ? 1 : -1));
		return (dw_power(a, n->arg[1], b));
	case N_CALL:
		if (strcmp(n->fn->name, "sqrt") == 0) {
			memset(&half, 0, sizeof half);
			half.kind = N_NUM;
			half.num = 0.5;
			d.kind = DIM_FREE;
			return (dw_power(dw_node(w, n->arg[0]), &half, d));
		}
		return (dw_call(w, n));
	case N_SOLVE:
		a = dw_node(w, n->arg[0]);
		b = dw_node(w, n->arg[1]);
		a = dw_sum(w, n, n->arg[0], a, n->arg[1], b);
		if (a.kind == DIM_FREE)
			a.kind = DIM_UNKNOWN;	/* SI of something */
		if (w->nbound < EXPR_BOUND) {
			w->bname[w->nbound] = n->name;
			w->bdim[w->nbound++] = a;
			(void)dw_node(w, n->arg[2]);
			w->nbound--;
		}
		return (a);
	case N_EXISTS:
	case N_AND:
	case N_OR:
		for (i = 0; i < 2 && n->arg[i] != NULL; i++)
			(void)dw_node(w, n->arg[i]);
		d.kind = DIM_KNOWN;
		return (d);
	case N_CMP:
		a = dw_node(w, n->arg[0]);
		b = dw_node(w, n->arg[1]);
		a = dw_sum(w, n, n->arg[0], a, n->arg[1], b);
		if (n->arg[2] != NULL) {
			b = dw_node(w, n->arg[2]);
			if (!n->rel)
				(void)dw_sum(w, n, n->arg[0], a, n->arg[2], b);
		}
		d.kind = DIM_KNOWN;	/* true or false */
		return (d);
	}
	return (d);
}

int
expr_dim(const struct lesson *l, const struct node *n, const char *text,
    struct dim *d, char **cause)
{
	struct dwalk w;
	struct dim r;

	memset(&w, 0, sizeof w);
	w.l = l;
	w.text = text;
	r = dw_node(&w, n);
	if (w.cause != NULL) {
		if (cause != NULL)
			*cause = w.cause;
		else
			free(w.cause);
		return (-1);
	}
	if (d != NULL)
		*d = r;
	return (0);
}

const char *
expr_unit(const struct lesson *l, const struct node *n)
{
	struct dim d;

	if (expr_dim(l, n, NULL, &d, NULL) != 0)
		return ("");
	return (dim_unit(&d));
}
