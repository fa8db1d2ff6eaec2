/*
 * lesson-text.c -- the text of a lesson that a student reads: the {EXPR}
 * parts of narration, tasks, questions, hints and solutions filled in
 * with the model's values (and those of commands, in full), the pieces
 * each item adds to a step's text, and its wrapping in a transcript.
 * The values are filled in when a line is shown, so that every number
 * shown comes from the model in the state of that moment.
 */

#include "config.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lesson-int.h"
#include "tui/fmt.h"
#include "tui/out.h"
#include "tui/util.h"

#define LESSON_WRAP	76	/* transcript narration width */

/* Append n bytes of s to the growing string *out. */
static void
text_append(char **out, const char *s, size_t n)
{
	char *tmp;

	xasprintf(&tmp, "%s%.*s", *out, (int)n, s);
	free(*out);
	*out = tmp;
}

/*
 * The digits of "{EXPR:N}": cut ":N" off inner (len bytes) and return N,
 * 0 when there is none, or -1 when it is not 1 to 17.
 */
static int
text_digits(const char *inner, size_t *len)
{
	const char *colon = memchr(inner, ':', *len), *q;
	int n = 0;

	if (colon == NULL)
		return (0);
	for (q = colon + 1; q < inner + *len && *q == ' '; q++)
		;
	if (q == inner + *len)
		return (-1);
	for (; q < inner + *len && isdigit((unsigned char)*q); q++) {
		n = n * 10 + (*q - '0');
		if (n > 17)
			return (-1);
	}
	while (q < inner + *len && *q == ' ')
		q++;
	if (q != inner + *len || n < 1)
		return (-1);
	*len = (size_t)(colon - inner);
	return (n);
}

/*
 * The unit of "{EXPR in UNIT}": cut " in UNIT" off inner (len bytes) and
 * set *u, NULL when there is none; -1 with *cause when UNIT is not one.
 */
static int
text_unit(char *inner, size_t *len, const struct unit **u, char **cause)
{
	char *q, *name, *end;

	*u = NULL;
	if (*len >= 3 && strcmp(inner + *len - 3, " in") == 0) {
		xasprintf(cause, "in what unit? write {EXPR in UNIT}, such "
		    "as {K in deg/g}");
		return (-1);
	}
	for (q = inner + *len; q > inner; q--) {
		if (strncmp(q - 1, " in ", 4) == 0 && q - 1 + 4 <= inner +
		    *len)
			break;
	}
	if (q == inner)
		return (0);
	name = q + 3;
	name += strspn(name, " ");
	for (end = inner + *len; end > name && end[-1] == ' '; end--)
		;
	*end = '\0';
	if ((*u = lesson_unit(name)) == NULL) {
		xasprintf(cause, "%s is not a unit (write {EXPR in UNIT} with "
		    "a unit such as deg/g, deg/kN, 1/km, km/h)", name);
		return (-1);
	}
	*len = (size_t)(q - 1 - inner);
	inner[*len] = '\0';
	return (0);
}

/*
 * May n (text), of dimension d, be shown in unit u?  0, or -1 with
 * *cause naming both.
 */
static int
text_unit_agrees(const struct dim *d, const struct unit *u, const char *text,
    char **cause)
{
	struct dim du = dim_of_unit(u);
	char sa[128], sb[128];

	if (d->kind != DIM_KNOWN || d->soft || dim_agree(d, &du))
		return (0);
	dim_say(sa, sizeof sa, d, 1);
	dim_say(sb, sizeof sb, &du, 0);
	xasprintf(cause, "%s cannot be shown in %s: %s is %s, %s is %s",
	    text, u->name, text, sa, u->name, sb);
	return (-1);
}

int
text_interp(struct lesson *l, struct evalctx *c, const char *text,
    int command, char **res, char **cause)
{
	const char *q = text, *end;
	char *out = xstrdup(""), *inner, *why, num[FMT_NUMLEN + 32];
	const struct unit *u;
	struct node *n;
	struct dim d;
	size_t len, whole;
	double v;
	int digits;

	*cause = NULL;
	while (*(end = q + strcspn(q, "{}")) != '\0') {
		text_append(&out, q, (size_t)(end - q));
		if (end[0] == end[1]) {		/* {{ or }}: a brace */
			text_append(&out, end, 1);
			q = end + 2;
			continue;
		}
		if (*end == '}') {
			xasprintf(cause, "'}' without '{' (write }} for a "
			    "brace)");
			break;
		}
		whole = len = strcspn(end + 1, "{}");
		if (end[1 + len] != '}') {
			xasprintf(cause, "'{' without '}' on the line (write "
			    "{{ for a brace)");
			break;
		}
		inner = xstrndup(end + 1, len);
		q = end + 2 + len;
		if ((digits = text_digits(inner, &len)) < 0 ||
		    (digits > 0 && command)) {
			xasprintf(cause, "in {%s}: %s", inner, digits < 0 ?
			    "the digits after ':' are 1 to 17" : "a command "
			    "takes the value in full: no :N");
			free(inner);
			break;
		}
		inner[len] = '\0';
		why = NULL;
		if (text_unit(inner, &len, &u, &why) != 0) {
			xasprintf(cause, "in {%.*s}: %s", (int)whole, end + 1,
			    why);
			free(why);
			free(inner);
			break;
		}
		n = expr_parse(l, inner, 0, &why);
		if (n != NULL && u != NULL && (expr_dim(l, n, inner, &d,
		    &why) != 0 || text_unit_agrees(&d, u, inner, &why) != 0)) {
			expr_free(n);
			n = NULL;
		}
		if (n != NULL && c != NULL && expr_eval(c, n, &v) != 0) {
			why = c->cause != NULL ? c->cause :
			    xstrdup("cannot be evaluated");
			c->cause = NULL;
		}
		expr_free(n);
		if (why != NULL) {
			xasprintf(cause, "in {%.*s}: %s", (int)whole, end + 1,
			    why);
			free(why);
			free(inner);
			break;
		}
		if (c != NULL) {
			if (u != NULL)
				v /= u->si;
			if (command)
				snprintf(num, sizeof num, "%.17g", v);
			else
				fmt_num_digits(num, v, digits > 0 ? digits : 4);
			if (u != NULL) {
				strcat(num, " ");
				strcat(num, u->name);
			}
			text_append(&out, num, strlen(num));
		}
		free(inner);
	}
	if (*cause != NULL) {
		free(out);
		return (-1);
	}
	text_append(&out, q, strlen(q));
	if (res != NULL)
		*res = out;
	else
		free(out);
	return (0);
}

/*
 * The piece of a step's text that item it shows, with text as its text
 * (its values filled in, or as written), allocated; NULL for an item
 * that shows nothing.
 */
char *
text_piece(const struct item *it, const char *text)
{
	char *piece = NULL;

	switch (it->kind) {
	case IT_TEXT:
		piece = xstrdup(text);
		break;
	case IT_CMD:
		xasprintf(&piece, "> %s", text);
		break;
	case IT_FIGURE:
		xasprintf(&piece, "%s: %s", it->tags, text);
		break;
	case IT_TASK:
		xasprintf(&piece, "Task: %s", text);
		break;
	case IT_HINT:
		xasprintf(&piece, "Hint: %s", text);
		break;
	case IT_PREDICT:
	case IT_ASK:
		xasprintf(&piece, "%s%s%s%s: %s", it->kind == IT_ASK ?
		    "Question" : "Predict", it->unit != NULL ? " (in " : "",
		    it->unit != NULL ? it->unit->name : "", it->unit != NULL ?
		    ")" : "", text);
		break;
	default:
		break;
	}
	return (piece);
}

void
text_add(char **t, int *prev, const struct item *it, char *piece)
{
	char *tmp;

	if (piece == NULL)
		return;
	if (*t == NULL)
		*t = xstrdup("");
	xasprintf(&tmp, "%s%s%s", *t, **t == '\0' ? "" : (*prev == IT_CMD &&
	    it->kind == IT_CMD) ? "\n" : "\n\n", piece);
	free(*t);
	free(piece);
	*t = tmp;
	*prev = (int)it->kind;
}

/*
 * Print text wrapped at LESSON_WRAP columns, or at the output's width when
 * that is narrower (a pop-up), with a prefix on each line.
 */
void
text_wrap(struct out *o, const char *prefix, const char *text)
{
	const char *p = text, *q, *brk;
	size_t cols = LESSON_WRAP, width;
	int first = 1;

	if (o->width > 0 && (size_t)o->width < cols)
		cols = (size_t)o->width;
	width = cols > strlen(prefix) + 16 ? cols - strlen(prefix) : 16;

	while (*p != '\0') {
		brk = NULL;
		for (q = p; *q != '\0' && *q != '\n'; q++) {
			if (*q == ' ' && (size_t)(q - p) <= width)
				brk = q;
			if ((size_t)(q - p) >= width && brk != NULL)
				break;
		}
		if (*q == '\0' || *q == '\n' || brk == NULL)
			brk = q;
		out_printf(o, "%*s%.*s\n", first ? 0 : (int)strlen(prefix),
		    first ? prefix : "", (int)(brk - p), p);
		first = 0;
		p = brk;
		if (*p == ' ' || *p == '\n')
			p++;
	}
}
