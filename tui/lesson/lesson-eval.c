/*
 * lesson-eval.c -- evaluating an expression tree on the session as it is
 * now: names through lesson-func.c, let: values, solve() by bisection,
 * comparisons within their tolerance; the work of one step's expressions
 * is bounded and an interrupt stops it.
 */

#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lesson-int.h"
#include "tui/signals.h"
#include "tui/util.h"

/* The value of a let: or solve() variable. */
static int
eval_var(struct evalctx *c, const char *name, double *v)
{
	int i;

	for (i = c->nbound - 1; i >= 0; i--) {
		if (strcmp(c->bname[i], name) == 0) {
			*v = c->bval[i];
			return (0);
		}
	}
	i = lesson_var_find(c->l, name, strlen(name));
	if (i < 0 || !c->l->var[i].set) {
		xasprintf(&c->cause, "%s has no value yet (its let: line has "
		    "not run)", name);
		return (-1);
	}
	*v = c->l->var[i].value;
	return (0);
}

/* Evaluate f(x) for solve(), with the unknown bound to x. */
static int
eval_bound(struct evalctx *c, const struct node *n, double x, double *v)
{
	int rv;

	c->bname[c->nbound] = n->name;
	c->bval[c->nbound] = x;
	c->nbound++;
	rv = expr_eval(c, n->arg[2], v);
	c->nbound--;
	return (rv);
}

/* solve(X, LO, HI, F): the X in [LO, HI] where F = 0, by bisection. */
static int
eval_solve(struct evalctx *c, const struct node *n, double *v)
{
	double lo, hi, flo, fhi, mid, fmid;
	int i;

	if (c->nbound == EXPR_BOUND) {
		xasprintf(&c->cause, "solve: nested too deeply");
		return (-1);
	}
	if (expr_eval(c, n->arg[0], &lo) != 0 ||
	    expr_eval(c, n->arg[1], &hi) != 0)
		return (-1);
	if (!(lo < hi)) {
		xasprintf(&c->cause, "solve: need LO < HI (got %g, %g)", lo, hi);
		return (-1);
	}
	if (eval_bound(c, n, lo, &flo) != 0 || eval_bound(c, n, hi, &fhi) != 0)
		return (-1);
	if ((flo > 0) == (fhi > 0) && flo != 0 && fhi != 0) {
		xasprintf(&c->cause, "solve: no sign change of the expression "
		    "between %s = %g (%g) and %g (%g)", n->name, lo, flo, hi,
		    fhi);
		return (-1);
	}
	for (i = 0; i < 200 && hi - lo > 1e-13 * (fabs(lo) + fabs(hi)); i++) {
		mid = 0.5 * (lo + hi);
		if (eval_bound(c, n, mid, &fmid) != 0)
			return (-1);
		if (fmid == 0) {
			lo = hi = mid;
			break;
		}
		if ((fmid > 0) == (flo > 0)) {
			lo = mid;
			flo = fmid;
		} else
			hi = mid;
	}
	*v = 0.5 * (lo + hi);
	return (0);
}

/* Evaluate a binary operator. */
static int
eval_bin(struct evalctx *c, int op, double x, double y, double *v)
{
	switch (op) {
	case '+':
		*v = x + y;
		break;
	case '-':
		*v = x - y;
		break;
	case '*':
		*v = x * y;
		break;
	case '/':
		if (y == 0) {
			xasprintf(&c->cause, "division by zero");
			return (-1);
		}
		*v = x / y;
		break;
	default:
		*v = pow(x, y);
		break;
	}
	if (!isfinite(*v)) {
		xasprintf(&c->cause, "result out of range (%g %c %g)", x, op, y);
		return (-1);
	}
	return (0);
}

/* Evaluate a comparison: 1 true, 0 false. */
static int
eval_cmp(struct evalctx *c, const struct node *n, double *v)
{
	double x, y, tol = 0, d;

	if (expr_eval(c, n->arg[0], &x) != 0 ||
	    expr_eval(c, n->arg[1], &y) != 0)
		return (-1);
	if (n->arg[2] != NULL && expr_eval(c, n->arg[2], &tol) != 0)
		return (-1);
	if (n->rel)
		tol = fabs(y) * tol / 100;
	d = fabs(x - y);
	switch (n->op) {
	case OP_LT:
		*v = x < y;
		break;
	case OP_LE:
		*v = x <= y;
		break;
	case OP_GT:
		*v = x > y;
		break;
	case OP_GE:
		*v = x >= y;
		break;
	case OP_EQ:
		*v = d <= tol;
		break;
	default:
		*v = d > tol;
		break;
	}
	return (0);
}

int
expr_eval(struct evalctx *c, const struct node *n, double *v)
{
	double a[EXPR_ARGS], x;
	int i;

	/* A crafted expression must not hold the session: bound its work. */
	if (++c->work > EXPR_WORK_MAX) {
		if (c->cause == NULL)
			xasprintf(&c->cause, "too much work: a step's "
			    "expressions may evaluate at most %d terms",
			    EXPR_WORK_MAX);
		return (-1);
	}
	if ((c->work & 1023) == 0 && signals_interrupted()) {
		if (c->cause == NULL)
			xasprintf(&c->cause, "interrupted");
		return (-1);
	}
	switch (n->kind) {
	case N_NUM:
		*v = n->num;
		return (0);
	case N_BUILTIN:
		return (builtin_eval(c, n->name, &n->ref, v));
	case N_VAR:
		return (eval_var(c, n->name, v));
	case N_NEG:
		if (expr_eval(c, n->arg[0], &x) != 0)
			return (-1);
		*v = -x;
		return (0);
	case N_BIN:
		if (expr_eval(c, n->arg[0], &a[0]) != 0 ||
		    expr_eval(c, n->arg[1], &a[1]) != 0)
			return (-1);
		return (eval_bin(c, n->op, a[0], a[1], v));
	case N_CALL:
		c->work += EXPR_CALL_WORK;	/* a model run costs more */
		for (i = 0; i < n->nargs; i++) {
			if (expr_eval(c, n->arg[i], &a[i]) != 0)
				return (-1);
		}
		if (n->fn->fn(c, a, n->nargs, v) != 0)
			return (-1);
		if (!isfinite(*v)) {
			xasprintf(&c->cause, "%s: no finite value here",
			    n->fn->name);
			return (-1);
		}
		return (0);
	case N_SOLVE:
		return (eval_solve(c, n, v));
	case N_EXISTS:
		if (builtin_eval(c, n->name, &n->ref, &x) == 0) {
			*v = 1;
			return (0);
		}
		free(c->cause);
		c->cause = NULL;
		if (!c->s->ro_ok)
			return (builtin_eval(c, n->name, &n->ref, &x));
		c->missing[0] = '\0';
		*v = 0;
		return (0);
	case N_CMP:
		return (eval_cmp(c, n, v));
	case N_AND:
		if (expr_eval(c, n->arg[0], &a[0]) != 0 ||
		    expr_eval(c, n->arg[1], &a[1]) != 0)
			return (-1);
		*v = a[0] != 0 && a[1] != 0;
		return (0);
	case N_OR:
		if (expr_eval(c, n->arg[0], &a[0]) != 0 ||
		    expr_eval(c, n->arg[1], &a[1]) != 0)
			return (-1);
		*v = a[0] != 0 || a[1] != 0;
		return (0);
	}
	return (-1);
}

