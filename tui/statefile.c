/*
 * statefile.c -- the session save file: its fields, writing a session
 * as its text and reading one back, save, load and the resume file.
 * Writing files atomically and the state directory are statefile-io.c's.
 *
 * The save file is text.  Its first line that is neither blank nor a
 * comment is "steerlab-state VERSION"; every other line is blank, a
 * comment starting with '#', or
 *
 *	NAME = VALUE... [UNIT]
 *
 * with one or more numbers (plain decimal: no hex, nan, inf or
 * out-of-range values; always '.' as the decimal point) followed by the
 * unit, or for "law" and "preset" a single word.  Version 1 knows:
 *
 *	preset = table1			last preset loaded (a word)
 *	M = 1360 kg			the vehicle: M a b I Caf Car Cf Cr
 *	a = 1.194 m			(units kg, m, kg m^2, N/rad, rad/N)
 *	u = 25 m/s			forward speed
 *	df = 0.01745 rad		front steer step (rad or deg)
 *	law = zs			front const zs honda speed-table
 *					steer-table phase
 *	law.k = 0.2 -			ratio of the const law
 *	law.f_eq = 1 Hz			phase law: frequency of equal lags
 *	law.delay = 0 s			rear-path delay
 *	law.lag = 0 s			rear-path first-order lag
 *	law.kr = 0 s			yaw-rate feedback [rad per rad/s]
 *	law.x = 10 20 30 m/s		table abscissae: m/s, or rad or deg
 *	law.y = -0.2 0 0.3 -		table ordinates: -, or rad or deg
 *
 * Version 2 adds:
 *
 *	f_lag = 1 Hz			where lag_r and lag_Ay are read
 *
 * Version 3 adds:
 *
 *	t_end = 0 s			the step plots' time axis; 0: free
 *
 * Version 4 adds:
 *
 *	W = 1.7 m			the vehicle's width, for the courses
 *
 * The fields are not listed here but drawn from the tables: every row of
 * param_table[] whose "saved" column names the format it came in, the
 * law by its name in law_table[], and the law's settings in
 * sf_law_fields[]; numbers are read by units_number() like typed ones.
 *
 * Units are required where the quantity has one ("-" or nothing for a
 * pure number).  A field may appear once; a field not given keeps the
 * paper's starting value.  Every field keeps its meaning in later
 * versions, which may only add fields: so any version reads the files of
 * earlier versions, and reads a later version's file when it holds only
 * fields it knows, and otherwise names the field it does not know.
 */

#include "config.h"

#include <sys/stat.h>

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"

#include "fmt.h"
#include "lawtext.h"
#include "param.h"
#include "policy.h"
#include "statefile.h"
#include "units.h"
#include "util.h"

#define STATEFILE_LINE_MAX	4096	/* longest line accepted [bytes] */
#define STATEFILE_RESUME	"resume.state"

/*
 * The fields of the file come from the tables: every parameter of
 * param_table[] with a "saved since" format, the law by its name in
 * law_table[], and the law's own settings below.  A number is
 * written in the SI unit of its dimension (units_si()).
 */
enum sf_kind {
	SF_NUMBER,	/* one number with a unit */
	SF_LIST,	/* table values with a unit */
	SF_WORD		/* a word: law or preset */
};

struct sf_field {
	const char *name;	/* as in the file: "M", "law.k" */
	enum sf_kind kind;
	enum unit_dim dim;	/* a number's; a list's depends on the law */
	size_t off;		/* of a number's SI double in struct session */
	int y;			/* a list: law.y rather than law.x */
	int since;		/* the format it came in */
	const char *const *choice;	/* a parameter's words (the tyre), or NULL */
};

#define SF_OFF(f)	offsetof(struct session, f)

/*
 * The words, and the law's settings after its name, each with the format
 * it came in: a new field takes a new format (STATEFILE_VERSION + 1),
 * since a reader of the formats before refuses a field it does not know.
 */
static const struct sf_field sf_preset = {
	"preset", SF_WORD, UNIT_NONE, 0, 0, 1, NULL
};
static const struct sf_field sf_law = { "law", SF_WORD, UNIT_NONE, 0, 0, 1,
    NULL };
static const struct sf_field sf_law_fields[] = {
	{ "law.k", SF_NUMBER, UNIT_NONE, SF_OFF(law.k), 0, 1, NULL },
	{ "law.f_eq", SF_NUMBER, UNIT_FREQ, SF_OFF(law.f_eq), 0, 1, NULL },
	{ "law.delay", SF_NUMBER, UNIT_TIME, SF_OFF(law.delay), 0, 1, NULL },
	{ "law.lag", SF_NUMBER, UNIT_TIME, SF_OFF(law.lag), 0, 1, NULL },
	{ "law.kr", SF_NUMBER, UNIT_TIME, SF_OFF(law.kr), 0, 1, NULL },	/* rad per rad/s */
	{ "law.x", SF_LIST, UNIT_NONE, 0, 0, 1, NULL },
	{ "law.y", SF_LIST, UNIT_NONE, 0, 1, 1, NULL },
};
#define SF_NLAW	(sizeof sf_law_fields / sizeof sf_law_fields[0])

/* What the loader builds before it touches the session. */
struct sf_state {
	struct session s;	/* the starting values, then the file's */
	int nx, ny;
	double x[LAW_TABLE_MAX], y[LAW_TABLE_MAX];
	int xline, yline;	/* lines of law.x, law.y */
	int *seen;		/* the line of each field, by index; 0: not given */
	int lawid;		/* the index of the law field */
	int version;
	int lineno;
};

/*
 * The i-th field in the order the file is written: preset, the saved
 * parameters, law, then the law's settings.  -1 past the end.
 */
static int
sf_field_at(size_t i, struct sf_field *f)
{
	const struct param *p;

	if (i-- == 0) {
		*f = sf_preset;
		return (0);
	}
	for (p = param_table; p->name != NULL; p++) {
		if (p->saved == 0 || i-- != 0)
			continue;
		f->name = p->name;
		f->kind = p->choice != NULL ? SF_WORD : SF_NUMBER;
		f->dim = p->dim;
		f->off = p->off;
		f->y = 0;
		f->since = p->saved;
		f->choice = p->choice;
		return (0);
	}
	if (i-- == 0) {
		*f = sf_law;
		return (0);
	}
	if (i >= SF_NLAW)
		return (-1);
	*f = sf_law_fields[i];
	return (0);
}

/* The name of the i-th field and the format it came in; NULL past the end. */
const char *
statefile_field(size_t i, int *since)
{
	struct sf_field f;

	if (sf_field_at(i, &f) != 0)
		return (NULL);
	*since = f.since;
	return (f.name);
}

/* Find a field by name: its index, or -1. */
static int
sf_find(const char *name, struct sf_field *f)
{
	size_t i;

	for (i = 0; sf_field_at(i, f) == 0; i++) {
		if (strcmp(f->name, name) == 0)
			return ((int)i);
	}
	return (-1);
}

/* How many fields the file has. */
static size_t
sf_nfields(void)
{
	struct sf_field f;
	size_t n;

	for (n = 0; sf_field_at(n, &f) == 0; n++)
		;
	return (n);
}

/* The double a number field sets in s. */
static double *
sf_value(struct session *s, const struct sf_field *f)
{
	return ((double *)((char *)s + f->off));
}

/* The dimension of a table's x or y values: by what the law's table holds. */
static enum unit_dim
sf_list_dim(enum law_kind kind, int y)
{
	const struct law_entry *e = law_entry_of(kind);

	if (e != NULL && e->points == LAW_PTS_SPEED)
		return (y ? UNIT_NONE : UNIT_SPEED);
	return (UNIT_ANGLE);
}

/* ---------------------------------------------------------- formatting */

/*
 * Append a number that reads back to the same double, always with '.'
 * as the decimal point whatever LC_NUMERIC says.
 */
static void
sf_number(struct buf *b, double v)
{
	char num[64], *p;

	snprintf(num, sizeof num, "%.17g", v);
	for (p = num; *p != '\0'; p++) {
		if (*p == ',')
			*p = '.';
	}
	buf_printf(b, "%s", num);
}

/* Is s a word the file may hold (law and preset names)? */
static int
sf_is_word(const char *s)
{
	if (*s == '\0')
		return (0);
	for (; *s != '\0'; s++) {
		if (!isalnum((unsigned char)*s) && strchr("._+-", *s) == NULL)
			return (0);
	}
	return (1);
}

/* Is the law a table law, with law.x and law.y? */
static int
sf_is_table(enum law_kind kind)
{
	const struct law_entry *e = law_entry_of(kind);

	return (e != NULL && (e->flags & LAW_F_USER) != 0);
}

/* Append one field's line, or nothing when the session has no value. */
static void
sf_format_field(struct buf *b, const struct session *s,
    const struct sf_field *f)
{
	const struct law *l = &s->law;
	int j;

	switch (f->kind) {
	case SF_WORD:
		if (f->choice != NULL)
			buf_printf(b, "%s = %s\n", f->name,
			    f->choice[(int)*sf_value((struct session *)s, f)]);
		else if (strcmp(f->name, sf_law.name) == 0)
			buf_printf(b, "law = %s\n", lawtext_name(l->kind));
		else if (sf_is_word(s->preset))
			buf_printf(b, "preset = %s\n", s->preset);
		break;
	case SF_LIST:
		if (!sf_is_table(l->kind) || l->n <= 0 || l->n > LAW_TABLE_MAX)
			break;
		buf_printf(b, "%s =", f->name);
		for (j = 0; j < l->n; j++) {
			buf_printf(b, " ");
			sf_number(b, f->y ? l->y[j] : l->x[j]);
		}
		buf_printf(b, " %s\n", units_si(sf_list_dim(l->kind, f->y)));
		break;
	case SF_NUMBER:
		buf_printf(b, "%s = ", f->name);
		sf_number(b, *sf_value((struct session *)s, f));
		buf_printf(b, " %s\n", units_si(f->dim));
		break;
	}
}

char *
statefile_format(const struct session *s)
{
	struct buf b = { NULL, 0, 0 };
	struct sf_field f;
	size_t i;

	buf_printf(&b, "steerlab-state %d\n", STATEFILE_VERSION);
	buf_printf(&b, "# %s session state; see steerlab(1), save and load\n",
	    PACKAGE_STRING);
	for (i = 0; sf_field_at(i, &f) == 0; i++)
		sf_format_field(&b, s, &f);
	return (b.p);
}

/* ------------------------------------------------------------- parsing */

/* Does the token look like the start of a number? */
static int
sf_numberish(const char *s)
{
	if (*s == '+' || *s == '-')
		s++;
	if (*s == '.')
		s++;
	return (isdigit((unsigned char)*s));
}

/*
 * Check the unit got for a number of dimension dim and give its factor
 * to SI: the SI unit, and deg besides rad for an angle.  -1 when it is
 * not accepted, with *want naming the units that are.
 */
static int
sf_unit_factor(enum unit_dim dim, const char *got, double *factor,
    const char **want)
{
	*factor = 1;
	*want = units_si(dim);
	if (dim == UNIT_NONE)
		return (*got == '\0' || strcmp(got, "-") == 0 ? 0 : -1);
	if (dim == UNIT_ANGLE) {
		*want = "rad or deg";
		if (strcmp(got, "deg") == 0) {
			*factor = MDL_DEG;
			return (0);
		}
		return (strcmp(got, "rad") == 0 ? 0 : -1);
	}
	return (strcmp(got, *want) == 0 ? 0 : -1);
}

/* Split off the next space-separated token of *p, or NULL at the end. */
static char *
sf_token(char **p)
{
	char *s = *p, *t;

	while (*s == ' ' || *s == '\t')
		s++;
	if (*s == '\0') {
		*p = s;
		return (NULL);
	}
	t = s;
	while (*s != '\0' && *s != ' ' && *s != '\t')
		s++;
	if (*s != '\0')
		*s++ = '\0';
	*p = s;
	return (t);
}

/* Say that tok, a value of field name, is not a number. */
static int
sf_not_number(const char *name, const char *tok, char **why)
{
	char *q;

	q = policy_quote(tok);
	xasprintf(why, "%s: %s is not a finite decimal number", name, q);
	free(q);
	return (-1);
}

/* The word of a preset or law line: one word, stored in st. */
static int
sf_parse_word(struct sf_state *st, const struct sf_field *f, char *p,
    char **why)
{
	const struct law_entry *k;
	char *tok, *q, *names;
	int i;

	tok = sf_token(&p);
	if (tok == NULL || sf_token(&p) != NULL || !sf_is_word(tok)) {
		xasprintf(why, "%s: expected one word", f->name);
		return (-1);
	}
	if (f->choice != NULL) {
		for (i = 0; f->choice[i] != NULL; i++)
			if (strcmp(tok, f->choice[i]) == 0) {
				*sf_value(&st->s, f) = i;
				return (0);
			}
		q = policy_quote(tok);
		xasprintf(why, "%s: unknown word %s (%s or %s)", f->name, q,
		    f->choice[0], f->choice[1]);
		free(q);
		return (-1);
	}
	if (strcmp(f->name, sf_preset.name) == 0) {
		if (strlen(tok) >= sizeof st->s.preset) {
			xasprintf(why, "preset: name longer than %zu "
			    "characters", sizeof st->s.preset - 1);
			return (-1);
		}
		memcpy(st->s.preset, tok, strlen(tok) + 1);
		return (0);
	}
	if ((k = lawtext_find(tok)) == NULL) {
		q = policy_quote(tok);
		names = lawtext_names();
		xasprintf(why, "law: unknown law %s (%s)", q, names);
		free(names);
		free(q);
		return (-1);
	}
	/* A law line starts that law from its defaults. */
	law_init(&st->s.law, k->kind);
	return (0);
}

/*
 * The numbers of a number or list line, up to the unit: into vals, *n
 * of them; *p is left at the unit.
 */
static int
sf_parse_values(const struct sf_field *f, char **p, double *vals, int *n,
    char **why)
{
	const char *reason;
	char *tok;
	int max = f->kind == SF_LIST ? LAW_TABLE_MAX : 1;

	for (*n = 0;; (*n)++) {
		while (**p == ' ' || **p == '\t')
			(*p)++;
		if (**p == '\0' || !sf_numberish(*p))
			break;
		tok = sf_token(p);
		if (*n == max) {
			if (f->kind == SF_LIST)
				xasprintf(why, "%s: more than %d values",
				    f->name, LAW_TABLE_MAX);
			else
				xasprintf(why, "%s: expected one value",
				    f->name);
			return (-1);
		}
		if (units_number(tok, &vals[*n], &reason) != 0)
			return (sf_not_number(f->name, tok, why));
	}
	if (*n > 0)
		return (0);
	if ((tok = sf_token(p)) == NULL) {
		xasprintf(why, "%s: expected a number", f->name);
		return (-1);
	}
	return (sf_not_number(f->name, tok, why));
}

/* The values and unit of a number or list line, stored in st. */
static int
sf_parse_numbers(struct sf_state *st, const struct sf_field *f, char *p,
    char **why)
{
	double vals[LAW_TABLE_MAX], factor, *dst;
	enum unit_dim dim = f->dim;
	const char *want;
	char *unit, *q;
	int i, n;

	if (sf_parse_values(f, &p, vals, &n, why) != 0)
		return (-1);
	unit = p;
	for (q = unit + strlen(unit); q > unit && (q[-1] == ' ' ||
	    q[-1] == '\t'); q--)
		q[-1] = '\0';
	if (f->kind == SF_LIST)
		dim = sf_list_dim(st->s.law.kind, f->y);
	if (sf_unit_factor(dim, unit, &factor, &want) != 0) {
		/* Table units depend on the law, which must come first. */
		if (f->kind == SF_LIST && st->seen[st->lawid] == 0) {
			xasprintf(why, "%s: the law line must come before the "
			    "table", f->name);
			return (-1);
		}
		q = policy_quote(unit);
		xasprintf(why, "%s: unit must be %s (got %s)", f->name, want,
		    *unit == '\0' ? "none" : q);
		free(q);
		return (-1);
	}
	if (f->kind == SF_NUMBER) {
		*sf_value(&st->s, f) = vals[0] * factor;
		return (0);
	}
	dst = f->y ? st->y : st->x;
	for (i = 0; i < n; i++)
		dst[i] = vals[i] * factor;
	if (f->y) {
		st->ny = n;
		st->yline = st->lineno;
	} else {
		st->nx = n;
		st->xline = st->lineno;
	}
	return (0);
}

/* Parse one "NAME = VALUE [UNIT]" line into st; -1 and *why on error. */
static int
sf_parse_line(struct sf_state *st, char *line, char **why)
{
	struct sf_field f;
	char *p, *name, *eq, *q;
	int id;

	q = policy_quote(line);
	p = line;
	name = sf_token(&p);
	eq = sf_token(&p);
	if (name == NULL || eq == NULL || strcmp(eq, "=") != 0) {
		xasprintf(why, "expected NAME = VALUE [UNIT], got %s", q);
		free(q);
		return (-1);
	}
	free(q);
	if ((id = sf_find(name, &f)) == -1) {
		q = policy_quote(name);
		if (st->version > STATEFILE_VERSION)
			xasprintf(why, "unknown field %s: the file is format "
			    "%d, from a newer steerlab; this one reads "
			    "format %d and the fields it knows", q,
			    st->version, STATEFILE_VERSION);
		else
			xasprintf(why, "unknown field %s", q);
		free(q);
		return (-1);
	}
	if (st->seen[id] != 0) {
		xasprintf(why, "%s given twice (first on line %d)", f.name,
		    st->seen[id]);
		return (-1);
	}
	st->seen[id] = st->lineno;
	if (f.kind == SF_WORD)
		return (sf_parse_word(st, &f, p, why));
	return (sf_parse_numbers(st, &f, p, why));
}

/* Parse the version line; -1 and *why when it is not one. */
static int
sf_parse_version(const char *line, int *version, char **why)
{
	const char *p, *start;
	char *q;
	long v;

	if (strncmp(line, "steerlab-state", 14) != 0 ||
	    (line[14] != ' ' && line[14] != '\t')) {
		xasprintf(why, "not a steerlab save file (it must begin with "
		    "\"steerlab-state %d\")", STATEFILE_VERSION);
		return (-1);
	}
	p = line + 14;
	while (*p == ' ' || *p == '\t')
		p++;
	start = p;
	v = 0;
	if (!isdigit((unsigned char)*p))
		v = -1;
	for (; v >= 0 && isdigit((unsigned char)*p); p++) {
		v = v * 10 + (*p - '0');
		if (v > 1000000)
			v = -1;
	}
	while (*p == ' ' || *p == '\t')
		p++;
	if (v < 1 || *p != '\0') {
		q = policy_quote(start);
		xasprintf(why, "bad format version %s (a whole number from 1; "
		    "this steerlab writes %d)", q, STATEFILE_VERSION);
		free(q);
		return (-1);
	}
	*version = (int)v;
	return (0);
}

/* Check the parameters against the ranges set enforces. */
static int
sf_check_ranges(struct sf_state *st, char **why)
{
	const struct param *p;
	struct sf_field f;
	char *range;
	double v;
	int id;

	for (p = param_table; p->name != NULL; p++) {
		if ((id = sf_find(p->name, &f)) == -1)
			continue;
		v = param_get(p, &st->s);
		if (v >= p->min && v <= p->max)
			continue;
		range = param_range(p);
		xasprintf(why, "%s must be %s (got %.6g %s, line %d)",
		    p->name, range, v, p->unit, st->seen[id]);
		free(range);
		return (-1);
	}
	return (0);
}

/* Give the law the file's table, or refuse a table it cannot have. */
static int
sf_check_table(struct sf_state *st, char **why)
{
	struct law *l = &st->s.law;
	char *names;
	int i, lawline = st->seen[st->lawid];

	if (st->nx != st->ny) {
		xasprintf(why, "law.x has %d values but law.y has %d (line "
		    "%d)", st->nx, st->ny, st->nx > 0 ? st->xline : st->yline);
		return (-1);
	}
	if (st->nx > 0) {
		if (!sf_is_table(l->kind)) {
			names = lawtext_names_with(LAW_F_USER);
			xasprintf(why, "law.x and law.y belong to a table law "
			    "(%s), not %s (line %d)", names,
			    lawtext_name(l->kind), st->xline);
			free(names);
			return (-1);
		}
		l->n = st->nx;
		for (i = 0; i < st->nx; i++) {
			l->x[i] = st->x[i];
			l->y[i] = st->y[i];
		}
	} else if (lawline != 0 && sf_is_table(l->kind)) {
		xasprintf(why, "law %s needs law.x and law.y (line %d)",
		    lawtext_name(l->kind), lawline);
		return (-1);
	}
	return (0);
}

/* Check the whole state once every line is read. */
static int
sf_check(struct sf_state *st, char **why)
{
	const char *w;

	if (sf_check_ranges(st, why) != 0)
		return (-1);
	if (veh_validate(&st->s.veh, &w) != 0) {
		xasprintf(why, "vehicle: %s", w);
		return (-1);
	}
	if (veh_validate_speed(st->s.u, &w) != 0) {
		xasprintf(why, "u: %s", w);
		return (-1);
	}
	if (!(fabs(st->s.df) < MDL_PI / 2)) {
		xasprintf(why, "df: must lie between -90 and 90 deg");
		return (-1);
	}
	if (sf_check_table(st, why) != 0)
		return (-1);
	if (law_validate(&st->s.law, &w) != 0) {
		xasprintf(why, "law: %s", w);
		return (-1);
	}
	return (0);
}

/*
 * Copy the line of len bytes at buf into line, without its '\r', and
 * refuse a line too long or holding control characters.
 */
static int
sf_get_line(const char *buf, size_t len, char *line, char **why)
{
	const char *p;

	if (len > STATEFILE_LINE_MAX) {
		xasprintf(why, "line longer than %d bytes", STATEFILE_LINE_MAX);
		return (-1);
	}
	if (memchr(buf, '\0', len) != NULL) {
		xasprintf(why, "NUL byte in line");
		return (-1);
	}
	memcpy(line, buf, len);
	line[len] = '\0';
	if (len > 0 && line[len - 1] == '\r')
		line[--len] = '\0';
	for (p = line; *p != '\0'; p++) {
		if (*p != '\t' && ((unsigned char)*p < 0x20 || *p == 0x7f)) {
			xasprintf(why, "control character 0x%02x in line",
			    (unsigned int)(unsigned char)*p);
			return (-1);
		}
	}
	return (0);
}

/* Parse every line of the file into st; -1 and *why on the first error. */
static int
sf_parse_lines(struct sf_state *st, const char *buf, size_t len, char **why)
{
	const char *eol, *end = buf + len;
	char line[STATEFILE_LINE_MAX + 1], *p, *q;

	for (st->lineno = 1; buf < end; st->lineno++, buf = eol + 1) {
		if ((eol = memchr(buf, '\n', (size_t)(end - buf))) == NULL)
			eol = end;
		if (sf_get_line(buf, (size_t)(eol - buf), line, why) != 0)
			return (-1);
		p = line;
		while (*p == ' ' || *p == '\t')
			p++;
		if (*p == '\0' || *p == '#')
			continue;
		for (q = p + strlen(p); q > p && (q[-1] == ' ' ||
		    q[-1] == '\t'); q--)
			q[-1] = '\0';
		if (st->version == 0) {
			if (sf_parse_version(p, &st->version, why) != 0)
				return (-1);
		} else if (sf_parse_line(st, p, why) != 0)
			return (-1);
	}
	return (0);
}

/* Refuse a law setting given before the law line, which would wipe it. */
static int
sf_check_order(const struct sf_state *st, const char *nq, char **cause)
{
	struct sf_field f;
	size_t i;
	int lawline = st->seen[st->lawid];

	for (i = 0; lawline != 0 && sf_field_at(i, &f) == 0; i++) {
		if (strncmp(f.name, "law.", 4) == 0 && st->seen[i] != 0 &&
		    st->seen[i] < lawline) {
			xasprintf(cause, "%s:%d: %s must come after the law "
			    "line (line %d)", nq, st->seen[i], f.name, lawline);
			return (-1);
		}
	}
	return (0);
}

int
statefile_parse(struct session *s, const char *name, const char *buf,
    size_t len, char **cause)
{
	const struct param *p;
	struct sf_state st;
	struct sf_field f;
	char *why = NULL, *nq;
	int rv = -1;

	nq = fmt_escape(name, strlen(name));
	memset(&st, 0, sizeof st);
	session_init(&st.s);
	st.s.preset[0] = '\0';
	st.seen = xcalloc(sf_nfields(), sizeof *st.seen);
	st.lawid = sf_find(sf_law.name, &f);

	if (sf_parse_lines(&st, buf, len, &why) != 0)
		xasprintf(cause, "%s:%d: %s", nq, st.lineno, why);
	else if (st.version == 0)
		xasprintf(cause, "%s: empty file, not a steerlab save file",
		    nq);
	else if (sf_check_order(&st, nq, cause) != 0)
		;
	else if (sf_check(&st, &why) != 0)
		xasprintf(cause, "%s: %s", nq, why);
	else {
		for (p = param_table; p->name != NULL; p++) {
			if (p->saved != 0)
				*(double *)((char *)s + p->off) =
				    *(const double *)((const char *)&st.s +
				    p->off);
		}
		s->law = st.s.law;
		memcpy(s->preset, st.s.preset, sizeof s->preset);
		s->dirty = 0;
		session_update(s);
		rv = 0;
	}
	free(st.seen);
	free(why);
	free(nq);
	return (rv);
}

/* ------------------------------------------------------- save and load */

int
statefile_save(const struct session *s, const char *path, char **cause)
{
	char *text;
	int rv;

	text = statefile_format(s);
	rv = statefile_write_atomic(path, text, strlen(text), cause);
	free(text);
	return (rv);
}

int
statefile_load(struct session *s, const char *path, char **cause)
{
	char *buf;
	size_t len;
	int rv;

	if (statefile_read(path, STATEFILE_MAX, &buf, &len, cause) != 0)
		return (-1);
	rv = statefile_parse(s, path, buf, len, cause);
	free(buf);
	return (rv);
}

/* ------------------------------------------------------------ resuming */

int
statefile_save_resume(const struct session *s, char **cause)
{
	struct stat sb;
	char *path;
	int rv;

	if (policy_check_state(s, cause) != 0)
		return (-1);
	if (statefile_path(STATEFILE_RESUME, &path, cause) != 0)
		return (-1);
	/* A batch run cut off must not replace what a person had saved. */
	if (s->opts.batch && !s->opts.resume && lstat(path, &sb) == 0) {
		xasprintf(cause, "an earlier session's save is kept (a batch "
		    "run does not replace it; steerlab --resume restores it)");
		free(path);
		return (-1);
	}
	rv = statefile_save(s, path, cause);
	free(path);
	return (rv);
}

int
statefile_load_resume(struct session *s, char **cause)
{
	struct stat sb;
	char *path, *q;
	int rv;

	if (policy_check_state(s, cause) != 0)
		return (-1);
	if (statefile_path(STATEFILE_RESUME, &path, cause) != 0)
		return (-1);
	if (lstat(path, &sb) == -1 && errno == ENOENT) {
		q = policy_quote(path);
		xasprintf(cause, "no saved session to resume (%s does not "
		    "exist)", q);
		free(q);
		free(path);
		return (-1);
	}
	rv = statefile_load(s, path, cause);
	free(path);
	return (rv);
}
