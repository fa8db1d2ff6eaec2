/*
 * lesson-parse.c -- reading a lesson file (and the files it includes)
 * into steps of items.
 *
 * A lesson file is read line by line.  A line is one of: a comment
 * ("# ..."), a blank line (ends a paragraph), a heading ("== Title"), a
 * pause ("---"), a command ("> set u 25"), a directive ("keyword: ..."),
 * or narration (anything else).  Headings and pauses separate steps.
 * Narration indented by four spaces is a display line (an equation):
 * it keeps a line of its own and its indent.
 * lesson-dir.c reads the directives.  Errors are "FILE:LINE: message".
 */


#include "config.h"

#include <sys/stat.h>

#include <errno.h>
#include <limits.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "lesson-int.h"
#include "lesson-parse.h"
#include "tui/fmt.h"
#include "tui/lab/sha256.h"
#include "tui/statefile.h"
#include "tui/util.h"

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
int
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
struct item *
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
void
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
	p->block = BLOCK_NONE;
}

/*
 * Check the {EXPR} parts of a command line (command set) or of a text
 * the student reads, with the names known so far.
 */
int
parse_interp(struct parser *p, const char *file, int line, const char *text,
    int command)
{
	char *why;

	if (text_interp(p->l, NULL, text, command, NULL, &why) == 0)
		return (0);
	parse_fail(p, file, line, "%s", why);
	free(why);
	return (-1);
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
	if (p->block == BLOCK_TASK)
		return (parse_fail(p, path, lineno, "after task: only hint:, "
		    "until:, only:, ran: and solution: lines, up to the next "
		    "--- or =="));
	p->block = BLOCK_NONE;
	if (*line == '\0')
		return (parse_fail(p, path, lineno, "'>' without a command"));
	parse_flush(p);
	if (parse_interp(p, path, lineno, line, 1) != 0)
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
	const char *near;
	struct dline d;
	char *tmp;
	int rv, shown;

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
	d.file = path;
	d.line = lineno;
	d.top = top;
	if (dir_split(line, &d)) {
		rv = dir_parse(p, &d);
		if (rv == 0 && strcmp(d.kw, "task") == 0)
			*task = &l->step[l->nsteps - 1].item[
			    l->step[l->nsteps - 1].n - 1];
		return (rv);
	}
	if ((near = dir_near_miss(line)) != NULL)
		return (parse_fail(p, path, lineno, "%.*s: is not a directive "
		    "(the nearest is %s:, written in lower case at the start "
		    "of the line, with a space before its (N))",
		    (int)strcspn(line + strspn(line, " \t"), ":"),
		    line + strspn(line, " \t"), near));
	shown = strncmp(line, "    ", 4) == 0;
	line += strspn(line, " \t");
	if (parse_interp(p, path, lineno, line, 0) != 0)
		return (-1);
	if (last != NULL) {
		/* A line right under task: continues it. */
		parse_join(&last->text, line);
		*task = last;
		return (0);
	}
	if (p->block == BLOCK_TASK)
		return (parse_fail(p, path, lineno, "after task: only hint:, "
		    "until:, only:, ran: and solution: lines, up to the next "
		    "--- or =="));
	p->block = BLOCK_NONE;
	if (p->para == NULL) {
		if (shown)
			xasprintf(&p->para, "    %s", line);
		else
			p->para = xstrdup(line);
		p->para_file = path;
		p->para_line = lineno;
	} else if (shown || p->para_shown) {
		/* A display line stands on a line of its own. */
		xasprintf(&tmp, "%s\n%s%s", p->para, shown ? "    " : "", line);
		free(p->para);
		p->para = tmp;
	} else
		parse_join(&p->para, line);
	p->para_shown = shown;
	return (0);
}

/* Read one file (the lesson or an include) into the parser. */
int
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
		buf_add(&p->text, buf, len);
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

/* Build the text of each step as written, and check each task. */
static int
parse_finish(struct parser *p, const char *path)
{
	struct lesson *l = p->l;
	struct step *st;
	struct item *it, *task;
	int i, j, nuntil, nsol, prev;

	if (l->title == NULL)
		return (parse_fail(p, path, 1, "no title: line (a lesson "
		    "starts with title: WHAT IT TEACHES)"));
	if (l->nsteps == 0)
		return (parse_fail(p, path, 1, "the lesson has no steps"));
	for (i = 0; i < l->nsteps; i++) {
		st = &l->step[i];
		st->text = xstrdup("");
		prev = -1;
		nuntil = nsol = 0;
		for (j = 0; j < st->n; j++) {
			it = &st->item[j];
			if (it->kind == IT_ASK && it->expr == NULL)
				return (parse_fail(p, it->file, it->line,
				    "ask: needs an answer: line (answer: EXPR "
				    "within TOL)"));
			nuntil += it->kind == IT_UNTIL;
			nsol += it->kind == IT_SOLUTION;
			text_add(&st->text, &prev, it, text_piece(it, it->text));
		}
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
			expr_free(st->item[j].tol);
			free(st->item[j].hint);
			free(st->item[j].solution);
			free(st->item[j].only);
			free(st->item[j].ran);
		}
		free(st->item);
		free(st->heading);
		free(st->text);
		free(st->shown);
		free(st->explain);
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
	free(l->root);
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
	char *dir, *slash, hex[SHA256_HEX + 1];

	memset(&p, 0, sizeof p);
	l = xcalloc(1, sizeof *l);
	l->name = xstrdup(name);
	l->path = xstrdup(path);
	/* What it includes and loads must lie in its directory. */
	dir = xstrdup(path);
	if ((slash = strrchr(dir, '/')) != NULL)
		*slash = '\0';
	l->root = realpath(slash != NULL ? (*dir != '\0' ? dir : "/") : ".",
	    NULL);
	free(dir);
	if (l->root == NULL) {
		xasprintf(cause, "%s: %s", path, strerror(errno));
		lesson_free(l);
		return (NULL);
	}
	p.l = l;
	p.s = s;
	if (parse_file(&p, path, NULL, 0) != 0 || parse_finish(&p, path) != 0) {
		*cause = p.cause;
		free(p.para);
		free(p.heading);
		free(p.text.p);
		lesson_free(l);
		return (NULL);
	}
	free(p.heading);
	/* Its content, the included files in with it, as its record knows it. */
	sha256_hex(p.text.p != NULL ? p.text.p : "", p.text.len, hex);
	memcpy(l->sha, hex, PROGRESS_SHA_LEN);
	l->sha[PROGRESS_SHA_LEN] = '\0';
	free(p.text.p);
	return (l);
}

