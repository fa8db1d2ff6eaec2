/*
 * class-read.c -- reading a hand-in box for the class view, bounded and
 * kept between refreshes, and the ledger of what each hand-in held.
 *
 * Each entry is looked at with fstatat() (no link followed), opened
 * with O_NOFOLLOW|O_NONBLOCK and checked again through the descriptor,
 * read up to HANDIN_MAX bytes and parsed by handin_parse().  Only a
 * record that names the user who owns the file, written no later than
 * a few minutes from now, is taken.  The ledger, STATEDIR/class-ledger,
 * has a line per hand-in first seen in a box:
 *
 *	steerlab-class-ledger 1
 *	BOX SHA256 FIRST NAME
 *
 * BOX the first 16 hex digits of the SHA-256 of the box's real path,
 * FIRST when it was first seen (s since 1970), NAME the file's name in
 * hex, whatever it holds.
 */

#include "config.h"

#include <sys/stat.h>

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <pwd.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "class-int.h"
#include "handin.h"
#include "progress.h"
#include "sha256.h"
#include "tui/fmt.h"
#include "tui/statefile.h"
#include "tui/util.h"

#define LEDGER_FILE	"class-ledger"
#define LEDGER_MAX	(16 * 1024 * 1024)	/* largest ledger read */
#define LEDGER_HEAD	"steerlab-class-ledger 1\n"

const char *
class_when(char *buf, size_t size, long long t)
{
	time_t tt = (time_t)t;
	struct tm tm;

	if (localtime_r(&tt, &tm) == NULL ||
	    strftime(buf, size, "%Y-%m-%d %H:%M:%S", &tm) == 0)
		snprintf(buf, size, "%lld", t);
	return (buf);
}

/* ------------------------------------------------------------ ledger */

/* s in hex, allocated. */
static char *
read_hex(const char *s)
{
	static const char digits[] = "0123456789abcdef";
	size_t i, n = strlen(s);
	char *h = xmalloc(2 * n + 1);

	for (i = 0; i < n; i++) {
		h[2 * i] = digits[(unsigned char)s[i] >> 4];
		h[2 * i + 1] = digits[(unsigned char)s[i] & 0xf];
	}
	h[2 * n] = '\0';
	return (h);
}

/* The text of hex h, allocated, or NULL if it is not hex of a name. */
static char *
read_unhex(const char *h)
{
	size_t i, n = strlen(h);
	char *s;
	int hi, lo;

	if (n == 0 || n % 2 != 0 || n > 2 * NAME_MAX)
		return (NULL);
	s = xmalloc(n / 2 + 1);
	for (i = 0; i < n / 2; i++) {
		hi = h[2 * i] >= 'a' ? h[2 * i] - 'a' + 10 : h[2 * i] - '0';
		lo = h[2 * i + 1] >= 'a' ? h[2 * i + 1] - 'a' + 10 :
		    h[2 * i + 1] - '0';
		if (hi < 0 || hi > 15 || lo < 0 || lo > 15 ||
		    (hi == 0 && lo == 0)) {
			free(s);
			return (NULL);
		}
		s[i] = (char)(hi << 4 | lo);
	}
	s[n / 2] = '\0';
	return (s);
}

/* Is s n lowercase hex digits? */
static int
read_is_hex(const char *s, size_t n)
{
	size_t i;

	for (i = 0; i < n; i++) {
		if (!((s[i] >= '0' && s[i] <= '9') || (s[i] >= 'a' &&
		    s[i] <= 'f')))
			return (0);
	}
	return (s[n] == '\0');
}

/*
 * Load the ledger's lines for box b.  No ledger yet is an empty one; one
 * that cannot be read or is damaged is said in b->noledger and not kept.
 */
static void
ledger_load(struct class_box *b, const char *path)
{
	struct stat sb;
	char *buf, *line, *p, *w[5], *name, *cause = NULL;
	size_t len;
	long long first;
	int n;

	if (lstat(path, &sb) != 0 && errno == ENOENT)
		return;
	if (statefile_read(path, LEDGER_MAX, &buf, &len, &cause) != 0) {
		xasprintf(&b->noledger, "the ledger %s: %s", path, cause);
		free(cause);
		return;
	}
	if (strncmp(buf, LEDGER_HEAD, strlen(LEDGER_HEAD)) != 0) {
		xasprintf(&b->noledger, "the ledger %s is not one this steerlab "
		    "reads; it is left as it is", path);
		free(buf);
		return;
	}
	for (p = buf + strlen(LEDGER_HEAD); (line = strsep(&p, "\n")) != NULL; ) {
		if (*line == '\0')
			continue;
		for (n = 0; n < 5 && (w[n] = strsep(&line, " ")) != NULL; n++)
			;
		if (n != 4 || strcmp(w[0], b->key) != 0)
			continue;
		if (!read_is_hex(w[1], SHA256_HEX) ||
		    progress_time(w[2], &first) != 0 ||
		    (name = read_unhex(w[3])) == NULL)
			continue;
		b->seen = xrealloc(b->seen, (size_t)(b->nseen + 1) *
		    sizeof *b->seen);
		b->seen[b->nseen].name = name;
		snprintf(b->seen[b->nseen].sha, sizeof b->seen[b->nseen].sha,
		    "%s", w[1]);
		b->seen[b->nseen].first = first;
		b->seen[b->nseen].found = 0;
		b->nseen++;
	}
	free(buf);
}

/* Write the ledger back: the other boxes' lines as they were, then b's. */
static void
ledger_save(struct class_box *b, const char *path)
{
	struct buf t = { NULL, 0, 0 };
	char *old = NULL, *line, *p, *hex, *cause = NULL;
	size_t len;
	int i;

	buf_adds(&t, LEDGER_HEAD);
	if (statefile_read(path, LEDGER_MAX, &old, &len, &cause) == 0) {
		p = old + (strncmp(old, LEDGER_HEAD, strlen(LEDGER_HEAD)) == 0 ?
		    strlen(LEDGER_HEAD) : len);
		while ((line = strsep(&p, "\n")) != NULL) {
			if (*line != '\0' && strncmp(line, b->key,
			    strlen(b->key)) != 0)
				buf_printf(&t, "%s\n", line);
		}
	}
	free(old);
	free(cause);
	cause = NULL;
	for (i = 0; i < b->nseen; i++) {
		hex = read_hex(b->seen[i].name);
		buf_printf(&t, "%s %s %lld %s\n", b->key, b->seen[i].sha,
		    b->seen[i].first, hex);
		free(hex);
	}
	if (t.len > LEDGER_MAX)
		xasprintf(&b->noledger, "the ledger would be over %d bytes: "
		    "not saved", LEDGER_MAX);
	else if (statefile_write_atomic(path, t.p, t.len, &cause) != 0) {
		xasprintf(&b->noledger, "the ledger cannot be saved: %s", cause);
		free(cause);
	}
	free(t.p);
}

/* The ledger's entry for name, or NULL. */
static struct class_seen *
ledger_find(struct class_box *b, const char *name)
{
	int i;

	for (i = 0; i < b->nseen; i++) {
		if (strcmp(b->seen[i].name, name) == 0)
			return (&b->seen[i]);
	}
	return (NULL);
}

/*
 * Check the box's entries against the ledger, add the hand-ins seen for
 * the first time, and save it if that changed it.
 */
static void
ledger_check(struct class_box *b, const char *dir)
{
	struct class_entry *e;
	struct class_seen *s;
	char *path = NULL, *real, *cause = NULL, when[32], *q;
	char key[SHA256_HEX + 1];
	long long now = (long long)time(NULL);
	int i, added = 0;

	free(b->noledger);
	b->noledger = NULL;
	for (i = 0; i < b->nremoved; i++)
		free(b->removed[i]);
	free(b->removed);
	b->removed = NULL;
	b->nremoved = 0;
	if ((real = realpath(dir, NULL)) == NULL) {
		xasprintf(&b->noledger, "no ledger: %s", strerror(errno));
		return;
	}
	sha256_hex(real, strlen(real), key);
	free(real);
	if (statefile_path(LEDGER_FILE, &path, &cause) != 0) {
		xasprintf(&b->noledger, "no ledger: %s", cause);
		free(cause);
		return;
	}
	/* Read afresh each time: another instructor's view may add to it. */
	for (i = 0; i < b->nseen; i++)
		free(b->seen[i].name);
	free(b->seen);
	b->seen = NULL;
	b->nseen = 0;
	snprintf(b->key, sizeof b->key, "%.16s", key);
	ledger_load(b, path);
	if (b->noledger != NULL) {
		free(path);
		return;
	}
	for (i = 0; i < b->n; i++) {
		e = &b->e[i];
		if ((s = ledger_find(b, e->name)) != NULL) {
			s->found = 1;
			if (e->budget || strcmp(s->sha, e->sha) == 0)
				continue;
			free(e->flag);
			xasprintf(&e->flag, "changed after hand-in: %s than the "
			    "one first seen at %s", e->sha[0] != '\0' ?
			    "its SHA-256 is another" : "it cannot be read, other",
			    class_when(when, sizeof when, s->first));
			continue;
		}
		if (!e->ok)
			continue;
		b->seen = xrealloc(b->seen, (size_t)(b->nseen + 1) *
		    sizeof *b->seen);
		s = &b->seen[b->nseen++];
		s->name = xstrdup(e->name);
		snprintf(s->sha, sizeof s->sha, "%s", e->sha);
		s->first = now;
		s->found = 1;
		added = 1;
	}
	for (i = 0; i < b->nseen; i++) {
		if (b->seen[i].found)
			continue;
		q = fmt_esc_str(b->seen[i].name);
		b->removed = xrealloc(b->removed, (size_t)(b->nremoved + 1) *
		    sizeof *b->removed);
		xasprintf(&b->removed[b->nremoved++], "%s: removed (first seen "
		    "at %s)", q, class_when(when, sizeof when,
		    b->seen[i].first));
		free(q);
	}
	if (added)
		ledger_save(b, path);
	free(path);
}

/* ----------------------------------------------------------- entries */

/* Read the file at fd (at most HANDIN_MAX bytes); NULL if it is larger. */
static char *
read_slurp(int fd, size_t *len, char **why)
{
	char *buf = xmalloc(HANDIN_MAX + 1);
	ssize_t n;

	*len = 0;
	while (*len <= HANDIN_MAX) {
		n = read(fd, buf + *len, HANDIN_MAX + 1 - *len);
		if (n < 0 && errno == EINTR)
			continue;
		if (n < 0) {
			xasprintf(why, "cannot be read: %s", strerror(errno));
			free(buf);
			return (NULL);
		}
		if (n == 0)
			return (buf);
		*len += (size_t)n;
	}
	xasprintf(why, "too large: over %d bytes", HANDIN_MAX);
	free(buf);
	return (NULL);
}

/* Is name one of the lesson directories' lessons (all, if none named)? */
static int
read_known(const struct class_box *b, const char *name)
{
	int i;

	if (b->known == NULL || b->known[0] == NULL)
		return (1);	/* no lesson directory: none to tell by */
	for (i = 0; b->known[i] != NULL; i++) {
		if (strcmp(b->known[i], name) == 0)
			return (1);
	}
	return (0);
}

/*
 * Keep of e's record only the lessons in the lesson directories,
 * counting the others, and count its steps and answers.
 */
static void
read_keep(struct class_box *b, struct class_entry *e)
{
	struct progress *p = &e->h.progress;
	int i, n = 0;

	for (i = 0; i < p->n; i++) {
		if (!read_known(b, p->lesson[i].name)) {
			free(p->lesson[i].step);
			free(p->lesson[i].answer);
			e->other++;
			continue;
		}
		e->steps += p->lesson[i].nsteps;
		e->answers += p->lesson[i].nanswers;
		p->lesson[n++] = p->lesson[i];
	}
	p->n = n;
}

/* Note why e was skipped. */
static void
read_skip(struct class_entry *e, char *why)
{
	e->why = fmt_esc_str(why);
	free(why);
}

/* Read entry e (of stat sb) of the box open at dfd. */
static void
read_take(struct class_box *b, int dfd, struct class_entry *e,
    const struct stat *sb)
{
	struct stat fsb;
	struct passwd *pw;
	char *buf, *why = NULL, when[32];
	size_t len;
	int fd;

	if (S_ISLNK(sb->st_mode) || !S_ISREG(sb->st_mode)) {
		read_skip(e, xstrdup(S_ISLNK(sb->st_mode) ?
		    "a symbolic link, not followed" : "not a regular file"));
		return;
	}
	if (sb->st_nlink != 1) {
		xasprintf(&why, "has %lu names (hard links): whose it is is not "
		    "clear", (unsigned long)sb->st_nlink);
		read_skip(e, why);
		return;
	}
	if (sb->st_size > HANDIN_MAX) {
		xasprintf(&why, "too large: %lld bytes, over %d",
		    (long long)sb->st_size, HANDIN_MAX);
		read_skip(e, why);
		return;
	}
	if (b->bytes + sb->st_size > CLASS_MAX_BYTES) {
		e->budget = 1;
		xasprintf(&why, "not read: the class view reads at most %ld MB "
		    "of hand-ins in all", CLASS_MAX_BYTES / (1024 * 1024));
		read_skip(e, why);
		return;
	}
	fd = openat(dfd, e->name, O_RDONLY | O_NOFOLLOW | O_NONBLOCK |
	    O_CLOEXEC);
	if (fd == -1) {
		xasprintf(&why, "cannot be opened: %s", strerror(errno));
		read_skip(e, why);
		return;
	}
	if (fstat(fd, &fsb) != 0 || !S_ISREG(fsb.st_mode) ||
	    fsb.st_ino != sb->st_ino || fsb.st_dev != sb->st_dev) {
		close(fd);
		read_skip(e, xstrdup("changed while it was read"));
		return;
	}
	buf = read_slurp(fd, &len, &why);
	close(fd);
	if (buf == NULL) {
		read_skip(e, why);
		return;
	}
	b->bytes += (long long)len;
	sha256_hex(buf, len, e->sha);
	if (handin_parse(&e->h, buf, len, &why) != 0) {
		free(buf);
		read_skip(e, why);
		return;
	}
	free(buf);
	pw = getpwuid(fsb.st_uid);
	if (pw == NULL || strcmp(pw->pw_name, e->h.user) != 0) {
		xasprintf(&why, "the record names user %s, but the file belongs "
		    "to %s", e->h.user, pw != NULL ? pw->pw_name : "an unknown "
		    "user");
		handin_free(&e->h);
		read_skip(e, why);
		return;
	}
	if (e->h.written > (long long)time(NULL) + CLASS_FUTURE) {
		xasprintf(&why, "its record says it was written at %s, in the "
		    "future", class_when(when, sizeof when, e->h.written));
		handin_free(&e->h);
		read_skip(e, why);
		return;
	}
	read_keep(b, e);
	if (b->steps + e->steps > CLASS_MAX_STEPS ||
	    b->answers + e->answers > CLASS_MAX_ANSWERS) {
		handin_free(&e->h);
		e->budget = 1;
		xasprintf(&why, "not kept: the class view keeps at most %ld "
		    "steps and %ld answers in all", CLASS_MAX_STEPS,
		    CLASS_MAX_ANSWERS);
		read_skip(e, why);
		return;
	}
	b->steps += e->steps;
	b->answers += e->answers;
	e->ok = 1;
	if ((long long)fsb.st_ctime > e->h.written + CLASS_CTIME_SLACK)
		xasprintf(&e->flag, "changed after hand-in: its inode changed "
		    "at %s, after its record was written", class_when(when,
		    sizeof when, (long long)fsb.st_ctime));
}

/* Empty e but for its name. */
static void
read_clear(struct class_entry *e)
{
	char *name = e->name;

	if (e->ok)
		handin_free(&e->h);
	free(e->why);
	free(e->flag);
	memset(e, 0, sizeof *e);
	e->name = name;
}

static int
read_cmp(const void *a, const void *b)
{
	return (strcmp(((const struct class_entry *)a)->name,
	    ((const struct class_entry *)b)->name));
}

/* The entry called name, or NULL. */
static struct class_entry *
read_find(struct class_box *b, const char *name)
{
	struct class_entry key;

	key.name = (char *)name;
	if (b->n == 0)
		return (NULL);
	return (bsearch(&key, b->e, (size_t)b->n, sizeof *b->e, read_cmp));
}

/* Is e as it was read, by its stat sb? */
static int
read_same(const struct class_entry *e, const struct stat *sb)
{
	return (e->dev == sb->st_dev && e->ino == sb->st_ino &&
	    e->size == sb->st_size && e->mtime.tv_sec == sb->st_mtim.tv_sec &&
	    e->mtime.tv_nsec == sb->st_mtim.tv_nsec &&
	    e->ctime.tv_sec == sb->st_ctim.tv_sec &&
	    e->ctime.tv_nsec == sb->st_ctim.tv_nsec);
}

int
class_box_read(struct class_box *b, const char *dir, char **cause)
{
	struct class_entry *e, *v = NULL;
	struct dirent *de;
	struct stat sb;
	char *q;
	DIR *d;
	int dfd, i, n = 0;

	if ((dfd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC)) == -1 ||
	    (d = fdopendir(dfd)) == NULL) {
		q = fmt_esc_str(dir);
		xasprintf(cause, "%s: %s", q, strerror(errno));
		free(q);
		if (dfd != -1)
			close(dfd);
		return (-1);
	}
	/* The entries now, those unchanged kept as they were read. */
	while ((de = readdir(d)) != NULL) {
		if (de->d_name[0] == '.')
			continue;
		v = xrealloc(v, (size_t)(n + 1) * sizeof *v);
		memset(&v[n], 0, sizeof v[n]);
		if (fstatat(dfd, de->d_name, &sb, AT_SYMLINK_NOFOLLOW) == 0 &&
		    (e = read_find(b, de->d_name)) != NULL && e->seen == 1 &&
		    read_same(e, &sb)) {
			v[n] = *e;
			e->seen = 2;	/* moved to v */
		} else
			v[n].name = xstrdup(de->d_name);
		n++;
	}
	for (i = 0; i < b->n; i++) {
		if (b->e[i].seen == 2)
			continue;
		read_clear(&b->e[i]);
		free(b->e[i].name);
	}
	free(b->e);
	if (n > 0)
		qsort(v, (size_t)n, sizeof *v, read_cmp);
	b->e = v;
	b->n = n;
	b->bytes = b->steps = b->answers = 0;
	for (i = 0; i < n; i++) {
		if (v[i].seen && v[i].ok) {
			b->bytes += (long long)v[i].size;
			b->steps += v[i].steps;
			b->answers += v[i].answers;
		}
	}
	/* Then the new and changed ones, by name, within the bounds. */
	for (i = 0; i < n; i++) {
		e = &v[i];
		if (e->seen)
			continue;
		e->seen = 1;
		if (fstatat(dfd, e->name, &sb, AT_SYMLINK_NOFOLLOW) != 0) {
			read_skip(e, xstrdup(strerror(errno)));
			continue;
		}
		e->dev = sb.st_dev;
		e->ino = sb.st_ino;
		e->size = sb.st_size;
		e->mtime = sb.st_mtim;
		e->ctime = sb.st_ctim;
		read_take(b, dfd, e, &sb);
	}
	closedir(d);
	ledger_check(b, dir);
	return (0);
}

void
class_box_free(struct class_box *b)
{
	int i;

	for (i = 0; i < b->n; i++) {
		read_clear(&b->e[i]);
		free(b->e[i].name);
	}
	for (i = 0; i < b->nseen; i++)
		free(b->seen[i].name);
	for (i = 0; i < b->nremoved; i++)
		free(b->removed[i]);
	free(b->e);
	free(b->seen);
	free(b->removed);
	free(b->noledger);
	memset(b, 0, sizeof *b);
}
