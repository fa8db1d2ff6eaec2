/*
 * view-narr.c -- the narration pane of a lesson played on the screen:
 * the lesson's title and place, the current step's narration wrapped to
 * the pane (with a note when it does not all fit, and the whole of it
 * in a pop-up on t), and what running the step's commands and checks
 * gave.
 */

#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tui/util.h"
#include "view.h"

/* The length in bytes of the UTF-8 character at s. */
static size_t
narr_charlen(const char *s)
{
	size_t len = 1;

	if ((unsigned char)*s >= 0xc0)
		while (len < 4 && ((unsigned char)s[len] & 0xc0) == 0x80)
			len++;
	return (len);
}

/* Bytes of s that fit in w cells, broken at a blank if possible. */
static size_t
narr_fit(const char *s, int w)
{
	size_t i, brk, len;
	char one[8];
	int used, cw;

	used = 0;
	brk = 0;
	for (i = 0; s[i] != '\0'; i += len) {
		len = narr_charlen(s + i);
		memcpy(one, s + i, len);
		one[len] = '\0';
		cw = crt_width(one);
		if (used + cw > w)
			break;
		used += cw;
		if (s[i] == ' ')
			brk = i;
	}
	if (s[i] == '\0' || brk == 0)
		return (i > 0 ? i : narr_charlen(s));
	return (brk);
}

/* What a line of the narration is, which decides what gives way first. */
enum narr_kind {
	NARR_BLANK,	/* between paragraphs: the first to go */
	NARR_TEXT,	/* the narration and its commands */
	NARR_ASK,	/* a question or a prediction */
	NARR_NOTE,	/* what a check or a comparison found */
	NARR_TASK,	/* the task, kept whole at the bottom */
	NARR_HINT,	/* its hint: kept too, until the task is done */
	NARR_END	/* "Task done" and the step's result */
};

/* One wrapped line of the narration, and how it is drawn. */
struct narr_line {
	char *text;	/* NULL: a blank line */
	attr_t attr;
	enum narr_kind kind;
	int pin;	/* shown whatever else must go */
};

/* The lines of the narration, growing. */
struct narr {
	struct narr_line *v;
	int n;
};

/* Add a line (text allocated, or NULL for a blank one). */
static void
narr_add(struct narr *nr, char *text, attr_t attr, enum narr_kind kind)
{
	nr->v = xrealloc(nr->v, (size_t)(nr->n + 1) * sizeof *nr->v);
	nr->v[nr->n].text = text;
	nr->v[nr->n].attr = attr;
	nr->v[nr->n].kind = text != NULL ? kind : NARR_BLANK;
	nr->v[nr->n].pin = kind >= NARR_TASK;
	nr->n++;
}

/* Move the lines of from to the end of nr; from is left empty. */
static void
narr_take(struct narr *nr, struct narr *from)
{
	int i;

	for (i = 0; i < from->n; i++) {
		narr_add(nr, from->v[i].text, from->v[i].attr,
		    from->v[i].kind);
		nr->v[nr->n - 1].pin = from->v[i].pin;
	}
	from->n = 0;
}

/* The kind and attribute of a paragraph: commands and tasks stand out. */
static enum narr_kind
narr_kind(const char *para, attr_t *attr)
{
	if (strncmp(para, "Task:", 5) == 0 || strncmp(para, "Hint:", 5) == 0) {
		*attr = crt_attr(CRT_CHOSEN);
		return (*para == 'T' ? NARR_TASK : NARR_HINT);
	}
	*attr = crt_attr(strncmp(para, "> ", 2) == 0 ? CRT_LABEL : CRT_NORMAL);
	return (strncmp(para, "Question", 8) == 0 ||
	    strncmp(para, "Predict", 7) == 0 ? NARR_ASK : NARR_TEXT);
}

/*
 * The paragraph at *p (one line of text), its commands folded: a run of
 * "> command" lines becomes one "> a; b; c", so that the setting up of
 * an experiment takes a row, not one a command.  Allocated; *p moves on.
 */
static char *
narr_para(const char **p)
{
	const char *end;
	struct buf b = { NULL, 0, 0 };
	size_t len;

	do {
		end = strchr(*p, '\n');
		len = end != NULL ? (size_t)(end - *p) : strlen(*p);
		if (b.len > 0) {
			buf_adds(&b, "; ");
			*p += 2;	/* the "> " of the next command */
			len -= 2;
		}
		buf_add(&b, *p, len);
		*p += len + (end != NULL);
	} while (end != NULL && strncmp(b.p, "> ", 2) == 0 &&
	    strncmp(*p, "> ", 2) == 0);
	if (b.p == NULL)
		return (xstrdup(""));
	return (b.p);
}

/*
 * Wrap the step's text to w cells into nr: one line per piece of a
 * paragraph, a blank line for each empty one.  Lines of the task and its
 * hint are marked, so that they can be kept; a done task's hint goes.
 */
static void
narr_wrap(struct narr *nr, const char *text, int w, int done)
{
	const char *p, *q;
	char *para;
	size_t len;
	attr_t attr;
	enum narr_kind kind;

	for (p = text; *p != '\0';) {
		para = narr_para(&p);
		kind = narr_kind(para, &attr);
		if (*para == '\0')
			narr_add(nr, NULL, attr, NARR_BLANK);
		for (q = para; *q != '\0' && !(done && kind == NARR_HINT);) {
			len = narr_fit(q, w);
			narr_add(nr, xstrndup(q, len), attr, kind);
			for (q += len; *q == ' '; q++)
				;
		}
		free(para);
	}
	while (nr->n > 0 && nr->v[nr->n - 1].kind == NARR_BLANK)
		free(nr->v[--nr->n].text);	/* none at the end */
}

/* Is the line at p what a compare: said, the prediction beside the model? */
static int
narr_is_compare(const char *p)
{
	return (strncmp(p, "You predicted ", 14) == 0 ||
	    strncmp(p, "The simulation gives ", 21) == 0);
}

/* Is the line from p to end a row of numbers (of a table)? */
static int
narr_is_row(const char *p, const char *end)
{
	char *q;
	int n = 0;

	for (;;) {
		while (p < end && *p == ' ')
			p++;
		if (p >= end)
			return (n >= 2);
		if (*p == '-' && (p + 1 >= end || p[1] == ' ')) {
			p++;	/* a value that is missing */
			n++;
			continue;
		}
		strtod(p, &q);
		if (q == p || (q < end && *q != ' '))
			return (0);
		p = q;
		n++;
	}
}

char *
view_narr_cut_tables(const char *text)
{
	struct buf b = { NULL, 0, 0 };
	const char *p, *end, *run[512];
	int n, i, k, keep;

	buf_adds(&b, "");
	for (p = text; *p != '\0'; ) {
		/* A run of rows: keep VIEW_TABLE_ROWS, evenly spaced. */
		for (n = 0; *p != '\0' && n < 512; n++, p = end) {
			end = p + strcspn(p, "\n");
			if (!narr_is_row(p, end))
				break;
			run[n] = p;
			end += *end == '\n';
		}
		keep = n > VIEW_TABLE_ROWS + 2 ? VIEW_TABLE_ROWS : n;
		for (i = 0; i < keep; i++) {
			k = keep == n ? i : (int)((double)i * (n - 1) /
			    (keep - 1) + 0.5);
			end = run[k] + strcspn(run[k], "\n");
			buf_add(&b, run[k], (size_t)(end - run[k]));
			buf_adds(&b, "\n");
		}
		if (keep < n)
			buf_printf(&b, "(%d of its %d rows: f shows them all)\n",
			    keep, n);
		if (n > 0)
			continue;
		end = p + strcspn(p, "\n");
		end += *end == '\n';
		buf_add(&b, p, (size_t)(end - p));
		p = end;
	}
	return (b.p);
}

char *
view_narr_answer(const char *text, const char *explain)
{
	struct buf b = { NULL, 0, 0 };
	const char *p, *end;
	char *cut;
	int any = 0, paras, skip;

	buf_adds(&b, "");
	for (p = text; *p != '\0'; p = end) {
		end = p + strcspn(p, "\n");
		end += *end == '\n';
		if (narr_is_compare(p)) {
			buf_add(&b, p, (size_t)(end - p));
			any = 1;
		}
	}
	if (any && b.p[b.len - 1] != '\n')
		buf_adds(&b, "\n");
	if (explain != NULL)
		buf_printf(&b, "%s%s\n", any ? "\n" : "", explain);
	if (any || explain != NULL)
		buf_adds(&b, "\n");
	/* Its paragraphs, each ended by a blank line, follow the comparison. */
	for (p = explain, paras = explain != NULL; p != NULL &&
	    (p = strstr(p, "\n\n")) != NULL; p += 2)
		paras++;
	cut = view_narr_cut_tables(text);
	for (p = cut, skip = 0; *p != '\0'; p = end) {
		end = p + strcspn(p, "\n");
		end += *end == '\n';
		if (skip > 0) {
			skip -= *p == '\n';
			continue;
		}
		if (narr_is_compare(p))
			skip = *end == '\n' ? paras + 1 : 0;
		else
			buf_add(&b, p, (size_t)(end - p));
	}
	free(cut);
	return (b.p);
}

/*
 * What the step's checks and comparisons found, from its transcript, as
 * one line each: "You predicted ...; the simulation gives ..." first,
 * for it is what the student waited for, then "ok: ..." and "FAILED: ..."
 * in order.  A check that passed drops its "(difference ..., allowed
 * ...)"; one that failed keeps it, less the file and line, which f shows.
 */
static void
narr_notes(struct narr *nr, const char *output)
{
	const char *p, *end, *cut;
	char *one;
	int pass;
	size_t len;

	for (pass = 0; pass < 2 && output != NULL; pass++) {
		for (p = output; *p != '\0'; p = end + (*end != '\0')) {
			end = p + strcspn(p, "\n");
			len = (size_t)(end - p);
			if (narr_is_compare(p)) {
				if (pass == 0) {
					narr_add(nr, xstrndup(p, len),
					    crt_attr(CRT_HEAD), NARR_NOTE);
					nr->v[nr->n - 1].pin = 1;
				}
				continue;
			}
			if (pass == 0)
				continue;
			while (*p == ' ')
				p++;
			len = (size_t)(end - p);
			if (strncmp(p, "ok: ", 4) == 0) {
				if ((cut = strstr(p, " (difference ")) == NULL)
					cut = strstr(p, " (the same)");
				if (cut != NULL && cut < end)
					len = (size_t)(cut - p);
				narr_add(nr, xstrndup(p, len),
				    crt_attr(CRT_NORMAL), NARR_NOTE);
			} else if (strncmp(p, "FAILED at ", 10) == 0 &&
			    (cut = strstr(p + 10, ": ")) != NULL && cut < end) {
				/* "FAILED at FILE:LINE: what it found" */
				xasprintf(&one, "FAILED: %.*s", (int)(end - cut - 2),
				    cut + 2);
				narr_add(nr, one, crt_attr(CRT_ERROR), NARR_NOTE);
			} else if (strncmp(p, "FAILED: ", 8) == 0 ||
			    strncmp(p, "not yet: ", 9) == 0) {
				/* what a check found, said without its source */
				narr_add(nr, xstrndup(p, len),
				    crt_attr(CRT_ERROR), NARR_NOTE);
			}
		}
	}
}

/* Draw line l of the narration on row y. */
static void
narr_put(WINDOW *win, const struct narr_line *l, int y, int w)
{
	if (l->text == NULL)
		return;
	wattrset(win, l->attr);
	wmove(win, y, 2);
	scr_addfit(win, l->text, w);
}

/*
 * Draw the narration's lines in rows y to ymax - 1.  When they do not
 * all fit, the blank lines go first; then the results of the checks
 * that do not fit, with a note that f shows them; then the end of the
 * text (its start, once the step has waited for an answer: that part
 * has been read), with a note that t shows the whole step.  What the student must
 * see is pinned: the task and its hint, the question waiting for an
 * answer, the comparison with a prediction and how the step went.
 */
static void
narr_draw_lines(WINDOW *win, const struct narr *nr, int y, int ymax, int w,
    int read)
{
	int i, rows = ymax - y, ntext = 0, nnote = 0, npin = 0, room, skip = 0;
	int ntextshow, nnoteshow, all = nr->n <= rows, show;
	char *note = NULL;

	for (i = 0; i < nr->n; i++) {
		if (nr->v[i].kind == NARR_BLANK)
			continue;
		if (nr->v[i].pin)
			npin++;
		else if (nr->v[i].kind == NARR_NOTE)
			nnote++;
		else
			ntext++;
	}
	if (npin >= rows - 1)
		npin = 0;	/* no room for it all: cut it too */
	ntextshow = ntext;
	nnoteshow = nnote;
	if (!all && npin + ntext + nnote > rows) {
		room = rows - 1 - npin;		/* a row says what is left out */
		if (ntext <= room) {
			nnoteshow = room - ntext;
			xasprintf(&note, "%d more result%s: f shows them",
			    nnote - nnoteshow, nnote - nnoteshow == 1 ? "" :
			    "s");
		} else {
			ntextshow = room;
			nnoteshow = 0;
			if (read)
				skip = ntext - room;
			if (nnote > 0)
				xasprintf(&note, "more: t shows the whole "
				    "step, f its %d result%s", nnote,
				    nnote == 1 ? "" : "s");
			else
				note = xstrdup("more: t shows the whole step");
		}
	}
	for (i = 0; i <= nr->n && y < ymax; i++) {
		if (note != NULL && (i == nr->n || nr->v[i].kind >= NARR_TASK ||
		    (skip > 0 && i == 0))) {
			wattrset(win, crt_attr(CRT_HEAD));
			wmove(win, y++, 2);
			scr_addfit(win, note, w);
			free(note);
			note = NULL;
		}
		if (i == nr->n || y >= ymax)
			break;
		if (nr->v[i].kind == NARR_BLANK)
			show = all;
		else if (nr->v[i].pin && npin > 0)
			show = 1;
		else if (nr->v[i].kind == NARR_NOTE && !nr->v[i].pin)
			show = nnoteshow-- > 0;
		else if (skip > 0)
			show = skip-- < 0;
		else
			show = ntextshow-- > 0;
		if (show)
			narr_put(win, &nr->v[i], y++, w);
	}
	free(note);
}

/*
 * The narration of the current step in nr: its text wrapped to w cells,
 * then what its checks found, then its task, then whether the task is
 * done and how the step's run went.
 */
static void
narr_build(struct scr *scr, struct narr *nr, int w)
{
	const struct lesson *l = scr->s->player.lesson;
	struct narr text = { NULL, 0 }, notes = { NULL, 0 };
	int i, at;

	narr_wrap(&text, lesson_player_text(scr->s), w, scr->task_done);
	if (lesson_player_waiting(scr->s))
		for (i = text.n - 1; i >= 0 && text.v[i].kind == NARR_ASK; i--)
			text.v[i].pin = 1;	/* the question to answer */
	narr_notes(&notes, scr->step_output);
	for (at = 0; at < text.n && text.v[at].kind < NARR_TASK; at++)
		;
	for (i = 0; i < text.n; i++) {
		if (i == at && notes.n > 0) {
			/* The notes go in before the task, blank lines around. */
			if (at > 0 && text.v[at - 1].kind != NARR_BLANK)
				narr_add(nr, NULL, 0, NARR_BLANK);
			narr_take(nr, &notes);
			narr_add(nr, NULL, 0, NARR_BLANK);
		}
		narr_add(nr, text.v[i].text, text.v[i].attr, text.v[i].kind);
		nr->v[nr->n - 1].pin = text.v[i].pin;
	}
	if (at == text.n && notes.n > 0) {
		if (at > 0)
			narr_add(nr, NULL, 0, NARR_BLANK);
		narr_take(nr, &notes);
	}
	free(text.v);
	free(notes.v);
	if (scr->task_done)
		narr_add(nr, xstrdup(scr->s->player.step + 1 <
		    lesson_nsteps(l) ? "Task done: n goes on to the next step." :
		    "Task done: the lesson is finished."),
		    crt_attr(CRT_CHOSEN), NARR_END);
	if (scr->step_result != NULL)
		narr_add(nr, xstrdup(scr->step_result), crt_attr(CRT_ERROR),
		    NARR_END);
}

char *
view_narr_place(const struct scr *scr)
{
	const struct lesson *l = scr->s->player.lesson;
	const char *heading;
	char *text;

	heading = lesson_step_heading(l, scr->s->player.step);
	if (*heading != '\0')
		xasprintf(&text, "%d/%d %s  (%s)", scr->s->player.step + 1,
		    lesson_nsteps(l), heading, lesson_title(l));
	else
		xasprintf(&text, "%d/%d %s", scr->s->player.step + 1,
		    lesson_nsteps(l), lesson_title(l));
	return (text);
}

void
view_narr_draw(struct scr *scr, struct scr_pane_win *pw)
{
	WINDOW *win = pw->win;
	const struct lesson *l = scr->s->player.lesson;
	struct narr nr = { NULL, 0 };
	char *head;
	int i, y, ymax;

	werase(win);
	if (l == NULL)
		return;
	y = 0;
	if (pw->x == 0) {
		/* The whole width: the place is on the title bar. */
		ymax = pw->h;
		goto text;
	}
	/* Beside the plots: a frame on the left, the place on top. */
	wattrset(win, crt_attr(CRT_FRAME));
	for (y = 0; y < pw->h; y++)
		mvwaddstr(win, y, 0, crt_glyph->vline);
	head = view_narr_place(scr);
	wattrset(win, crt_attr(CRT_HEAD));
	wmove(win, 0, 2);
	scr_addfit(win, head, pw->w - 3);
	free(head);
	y = 1;
	/* A tall pane has room for the keys on its last row. */
	ymax = pw->h > 20 ? pw->h - 1 : pw->h;
text:
	narr_build(scr, &nr, pw->w - 3);
	narr_draw_lines(win, &nr, y, ymax, pw->w - 3,
	    lesson_player_waiting(scr->s) || scr->answered);
	for (i = 0; i < nr.n; i++)
		free(nr.v[i].text);
	free(nr.v);
	if (pw->x > 0 && pw->h > 20) {
		wattrset(win, crt_attr(CRT_UNIT));
		wmove(win, pw->h - 1, 2);
		crt_addstr(win, "n/N step  t whole step  f output  q leave",
		    pw->w - 3);
	}
}

void
view_narr_popup(struct scr *scr)
{
	const struct lesson *l = scr->s->player.lesson;
	int i, step = scr->s->player.step;
	struct narr notes = { NULL, 0 };
	struct buf b = { NULL, 0, 0 };
	const char *heading;
	char *title;

	if (l == NULL)
		return;
	heading = lesson_step_heading(l, step);
	/* The place comes first, so that a long title is what is cut. */
	xasprintf(&title, "step %d of %d: %s", step + 1, lesson_nsteps(l),
	    lesson_title(l));
	if (*heading != '\0')
		buf_printf(&b, "%s\n\n", heading);
	buf_adds(&b, lesson_player_text(scr->s));
	narr_notes(&notes, scr->step_output);
	for (i = 0; i < notes.n; i++) {
		buf_printf(&b, "%s%s", i == 0 ? "\n\n" : "\n",
		    notes.v[i].text);
		free(notes.v[i].text);
	}
	free(notes.v);
	scr_popup(scr, title, b.p);
	free(title);
	free(b.p);
}
