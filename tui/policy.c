/*
 * policy.c -- restricted mode: which files a session may write and read.
 *
 * Outside restricted mode every write and read is allowed here (the
 * writer and reader in statefile.c still refuse links, directories and
 * devices).  In restricted mode nothing is written and only files whose
 * real path (symbolic links and ".." resolved) lies inside a lesson
 * directory are read.  The lesson directories (a struct lesson_dirs,
 * the session's s->opts.dirs) are, in the order lessons are looked for:
 * those added with policy_add_lesson_dir(), the ones in STEERLAB_LESSONS,
 * the source tree's lessons for a program run from its build tree, and
 * the installed package data directory.
 */

#include "config.h"

#include <sys/stat.h>

#include <errno.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fmt.h"
#include "policy.h"
#include "util.h"

#define POLICY_QUOTE_MAX	60	/* bytes of user text shown */

/* Append dir, named by origin, to a list, once. */
static void
policy_push(struct lesson_dir **v, int *n, const char *dir,
    const char *origin)
{
	int i;

	if (dir == NULL || *dir == '\0')
		return;
	for (i = 0; i < *n; i++) {
		if (strcmp((*v)[i].path, dir) == 0)
			return;
	}
	*v = xrealloc(*v, (size_t)(*n + 1) * sizeof **v);
	(*v)[*n].path = xstrdup(dir);
	(*v)[*n].real = realpath(dir, NULL);
	(*v)[*n].origin = origin;
	(*n)++;
}

/*
 * The lessons of the build tree this program was run from, or NULL: a
 * program beside its config.status reads its source tree's lessons.
 */
static char *
policy_build_tree(void)
{
	char exe[PATH_MAX], *slash, *dir;
	ssize_t len;

	len = readlink("/proc/self/exe", exe, sizeof exe - 1);
	if (len <= 0)
		return (NULL);
	exe[len] = '\0';
	if ((slash = strrchr(exe, '/')) == NULL ||
	    (size_t)(slash + 1 - exe) + sizeof "config.status" > sizeof exe)
		return (NULL);
	strcpy(slash + 1, "config.status");
	if (access(exe, R_OK) != 0)
		return (NULL);
	xasprintf(&dir, "%s/lessons", STEERLAB_SRCDIR);
	return (dir);
}

void
policy_find_lesson_dirs(struct lesson_dirs *ld)
{
	const char *env;
	char *copy, *p, *dir;

	if (ld->ready)
		return;
	ld->ready = 1;
	if ((env = getenv("STEERLAB_LESSONS")) != NULL) {
		copy = xstrdup(env);
		for (p = copy; (dir = strsep(&p, ":")) != NULL; )
			policy_push(&ld->found, &ld->nfound, dir,
			    "STEERLAB_LESSONS");
		free(copy);
	}
	if ((dir = policy_build_tree()) != NULL) {
		policy_push(&ld->found, &ld->nfound, dir,
		    "the source tree");
		free(dir);
	}
	policy_push(&ld->found, &ld->nfound, LESSONDIR, "installed");
}

/* The i-th lesson directory in search order, or NULL. */
static const struct lesson_dir *
policy_dir(const struct lesson_dirs *ld, int i)
{
	if (i >= 0 && i < ld->ngiven)
		return (&ld->given[i]);
	i -= ld->ngiven;
	if (i >= 0 && i < ld->nfound)
		return (&ld->found[i]);
	return (NULL);
}

int
policy_env_restricted(void)
{
	const char *v;

	v = getenv("STEERLAB_RESTRICTED");
	if (v == NULL || *v == '\0' || strcmp(v, "0") == 0)
		return (RESTRICT_OFF);
	return (strcmp(v, "strict") == 0 ? RESTRICT_STRICT : RESTRICT_LAB);
}

void
policy_add_lesson_dir(struct lesson_dirs *ld, const char *dir)
{
	policy_push(&ld->given, &ld->ngiven, dir, "--lesson-dir");
}

const char *
policy_lesson_dir(const struct lesson_dirs *ld, int i)
{
	const struct lesson_dir *d = policy_dir(ld, i);

	return (d != NULL ? d->path : NULL);
}

const char *
policy_lesson_dir_origin(const struct lesson_dirs *ld, int i)
{
	const struct lesson_dir *d = policy_dir(ld, i);

	return (d != NULL ? d->origin : NULL);
}

int
policy_lesson_dir_missing(const struct lesson_dirs *ld, int i)
{
	const struct lesson_dir *d = policy_dir(ld, i);
	struct stat sb;

	if (d == NULL || (strcmp(d->origin, "--lesson-dir") != 0 &&
	    strcmp(d->origin, "STEERLAB_LESSONS") != 0))
		return (0);
	return (stat(d->path, &sb) != 0 || !S_ISDIR(sb.st_mode));
}

char *
policy_quote(const char *s)
{
	struct buf b = { NULL, 0, 0 };
	size_t n;

	buf_adds(&b, "\"");
	n = fmt_esc(&b, s, strlen(s), POLICY_QUOTE_MAX, FMT_ESC_ASCII |
	    FMT_ESC_QUOTE);
	buf_adds(&b, s[n] != '\0' ? "\"..." : "\"");
	return (b.p);
}

int
policy_check_write(const struct session *s, const char *path, char **cause)
{
	char *q;

	if (!s->restricted && !s->lesson_cmd)
		return (0);
	q = policy_quote(path);
	if (s->lesson_cmd && !s->restricted)
		xasprintf(cause, "writing %s refused: a lesson from the lesson "
		    "directories writes no files (play it by its path, lesson "
		    "./FILE, to let it)", q);
	else if (s->restricted == RESTRICT_REPLAY)
		xasprintf(cause, "writing %s refused: replay writes no files",
		    q);
	else if (s->restricted == RESTRICT_LAB)
		xasprintf(cause, "restricted mode: writing %s is refused (no "
		    "files are written but steerlab's own state files)", q);
	else
		xasprintf(cause, "restricted mode: writing %s is refused (no "
		    "files are written)", q);
	free(q);
	return (-1);
}

int
policy_check_read(const struct session *s, const char *path, char **cause)
{
	const struct lesson_dir *d;
	char *real, *q;
	size_t len;
	int i;

	if (s->lesson_root != NULL &&
	    policy_check_lesson_read(s->lesson_root, path, cause) != 0)
		return (-1);
	if (!s->restricted)
		return (0);
	if ((real = realpath(path, NULL)) != NULL) {
		for (i = 0; (d = policy_dir(&s->opts.dirs, i)) != NULL; i++) {
			if (d->real == NULL)
				continue;
			len = strlen(d->real);
			if (strncmp(real, d->real, len) == 0 &&
			    (real[len] == '/' || (len == 1 && *d->real == '/'))) {
				free(real);
				return (0);
			}
		}
		free(real);
	}
	/* The same words whether or not the file exists: no probing. */
	q = policy_quote(path);
	if (s->restricted == RESTRICT_REPLAY)
		xasprintf(cause, "reading %s refused: replay reads only "
		    "lessons", q);
	else
		xasprintf(cause, "restricted mode: reading %s is refused (only "
		    "files in the lesson directories are read)", q);
	free(q);
	return (-1);
}

int
policy_check_lesson_read(const char *root, const char *path, char **cause)
{
	char *real, *q, *dir;
	const char *slash;
	size_t len = strlen(root);
	int in;

	if ((real = realpath(path, NULL)) == NULL && errno == ENOENT &&
	    (slash = strrchr(path, '/')) != NULL) {
		/* A file missing in its own directory: let the open say so. */
		dir = xstrndup(path, slash == path ? 1 : (size_t)(slash - path));
		real = realpath(dir, NULL);
		free(dir);
	}
	in = real != NULL && strncmp(real, root, len) == 0 &&
	    (real[len] == '/' || real[len] == '\0' ||
	    (len == 1 && *root == '/'));
	free(real);
	if (in)
		return (0);
	/* The same words whether or not the file exists: no probing. */
	q = policy_quote(path);
	xasprintf(cause, "reading %s refused: a lesson reads only the files in "
	    "its own directory (links and .. resolved)", q);
	free(q);
	return (-1);
}

int
policy_check_handin(const struct session *s, char **cause)
{
	if (s->lesson_root != NULL) {
		*cause = xstrdup("refused: a lesson hands nothing in (type "
		    "handin yourself)");
		return (-1);
	}
	if (s->restricted == RESTRICT_REPLAY || s->restricted ==
	    RESTRICT_STRICT)
		return (policy_check_state(s, cause));
	return (0);
}

int
policy_check_state(const struct session *s, char **cause)
{
	if (s->restricted == RESTRICT_OFF || s->restricted == RESTRICT_LAB)
		return (0);
	if (cause == NULL)
		return (-1);
	if (s->restricted == RESTRICT_REPLAY)
		xasprintf(cause, "refused: replay writes no files");
	else
		xasprintf(cause, "restricted mode (strict): no files are "
		    "written, not even steerlab's own state");
	return (-1);
}
