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

/*
 * Draw text from row *y on, each paragraph (one line of text) wrapped
 * to w cells, until row ymax: commands and tasks stand out.  Returns 1
 * when some of the text did not fit.
 */
static int
narr_text(WINDOW *win, const char *text, int *y, int ymax, int w)
{
	const char *p, *end, *q;
	char *para, *line;
	size_t plen, n;
	attr_t attr;
	int cut = 0;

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
		if (*q != '\0')
			cut = 1;
		free(para);
	}
	return (cut || p[strspn(p, " \n")] != '\0');
}

void
view_narr_draw(struct scr *scr, struct scr_pane_win *pw)
{
	WINDOW *win = pw->win;
	const struct lesson *l = scr->s->player.lesson;
	int step = scr->s->player.step;
	const char *heading;
	char place[32];
	int y, n, ymax;

	werase(win);
	wattrset(win, crt_attr(CRT_FRAME));
	for (y = 0; y < pw->h; y++)
		mvwaddstr(win, y, 0, crt_glyph->vline);
	if (l == NULL)
		return;
	n = lesson_nsteps(l);
	snprintf(place, sizeof place, "  %d/%d", step + 1, n);
	wattrset(win, crt_attr(CRT_HEAD));
	wmove(win, 0, 2);
	scr_addfit(win, lesson_title(l), pw->w - 3 -
	    (int)strlen(place));
	wattrset(win, crt_attr(CRT_NORMAL));
	waddstr(win, place);
	heading = lesson_step_heading(l, step);
	y = 1;
	if (*heading != '\0') {
		wattrset(win, crt_attr(CRT_LABEL));
		wmove(win, y++, 2);
		scr_addfit(win, heading, pw->w - 3);
	}
	/* The row above the keys holds what the step's checks gave. */
	ymax = scr->step_result != NULL ? pw->h - 2 : pw->h - 1;
	if (narr_text(win, lesson_player_text(scr->s), &y, ymax,
	    pw->w - 3)) {
		/* Say that there is more, on the last row of text. */
		wmove(win, ymax - 1, 0);
		wclrtoeol(win);
		wattrset(win, crt_attr(CRT_FRAME));
		mvwaddstr(win, ymax - 1, 0, crt_glyph->vline);
		wattrset(win, crt_attr(CRT_HEAD));
		wmove(win, ymax - 1, 2);
		scr_addfit(win, "more: t shows the whole step", pw->w - 3);
	}
	if (scr->step_result != NULL) {
		wattrset(win, crt_attr(CRT_NONE));
		wmove(win, pw->h - 2, 2);
		crt_addstr(win, scr->step_result, pw->w - 3);
	}
	wattrset(win, crt_attr(CRT_UNIT));
	wmove(win, pw->h - 1, 2);
	crt_addstr(win, "n/p step  r again  f output  q leave",
	    pw->w - 3);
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
