/*
 * lesson.c -- lessons by name: the search path, the list, loading, and
 * what a loaded lesson tells its players.
 *
 * A lesson is found in the lesson directories (policy.c keeps them, in
 * search order) by its exact name, its number, a unique prefix, its name
 * without its number, or a unique part of it (lessonname.c).  The other
 * lesson files read, evaluate and play it (lesson-int.h lists them).
 */

#include "config.h"

#include <sys/stat.h>

#include <ctype.h>
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lesson-int.h"
#include "tui/lab/progress.h"
#include "tui/lessonname.h"
#include "tui/policy.h"
#include "tui/util.h"

/* The lessons numbered so take the paper apart; the rest go around it. */
#define LESSON_PAPER_FIRST	1
#define LESSON_PAPER_LAST	8

/* Free a NULL-terminated list of strings. */
static void
strv_free(char **v)
{
	int i;

	if (v == NULL)
		return;
	for (i = 0; v[i] != NULL; i++)
		free(v[i]);
	free(v);
}

/* Is name a plausible lesson name: letters, digits, '-', '_', '.'? */
static int
name_valid(const char *name)
{
	const char *p;

	if (*name == '\0' || *name == '.')
		return (0);
	for (p = name; *p != '\0'; p++) {
		if (!isalnum((unsigned char)*p) && strchr("-_.", *p) == NULL)
			return (0);
	}
	return (1);
}

/* Order strings for qsort. */
static int
strp_cmp(const void *a, const void *b)
{
	return (strcmp(*(char *const *)a, *(char *const *)b));
}

char **
lesson_names(void)
{
	char **v = NULL, *name, *path;
	const char *dir;
	struct dirent *de;
	struct stat sb;
	size_t len, slen = strlen(LESSON_SUFFIX);
	int i, j, n = 0;
	DIR *d;

	for (i = 0; (dir = policy_lesson_dir(i)) != NULL; i++) {
		if ((d = opendir(dir)) == NULL)
			continue;
		while ((de = readdir(d)) != NULL) {
			len = strlen(de->d_name);
			if (len <= slen ||
			    strcmp(de->d_name + len - slen, LESSON_SUFFIX) != 0)
				continue;
			name = xstrndup(de->d_name, len - slen);
			xasprintf(&path, "%s/%s", dir, de->d_name);
			if (!name_valid(name) || stat(path, &sb) != 0 ||
			    !S_ISREG(sb.st_mode)) {
				free(name);
				free(path);
				continue;
			}
			free(path);
			for (j = 0; j < n; j++) {
				if (strcmp(v[j], name) == 0)
					break;
			}
			if (j < n) {
				free(name);
				continue;
			}
			v = xrealloc(v, (size_t)(n + 2) * sizeof *v);
			v[n++] = name;
			v[n] = NULL;
		}
		closedir(d);
	}
	if (v == NULL)
		return (xcalloc(1, sizeof *v));
	qsort(v, (size_t)n, sizeof *v, strp_cmp);
	return (v);
}

void
lesson_names_free(char **v)
{
	strv_free(v);
}

/* The file of lesson name in the first directory that has it, or NULL. */
static char *
lesson_find_exact(const char *name)
{
	const char *dir;
	char *path;
	struct stat sb;
	int i;

	for (i = 0; (dir = policy_lesson_dir(i)) != NULL; i++) {
		xasprintf(&path, "%s/%s%s", dir, name, LESSON_SUFFIX);
		if (stat(path, &sb) == 0 && S_ISREG(sb.st_mode))
			return (path);
		free(path);
	}
	return (NULL);
}

/*
 * Resolve a lesson name: exact, then by its number ("5"), a unique
 * prefix, the name without its number, or a unique part of it.  Returns
 * the path and sets *found to the full name.
 */
static char *
lesson_resolve(const char *want, char **found, char **cause)
{
	char **names, *path = NULL;
	int i, n;

	if ((path = lesson_find_exact(want)) != NULL) {
		*found = xstrdup(want);
		return (path);
	}
	names = lesson_names();
	for (n = 0; names[n] != NULL; n++)
		continue;
	if ((i = lesson_name_pick((const char *const *)names, n, want,
	    cause)) >= 0) {
		*found = xstrdup(names[i]);
		path = lesson_find_exact(names[i]);
	} else if (i == -1)
		xasprintf(cause, "no lesson named %s (steerlab "
		    "--list-lessons shows them)", want);
	lesson_names_free(names);
	return (path);
}

struct lesson *
lesson_load(const struct session *s, const char *what, char **cause)
{
	struct lesson *l;
	struct stat sb;
	const char *base;
	char *path, *name, *found, *why = NULL;
	size_t len, slen = strlen(LESSON_SUFFIX);
	int by_name = 0;

	*cause = NULL;
	len = strlen(what);
	if (strchr(what, '/') != NULL ||
	    (len > slen && strcmp(what + len - slen, LESSON_SUFFIX) == 0 &&
	    stat(what, &sb) == 0)) {
		if (policy_check_read(s, what, &why) != 0) {
			free(why);
			xasprintf(cause, "%s: restricted mode plays only "
			    "lessons from the lesson directories, by name", what);
			return (NULL);
		}
		base = strrchr(what, '/') != NULL ? strrchr(what, '/') + 1 : what;
		len = strlen(base);
		if (len > slen && strcmp(base + len - slen, LESSON_SUFFIX) == 0)
			len -= slen;
		name = xstrndup(base, len);
		path = xstrdup(what);
	} else {
		name = xstrdup(what);
		if (len > slen && strcmp(name + len - slen, LESSON_SUFFIX) == 0)
			name[len - slen] = '\0';
		if (!name_valid(name)) {
			xasprintf(cause, "bad lesson name '%s': letters, digits, "
			    "'-', '_' and '.' only", what);
			free(name);
			return (NULL);
		}
		found = NULL;
		path = lesson_resolve(name, &found, cause);
		free(name);
		if (path == NULL) {
			free(found);
			return (NULL);
		}
		/* A link out of the lesson directories is no lesson here. */
		if (policy_check_read(s, path, &why) != 0) {
			free(why);
			xasprintf(cause, "%s: restricted mode plays only lessons "
			    "inside the lesson directories, and this one is a "
			    "link out of them", found);
			free(found);
			free(path);
			return (NULL);
		}
		name = found;
		by_name = 1;
	}
	l = lesson_parse(s, path, name, cause);
	if (l != NULL)
		l->by_name = by_name;
	free(path);
	free(name);
	return (l);
}


const char *
lesson_name(const struct lesson *l)
{
	return (l->name);
}

const char *
lesson_title(const struct lesson *l)
{
	return (l->title);
}

int
lesson_nsteps(const struct lesson *l)
{
	return (l->nsteps);
}

const char *
lesson_step_heading(const struct lesson *l, int i)
{
	if (i < 0 || i >= l->nsteps)
		return ("");
	return (l->step[i].heading);
}

const char *
lesson_step_text(const struct lesson *l, int i)
{
	if (i < 0 || i >= l->nsteps)
		return ("");
	return (l->step[i].text);
}

int
lesson_step_figure(const struct lesson *l, int i, int n, const char **tags,
    const char **caption)
{
	int j;

	if (i < 0 || i >= l->nsteps)
		return (0);
	for (j = 0; j < l->step[i].n && j < n; j++) {
		if (l->step[i].item[j].kind == IT_FIGURE) {
			*tags = l->step[i].item[j].tags;
			*caption = l->step[i].item[j].text;
			return (1);
		}
	}
	return (0);
}

int
lesson_step_task(const struct lesson *l, int i)
{
	return (i >= 0 && i < l->nsteps && l->step[i].task >= 0);
}

const char *
lesson_error(const struct lesson *l)
{
	return (l->error);
}


/* ------------------------------------------------------ the list */

/* Is name one of the lessons on the paper itself, "01-model" to "08-..."? */
static int
lesson_of_paper(const char *name)
{
	int n;

	if (!isdigit((unsigned char)name[0]) ||
	    !isdigit((unsigned char)name[1]) || name[2] != '-')
		return (0);
	n = (name[0] - '0') * 10 + name[1] - '0';
	return (n >= LESSON_PAPER_FIRST && n <= LESSON_PAPER_LAST);
}

int
lesson_list_main(const struct session *s, struct out *o)
{
	char **names = lesson_names(), *cause, *desc, time[32];
	struct lesson *l;
	int i, rv = 0, all = 0, paper = 0, npaper = 0, untimed = 0;

	if (names[0] == NULL) {
		out_printf(o, "no lessons found (looked in --lesson-dir, "
		    "STEERLAB_LESSONS and %s)\n", LESSONDIR);
		lesson_names_free(names);
		return (1);
	}
	for (i = 0; names[i] != NULL; i++) {
		if ((l = lesson_load(s, names[i], &cause)) == NULL) {
			out_printf(o, "%-24s (cannot be played: %s)\n",
			    names[i], cause);
			free(cause);
			rv = 1;
			continue;
		}
		if (l->minutes > 0)
			snprintf(time, sizeof time, " (%d min)", l->minutes);
		else
			time[0] = '\0';
		all += l->minutes;
		untimed += l->minutes == 0;
		if (lesson_of_paper(l->name)) {
			paper += l->minutes;
			npaper++;
		}
		if ((desc = progress_describe(s, l->name, l->nsteps)) != NULL)
			out_printf(o, "%-24s %s%s [%s]\n", names[i], l->title,
			    time, desc);
		else
			out_printf(o, "%-24s %s%s\n", names[i], l->title, time);
		free(desc);
		lesson_free(l);
	}
	lesson_names_free(names);
	if (all > 0) {
		out_printf(o, "\n");
		if (npaper > 0)
			out_printf(o, "paper lessons %02d-%02d: %d min; ",
			    LESSON_PAPER_FIRST, LESSON_PAPER_LAST, paper);
		out_printf(o, "all: %d min", all);
		if (untimed > 0)
			out_printf(o, " (and %d without a time)", untimed);
		out_printf(o, "\n");
	}
	return (rv);
}

