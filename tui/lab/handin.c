/*
 * handin.c -- writing a hand-in into the box, and reading its record.
 *
 * The box is opened once, without following a symbolic link, and checked
 * through that descriptor: a directory, not the user's own nor of one of
 * the user's groups, not writable by its group or by others unless the
 * sticky bit keeps students from removing each other's files.  The file
 * is then created relative to that descriptor with
 * O_CREAT|O_EXCL|O_NOFOLLOW under a name with 128 random bits in it, so
 * that nothing planted beforehand is written through or stands in the
 * way.  Its mode is 0640
 * when the box is set-group-ID (the file takes the box's group, the
 * instructor's), else 0600: the student's own group, often every
 * student, must not be able to read it.
 */

#include "config.h"

#include <sys/random.h>
#include <sys/stat.h>

#include <errno.h>
#include <grp.h>
#include <fcntl.h>
#include <pwd.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "handin.h"
#include "handin-helper.h"
#include "progress.h"
#include "report.h"
#include "tui/policy.h"
#include "tui/util.h"

/* A directory descriptor that needs only search permission, if any. */
#if defined(O_PATH)
#define HANDIN_DIR_FLAGS	(O_PATH | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC)
#elif defined(O_SEARCH)
#define HANDIN_DIR_FLAGS	(O_SEARCH | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC)
#else
#define HANDIN_DIR_FLAGS	(O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC)
#endif

/* The user running steerlab, from the password database. */
static int
handin_user(char *user, char **cause)
{
	struct passwd *pw;
	uid_t uid = getuid();

	errno = 0;
	if ((pw = getpwuid(uid)) == NULL) {
		xasprintf(cause, "user id %lu is not in the password database",
		    (unsigned long)uid);
		return (-1);
	}
	if (!helper_word(pw->pw_name, HANDIN_USER_MAX)) {
		xasprintf(cause, "the user name of user id %lu is not a plain "
		    "word of at most %d letters, digits, '.', '_' and '-'",
		    (unsigned long)uid, HANDIN_USER_MAX);
		return (-1);
	}
	snprintf(user, HANDIN_USER_MAX + 1, "%s", pw->pw_name);
	return (0);
}

/*
 * Keep in p only the lesson that name names (exactly, or as the unique
 * prefix of one played), and set what to its name; NULL keeps all.
 */
static int
handin_select(struct progress *p, const char *name, char *what,
    char **cause)
{
	struct buf list = { NULL, 0, 0 };
	char *q;
	int i, found = -1, n = 0;

	if (name == NULL) {
		if (p->n == 0) {
			*cause = xstrdup("no lesson has been played yet: "
			    "nothing to hand in");
			return (-1);
		}
		snprintf(what, PROGRESS_NAME_MAX + 1, "all");
		return (0);
	}
	for (i = 0; i < p->n; i++) {
		if (strcmp(p->lesson[i].name, name) == 0) {
			found = i;
			n = 1;
			break;
		}
		if (strncmp(p->lesson[i].name, name, strlen(name)) == 0) {
			found = i;
			n++;
		}
	}
	if (n != 1) {
		q = policy_quote(name);
		for (i = 0; i < p->n; i++) {
			if (n == 0 || strncmp(p->lesson[i].name, name,
			    strlen(name)) == 0)
				buf_printf(&list, "%s%s", list.len > 0 ?
				    ", " : "", p->lesson[i].name);
		}
		if (n > 1)
			xasprintf(cause, "lesson %s could be: %s", q, list.p);
		else if (p->n == 0)
			xasprintf(cause, "lesson %s has not been played (no "
			    "lesson has)", q);
		else
			xasprintf(cause, "lesson %s has not been played; "
			    "played: %s", q, list.p);
		free(q);
		free(list.p);
		return (-1);
	}
	snprintf(what, PROGRESS_NAME_MAX + 1, "%s", p->lesson[found].name);
	for (i = 0; i < p->n; i++) {
		if (i != found) {
			free(p->lesson[i].step);
			free(p->lesson[i].answer);
		}
	}
	p->lesson[0] = p->lesson[found];
	p->n = 1;
	return (0);
}

/* The file's text: the report, then the record in its fenced block. */
static char *
handin_text(const struct session *s, const struct progress *p,
    const char *user, const char *what, time_t now)
{
	struct buf b = { NULL, 0, 0 };
	char *report, *prog;

	report = report_format_progress(s, p);
	prog = progress_format(p);
	buf_adds(&b, report);
	buf_printf(&b, "\n## Hand-in record\n\nWhat the instructor's view "
	    "reads (`steerlab --class`):\n\n");
	buf_printf(&b, "%s\nsteerlab-handin %d\nuser %s\nhanded-in %s\n"
	    "written %lld\nstarted %lld\n", HANDIN_FENCE, HANDIN_VERSION, user,
	    what, (long long)now, (long long)(s->opts.started != 0 ?
	    s->opts.started : (long long)now));
	buf_adds(&b, prog);
	buf_printf(&b, "```\n");
	free(report);
	free(prog);
	return (b.p);
}

/*
 * Refuse a box (quoted q, of sb) that would let its user at the other
 * students' hand-ins: one the user owns, or whose group is one of the
 * user's own (every student's, often), so that a set-group-ID box gives
 * each file to a group the students are in.  0, or -1 with *cause.
 */
static int
handin_box_people(const char *q, const struct stat *sb, char **cause)
{
	struct group *gr;
	gid_t *groups;
	char gname[64];
	int i, n, mine = 0;

	if (sb->st_uid == geteuid()) {
		xasprintf(cause, "the hand-in box %s belongs to you: its owner "
		    "can read and remove every hand-in, so it must belong to "
		    "the instructor or to root (chown teacher %s)", q, q);
		return (-1);
	}
	if (sb->st_gid == getegid() || sb->st_gid == getgid())
		mine = 1;
	if (!mine && (n = getgroups(0, NULL)) > 0) {
		groups = xcalloc((size_t)n, sizeof *groups);
		n = getgroups(n, groups);
		for (i = 0; i < n && !mine; i++)
			mine = groups[i] == sb->st_gid;
		free(groups);
	}
	if (!mine)
		return (0);
	if ((gr = getgrgid(sb->st_gid)) != NULL)
		snprintf(gname, sizeof gname, "%s", gr->gr_name);
	else
		snprintf(gname, sizeof gname, "%lu", (unsigned long)sb->st_gid);
	xasprintf(cause, "the hand-in box %s belongs to group %s, one of "
	    "yours: every member could read the hand-ins given to it; give "
	    "the box a group of instructors that no student is in (chgrp "
	    "staff %s)", q, gname, q);
	return (-1);
}

/*
 * Open the box named dir and check it: 0 with *dfd and *sb, or -1 with
 * *cause saying what is wrong with it.
 */
static int
handin_open_box(const char *dir, int *dfd, struct stat *sb, char **cause)
{
	struct stat lsb;
	char *q = policy_quote(dir);

	if (lstat(dir, &lsb) != 0) {
		xasprintf(cause, "the hand-in box %s %s", q, errno == ENOENT ?
		    "does not exist" : strerror(errno));
		goto fail;
	}
	if (S_ISLNK(lsb.st_mode)) {
		xasprintf(cause, "the hand-in box %s is a symbolic link; it "
		    "must be the directory itself", q);
		goto fail;
	}
	if (!S_ISDIR(lsb.st_mode)) {
		xasprintf(cause, "the hand-in box %s is not a directory", q);
		goto fail;
	}
	if ((*dfd = open(dir, HANDIN_DIR_FLAGS)) == -1) {
		xasprintf(cause, "the hand-in box %s: %s", q, strerror(errno));
		goto fail;
	}
	if (fstat(*dfd, sb) != 0 || sb->st_dev != lsb.st_dev ||
	    sb->st_ino != lsb.st_ino || !S_ISDIR(sb->st_mode)) {
		xasprintf(cause, "the hand-in box %s changed while it was "
		    "opened", q);
		close(*dfd);
		goto fail;
	}
	if ((sb->st_mode & (S_IWGRP | S_IWOTH)) != 0 &&
	    (sb->st_mode & S_ISVTX) == 0) {
		xasprintf(cause, "the hand-in box %s is writable by %s without "
		    "the sticky bit, so anyone could remove hand-ins (mode "
		    "%04o; it should be 1733 or 3733)", q,
		    (sb->st_mode & S_IWOTH) != 0 ? "others" : "its group",
		    (unsigned)(sb->st_mode & 07777));
		close(*dfd);
		goto fail;
	}
	if (handin_box_people(q, sb, cause) != 0) {
		close(*dfd);
		goto fail;
	}
	free(q);
	return (0);
fail:
	free(q);
	return (-1);
}

/* Create file in the box and write text to it; nothing is left on error. */
static int
handin_create(int dfd, const char *dir, const char *file, mode_t mode,
    const char *text, char **cause)
{
	size_t len = strlen(text), off = 0;
	ssize_t n;
	char *q = policy_quote(file), *qd = policy_quote(dir);
	int fd, e;

	fd = openat(dfd, file, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW |
	    O_CLOEXEC, mode);
	if (fd == -1) {
		e = errno;
		if (errno == EEXIST)
			xasprintf(cause, "%s already exists in the hand-in box; "
			    "nothing written", q);
		else
			xasprintf(cause, "cannot create %s in the hand-in box "
			    "%s: %s", q, qd, strerror(errno));
		free(q);
		free(qd);
		errno = e;
		return (-1);
	}
	e = fchmod(fd, mode) != 0 ? errno : 0;	/* whatever the umask */
	while (e == 0 && off < len) {
		if ((n = write(fd, text + off, len - off)) < 0) {
			if (errno != EINTR)
				e = errno;
			continue;
		}
		off += (size_t)n;
	}
	if (e == 0 && fsync(fd) != 0)
		e = errno;
	if (close(fd) != 0 && e == 0)
		e = errno;
	if (e != 0) {
		unlinkat(dfd, file, 0);
		xasprintf(cause, "writing %s in the hand-in box %s: %s; nothing "
		    "kept", q, qd, strerror(e));
	}
	free(q);
	free(qd);
	errno = e;
	return (e == 0 ? 0 : -1);
}

/*
 * HANDIN_RANDOM bytes from the kernel's random source, in hex into rnd:
 * the part of a hand-in's name that no one can guess, so that no one can
 * plant a file under it beforehand or tell from the box whether someone
 * has handed in.  0, or -1 with *cause.
 */
static int
handin_random(char *rnd, char **cause)
{
	static const char hex[] = "0123456789abcdef";
	unsigned char b[HANDIN_RANDOM];
	size_t off = 0;
	ssize_t n;
	int i;

	while (off < sizeof b) {
		if ((n = getrandom(b + off, sizeof b - off, 0)) < 0) {
			if (errno == EINTR)
				continue;
			xasprintf(cause, "no random bytes for the hand-in's "
			    "name: %s", strerror(errno));
			return (-1);
		}
		off += (size_t)n;
	}
	for (i = 0; i < HANDIN_RANDOM; i++) {
		rnd[2 * i] = hex[b[i] >> 4];
		rnd[2 * i + 1] = hex[b[i] & 0xf];
	}
	rnd[2 * HANDIN_RANDOM] = '\0';
	return (0);
}

int
handin_lessons(const struct session *s, const char *lesson,
    struct progress *p, char *what, char **cause)
{
	char *problem;
	int i, n;

	progress_get(s, p, &problem);
	if (problem != NULL) {
		xasprintf(cause, "the lesson progress cannot be read: %s",
		    problem);
		free(problem);
		progress_free(p);
		return (-1);
	}
	/* An earlier version's record stays in the progress, not handed in. */
	for (i = n = 0; i < p->n; i++) {
		if (p->lesson[i].old) {
			free(p->lesson[i].step);
			free(p->lesson[i].answer);
		} else
			p->lesson[n++] = p->lesson[i];
	}
	p->n = n;
	if (handin_select(p, lesson, what, cause) != 0) {
		progress_free(p);
		return (-1);
	}
	return (0);
}

int
handin_write(const struct session *s, const char *lesson, char **file,
    char **cause)
{
	struct progress p;
	struct stat sb;
	struct tm tm;
	char user[HANDIN_USER_MAX + 1], what[PROGRESS_NAME_MAX + 1];
	char stamp[32], rnd[HANDIN_RANDOM * 2 + 1], *text;
	time_t now;
	int dfd, rv, tries;

	*file = NULL;
	*cause = NULL;
	if (s->opts.handin == NULL) {
		*cause = xstrdup("no hand-in box: the administrator names one "
		    "with STEERLAB_HANDIN=DIR or --handin-dir DIR");
		return (-1);
	}
	if (policy_check_handin(s, cause) != 0 || handin_user(user, cause) != 0)
		return (-1);
	if (handin_lessons(s, lesson, &p, what, cause) != 0)
		return (-1);
	if (handin_spool_is(s->opts.handin)) {
		text = handin_text(s, &p, user, what, time(NULL));
		rv = handin_spool_write(what, text, file, cause);
		free(text);
		progress_free(&p);
		return (rv);
	}
	if (handin_open_box(s->opts.handin, &dfd, &sb, cause) != 0) {
		progress_free(&p);
		return (-1);
	}
	now = time(NULL);
	if (gmtime_r(&now, &tm) == NULL ||
	    strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm) == 0)
		snprintf(stamp, sizeof stamp, "%lld", (long long)now);
	text = handin_text(s, &p, user, what, now);
	rv = -1;
	for (tries = 0; rv != 0 && tries < HANDIN_TRIES; tries++) {
		free(*file);
		*file = NULL;
		free(*cause);
		*cause = NULL;
		if (handin_random(rnd, cause) != 0)
			break;
		xasprintf(file, "%s-%s-%s-%s.md", user, what, stamp, rnd);
		rv = handin_create(dfd, s->opts.handin, *file,
		    (sb.st_mode & S_ISGID) != 0 ? 0640 : 0600, text, cause);
		if (rv != 0 && errno != EEXIST)
			break;
	}
	close(dfd);
	free(text);
	progress_free(&p);
	if (rv != 0) {
		free(*file);
		*file = NULL;
	}
	return (rv);
}

/* ------------------------------------------------------------ reading */

/* The next line of [*q, end) into line (cut at size); 0 at the end. */
static int
handin_line(const char **q, const char *end, char *line, size_t size)
{
	const char *nl;
	size_t n;

	if (*q >= end)
		return (0);
	if ((nl = memchr(*q, '\n', (size_t)(end - *q))) == NULL)
		nl = end;
	n = (size_t)(nl - *q);
	if (n >= size)
		n = size - 1;
	memcpy(line, *q, n);
	line[n] = '\0';
	*q = nl + 1;
	return (1);
}

/* The start of the last fence line of the record in buf, or NULL. */
static const char *
handin_fence(const char *buf, size_t len, long *lineno)
{
	const char *q, *end = buf + len, *fence = NULL;
	size_t flen = strlen(HANDIN_FENCE);
	long n = 1;

	for (q = buf; q != NULL && q < end; n++) {
		if ((size_t)(end - q) > flen && memcmp(q, HANDIN_FENCE,
		    flen) == 0 && q[flen] == '\n') {
			fence = q;
			*lineno = n;
		}
		if ((q = memchr(q, '\n', (size_t)(end - q))) != NULL)
			q++;
	}
	return (fence);
}

/* The start of the line "```" that closes the record, or NULL. */
static const char *
handin_close(const char *q, const char *end)
{
	while (q != NULL && q < end) {
		if ((size_t)(end - q) >= 3 && memcmp(q, "```", 3) == 0 &&
		    (q + 3 == end || q[3] == '\n'))
			return (q);
		if ((q = memchr(q, '\n', (size_t)(end - q))) != NULL)
			q++;
	}
	return (NULL);
}

/* Check one header line "KEY VALUE" and store its value in h. */
static int
handin_header(struct handin *h, int i, const char *line, long lineno,
    char **cause)
{
	static const char *const keys[] = { "steerlab-handin", "user",
	    "handed-in", "written", "started" };
	const char *v;
	size_t k = strlen(keys[i]);
	long long t;
	int ok;

	if (strncmp(line, keys[i], k) != 0 || line[k] != ' ') {
		xasprintf(cause, "line %ld: expected \"%s ...\"", lineno,
		    keys[i]);
		return (-1);
	}
	v = line + k + 1;
	switch (i) {
	case 0:
		ok = strcmp(v, "1") == 0;
		break;
	case 1:
		if ((ok = helper_word(v, HANDIN_USER_MAX)))
			snprintf(h->user, sizeof h->user, "%s", v);
		break;
	case 2:
		if ((ok = helper_word(v, PROGRESS_NAME_MAX)))
			snprintf(h->what, sizeof h->what, "%s", v);
		break;
	default:
		if ((ok = progress_time(v, &t) == 0))
			*(i == 3 ? &h->written : &h->started) = t;
		break;
	}
	if (!ok) {
		xasprintf(cause, "line %ld: %s", lineno, i == 0 ? "a record "
		    "version this steerlab does not read" : i == 3 || i == 4 ?
		    "the time is not a count of seconds" : "not a plain name");
		return (-1);
	}
	return (0);
}

int
handin_parse(struct handin *h, const char *buf, size_t len, char **cause)
{
	const char *q, *end = buf + len, *fence, *close;
	char line[256], *perr;
	long lineno = 0;
	int i;

	memset(h, 0, sizeof *h);
	if (memchr(buf, '\0', len) != NULL) {
		*cause = xstrdup("a NUL byte in the file");
		return (-1);
	}
	if ((fence = handin_fence(buf, len, &lineno)) == NULL) {
		xasprintf(cause, "no hand-in record (no line %s)",
		    HANDIN_FENCE);
		return (-1);
	}
	q = fence + strlen(HANDIN_FENCE) + 1;
	for (i = 0; i < 5; i++) {
		lineno++;
		if (!handin_line(&q, end, line, sizeof line))
			line[0] = '\0';
		if (handin_header(h, i, line, lineno, cause) != 0) {
			memset(h, 0, sizeof *h);
			return (-1);
		}
	}
	if ((close = handin_close(q, end)) == NULL) {
		*cause = xstrdup("the record has no closing ```");
		memset(h, 0, sizeof *h);
		return (-1);
	}
	if (progress_parse(&h->progress, "progress in the record", q,
	    (size_t)(close - q), &perr) != 0) {
		*cause = perr;
		memset(h, 0, sizeof *h);
		return (-1);
	}
	return (0);
}

void
handin_free(struct handin *h)
{
	progress_free(&h->progress);
	memset(h, 0, sizeof *h);
}
