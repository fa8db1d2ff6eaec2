/*
 * class.c -- the instructor's view of a hand-in box.
 *
 * The box is read, within bounds and checked against the ledger, by
 * class-read.c (class-int.h), and kept between the refreshes of --watch;
 * this file sums and shows what it read.  A student's row takes, for
 * each lesson, the latest hand-in that holds it, and its times are
 * progress_times()'s: each step counted at most PROGRESS_STEP_CAP.
 */

#include "config.h"

#include <sys/stat.h>

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <pwd.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "class.h"
#include "class-int.h"
#include "handin.h"
#include "tui/crt.h"
#include "tui/fmt.h"
#include "tui/lessonname.h"
#include "tui/util.h"

#define CLASS_REFRESH_MS	2000	/* --watch reads the box this often */

/* Order names, and skipped files by name. */
static int
class_cmp_names(const void *a, const void *b)
{
	return (strcmp(*(const char *const *)a, *(const char *const *)b));
}

static int
class_cmp_skips(const void *a, const void *b)
{
	return (strcmp(((const struct class_skip *)a)->file,
	    ((const struct class_skip *)b)->file));
}

/* The index of name in the sorted list, or -1. */
static int
class_index(const char **list, int n, const char *name)
{
	const char **p;

	p = bsearch(&name, list, (size_t)n, sizeof *list, class_cmp_names);
	return (p != NULL ? (int)(p - list) : -1);
}

/* Add name to list (of *n) unless it is there; keeps it unsorted. */
static void
class_add_name(const char ***list, int *n, const char *name)
{
	int i;

	for (i = 0; i < *n; i++) {
		if (strcmp((*list)[i], name) == 0)
			return;
	}
	*list = xrealloc(*list, (size_t)(*n + 1) * sizeof **list);
	(*list)[(*n)++] = name;
}

/* The sums of one lesson's progress in a cell. */
static void
class_fill(struct class_cell *cell, const struct progress_lesson *pl,
    long long written)
{
	const char *r;
	int j;

	memset(cell, 0, sizeof *cell);
	cell->pl = pl;
	cell->written = written;
	cell->time = progress_times(pl, NULL, &cell->capped);
	for (j = 0; j < pl->nsteps; j++) {
		cell->done += pl->step[j].state == PROGRESS_DONE;
		for (r = pl->step[j].results; *r != '\0'; r++) {
			cell->checks++;
			cell->passed += *r == '+';
		}
	}
	for (j = 0; j < pl->nanswers; j++) {
		if (!pl->answer[j].ask) {
			cell->predicted++;
			continue;
		}
		cell->asked++;
		cell->first += progress_first_try(&pl->answer[j]);
	}
}

/*
 * Was the record pl played before its lesson changed: is its content
 * another than the lesson's in the lesson directories, both known?
 */
static int
class_changed(const struct class *c, const struct progress_lesson *pl)
{
	int i;

	if (c->known == NULL || c->known_sha == NULL ||
	    strlen(pl->sha) != PROGRESS_SHA_LEN)
		return (0);
	for (i = 0; c->known[i] != NULL; i++) {
		if (strcmp(c->known[i], pl->name) == 0)
			return (strlen(c->known_sha[i]) == PROGRESS_SHA_LEN &&
			    strcmp(c->known_sha[i], pl->sha) != 0);
	}
	return (0);
}

/* Build the students' rows and the lesson columns from the files read. */
static void
class_sum(struct class *c)
{
	const char **users = NULL;
	struct class_student *st;
	struct class_cell *cell;
	const struct handin *h;
	int i, j, k, l;

	for (i = 0; i < c->nfile; i++) {
		class_add_name(&users, &c->nstudent, c->file[i].user);
		for (j = 0; j < c->file[i].progress.n; j++)
			if (!c->file[i].progress.lesson[j].old)
				class_add_name(&c->lesson, &c->nlesson,
				    c->file[i].progress.lesson[j].name);
	}
	if (c->nstudent > 0)
		qsort(users, (size_t)c->nstudent, sizeof *users,
		    class_cmp_names);
	if (c->nlesson > 0)
		qsort(c->lesson, (size_t)c->nlesson, sizeof *c->lesson,
		    class_cmp_names);
	if (c->nskip > 0)
		qsort(c->skip, (size_t)c->nskip, sizeof *c->skip,
		    class_cmp_skips);
	c->asks = xcalloc((size_t)c->nlesson + 1, sizeof *c->asks);
	c->student = xcalloc((size_t)c->nstudent + 1, sizeof *c->student);
	for (k = 0; k < c->nstudent; k++) {
		c->student[k].user = users[k];
		c->student[k].cell = xcalloc((size_t)c->nlesson + 1,
		    sizeof *c->student[k].cell);
	}
	for (i = 0; i < c->nfile; i++) {
		h = &c->file[i];
		st = &c->student[class_index(users, c->nstudent, h->user)];
		st->nfiles++;
		if (h->written > st->last)
			st->last = h->written;
		for (j = 0; j < h->progress.n; j++) {
			if (h->progress.lesson[j].old)
				continue;	/* an earlier version's */
			l = class_index(c->lesson, c->nlesson,
			    h->progress.lesson[j].name);
			cell = &st->cell[l];
			if (cell->pl == NULL || h->written >= cell->written) {
				class_fill(cell, &h->progress.lesson[j],
				    h->written);
				cell->changed = class_changed(c,
				    &h->progress.lesson[j]);
			}
		}
	}
	for (k = 0; k < c->nstudent; k++) {
		for (l = 0; l < c->nlesson; l++)
			c->asks[l] += c->student[k].cell[l].asked;
	}
	free(users);
}

/* Add a file and why to a list of skipped or flagged ones. */
static void
class_note(struct class_skip **v, int *n, char *file, char *why)
{
	*v = xrealloc(*v, (size_t)(*n + 1) * sizeof **v);
	(*v)[*n].file = file;
	(*v)[*n].why = why;
	(*n)++;
}

/* Say which hand-ins hold lessons not in the lesson directories. */
static void
class_aside(struct class *c)
{
	struct buf b = { NULL, 0, 0 };
	int i, n = 0, files = 0;

	for (i = 0; i < c->nfile; i++) {
		if (c->other[i] == 0)
			continue;
		n += c->other[i];
		files++;
		buf_printf(&b, "%s%s (%d)", b.len > 0 ? ", " : "",
		    c->file[i].user, c->other[i]);
	}
	if (n > 0)
		xasprintf(&c->aside, "set aside: %d lesson%s in %d hand-in%s, "
		    "not in the lesson directories (--lesson-dir DIR adds "
		    "one): %s", n, n == 1 ? "" : "s", files, files == 1 ? "" :
		    "s", b.p);
	free(b.p);
}

/* What the box b holds, summed into c (which points into b). */
static void
class_from_box(struct class *c, struct class_box *b)
{
	struct class_entry *e;
	int i;

	memset(c, 0, sizeof *c);
	c->file = xcalloc((size_t)b->n + 1, sizeof *c->file);
	c->other = xcalloc((size_t)b->n + 1, sizeof *c->other);
	for (i = 0; i < b->n; i++) {
		e = &b->e[i];
		if (e->ok) {
			c->other[c->nfile] = e->other;
			c->file[c->nfile++] = e->h;
		} else
			class_note(&c->skip, &c->nskip, e->name, e->why);
		if (e->flag != NULL)
			class_note(&c->flag, &c->nflag, e->name, e->flag);
	}
	for (i = 0; i < b->nremoved; i++)
		class_note(&c->flag, &c->nflag, NULL, b->removed[i]);
	c->noledger = b->noledger;
	c->known = b->known;
	c->known_sha = b->known_sha;
	class_sum(c);
	class_aside(c);
}

/* Read the box dir into b and sum it into c; 0, or -1 with *cause. */
static int
class_read(const char *dir, struct class_box *b, struct class *c,
    char **cause)
{
	memset(c, 0, sizeof *c);
	if (class_box_read(b, dir, cause) != 0)
		return (-1);
	class_from_box(c, b);
	return (0);
}

static void
class_free(struct class *c)
{
	int i;

	for (i = 0; i < c->nstudent; i++)
		free(c->student[i].cell);
	free(c->file);
	free(c->other);
	free(c->skip);
	free(c->flag);
	free(c->aside);
	free(c->lesson);
	free(c->asks);
	free(c->student);
	memset(c, 0, sizeof *c);
}

/*
 * A cell of the table: "done/steps passed/checks", then "first/asked"
 * in a lesson whose questions someone answered (asks), then the time
 * taken; or "-".
 */
static const char *
class_cell_text(char *buf, size_t size, const struct class_cell *cell,
    int asks)
{
	char t[32];

	progress_duration(t, sizeof t, (double)cell->time);
	if (cell->pl == NULL)
		snprintf(buf, size, "-");
	else if (asks == 0)
		snprintf(buf, size, "%d/%d %d/%d %s", cell->done,
		    cell->pl->nsteps, cell->passed, cell->checks, t);
	else
		snprintf(buf, size, "%d/%d %d/%d %d/%d %s", cell->done,
		    cell->pl->nsteps, cell->passed, cell->checks, cell->first,
		    cell->asked, t);
	if (cell->pl != NULL && cell->changed)
		snprintf(buf + strlen(buf), size - strlen(buf), " (changed)");
	return (buf);
}

/*
 * One skipped or flagged file and why, as a line with prefix (the
 * file's name escaped: a student names it; why is escaped already); to
 * out, or to stderr if out is NULL.
 */
static void
class_note_line(const struct class_skip *k, const char *prefix,
    struct out *out)
{
	char *q = k->file != NULL ? fmt_esc_str(k->file) : NULL;

	if (out != NULL)
		out_printf(out, "%s%s%s%s\n", prefix, q != NULL ? q : "",
		    q != NULL ? ": " : "", k->why);
	else
		fprintf(stderr, "%s%s%s%s\n", prefix, q != NULL ? q : "",
		    q != NULL ? ": " : "", k->why);
	free(q);
}

/*
 * Print the skipped files with their reasons, and the hand-ins flagged:
 * changed or removed since they were first seen.
 */
static void
class_skips(const struct class *c, struct out *out)
{
	int i;

	if (c->nskip > 0)
		out_printf(out, "\nskipped:\n");
	for (i = 0; i < c->nskip; i++)
		class_note_line(&c->skip[i], "  ", out);
	if (c->nflag > 0)
		out_printf(out, "\nflagged:\n");
	for (i = 0; i < c->nflag; i++)
		class_note_line(&c->flag[i], "  ", out);
	if (c->noledger != NULL)
		out_printf(out, "\n%s\n", c->noledger);
	if (c->aside != NULL)
		out_printf(out, "\n%s\n", c->aside);
}

/* The table: a row per student, a column per lesson. */
static void
class_table(const struct class *c, const char *dir, struct out *out)
{
	char cellbuf[64], when[32], *qdir = fmt_esc_str(dir);
	int i, k, w, uw = 7, *cw, changed = 0;

	out_printf(out, "hand-ins in %s: %d student%s, %d file%s read, %d "
	    "skipped\n", qdir, c->nstudent, c->nstudent == 1 ? "" : "s",
	    c->nfile, c->nfile == 1 ? "" : "s", c->nskip);
	free(qdir);
	if (c->nstudent == 0) {
		class_skips(c, out);
		return;
	}
	out_printf(out, "each lesson, from the latest hand-in: steps done/steps, "
	    "checks passed/checks,\nwhere it asks questions right at the "
	    "first try/answered, and the time taken\n(each step counted at "
	    "most %d min)\n\n", PROGRESS_STEP_CAP / 60);
	cw = xcalloc((size_t)c->nlesson + 1, sizeof *cw);
	for (k = 0; k < c->nstudent; k++) {
		if ((w = (int)strlen(c->student[k].user)) > uw)
			uw = w;
	}
	for (i = 0; i < c->nlesson; i++) {
		cw[i] = (int)strlen(c->lesson[i]);
		for (k = 0; k < c->nstudent; k++) {
			w = (int)strlen(class_cell_text(cellbuf, sizeof cellbuf,
			    &c->student[k].cell[i], c->asks[i]));
			if (w > cw[i])
				cw[i] = w;
		}
	}
	out_printf(out, "%-*s", uw, "student");
	for (i = 0; i < c->nlesson; i++)
		out_printf(out, "  %-*s", cw[i], c->lesson[i]);
	out_printf(out, "  last hand-in\n");
	for (k = 0; k < c->nstudent; k++) {
		out_printf(out, "%-*s", uw, c->student[k].user);
		for (i = 0; i < c->nlesson; i++)
			out_printf(out, "  %-*s", cw[i], class_cell_text(cellbuf,
			    sizeof cellbuf, &c->student[k].cell[i], c->asks[i]));
		out_printf(out, "  %s (%d file%s)\n", class_when(when,
		    sizeof when, c->student[k].last), c->student[k].nfiles,
		    c->student[k].nfiles == 1 ? "" : "s");
		for (i = 0; i < c->nlesson; i++)
			changed += c->student[k].cell[i].pl != NULL &&
			    c->student[k].cell[i].changed;
	}
	if (changed > 0)
		out_printf(out, "\n(changed): the lesson changed since the "
		    "student played it; the counts are\nof the version played, "
		    "not of the lesson as it is now\n");
	free(cw);
	class_skips(c, out);
}

/* The table as CSV: a header line, then a line per student. */
static void
class_csv(const struct class *c, struct out *out)
{
	const struct class_cell *cell;
	char when[32];
	int i, k;

	out_printf(out, "student,last_handin,files");
	for (i = 0; i < c->nlesson; i++)
		out_printf(out, ",%s steps done,%s steps,%s checks passed,"
		    "%s checks,%s right at first try,%s questions,"
		    "%s predictions,%s minutes", c->lesson[i], c->lesson[i],
		    c->lesson[i], c->lesson[i], c->lesson[i], c->lesson[i],
		    c->lesson[i], c->lesson[i]);
	out_printf(out, "\n");
	for (k = 0; k < c->nstudent; k++) {
		out_printf(out, "%s,%s,%d", c->student[k].user,
		    class_when(when, sizeof when, c->student[k].last),
		    c->student[k].nfiles);
		for (i = 0; i < c->nlesson; i++) {
			cell = &c->student[k].cell[i];
			if (cell->pl == NULL) {
				out_printf(out, ",,,,,,,,");
				continue;
			}
			out_printf(out, ",%d,%d,%d,%d,%d,%d,%d,", cell->done,
			    cell->pl->nsteps, cell->passed, cell->checks,
			    cell->first, cell->asked, cell->predicted);
			if (cell->time >= 0)
				out_printf(out, "%.1f", cell->time / 60.0);
		}
		out_printf(out, "\n");
	}
}

/* One character per step of a lesson's progress: d r e or '.'. */
static void
class_steps(const struct progress_lesson *pl, struct out *out)
{
	static const char marks[] = ".rde";
	int j;

	for (j = 0; j < pl->nsteps; j++)
		out_printf(out, "%c", marks[pl->step[j].state]);
}

/* One question of a lesson, as the class answered it. */
struct class_question {
	int step;	/* 0-based */
	const char *name;
	int ask;	/* graded, else a prediction */
	int n;		/* students who answered */
	int at[3];	/* right at try 1, 2, 3 or later */
	int wrong, solved;
	double *v;	/* predictions: the values given [SI] */
	double *sim;	/* and the simulation's, where known */
	int nsim;
	int near;	/* given within 10% of the simulation */
};

/* Order numbers, for the median. */
static int
class_cmp_doubles(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return (x < y ? -1 : x > y);
}

/* Gather the answers to lesson i's questions; returns how many. */
static int
class_questions(const struct class *c, int i, struct class_question **qp)
{
	struct class_question *q = NULL, *x;
	const struct progress_answer *a;
	const struct progress_lesson *pl;
	enum progress_result fr;
	int j, k, m, ft, n = 0;

	for (k = 0; k < c->nstudent; k++) {
		if ((pl = c->student[k].cell[i].pl) == NULL)
			continue;
		for (j = 0; j < pl->nanswers; j++) {
			a = &pl->answer[j];
			for (m = 0; m < n; m++) {
				if (q[m].step == a->step && q[m].ask == a->ask &&
				    strcmp(q[m].name, a->name) == 0)
					break;
			}
			if (m == n) {
				q = xrealloc(q, (size_t)(n + 1) * sizeof *q);
				memset(&q[n], 0, sizeof q[n]);
				q[n].step = a->step;
				q[n].name = a->name;
				q[n].ask = a->ask;
				q[n].v = xcalloc((size_t)c->nstudent,
				    sizeof *q[n].v);
				q[n].sim = xcalloc((size_t)c->nstudent,
				    sizeof *q[n].sim);
				n++;
			}
			x = &q[m];
			x->v[x->n++] = a->value;
			if (a->has_sim) {
				x->sim[x->nsim++] = a->sim;
				x->near += fabs(a->value - a->sim) <=
				    0.1 * fabs(a->sim);
			}
			/* How the first play went: a replay rewrites nothing. */
			ft = progress_first(a, &fr);
			if (fr == PROGRESS_RIGHT)
				x->at[ft <= 1 ? 0 : ft == 2 ? 1 : 2]++;
			x->wrong += a->result == PROGRESS_WRONG;
			x->solved += a->result == PROGRESS_SOLVED;
		}
	}
	*qp = q;
	return (n);
}

/* The median of n sorted values (n > 0). */
static double
class_median(double *v, int n)
{
	qsort(v, (size_t)n, sizeof *v, class_cmp_doubles);
	return (n % 2 == 1 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2);
}

/* Question q of a lesson in the key k, or NULL. */
static const struct class_keyq *
class_key_find(const struct class_key *k, const struct class_question *q)
{
	int m;

	for (m = 0; k != NULL && m < k->n; m++) {
		if (k->q[m].step == q->step && k->q[m].ask == q->ask &&
		    strcmp(k->q[m].name, q->name) == 0)
			return (&k->q[m]);
	}
	return (NULL);
}

/*
 * The class's answers to lesson i's questions and predictions; the
 * predictions in the unit the lesson asks in, when its key k is known,
 * else in SI.
 */
static void
class_detail_questions(const struct class *c, int i,
    const struct class_key *k, struct out *out)
{
	static const struct class_keyq si = { 0, NULL, 0, "", 1, 0, 0, 0, 0 };
	const struct class_keyq *kq;
	struct class_question *q;
	char b[5][FMT_NUMLEN + 40];
	int m, n, any;

	n = class_questions(c, i, &q);
	for (m = any = 0; m < n; m++) {
		if (!q[m].ask)
			continue;
		if (!any++)
			out_printf(out, "\nquestions: how many answered, were "
			    "right at the first try, the second or later,\n"
			    "are not right yet, or were shown the answer\n"
			    "%-16s %4s %8s %7s %6s %6s %8s %6s\n", "question",
			    "step", "answered", "1st try", "2nd", "later",
			    "not yet", "shown");
		out_printf(out, "%-16s %4d %8d %7d %6d %6d %8d %6d\n",
		    q[m].name, q[m].step + 1, q[m].n, q[m].at[0], q[m].at[1],
		    q[m].at[2], q[m].wrong, q[m].solved);
	}
	for (m = any = 0; m < n; m++) {
		if (q[m].ask)
			continue;
		if (!any++)
			out_printf(out, "\npredictions: what the class "
			    "expected before the experiment against what the\n"
			    "simulation gave (the median where states "
			    "differed), %s\n%-12s %4s %5s %12s %12s "
			    "%11s %11s %6s\n", k != NULL ? "in the lesson's "
			    "units" : "in SI units (the lesson is not in the "
			    "lesson directories)", "prediction", "step", "given",
			    "lowest", "median", "highest", "simulated",
			    "in 10%");
		if ((kq = class_key_find(k, &q[m])) == NULL)
			kq = &si;
		class_in_unit(b[1], sizeof b[1], kq, class_median(q[m].v,
		    q[m].n));
		if (q[m].nsim > 0) {
			class_in_unit(b[3], sizeof b[3], kq,
			    class_median(q[m].sim, q[m].nsim));
			snprintf(b[4], sizeof b[4], "%d", q[m].near);
		} else {
			snprintf(b[3], sizeof b[3], "-");
			snprintf(b[4], sizeof b[4], "-");
		}
		out_printf(out, "%-12s %4d %5d %11s %11s %11s %11s %6s\n",
		    q[m].name, q[m].step + 1, q[m].n, class_in_unit(b[0],
		    sizeof b[0], kq, q[m].v[0]), b[1], class_in_unit(b[2],
		    sizeof b[2], kq, q[m].v[q[m].n - 1]), b[3], b[4]);
	}
	for (m = 0; m < n; m++) {
		free(q[m].v);
		free(q[m].sim);
	}
	free(q);
}

/*
 * The median time the class spent on each step of lesson i (nsteps at
 * most) into med [s], -1 where no student's is known; the step with the
 * longest, or -1 if none took any.
 */
static int
class_step_medians(const struct class *c, int i, int nsteps, double *med)
{
	const struct progress_lesson *pl;
	long long *t;
	double *v;
	int j, k, m, capped, longest = -1;

	t = xcalloc((size_t)c->nstudent * (size_t)nsteps + 1, sizeof *t);
	v = xcalloc((size_t)c->nstudent + 1, sizeof *v);
	for (k = 0; k < c->nstudent; k++) {
		if ((pl = c->student[k].cell[i].pl) != NULL)
			progress_times(pl, t + (size_t)k * nsteps, &capped);
	}
	for (j = 0; j < nsteps; j++) {
		for (k = m = 0; k < c->nstudent; k++) {
			pl = c->student[k].cell[i].pl;
			if (pl != NULL && j < pl->nsteps &&
			    t[(size_t)k * nsteps + j] >= 0)
				v[m++] = (double)t[(size_t)k * nsteps + j];
		}
		med[j] = m > 0 ? class_median(v, m) : -1;
		if (med[j] > 0 && (longest < 0 || med[j] > med[longest]))
			longest = j;
	}
	free(t);
	free(v);
	return (longest);
}

/* Lesson i's steps (nsteps at most), as the class played them. */
static void
class_detail_steps(const struct class *c, int i, int nsteps, struct out *out)
{
	const struct progress_lesson *pl;
	double *med;
	char t[32];
	int j, k, count[4], passed, checks, longest, known = 0;
	const char *r;

	med = xcalloc((size_t)nsteps + 1, sizeof *med);
	longest = class_step_medians(c, i, nsteps, med);
	out_printf(out, "\n%-5s %5s %5s %5s %10s %7s  %s\n", "step", "done",
	    "ran", "error", "not played", "median", "checks passed");
	for (j = 0; j < nsteps; j++) {
		known += med[j] >= 0;
		memset(count, 0, sizeof count);
		passed = checks = 0;
		for (k = 0; k < c->nstudent; k++) {
			pl = c->student[k].cell[i].pl;
			if (pl == NULL || j >= pl->nsteps)
				continue;
			count[pl->step[j].state]++;
			for (r = pl->step[j].results; *r != '\0'; r++) {
				checks++;
				passed += *r == '+';
			}
		}
		out_printf(out, "%-5d %5d %5d %5d %10d %7s  %d of %d%s\n", j + 1,
		    count[PROGRESS_DONE], count[PROGRESS_RAN],
		    count[PROGRESS_ERROR], count[PROGRESS_NONE],
		    progress_duration(t, sizeof t, med[j]), passed, checks,
		    j == longest ? "  <- longest" : "");
	}
	if (known == 0)
		out_printf(out, "no step times: these hand-ins were made before "
		    "steerlab kept them\n");
	else
		out_printf(out, "median: the time the class spent on the step, "
		    "from the step done before it\nto this one, each counted at "
		    "most %d min\n", PROGRESS_STEP_CAP / 60);
	free(med);
}

/* The median of the students' times for lesson i [s], or -1. */
static double
class_lesson_median(const struct class *c, int i)
{
	double *v = xcalloc((size_t)c->nstudent + 1, sizeof *v), med;
	int k, m = 0;

	for (k = 0; k < c->nstudent; k++) {
		if (c->student[k].cell[i].pl != NULL &&
		    c->student[k].cell[i].time >= 0)
			v[m++] = (double)c->student[k].cell[i].time;
	}
	med = m > 0 ? class_median(v, m) : -1;
	free(v);
	return (med);
}

/*
 * Each student's answers to lesson i, the last as typed: the tries over
 * every play, the first play's result, the hints the student asked for.
 */
static void
class_detail_answers(const struct class *c, int i, struct out *out)
{
	static const char *const results[] = {
		"given", "right", "not yet", "shown"
	};
	const struct progress_lesson *pl;
	const struct progress_answer *a;
	enum progress_result fr;
	char first[32], typed[2 * PROGRESS_TYPED_MAX + 2];
	int j, k, ft, hints, any = 0;

	for (k = 0; k < c->nstudent; k++) {
		if ((pl = c->student[k].cell[i].pl) == NULL)
			continue;
		for (j = hints = 0; j < pl->nsteps; j++)
			hints += pl->step[j].hints;
		for (j = 0; j < pl->nanswers; j++) {
			a = &pl->answer[j];
			if (!any++)
				out_printf(out, "\nanswers: each student's last, "
				    "as typed; tries over every play, the\nfirst "
				    "play's result, and the hints the student "
				    "asked for in the lesson\n%-12s %-16s %4s "
				    "%5s %5s %-12s %5s  %s\n", "student",
				    "question", "step", "tries", "plays",
				    "first play", "hints", "last answer");
			ft = progress_first(a, &fr);
			snprintf(first, sizeof first, "%s, %d", results[fr], ft);
			snprintf(typed, sizeof typed, "%s%s%s", a->typed[0] !=
			    '\0' ? a->typed : "-", a->unit[0] != '\0' ? " " : "",
			    a->unit);
			out_printf(out, "%-12s %-16s %4d %5d %5d %-12s %5d  %s\n",
			    c->student[k].user, a->name, a->step + 1, a->tries,
			    a->plays, first, hints, typed);
		}
	}
}

/*
 * Lesson i of c as now: c's rows with the records of lesson i played
 * before it changed left out (so that they count in none of the class's
 * sums), into *cur, which shares c's but for its students' cells; the
 * students left out are listed in *aside ("bob, carol"), NULL if none.
 */
static void
class_current(const struct class *c, int i, struct class *cur, char **aside)
{
	struct buf b = { NULL, 0, 0 };
	struct class_cell *cell;
	int k;

	*cur = *c;
	cur->student = xcalloc((size_t)c->nstudent + 1, sizeof *cur->student);
	for (k = 0; k < c->nstudent; k++) {
		cur->student[k] = c->student[k];
		cur->student[k].cell = xcalloc((size_t)c->nlesson + 1,
		    sizeof *cell);
		memcpy(cur->student[k].cell, c->student[k].cell,
		    (size_t)c->nlesson * sizeof *cell);
		cell = &cur->student[k].cell[i];
		if (cell->pl != NULL && cell->changed) {
			buf_printf(&b, "%s%s", b.len > 0 ? ", " : "",
			    c->student[k].user);
			cell->pl = NULL;
		}
	}
	*aside = b.p;
}

static void
class_current_free(struct class *cur)
{
	int k;

	for (k = 0; k < cur->nstudent; k++)
		free(cur->student[k].cell);
	free(cur->student);
}

/* Each student's row of lesson i of c: steps, checks, time, hand-in. */
static void
class_detail_rows(const struct class *c, int i, struct out *out)
{
	const struct class_cell *cell;
	const struct progress_lesson *pl;
	char when[32], t[32];
	int k, capped = 0;

	out_printf(out, "%-12s %-10s %-10s %-8s %-8s %-19s  steps\n",
	    "student", "steps done", "checks", "at step", "time", "handed in");
	for (k = 0; k < c->nstudent; k++) {
		if ((pl = (cell = &c->student[k].cell[i])->pl) == NULL)
			continue;
		progress_duration(t, sizeof t, (double)cell->time);
		if (cell->capped > 0)
			strcat(t, "*");
		capped += cell->capped > 0;
		out_printf(out, "%-12s %3d of %-3d %3d of %-3d %-8d %-8s %-19s  ",
		    c->student[k].user, cell->done, pl->nsteps, cell->passed,
		    cell->checks, pl->at + 1, t, class_when(when, sizeof when,
		    cell->written));
		class_steps(pl, out);
		out_printf(out, "%s\n", cell->changed ? "  (changed)" : "");
	}
	out_printf(out, "steps: d done, r ran, e an error, . not played\n");
	if (capped > 0)
		out_printf(out, "* a step took %d min or more (a break, or it "
		    "held them up): counted as %d min\n",
		    PROGRESS_STEP_CAP / 60, PROGRESS_STEP_CAP / 60);
}

/*
 * One lesson in detail: each student's steps, then each step's class;
 * or with --grade each student's answers.  A student who played the
 * lesson before it changed is named, and counted in none of the sums.
 */
static int
class_detail(const struct class *c, const struct class_opts *co,
    struct out *out, char **cause)
{
	const char *lesson = co->lesson;
	const struct class_key *key = NULL;
	const struct class_cell *cell;
	struct class cur;
	char t[32], *q, *aside;
	int i, k, n = 0, nsteps = 0;

	i = lesson_name_pick(c->lesson, c->nlesson, lesson, cause);
	if (i < 0) {
		if (i == -1) {
			q = fmt_esc_str(lesson);
			xasprintf(cause, "no hand-in holds lesson %s", q);
			free(q);
		}
		return (-1);
	}
	lesson = c->lesson[i];
	if (co->key != NULL && strcmp(co->key->lesson, lesson) == 0)
		key = co->key;
	if (co->grade && key == NULL) {
		q = fmt_esc_str(lesson);
		xasprintf(cause, "--grade: lesson %s is not in the lesson "
		    "directories, so its answers are not known (--lesson-dir "
		    "DIR adds one)", q);
		free(q);
		return (-1);
	}
	class_current(c, i, &cur, &aside);
	for (k = 0; k < cur.nstudent; k++) {
		if ((cell = &cur.student[k].cell[i])->pl != NULL) {
			n++;
			if (cell->pl->nsteps > nsteps)
				nsteps = cell->pl->nsteps;
		}
	}
	out_printf(out, "lesson %s: handed in by %d student%s, median time "
	    "%s\n", lesson, n, n == 1 ? "" : "s", progress_duration(t,
	    sizeof t, class_lesson_median(&cur, i)));
	if (aside != NULL)
		out_printf(out, "changed since they played it, so counted "
		    "here in nothing: %s\n", aside);
	out_printf(out, "\n");
	if (co->grade)
		class_grade(&cur, i, key, out);
	else {
		class_detail_rows(c, i, out);
		if (nsteps > 0)
			class_detail_steps(&cur, i, nsteps, out);
		class_detail_questions(&cur, i, key, out);
		class_detail_answers(&cur, i, out);
	}
	class_skips(c, out);
	free(aside);
	class_current_free(&cur);
	return (0);
}

/* --------------------------------------------------------- full screen */

/*
 * Draw the lines of text from row 1 on, from line top and column left
 * (the text is ASCII but for the box's name); the number of lines.
 */
static int
class_draw(const char *title, const char *text, int top, int left)
{
	const char *p, *nl;
	char *line;
	int row = 1, n = 0;

	erase();
	attrset(crt_attr(CRT_TITLE));
	move(0, 0);
	hline(' ', COLS);
	crt_addstr(stdscr, title, COLS);
	attrset(crt_attr(CRT_NORMAL));
	for (p = text; *p != '\0'; p = *nl != '\0' ? nl + 1 : nl, n++) {
		if ((nl = strchr(p, '\n')) == NULL)
			nl = p + strlen(p);
		if (n < top || row >= LINES - 1)
			continue;
		line = xstrndup(p, (size_t)(nl - p));
		move(row++, 0);
		if ((size_t)left < strlen(line))
			crt_addstr(stdscr, line + left, COLS);
		free(line);
	}
	attrset(crt_attr(CRT_STATUS));
	move(LINES - 1, 0);
	hline(' ', COLS);
	crt_addstr(stdscr, "q quit  arrows, PgUp, PgDn scroll  r read again",
	    COLS);
	attrset(crt_attr(CRT_NORMAL));
	wnoutrefresh(stdscr);
	doupdate();
	return (n);
}

/* The table as text, read afresh from the box. */
static char *
class_text(const struct class_opts *co, struct class_box *box)
{
	struct class c;
	struct buf b = { NULL, 0, 0 };
	struct out o;
	char *cause = NULL;

	memset(&o, 0, sizeof o);
	o.write = buf_write;
	o.ctx = &b;
	if (class_read(co->dir, box, &c, &cause) != 0) {
		buf_printf(&b, "cannot read the box: %s\n", cause);
		free(cause);
	} else {
		if (co->lesson == NULL || class_detail(&c, co, &o,
		    &cause) != 0) {
			if (cause != NULL)
				buf_printf(&b, "%s\n\n", cause);
			free(cause);
			class_table(&c, co->dir, &o);
		}
		class_free(&c);
	}
	if (b.p == NULL)
		buf_adds(&b, "");
	return (b.p);
}

/* --watch: the table in the full screen, read again every few seconds. */
static int
class_watch(const struct class_opts *co)
{
	struct crt_opts o = { co->mono, co->ascii };
	struct class_box box;
	const char *why;
	char title[256], when[32], *text, *qdir;
	int key, top = 0, left = 0, n, rv;

	if (crt_init(&o, &why) != 0) {
		fprintf(stderr, "steerlab: --watch: %s\n", why);
		return (1);
	}
	qdir = fmt_esc_str(co->dir);
	memset(&box, 0, sizeof box);
	box.known = co->known;
	box.known_sha = co->known_sha;
	text = class_text(co, &box);
	for (;;) {
		snprintf(title, sizeof title, " steerlab class: %s, read at %s",
		    qdir, class_when(when, sizeof when,
		    (long long)time(NULL)) + 11);
		n = class_draw(title, text, top, left);
		rv = crt_wait_ms(CLASS_REFRESH_MS);
		if (rv < 0 || crt_signal() != 0 || crt_interrupted())
			break;
		key = rv > 0 ? crt_getkey() : 'r';
		if (key == 'q' || key == 'Q' || key == 3)
			break;
		if (key == KEY_DOWN || key == 'j')
			top++;
		else if (key == KEY_UP || key == 'k')
			top--;
		else if (key == KEY_NPAGE || key == ' ')
			top += LINES - 3;
		else if (key == KEY_PPAGE)
			top -= LINES - 3;
		else if (key == KEY_RIGHT || key == 'l')
			left += 8;
		else if ((key == KEY_LEFT || key == 'h') && left > 0)
			left -= 8;
		else if (key == 'r' || key == KEY_RESIZE) {
			free(text);
			text = class_text(co, &box);
		}
		if (top > n - (LINES - 2))
			top = n - (LINES - 2);
		if (top < 0)
			top = 0;
	}
	free(text);
	free(qdir);
	class_box_free(&box);
	crt_done();
	return (0);
}

int
class_main(const struct class_opts *co, struct out *out)
{
	struct class_box box;
	struct class c;
	char *cause = NULL;
	int i, rv = 0;

	if (co->watch)
		return (class_watch(co));
	memset(&box, 0, sizeof box);
	box.known = co->known;
	box.known_sha = co->known_sha;
	if (class_read(co->dir, &box, &c, &cause) != 0) {
		fprintf(stderr, "steerlab: --class: %s\n", cause);
		free(cause);
		class_box_free(&box);
		return (1);
	}
	if (co->lesson != NULL) {
		if (class_detail(&c, co, out, &cause) != 0) {
			fprintf(stderr, "steerlab: --class: %s\n", cause);
			free(cause);
			rv = 1;
		}
	} else if (co->csv) {
		class_csv(&c, out);
		for (i = 0; i < c.nskip; i++)
			class_note_line(&c.skip[i], "steerlab: --class: skipped ",
			    NULL);
		for (i = 0; i < c.nflag; i++)
			class_note_line(&c.flag[i], "steerlab: --class: flagged ",
			    NULL);
		if (c.noledger != NULL)
			fprintf(stderr, "steerlab: --class: %s\n", c.noledger);
		if (c.aside != NULL)
			fprintf(stderr, "steerlab: --class: %s\n", c.aside);
	} else
		class_table(&c, co->dir, out);
	class_free(&c);
	class_box_free(&box);
	return (rv);
}
