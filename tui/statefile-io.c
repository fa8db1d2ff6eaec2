/*
 * statefile-io.c -- the files of steerlab's state on disk: writing one
 * atomically (a temporary file beside it, synced, renamed over it, the
 * directory synced, no symbolic link followed), reading one with care
 * (a regular file, never a FIFO or a device, of a bounded size), and the
 * state directory, made with mode 0700 and refused when someone else
 * could write along its path.  What the save file holds is statefile.c's.
 */

#include "config.h"

#include <sys/stat.h>

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <pwd.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "policy.h"
#include "statefile.h"
#include "util.h"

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

/*
 * Check the chain down to the deepest directory of dir that exists, so
 * that nothing is created below one that would be refused.
 */
static int
sf_check_existing(const char *dir, char **cause)
{
	struct stat sb;
	char *copy, *slash;
	int rv;

	copy = xstrdup(dir);
	while (lstat(copy, &sb) == -1 && errno == ENOENT &&
	    (slash = strrchr(copy, '/')) != NULL && slash != copy)
		*slash = '\0';
	rv = sf_check_chain(copy, cause);
	free(copy);
	return (rv);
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
	if (sf_check_existing(d, cause) != 0 || sf_mkdirs(d, cause) != 0) {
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
