/*
 * screen.c -- the full-screen simulator: layout, the main loop, keys,
 * the status line, pop-ups and lesson playback.
 *
 * The screen is tiled into panes (see view.h): a title bar, the
 * parameter panel and the law chooser with the readouts on top, the two
 * step-response plots below (or, after b, the Bode plots), the narration of a lesson when one is
 * playing, and the status line, which is also the ':' line.  The loop
 * sleeps in crt_wait() until a key or a signal, handles every key that
 * has arrived, and then draws one frame: only the panes marked dirty are
 * redrawn, and doupdate() sends the terminal only the cells that differ.
 * Every change of state goes through cmd_execute(); after each command
 * the panes that show the state are marked, and the next frame redraws
 * them from the session.
 */

#include "config.h"

#include <locale.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "model/model.h"

#include "cmd.h"
#include "fmt.h"
#include "lawtext.h"
#include "screen.h"
#include "statefile.h"
#include "util.h"
#include "view.h"

#define TOP_ROWS	11	/* parameters, law and readouts */
#define PARAM_COLS	25	/* the parameter panel, separator included */
#define NARR_MIN_COLS	120	/* below this the narration takes a plot's place */

/* Every key, for the help pop-up: 20 lines, to fit an 80x24 screen. */
static void	scr_layout(struct scr *);

static const char scr_help_text[] =
    "Move    Tab Shift-Tab  next, previous pane   v l o  vehicle, law, output\n"
    "        Up/Down k/j    select a parameter, a law or a readout\n"
    "        Left/Right     the previous, next law; the other readout column\n"
    "Change  + -            the selected value a fine step\n"
    "        > < PgUp PgDn  a coarse step (law pane: k of the const law)\n"
    "        Enter          type a value with a unit (1.2 m, 90 km/h); law\n"
    "                       pane: edit the law's points; readouts: explain\n"
    "        :              any command: Tab completes, Up/Down recall,\n"
    "                       Esc or Ctrl-G cancels\n"
    "Look    e              explain the selected readout: its paper equation\n"
    "        r R            show or hide the front-steer reference curves\n"
    "        p P            pin the curves to compare the next change; unpin\n"
    "        b B            step responses or Bode plots: gain and phase of\n"
    "                       r/df and Ay/df, 0.1 to 10 Hz\n"
    "        Ctrl-L  repaint    ? F1  this help    Ctrl-Z  suspend (fg: back)\n"
    "Lesson  Space n  next step (task first)   p back   r run it again\n"
    "        t whole step   f what it computed   R P reference, pin\n"
    "Leave   q              quit, asking first if there are unsaved changes;\n"
    "                       in a lesson, leave the lesson (Ctrl-C quits)\n"
    "In a pop-up: Up/Down, Space/PgDn, PgUp scroll; any other key closes it.";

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

/* Mark every pane, after a pop-up closes or the layout changes. */
static void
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

/* Close the pop-up and repaint what it covered. */
static void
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

/* Draw the pop-up, sized to its text and the screen. */
static void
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
	crt_addstr(scr->popup, scr->popup_title, w - 6);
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

int
scr_run_command(struct scr *scr, const char *line, int popup)
{
	const struct lesson *playing = scr->s->player.lesson;
	struct buf b = { NULL, 0, 0 };
	struct out o;
	enum cmd_retval rv;
	char *cause = NULL;
	size_t len;

	memset(&o, 0, sizeof o);
	o.write = buf_write;
	o.ctx = &b;
	o.ascii = scr->ascii;
	o.width = scr_popup_width(scr);
	rv = cmd_execute(scr->s, line, &o, &cause);
	if ((playing == NULL) != (scr->s->player.lesson == NULL))
		scr_layout(scr);	/* a lesson started or left: the pane */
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
	free(b.p);
	if (rv == CMD_QUIT)
		scr->quit = 1;
	return (rv == CMD_ERROR ? -1 : 0);
}

/* A line typed at ':' has arrived. */
static void
scr_typed(struct scr *scr, const char *line, void *arg)
{
	(void)arg;
	scr_run_command(scr, line, 1);
}

/* The size below which nothing is drawn but a request to grow. */
static void
scr_draw_small(struct scr *scr)
{
	int y;

	werase(stdscr);
	wattrset(stdscr, A_BOLD);
	y = scr->rows / 2 - 1;
	if (y < 0)
		y = 0;
	mvwprintw(stdscr, y, 0, "Window too small: %dx%d.", scr->cols,
	    scr->rows);
	wattrset(stdscr, A_NORMAL);
	if (y + 1 < scr->rows)
		mvwprintw(stdscr, y + 1, 0, "steerlab needs %dx%d.", SCR_MIN_W,
		    SCR_MIN_H);
	if (y + 2 < scr->rows)
		mvwaddstr(stdscr, y + 2, 0, "Enlarge it, or q quits.");
	wnoutrefresh(stdscr);
}

/* Place a pane, making or moving its window. */
static void
scr_place(struct scr *scr, enum scr_pane p, int y, int x, int h, int w)
{
	struct scr_pane_win *pw = &scr->pane[p];

	if (pw->win != NULL) {
		delwin(pw->win);
		pw->win = NULL;
	}
	pw->y = y;
	pw->x = x;
	pw->h = h;
	pw->w = w;
	pw->dirty = 1;
	if (h > 0 && w > 0)
		pw->win = newwin(h, w, y, x);
}

/* Tile the screen for the current size. */
static void
scr_layout(struct scr *scr)
{
	int i, mw, nw, ph, half;

	getmaxyx(stdscr, scr->rows, scr->cols);
	for (i = 0; i < PANE_N; i++) {
		if (scr->pane[i].win != NULL)
			delwin(scr->pane[i].win);
		scr->pane[i].win = NULL;
	}
	if (scr->popup != NULL) {
		delwin(scr->popup);
		scr->popup = NULL;
	}
	scr->small = scr->cols < SCR_MIN_W || scr->rows < SCR_MIN_H;
	if (scr->small) {
		if (cmdline_active())
			cmdline_cancel(scr);
		return;
	}
	ph = scr->rows - 2 - TOP_ROWS;
	mw = scr->cols;
	nw = 0;
	if (scr->s->player.lesson != NULL && scr->cols >= NARR_MIN_COLS) {
		nw = scr->cols / 3 > 40 ? scr->cols / 3 : 40;
		mw = scr->cols - nw;
	}
	half = mw / 2;
	scr_place(scr, PANE_TITLE, 0, 0, 1, scr->cols);
	scr_place(scr, PANE_PARAM, 1, 0, TOP_ROWS, PARAM_COLS);
	scr_place(scr, PANE_INFO, 1, PARAM_COLS, TOP_ROWS, mw - PARAM_COLS);
	scr_place(scr, PANE_PLOT_R, 1 + TOP_ROWS, 0, ph, half);
	if (scr->s->player.lesson != NULL && nw == 0) {
		/* Narrow: the narration takes the place of the Ay plot. */
		scr_place(scr, PANE_PLOT_AY, 0, 0, 0, 0);
		scr_place(scr, PANE_NARR, 1 + TOP_ROWS, half, ph, mw - half);
	} else {
		scr_place(scr, PANE_PLOT_AY, 1 + TOP_ROWS, half, ph,
		    mw - half);
		if (nw > 0)
			scr_place(scr, PANE_NARR, 1, mw, scr->rows - 2, nw);
		else
			scr_place(scr, PANE_NARR, 0, 0, 0, 0);
	}
	scr_place(scr, PANE_STATUS, scr->rows - 1, 0, 1, scr->cols);
}

/* The title bar: what is loaded and whether it has been saved. */
static void
scr_draw_title(struct scr *scr, struct scr_pane_win *pw)
{
	struct session *s = scr->s;
	char u[FMT_NUMLEN], df[FMT_NUMLEN];
	const char *help = "? help  : command  q quit ";
	int room;

	wbkgdset(pw->win, ' ' | crt_attr(CRT_TITLE));
	werase(pw->win);
	wattrset(pw->win, crt_attr(CRT_TITLE));
	wmove(pw->win, 0, 0);
	wprintw(pw->win, " steerlab  %s  law %s  u %s m/s  %sf %s deg%s",
	    s->preset[0] != '\0' ? s->preset : "(own vehicle)",
	    lawtext_name(s->law.kind), fmt_num(u, s->u), crt_glyph->delta,
	    fmt_num(df, s->df * MDL_DEG_PER_RAD),
	    s->dirty ? "  [modified]" : "");
	room = pw->w - getcurx(pw->win);
	if (room > (int)strlen(help))
		mvwaddstr(pw->win, 0, pw->w - (int)strlen(help), help);
}

/* The status line: the last message, a question, or the key hints. */
static void
scr_draw_status(struct scr *scr, struct scr_pane_win *pw)
{
	werase(pw->win);
	wmove(pw->win, 0, 0);
	if (scr->asking_quit) {
		wattrset(pw->win, crt_attr(CRT_ERROR));
		crt_addstr(pw->win, "Unsaved changes: quit anyway? y quits, "
		    "any other key stays (:save FILE keeps them)", pw->w - 1);
		return;
	}
	if (scr->status != NULL && *scr->status != '\0') {
		wattrset(pw->win, crt_attr(scr->status_err ? CRT_ERROR :
		    CRT_STATUS));
		crt_addstr(pw->win, scr->status, pw->w - 1);
		return;
	}
	wattrset(pw->win, crt_attr(CRT_UNIT));
	if (scr->s->player.lesson != NULL)
		crt_addstr(pw->win, "n next  p back  t whole step  "
		    "Tab pane  e explain  P pin  : command  ? help", pw->w - 1);
	else
		crt_addstr(pw->win, "Tab pane  j/k move  +/- change  "
		    "Enter edit  e explain  p pin  : command  ? help",
		    pw->w - 1);
}

/* The completions readline offers, on the row above the status line. */
static void
scr_draw_matches(struct scr *scr)
{
	const char *m;
	WINDOW *w;

	if ((m = cmdline_matches()) == NULL || scr->rows < 3)
		return;
	if ((w = newwin(1, scr->cols, scr->rows - 2, 0)) == NULL)
		return;
	wbkgdset(w, ' ' | crt_attr(CRT_SELECT));
	werase(w);
	wattrset(w, crt_attr(CRT_SELECT));
	crt_addstr(w, m, scr->cols - 1);
	wnoutrefresh(w);
	delwin(w);
}

/* Redraw the panes marked dirty and send one update to the terminal. */
static void
scr_frame(struct scr *scr)
{
	struct session *s = scr->s;
	struct scr_pane_win *pw;
	int i, any;

	if (!scr->drawn_ok || memcmp(&scr->drawn.veh, &s->veh,
	    sizeof s->veh) != 0 || memcmp(&scr->drawn.law, &s->law,
	    sizeof s->law) != 0 || scr->drawn.u != s->u ||
	    scr->drawn.df != s->df) {
		memcpy(&scr->drawn.veh, &s->veh, sizeof s->veh);
		memcpy(&scr->drawn.law, &s->law, sizeof s->law);
		scr->drawn.u = s->u;
		scr->drawn.df = s->df;
		scr->drawn_ok = 1;
		scr->lsel = view_law_index(&s->law);
		scr_mark(scr, PANE_TITLE);
		scr_mark(scr, PANE_PARAM);
		scr_mark(scr, PANE_INFO);
		scr_mark(scr, PANE_PLOT_R);
		scr_mark(scr, PANE_PLOT_AY);
	}
	if (scr->small) {
		scr_draw_small(scr);
		curs_set(0);
		doupdate();
		return;
	}
	any = 0;
	for (i = 0; i < PANE_N; i++) {
		pw = &scr->pane[i];
		if (pw->win == NULL || !pw->dirty)
			continue;
		pw->dirty = 0;
		any = 1;
		switch (i) {
		case PANE_TITLE:
			scr_draw_title(scr, pw);
			break;
		case PANE_PARAM:
			view_param_draw(scr, pw);
			break;
		case PANE_INFO:
			view_info_draw(scr, pw);
			break;
		case PANE_PLOT_R:
			if (scr->bode)
				view_bode_draw(scr, pw, 0);
			else
				view_plot_draw(scr, pw, RESP_R);
			break;
		case PANE_PLOT_AY:
			if (scr->bode)
				view_bode_draw(scr, pw, 1);
			else
				view_plot_draw(scr, pw, RESP_AY);
			break;
		case PANE_NARR:
			view_narr_draw(scr, pw);
			break;
		case PANE_STATUS:
			if (cmdline_active())
				cmdline_draw(scr, pw);
			else
				scr_draw_status(scr, pw);
			break;
		}
		if (i != PANE_STATUS)
			wnoutrefresh(pw->win);
	}
	if (cmdline_active())
		scr_draw_matches(scr);
	if (scr->popup_text != NULL && (any || scr->popup == NULL))
		scr_popup_draw(scr);
	/* The status line goes last: the cursor stays where it leaves it. */
	pw = &scr->pane[PANE_STATUS];
	if (pw->win != NULL) {
		leaveok(pw->win, !cmdline_active());
		wnoutrefresh(pw->win);
	}
	curs_set(cmdline_active() && scr->popup_text == NULL ? 1 : 0);
	doupdate();
	scr->frames++;
}

/* Leave, or ask first when there is unsaved work. */
static void
scr_quit_request(struct scr *scr)
{
	if (!scr->s->dirty) {
		scr->quit = 1;
		return;
	}
	scr->asking_quit = 1;
	scr_mark(scr, PANE_STATUS);
}

/* Run the current lesson step on the session and keep a summary. */
static void
scr_step_run(struct scr *scr)
{
	struct buf b = { NULL, 0, 0 };
	struct out o;
	const char *tags, *caption;
	char *title;
	int failed;

	memset(&o, 0, sizeof o);
	o.write = buf_write;
	o.ctx = &b;
	o.ascii = scr->ascii;
	o.width = scr_popup_width(scr);
	failed = lesson_player_play(scr->s, &o, 0);
	free(scr->step_output);
	scr->step_output = b.p;		/* f shows it */
	free(scr->step_result);
	if (failed < 0) {
		const char *e = lesson_error(scr->s->player.lesson);

		xasprintf(&scr->step_result, "error: %s", e != NULL ? e :
		    "the step failed");
		scr_set_status(scr, 1, "%s", scr->step_result);
	} else if (failed > 0)
		xasprintf(&scr->step_result, "%d check%s FAILED", failed,
		    failed == 1 ? "" : "s");
	else
		scr->step_result = NULL;
	if (failed >= 0 && b.p != NULL &&
	    lesson_step_figure(scr->s->player.lesson, scr->s->player.step,
	    &tags, &caption)) {
		/* What the step is about is the figure it draws: show it. */
		xasprintf(&title, "%s: %s", tags, caption);
		scr_popup(scr, title, b.p);
		free(title);
	}
	scr->step_ran = 1;
	scr_mark_state(scr);
	scr_mark(scr, PANE_NARR);
}

/* The last non-empty line of text (cut at its newline), or dflt. */
static const char *
scr_last_line(char *text, const char *dflt)
{
	char *p, *end;

	if (text == NULL)
		return (dflt);
	end = text + strlen(text);
	while (end > text && end[-1] == '\n')
		*--end = '\0';
	if (end == text)
		return (dflt);
	for (p = end; p > text && p[-1] != '\n'; p--)
		;
	return (p);
}

/* Move to lesson step i (checking the task of the step being left). */
static void
scr_step_go(struct scr *scr, int i, int check)
{
	struct lesson_player *lp = &scr->s->player;
	struct buf b = { NULL, 0, 0 };
	struct out o;
	int rc;

	if (i < 0 || i >= lesson_nsteps(lp->lesson)) {
		scr_set_status(scr, 0, i < 0 ? "this is the first step" :
		    "the lesson is over: q leaves it");
		return;
	}
	if (check && lesson_step_task(lp->lesson, lp->step)) {
		memset(&o, 0, sizeof o);
		o.write = buf_write;
		o.ctx = &b;
		o.ascii = scr->ascii;
		o.width = scr->cols - 4;
		rc = lesson_player_check(scr->s, &o, 0);
		if (rc != 0) {
			/* The last line says what to do; the ones above, why. */
			scr_set_status(scr, 1, "%s", scr_last_line(b.p,
			    "Not yet: the task is not done."));
			free(b.p);
			return;
		}
		free(b.p);
	}
	lp->step = i;
	scr_step_run(scr);
}

/* Start the lesson the command line named. */
static void
scr_lesson_start(struct scr *scr, const char *name)
{
	char *cause = NULL;
	int at;

	if ((at = lesson_player_start(scr->s, name, NULL, 1, NULL,
	    &cause)) < 0) {
		scr_set_status(scr, 1, "%s", cause != NULL ? cause :
		    "the lesson cannot be loaded");
		free(cause);
		return;
	}
	scr_step_run(scr);
	if (at > 0)
		scr_set_status(scr, 0, "back at step %d, where you left the "
		    "lesson (p goes back)", at + 1);
}

/* Leave the lesson: the narration pane goes, the state stays. */
static void
scr_lesson_stop(struct scr *scr)
{
	lesson_player_stop(scr->s, NULL);
	free(scr->step_result);
	scr->step_result = NULL;
	free(scr->step_output);
	scr->step_output = NULL;
	scr_layout(scr);
	scr_set_status(scr, 0, "left the lesson; the state it set stays");
}

/* Move the selection in the focused pane by d. */
static void
scr_move(struct scr *scr, int d)
{
	int n, i;

	switch (scr->focus) {
	case FOCUS_PARAM:
		n = view_param_count();
		scr->psel = (scr->psel + d + n) % n;
		scr_mark(scr, PANE_PARAM);
		break;
	case FOCUS_LAW:
		n = view_law_count();
		i = (scr->lsel + d + n) % n;
		scr->lsel = i;
		scr_mark(scr, PANE_INFO);
		if (i == view_law_index(&scr->s->law))
			break;
		if (strcmp(view_law_word(i), "speed-table") == 0 ||
		    strcmp(view_law_word(i), "steer-table") == 0) {
			scr_set_status(scr, 0, "%s: Enter edits its points "
			    "and chooses it", view_law_word(i));
			break;
		}
		view_law_choose(scr, i);
		break;
	case FOCUS_READOUT:
		n = view_readout_count();
		scr->rsel = (scr->rsel + d + n) % n;
		scr_mark(scr, PANE_INFO);
		break;
	default:
		break;
	}
}

/* Change the selected value: a fine or coarse step up or down. */
static void
scr_change(struct scr *scr, int dir, int coarse)
{
	if (scr->focus == FOCUS_LAW)
		view_law_step(scr, dir, coarse);
	else if (scr->focus == FOCUS_PARAM)
		view_param_step(scr, dir, coarse);
	else
		scr_set_status(scr, 1, "readouts are computed, not set: "
		    "Tab to the parameters to change the car");
}

/* Set the focus and redraw the panes whose highlight moves. */
static void
scr_focus(struct scr *scr, enum scr_focus f)
{
	scr->focus = f;
	if (f == FOCUS_LAW)
		scr->lsel = view_law_index(&scr->s->law);
	scr_mark(scr, PANE_PARAM);
	scr_mark(scr, PANE_INFO);
}

/* Keys while a pop-up is shown. */
static void
scr_popup_key(struct scr *scr, int c)
{
	int page = scr->rows - 4;

	switch (c) {
	case KEY_DOWN:
	case 'j':
		scr->popup_top++;
		break;
	case KEY_UP:
	case 'k':
		scr->popup_top--;
		break;
	case KEY_NPAGE:
	case ' ':
		scr->popup_top += page;
		break;
	case KEY_PPAGE:
		scr->popup_top -= page;
		break;
	default:
		scr_popup_close(scr);
		return;
	}
	if (scr->popup_top < 0)
		scr->popup_top = 0;
	if (scr->popup != NULL) {
		delwin(scr->popup);
		scr->popup = NULL;
	}
}

/* One key from the terminal. */
static void
scr_key(struct scr *scr, int c)
{
	if (c == KEY_RESIZE) {
		scr_layout(scr);
		return;
	}
	if (c == 12) {		/* Ctrl-L */
		clearok(curscr, TRUE);
		scr_mark_all(scr);
		return;
	}
	if (scr->small) {
		if (c == 'q')
			scr_quit_request(scr);
		return;
	}
	if (scr->popup_text != NULL) {
		scr_popup_key(scr, c);
		return;
	}
	if (cmdline_active()) {
		cmdline_key(scr, c);
		return;
	}
	if (scr->asking_quit) {
		scr->asking_quit = 0;
		scr_mark(scr, PANE_STATUS);
		if (c == 'y' || c == 'Y')
			scr->quit = 1;
		return;
	}
	if (scr->status != NULL) {
		free(scr->status);
		scr->status = NULL;
		scr_mark(scr, PANE_STATUS);
	}
	if (scr->s->player.lesson != NULL) {
		switch (c) {
		case ' ':
		case 'n':
			scr_step_go(scr, scr->s->player.step + 1, 1);
			return;
		case 'p':
			scr_step_go(scr, scr->s->player.step - 1, 0);
			return;
		case 'r':
			scr_step_run(scr);
			return;
		case 'q':
			scr_lesson_stop(scr);
			return;
		case 't':
			view_narr_popup(scr);
			return;
		case 'f':
			if (scr->step_output != NULL)
				scr_popup(scr, "what this step computed",
				    scr->step_output);
			else
				scr_set_status(scr, 0, "this step printed "
				    "nothing");
			return;
		}
	}
	switch (c) {
	case 'q':
		scr_quit_request(scr);
		break;
	case '?':
	case KEY_F(1):
		scr_popup(scr, "steerlab keys", scr_help_text);
		break;
	case ':':
		cmdline_open(scr, ":", NULL, scr_typed, NULL);
		break;
	case '\t':
		scr_focus(scr, (scr->focus + 1) % FOCUS_N);
		break;
	case KEY_BTAB:
		scr_focus(scr, (scr->focus + FOCUS_N - 1) % FOCUS_N);
		break;
	case 'v':
		scr_focus(scr, FOCUS_PARAM);
		break;
	case 'l':
		scr_focus(scr, FOCUS_LAW);
		break;
	case 'o':
		scr_focus(scr, FOCUS_READOUT);
		break;
	case KEY_UP:
	case 'k':
		scr_move(scr, -1);
		break;
	case KEY_DOWN:
	case 'j':
		scr_move(scr, 1);
		break;
	case KEY_LEFT:
	case 'h':
		if (scr->focus == FOCUS_PARAM)
			break;
		scr_move(scr, scr->focus == FOCUS_READOUT ?
		    -(view_readout_count() / 2) : -1);
		break;
	case KEY_RIGHT:
		if (scr->focus == FOCUS_PARAM)
			break;
		scr_move(scr, scr->focus == FOCUS_READOUT ?
		    view_readout_count() / 2 : 1);
		break;
	case '+':
	case '=':
		scr_change(scr, 1, 0);
		break;
	case '-':
	case '_':
		scr_change(scr, -1, 0);
		break;
	case '>':
	case '.':
	case KEY_PPAGE:
		scr_change(scr, 1, 1);
		break;
	case '<':
	case ',':
	case KEY_NPAGE:
		scr_change(scr, -1, 1);
		break;
	case '\r':
	case '\n':
	case KEY_ENTER:
		if (scr->focus == FOCUS_PARAM)
			view_param_edit(scr);
		else if (scr->focus == FOCUS_LAW) {
			if (scr->lsel != view_law_index(&scr->s->law))
				view_law_choose(scr, scr->lsel);
			else
				view_law_edit(scr);
		} else
			view_readout_explain(scr);
		break;
	case 'e':
		view_readout_explain(scr);
		break;
	case 'r':
	case 'R':
		scr->show_ref = !scr->show_ref;
		scr_set_status(scr, 0, "front-steer reference %s",
		    scr->show_ref ? "shown" : "hidden");
		scr_mark(scr, PANE_PLOT_R);
		scr_mark(scr, PANE_PLOT_AY);
		break;
	case 'b':
	case 'B':
		scr->bode = !scr->bode;
		scr_set_status(scr, 0, "%s", scr->bode ? "Bode plots: gain and "
		    "phase of r/df and Ay/df, 0.1 to 10 Hz (b: step responses)" :
		    "step responses (b: Bode plots)");
		scr_mark(scr, PANE_PLOT_R);
		scr_mark(scr, PANE_PLOT_AY);
		break;
	case 'p':
	case 'P':
		if (view_plot_pin(scr) >= 0)
			scr_set_status(scr, 0, scr->pinned ? "curves pinned: "
			    "the next change is drawn against them" :
			    "pin removed");
		scr_mark(scr, PANE_PLOT_R);
		scr_mark(scr, PANE_PLOT_AY);
		break;
	default:
		break;
	}
}

/* A signal ended the screen: save what a hang-up would lose, and leave. */
static int
scr_terminated(struct scr *scr, int sig)
{
	char *cause = NULL;
	int saved;

	saved = 0;
	if (!scr->s->restricted)
		saved = statefile_save_resume(scr->s, &cause) == 0;
	crt_done();
	if (sig != SIGHUP) {
		if (saved)
			fprintf(stderr, "steerlab: %s: the session is saved; "
			    "steerlab --resume brings it back\n",
			    strsignal(sig));
		else if (cause != NULL)
			fprintf(stderr, "steerlab: %s: the session could not "
			    "be saved: %s\n", strsignal(sig), cause);
	}
	free(cause);
	return (128 + sig);
}

int
screen_usable(const char **why)
{
	return (crt_usable(why));
}

int
screen_run(struct session *s, const struct screen_opts *opts)
{
	struct scr scr;
	struct crt_opts co;
	const char *why;
	int c, r, idle, sig, rc, i;

	setlocale(LC_CTYPE, "");
	memset(&scr, 0, sizeof scr);
	scr.s = s;
	scr.show_ref = 1;
	co.mono = opts->mono;
	co.ascii = opts->ascii;
	if (crt_init(&co, &why) != 0) {
		fprintf(stderr, "steerlab: %s\n", why);
		return (1);
	}
	scr.ascii = !crt_utf8;
	scr_layout(&scr);	/* the size, which the first step's output needs */
	if (s->opts.lesson != NULL && !s->opts.check) {
		scr_lesson_start(&scr, s->opts.lesson);
		scr_layout(&scr);
	}

	rc = 0;
	idle = 0;
	while (!scr.quit) {
		if ((sig = crt_signal()) != 0) {
			rc = scr_terminated(&scr, sig);
			goto out;
		}
		if (crt_interrupted()) {
			if (cmdline_active())
				cmdline_cancel(&scr);
			else if (scr.popup_text != NULL)
				scr_popup_close(&scr);
			else if (scr.asking_quit)
				scr.quit = 1;
			else
				scr_quit_request(&scr);
			continue;
		}
		scr_frame(&scr);
		if ((r = crt_wait()) < 0) {
			rc = scr_terminated(&scr, SIGHUP);
			goto out;
		}
		for (i = 0; !scr.quit; i++) {
			if ((c = crt_getkey()) == ERR)
				break;
			scr_key(&scr, c);
		}
		/* Readable but nothing to read, again and again: it has gone. */
		idle = r == 1 && i == 0 ? idle + 1 : 0;
		if (idle > 100) {
			rc = scr_terminated(&scr, SIGHUP);
			goto out;
		}
	}
	crt_done();
out:
	cmdline_free();
	for (i = 0; i < PANE_N; i++)
		scr.pane[i].win = NULL;	/* freed with the screen */
	scr.popup = NULL;
	lesson_player_stop(s, NULL);
	free(scr.status);
	free(scr.popup_title);
	free(scr.popup_text);
	free(scr.step_result);
	free(scr.step_output);
	return (rc);
}
