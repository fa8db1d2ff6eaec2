/*
 * policy.c -- restricted mode: which files a session may write and read.
 *
 * Outside restricted mode every write and read is allowed here (the
 * writer and reader in statefile.c still refuse links, directories and
 * devices).  In restricted mode nothing is written and only files whose
 * real path (symbolic links and ".." resolved) lies inside a lesson
 * directory are read.  The lesson directories are those added with
 * policy_add_lesson_dir(), the ones in STEERLAB_LESSONS, and the
 * installed package data directory.
 */

#include "config.h"

#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "policy.h"
#include "util.h"

#define POLICY_QUOTE_MAX	60	/* bytes of user text shown */

static char	**policy_dirs;		/* real paths */
static int	  policy_ndirs;
static int	  policy_ready;		/* environment and default added */

/* Remember one lesson directory by its real path, once. */
static void
policy_add(const char *dir)
{
	char *real;
	int i;

	if (dir == NULL || *dir == '\0')
		return;
	if ((real = realpath(dir, NULL)) == NULL)
		return;		/* a missing directory holds nothing to read */
	for (i = 0; i < policy_ndirs; i++) {
		if (strcmp(policy_dirs[i], real) == 0) {
			free(real);
			return;
		}
	}
	policy_dirs = xrealloc(policy_dirs,
	    (size_t)(policy_ndirs + 1) * sizeof *policy_dirs);
	policy_dirs[policy_ndirs++] = real;
}

/* Add the directories of STEERLAB_LESSONS and the installed lessons. */
static void
policy_setup(void)
{
	const char *env;
	char *copy, *p, *dir;

	if (policy_ready)
		return;
	policy_ready = 1;
	if ((env = getenv("STEERLAB_LESSONS")) != NULL) {
		copy = xstrdup(env);
		for (p = copy; (dir = strsep(&p, ":")) != NULL; )
			policy_add(dir);
		free(copy);
	}
	policy_add(PKGDATADIR);
}

int
policy_env_restricted(void)
{
	const char *v;

	v = getenv("STEERLAB_RESTRICTED");
	return (v != NULL && *v != '\0' && strcmp(v, "0") != 0);
}

void
policy_add_lesson_dir(const char *dir)
{
	policy_add(dir);
}

int
policy_lesson_dir_count(void)
{
	policy_setup();
	return (policy_ndirs);
}

const char *
policy_lesson_dir(int i)
{
	policy_setup();
	if (i < 0 || i >= policy_ndirs)
		return (NULL);
	return (policy_dirs[i]);
}

char *
policy_quote(const char *s)
{
	static const char hex[] = "0123456789abcdef";
	unsigned char c;
	size_t n, i;
	char *q;

	q = xmalloc(POLICY_QUOTE_MAX * 4 + 8);
	n = 0;
	q[n++] = '"';
	for (i = 0; s[i] != '\0' && i < POLICY_QUOTE_MAX; i++) {
		c = (unsigned char)s[i];
		if (c < 0x20 || c >= 0x7f || c == '"' || c == '\\') {
			q[n++] = '\\';
			q[n++] = 'x';
			q[n++] = hex[c >> 4];
			q[n++] = hex[c & 0xf];
		} else
			q[n++] = (char)c;
	}
	q[n++] = '"';
	if (s[i] != '\0') {
		memcpy(q + n, "...", 3);
		n += 3;
	}
	q[n] = '\0';
	return (q);
}

int
policy_check_write(const struct session *s, const char *path, char **cause)
{
	char *q;

	if (!s->restricted)
		return (0);
	q = policy_quote(path);
	xasprintf(cause, "restricted mode: writing %s is refused (no files "
	    "are written)", q);
	free(q);
	return (-1);
}

int
policy_check_read(const struct session *s, const char *path, char **cause)
{
	char *real, *q;
	size_t len;
	int i;

	if (!s->restricted)
		return (0);
	policy_setup();
	if ((real = realpath(path, NULL)) != NULL) {
		for (i = 0; i < policy_ndirs; i++) {
			len = strlen(policy_dirs[i]);
			if (strncmp(real, policy_dirs[i], len) == 0 &&
			    (real[len] == '/' || (len == 1 &&
			    policy_dirs[i][0] == '/'))) {
				free(real);
				return (0);
			}
		}
		free(real);
	}
	/* The same words whether or not the file exists: no probing. */
	q = policy_quote(path);
	xasprintf(cause, "restricted mode: reading %s is refused (only files "
	    "in the lesson directories are read)", q);
	free(q);
	return (-1);
}

int
policy_check_history(const struct session *s, char **cause)
{
	if (!s->restricted)
		return (0);
	xasprintf(cause, "restricted mode: no history file is kept");
	return (-1);
}
