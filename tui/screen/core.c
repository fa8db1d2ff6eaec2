/*
 * core.c -- what every part of the full screen uses: marking panes for
 * the next frame, the status line, the pop-up pager, and running
 * commands with what they print turned into a status line or a pop-up.
 * It calls nothing of the screen above it.
 */

#include "config.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tui/cmd.h"
#include "core.h"

void
scr_mark(struct scr *scr, enum scr_pane p)
{
	scr->pane[p].dirty = 1;
}

void
scr_mark_state(struct scr *scr)
{
	scr->drawn_ok = 0;
}

void
scr_set_status(struct scr *scr, int err, const char *fmt, ...)
{
	va_list ap;

	free(scr->status);
	va_start(ap, fmt);
	xvasprintf(&scr->status, fmt, ap);
	va_end(ap);
	scr->status_err = err;
	scr_mark(scr, PANE_STATUS);
}

void
scr_clear_status(struct scr *scr)
{
	if (scr->status == NULL)
		return;
	free(scr->status);
	scr->status = NULL;
	scr_mark(scr, PANE_STATUS);
}

int
scr_addfit(WINDOW *w, const char *s, int maxw)
{
	int ew;

	if (crt_width(s) <= maxw)
		return (crt_addstr(w, s, maxw));
	ew = crt_width(crt_glyph->ellipsis);
	if (maxw < ew)
		return (0);
	maxw = crt_addstr(w, s, maxw - ew);
	waddstr(w, crt_glyph->ellipsis);
	return (maxw + ew);
}

void
scr_mark_all(struct scr *scr)
{
	int i;

	for (i = 0; i < PANE_N; i++)
		scr->pane[i].dirty = 1;
}

/* Split text into lines no wider than w, into an allocated array. */
static char **
scr_wrap(const char *text, int w, int *nlines)
{
	const char *p, *end, *brk, *q;
	char **lines, *one;
	int n, cap, used;
	size_t len;

	n = 0;
	cap = 16;
	lines = xcalloc((size_t)cap, sizeof *lines);
	for (p = text; *p != '\0' || p == text;) {
		end = strchr(p, '\n');
		if (end == NULL)
			end = p + strlen(p);
		/* Cut the paragraph [p, end) into pieces of w cells. */
		do {
			used = 0;
			brk = NULL;
			for (q = p; q < end; q += len) {
				char c[8];

				len = 1;
				if ((unsigned char)*q >= 0xc0)
					while (len < 4 && ((unsigned char)q[len] &
					    0xc0) == 0x80)
						len++;
				memcpy(c, q, len);
				c[len] = '\0';
				if (used + crt_width(c) > w)
					break;
				used += crt_width(c);
				if (*q == ' ')
					brk = q;
			}
			if (q < end && brk != NULL && brk > p)
				q = brk;
			if (q == p && q < end)
				q++;
			one = xstrndup(p, (size_t)(q - p));
			if (n + 1 >= cap) {
				cap *= 2;
				lines = xrealloc(lines, (size_t)cap *
				    sizeof *lines);
			}
			lines[n++] = one;
			p = q;
			while (p < end && *p == ' ' && brk != NULL)
				p++;
		} while (p < end);
		if (*end == '\0')
			break;
		p = end + 1;
		if (*p == '\0')
			break;
	}
	lines[n] = NULL;
	*nlines = n;
	return (lines);
}

/* Free what scr_wrap gave. */
static void
scr_wrap_free(char **lines)
{
	int i;

	for (i = 0; lines[i] != NULL; i++)
		free(lines[i]);
	free(lines);
}

/* The widest pop-up, and so the width of output meant for one. */
static int
scr_popup_maxw(const struct scr *scr)
{
	return (scr->cols - 4 > 76 ? 76 : scr->cols - 4);
}

/* The text width inside the widest pop-up: plots drawn for one fit. */
static int
scr_popup_width(const struct scr *scr)
{
	int w = scr_popup_maxw(scr) - 4;

	return (w < 16 ? 16 : w);
}

void
scr_popup(struct scr *scr, const char *title, const char *text)
{
	free(scr->popup_title);
	free(scr->popup_text);
	scr->popup_title = xstrdup(title);
	scr->popup_text = xstrdup(text);
	scr->popup_top = 0;
	if (scr->popup != NULL) {
		delwin(scr->popup);
		scr->popup = NULL;
	}
	scr_mark(scr, PANE_STATUS);
}

void
scr_popup_scroll(struct scr *scr, int n)
{
	scr->popup_top += n;
	if (scr->popup_top < 0)
		scr->popup_top = 0;
	if (scr->popup != NULL) {
		delwin(scr->popup);
		scr->popup = NULL;
	}
}

void
scr_popup_close(struct scr *scr)
{
	if (scr->popup != NULL)
		delwin(scr->popup);
	scr->popup = NULL;
	free(scr->popup_title);
	free(scr->popup_text);
	scr->popup_title = scr->popup_text = NULL;
	scr_mark_all(scr);
}

void
scr_popup_draw(struct scr *scr)
{
	char **lines, where[64];
	int n, i, w, h, maxw, y, x;

	maxw = scr_popup_maxw(scr);
	lines = scr_wrap(scr->popup_text, maxw - 4, &n);
	w = crt_width(scr->popup_title) + 6;
	for (i = 0; i < n; i++)
		if (crt_width(lines[i]) + 4 > w)
			w = crt_width(lines[i]) + 4;
	h = n + 2;
	if (h > scr->rows - 2) {
		h = scr->rows - 2;
		if (w < 40)
			w = 40;		/* room to say where the page is */
	}
	if (w > maxw)
		w = maxw;
	scr->popup_lines = n;
	if (scr->popup_top > n - (h - 2))
		scr->popup_top = n - (h - 2);
	if (scr->popup_top < 0)
		scr->popup_top = 0;
	y = (scr->rows - h) / 2;
	x = (scr->cols - w) / 2;
	if (scr->popup == NULL || getmaxx(scr->popup) != w ||
	    getmaxy(scr->popup) != h) {
		if (scr->popup != NULL)
			delwin(scr->popup);
		scr->popup = newwin(h, w, y, x);
	}
	if (scr->popup == NULL) {
		scr_wrap_free(lines);
		return;
	}
	werase(scr->popup);
	wattrset(scr->popup, crt_attr(CRT_POPUP));
	crt_box(scr->popup);
	wattrset(scr->popup, crt_attr(CRT_HEAD));
	wmove(scr->popup, 0, 2);
	waddch(scr->popup, ' ');
	scr_addfit(scr->popup, scr->popup_title, w - 6);
	waddch(scr->popup, ' ');
	wattrset(scr->popup, crt_attr(CRT_POPUP));
	for (i = 0; i < h - 2 && scr->popup_top + i < n; i++) {
		wmove(scr->popup, 1 + i, 2);
		crt_addstr(scr->popup, lines[scr->popup_top + i], w - 4);
	}
	if (n > h - 2) {
		/* Say where the page is and how to see the rest. */
		snprintf(where, sizeof where, " lines %d-%d of %d%s ",
		    scr->popup_top + 1, scr->popup_top + h - 2, n,
		    scr->popup_top + h - 2 < n ? ", Space: more" : "");
		wattrset(scr->popup, crt_attr(CRT_HEAD));
		wmove(scr->popup, h - 1, w - 2 - (int)strlen(where) > 1 ?
		    w - 2 - (int)strlen(where) : 1);
		crt_addstr(scr->popup, where, w - 2);
	}
	scr_wrap_free(lines);
	touchwin(scr->popup);
	wnoutrefresh(scr->popup);
}

void
scr_out(struct scr *scr, struct out *o, struct buf *b)
{
	memset(o, 0, sizeof *o);
	o->write = buf_write;
	o->ctx = b;
	o->ascii = scr->ascii;
	o->width = scr_popup_width(scr);
}

int
scr_run_command(struct scr *scr, const char *line, int popup)
{
	return (scr_run_output(scr, line, popup, NULL));
}

int
scr_run_output(struct scr *scr, const char *line, int popup, char **output)
{
	const struct lesson *playing = scr->s->player.lesson;
	struct buf b = { NULL, 0, 0 };
	struct out o;
	enum cmd_retval rv;
	char *cause = NULL;
	size_t len;

	scr_out(scr, &o, &b);
	rv = cmd_execute(scr->s, line, &o, &cause);
	if ((playing == NULL) != (scr->s->player.lesson == NULL))
		scr->relayout = 1;	/* a lesson started or left: the pane */
	scr_mark(scr, PANE_NARR);
	scr_mark_state(scr);
	scr_mark(scr, PANE_TITLE);
	len = b.len;
	while (len > 0 && b.p[len - 1] == '\n')
		b.p[--len] = '\0';
	if (rv == CMD_ERROR) {
		if (cause == NULL)
			cause = xstrdup("the command failed");
		if (strchr(cause, '\n') != NULL || crt_width(cause) >
		    scr->cols - 2)
			scr_popup(scr, "error", cause);
		else if (popup && len > 0)
			scr_popup(scr, cause, b.p);	/* why: "Not yet: ..." */
		scr_set_status(scr, 1, "%s", cause);
	} else if (len == 0)
		scr_set_status(scr, 0, "%s", line);
	else if (strchr(b.p, '\n') == NULL && crt_width(b.p) <= scr->cols - 2)
		scr_set_status(scr, 0, "%s", b.p);
	else if (popup) {
		scr_popup(scr, line, b.p);
		scr_set_status(scr, 0, "%s", line);
	} else
		scr_set_status(scr, 0, "%.*s", (int)strcspn(b.p, "\n"), b.p);
	free(cause);
	if (output != NULL)
		*output = b.p;
	else
		free(b.p);
	if (rv == CMD_QUIT)
		scr->quit = 1;
	return (rv == CMD_ERROR ? -1 : 0);
}

