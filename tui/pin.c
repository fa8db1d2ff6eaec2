/*
 * pin.c -- pinned cars: kept in the session under a label, compared with
 * the car of the moment, and listed (see pin.h).
 */

#include "config.h"

#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"

#include "fmt.h"
#include "lawtext.h"
#include "param.h"
#include "pin.h"
#include "util.h"

/* Is p a parameter of the car (not of the operating point or a plot)? */
static int
pin_param(const struct param *p)
{
	return (p->vehicle || p->off == offsetof(struct session, W) ||
	    p->off == offsetof(struct session, tyre) ||
	    p->off == offsetof(struct session, mu_f) ||
	    p->off == offsetof(struct session, mu_r));
}

/* The car of s as a pin. */
void
pin_take(const struct session *s, const char *label, struct pin *p)
{
	memset(p, 0, sizeof *p);
	snprintf(p->label, sizeof p->label, "%s", label);
	p->veh = s->veh;
	p->law = s->law;
	p->W = s->W;
	p->tyre = s->tyre;
	p->mu_f = s->mu_f;
	p->mu_r = s->mu_r;
	memcpy(p->preset, s->preset, sizeof p->preset);
}

/* A fresh session with the car of p; the rest as at the start. */
static void
pin_session(const struct pin *p, struct session *t)
{
	session_init(t);
	t->veh = p->veh;
	t->law = p->law;
	t->W = p->W;
	t->tyre = p->tyre;
	t->mu_f = p->mu_f;
	t->mu_r = p->mu_r;
	memcpy(t->preset, p->preset, sizeof t->preset);
	session_update(t);
}

/* The tyre of p. */
void
pin_tyre(const struct pin *p, struct tyre *ty)
{
	ty->kind = p->tyre >= 1 ? TYRE_FIALA : TYRE_LINEAR;
	ty->mu_f = p->mu_f;
	ty->mu_r = p->mu_r;
}

/* The pin labelled label, or NULL. */
const struct pin *
pin_find(const struct session *s, const char *label)
{
	int i;

	for (i = 0; i < s->npins; i++) {
		if (strcmp(s->pins[i].label, label) == 0)
			return (&s->pins[i]);
	}
	return (NULL);
}

/* Is label fit for a pin?  0, or -1 with *cause saying what is allowed. */
static int
pin_label_ok(const char *label, char **cause)
{
	const char *c;
	char *q;
	size_t n = strlen(label);
	int bad = 0;

	for (c = label; *c != '\0'; c++) {
		if (!((*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') ||
		    (*c >= '0' && *c <= '9') || *c == '_' || *c == '-'))
			bad = 1;
	}
	if (n == 0 || n > PIN_LABEL_MAX || bad || !((label[0] >= 'a' &&
	    label[0] <= 'z') || (label[0] >= 'A' && label[0] <= 'Z'))) {
		q = fmt_escape(label, n > 40 ? 40 : n);
		xasprintf(cause, "bad label '%s': a label is a letter and up "
		    "to %d more letters, digits, '_' or '-' (rigid, "
		    "no_compliance)", q, PIN_LABEL_MAX - 1);
		free(q);
		return (-1);
	}
	if (lawtext_find(label) != NULL || strcmp(label, "all") == 0) {
		xasprintf(cause, "bad label '%s': that is %s; --vs would not "
		    "know which is meant", label, strcmp(label, "all") == 0 ?
		    "the word unpin takes for every pin" : "a steer law's name");
		return (-1);
	}
	return (0);
}

/* Keep the car of s under label. */
const struct pin *
pin_add(struct session *s, const char *label, int *replaced, char **cause)
{
	char auto_label[PIN_LABEL_MAX + 1];
	int i, n;

	*replaced = 0;
	if (label == NULL) {
		for (n = 1; n < 100; n++) {
			snprintf(auto_label, sizeof auto_label, "pin%d", n);
			if (pin_find(s, auto_label) == NULL)
				break;
		}
		label = auto_label;
	} else if (pin_label_ok(label, cause) != 0)
		return (NULL);
	for (i = 0; i < s->npins; i++) {
		if (strcmp(s->pins[i].label, label) == 0) {
			pin_take(s, label, &s->pins[i]);
			*replaced = 1;
			return (&s->pins[i]);
		}
	}
	if (s->npins == SESSION_PINS) {
		xasprintf(cause, "at most %d pins; unpin one first (show pins "
		    "lists them)", SESSION_PINS);
		return (NULL);
	}
	pin_take(s, label, &s->pins[s->npins]);
	return (&s->pins[s->npins++]);
}

/* Remove the pin label, or all of them. */
int
pin_remove(struct session *s, const char *label, char **cause)
{
	int i;

	if (label == NULL) {
		s->npins = 0;
		return (0);
	}
	for (i = 0; i < s->npins; i++) {
		if (strcmp(s->pins[i].label, label) == 0)
			break;
	}
	if (i == s->npins) {
		if (s->npins == 0)
			xasprintf(cause, "no pin '%s': there are no pins", label);
		else
			xasprintf(cause, "no pin '%s' (show pins lists them)",
			    label);
		return (-1);
	}
	memmove(&s->pins[i], &s->pins[i + 1], (size_t)(s->npins - i - 1) *
	    sizeof s->pins[0]);
	s->npins--;
	return (0);
}

/* Append text to *buf, with ", " between items. */
static void
pin_append(char **buf, const char *text)
{
	char *n;

	xasprintf(&n, "%s%s%s", *buf, **buf != '\0' ? ", " : "", text);
	free(*buf);
	*buf = n;
}

/* What differs between p and the car of s, allocated; "" if nothing. */
static char *
pin_diff(const struct pin *pn, const struct session *s)
{
	const struct param *p;
	struct session t;
	char *buf, *a, *b, *item, *la, *lb;

	pin_session(pn, &t);
	buf = xstrdup("");
	for (p = param_table; p->name != NULL; p++) {
		if (!pin_param(p))
			continue;
		if (*(const double *)((const char *)&t + p->off) ==
		    *(const double *)((const char *)s + p->off))
			continue;
		a = param_format(p, &t);
		b = param_format(p, s);
		xasprintf(&item, "%s = %s (now %s)", p->name, a, b);
		pin_append(&buf, item);
		free(item);
		free(a);
		free(b);
	}
	la = lawtext_format(&pn->law, 4);
	lb = lawtext_format(&s->law, 4);
	if (strcmp(la, lb) != 0) {
		xasprintf(&item, "law %s (now %s)", la, lb);
		pin_append(&buf, item);
		free(item);
	}
	free(la);
	free(lb);
	return (buf);
}

/* Print the pins of s. */
void
pin_list(struct out *out, const struct session *s)
{
	char *d, *l;
	int i;

	if (s->npins == 0) {
		out_printf(out, "no pins (pin LABEL keeps the car as it is; "
		    "step r --vs LABEL draws it)\n");
		return;
	}
	out_printf(out, "pins (drawn with --vs LABEL; not kept in state "
	    "files):\n");
	for (i = 0; i < s->npins; i++) {
		d = pin_diff(&s->pins[i], s);
		l = lawtext_format(&s->pins[i].law, 4);
		out_printf(out, "  %-*s %s%s, law %s: %s%s\n", PIN_LABEL_MAX,
		    s->pins[i].label, s->pins[i].preset[0] != '\0' ?
		    s->pins[i].preset : "edited car",
		    s->pins[i].tyre >= 1 ? ", fiala tyres" : "", l,
		    *d != '\0' ? "differs in " : "the same as the car now",
		    d);
		free(l);
		free(d);
	}
}
