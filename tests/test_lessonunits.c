/*
 * test_lessonunits.c -- every value every shipped lesson shows is shown
 * in a unit of its dimension.  It loads each lesson of $LESSONDIR and
 * walks what a student reads: each side of each check line in the unit
 * the player shows it in, each {EXPR} of a text with the unit written
 * after it or named by "in UNIT", each question's answer against the
 * unit it is asked in and each compare: against its prediction's; and
 * the README's worked example of a course's own lesson.  A
 * value shown in no unit passes (that is never wrong); a guess (a
 * product with a bare number) is held to the side it is compared with.
 * Planted mistakes, which the loader lets through or refuses, show that
 * the walk and the loader both fail.
 */

#include "config.h"

#include <ctype.h>
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "tests/tap.h"
#include "tui/lesson/lesson-int.h"
#include "tui/session.h"

static struct session sess;
static int nvalues;	/* values walked, over every lesson */

/* What one walk found wrong, for the diagnostics. */
struct found {
	int bad;
	char first[512];
};

/* Note a value shown wrongly. */
static void
bad(struct found *f, const struct item *it, const char *what)
{
	if (f->bad++ == 0)
		snprintf(f->first, sizeof f->first, "%s:%d: %s", it->file,
		    it->line, what);
}

/*
 * Does unit (as shown) fit dimension d, or, when d is a guess, the
 * dimension other of what it is compared with?  "" always fits.
 */
static int
fits(const struct dim *d, const struct dim *other, const char *unit)
{
	struct dim du;

	if (*unit == '\0')
		return (1);
	if ((du = dim_of_name(unit)).kind != DIM_KNOWN)
		return (0);	/* a unit of no table */
	if (d->kind == DIM_KNOWN && !d->soft)
		return (dim_agree(d, &du));
	if (other != NULL && other->kind == DIM_KNOWN && !other->soft)
		return (dim_agree(other, &du));
	return (0);	/* a guess shown in a unit of its own */
}

/* The dimension of n, which the loader parsed. */
static struct dim
dim_of(const struct lesson *l, const struct node *n)
{
	struct dim d;

	memset(&d, 0, sizeof d);
	(void)expr_dim(l, n, NULL, &d, NULL);
	return (d);
}

/* Walk a condition's comparisons as a check line shows them. */
static void
walk_cond(const struct lesson *l, const struct item *it, const struct node *n,
    struct found *f)
{
	struct dim dx, dy;
	const char *ux, *uy;
	char what[256];

	if (n->kind == N_AND || n->kind == N_OR) {
		walk_cond(l, it, n->arg[0], f);
		walk_cond(l, it, n->arg[1], f);
		return;
	}
	if (n->kind != N_CMP)
		return;
	grade_units(l, n, &ux, &uy);
	dx = dim_of(l, n->arg[0]);
	dy = dim_of(l, n->arg[1]);
	nvalues += 2;
	if (!fits(&dx, &dy, ux) || !fits(&dy, &dx, uy)) {
		snprintf(what, sizeof what, "a check's sides shown in %s and "
		    "%s: %.160s", *ux != '\0' ? ux : "none", *uy != '\0' ? uy :
		    "none", it->text);
		bad(f, it, what);
	}
}

/* The unit written right after a '}' at q ("} deg/g"), or NULL. */
static const struct unit *
unit_after(const char *q)
{
	const struct unit *u, *best = NULL;
	size_t len, blen = 0;
	int i;

	if (*q != ' ')
		return (NULL);
	q++;
	for (i = 0; (u = units_at(i)) != NULL; i++) {
		len = strlen(u->name);
		if (len > blen && strncmp(q, u->name, len) == 0 &&
		    !isalnum((unsigned char)q[len]) && q[len] != '_' &&
		    q[len] != '/' && q[len] != '^') {
			best = u;
			blen = len;
		}
	}
	return (best);
}

/* Walk the {EXPR} parts of a text: the unit named or written after. */
static void
walk_text(struct lesson *l, const struct item *it, const char *text,
    struct found *f)
{
	const char *q = text, *end, *in;
	const struct unit *u;
	char inner[512], what[700], *colon, *why;
	struct node *n;
	struct dim d;
	size_t len;

	if (text == NULL)
		return;
	while (*(q += strcspn(q, "{}")) != '\0') {
		if (q[0] == q[1]) {
			q += 2;
			continue;
		}
		if (*q == '}' || (end = strchr(q, '}')) == NULL)
			return;
		len = (size_t)(end - q - 1);
		if (len >= sizeof inner)
			return;
		memcpy(inner, q + 1, len);
		inner[len] = '\0';
		q = end + 1;
		if ((colon = strchr(inner, ':')) != NULL)
			*colon = '\0';
		u = NULL;
		if ((in = strstr(inner, " in ")) != NULL) {
			u = lesson_unit(in + 4 + strspn(in + 4, " "));
			inner[in - inner] = '\0';
		} else
			u = unit_after(end + 1);
		why = NULL;
		if ((n = expr_parse(l, inner, 0, &why)) == NULL) {
			free(why);
			continue;
		}
		/*
		 * "{K/deg} deg/g", "{Ay/g} g": the number of the unit
		 * written after it, which is the numerator's to fit.
		 */
		if (u != NULL && in == NULL && n->kind == N_BIN &&
		    n->op == '/' && n->arg[1]->kind == N_BUILTIN &&
		    (strcmp(n->arg[1]->name, "g") == 0 ||
		    strcmp(n->arg[1]->name, "deg") == 0))
			d = dim_of(l, n->arg[0]);
		else
			d = dim_of(l, n);
		expr_free(n);
		if (u == NULL)
			continue;	/* a number, as people read it */
		nvalues++;
		if (d.kind == DIM_KNOWN && !d.soft && !fits(&d, NULL, u->name)) {
			snprintf(what, sizeof what, "{%s} shown as %s", inner,
			    u->name);
			bad(f, it, what);
		}
	}
}

/* Walk every value lesson l shows. */
static void
walk_lesson(struct lesson *l, struct found *f)
{
	const struct item *it;
	struct dim dv, de;
	char what[256];
	int i, j, v;

	for (i = 0; i < l->nsteps; i++) {
		for (j = 0; j < l->step[i].n; j++) {
			it = &l->step[i].item[j];
			walk_text(l, it, it->text, f);
			walk_text(l, it, it->hint, f);
			walk_text(l, it, it->solution, f);
			if ((it->kind == IT_EXPECT || it->kind == IT_UNTIL) &&
			    it->expr != NULL)
				walk_cond(l, it, it->expr, f);
			if ((it->kind != IT_ASK && it->kind != IT_COMPARE) ||
			    it->expr == NULL)
				continue;
			/* The answer, or the simulation, in the question's unit. */
			v = lesson_var_find(l, it->var, strlen(it->var));
			dv = l->var[v].dim;
			de = dim_of(l, it->expr);
			nvalues++;
			if (*l->var[v].unit != '\0' && !fits(&de, &dv,
			    l->var[v].unit)) {
				snprintf(what, sizeof what, "%s asked in %s, "
				    "got %.160s", it->var, l->var[v].unit,
				    it->text);
				bad(f, it, what);
			}
		}
	}
}

/* Load path and walk it: the mistakes found, or -1 with *cause. */
static int
walk_file(const char *path, struct found *f, char **cause)
{
	struct lesson *l;
	const char *base = strrchr(path, '/');
	char name[256];

	snprintf(name, sizeof name, "%s", base != NULL ? base + 1 : path);
	if (strchr(name, '.') != NULL)
		*strchr(name, '.') = '\0';
	memset(f, 0, sizeof *f);
	if ((l = lesson_parse(&sess, path, name, cause)) == NULL)
		return (-1);
	walk_lesson(l, f);
	lesson_free(l);
	return (f->bad);
}

/* Write text as the lesson file dir/name.lesson; its path in buf. */
static void
plant(char *buf, size_t len, const char *dir, const char *name,
    const char *text)
{
	FILE *fp;

	snprintf(buf, len, "%s/%s.lesson", dir, name);
	if ((fp = fopen(buf, "w")) == NULL || fputs(text, fp) == EOF ||
	    fclose(fp) != 0) {
		perror(buf);
		exit(1);
	}
}

/* A planted lesson the loader refuses, saying want. */
static void
refused(const char *dir, const char *name, const char *text,
    const char *want)
{
	struct found f;
	char path[512], *cause = NULL;
	int rv;

	plant(path, sizeof path, dir, name, text);
	rv = walk_file(path, &f, &cause);
	if (!tap_ok(rv == -1 && cause != NULL && strstr(cause, want) != NULL,
	    "the loader refuses %s: %s", name, want))
		printf("#   got %d: %s\n", rv, cause != NULL ? cause : f.first);
	free(cause);
	unlink(path);
}

/*
 * The README's worked example of a course's lesson, cut out as
 * tests/lesson-readme.sh cuts it, walked as the shipped ones are.
 */
static void
walk_readme(const char *tmp)
{
	const char *src = getenv("srcdir");
	char path[512], line[4096], *cause = NULL;
	struct found f;
	FILE *in, *out;
	int on = 0, rv;

	snprintf(path, sizeof path, "%s/README.md", src != NULL ? src : ".");
	if ((in = fopen(path, "r")) == NULL) {
		tap_ok(0, "the README's worked example: %s not found", path);
		return;
	}
	snprintf(path, sizeof path, "%s/50-compliance.lesson", tmp);
	if ((out = fopen(path, "w")) == NULL) {
		perror(path);
		exit(1);
	}
	while (fgets(line, sizeof line, in) != NULL) {
		if (strncmp(line, "<!-- worked example: ", 21) == 0)
			on = 1;
		else if (strncmp(line, "<!-- end of the worked example", 30) == 0)
			on = 0;
		else if (on)
			fputs(strncmp(line, "    ", 4) == 0 ? line + 4 : line,
			    out);
	}
	fclose(in);
	if (fclose(out) != 0) {
		perror(path);
		exit(1);
	}
	nvalues = 0;
	rv = walk_file(path, &f, &cause);
	if (!tap_ok(rv == 0 && nvalues > 10, "the README's worked example: "
	    "every value shown is in a unit of its dimension (%d values)",
	    nvalues))
		printf("#   %s (%d in all)\n", rv < 0 ? cause : f.first, f.bad);
	free(cause);
	unlink(path);
}

int
main(void)
{
	const char *dir = getenv("LESSONDIR");
	char tmp[] = "/tmp/steerlab-units.XXXXXX", path[512], *cause;
	struct dirent *de;
	struct found f;
	DIR *dp;
	int n = 0, rv;

	session_init(&sess);
	if (dir == NULL || (dp = opendir(dir)) == NULL) {
		printf("1..0 # SKIP no LESSONDIR\n");
		return (0);
	}
	while ((de = readdir(dp)) != NULL) {
		size_t len = strlen(de->d_name);

		if (len < 8 || strcmp(de->d_name + len - 7, ".lesson") != 0)
			continue;
		snprintf(path, sizeof path, "%s/%s", dir, de->d_name);
		cause = NULL;
		nvalues = 0;
		rv = walk_file(path, &f, &cause);
		if (!tap_ok(rv == 0, "%s: every value shown is in a unit of "
		    "its dimension (%d values)", de->d_name, nvalues))
			printf("#   %s (%d in all)\n", rv < 0 ? cause : f.first,
			    f.bad);
		free(cause);
		n++;
	}
	closedir(dp);
	tap_ok(n >= 10, "the walk saw every shipped lesson (%d)", n);

	if (mkdtemp(tmp) == NULL) {
		perror(tmp);
		return (1);
	}
	walk_readme(tmp);

	/* Planted mistakes: the walk, and the loader, must fail. */
	plant(path, sizeof path, tmp, "written",
	    "title: t\n> preset table1\nThe curvature is {1/R} deg/s, K "
	    "{K/deg} deg/g.\n");
	cause = NULL;
	rv = walk_file(path, &f, &cause);
	if (!tap_ok(rv == 1 && strstr(f.first, "{1/R} shown as deg/s") !=
	    NULL, "the walk finds {1/R} written as deg/s, and only it"))
		printf("#   got %d: %s\n", rv, cause != NULL ? cause : f.first);
	free(cause);
	unlink(path);
	refused(tmp, "inunit", "title: t\n> preset table1\n"
	    "The curvature is {1/R in deg/s}.\n",
	    "1/R cannot be shown in deg/s: 1/R is a curvature (1/km), deg/s "
	    "is a rate");
	refused(tmp, "inword", "title: t\nK is {K in furlong}.\n",
	    "furlong is not a unit");
	refused(tmp, "expect", "title: t\n> preset table1\n"
	    "expect: K == 4 m within 1%\n",
	    "K == 4 m: K is a gradient (deg/g), 4 m is a length");
	refused(tmp, "answer", "title: t\n> preset table1\n"
	    "ask: c deg/s: What is the curvature?\nanswer: 1/R within 1%\n",
	    "answer: 1/R is a curvature (1/km), c is a rate (deg/s)");
	refused(tmp, "compare", "title: t\n> preset table1\n"
	    "predict: p deg/s: What yaw rate?\ncompare: p with R\n",
	    "compare: R is a length (m), p is a rate (deg/s)");
	refused(tmp, "letsum", "title: t\nlet: x = u + 2 s\n",
	    "u + 2 s: u is a speed (m/s), 2 s is a time");
	rmdir(tmp);
	return (tap_done());
}
