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

/* One wrapped line of the narration, and how it is drawn. */
struct narr_line {
	char	*text;		/* NULL: a blank line between paragraphs */
	attr_t	 attr;
	int	 task;		/* part of the task or its hint */
};

/* The attribute of a paragraph: commands and tasks stand out. */
static attr_t
narr_attr(const char *para, int *task)
{
	*task = strncmp(para, "Task:", 5) == 0 ||
	    strncmp(para, "Hint:", 5) == 0;
	if (strncmp(para, "> ", 2) == 0)
		return (crt_attr(CRT_LABEL));
	if (*task)
		return (crt_attr(CRT_CHOSEN));
	return (crt_attr(CRT_NORMAL));
}

/*
 * Wrap text to w cells: one line per piece of a paragraph, a blank line
 * for each empty one.  Returns the number of lines in *lines (allocated).
 */
static int
narr_wrap(const char *text, int w, struct narr_line **lines)
{
	const char *p, *end, *q;
	struct narr_line *v = NULL;
	char *para;
	size_t plen, len;
	attr_t attr;
	int n = 0, task;

	for (p = text; *p != '\0';) {
		end = strchr(p, '\n');
		plen = end != NULL ? (size_t)(end - p) : strlen(p);
		para = xstrndup(p, plen);
		p += plen + (end != NULL);
		attr = narr_attr(para, &task);
		q = para;
		do {
			v = xrealloc(v, (size_t)(n + 1) * sizeof *v);
			v[n].attr = attr;
			v[n].task = task;
			if (*q == '\0') {
				v[n++].text = NULL;
				break;
			}
			len = narr_fit(q, w);
			v[n++].text = xstrndup(q, len);
			for (q += len; *q == ' '; q++)
				;
		} while (*q != '\0');
		free(para);
	}
	while (n > 0 && v[n - 1].text == NULL)
		n--;		/* no blank lines at the end */
	*lines = v;
	return (n);
}

/* Draw line l of the narration on row y. */
static void
narr_put(WINDOW *win, const struct narr_line *l, int y, int w)
{
	if (l->text == NULL)
		return;
	wattrset(win, l->attr);
	wmove(win, y, 2);
	crt_addstr(win, l->text, w);
}

/*
 * Draw the narration's lines in rows y to ymax - 1.  When they do not
 * all fit, the blank lines between paragraphs go first; then the start
 * of the text is shown with a note that t shows the rest, and the task
 * and its hint, which say what to do, are kept whole at the bottom.
 */
static void
narr_text(WINDOW *win, const char *text, int y, int ymax, int w)
{
	struct narr_line *v;
	int n, i, nshow, ntask, first, head, rows = ymax - y;

	n = narr_wrap(text, w, &v);
	nshow = 0;
	ntask = 0;
	first = n;	/* the first line of the task */
	for (i = 0; i < n; i++) {
		nshow += v[i].text != NULL;
		if (v[i].task && v[i].text != NULL) {
			ntask++;
			if (first == n)
				first = i;
		}
	}
	if (n <= rows) {
		for (i = 0; i < n; i++)
			narr_put(win, &v[i], y++, w);
	} else if (nshow <= rows) {
		for (i = 0; i < n; i++)
			if (v[i].text != NULL)
				narr_put(win, &v[i], y++, w);
	} else {
		if (ntask >= rows - 1)
			ntask = 0;	/* no room for it all: cut it too */
		head = rows - 1 - ntask;
		for (i = 0; i < n && head > 0; i++) {
			if (v[i].text != NULL) {
				narr_put(win, &v[i], y++, w);
				head--;
			}
		}
		wattrset(win, crt_attr(CRT_HEAD));
		wmove(win, y++, 2);
		scr_addfit(win, "more: t shows the whole step", w);
		for (i = ntask > 0 ? first : n; i < n && y < ymax; i++)
			if (v[i].text != NULL)
				narr_put(win, &v[i], y++, w);
	}
	for (i = 0; i < n; i++)
		free(v[i].text);
	free(v);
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
	int step = scr->s->player.step;
	char *head;
	int y, ymax;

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
	if (scr->step_result != NULL) {
		wattrset(win, crt_attr(CRT_ERROR));
		wmove(win, --ymax, 2);
		scr_addfit(win, scr->step_result, pw->w - 3);
	}
	if (scr->task_done) {
		wattrset(win, crt_attr(CRT_CHOSEN));
		wmove(win, --ymax, 2);
		scr_addfit(win, step + 1 < lesson_nsteps(l) ?
		    "Task done: n goes on to the next step." :
		    "Task done: the lesson is finished.", pw->w - 3);
	}
	narr_text(win, lesson_player_text(scr->s), y, ymax, pw->w - 3);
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
	int step = scr->s->player.step;
	const char *heading, *text;
	char *title, *body;

	if (l == NULL)
		return;
	heading = lesson_step_heading(l, step);
	text = lesson_player_text(scr->s);
	/* The place comes first, so that a long title is what is cut. */
	xasprintf(&title, "step %d of %d: %s", step + 1, lesson_nsteps(l),
	    lesson_title(l));
	if (*heading != '\0')
		xasprintf(&body, "%s\n\n%s", heading, text);
	else
		body = xstrdup(text);
	scr_popup(scr, title, body);
	free(title);
	free(body);
}
