/*
 * statefile.c -- the session save file, atomic writes and the state
 * directory.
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
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <pwd.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "model/model.h"

#include "fmt.h"
#include "param.h"
#include "policy.h"
#include "statefile.h"
#include "util.h"

#define STATEFILE_LINE_MAX	4096	/* longest line accepted [bytes] */
#define STATEFILE_RESUME	"resume.state"

/* How a field's unit is checked and converted. */
enum sf_unit {
	SF_NONE,	/* a pure number: "-" or no unit */
	SF_KG,
	SF_M,
	SF_KGM2,
	SF_NRAD,
	SF_RADN,
	SF_MS,
	SF_ANGLE,	/* rad, or deg converted to rad */
	SF_S,
	SF_HZ,
	SF_TABLE_X,	/* m/s or an angle, by law kind */
	SF_TABLE_Y	/* - or an angle, by law kind */
};

static const char *sf_unit_text[] = {
	"-", "kg", "m", "kg m^2", "N/rad", "rad/N", "m/s", "rad", "s", "Hz",
	NULL, NULL
};

/* What the loader builds before it touches the session. */
struct sf_state {
	struct veh_params	veh;
	struct law		law;
	double			u;	/* [m/s] */
	double			df;	/* [rad] */
	double			f_lag;	/* [Hz] */
	char			preset[32];
	int			nx, ny;
	double			x[LAW_TABLE_MAX], y[LAW_TABLE_MAX];
	int			xline, yline;	/* lines of law.x, law.y */
};

enum sf_kind {
	SF_NUMBER,	/* one number with a unit */
	SF_LIST,	/* table values with a unit */
	SF_WORD		/* a word: law or preset */
};

struct sf_field {
	const char	*name;
	enum sf_kind	 kind;
	enum sf_unit	 unit;
	size_t		 off;	/* of the double in struct sf_state */
};

#define SF_OFF(f)	offsetof(struct sf_state, f)

static const struct sf_field sf_fields[] = {
	{ "preset", SF_WORD, SF_NONE, 0 },
	{ "M", SF_NUMBER, SF_KG, SF_OFF(veh.M) },
	{ "a", SF_NUMBER, SF_M, SF_OFF(veh.a) },
	{ "b", SF_NUMBER, SF_M, SF_OFF(veh.b) },
	{ "I", SF_NUMBER, SF_KGM2, SF_OFF(veh.I) },
	{ "Caf", SF_NUMBER, SF_NRAD, SF_OFF(veh.Caf) },
	{ "Car", SF_NUMBER, SF_NRAD, SF_OFF(veh.Car) },
	{ "Cf", SF_NUMBER, SF_RADN, SF_OFF(veh.Cf) },
	{ "Cr", SF_NUMBER, SF_RADN, SF_OFF(veh.Cr) },
	{ "u", SF_NUMBER, SF_MS, SF_OFF(u) },
	{ "df", SF_NUMBER, SF_ANGLE, SF_OFF(df) },
	{ "f_lag", SF_NUMBER, SF_HZ, SF_OFF(f_lag) },
	{ "law", SF_WORD, SF_NONE, 0 },
	{ "law.k", SF_NUMBER, SF_NONE, SF_OFF(law.k) },
	{ "law.f_eq", SF_NUMBER, SF_HZ, SF_OFF(law.f_eq) },
	{ "law.delay", SF_NUMBER, SF_S, SF_OFF(law.delay) },
	{ "law.lag", SF_NUMBER, SF_S, SF_OFF(law.lag) },
	{ "law.kr", SF_NUMBER, SF_S, SF_OFF(law.kr) },
	{ "law.x", SF_LIST, SF_TABLE_X, 0 },
	{ "law.y", SF_LIST, SF_TABLE_Y, 0 },
};
#define SF_NFIELDS	(sizeof sf_fields / sizeof sf_fields[0])

/* The law kinds by their names in the file. */
static const struct {
	const char	*name;
	enum law_kind	 kind;
} sf_laws[] = {
	{ "front", LAW_FRONT },
	{ "const", LAW_CONST },
	{ "zs", LAW_ZS },
	{ "honda", LAW_HONDA },
	{ "speed-table", LAW_SPEED_TABLE },
	{ "steer-table", LAW_STEER_TABLE },
	{ "phase", LAW_PHASE },
};
#define SF_NLAWS	(sizeof sf_laws / sizeof sf_laws[0])

/* ------------------------------------------------------------- writing */

#ifndef STEERLAB_FUZZING
/* A name for the temporary file beside path: DIR/.BASE.XXXXXXXX. */
static char *
sf_tmpname(const char *path, unsigned int n)
{
	const char *slash;
	struct timespec ts;
	uint32_t h;
	char *tmp;
	int dirlen;

	clock_gettime(CLOCK_REALTIME, &ts);
	h = (uint32_t)ts.tv_nsec ^ ((uint32_t)getpid() << 16) ^
	    (n * 2654435761u);
	if ((slash = strrchr(path, '/')) == NULL) {
		xasprintf(&tmp, ".%s.%08x", path, (unsigned int)h);
		return (tmp);
	}
	dirlen = (int)(slash - path);
	xasprintf(&tmp, "%.*s/.%s.%08x", dirlen, path, slash + 1,
	    (unsigned int)h);
	return (tmp);
}

/* Sync the directory holding path, so that a rename survives a crash. */
static void
sf_sync_dir(const char *path)
{
	const char *slash;
	char *dir;
	int fd;

	if ((slash = strrchr(path, '/')) == NULL)
		dir = xstrdup(".");
	else if (slash == path)
		dir = xstrdup("/");
	else
		dir = xstrndup(path, (size_t)(slash - path));
	if ((fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC)) != -1) {
		(void)fsync(fd);
		close(fd);
	}
	free(dir);
}
#endif /* !STEERLAB_FUZZING */

int
statefile_write_atomic(const char *path, const void *data, size_t len,
    char **cause)
{
	const char *p = data;
	struct stat sb;
	char *tmp, *q;
	ssize_t n;
	size_t done;
	unsigned int try;
	int fd, saved;

	q = policy_quote(path);
#ifdef STEERLAB_FUZZING
	(void)p;
	(void)sb;
	(void)tmp;
	(void)n;
	(void)done;
	(void)try;
	(void)fd;
	(void)saved;
	(void)len;
	xasprintf(cause, "%s: file writes are compiled out of this build", q);
	free(q);
	return (-1);
#else
	if (*path == '\0' || path[strlen(path) - 1] == '/') {
		xasprintf(cause, "%s: not a file name", q);
		free(q);
		return (-1);
	}
	if (lstat(path, &sb) == 0) {
		if (S_ISLNK(sb.st_mode)) {
			xasprintf(cause, "%s is a symbolic link; steerlab "
			    "does not write through links", q);
			free(q);
			return (-1);
		}
		if (S_ISDIR(sb.st_mode)) {
			xasprintf(cause, "%s is a directory", q);
			free(q);
			return (-1);
		}
		if (!S_ISREG(sb.st_mode)) {
			xasprintf(cause, "%s is not a regular file", q);
			free(q);
			return (-1);
		}
	} else if (errno != ENOENT) {
		xasprintf(cause, "%s: %s", q, strerror(errno));
		free(q);
		return (-1);
	}

	fd = -1;
	tmp = NULL;
	for (try = 0; try < 100; try++) {
		tmp = sf_tmpname(path, try);
		fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW |
		    O_CLOEXEC, 0600);
		if (fd != -1 || errno != EEXIST)
			break;
		free(tmp);
		tmp = NULL;
	}
	if (fd == -1) {
		xasprintf(cause, "cannot write %s: %s", q,
		    tmp == NULL ? "no free temporary name" : strerror(errno));
		free(tmp);
		free(q);
		return (-1);
	}

	for (done = 0; done < len; done += (size_t)n) {
		n = write(fd, p + done, len - done);
		if (n == -1 && errno == EINTR) {
			n = 0;
			continue;
		}
		if (n <= 0) {
			if (n == 0)
				errno = ENOSPC;
			goto fail;
		}
	}
#ifdef HAVE_FSYNC
	if (fsync(fd) == -1 && errno != EINVAL)
		goto fail;
#endif
	if (close(fd) == -1) {
		fd = -1;
		goto fail;
	}
	fd = -1;
	if (rename(tmp, path) == -1)
		goto fail;
	sf_sync_dir(path);
	free(tmp);
	free(q);
	return (0);

fail:
	saved = errno;
	if (fd != -1)
		close(fd);
	unlink(tmp);
	xasprintf(cause, "cannot write %s: %s (%s)", q, strerror(saved),
	    lstat(path, &sb) == 0 ? "the file is unchanged" :
	    "nothing was written");
	free(tmp);
	free(q);
	return (-1);
#endif /* STEERLAB_FUZZING */
}

/* ------------------------------------------------------------- reading */

int
statefile_open_read(const char *path, struct stat *sb, char **cause)
{
	char *q;
	int fd, fl;

	q = policy_quote(path);
	if (*path == '\0') {
		xasprintf(cause, "empty file name");
		free(q);
		return (-1);
	}
	/* O_NONBLOCK: opening a FIFO must not wait for a writer. */
	fd = open(path, O_RDONLY | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
	if (fd == -1) {
		xasprintf(cause, "cannot open %s: %s", q, strerror(errno));
		free(q);
		return (-1);
	}
	if (fstat(fd, sb) == -1)
		xasprintf(cause, "cannot read %s: %s", q, strerror(errno));
	else if (S_ISDIR(sb->st_mode))
		xasprintf(cause, "%s is a directory, not a file", q);
	else if (!S_ISREG(sb->st_mode))
		xasprintf(cause, "%s is not a regular file", q);
	else if ((fl = fcntl(fd, F_GETFL)) == -1 ||
	    fcntl(fd, F_SETFL, fl & ~O_NONBLOCK) == -1)
		xasprintf(cause, "cannot read %s: %s", q, strerror(errno));
	else {
		free(q);
		return (fd);
	}
	close(fd);
	free(q);
	return (-1);
}

int
statefile_read(const char *path, size_t max, char **data, size_t *len,
    char **cause)
{
	struct stat sb;
	size_t size, have;
	ssize_t n;
	char *buf, *q;
	int fd;

	if ((fd = statefile_open_read(path, &sb, cause)) == -1)
		return (-1);
	q = policy_quote(path);
	if ((uintmax_t)sb.st_size > max) {
		xasprintf(cause, "%s is too large (%jd bytes; at most %zu)", q,
		    (intmax_t)sb.st_size, max);
		goto fail;
	}

	size = (size_t)sb.st_size + 1;
	buf = xmalloc(size + 1);
	have = 0;
	for (;;) {
		if (have == size) {
			if (size > max) {
				xasprintf(cause, "%s is too large (more than "
				    "%zu bytes)", q, max);
				free(buf);
				goto fail;
			}
			size = size * 2 > max + 1 ? max + 1 : size * 2;
			buf = xrealloc(buf, size + 1);
		}
		n = read(fd, buf + have, size - have);
		if (n == -1 && errno == EINTR)
			continue;
		if (n == -1) {
			xasprintf(cause, "cannot read %s: %s", q,
			    strerror(errno));
			free(buf);
			goto fail;
		}
		if (n == 0)
			break;
		have += (size_t)n;
	}
	if (have > max) {
		xasprintf(cause, "%s is too large (more than %zu bytes)", q,
		    max);
		free(buf);
		goto fail;
	}
	buf[have] = '\0';
	close(fd);
	free(q);
	*data = buf;
	*len = have;
	return (0);

fail:
	close(fd);
	free(q);
	return (-1);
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

/* The name of a law kind in the file. */
static const char *
sf_law_name(enum law_kind kind)
{
	size_t i;

	for (i = 0; i < SF_NLAWS; i++) {
		if (sf_laws[i].kind == kind)
			return (sf_laws[i].name);
	}
	return (NULL);
}

/* The units of a law's table: x and y. */
static void
sf_table_units(enum law_kind kind, const char **xu, const char **yu)
{
	if (kind == LAW_SPEED_TABLE) {
		*xu = "m/s";
		*yu = "-";
	} else {
		*xu = "rad";
		*yu = "rad";
	}
}

char *
statefile_format(const struct session *s)
{
	struct buf b = { NULL, 0, 0 };
	struct sf_state st;
	const struct sf_field *f;
	const char *xu, *yu, *name;
	size_t i;
	int j;

	memset(&st, 0, sizeof st);
	st.veh = s->veh;
	st.law = s->law;
	st.u = s->u;
	st.df = s->df;
	st.f_lag = s->f_lag;

	buf_printf(&b, "steerlab-state %d\n", STATEFILE_VERSION);
	buf_printf(&b, "# %s session state; see steerlab(1), save and load\n",
	    PACKAGE_STRING);
	for (i = 0; i < SF_NFIELDS; i++) {
		f = &sf_fields[i];
		if (f->kind == SF_WORD) {
			if (strcmp(f->name, "preset") == 0) {
				if (sf_is_word(s->preset))
					buf_printf(&b, "preset = %s\n",
					    s->preset);
			} else if ((name = sf_law_name(s->law.kind)) != NULL)
				buf_printf(&b, "law = %s\n", name);
			continue;
		}
		if (f->kind == SF_LIST) {
			if ((s->law.kind != LAW_SPEED_TABLE &&
			    s->law.kind != LAW_STEER_TABLE) ||
			    s->law.n <= 0 || s->law.n > LAW_TABLE_MAX)
				continue;
			sf_table_units(s->law.kind, &xu, &yu);
			buf_printf(&b, "%s =", f->name);
			for (j = 0; j < s->law.n; j++) {
				buf_printf(&b, " ");
				sf_number(&b, f->unit == SF_TABLE_X ?
				    s->law.x[j] : s->law.y[j]);
			}
			buf_printf(&b, " %s\n", f->unit == SF_TABLE_X ? xu : yu);
			continue;
		}
		buf_printf(&b, "%s = ", f->name);
		sf_number(&b, *(const double *)((const char *)&st + f->off));
		buf_printf(&b, " %s\n", sf_unit_text[f->unit]);
	}
	return (b.p);
}

/* ------------------------------------------------------------- parsing */

/*
 * Parse a plain decimal number: [+-]digits[.digits][e[+-]digits], at
 * least one digit before the exponent, finite, not out of range.
 */
static int
sf_parse_number(const char *s, double *v)
{
	const char *p = s;
	char *end;
	int digits = 0;

	if (*p == '+' || *p == '-')
		p++;
	while (isdigit((unsigned char)*p)) {
		p++;
		digits++;
	}
	if (*p == '.') {
		p++;
		while (isdigit((unsigned char)*p)) {
			p++;
			digits++;
		}
	}
	if (digits == 0)
		return (-1);
	if (*p == 'e' || *p == 'E') {
		p++;
		if (*p == '+' || *p == '-')
			p++;
		if (!isdigit((unsigned char)*p))
			return (-1);
		while (isdigit((unsigned char)*p))
			p++;
	}
	if (*p != '\0')
		return (-1);

	/*
	 * Only LC_CTYPE follows the environment, so strtod's point is '.';
	 * should it not be, the number is refused rather than misread.
	 * ERANGE covers overflow, underflow and denormal results.
	 */
	errno = 0;
	*v = strtod(s, &end);
	if (*end != '\0' || errno == ERANGE || !isfinite(*v))
		return (-1);
	return (0);
}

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
 * Check the unit got for a field and give its factor to SI; -1 when it
 * is not accepted, with *want naming the units that are.
 */
static int
sf_unit_factor(enum sf_unit unit, enum law_kind kind, const char *got,
    double *factor, const char **want)
{
	*factor = 1;
	if (unit == SF_TABLE_X)
		unit = kind == LAW_SPEED_TABLE ? SF_MS : SF_ANGLE;
	if (unit == SF_TABLE_Y)
		unit = kind == LAW_SPEED_TABLE ? SF_NONE : SF_ANGLE;
	*want = sf_unit_text[unit];
	if (unit == SF_NONE)
		return (*got == '\0' || strcmp(got, "-") == 0 ? 0 : -1);
	if (unit == SF_ANGLE) {
		*want = "rad or deg";
		if (strcmp(got, "rad") == 0)
			return (0);
		if (strcmp(got, "deg") == 0) {
			*factor = MDL_DEG;
			return (0);
		}
		return (-1);
	}
	return (strcmp(got, sf_unit_text[unit]) == 0 ? 0 : -1);
}

/* Find a field by name. */
static const struct sf_field *
sf_find(const char *name)
{
	size_t i;

	for (i = 0; i < SF_NFIELDS; i++) {
		if (strcmp(sf_fields[i].name, name) == 0)
			return (&sf_fields[i]);
	}
	return (NULL);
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

/* Parse one "NAME = VALUE [UNIT]" line into st; -1 and *why on error. */
static int
sf_parse_line(struct sf_state *st, char *line, int version, int lineno,
    int *seen, char **why)
{
	const struct sf_field *f;
	double vals[LAW_TABLE_MAX], factor, *dst;
	const char *want;
	char *p, *name, *eq, *tok, *unit, *q, *whole;
	size_t i, idx;
	int n;

	whole = policy_quote(line);
	p = line;
	name = sf_token(&p);
	eq = sf_token(&p);
	if (name == NULL || eq == NULL || strcmp(eq, "=") != 0) {
		xasprintf(why, "expected NAME = VALUE [UNIT], got %s", whole);
		free(whole);
		return (-1);
	}
	free(whole);
	if ((f = sf_find(name)) == NULL) {
		q = policy_quote(name);
		if (version > STATEFILE_VERSION)
			xasprintf(why, "unknown field %s: the file is format "
			    "%d, from a newer steerlab; this one reads "
			    "format %d and the fields it knows", q, version,
			    STATEFILE_VERSION);
		else
			xasprintf(why, "unknown field %s", q);
		free(q);
		return (-1);
	}
	idx = (size_t)(f - sf_fields);
	if (seen[idx] != 0) {
		xasprintf(why, "%s given twice (first on line %d)", f->name,
		    seen[idx]);
		return (-1);
	}
	seen[idx] = lineno;

	if (f->kind == SF_WORD) {
		tok = sf_token(&p);
		if (tok == NULL || sf_token(&p) != NULL || !sf_is_word(tok)) {
			xasprintf(why, "%s: expected one word", f->name);
			return (-1);
		}
		if (strcmp(f->name, "preset") == 0) {
			if (strlen(tok) >= sizeof st->preset) {
				xasprintf(why, "preset: name longer than %zu "
				    "characters", sizeof st->preset - 1);
				return (-1);
			}
			memcpy(st->preset, tok, strlen(tok) + 1);
			return (0);
		}
		for (i = 0; i < SF_NLAWS; i++) {
			if (strcmp(sf_laws[i].name, tok) == 0)
				break;
		}
		if (i == SF_NLAWS) {
			q = policy_quote(tok);
			xasprintf(why, "law: unknown law %s (front, const, zs, "
			    "honda, speed-table, steer-table, phase)", q);
			free(q);
			return (-1);
		}
		st->law.kind = sf_laws[i].kind;
		return (0);
	}

	/* Numbers, then an optional unit: the rest of the line. */
	n = 0;
	for (;;) {
		while (*p == ' ' || *p == '\t')
			p++;
		if (*p == '\0' || !sf_numberish(p))
			break;
		tok = sf_token(&p);
		if (n == (f->kind == SF_LIST ? LAW_TABLE_MAX : 1)) {
			if (f->kind == SF_LIST)
				xasprintf(why, "%s: more than %d values",
				    f->name, LAW_TABLE_MAX);
			else
				xasprintf(why, "%s: expected one value",
				    f->name);
			return (-1);
		}
		if (sf_parse_number(tok, &vals[n]) != 0) {
			q = policy_quote(tok);
			xasprintf(why, "%s: %s is not a finite decimal number",
			    f->name, q);
			free(q);
			return (-1);
		}
		n++;
	}
	if (n == 0) {
		if ((tok = sf_token(&p)) == NULL)
			xasprintf(why, "%s: expected a number", f->name);
		else {
			q = policy_quote(tok);
			xasprintf(why, "%s: %s is not a finite decimal number",
			    f->name, q);
			free(q);
		}
		return (-1);
	}
	unit = p;
	for (q = unit + strlen(unit); q > unit && (q[-1] == ' ' ||
	    q[-1] == '\t'); q--)
		q[-1] = '\0';
	if (sf_unit_factor(f->unit, st->law.kind, unit, &factor, &want) != 0) {
		/* Table units depend on the law, which must come first. */
		if ((f->unit == SF_TABLE_X || f->unit == SF_TABLE_Y) &&
		    seen[sf_find("law") - sf_fields] == 0) {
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
	if (f->kind == SF_LIST) {
		dst = f->unit == SF_TABLE_X ? st->x : st->y;
		for (i = 0; i < (size_t)n; i++)
			dst[i] = vals[i] * factor;
		if (f->unit == SF_TABLE_X) {
			st->nx = n;
			st->xline = lineno;
		} else {
			st->ny = n;
			st->yline = lineno;
		}
		return (0);
	}
	*(double *)((char *)st + f->off) = vals[0] * factor;
	return (0);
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

/* Check the whole state once every line is read. */
static int
sf_check(struct sf_state *st, int *seen, char **why)
{
	const struct param *p;
	const struct sf_field *f;
	const char *w;
	double v;
	char *range;
	int i, lawline;

	/* The ranges set enforces, so that load accepts no more than set. */
	for (p = param_table; p->name != NULL; p++) {
		if ((f = sf_find(p->name)) == NULL || f->kind != SF_NUMBER)
			continue;
		v = *(double *)((char *)st + f->off) / p->scale;
		if (v >= p->min && v <= p->max)
			continue;
		range = param_range(p);
		xasprintf(why, "%s must be %s (got %.6g %s, line %d)",
		    p->name, range, v, p->unit, seen[f - sf_fields]);
		free(range);
		return (-1);
	}
	if (veh_validate(&st->veh, &w) != 0) {
		xasprintf(why, "vehicle: %s", w);
		return (-1);
	}
	if (veh_validate_speed(st->u, &w) != 0) {
		xasprintf(why, "u: %s", w);
		return (-1);
	}
	if (!(fabs(st->df) < MDL_PI / 2)) {
		xasprintf(why, "df: must lie between -90 and 90 deg");
		return (-1);
	}
	lawline = seen[sf_find("law") - sf_fields];
	if (st->nx != st->ny) {
		xasprintf(why, "law.x has %d values but law.y has %d (line "
		    "%d)", st->nx, st->ny, st->nx > 0 ? st->xline : st->yline);
		return (-1);
	}
	if (st->nx > 0) {
		if (st->law.kind != LAW_SPEED_TABLE &&
		    st->law.kind != LAW_STEER_TABLE) {
			xasprintf(why, "law.x and law.y belong to a table law "
			    "(speed-table or steer-table), not %s (line %d)",
			    sf_law_name(st->law.kind), st->xline);
			return (-1);
		}
		st->law.n = st->nx;
		for (i = 0; i < st->nx; i++) {
			st->law.x[i] = st->x[i];
			st->law.y[i] = st->y[i];
		}
	} else if (lawline != 0 && (st->law.kind == LAW_SPEED_TABLE ||
	    st->law.kind == LAW_STEER_TABLE)) {
		xasprintf(why, "law %s needs law.x and law.y (line %d)",
		    sf_law_name(st->law.kind), lawline);
		return (-1);
	}
	if (law_validate(&st->law, &w) != 0) {
		xasprintf(why, "law: %s", w);
		return (-1);
	}
	return (0);
}

int
statefile_parse(struct session *s, const char *name, const char *buf,
    size_t len, char **cause)
{
	struct session init;
	struct sf_state st;
	int seen[SF_NFIELDS];
	const char *eol, *end = buf + len;
	char line[STATEFILE_LINE_MAX + 1], *why, *p, *q, *nq;
	size_t ll;
	int lineno, version, lawline;
	enum law_kind kind;

	nq = fmt_escape(name, strlen(name));
	session_init(&init);
	memset(&st, 0, sizeof st);
	st.veh = init.veh;
	st.law = init.law;
	st.u = init.u;
	st.df = init.df;
	st.f_lag = init.f_lag;
	memset(seen, 0, sizeof seen);
	version = 0;
	why = NULL;

	for (lineno = 1; buf < end; lineno++, buf = eol + 1) {
		if ((eol = memchr(buf, '\n', (size_t)(end - buf))) == NULL)
			eol = end;
		ll = (size_t)(eol - buf);
		if (ll > STATEFILE_LINE_MAX) {
			xasprintf(&why, "line longer than %d bytes",
			    STATEFILE_LINE_MAX);
			goto fail;
		}
		if (memchr(buf, '\0', ll) != NULL) {
			xasprintf(&why, "NUL byte in line");
			goto fail;
		}
		memcpy(line, buf, ll);
		line[ll] = '\0';
		if (ll > 0 && line[ll - 1] == '\r')
			line[--ll] = '\0';
		for (p = line; *p != '\0'; p++) {
			if (*p == '\t')
				continue;
			if ((unsigned char)*p < 0x20 || *p == 0x7f) {
				xasprintf(&why, "control character 0x%02x in "
				    "line", (unsigned int)(unsigned char)*p);
				goto fail;
			}
		}
		p = line;
		while (*p == ' ' || *p == '\t')
			p++;
		if (*p == '\0' || *p == '#')
			continue;
		for (q = p + strlen(p); q > p && (q[-1] == ' ' ||
		    q[-1] == '\t'); q--)
			q[-1] = '\0';
		if (version == 0) {
			if (sf_parse_version(p, &version, &why) != 0)
				goto fail;
			continue;
		}
		if (sf_parse_line(&st, p, version, lineno, seen, &why) != 0)
			goto fail;
		/* A law line starts that law from its defaults. */
		if (seen[sf_find("law") - sf_fields] == lineno) {
			kind = st.law.kind;
			law_init(&st.law, kind);
		}
	}
	if (version == 0) {
		xasprintf(cause, "%s: empty file, not a steerlab save file",
		    nq);
		free(nq);
		return (-1);
	}
	/* Law settings before the law line would be wiped: refuse them. */
	lawline = seen[sf_find("law") - sf_fields];
	for (ll = 0; lawline != 0 && ll < SF_NFIELDS; ll++) {
		if (strncmp(sf_fields[ll].name, "law.", 4) == 0 &&
		    seen[ll] != 0 && seen[ll] < lawline) {
			xasprintf(cause, "%s:%d: %s must come after the law "
			    "line (line %d)", nq, seen[ll], sf_fields[ll].name,
			    lawline);
			free(nq);
			return (-1);
		}
	}
	if (sf_check(&st, seen, &why) != 0) {
		xasprintf(cause, "%s: %s", nq, why);
		free(why);
		free(nq);
		return (-1);
	}

	s->veh = st.veh;
	s->law = st.law;
	s->u = st.u;
	s->df = st.df;
	s->f_lag = st.f_lag;
	memcpy(s->preset, st.preset, sizeof s->preset);
	s->dirty = 0;
	session_update(s);
	free(nq);
	return (0);

fail:
	xasprintf(cause, "%s:%d: %s", nq, lineno, why);
	free(why);
	free(nq);
	return (-1);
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

/* ---------------------------------------------------- the state directory */

/* mkdir -p with mode 0700 for every directory created. */
static int
sf_mkdirs(const char *dir, char **cause)
{
	char *p, *copy, *q;

	copy = xstrdup(dir);
	for (p = copy + 1; ; p++) {
		if (*p != '/' && *p != '\0')
			continue;
		if (*p == '/') {
			*p = '\0';
			if (mkdir(copy, 0700) == -1 && errno != EEXIST)
				goto fail;
			*p = '/';
			continue;
		}
		if (mkdir(copy, 0700) == -1 && errno != EEXIST)
			goto fail;
		break;
	}
	free(copy);
	return (0);

fail:
	q = policy_quote(copy);
	xasprintf(cause, "cannot create %s: %s", q, strerror(errno));
	free(q);
	free(copy);
	return (-1);
}

int
statefile_dir(char **dir, char **cause)
{
	const char *xdg, *home;
	struct passwd *pw;
	struct stat sb;
	char *d, *q;

	xdg = getenv("XDG_STATE_HOME");
	if (xdg != NULL && xdg[0] == '/')
		xasprintf(&d, "%s/steerlab", xdg);
	else {
		home = getenv("HOME");
		if (home == NULL || home[0] != '/') {
			if ((pw = getpwuid(getuid())) == NULL ||
			    pw->pw_dir == NULL || pw->pw_dir[0] != '/') {
				xasprintf(cause, "no state directory: neither "
				    "XDG_STATE_HOME nor HOME is an absolute "
				    "path");
				return (-1);
			}
			home = pw->pw_dir;
		}
		xasprintf(&d, "%s/.local/state/steerlab", home);
	}
	if (sf_mkdirs(d, cause) != 0) {
		free(d);
		return (-1);
	}
	q = policy_quote(d);
	if (lstat(d, &sb) == -1) {
		xasprintf(cause, "%s: %s", q, strerror(errno));
		goto fail;
	}
	if (!S_ISDIR(sb.st_mode)) {
		xasprintf(cause, "state directory %s is not a directory", q);
		goto fail;
	}
	if (sb.st_uid != geteuid()) {
		xasprintf(cause, "state directory %s belongs to another user",
		    q);
		goto fail;
	}
	if ((sb.st_mode & 077) != 0 && chmod(d, 0700) == -1) {
		xasprintf(cause, "cannot make %s private: %s", q,
		    strerror(errno));
		goto fail;
	}
	free(q);
	*dir = d;
	return (0);

fail:
	free(q);
	free(d);
	return (-1);
}

int
statefile_path(const char *file, char **path, char **cause)
{
	char *dir;

	if (statefile_dir(&dir, cause) != 0)
		return (-1);
	xasprintf(path, "%s/%s", dir, file);
	free(dir);
	return (0);
}

int
statefile_save_resume(const struct session *s, char **cause)
{
	char *path;
	int rv;

	if (s->restricted) {
		xasprintf(cause, "restricted mode: the session is not saved "
		    "(no files are written)");
		return (-1);
	}
	if (statefile_path(STATEFILE_RESUME, &path, cause) != 0)
		return (-1);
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

	if (s->restricted) {
		xasprintf(cause, "restricted mode: --resume is refused (no "
		    "files are read outside the lesson directories)");
		return (-1);
	}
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
