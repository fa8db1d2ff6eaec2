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
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <pwd.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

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
};

#define SF_OFF(f)	offsetof(struct session, f)

/*
 * The words, and the law's settings after its name, each with the format
 * it came in: a new field takes a new format (STATEFILE_VERSION + 1),
 * since a reader of the formats before refuses a field it does not know.
 */
static const struct sf_field sf_preset = {
	"preset", SF_WORD, UNIT_NONE, 0, 0, 1
};
static const struct sf_field sf_law = { "law", SF_WORD, UNIT_NONE, 0, 0, 1 };
static const struct sf_field sf_law_fields[] = {
	{ "law.k", SF_NUMBER, UNIT_NONE, SF_OFF(law.k), 0, 1 },
	{ "law.f_eq", SF_NUMBER, UNIT_FREQ, SF_OFF(law.f_eq), 0, 1 },
	{ "law.delay", SF_NUMBER, UNIT_TIME, SF_OFF(law.delay), 0, 1 },
	{ "law.lag", SF_NUMBER, UNIT_TIME, SF_OFF(law.lag), 0, 1 },
	{ "law.kr", SF_NUMBER, UNIT_TIME, SF_OFF(law.kr), 0, 1 },	/* rad per rad/s */
	{ "law.x", SF_LIST, UNIT_NONE, 0, 0, 1 },
	{ "law.y", SF_LIST, UNIT_NONE, 0, 1, 1 },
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
		f->kind = SF_NUMBER;
		f->dim = p->dim;
		f->off = p->off;
		f->y = 0;
		f->since = p->saved;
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

/* ------------------------------------------------------------- writing */

#ifndef STEERLAB_FUZZING
/*
 * A name for the temporary file beside path: DIR/.BASE.PID.XXXXXXXX, the
 * process id telling a later save whether its writer is still alive.
 */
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
		xasprintf(&tmp, ".%s.%ld.%08x", path, (long)getpid(),
		    (unsigned int)h);
		return (tmp);
	}
	dirlen = (int)(slash - path);
	xasprintf(&tmp, "%.*s/.%s.%ld.%08x", dirlen, path, slash + 1,
	    (long)getpid(), (unsigned int)h);
	return (tmp);
}

/*
 * Is name the temporary file of an earlier save of base that died (its
 * process is gone, or it is an hour old), and ours to remove?
 */
static int
sf_is_stale(int dfd, const char *name, const char *base, time_t now)
{
	struct stat sb;
	size_t blen = strlen(base);
	const char *p;
	char *end;
	long pid;

	if (name[0] != '.' || strncmp(name + 1, base, blen) != 0 ||
	    name[blen + 1] != '.')
		return (0);
	p = name + blen + 2;
	errno = 0;
	pid = strtol(p, &end, 10);
	if (end == p || *end != '.' || errno != 0 || pid <= 0 ||
	    strlen(end + 1) != 8 || strspn(end + 1, "0123456789abcdef") != 8)
		return (0);
	if (fstatat(dfd, name, &sb, AT_SYMLINK_NOFOLLOW) == -1 ||
	    !S_ISREG(sb.st_mode) || sb.st_uid != geteuid() ||
	    pid == (long)getpid())
		return (0);
	return ((kill((pid_t)pid, 0) == -1 && errno == ESRCH) ||
	    sb.st_mtime < now - 3600);
}

/* Remove the temporary files that earlier saves of path left behind. */
static void
sf_remove_stale(const char *path)
{
	const char *slash, *base;
	struct dirent *de;
	char *dir;
	DIR *d;
	time_t now = time(NULL);

	if ((slash = strrchr(path, '/')) == NULL) {
		dir = xstrdup(".");
		base = path;
	} else {
		dir = slash == path ? xstrdup("/") :
		    xstrndup(path, (size_t)(slash - path));
		base = slash + 1;
	}
	if ((d = opendir(dir)) != NULL) {
		while ((de = readdir(d)) != NULL) {
			if (sf_is_stale(dirfd(d), de->d_name, base, now))
				(void)unlinkat(dirfd(d), de->d_name, 0);
		}
		closedir(d);
	}
	free(dir);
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

/* Refuse path unless it names a regular file or nothing yet; 0 or -1. */
static int
sf_check_target(const char *path, const char *q, char **cause)
{
	struct stat sb;

	if (*path == '\0' || path[strlen(path) - 1] == '/') {
		xasprintf(cause, "%s: not a file name", q);
		return (-1);
	}
	if (lstat(path, &sb) == 0) {
		if (S_ISLNK(sb.st_mode)) {
			xasprintf(cause, "%s is a symbolic link; steerlab "
			    "does not write through links", q);
			return (-1);
		}
		if (S_ISDIR(sb.st_mode)) {
			xasprintf(cause, "%s is a directory", q);
			return (-1);
		}
		if (!S_ISREG(sb.st_mode)) {
			xasprintf(cause, "%s is not a regular file", q);
			return (-1);
		}
	} else if (errno != ENOENT) {
		xasprintf(cause, "%s: %s", q, strerror(errno));
		return (-1);
	}
	return (0);
}

/*
 * Create a temporary file of mode 0600 beside path, named in *tmp; its
 * descriptor, or -1 with *cause allocated and *tmp NULL.
 */
static int
sf_open_tmp(const char *path, const char *q, char **tmp, char **cause)
{
	unsigned int try;
	int fd = -1;

	*tmp = NULL;
	for (try = 0; try < 100; try++) {
		*tmp = sf_tmpname(path, try);
		fd = open(*tmp, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW |
		    O_CLOEXEC, 0600);
		if (fd != -1 || errno != EEXIST)
			break;
		free(*tmp);
		*tmp = NULL;
	}
	if (fd == -1) {
		xasprintf(cause, "cannot write %s: %s", q,
		    *tmp == NULL ? "no free temporary name" : strerror(errno));
		free(*tmp);
		*tmp = NULL;
	}
	return (fd);
}

/* Write the len bytes at p to fd, through interruptions; 0, or -1 (errno). */
static int
sf_write_all(int fd, const char *p, size_t len)
{
	size_t done;
	ssize_t n;

	for (done = 0; done < len; done += (size_t)n) {
		n = write(fd, p + done, len - done);
		if (n == -1 && errno == EINTR) {
			n = 0;
			continue;
		}
		if (n <= 0) {
			if (n == 0)
				errno = ENOSPC;
			return (-1);
		}
	}
	return (0);
}
#endif /* !STEERLAB_FUZZING */

int
statefile_write_atomic(const char *path, const void *data, size_t len,
    char **cause)
{
	char *q = policy_quote(path);
#ifdef STEERLAB_FUZZING
	(void)data;
	(void)len;
	xasprintf(cause, "%s: file writes are compiled out of this build", q);
	free(q);
	return (-1);
#else
	struct stat sb;
	char *tmp;
	int fd, saved;

	if (sf_check_target(path, q, cause) != 0) {
		free(q);
		return (-1);
	}
	sf_remove_stale(path);
	if ((fd = sf_open_tmp(path, q, &tmp, cause)) == -1) {
		free(q);
		return (-1);
	}
	if (sf_write_all(fd, data, len) != 0)
		goto fail;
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
		if (strcmp(f->name, sf_law.name) == 0)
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

	tok = sf_token(&p);
	if (tok == NULL || sf_token(&p) != NULL || !sf_is_word(tok)) {
		xasprintf(why, "%s: expected one word", f->name);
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

/* Why the directory sb may not hold a state directory, or NULL. */
static const char *
sf_unsafe_dir(const struct stat *sb)
{
	if (!S_ISDIR(sb->st_mode))
		return ("it is not a directory");
	if (sb->st_uid != geteuid() && sb->st_uid != 0)
		return ("it belongs to another user");
	if ((sb->st_mode & S_ISVTX) == 0 && ((sb->st_mode & S_IWOTH) != 0 ||
	    ((sb->st_mode & S_IWGRP) != 0 && sb->st_gid != getegid())))
		return ("others may write to it");
	return (NULL);
}

/*
 * Check the directories from the root down to the state directory dir:
 * each must belong to the user or to root and be writable by no one else
 * (a sticky directory such as /tmp excepted), or its owner could swap
 * what lies below it.  The real path is checked, links resolved.
 */
static int
sf_check_chain(const char *dir, char **cause)
{
	struct stat sb;
	const char *why = NULL;
	char *real, *q, c;
	size_t i, len;

	if ((real = realpath(dir, NULL)) == NULL) {
		q = policy_quote(dir);
		xasprintf(cause, "%s: %s", q, strerror(errno));
		free(q);
		return (-1);
	}
	len = strlen(real);
	for (i = 1; i <= len && why == NULL; i++) {
		if (real[i] != '/' && real[i] != '\0')
			continue;
		c = real[i];
		real[i] = '\0';
		if (lstat(i == 1 ? "/" : real, &sb) == -1)
			why = strerror(errno);
		else
			why = sf_unsafe_dir(&sb);
		if (why == NULL)
			real[i] = c;
	}
	if (why != NULL) {
		q = policy_quote(*real == '\0' ? "/" : real);
		xasprintf(cause, "state directory refused: %s: %s", q, why);
		free(q);
	}
	free(real);
	return (why != NULL ? -1 : 0);
}

int
statefile_dir_name(char **dir, char **cause)
{
	const char *xdg, *home;
	struct passwd *pw;
	char *d;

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
	*dir = d;
	return (0);
}

int
statefile_dir(char **dir, char **cause)
{
	struct stat sb;
	char *d, *q;

	if (statefile_dir_name(&d, cause) != 0)
		return (-1);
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
	if (sf_check_chain(d, cause) != 0)
		goto fail;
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
