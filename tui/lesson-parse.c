/*
 * lesson-parse.c -- reading a lesson file (and the files it includes)
 * into steps of items.
 *
 * A lesson file is read line by line.  A line is one of: a comment
 * ("# ..."), a blank line (ends a paragraph), a heading ("== Title"), a
 * pause ("---"), a command ("> set u 25"), a directive ("keyword: ..."),
 * or narration (anything else).  Headings and pauses separate steps.
 * The directives are title, include, let, expect, figure, table, task,
 * hint, until and solution.  Errors are "FILE:LINE: message".
 */

#include "config.h"

#include <sys/stat.h>

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fmt.h"
#include "lesson-int.h"
#include "policy.h"
#include "statefile.h"
#include "util.h"

#define LESSON_DEPTH	8	/* deepest include nesting */

/* The parser's state while reading one lesson and its includes. */
struct parser {
	struct lesson	*l;
	const struct session *s;	/* restricted mode limits includes */
	char		*heading;	/* heading in force */
	int		 newstep;	/* the next item starts a step */
	char		*para;		/* paragraph being collected */
	const char	*para_file;
	int		 para_line;
	int		 intask;	/* after task: in this step */
	char		*stack[LESSON_DEPTH + 1];	/* real paths being read */
	int		 depth;
	char		*cause;
};


static const char *const directives[] = {
	"title", "include", "let", "expect", "figure", "table", "task",
	"hint", "until", "solution", NULL
};

/* Record the file name for items; the lesson owns the copy. */
static const char *
lesson_file(struct lesson *l, const char *path)
{
	int i;

	for (i = 0; i < l->nfiles; i++) {
		if (strcmp(l->file[i], path) == 0)
			return (l->file[i]);
	}
	l->file = xrealloc(l->file, (size_t)(l->nfiles + 1) * sizeof *l->file);
	l->file[l->nfiles] = xstrdup(path);
	return (l->file[l->nfiles++]);
}

/* Fail the parse with "FILE:LINE: message". */
static int
parse_fail(struct parser *p, const char *file, int line, const char *fmt,
    ...) __attribute__((format(printf, 4, 5)));
static int
parse_fail(struct parser *p, const char *file, int line, const char *fmt,
    ...)
{
	va_list ap;
	char *msg;

	if (p->cause != NULL)
		return (-1);
	va_start(ap, fmt);
	xvasprintf(&msg, fmt, ap);
	va_end(ap);
	xasprintf(&p->cause, "%s:%d: %s", file, line, msg);
	free(msg);
	return (-1);
}

/* Append an item to the current step, starting a step if needed. */
static struct item *
parse_item(struct parser *p, enum item_kind kind, const char *file, int line)
{
	struct lesson *l = p->l;
	struct step *st;
	struct item *it;

	if (p->newstep || l->nsteps == 0) {
		if (l->nsteps == l->cap) {
			l->cap = l->cap == 0 ? 8 : l->cap * 2;
			l->step = xrealloc(l->step, (size_t)l->cap *
			    sizeof *l->step);
		}
		st = &l->step[l->nsteps++];
		memset(st, 0, sizeof *st);
		st->heading = xstrdup(p->heading != NULL ? p->heading : "");
		st->task = -1;
		p->newstep = 0;
	}
	st = &l->step[l->nsteps - 1];
	if (st->n == st->cap) {
		st->cap = st->cap == 0 ? 8 : st->cap * 2;
		st->item = xrealloc(st->item, (size_t)st->cap * sizeof *st->item);
	}
	it = &st->item[st->n++];
	memset(it, 0, sizeof *it);
	it->kind = kind;
	it->file = lesson_file(l, file);
	it->line = line;
	return (it);
}

/* End the paragraph being collected, if any. */
static void
parse_flush(struct parser *p)
{
	struct item *it;

	if (p->para == NULL)
		return;
	it = parse_item(p, IT_TEXT, p->para_file, p->para_line);
	it->text = p->para;
	p->para = NULL;
}

/* End a step: a heading or a pause follows. */
static void
parse_break(struct parser *p)
{
	parse_flush(p);
	p->newstep = 1;
	p->intask = 0;
}

/* Check the {EXPR} parts of a command line. */
static int
parse_interp(struct parser *p, const char *file, int line, const char *text)
{
	const char *q = text, *end;
	struct node *n;
	char *inner, *why;

	while ((q = strchr(q, '{')) != NULL) {
		if ((end = strchr(q, '}')) == NULL)
			return (parse_fail(p, file, line, "'{' without '}'"));
		inner = xstrndup(q + 1, (size_t)(end - q - 1));
		n = expr_parse(p->l, inner, 0, &why);
		free(inner);
		if (n == NULL) {
			parse_fail(p, file, line, "in {...}: %s", why);
			free(why);
			return (-1);
		}
		expr_free(n);
		q = end + 1;
	}
	return (0);
}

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

static int	parse_file(struct parser *, const char *, const char *, int);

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
	if (policy_check_read(p->s, path, &why) != 0) {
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

/* One "keyword [tags]: rest" line. */
static int
parse_directive(struct parser *p, const char *file, int line, int top,
    const char *kw, const char *tags, const char *arg)
{
	struct lesson *l = p->l;
	struct step *st;
	struct item *it;
	char *why;
	int cond;

	if (strcmp(kw, "expect") != 0 && strcmp(kw, "figure") != 0 &&
	    strcmp(kw, "table") != 0 && *tags != '\0')
		return (parse_fail(p, file, line, "%s: nothing goes between "
		    "%s and ':'", kw, kw));
	if (strcmp(kw, "title") == 0) {
		parse_flush(p);
		if (!top)
			return (parse_fail(p, file, line, "title: belongs in "
			    "the lesson itself, not in an included file"));
		if (l->title != NULL)
			return (parse_fail(p, file, line, "title: given twice"));
		if (*arg == '\0')
			return (parse_fail(p, file, line, "title: is empty"));
		l->title = xstrdup(arg);
		return (0);
	}
	if (strcmp(kw, "include") == 0) {
		parse_flush(p);
		return (parse_include(p, file, line, arg));
	}
	if (strcmp(kw, "hint") == 0 || strcmp(kw, "until") == 0 ||
	    strcmp(kw, "solution") == 0) {
		parse_flush(p);
		if (!p->intask)
			return (parse_fail(p, file, line, "%s: only after a "
			    "task: line, in the same step", kw));
	} else if (p->intask)
		return (parse_fail(p, file, line, "after task: only hint:, "
		    "until: and solution: lines, up to the next --- or =="));
	parse_flush(p);
	if (*arg == '\0')
		return (parse_fail(p, file, line, "%s: is empty", kw));
	if (strcmp(kw, "let") == 0) {
		it = parse_item(p, IT_LET, file, line);
		return (parse_let(p, it, arg));
	}
	if (strcmp(kw, "figure") == 0 || strcmp(kw, "table") == 0) {
		if (*tags == '\0' || strchr(tags, ' ') != NULL)
			return (parse_fail(p, file, line, "%s: write %s ID: "
			    "CAPTION, as in %s", kw, kw, kw[0] == 'f' ?
			    "figure 8a: Yaw-rate response times" :
			    "table 1: Parameters"));
		it = parse_item(p, IT_FIGURE, file, line);
		xasprintf(&it->tags, "%s %s", kw[0] == 'f' ? "Figure" :
		    "Table", tags);
		it->text = xstrdup(arg);
		return (0);
	}
	if (strcmp(kw, "task") == 0) {
		it = parse_item(p, IT_TASK, file, line);
		it->text = xstrdup(arg);
		st = &l->step[l->nsteps - 1];
		st->task = st->n - 1;
		p->intask = 1;
		return (0);
	}
	if (strcmp(kw, "hint") == 0) {
		it = parse_item(p, IT_HINT, file, line);
		it->text = xstrdup(arg);
		return (0);
	}
	if (strcmp(kw, "solution") == 0) {
		if (parse_interp(p, file, line, arg) != 0)
			return (-1);
		it = parse_item(p, IT_SOLUTION, file, line);
		it->text = xstrdup(arg);
		return (0);
	}
	/* expect and until: conditions. */
	cond = 1;
	if (strcmp(kw, "expect") == 0 && parse_tags(p, file, line, tags) != 0)
		return (-1);
	it = parse_item(p, kw[0] == 'e' ? IT_EXPECT : IT_UNTIL, file, line);
	it->tags = xstrdup(tags);
	it->text = xstrdup(arg);
	if ((it->expr = expr_parse(l, arg, cond, &why)) == NULL) {
		parse_fail(p, file, line, "%s: %s", kw, why);
		free(why);
		return (-1);
	}
	return (0);
}

/* Is line "keyword [tags]: rest"?  Fill the three parts if so. */
static int
parse_is_directive(char *line, char **kw, char **tags, char **arg)
{
	char *colon, *q, *e;
	int i;

	for (q = line; islower((unsigned char)*q); q++)
		;
	if (q == line || (*q != ':' && *q != ' '))
		return (0);
	for (i = 0; directives[i] != NULL; i++) {
		if (strlen(directives[i]) == (size_t)(q - line) &&
		    strncmp(directives[i], line, (size_t)(q - line)) == 0)
			break;
	}
	if (directives[i] == NULL || (colon = strchr(q, ':')) == NULL)
		return (0);
	*kw = line;
	*colon = '\0';
	if (*q == ' ')
		*q++ = '\0';
	else
		*q = '\0';
	while (*q == ' ')
		q++;
	for (e = q + strlen(q); e > q && e[-1] == ' '; e--)
		*--e = '\0';
	*tags = q;
	for (q = colon + 1; *q == ' ' || *q == '\t'; q++)
		;
	*arg = q;
	return (1);
}

/* Open path for the parser, refusing an include of itself; NULL on error. */
static FILE *
parse_open(struct parser *p, const char *path, const char *from,
    int fromline)
{
	char real[PATH_MAX], *why = NULL;
	struct stat sb;
	FILE *f = NULL;
	int i, fd;

	if ((fd = statefile_open_read(path, &sb, &why)) == -1 ||
	    (f = fdopen(fd, "r")) == NULL || realpath(path, real) == NULL) {
		if (fd != -1 && f == NULL)
			close(fd);
		if (f != NULL)
			fclose(f);
		if (why == NULL)
			why = xstrdup(strerror(errno));
		if (from != NULL)
			parse_fail(p, from, fromline, "include: %s", why);
		else if (p->cause == NULL)
			p->cause = xstrdup(why);
		free(why);
		return (NULL);
	}
	for (i = 0; i < p->depth; i++) {
		if (strcmp(p->stack[i], real) == 0) {
			fclose(f);
			parse_fail(p, from, fromline, "include: %s includes "
			    "itself (through %d file%s)", path, p->depth - i,
			    p->depth - i == 1 ? "" : "s");
			return (NULL);
		}
	}
	p->stack[p->depth++] = xstrdup(real);
	return (f);
}

/* Join line to *text with a space (a paragraph or a task goes on). */
static void
parse_join(char **text, const char *line)
{
	char *tmp;

	xasprintf(&tmp, "%s %s", *text, line);
	free(*text);
	*text = tmp;
}

/* A heading line "== Title ==": start a step under it. */
static int
parse_heading(struct parser *p, const char *path, int lineno, char *line)
{
	size_t len;

	parse_break(p);
	line += strspn(line, "= ");
	len = strlen(line);
	while (len > 0 && (line[len - 1] == '=' || line[len - 1] == ' '))
		line[--len] = '\0';
	if (*line == '\0')
		return (parse_fail(p, path, lineno, "a heading needs a title: "
		    "== Title"));
	free(p->heading);
	p->heading = xstrdup(line);
	return (0);
}

/* A command line "> command". */
static int
parse_command(struct parser *p, const char *path, int lineno, char *line)
{
	struct item *it;

	line += 1 + strspn(line + 1, " \t");
	if (p->intask)
		return (parse_fail(p, path, lineno, "after task: only hint:, "
		    "until: and solution: lines, up to the next --- or =="));
	if (*line == '\0')
		return (parse_fail(p, path, lineno, "'>' without a command"));
	parse_flush(p);
	if (parse_interp(p, path, lineno, line) != 0)
		return (-1);
	it = parse_item(p, IT_CMD, path, lineno);
	it->text = xstrdup(line);
	return (0);
}

/*
 * One line of a file, its end blanks cut.  *task is the task item that a
 * line of narration right under it continues, or NULL.
 */
static int
parse_line(struct parser *p, const char *path, int lineno, int top,
    char *line, struct item **task)
{
	struct lesson *l = p->l;
	struct item *last = *task;
	char *kw, *tags, *arg;
	int rv;

	*task = NULL;
	if (*line == '#')
		return (0);
	if (*line == '\0') {
		parse_flush(p);
		return (0);
	}
	if (strspn(line, "-") >= 3 && line[strspn(line, "-")] == '\0') {
		parse_break(p);
		return (0);
	}
	if (strncmp(line, "==", 2) == 0)
		return (parse_heading(p, path, lineno, line));
	if (*line == '>')
		return (parse_command(p, path, lineno, line));
	if (parse_is_directive(line, &kw, &tags, &arg)) {
		rv = parse_directive(p, path, lineno, top, kw, tags, arg);
		if (rv == 0 && strcmp(kw, "task") == 0)
			*task = &l->step[l->nsteps - 1].item[
			    l->step[l->nsteps - 1].n - 1];
		return (rv);
	}
	line += strspn(line, " \t");
	if (last != NULL) {
		/* A line right under task: continues it. */
		parse_join(&last->text, line);
		*task = last;
		return (0);
	}
	if (p->intask)
		return (parse_fail(p, path, lineno, "after task: only hint:, "
		    "until: and solution: lines, up to the next --- or =="));
	if (p->para == NULL) {
		p->para = xstrdup(line);
		p->para_file = path;
		p->para_line = lineno;
	} else
		parse_join(&p->para, line);
	return (0);
}

/* Read one file (the lesson or an include) into the parser. */
static int
parse_file(struct parser *p, const char *path, const char *from,
    int fromline)
{
	char *buf = NULL, *why = NULL;
	struct item *task = NULL;
	size_t cap = 0, len;
	ssize_t n;
	int lineno = 0, rv = 0, top = p->depth == 0;
	FILE *f;

	if ((f = parse_open(p, path, from, fromline)) == NULL)
		return (-1);
	path = lesson_file(p->l, path);
	while (rv == 0 && (n = getline(&buf, &cap, f)) != -1) {
		lineno++;
		len = (size_t)n;
		while (len > 0 && (buf[len - 1] == '\n' ||
		    buf[len - 1] == '\r' || buf[len - 1] == ' ' ||
		    buf[len - 1] == '\t'))
			buf[--len] = '\0';
		if (fmt_check_text(buf, len, &why) != 0) {
			rv = parse_fail(p, path, lineno, "%s", why);
			free(why);
			break;
		}
		rv = parse_line(p, path, lineno, top, buf, &task);
	}
	if (rv == 0 && ferror(f))
		rv = parse_fail(p, path, lineno, "read error");
	fclose(f);
	free(buf);
	if (rv == 0)
		parse_flush(p);
	free(p->stack[--p->depth]);
	return (rv);
}

/* Build the narration text of each step, and check each task. */
static int
parse_finish(struct parser *p, const char *path)
{
	struct lesson *l = p->l;
	struct step *st;
	struct item *it, *task;
	char *t, *piece, *tmp;
	int i, j, nuntil, nsol, prev;

	if (l->title == NULL)
		return (parse_fail(p, path, 1, "no title: line (a lesson "
		    "starts with title: WHAT IT TEACHES)"));
	if (l->nsteps == 0)
		return (parse_fail(p, path, 1, "the lesson has no steps"));
	for (i = 0; i < l->nsteps; i++) {
		st = &l->step[i];
		t = xstrdup("");
		prev = -1;
		nuntil = nsol = 0;
		for (j = 0; j < st->n; j++) {
			it = &st->item[j];
			piece = NULL;
			switch (it->kind) {
			case IT_TEXT:
				piece = xstrdup(it->text);
				break;
			case IT_CMD:
				xasprintf(&piece, "> %s", it->text);
				break;
			case IT_FIGURE:
				xasprintf(&piece, "%s: %s", it->tags, it->text);
				break;
			case IT_TASK:
				xasprintf(&piece, "Task: %s", it->text);
				break;
			case IT_HINT:
				xasprintf(&piece, "Hint: %s", it->text);
				break;
			case IT_UNTIL:
				nuntil++;
				break;
			case IT_SOLUTION:
				nsol++;
				break;
			default:
				break;
			}
			if (piece == NULL)
				continue;
			xasprintf(&tmp, "%s%s%s", t, *t == '\0' ? "" :
			    (prev == IT_CMD && it->kind == IT_CMD) ? "\n" :
			    "\n\n", piece);
			free(t);
			free(piece);
			t = tmp;
			prev = (int)it->kind;
		}
		st->text = t;
		if (st->task >= 0 && (nuntil == 0 || nsol == 0)) {
			task = &st->item[st->task];
			return (parse_fail(p, task->file, task->line,
			    "task: needs an until: line (what counts as done) "
			    "and a solution: line (a way to do it, played by "
			    "--check)"));
		}
	}
	return (0);
}

void
lesson_free(struct lesson *l)
{
	struct step *st;
	int i, j;

	if (l == NULL)
		return;
	for (i = 0; i < l->nsteps; i++) {
		st = &l->step[i];
		for (j = 0; j < st->n; j++) {
			free(st->item[j].text);
			free(st->item[j].tags);
			free(st->item[j].var);
			expr_free(st->item[j].expr);
		}
		free(st->item);
		free(st->heading);
		free(st->text);
	}
	free(l->step);
	for (i = 0; i < l->nfiles; i++)
		free(l->file[i]);
	free(l->file);
	for (i = 0; i < l->nvars; i++)
		free(l->var[i].name);
	free(l->var);
	free(l->name);
	free(l->path);
	free(l->title);
	free(l->error);
	free(l);
}

struct lesson *
lesson_parse(const struct session *s, const char *path, const char *name,
    char **cause)
{
	struct parser p;
	struct lesson *l;

	memset(&p, 0, sizeof p);
	l = xcalloc(1, sizeof *l);
	l->name = xstrdup(name);
	l->path = xstrdup(path);
	p.l = l;
	p.s = s;
	if (parse_file(&p, path, NULL, 0) != 0 || parse_finish(&p, path) != 0) {
		*cause = p.cause;
		free(p.para);
		free(p.heading);
		lesson_free(l);
		return (NULL);
	}
	free(p.heading);
	return (l);
}

