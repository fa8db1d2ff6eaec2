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
#define LESSON_COURSE_FIRST	50	/* a course numbers its own from here */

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
lesson_names(const struct lesson_dirs *ld)
{
	char **v = NULL, *name, *path;
	const char *dir;
	struct dirent *de;
	struct stat sb;
	size_t len, slen = strlen(LESSON_SUFFIX);
	int i, j, n = 0;
	DIR *d;

	for (i = 0; (dir = policy_lesson_dir(ld, i)) != NULL; i++) {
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
lesson_find_exact(const struct lesson_dirs *ld, const char *name)
{
	const char *dir;
	char *path;
	struct stat sb;
	int i;

	for (i = 0; (dir = policy_lesson_dir(ld, i)) != NULL; i++) {
		xasprintf(&path, "%s/%s%s", dir, name, LESSON_SUFFIX);
		if (stat(path, &sb) == 0 && S_ISREG(sb.st_mode))
			return (path);
		free(path);
	}
	return (NULL);
}

/*
 * Say that no lesson is named want, naming the lesson directories given
 * that do not exist, since a mistyped one is the likely reason.
 */
static void
lesson_not_found(const struct lesson_dirs *ld, const char *want, char **cause)
{
	const char *dir;
	char *missing = NULL, *tmp, *q;
	int i;

	for (i = 0; (dir = policy_lesson_dir(ld, i)) != NULL; i++) {
		if (!policy_lesson_dir_missing(ld, i))
			continue;
		q = policy_quote(dir);
		if (missing == NULL)
			xasprintf(&missing, "%s (from %s)", q,
			    policy_lesson_dir_origin(ld, i));
		else {
			xasprintf(&tmp, "%s, %s (from %s)", missing, q,
			    policy_lesson_dir_origin(ld, i));
			free(missing);
			missing = tmp;
		}
		free(q);
	}
	if (missing == NULL)
		xasprintf(cause, "no lesson named %s (steerlab "
		    "--list-lessons shows them)", want);
	else
		xasprintf(cause, "no lesson named %s; the lesson directory "
		    "%s is not a directory", want, missing);
	free(missing);
}

/*
 * Resolve a lesson name: exact, then by its number ("5"), a unique
 * prefix, the name without its number, or a unique part of it.  Returns
 * the path and sets *found to the full name.
 */
static char *
lesson_resolve(const struct lesson_dirs *ld, const char *want, char **found,
    char **cause)
{
	char **names, *path = NULL;
	int i, n;

	if ((path = lesson_find_exact(ld, want)) != NULL) {
		*found = xstrdup(want);
		return (path);
	}
	names = lesson_names(ld);
	for (n = 0; names[n] != NULL; n++)
		continue;
	if ((i = lesson_name_pick((const char *const *)names, n, want,
	    cause)) >= 0) {
		*found = xstrdup(names[i]);
		path = lesson_find_exact(ld, names[i]);
	} else if (i == -1)
		lesson_not_found(ld, want, cause);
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
		path = lesson_resolve(&s->opts.dirs, name, &found, cause);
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

const char *
lesson_sha(const struct lesson *l)
{
	return (l->sha);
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

/* What the list adds up: minutes, lessons and directories shown. */
struct lesson_totals {
	int all;	/* minutes of every lesson */
	int paper;	/* minutes of the paper's lessons */
	int npaper;
	int untimed;	/* lessons without a time: line */
	int groups;	/* directories listed so far */
};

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

/* The index of the first lesson directory with lesson name from, or -1. */
static int
lesson_dir_of(const struct lesson_dirs *ld, const char *name, int from)
{
	const char *dir;
	char *path;
	struct stat sb;
	int i, found;

	for (i = from; (dir = policy_lesson_dir(ld, i)) != NULL; i++) {
		xasprintf(&path, "%s/%s%s", dir, name, LESSON_SUFFIX);
		found = stat(path, &sb) == 0 && S_ISREG(sb.st_mode);
		free(path);
		if (found)
			return (i);
	}
	return (-1);
}

/* Are lesson directories i and j one directory, named twice? */
static int
lesson_dir_same(const struct lesson_dirs *ld, int i, int j)
{
	char *a, *b;
	int same;

	a = realpath(policy_lesson_dir(ld, i), NULL);
	b = realpath(policy_lesson_dir(ld, j), NULL);
	same = a != NULL && b != NULL && strcmp(a, b) == 0;
	free(a);
	free(b);
	return (same);
}

/*
 * Write s to o cut to width columns (counting a UTF-8 character once),
 * ending in "..." where it is cut, then a newline.
 */
static void
lesson_list_fit(struct out *o, const char *s, int width)
{
	const char *p;
	int n = 0;

	for (p = s; *p != '\0'; p++)
		n += ((unsigned char)*p & 0xc0) != 0x80;
	if (n <= width) {
		out_printf(o, "%s\n", s);
		return;
	}
	for (p = s, n = 0; *p != '\0' && n < width - 3; p++)
		n += ((unsigned char)p[1] & 0xc0) != 0x80;
	out_printf(o, "%.*s...\n", (int)(p - s), s);
}

/*
 * A lesson within width columns: its name, time and progress on a line,
 * and its title indented below.
 */
static void
lesson_list_two(struct out *o, const char *name, const struct lesson *l,
    const char *desc, int width)
{
	char time[32], *line;

	if (l->minutes > 0)
		snprintf(time, sizeof time, "  %2d min", l->minutes);
	else
		time[0] = '\0';
	xasprintf(&line, "%-16s%s%s%s%s", name, time, desc != NULL ? "  [" :
	    "", desc != NULL ? desc : "", desc != NULL ? "]" : "");
	lesson_list_fit(o, line, width);
	free(line);
	xasprintf(&line, "  %s", l->title);
	lesson_list_fit(o, line, width);
	free(line);
}

/*
 * One lesson of the list: name, title, time and the student's progress,
 * on one line (width 0) or on two within width columns.
 */
static int
lesson_list_one(const struct session *s, struct out *o, const char *name,
    struct lesson_totals *t, int width)
{
	struct lesson *l;
	char *cause, *desc, time[32];

	if ((l = lesson_load(s, name, &cause)) == NULL) {
		out_printf(o, "%-24s (cannot be played: %s)\n", name, cause);
		free(cause);
		return (1);
	}
	if (l->minutes > 0)
		snprintf(time, sizeof time, " (%d min)", l->minutes);
	else
		time[0] = '\0';
	t->all += l->minutes;
	t->untimed += l->minutes == 0;
	if (lesson_of_paper(l->name)) {
		t->paper += l->minutes;
		t->npaper++;
	}
	desc = progress_describe(s, l->name, l->nsteps, l->sha);
	if (width > 0)
		lesson_list_two(o, name, l, desc, width);
	else if (desc != NULL)
		out_printf(o, "%-24s %s%s [%s]\n", name, l->title, time, desc);
	else
		out_printf(o, "%-24s %s%s\n", name, l->title, time);
	free(desc);
	lesson_free(l);
	return (0);
}

int
lesson_list_main(const struct session *s, struct out *o, int width)
{
	const struct lesson_dirs *ld = &s->opts.dirs;
	char **names = lesson_names(ld), *q;
	struct lesson_totals t = { 0, 0, 0, 0, 0 };
	const char *dir;
	int d, i, rv = 0, shown, hidden;

	if (names[0] == NULL) {
		out_printf(o, "no lessons found (looked in --lesson-dir, "
		    "STEERLAB_LESSONS and %s)\n", LESSONDIR);
		lesson_names_free(names);
		return (1);
	}
	for (d = 0; (dir = policy_lesson_dir(ld, d)) != NULL; d++) {
		shown = 0;
		for (i = 0; names[i] != NULL; i++) {
			if (lesson_dir_of(ld, names[i], 0) != d)
				continue;
			if (shown++ == 0) {
				q = policy_quote(dir);
				out_printf(o, "%sIn %s (%s):\n", d > 0 &&
				    t.groups > 0 ? "\n" : "", q,
				    policy_lesson_dir_origin(ld, d));
				free(q);
				t.groups++;
			}
			rv |= lesson_list_one(s, o, names[i], &t, width);
		}
	}
	for (i = 0; names[i] != NULL; i++) {
		d = lesson_dir_of(ld, names[i], 0);
		for (hidden = lesson_dir_of(ld, names[i], d + 1); hidden >= 0 &&
		    lesson_dir_same(ld, d, hidden);
		    hidden = lesson_dir_of(ld, names[i], hidden + 1))
			continue;	/* the same directory, named twice */
		if (hidden < 0)
			continue;
		q = policy_quote(policy_lesson_dir(ld, hidden));
		out_printf(o, "\nnote: %s in %s is hidden by the one above;\n"
		    "a course numbers its own lessons from %d, or gives them "
		    "a prefix of its own\n", names[i], q, LESSON_COURSE_FIRST);
		free(q);
	}
	lesson_names_free(names);
	if (t.all > 0) {
		out_printf(o, "\n");
		if (t.npaper > 0)
			out_printf(o, "paper lessons %02d-%02d: %d min; ",
			    LESSON_PAPER_FIRST, LESSON_PAPER_LAST, t.paper);
		out_printf(o, "all: %d min", t.all);
		if (t.untimed > 0)
			out_printf(o, " (and %d without a time)", t.untimed);
		out_printf(o, "\n");
	}
	return (rv);
}

