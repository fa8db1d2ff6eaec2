/*
 * class-grade.c -- grading straight from the hand-in box (steerlab
 * --class DIR --lesson NAME --grade): each student's answer to each
 * question of the lesson as typed, beside the answer and tolerance the
 * lesson gives (played headless as --check plays it, lesson_key()), and
 * whether it is right, wrong, shown or not answered, with the tries.
 *
 * What a student's steerlab judged is what counts: the record says
 * right or not, as the student was told at the prompt.  A question the
 * student never reached is "not answered", never "wrong".
 */

#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "class-int.h"
#include "tui/fmt.h"
#include "tui/util.h"

const char *
class_in_unit(char *buf, size_t size, const struct class_keyq *q, double v)
{
	char num[FMT_NUMLEN];

	fmt_num(num, q->unit_si != 0 ? v / q->unit_si : v);
	snprintf(buf, size, "%s%s%s", num, *q->unit != '\0' ? " " : "",
	    q->unit);
	return (buf);
}

void
class_key_free(struct class_key *k)
{
	int i;

	if (k == NULL)
		return;
	for (i = 0; i < k->n; i++) {
		free(k->q[i].name);
		free(k->q[i].unit);
	}
	free(k->q);
	free(k->lesson);
	memset(k, 0, sizeof *k);
}

/* The record of question q in a student's progress pl, or NULL. */
static const struct progress_answer *
class_grade_find(const struct progress_lesson *pl, const struct class_keyq *q)
{
	int j;

	for (j = 0; j < pl->nanswers; j++) {
		if (pl->answer[j].step == q->step &&
		    pl->answer[j].ask == q->ask &&
		    strcmp(pl->answer[j].name, q->name) == 0)
			return (&pl->answer[j]);
	}
	return (NULL);
}

/* What the lesson expects of question q: "2.64 deg/g within 1%". */
static void
class_grade_expected(char *buf, size_t size, const struct class_keyq *q)
{
	char r[FMT_NUMLEN + 40], t[FMT_NUMLEN + 40], pct[FMT_NUMLEN];

	if (!q->known) {
		snprintf(buf, size, "not known (the lesson stopped before it "
		    "when played)");
		return;
	}
	class_in_unit(r, sizeof r, q, q->right);
	if (q->pct > 0)
		snprintf(t, sizeof t, "%s%%", fmt_num(pct, q->pct));
	else
		class_in_unit(t, sizeof t, q, q->tol);
	snprintf(buf, size, "%s within %s", r, t);
}

/* A student's answer a to q as typed, or in q's unit from SI. */
static void
class_grade_typed(char *buf, size_t size, const struct class_keyq *q,
    const struct progress_answer *a)
{
	if (a->typed[0] != '\0')
		snprintf(buf, size, "%s%s%s", a->typed, a->unit[0] != '\0' ?
		    " " : "", a->unit);
	else
		class_in_unit(buf, size, q, a->value);
}

/* One question: a line per student who handed the lesson in. */
static void
class_grade_question(const struct class *c, int i, const struct class_keyq *q,
    struct out *out)
{
	static const char *const results[] = {
		"predicted", "right", "wrong", "shown the answer"
	};
	const struct progress_lesson *pl;
	const struct progress_answer *a;
	char exp[2 * FMT_NUMLEN + 120], typed[2 * PROGRESS_TYPED_MAX + 2];
	char sim[FMT_NUMLEN + 40];
	int k, count[4] = { 0, 0, 0, 0 }, none = 0;

	if (q->ask) {
		class_grade_expected(exp, sizeof exp, q);
		out_printf(out, "\n%s, step %d: the answer is %s\n", q->name,
		    q->step + 1, exp);
	} else
		out_printf(out, "\n%s, step %d: a prediction%s%s\n", q->name,
		    q->step + 1, *q->unit != '\0' ? ", in " : "", q->unit);
	out_printf(out, "  %-12s %-20s %-17s %5s%s\n", "student", "answer",
	    "result", "tries", q->ask ? "" : "  simulated");
	for (k = 0; k < c->nstudent; k++) {
		if ((pl = c->student[k].cell[i].pl) == NULL)
			continue;
		if ((a = class_grade_find(pl, q)) == NULL) {
			out_printf(out, "  %-12s %-20s %-17s %5d\n",
			    c->student[k].user, "-", q->ask ? "not answered" :
			    "not predicted", 0);
			none++;
			continue;
		}
		count[a->result]++;
		class_grade_typed(typed, sizeof typed, q, a);
		if (a->has_sim)
			class_in_unit(sim, sizeof sim, q, a->sim);
		else
			snprintf(sim, sizeof sim, "-");
		out_printf(out, "  %-12s %-20s %-17s %5d%s%s\n",
		    c->student[k].user, typed, results[a->result], a->tries,
		    q->ask ? "" : "  ", q->ask ? "" : sim);
	}
	if (q->ask)
		out_printf(out, "  %d right, %d wrong, %d shown the answer, "
		    "%d not answered\n", count[PROGRESS_RIGHT],
		    count[PROGRESS_WRONG], count[PROGRESS_SOLVED], none);
	else
		out_printf(out, "  %d predicted, %d not\n",
		    count[PROGRESS_GIVEN], none);
}

void
class_grade(const struct class *c, int i, const struct class_key *k,
    struct out *out)
{
	int m, n = 0;

	for (m = 0; m < k->n; m++)
		n += k->q[m].ask;
	out_printf(out, "each student's answers, as typed, against the "
	    "lesson's own (played as --check\nplays it): right, wrong, shown "
	    "the answer (lesson solve) or not answered,\nand the tries over "
	    "every play\n");
	if (k->n == 0)
		out_printf(out, "\nthe lesson asks no questions\n");
	else if (n == 0)
		out_printf(out, "\nthe lesson asks no graded questions, only "
		    "predictions\n");
	for (m = 0; m < k->n; m++)
		class_grade_question(c, i, &k->q[m], out);
}
