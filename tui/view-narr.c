/*
 * view-narr.c -- the narration pane of a lesson played on the screen:
 * the lesson's title and place, the current step's narration wrapped to
 * the pane, and what running the step's commands and checks gave.
 */

#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util.h"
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

/*
 * Draw text from row *y on, each paragraph (one line of text) wrapped
 * to w cells, until row ymax: commands and tasks stand out.
 */
static void
narr_text(WINDOW *win, const char *text, int *y, int ymax, int w)
{
	const char *p, *end, *q;
	char *para, *line;
	size_t plen, n;
	attr_t attr;

	p = text;
	while (*p != '\0' && *y < ymax) {
		end = strchr(p, '\n');
		plen = end != NULL ? (size_t)(end - p) : strlen(p);
		para = xstrndup(p, plen);
		p += plen + (end != NULL);
		if (strncmp(para, "> ", 2) == 0)
			attr = crt_attr(CRT_LABEL);
		else if (strncmp(para, "Task:", 5) == 0)
			attr = crt_attr(CRT_CHOSEN);
		else
			attr = crt_attr(CRT_NORMAL);
		if (*para == '\0')
			(*y)++;
		for (q = para; *q != '\0' && *y < ymax;) {
			n = narr_fit(q, w);
			line = xstrndup(q, n);
			wattrset(win, attr);
			wmove(win, *y, 2);
			crt_addstr(win, line, w);
			free(line);
			(*y)++;
			for (q += n; *q == ' '; q++)
				;
		}
		free(para);
	}
}

void
view_narr_draw(struct scr *scr, struct scr_pane_win *pw)
{
	WINDOW *win = pw->win;
	const char *heading;
	int y, n, ymax;

	werase(win);
	wattrset(win, crt_attr(CRT_FRAME));
	for (y = 0; y < pw->h; y++)
		mvwaddstr(win, y, 0, crt_glyph->vline);
	if (scr->lesson == NULL)
		return;
	n = lesson_nsteps(scr->lesson);
	wattrset(win, crt_attr(CRT_HEAD));
	wmove(win, 0, 2);
	crt_addstr(win, lesson_title(scr->lesson), pw->w - 14);
	wattrset(win, crt_attr(CRT_NORMAL));
	wprintw(win, "  %d/%d", scr->step + 1, n);
	heading = lesson_step_heading(scr->lesson, scr->step);
	y = 1;
	if (*heading != '\0') {
		wattrset(win, crt_attr(CRT_LABEL));
		wmove(win, y++, 2);
		crt_addstr(win, heading, pw->w - 3);
	}
	ymax = pw->h - 2;
	narr_text(win, lesson_step_text(scr->lesson, scr->step), &y, ymax,
	    pw->w - 3);
	if (scr->step_result != NULL) {
		y = ymax;
		wattrset(win, crt_attr(CRT_NONE));
		wmove(win, y, 2);
		crt_addstr(win, scr->step_result, pw->w - 3);
	}
	wattrset(win, crt_attr(CRT_UNIT));
	wmove(win, pw->h - 1, 2);
	crt_addstr(win, "n next  p back  r re-run  q leave",
	    pw->w - 3);
}
