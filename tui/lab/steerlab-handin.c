/*
 * steerlab-handin.c -- the set-group-ID helper that puts a hand-in into
 * the spool box, where no student can reach it (the design of crontab's
 * and at's spools).
 *
 * steerlab runs it by the absolute path fixed when both were built, as
 * "steerlab-handin LESSON", with the hand-in on standard input.  It is
 * installed set-group-ID to a group of its own; the spool box,
 * HANDIN_SPOOL, belongs to root and that group with mode 1770 (or 1730),
 * so that a student has no search permission on it and cannot open,
 * stat, list, rename or remove what they or anyone handed in, while the
 * instructor, in the group, reads it.
 *
 * The helper trusts nothing of its caller but the real user ID.  It
 * drops the environment before anything else, never sets a locale,
 * opens no terminal and refuses one on standard input, takes the lesson
 * name as its only argument, gets the user from the password database,
 * reads at most HANDIN_MAX bytes and checks that they are a hand-in
 * record of this user and this lesson, and creates a new file with
 * O_EXCL|O_NOFOLLOW, mode 0640, under a name with 128 random bits.  It
 * prints the name of the file on standard output.
 */

#include "config.h"

#include <sys/random.h>
#include <sys/stat.h>

#include <errno.h>
#include <fcntl.h>
#include <grp.h>
#include <pwd.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "handin-helper.h"

extern char **environ;

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HELPER_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define HELPER_ASAN 1
#endif

#ifdef HELPER_ASAN
/*
 * LeakSanitizer stops the process's threads with ptrace to scan them at
 * exit, which a set-group-ID process, not dumpable, does not allow: the
 * check fails and the helper would exit 1 after its work was done.  A
 * sanitizer build of the helper is tested for what ASan finds while it
 * runs; its leaks are not checked.
 */
int __lsan_is_turned_off(void);

int
__lsan_is_turned_off(void)
{
	return (1);
}
#endif

/* Say what is wrong on stderr and end with status 1. */
static void
helper_die(const char *fmt, ...)
{
	va_list ap;

	fputs("steerlab-handin: ", stderr);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fputc('\n', stderr);
	exit(1);
}

/* Standard input, output and error open: else a file could land there. */
static void
helper_fds(void)
{
	int fd;

	for (fd = 0; fd <= 2; fd++) {
		if (fcntl(fd, F_GETFD) == -1 && open("/dev/null", fd == 0 ?
		    O_RDONLY : O_WRONLY) != fd)
			_exit(1);
	}
}

/* Read standard input, at most HELPER_MAX bytes, into buf. */
static size_t
helper_read(char *buf)
{
	size_t len = 0;
	ssize_t n;

	while (len <= HELPER_MAX) {
		n = read(0, buf + len, HELPER_MAX + 1 - len);
		if (n < 0 && errno == EINTR)
			continue;
		if (n < 0)
			helper_die("reading the hand-in: %s", strerror(errno));
		if (n == 0)
			return (len);
		len += (size_t)n;
	}
	helper_die("the hand-in is over %d bytes", HELPER_MAX);
	return (0);
}

/* Is the real user in group gid? */
static int
helper_in_group(gid_t gid)
{
	gid_t groups[256];
	int i, n;

	if (getgid() == gid)
		return (1);
	if ((n = getgroups(256, groups)) < 0)
		return (1);	/* too many to tell: as if */
	for (i = 0; i < n; i++) {
		if (groups[i] == gid)
			return (1);
	}
	return (0);
}

/* Open the spool box and check it; its descriptor. */
static int
helper_box(void)
{
	struct stat sb;
	int dfd;

	if (getegid() == getgid())
		helper_die("not set-group-ID: as root, chgrp %s %s; chmod "
		    "2755 %s (make install does it)", HANDIN_GROUP,
		    HANDIN_HELPER, HANDIN_HELPER);
	dfd = open(HANDIN_SPOOL, O_RDONLY | O_DIRECTORY | O_NOFOLLOW |
	    O_CLOEXEC);
	if (dfd == -1)
		helper_die("the spool box %s: %s", HANDIN_SPOOL,
		    strerror(errno));
	if (fstat(dfd, &sb) != 0 || !S_ISDIR(sb.st_mode))
		helper_die("the spool box %s is not a directory", HANDIN_SPOOL);
	if (sb.st_uid != 0 || sb.st_gid != getegid() ||
	    (sb.st_mode & 07) != 0 || (sb.st_mode & S_ISVTX) == 0 ||
	    (sb.st_mode & S_IWGRP) == 0)
		helper_die("the spool box %s must belong to root and to this "
		    "helper's group, mode 1770 or 1730 (it is %04o)",
		    HANDIN_SPOOL, (unsigned)(sb.st_mode & 07777));
	if (helper_in_group(sb.st_gid))
		helper_die("you are in the spool box's group, which can read "
		    "every hand-in: hand in as a student");
	return (dfd);
}

/* The name of a new hand-in: USER-LESSON-YYYYMMDD-HHMMSS-RANDOM.md. */
static void
helper_name(char *name, size_t size, const char *user, const char *lesson)
{
	static const char hex[] = "0123456789abcdef";
	unsigned char b[16];
	char stamp[32], rnd[33];
	struct tm tm;
	time_t now = time(NULL);
	size_t off = 0;
	ssize_t n;
	int i;

	while (off < sizeof b) {
		if ((n = getrandom(b + off, sizeof b - off, 0)) < 0) {
			if (errno == EINTR)
				continue;
			helper_die("no random bytes: %s", strerror(errno));
		}
		off += (size_t)n;
	}
	for (i = 0; i < 16; i++) {
		rnd[2 * i] = hex[b[i] >> 4];
		rnd[2 * i + 1] = hex[b[i] & 0xf];
	}
	rnd[32] = '\0';
	if (gmtime_r(&now, &tm) == NULL ||
	    strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm) == 0)
		snprintf(stamp, sizeof stamp, "%lld", (long long)now);
	snprintf(name, size, "%s-%s-%s-%s.md", user, lesson, stamp, rnd);
}

/* Write buf into a new file in the box; its name into name. */
static void
helper_write(int dfd, const char *user, const char *lesson, const char *buf,
    size_t len, char *name, size_t size)
{
	size_t off = 0;
	ssize_t n;
	int fd = -1, tries, e = 0;

	for (tries = 0; fd == -1 && tries < 8; tries++) {
		helper_name(name, size, user, lesson);
		fd = openat(dfd, name, O_WRONLY | O_CREAT | O_EXCL |
		    O_NOFOLLOW | O_CLOEXEC, 0640);
		if (fd == -1 && errno != EEXIST)
			break;
	}
	if (fd == -1)
		helper_die("cannot create the hand-in: %s", strerror(errno));
	if (fchmod(fd, 0640) != 0)
		e = errno;
	while (e == 0 && off < len) {
		if ((n = write(fd, buf + off, len - off)) < 0) {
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
		unlinkat(dfd, name, 0);
		helper_die("writing the hand-in: %s; nothing kept", strerror(e));
	}
}

int
main(int argc, char **argv)
{
	static char *noenv[] = { NULL };
	static char buf[HELPER_MAX + 1];
	struct passwd *pw;
	char name[HELPER_WORD_MAX * 2 + 64], user[HELPER_WORD_MAX + 1];
	const char *why;
	size_t len;
	int dfd;

	environ = noenv;
	umask(077);
	helper_fds();
	if (argc != 2)
		helper_die("usage: steerlab-handin LESSON, the hand-in on "
		    "standard input (steerlab's handin runs it)");
	if (isatty(0))
		helper_die("standard input is a terminal: steerlab's handin "
		    "gives the hand-in on a pipe");
	if ((pw = getpwuid(getuid())) == NULL)
		helper_die("user id %lu is not in the password database",
		    (unsigned long)getuid());
	if (!helper_word(pw->pw_name, HELPER_WORD_MAX))
		helper_die("the user name is not a plain name");
	snprintf(user, sizeof user, "%s", pw->pw_name);
	dfd = helper_box();
	len = helper_read(buf);
	if ((why = helper_check(argv[1], user, buf, len)) != NULL)
		helper_die("%s", why);
	helper_write(dfd, user, argv[1], buf, len, name, sizeof name);
	close(dfd);
	if (printf("%s\n", name) < 0 || fflush(stdout) != 0)
		return (1);
	return (0);
}
