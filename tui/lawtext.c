/*
 * lawtext.c -- parsing and writing steer laws in the law command's syntax.
 */

#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"

#include "fmt.h"
#include "lawtext.h"
#include "units.h"
#include "util.h"

/* Find a law kind by name. */
const struct law_entry *
lawtext_find(const char *name)
{
	const struct law_entry *k;

	for (k = law_table; k->name != NULL; k++)
		if (strcmp(k->name, name) == 0)
			return (k);
	return (NULL);
}

/* The name of a law kind. */
const char *
lawtext_name(enum law_kind kind)
{
	const struct law_entry *k;

	if ((k = law_entry_of(kind)) == NULL)
		return ("unknown");
	return (k->name);
}

/* The names of the kinds with all of the flags, as "a, b, c"; allocated. */
char *
lawtext_names_with(int flags)
{
	const struct law_entry *k;
	struct buf b = { NULL, 0, 0 };

	buf_printf(&b, "%s", "");
	for (k = law_table; k->name != NULL; k++)
		if ((k->flags & flags) == flags)
			buf_printf(&b, "%s%s", b.len > 0 ? ", " : "", k->name);
	return (b.p);
}

/* Every law's name as an allocated "front, const, ...", for messages. */
char *
lawtext_names(void)
{
	return (lawtext_names_with(0));
}

/* Parse one number for the law, naming what it is on error. */
static int
lawtext_number(const char *s, const char *what, double *v, char **cause)
{
	const char *why;
	char *e;

	if (units_number(s, v, &why) != 0) {
		e = fmt_escape(s, strlen(s));
		xasprintf(cause, "%s must be a number (got \"%s\": %s)", what,
		    e, why);
		free(e);
		return (-1);
	}
	return (0);
}

const char *const lawtext_options[] = { "delay", "feedback", "lag", NULL };

/* Is w one of the option words that follow a law's own arguments? */
static int
lawtext_is_option(const char *w)
{
	const char *const *o;

	for (o = lawtext_options; *o != NULL; o++)
		if (strcmp(w, *o) == 0)
			return (1);
	return (0);
}

/* Parse a table point "X:Y" into x and y, scaled to SI. */
static int
lawtext_point(const char *w, int steer, double *x, double *y, char **cause)
{
	const char *colon, *why;
	char *xs, *e;
	int rv;

	colon = strchr(w, ':');
	if (colon == NULL || strchr(colon + 1, ':') != NULL)
		goto bad;
	xs = xstrndup(w, (size_t)(colon - w));
	rv = units_number(xs, x, &why);
	free(xs);
	if (rv != 0 || units_number(colon + 1, y, &why) != 0)
		goto bad;
	if (steer) {
		*x *= MDL_DEG;
		*y *= MDL_DEG;
	}
	return (0);

bad:
	e = fmt_escape(w, strlen(w));
	xasprintf(cause, "bad table point \"%s\" (want %s, for example %s)",
	    e, steer ? "DF:DR in deg" : "U:K with U in m/s",
	    steer ? "10:2.5" : "20:0.1");
	free(e);
	return (-1);
}

/* Parse a time option (delay, lag) with an optional s or ms. */
static int
lawtext_time(int argc, char **argv, int *i, const char *what, double *v,
    char **cause)
{
	const struct unit *un;
	char *e;

	if (*i + 1 >= argc) {
		xasprintf(cause, "%s needs a time in s", what);
		return (-1);
	}
	if (lawtext_number(argv[*i + 1], what, v, cause) != 0)
		return (-1);
	*i += 2;
	if (*i < argc && (un = units_find(UNIT_TIME, argv[*i])) != NULL) {
		*v *= un->si;
		(*i)++;
	} else if (*i < argc && !lawtext_is_option(argv[*i])) {
		e = fmt_escape(argv[*i], strlen(argv[*i]));
		xasprintf(cause, "unexpected \"%s\" after %s (units: s, ms)",
		    e, what);
		free(e);
		return (-1);
	}
	if (*v < 0.0) {
		xasprintf(cause, "%s must be >= 0 s", what);
		return (-1);
	}
	return (0);
}

/* Read a user table's points from argv[*i] on into l. */
static int
lawtext_points(const struct law_entry *k, int argc, char **argv, int *i,
    struct law *l, char **cause)
{
	l->n = 0;
	for (; *i < argc && !lawtext_is_option(argv[*i]); (*i)++) {
		if (l->n == LAW_TABLE_MAX) {
			xasprintf(cause, "a table has at most %d points",
			    LAW_TABLE_MAX);
			return (-1);
		}
		if (lawtext_point(argv[*i], k->points == LAW_PTS_STEER,
		    &l->x[l->n], &l->y[l->n], cause) != 0)
			return (-1);
		l->n++;
	}
	if (l->n == 0) {
		xasprintf(cause, "%s needs points: law %s %s", k->name,
		    k->name, k->args);
		return (-1);
	}
	return (0);
}

/*
 * Read the law's own arguments (a ratio, a frequency, table points) from
 * argv[*i] on into l, leaving *i at the first word after them; 0 or -1.
 */
static int
lawtext_args(const struct law_entry *k, int argc, char **argv, int *i,
    struct law *l, char **cause)
{
	switch (k->arg) {
	case LAW_ARG_NONE:
		break;
	case LAW_ARG_RATIO:
		if (*i >= argc || lawtext_is_option(argv[*i])) {
			xasprintf(cause, "%s needs a ratio: law %s %s",
			    k->name, k->name, k->args);
			return (-1);
		}
		if (lawtext_number(argv[(*i)++], "K", &l->k, cause) != 0)
			return (-1);
		break;
	case LAW_ARG_FREQ:
		if (*i < argc && !lawtext_is_option(argv[*i])) {
			if (lawtext_number(argv[(*i)++], "F", &l->f_eq,
			    cause) != 0)
				return (-1);
			if (*i < argc &&
			    units_find(UNIT_FREQ, argv[*i]) != NULL)
				(*i)++;
		}
		break;
	}
	if (k->flags & LAW_F_USER)
		return (lawtext_points(k, argc, argv, i, l, cause));
	return (0);
}

/* Read the options (delay, lag, feedback) from argv[i] on into l; 0 or -1. */
static int
lawtext_opts(const struct law_entry *k, int argc, char **argv, int i,
    struct law *l, char **cause)
{
	int have_delay = 0, have_lag = 0, have_fb = 0;
	char *e;

	while (i < argc) {
		if (strcmp(argv[i], "delay") == 0 && !have_delay) {
			have_delay = 1;
			if (lawtext_time(argc, argv, &i, "delay", &l->delay,
			    cause) != 0)
				return (-1);
		} else if (strcmp(argv[i], "lag") == 0 && !have_lag) {
			have_lag = 1;
			if (lawtext_time(argc, argv, &i, "lag", &l->lag,
			    cause) != 0)
				return (-1);
		} else if (strcmp(argv[i], "feedback") == 0 && !have_fb) {
			have_fb = 1;
			if (i + 1 >= argc) {
				xasprintf(cause, "feedback needs a gain KR "
				    "[rad per rad/s]");
				return (-1);
			}
			if (lawtext_number(argv[i + 1], "feedback", &l->kr,
			    cause) != 0)
				return (-1);
			i += 2;
			if (i < argc && strcmp(argv[i], "s") == 0)
				i++;
		} else {
			e = fmt_escape(argv[i], strlen(argv[i]));
			if (lawtext_is_option(argv[i]))
				xasprintf(cause, "%s given twice", e);
			else
				xasprintf(cause, "unexpected \"%s\" (usage: "
				    "law %s%s%s [delay T] [lag T] [feedback KR])",
				    e, k->name, *k->args != '\0' ? " " : "",
				    k->args);
			free(e);
			return (-1);
		}
	}
	return (0);
}

/* Parse a law command's words into a validated law. */
int
lawtext_parse(int argc, char **argv, struct law *out, char **cause)
{
	const struct law_entry *k;
	struct law l;
	const char *why;
	char *e, *names;
	int i;

	if (argc < 1) {
		xasprintf(cause, "no law given");
		return (-1);
	}
	if ((k = lawtext_find(argv[0])) == NULL) {
		names = lawtext_names();
		e = fmt_escape(argv[0], strlen(argv[0]));
		xasprintf(cause, "unknown law: %s (laws: %s)", e, names);
		free(e);
		free(names);
		return (-1);
	}
	law_init(&l, k->kind);
	i = 1;
	if (lawtext_args(k, argc, argv, &i, &l, cause) != 0 ||
	    lawtext_opts(k, argc, argv, i, &l, cause) != 0)
		return (-1);
	if (law_validate(&l, &why) != 0) {
		xasprintf(cause, "%s", why);
		return (-1);
	}
	*out = l;
	return (0);
}

/* Append " WORD" to an allocated string. */
static void
lawtext_add(char **s, const char *fmt, const char *word)
{
	char *t;

	xasprintf(&t, fmt, *s, word);
	free(*s);
	*s = t;
}

/* Write a law back in the law command's syntax. */
char *
lawtext_format(const struct law *l, int digits)
{
	const struct law_entry *k;
	char a[FMT_NUMLEN], b[FMT_NUMLEN], *pt, *s;
	int i;

	if ((k = law_entry_of(l->kind)) == NULL)
		return (xstrdup(lawtext_name(l->kind)));
	s = xstrdup(k->name);
	switch (k->arg) {
	case LAW_ARG_NONE:
		break;
	case LAW_ARG_RATIO:
		lawtext_add(&s, "%s %s", fmt_num_digits(a, l->k, digits));
		break;
	case LAW_ARG_FREQ:
		lawtext_add(&s, "%s %s Hz", fmt_num_digits(a, l->f_eq, digits));
		break;
	}
	for (i = 0; (k->flags & LAW_F_USER) && i < l->n && i < LAW_TABLE_MAX;
	    i++) {
		if (k->points == LAW_PTS_STEER) {
			fmt_num_digits(a, l->x[i] / MDL_DEG, digits);
			fmt_num_digits(b, l->y[i] / MDL_DEG, digits);
		} else {
			fmt_num_digits(a, l->x[i], digits);
			fmt_num_digits(b, l->y[i], digits);
		}
		xasprintf(&pt, "%s:%s", a, b);
		lawtext_add(&s, "%s %s", pt);
		free(pt);
	}
	if (l->delay != 0.0)
		lawtext_add(&s, "%s delay %s s",
		    fmt_num_digits(a, l->delay, digits));
	if (l->lag != 0.0)
		lawtext_add(&s, "%s lag %s s", fmt_num_digits(a, l->lag, digits));
	if (l->kr != 0.0)
		lawtext_add(&s, "%s feedback %s",
		    fmt_num_digits(a, l->kr, digits));
	return (s);
}
