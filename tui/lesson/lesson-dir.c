/*
 * lesson-dir.c -- the directives of a lesson file, "keyword [tags]: rest"
 * lines: title, time, include, let, expect, figure, table, task, hint,
 * until, only, ran, solution, predict, ask, answer, example and compare,
 * each read into an item of the current step (or into the lesson), in
 * the block of lines it may stand in; and a near miss ("expct:") named.
 */

#include "config.h"

#include <ctype.h>
#include <errno.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lesson-int.h"
#include "lesson-parse.h"
#include "tui/cmd.h"
#include "tui/policy.h"
#include "tui/util.h"

/* Check equation tags "(8) (9)": numbers 1 to 42, each in parentheses. */
static int
parse_tags(struct parser *p, const char *file, int line, const char *tags)
{
	const char *q = tags;
	char *end;
	long n;

	while (*q != '\0') {
		if (*q == ' ') {
			q++;
			continue;
		}
		if (*q != '(')
			return (parse_fail(p, file, line, "expect: equation "
			    "numbers are written (8) (9) before the ':'"));
		errno = 0;
		n = strtol(q + 1, &end, 10);
		if (end == q + 1 || errno != 0 || n < 1 || n > 42)
			return (parse_fail(p, file, line, "expect: the paper's "
			    "equations are (1) to (42)"));
		if (*end == 'a' || *end == 'b')
			end++;
		if (*end != ')')
			return (parse_fail(p, file, line, "expect: missing ')' "
			    "after the equation number"));
		q = end + 1;
	}
	return (0);
}

/* include: FILE, relative to the including file. */
static int
parse_include(struct parser *p, const char *file, int line, const char *arg)
{
	char *path, *slash, *why;
	int rv;

	if (*arg == '\0')
		return (parse_fail(p, file, line, "include: which file?"));
	if (arg[0] == '/')
		path = xstrdup(arg);
	else if ((slash = strrchr(file, '/')) != NULL)
		xasprintf(&path, "%.*s/%s", (int)(slash - file), file, arg);
	else
		path = xstrdup(arg);
	if (p->depth >= LESSON_DEPTH) {
		free(path);
		return (parse_fail(p, file, line, "include: nested more than "
		    "%d deep", LESSON_DEPTH));
	}
	if (policy_check_read(p->s, path, &why) != 0 ||
	    (p->l->root != NULL &&
	    policy_check_lesson_read(p->l->root, path, &why) != 0)) {
		free(path);
		parse_fail(p, file, line, "include: %s", why);
		free(why);
		return (-1);
	}
	rv = parse_file(p, path, file, line);
	free(path);
	return (rv);
}

/* let: NAME = EXPR */
static int
parse_let(struct parser *p, struct item *it, const char *arg)
{
	struct lesson *l = p->l;
	const char *q = arg;
	char *why;
	size_t len;

	while (isalnum((unsigned char)*q) || *q == '_')
		q++;
	len = (size_t)(q - arg);
	while (*q == ' ' || *q == '\t')
		q++;
	if (len == 0 || isdigit((unsigned char)*arg) || *q != '=' ||
	    q[1] == '=')
		return (parse_fail(p, it->file, it->line, "let: write "
		    "let: NAME = EXPRESSION"));
	it->var = xstrndup(arg, len);
	if (expr_name_taken(it->var))
		return (parse_fail(p, it->file, it->line, "let: %s is a "
		    "built-in name; pick another", it->var));
	it->text = xstrdup(q + 1);
	if ((it->expr = expr_parse(l, it->text, 0, &why)) == NULL) {
		parse_fail(p, it->file, it->line, "let: %s", why);
		free(why);
		return (-1);
	}
	if (lesson_var_find(l, it->var, len) < 0) {
		l->var = xrealloc(l->var, (size_t)(l->nvars + 1) *
		    sizeof *l->var);
		l->var[l->nvars].name = xstrdup(it->var);
		l->var[l->nvars].value = 0;
		l->var[l->nvars].set = 0;
		l->nvars++;
	}
	return (0);
}
static int dir_title(struct parser *, const struct dline *);
static int dir_time(struct parser *, const struct dline *);
static int dir_include(struct parser *, const struct dline *);
static int dir_let(struct parser *, const struct dline *);
static int dir_check(struct parser *, const struct dline *);
static int dir_figure(struct parser *, const struct dline *);
static int dir_task(struct parser *, const struct dline *);
static int dir_hint(struct parser *, const struct dline *);
static int dir_only(struct parser *, const struct dline *);
static int dir_ran(struct parser *, const struct dline *);
static int dir_solution(struct parser *, const struct dline *);
static int dir_question(struct parser *, const struct dline *);
static int dir_answer(struct parser *, const struct dline *);
static int dir_example(struct parser *, const struct dline *);
static int dir_compare(struct parser *, const struct dline *);

/* The directives, and the block each belongs to. */
static const struct directive {
	const char *name;
	int		(*parse)(struct parser *, const struct dline *);
	unsigned in;	/* 1 << block where it may stand */
	int tags;	/* takes something before ':' */
} directives[] = {
	{ "title",	dir_title,	1 << BLOCK_NONE, 0 },
	{ "time",	dir_time,	1 << BLOCK_NONE, 0 },
	{ "include",	dir_include,	1 << BLOCK_NONE, 0 },
	{ "let",	dir_let,	1 << BLOCK_NONE, 0 },
	{ "expect",	dir_check,	1 << BLOCK_NONE, 1 },
	{ "figure",	dir_figure,	1 << BLOCK_NONE, 1 },
	{ "table",	dir_figure,	1 << BLOCK_NONE, 1 },
	{ "task",	dir_task,	1 << BLOCK_NONE, 0 },
	{ "predict",	dir_question,	1 << BLOCK_NONE, 0 },
	{ "ask",	dir_question,	1 << BLOCK_NONE, 0 },
	{ "compare",	dir_compare,	1 << BLOCK_NONE, 0 },
	{ "answer",	dir_answer,	1 << BLOCK_ASK, 0 },
	{ "example",	dir_example,	1 << BLOCK_PREDICT, 0 },
	{ "hint",	dir_hint,	1 << BLOCK_TASK | 1 << BLOCK_ASK, 0 },
	{ "solution",	dir_solution,	1 << BLOCK_TASK | 1 << BLOCK_ASK, 0 },
	{ "until",	dir_check,	1 << BLOCK_TASK, 0 },
	{ "only",	dir_only,	1 << BLOCK_TASK, 0 },
	{ "ran",	dir_ran,	1 << BLOCK_TASK, 0 },
	{ NULL,		NULL,		0, 0 }
};

/* The directive called name (len bytes), or NULL. */
static const struct directive *
dir_find(const char *name, size_t len)
{
	const struct directive *d;

	for (d = directives; d->name != NULL; d++) {
		if (strlen(d->name) == len && strncmp(d->name, name, len) == 0)
			return (d);
	}
	return (NULL);
}

/* The current step and its last item (a directive has just made it). */
static struct step *
dir_step(struct parser *p)
{
	return (&p->l->step[p->l->nsteps - 1]);
}

/* The task: of the current step, which a block line belongs to. */
static struct item *
dir_task_item(struct parser *p)
{
	struct step *st = dir_step(p);

	return (&st->item[st->task]);
}

/* The ask: or predict: item a block line belongs to. */
static struct item *
dir_question_item(struct parser *p)
{
	return (&dir_step(p)->item[p->question]);
}

/* Parse an expression for a directive, failing with its location. */
static struct node *
dir_expr(struct parser *p, const struct dline *d, const char *text, int cond)
{
	struct node *n;
	char *why;

	if ((n = expr_parse(p->l, text, cond, &why)) == NULL) {
		parse_fail(p, d->file, d->line, "%s: %s", d->kw, why);
		free(why);
	}
	return (n);
}

/*
 * Is n (written text) of the dimension of the question or prediction
 * var, whose unit the student answers in?  0, or -1 naming both.
 */
static int
dir_dims(struct parser *p, const struct dline *d, const char *var,
    const struct node *n, const char *text)
{
	struct dim dn;
	char *why = NULL;
	int v = lesson_var_find(p->l, var, strlen(var)), rv;

	if (v < 0 || expr_dim(p->l, n, NULL, &dn, NULL) != 0 ||
	    dim_pair(text, &dn, var, &p->l->var[v].dim, &why) == 0)
		return (0);
	rv = parse_fail(p, d->file, d->line, "%s: %s", d->kw, why);
	free(why);
	return (rv);
}

/* title: TEXT */
static int
dir_title(struct parser *p, const struct dline *d)
{
	struct lesson *l = p->l;

	if (!d->top)
		return (parse_fail(p, d->file, d->line, "title: belongs in "
		    "the lesson itself, not in an included file"));
	if (l->title != NULL)
		return (parse_fail(p, d->file, d->line, "title: given twice"));
	l->title = xstrdup(d->arg);
	return (0);
}

/* time: N min -- how long the lesson takes a student. */
static int
dir_time(struct parser *p, const struct dline *d)
{
	char *end;
	long n;

	if (!d->top || p->l->minutes != 0)
		return (parse_fail(p, d->file, d->line, "time: once, in the "
		    "lesson itself"));
	n = strtol(d->arg, &end, 10);
	while (*end == ' ')
		end++;
	if (end == d->arg || n < 1 || n > 600 || strcmp(end, "min") != 0)
		return (parse_fail(p, d->file, d->line, "time: write time: N "
		    "min, the minutes a student needs (1 to 600)"));
	p->l->minutes = (int)n;
	return (0);
}

/* include: FILE */
static int
dir_include(struct parser *p, const struct dline *d)
{
	return (parse_include(p, d->file, d->line, d->arg));
}

/* let: NAME = EXPR */
static int
dir_let(struct parser *p, const struct dline *d)
{
	struct item *it = parse_item(p, IT_LET, d->file, d->line);
	int v;

	if (parse_let(p, it, d->arg) != 0)
		return (-1);
	v = lesson_var_find(p->l, it->var, strlen(it->var));
	p->l->var[v].src = expr_sources(p->l, it->expr);
	(void)expr_dim(p->l, it->expr, NULL, &p->l->var[v].dim, NULL);
	p->l->var[v].unit = dim_unit(&p->l->var[v].dim);
	return (0);
}

/*
 * Is a tolerance one that can be checked: not negative, and a
 * percentage below 100?  Constant tolerances are judged here; the rest
 * when they are evaluated.
 */
static int
dir_tolerance(struct parser *p, const struct dline *d, const struct node *n)
{
	double v;

	/* Both sides of "and" and "or", however they nest. */
	while (n != NULL && (n->kind == N_AND || n->kind == N_OR)) {
		if (dir_tolerance(p, d, n->arg[0]) != 0)
			return (-1);
		n = n->arg[1];
	}
	if (n == NULL || n->kind != N_CMP || n->arg[2] == NULL)
		return (0);
	v = n->arg[2]->kind == N_NUM ? n->arg[2]->num :
	    n->arg[2]->kind == N_NEG && n->arg[2]->arg[0]->kind == N_NUM ?
	    -n->arg[2]->arg[0]->num : 0;
	if (v < 0)
		return (parse_fail(p, d->file, d->line, "%s: a tolerance is "
		    "not negative (within %g%s)", d->kw, v, n->rel ? "%" : ""));
	if (n->rel && v >= 100)
		return (parse_fail(p, d->file, d->line, "%s: within %g%% lets "
		    "any value pass: a relative tolerance is below 100%%",
		    d->kw, v));
	if (n->rel && n->arg[1]->kind == N_NUM && n->arg[1]->num == 0)
		return (parse_fail(p, d->file, d->line, "%s: a percentage of "
		    "0 is 0: compare with 0 within an absolute tolerance",
		    d->kw));
	return (0);
}

/*
 * Is one side of comparison a measured (a simulation, or once the student
 * has changed the car a readout of it) and the other an independent
 * expression of the car: not constants alone, not the same readouts again?
 */
static int
dir_measures(int a, int b, int changed)
{
	if (a & SRC_SIM)
		return ((b & (SRC_SIM | SRC_PARAM | SRC_READOUT)) != 0);
	if (changed && (a & SRC_READOUT))
		return ((b & SRC_SIM) || ((b & SRC_PARAM) &&
		    !(b & SRC_READOUT)));
	return (0);
}

/* Does expect: condition n compare a measured number with a formula? */
static int
dir_covers(const struct lesson *l, const struct node *n, int changed)
{
	int a, b;

	if (n->kind == N_AND || n->kind == N_OR)
		return (dir_covers(l, n->arg[0], changed) ||
		    dir_covers(l, n->arg[1], changed));
	if (n->kind != N_CMP || expr_same(n->arg[0], n->arg[1]))
		return (0);
	a = expr_sources(l, n->arg[0]);
	b = expr_sources(l, n->arg[1]);
	return (dir_measures(a, b, changed) || dir_measures(b, a, changed));
}

/*
 * Has the student changed the car, its speed or its steer by now: is
 * there a task so far whose only: (a line, or the end of its until:)
 * names what they change?
 */
static int
dir_student_changed(const struct lesson *l)
{
	int i;

	for (i = 0; i < l->nsteps; i++) {
		if (l->step[i].task >= 0 &&
		    l->step[i].item[l->step[i].task].only != NULL)
			return (1);
	}
	return (0);
}

/* Cut text at its first "only:" or "ran:" clause; the clause, or NULL. */
static char *
dir_clause(char *text, const char *word)
{
	char *c = strstr(text, word);

	if (c != NULL)
		*c = '\0';
	return (c != NULL ? c + strlen(word) : NULL);
}

/* until: COND [only: NAMES] [ran: COMMANDS], and expect [(N)]: COND */
static int
dir_check(struct parser *p, const struct dline *d)
{
	struct lesson *l = p->l;
	struct item *it;
	struct dline sub = *d;
	char *cond, *only = NULL, *ran = NULL, *e;
	int expect = d->kw[0] == 'e', rv = 0;

	if (expect && parse_tags(p, d->file, d->line, d->tags) != 0)
		return (-1);
	cond = xstrdup(d->arg);
	if (!expect) {
		/* Either clause may come first; each ends at the other. */
		ran = dir_clause(cond, "ran:");
		only = dir_clause(cond, "only:");
		if (ran != NULL && only == NULL)
			only = dir_clause(ran, "only:");
		else if (only != NULL && ran == NULL)
			ran = dir_clause(only, "ran:");
	}
	for (e = cond + strlen(cond); e > cond && e[-1] == ' '; )
		*--e = '\0';
	it = parse_item(p, expect ? IT_EXPECT : IT_UNTIL, d->file, d->line);
	it->tags = xstrdup(d->tags);
	it->text = cond;
	if ((it->expr = dir_expr(p, d, it->text, 1)) == NULL ||
	    dir_tolerance(p, d, it->expr) != 0)
		return (-1);
	if (expect)
		it->covers = *d->tags != '\0' && dir_covers(l, it->expr,
		    dir_student_changed(l));
	if (only != NULL) {
		sub.kw = "only";
		sub.arg = only + strspn(only, " ");
		rv = dir_only(p, &sub);
	}
	if (rv == 0 && ran != NULL) {
		sub.kw = "ran";
		sub.arg = ran + strspn(ran, " ");
		rv = dir_ran(p, &sub);
	}
	return (rv);
}

/*
 * Is ID a course's own figure or table name: a letter, then at most 15
 * letters, digits, '-' or '.'?
 */
static int
dir_course_figure(const char *id)
{
	size_t n;

	if (!isalpha((unsigned char)*id))
		return (0);
	n = strspn(id, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
	    "0123456789-.");
	return (id[n] == '\0' && n <= 16);
}

/*
 * figure ID: CAPTION, table ID: CAPTION.  The paper's figures are 1 to 7,
 * 8a, 8b and 9 and its table 1; a course names its own figures with a
 * letter first (C1, week3-b), which the paper's coverage never counts.
 */
static int
dir_figure(struct parser *p, const struct dline *d)
{
	static const char *const figures[] = {
		"1", "2", "3", "4", "5", "6", "7", "8a", "8b", "9", NULL
	};
	struct item *it;
	int fig = d->kw[0] == 'f', i;

	if (*d->tags == '\0' || strchr(d->tags, ' ') != NULL)
		return (parse_fail(p, d->file, d->line, "%s: write %s ID: "
		    "CAPTION, as in %s", d->kw, d->kw, fig ?
		    "figure 8a: Yaw-rate response times" :
		    "table 1: Parameters"));
	if (dir_course_figure(d->tags)) {
		it = parse_item(p, IT_FIGURE, d->file, d->line);
		xasprintf(&it->tags, "%s %s", fig ? "Figure" : "Table",
		    d->tags);
		it->text = xstrdup(d->arg);
		return (0);
	}
	for (i = 0; fig && figures[i] != NULL; i++) {
		if (strcmp(figures[i], d->tags) == 0)
			break;
	}
	if ((fig && figures[i] == NULL) || (!fig && strcmp(d->tags, "1") != 0))
		return (parse_fail(p, d->file, d->line, "%s %s: the paper's "
		    "%s; a course's own %s is named with a letter first, as "
		    "in %s C1", d->kw, d->tags, fig ? "figures are 1 to 7, "
		    "8a, 8b and 9" : "only table is table 1", d->kw, d->kw));
	it = parse_item(p, IT_FIGURE, d->file, d->line);
	xasprintf(&it->tags, "%s %s", fig ? "Figure" : "Table", d->tags);
	it->text = xstrdup(d->arg);
	return (0);
}

/* task: TEXT */
static int
dir_task(struct parser *p, const struct dline *d)
{
	struct item *it;
	struct step *st;

	if (parse_interp(p, d->file, d->line, d->arg, 0) != 0)
		return (-1);
	it = parse_item(p, IT_TASK, d->file, d->line);
	st = dir_step(p);
	it->text = xstrdup(d->arg);
	st->task = st->n - 1;
	p->block = BLOCK_TASK;
	return (0);
}

/*
 * A hint: or solution: line: a question's (one each, in *field of the
 * ask: item) after ask:, else an item of kind after task:.
 */
static int
dir_block_text(struct parser *p, const struct dline *d, enum item_kind kind,
    size_t field)
{
	struct item *it;
	char **text;

	if (p->block == BLOCK_ASK) {
		text = (char **)((char *)dir_question_item(p) + field);
		if (*text != NULL)
			return (parse_fail(p, d->file, d->line, "%s: one for "
			    "each question", d->kw));
		*text = xstrdup(d->arg);
		return (0);
	}
	it = parse_item(p, kind, d->file, d->line);
	it->text = xstrdup(d->arg);
	return (0);
}

/* hint: TEXT, for a task or a question */
static int
dir_hint(struct parser *p, const struct dline *d)
{
	if (parse_interp(p, d->file, d->line, d->arg, 0) != 0)
		return (-1);
	return (dir_block_text(p, d, IT_HINT, offsetof(struct item, hint)));
}

/* Append the words of d->arg, each checked by ok(), to *list. */
static int
dir_words(struct parser *p, const struct dline *d, char **list,
    int (*ok)(const char *), const char *what)
{
	char *copy = xstrdup(d->arg), *w, *q = copy, *tmp;
	int rv = 0;

	while (rv == 0 && (w = strsep(&q, " ,")) != NULL) {
		if (*w == '\0')
			continue;
		if (!ok(w)) {
			rv = parse_fail(p, d->file, d->line, "%s: %s is not %s",
			    d->kw, w, what);
			break;
		}
		xasprintf(&tmp, "%s%s%s", *list != NULL ? *list : "",
		    *list != NULL ? " " : "", w);
		free(*list);
		*list = tmp;
	}
	free(copy);
	if (rv == 0 && *list == NULL)
		rv = parse_fail(p, d->file, d->line, "%s: is empty", d->kw);
	return (rv);
}

/* Is w a parameter or "law"? */
static int
dir_is_param(const char *w)
{
	return (strcmp(w, "law") == 0 || param_find(w) != NULL);
}

/* Is w a command's full name? */
static int
dir_is_command(const char *w)
{
	const struct cmd_entry *const *e;

	for (e = cmd_table; *e != NULL; e++) {
		if (strcmp((*e)->name, w) == 0)
			return (1);
	}
	return (0);
}

/* only: NAMES -- the parameters (or law) the student may change. */
static int
dir_only(struct parser *p, const struct dline *d)
{
	return (dir_words(p, d, &dir_task_item(p)->only, dir_is_param,
	    "a parameter or law"));
}

/* ran: COMMANDS -- commands the student must have run for the task. */
static int
dir_ran(struct parser *p, const struct dline *d)
{
	return (dir_words(p, d, &dir_task_item(p)->ran, dir_is_command,
	    "a command"));
}

/* solution: COMMAND for a task, or TEXT for a question */
static int
dir_solution(struct parser *p, const struct dline *d)
{
	/* After ask: it is a text, after task: a command. */
	if (parse_interp(p, d->file, d->line, d->arg,
	    p->block != BLOCK_ASK) != 0)
		return (-1);
	return (dir_block_text(p, d, IT_SOLUTION,
	    offsetof(struct item, solution)));
}

/* Add NAME as a lesson variable, for a predict: or ask: */
static int
dir_new_var(struct parser *p, const struct dline *d, const char *name,
    const struct unit *u)
{
	struct lesson *l = p->l;
	const char *q;

	for (q = name; isalnum((unsigned char)*q) || *q == '_'; q++)
		;
	if (q == name || *q != '\0' || isdigit((unsigned char)*name))
		return (parse_fail(p, d->file, d->line, "%s: write %s: NAME "
		    "[UNIT]: QUESTION", d->kw, d->kw));
	if (expr_name_taken(name))
		return (parse_fail(p, d->file, d->line, "%s: %s is a built-in "
		    "name; pick another", d->kw, name));
	if (lesson_var_find(l, name, strlen(name)) >= 0)
		return (parse_fail(p, d->file, d->line, "%s: %s is already "
		    "used by an earlier line; pick another", d->kw, name));
	l->var = xrealloc(l->var, (size_t)(l->nvars + 1) * sizeof *l->var);
	memset(&l->var[l->nvars], 0, sizeof l->var[l->nvars]);
	l->var[l->nvars].name = xstrdup(name);
	l->var[l->nvars].src = SRC_STUDENT;
	l->var[l->nvars].unit = u != NULL ? u->name : "";
	l->var[l->nvars].dim = dim_of_unit(u);	/* none: unknown */
	l->nvars++;
	return (0);
}

/* predict: NAME [UNIT]: QUESTION and ask: NAME [UNIT]: QUESTION */
static int
dir_question(struct parser *p, const struct dline *d)
{
	char *head, *colon, *name, *unit;
	const struct unit *u = NULL;
	struct item *it;
	int rv;

	if ((colon = strchr(d->arg, ':')) == NULL || colon[1 +
	    strspn(colon + 1, " ")] == '\0')
		return (parse_fail(p, d->file, d->line, "%s: write %s: NAME "
		    "[UNIT]: QUESTION", d->kw, d->kw));
	head = xstrndup(d->arg, (size_t)(colon - d->arg));
	name = head + strspn(head, " ");
	unit = name + strcspn(name, " ");
	if (*unit != '\0') {
		*unit++ = '\0';
		unit += strspn(unit, " ");
		for (colon = unit + strlen(unit); colon > unit &&
		    colon[-1] == ' '; )
			*--colon = '\0';
		if ((u = lesson_unit(unit)) == NULL) {
			rv = parse_fail(p, d->file, d->line, "%s: %s is not a "
			    "unit (one of those set takes, or deg/s, g, deg/g, "
			    "N, deg/s^2, 1/km)", d->kw, unit);
			free(head);
			return (rv);
		}
	}
	colon = strchr(d->arg, ':') + 1;
	colon += strspn(colon, " ");
	if (parse_interp(p, d->file, d->line, colon, 0) != 0 ||
	    dir_new_var(p, d, name, u) != 0) {
		free(head);
		return (-1);
	}
	it = parse_item(p, d->kw[0] == 'p' ? IT_PREDICT : IT_ASK, d->file,
	    d->line);
	it->var = xstrdup(name);
	it->unit = u;
	it->text = xstrdup(colon);
	free(head);
	p->question = dir_step(p)->n - 1;
	p->block = it->kind == IT_ASK ? BLOCK_ASK : BLOCK_PREDICT;
	return (0);
}

/* answer: EXPR within TOL [%] -- the right answer of an ask: */
static int
dir_answer(struct parser *p, const struct dline *d)
{
	struct item *it = dir_question_item(p);
	struct node *n;
	char *text;
	int rel;

	if (it->expr != NULL)
		return (parse_fail(p, d->file, d->line, "answer: one for each "
		    "question"));
	/* Read it as the condition "EXPR == EXPR within TOL" would be. */
	xasprintf(&text, "%s", d->arg);
	if (strstr(text, "within") == NULL) {
		free(text);
		return (parse_fail(p, d->file, d->line, "answer: write "
		    "answer: EXPR within TOL (or within P%%)"));
	}
	n = NULL;
	{
		char *w = strstr(text, "within"), *cond;

		*w = '\0';
		xasprintf(&cond, "0 == %s within %s", text, w + 6);
		n = dir_expr(p, d, cond, 1);
		free(cond);
		while (w > text && w[-1] == ' ')
			*--w = '\0';
	}
	if (n == NULL) {
		free(text);
		return (-1);
	}
	if (n->kind != N_CMP) {
		free(text);
		expr_free(n);
		return (parse_fail(p, d->file, d->line, "answer: write "
		    "answer: EXPR within TOL"));
	}
	if (dir_tolerance(p, d, n) != 0) {
		free(text);
		expr_free(n);
		return (-1);
	}
	if (n->arg[2]->kind == N_NUM && n->arg[2]->num == 0) {
		free(text);
		rel = n->rel;
		expr_free(n);
		return (parse_fail(p, d->file, d->line, "answer: within 0%s "
		    "takes only the exact binary number, which no student "
		    "types: give a tolerance above 0 (within 1%%, within "
		    "0.01)", rel ? "%" : ""));
	}
	if (dir_dims(p, d, it->var, n->arg[1], text) != 0) {
		free(text);
		expr_free(n);
		return (-1);
	}
	free(text);
	it->expr = n->arg[1];
	it->tol = n->arg[2];
	it->rel = n->rel;
	n->arg[1] = n->arg[2] = NULL;
	expr_free(n);
	return (0);
}

/* example: VALUE [UNIT] -- what --check predicts */
static int
dir_example(struct parser *p, const struct dline *d)
{
	struct item *it = dir_question_item(p);
	const struct unit *u = it->unit;
	const char *why;
	char *num, *unit;
	double v;
	int rv = 0;

	num = xstrdup(d->arg);
	unit = num + strcspn(num, " ");
	if (*unit != '\0') {
		*unit++ = '\0';
		unit += strspn(unit, " ");
		u = lesson_unit(unit);
		if (u == NULL || it->unit == NULL || u->dim != it->unit->dim)
			rv = parse_fail(p, d->file, d->line, "example: %s is "
			    "not a unit of the prediction", unit);
	}
	if (rv == 0 && units_number(num, &v, &why) != 0)
		rv = parse_fail(p, d->file, d->line, "example: %s", why);
	if (rv == 0) {
		it->example = u != NULL ? v * u->si : v;
		it->has_example = 1;
	}
	free(num);
	return (rv);
}

/* compare: NAME with EXPR -- a prediction against the simulation */
static int
dir_compare(struct parser *p, const struct dline *d)
{
	const struct lesson *l = p->l;
	struct item *it;
	const char *w;
	size_t len;
	int v;

	len = strcspn(d->arg, " ");
	w = d->arg + len + strspn(d->arg + len, " ");
	v = lesson_var_find(l, d->arg, len);
	if (strncmp(w, "with ", 5) != 0)
		return (parse_fail(p, d->file, d->line, "compare: write "
		    "compare: NAME with EXPR"));
	if (v < 0 || l->var[v].src != SRC_STUDENT)
		return (parse_fail(p, d->file, d->line, "compare: %.*s is not "
		    "the name of an earlier predict: or ask:", (int)len,
		    d->arg));
	it = parse_item(p, IT_COMPARE, d->file, d->line);
	it->var = xstrndup(d->arg, len);
	it->text = xstrdup(w + 5);
	if ((it->expr = dir_expr(p, d, it->text, 0)) == NULL)
		return (-1);
	return (dir_dims(p, d, it->var, it->expr, it->text));
}

/* One "keyword [tags]: rest" line. */
int
dir_parse(struct parser *p, const struct dline *d)
{
	const struct directive *dir = dir_find(d->kw, strlen(d->kw));

	if (!dir->tags && *d->tags != '\0')
		return (parse_fail(p, d->file, d->line, "%s: nothing goes "
		    "between %s and ':'", d->kw, d->kw));
	if (!(dir->in & 1u << p->block)) {
		if (p->block == BLOCK_TASK)
			return (parse_fail(p, d->file, d->line, "after task: "
			    "only hint:, until:, only:, ran: and solution: "
			    "lines, up to the next --- or =="));
		if (dir->in & 1u << BLOCK_TASK)
			return (parse_fail(p, d->file, d->line, "%s: only "
			    "after a task: line%s, in the same step", d->kw,
			    dir->in & 1u << BLOCK_ASK ? " or an ask: line" :
			    ""));
		if (dir->in & 1u << BLOCK_ASK)
			return (parse_fail(p, d->file, d->line, "%s: only "
			    "right after an ask: line", d->kw));
		if (dir->in & 1u << BLOCK_PREDICT)
			return (parse_fail(p, d->file, d->line, "%s: only "
			    "right after a predict: line", d->kw));
		p->block = BLOCK_NONE;	/* a question's lines have ended */
	}
	parse_flush(p);
	if (*d->arg == '\0')
		return (parse_fail(p, d->file, d->line, "%s: is empty", d->kw));
	return (dir->parse(p, d));
}

/* The edit distance of a and b (at most 3: more is "far"). */
static int
near_distance(const char *a, size_t na, const char *b, size_t nb)
{
	int d[16][16];
	size_t i, j;
	int v;

	if (na >= 16 || nb >= 16)
		return (3);
	for (i = 0; i <= na; i++)
		d[i][0] = (int)i;
	for (j = 0; j <= nb; j++)
		d[0][j] = (int)j;
	for (i = 1; i <= na; i++) {
		for (j = 1; j <= nb; j++) {
			v = d[i - 1][j - 1] + (a[i - 1] != b[j - 1]);
			if (d[i - 1][j] + 1 < v)
				v = d[i - 1][j] + 1;
			if (d[i][j - 1] + 1 < v)
				v = d[i][j - 1] + 1;
			if (i > 1 && j > 1 && a[i - 1] == b[j - 2] &&
			    a[i - 2] == b[j - 1] && d[i - 2][j - 2] + 1 < v)
				v = d[i - 2][j - 2] + 1;
			d[i][j] = v;
		}
	}
	return (d[na][nb] < 3 ? d[na][nb] : 3);
}

/*
 * Does line look like a directive that is not one ("expct:", "Expect:",
 * " expect:", "expect(8):")?  Then the nearest directive, else NULL.
 */
const char *
dir_near_miss(const char *line)
{
	const struct directive *dir, *best = NULL;
	const char *w = line + strspn(line, " \t"), *q = w;
	char lower[16];
	size_t len, i;
	int dist, bestd = 3, indent = w != line;

	while (isalpha((unsigned char)*q))
		q++;
	len = (size_t)(q - w);
	if (len == 0 || len >= sizeof lower)
		return (NULL);
	if (*q == '(') {
		q = strchr(q, ')');
		if (q == NULL)
			return (NULL);
		q++;
	} else if (*q == ' ' && isalnum((unsigned char)q[1])) {
		q += 1 + strcspn(q + 1, " :");
	}
	if (*q != ':')
		return (NULL);
	for (i = 0; i < len; i++)
		lower[i] = (char)tolower((unsigned char)w[i]);
	for (dir = directives; dir->name != NULL; dir++) {
		dist = near_distance(lower, len, dir->name, strlen(dir->name));
		if (dist == 0 && (indent || strncmp(w, dir->name, len) != 0 ||
		    w[len] == '('))
			return (dir->name);	/* case, indent, no space */
		if (dist < bestd && (dist == 1 && len >= 4))
			bestd = dist, best = dir;
	}
	return (best != NULL ? best->name : NULL);
}

/* Is line "keyword [tags]: rest"?  Fill d's three parts if so. */
int
dir_split(char *line, struct dline *d)
{
	const struct directive *dir;
	char *colon, *q, *e;

	for (q = line; islower((unsigned char)*q); q++)
		;
	if (q == line || (*q != ':' && *q != ' '))
		return (0);
	if ((dir = dir_find(line, (size_t)(q - line))) == NULL ||
	    (*q == ' ' && !dir->tags) || (colon = strchr(q, ':')) == NULL)
		return (0);
	d->kw = line;
	*colon = '\0';
	if (*q == ' ')
		*q++ = '\0';
	else
		*q = '\0';
	while (*q == ' ')
		q++;
	for (e = q + strlen(q); e > q && e[-1] == ' '; e--)
		*--e = '\0';
	d->tags = q;
	for (q = colon + 1; *q == ' ' || *q == '\t'; q++)
		;
	d->arg = q;
	return (1);
}
