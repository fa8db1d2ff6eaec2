/*
 * lesson-expr.c -- the expression language of let:, expect:, until: and
 * the {EXPR} parts of commands and texts, parsed into trees: arithmetic
 * over numbers, the session's parameters and readouts (in SI), earlier
 * let: values, comparisons with a tolerance joined by "and" and "or",
 * calls of the functions of lesson-func.c, solve() and exists(); and
 * what a tree tells before it is evaluated (its units, where its numbers
 * come from).  lesson-eval.c evaluates the trees.
 */

#include "config.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lesson-int.h"
#include "tui/units.h"
#include "tui/util.h"

#define EXPR_DEPTH	64	/* deepest nesting of parentheses and calls */
#define EXPR_NUMLEN	64	/* longest number written in an expression */

static const char *const cmp_names[] = { "<", "<=", ">", ">=", "==", "!=" };

/* The state of parsing one expression. */
struct xparse {
	const char *s;		/* the whole text */
	const char *p;		/* where we are */
	struct lesson *l;	/* for names of earlier let: lines */
	int nbound;
	const char *bound[EXPR_BOUND];
	size_t blen[EXPR_BOUND];
	int depth;	/* nesting, against EXPR_DEPTH */
	char *cause;
};

static struct node *xp_expr(struct xparse *);

/* Skip blanks. */
static void
xp_skip(struct xparse *x)
{
	while (*x->p == ' ' || *x->p == '\t')
		x->p++;
}

/* Fail with a message naming the column. */
static struct node *
xp_fail(struct xparse *x, const char *fmt, const char *arg)
{
	char *msg;

	if (x->cause == NULL) {
		xasprintf(&msg, fmt, arg);
		xasprintf(&x->cause, "%s (at column %d of the expression)",
		    msg, (int)(x->p - x->s) + 1);
		free(msg);
	}
	return (NULL);
}

/* A new node. */
static struct node *
node_new(enum node_kind kind)
{
	struct node *n = xcalloc(1, sizeof *n);

	n->kind = kind;
	return (n);
}

/* Note where n (when not NULL), begun at start, is in the text. */
static struct node *
xp_span(struct xparse *x, struct node *n, const char *start)
{
	const char *end = x->p;

	if (n == NULL)
		return (NULL);
	while (end > start && (end[-1] == ' ' || end[-1] == '\t'))
		end--;
	n->off = (int)(start - x->s);
	n->len = (int)(end - start);
	return (n);
}

void
expr_free(struct node *n)
{
	int i;

	if (n == NULL)
		return;
	for (i = 0; i < EXPR_ARGS; i++)
		expr_free(n->arg[i]);
	free(n->name);
	free(n);
}

int
lesson_var_find(const struct lesson *l, const char *name, size_t len)
{
	int i;

	for (i = 0; i < l->nvars; i++) {
		if (strlen(l->var[i].name) == len &&
		    strncmp(l->var[i].name, name, len) == 0)
			return (i);
	}
	return (-1);
}

/* Does the next thing read as the keyword w (a whole word)? */
static int
xp_word(struct xparse *x, const char *w)
{
	size_t len = strlen(w);

	xp_skip(x);
	if (strncmp(x->p, w, len) == 0 &&
	    !isalnum((unsigned char)x->p[len]) && x->p[len] != '_') {
		x->p += len;
		return (1);
	}
	return (0);
}

/* An identifier at x->p: its length, 0 if none. */
static size_t
xp_ident(struct xparse *x)
{
	const char *q = x->p;

	if (!isalpha((unsigned char)*q) && *q != '_')
		return (0);
	while (isalnum((unsigned char)*q) || *q == '_')
		q++;
	return ((size_t)(q - x->p));
}

/*
 * The unit written after a number at x->p, after a blank ("4 deg/g",
 * "90 km/h"): the longest name of the unit table that is followed by
 * neither a letter nor '^', or NULL (x->p unmoved).
 */
static const struct unit *
xp_unit(struct xparse *x)
{
	const struct unit *u, *best = NULL;
	const char *q = x->p;
	size_t len, blen = 0;
	int i;

	if (*q != ' ' && *q != '\t')
		return (NULL);
	while (*q == ' ' || *q == '\t')
		q++;
	for (i = 0; (u = units_at(i)) != NULL; i++) {
		len = strlen(u->name);
		if (len > blen && strncmp(q, u->name, len) == 0 &&
		    !isalnum((unsigned char)q[len]) && q[len] != '_' &&
		    q[len] != '.') {
			best = u;
			blen = len;
		}
	}
	if (best != NULL)
		x->p = q + blen;
	return (best);
}

/*
 * A number: digits with an optional point and exponent, found and read
 * by units_number_span() and units_number() as every number a person
 * types is, and the unit after it if one is written: its value is SI.
 */
static struct node *
xp_number(struct xparse *x)
{
	const char *q, *why;
	char text[EXPR_NUMLEN];
	const struct unit *u;
	struct node *n;
	size_t len;
	double v;

	if ((len = units_number_span(x->p, &why)) == 0)
		return (xp_fail(x, "bad number: %s", why));
	if (len >= sizeof text)
		return (xp_fail(x, "bad number%s", ": too long"));
	memcpy(text, x->p, len);
	text[len] = '\0';
	if (units_number(text, &v, &why) != 0)
		return (xp_fail(x, "bad number: %s", why));
	q = x->p + len;
	if (isalpha((unsigned char)*q) || *q == '_' || *q == '.')
		return (xp_fail(x, "junk after a number (a unit goes after "
		    "a blank: 4 deg/g)%s", ""));
	x->p = q;
	u = xp_unit(x);
	if (u != NULL && *x->p == '^')
		return (xp_fail(x, "a power of a unit is not a unit here: "
		    "write the unit of the table (m/s^2, kg m^2)%s", ""));
	n = node_new(N_NUM);
	n->num = u != NULL ? v * u->si : v;
	n->unit = u;
	return (n);
}

/* A call: the arguments in parentheses after a function name. */
static struct node *
xp_call(struct xparse *x, const char *name, size_t len)
{
	char fname[64];
	const struct func *f;
	struct node *n;
	size_t vlen;

	if (len >= sizeof fname)
		return (xp_fail(x, "name too long%s", ""));
	memcpy(fname, name, len);
	fname[len] = '\0';
	x->p++;		/* '(' */
	if (strcmp(fname, "solve") == 0 || strcmp(fname, "exists") == 0) {
		xp_skip(x);
		if ((vlen = xp_ident(x)) == 0)
			return (xp_fail(x, "%s: the first argument is a name",
			    fname));
		n = node_new(fname[0] == 's' ? N_SOLVE : N_EXISTS);
		n->name = xstrndup(x->p, vlen);
		if (n->kind == N_EXISTS) {
			x->p += vlen;
			xp_skip(x);
			if (builtin_find(n->name, &n->ref) != 0 ||
			    *x->p != ')') {
				expr_free(n);
				return (xp_fail(x, "exists(NAME): NAME is a "
				    "readout such as u_crit%s", ""));
			}
			x->p++;
			return (n);
		}
		if (builtin_known(n->name) ||
		    lesson_var_find(x->l, x->p, vlen) >= 0 ||
		    x->nbound == EXPR_BOUND) {
			expr_free(n);
			return (xp_fail(x, "solve: pick a new name for the "
			    "unknown, not %s", "a readout or a let: name"));
		}
		x->bound[x->nbound] = x->p;
		x->blen[x->nbound] = vlen;
		x->p += vlen;
		for (n->nargs = 0; n->nargs < 3; n->nargs++) {
			xp_skip(x);
			if (*x->p != ',') {
				expr_free(n);
				return (xp_fail(x, "solve(NAME, LO, HI, EXPR): "
				    "expected ','%s", ""));
			}
			x->p++;
			if (n->nargs == 2)
				x->nbound++;
			n->arg[n->nargs] = xp_expr(x);
			if (n->nargs == 2)
				x->nbound--;
			if (n->arg[n->nargs] == NULL) {
				expr_free(n);
				return (NULL);
			}
		}
		xp_skip(x);
		if (*x->p != ')') {
			expr_free(n);
			return (xp_fail(x, "solve: expected ')'%s", ""));
		}
		x->p++;
		return (n);
	}
	if ((f = func_find(fname)) == NULL)
		return (xp_fail(x, "unknown function %s", fname));
	n = node_new(N_CALL);
	n->fn = f;
	xp_skip(x);
	if (*x->p != ')') {
		for (;;) {
			if (n->nargs == EXPR_ARGS) {
				expr_free(n);
				return (xp_fail(x, "too many arguments: %s",
				    f->usage));
			}
			if ((n->arg[n->nargs++] = xp_expr(x)) == NULL) {
				expr_free(n);
				return (NULL);
			}
			xp_skip(x);
			if (*x->p != ',')
				break;
			x->p++;
		}
	}
	if (*x->p != ')') {
		expr_free(n);
		return (xp_fail(x, "expected ')' or ','%s", ""));
	}
	x->p++;
	if (n->nargs < f->lower || n->nargs > f->upper) {
		expr_free(n);
		return (xp_fail(x, "wrong number of arguments: %s", f->usage));
	}
	return (n);
}

/* primary := NUMBER [UNIT] | NAME | NAME(ARGS) | (EXPR) */
static struct node *
xp_primary1(struct xparse *x)
{
	struct node *n;
	const char *name;
	char buf[64];
	size_t len;
	int i;

	xp_skip(x);
	if (x->depth >= EXPR_DEPTH)
		return (xp_fail(x, "the expression is nested too deeply%s", ""));
	if (*x->p == '(') {
		x->p++;
		x->depth++;
		n = xp_expr(x);
		x->depth--;
		if (n == NULL)
			return (NULL);
		xp_skip(x);
		if (*x->p != ')') {
			expr_free(n);
			return (xp_fail(x, "expected ')'%s", ""));
		}
		x->p++;
		return (n);
	}
	if (isdigit((unsigned char)*x->p) || *x->p == '.')
		return (xp_number(x));
	if ((len = xp_ident(x)) == 0) {
		if (*x->p == '\0')
			return (xp_fail(x, "the expression ends too soon%s",
			    ""));
		return (xp_fail(x, "unexpected '%.1s'", x->p));
	}
	name = x->p;
	x->p += len;
	if (*x->p == '(') {
		x->depth++;
		n = xp_call(x, name, len);
		x->depth--;
		return (n);
	}
	for (i = x->nbound - 1; i >= 0; i--) {
		if (x->blen[i] == len && strncmp(x->bound[i], name, len) == 0)
			break;
	}
	if (i >= 0 || lesson_var_find(x->l, name, len) >= 0) {
		n = node_new(N_VAR);
		n->name = xstrndup(name, len);
		return (n);
	}
	snprintf(buf, sizeof buf, "%.*s", (int)len, name);
	if (func_find(buf) != NULL)
		return (xp_fail(x, "%s is a function: write it with "
		    "arguments in ()", buf));
	n = node_new(N_BUILTIN);
	if (builtin_find(buf, &n->ref) != 0) {
		free(n);
		x->p = name;
		return (xp_fail(x, "unknown name %s (not a parameter, readout "
		    "or earlier let:)", buf));
	}
	n->name = xstrdup(buf);
	return (n);
}

/* A primary, with where it is in the text. */
static struct node *
xp_primary(struct xparse *x)
{
	const char *start;

	xp_skip(x);
	start = x->p;
	return (xp_span(x, xp_primary1(x), start));
}

/* power := primary [^ unary] */
static struct node *
xp_unary(struct xparse *x);
static struct node *
xp_power(struct xparse *x)
{
	struct node *n, *p;
	const char *start;

	xp_skip(x);
	start = x->p;
	if ((n = xp_primary(x)) == NULL)
		return (NULL);
	xp_skip(x);
	if (*x->p != '^')
		return (n);
	x->p++;
	p = node_new(N_BIN);
	p->op = '^';
	p->arg[0] = n;
	x->depth++;
	p->arg[1] = x->depth > EXPR_DEPTH ? xp_fail(x, "the expression is "
	    "nested too deeply%s", "") : xp_unary(x);
	x->depth--;
	if (p->arg[1] == NULL) {
		expr_free(p);
		return (NULL);
	}
	return (xp_span(x, p, start));
}

/* unary := -unary | +unary | power */
static struct node *
xp_unary(struct xparse *x)
{
	struct node *n;
	const char *start;

	xp_skip(x);
	start = x->p;
	if (*x->p == '-' || *x->p == '+') {
		int neg = *x->p == '-';

		x->p++;
		if (x->depth >= EXPR_DEPTH)
			return (xp_fail(x, "the expression is nested too "
			    "deeply%s", ""));
		x->depth++;
		n = xp_unary(x);
		x->depth--;
		if (n == NULL)
			return (NULL);
		if (neg) {
			struct node *m = node_new(N_NEG);

			m->arg[0] = n;
			n = xp_span(x, m, start);
		}
		return (n);
	}
	return (xp_power(x));
}

/* A left-associative chain of binary operators from ops. */
static struct node *
xp_chain(struct xparse *x, const char *ops, struct node *(*sub)(struct xparse *))
{
	struct node *n, *b;
	const char *start;

	xp_skip(x);
	start = x->p;
	if ((n = sub(x)) == NULL)
		return (NULL);
	for (;;) {
		xp_skip(x);
		if (*x->p == '\0' || strchr(ops, *x->p) == NULL)
			return (n);
		b = node_new(N_BIN);
		b->op = *x->p++;
		b->arg[0] = n;
		if ((b->arg[1] = sub(x)) == NULL) {
			expr_free(b);
			return (NULL);
		}
		n = xp_span(x, b, start);
	}
}

/* term := unary { (*|/) unary } */
static struct node *
xp_term(struct xparse *x)
{
	return (xp_chain(x, "*/", xp_unary));
}

/* expr := term { (+|-) term } */
static struct node *
xp_expr(struct xparse *x)
{
	return (xp_chain(x, "+-", xp_term));
}

/* A comparison operator at x->p, or -1. */
static int
xp_cmpop(struct xparse *x)
{
	static const struct {
		const char *s;
		int op;
	} ops[] = {
		{ "<=", OP_LE }, { ">=", OP_GE }, { "==", OP_EQ },
		{ "!=", OP_NE }, { "<", OP_LT }, { ">", OP_GT }
	};
	size_t i;

	xp_skip(x);
	for (i = 0; i < sizeof ops / sizeof ops[0]; i++) {
		if (strncmp(x->p, ops[i].s, strlen(ops[i].s)) == 0) {
			x->p += strlen(ops[i].s);
			return (ops[i].op);
		}
	}
	return (-1);
}

/* cmp := expr OP expr [within TOL [%]] */
static struct node *
xp_cmp(struct xparse *x)
{
	struct node *n, *c;
	const char *start;
	int op;

	xp_skip(x);
	start = x->p;
	if ((n = xp_expr(x)) == NULL)
		return (NULL);
	if ((op = xp_cmpop(x)) < 0) {
		expr_free(n);
		return (xp_fail(x, "expected a comparison (==, <, >, <=, >=, "
		    "!=)%s", ""));
	}
	c = node_new(N_CMP);
	c->op = op;
	c->arg[0] = n;
	if ((c->arg[1] = xp_expr(x)) == NULL) {
		expr_free(c);
		return (NULL);
	}
	xp_span(x, c, start);	/* "K == 4 m", without its tolerance */
	if (xp_word(x, "within")) {
		if ((c->arg[2] = xp_expr(x)) == NULL) {
			expr_free(c);
			return (NULL);
		}
		xp_skip(x);
		if (*x->p == '%') {
			c->rel = 1;
			x->p++;
		}
	}
	if ((op == OP_EQ || op == OP_NE) && c->arg[2] == NULL) {
		expr_free(c);
		return (xp_fail(x, "== and != need a tolerance: "
		    "... within TOL or ... within PERCENT%%%s", ""));
	}
	if (c->arg[2] != NULL && op != OP_EQ && op != OP_NE) {
		expr_free(c);
		return (xp_fail(x, "within goes with == or != only%s", ""));
	}
	return (c);
}

/* conj := cmp { and cmp } */
static struct node *
xp_conj(struct xparse *x)
{
	struct node *n, *a;

	if ((n = xp_cmp(x)) == NULL)
		return (NULL);
	while (xp_word(x, "and")) {
		a = node_new(N_AND);
		a->arg[0] = n;
		if ((a->arg[1] = xp_cmp(x)) == NULL) {
			expr_free(a);
			return (NULL);
		}
		n = a;
	}
	return (n);
}

/* cond := conj { or conj } */
static struct node *
xp_cond(struct xparse *x)
{
	struct node *n, *a;

	if ((n = xp_conj(x)) == NULL)
		return (NULL);
	while (xp_word(x, "or")) {
		a = node_new(N_OR);
		a->arg[0] = n;
		if ((a->arg[1] = xp_conj(x)) == NULL) {
			expr_free(a);
			return (NULL);
		}
		n = a;
	}
	return (n);
}

struct node *
expr_parse(struct lesson *l, const char *text, int cond, char **cause)
{
	struct xparse x;
	struct node *n;

	memset(&x, 0, sizeof x);
	x.s = x.p = text;
	x.l = l;
	n = cond ? xp_cond(&x) : xp_expr(&x);
	if (n != NULL) {
		xp_skip(&x);
		if (*x.p != '\0') {
			expr_free(n);
			n = xp_fail(&x, "unexpected '%.1s'", x.p);
		}
	}
	if (n != NULL && expr_dim(l, n, text, NULL, &x.cause) != 0) {
		expr_free(n);
		n = NULL;
	}
	if (n == NULL)
		*cause = x.cause;
	return (n);
}

int
expr_name_taken(const char *name)
{
	static const char *const words[] = {
		"within", "and", "or", "in", "solve", "exists", NULL
	};
	int i;

	for (i = 0; words[i] != NULL; i++) {
		if (strcmp(words[i], name) == 0)
			return (1);
	}
	return (builtin_known(name) || func_find(name) != NULL);
}

int
expr_sources(const struct lesson *l, const struct node *n)
{
	int i, src = 0, v;

	if (n == NULL)
		return (0);
	switch (n->kind) {
	case N_BUILTIN:
		if (n->ref.ro != NULL)
			src = SRC_READOUT;
		else if (n->ref.par != NULL || strcmp(n->name, "W") == 0)
			src = SRC_PARAM;
		break;
	case N_VAR:
		v = lesson_var_find(l, n->name, strlen(n->name));
		src = v >= 0 ? l->var[v].src : 0;	/* a solve() unknown: 0 */
		break;
	case N_CALL:
		src = n->fn->sim ? SRC_SIM : 0;
		break;
	default:
		break;
	}
	for (i = 0; i < EXPR_ARGS; i++)
		src |= expr_sources(l, n->arg[i]);
	return (src);
}

int
expr_same(const struct node *a, const struct node *b)
{
	int i;

	if (a == NULL || b == NULL)
		return (a == b);
	if (a->kind != b->kind || a->op != b->op || a->num != b->num ||
	    a->unit != b->unit ||
	    a->fn != b->fn || a->nargs != b->nargs ||
	    (a->name == NULL) != (b->name == NULL) ||
	    (a->name != NULL && strcmp(a->name, b->name) != 0))
		return (0);
	for (i = 0; i < EXPR_ARGS; i++) {
		if (!expr_same(a->arg[i], b->arg[i]))
			return (0);
	}
	return (1);
}

const struct unit *
lesson_unit(const char *name)
{
	const struct unit *u;
	int i;

	for (i = 0; (u = units_at(i)) != NULL; i++) {
		if (strcmp(u->name, name) == 0)
			return (u);
	}
	return (NULL);
}

const char *
expr_cmp_name(int op)
{
	return (op >= 0 && op <= OP_NE ? cmp_names[op] : "?");
}
