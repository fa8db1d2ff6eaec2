/*
 * screen.c -- the full-screen simulator: the main loop, the layout and
 * the frame.  The keys are in keys.c, lesson playback in play.c, the
 * panes in view-*.c, and what they all share in core.c.
 *
 * The screen is tiled into panes (see core.h): a title bar, the
 * parameter panel and the law chooser with the readouts on top, the two
 * step-response plots below (or, after b, the Bode plots), the narration
 * of a lesson when one is playing, and the status line, which is also
 * the ':' line.  The loop sleeps in crt_wait() until a key or a signal,
 * handles every key that has arrived, and then draws one frame: only the
 * panes marked dirty are redrawn, and doupdate() sends the terminal only
 * the cells that differ.
 * Every change of state goes through cmd_execute(); after each command
 * the panes that show the state are marked, and the next frame redraws
 * them from the session.
 */

#include "config.h"

#include <sys/stat.h>

#include <errno.h>
#include <locale.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "model/model.h"

#include "tui/fmt.h"
#include "tui/lawtext.h"
#include "tui/screen.h"
#include "tui/policy.h"
#include "tui/statefile.h"
#include "cmdline.h"
#include "keys.h"
#include "play.h"
#include "view.h"

#define TOP_ROWS	11	/* parameters, law and readouts */
#define PARAM_COLS	25	/* the parameter panel, separator included */
#define NARR_MIN_COLS	120	/* below this the narration takes a plot's place */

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
		mvwaddstr(stdscr, y + 2, 0, "Enlarge it, or q quits;");
	if (y + 3 < scr->rows)
		mvwaddstr(stdscr, y + 3, 0, "steerlab --repl works in any size.");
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

	scr->relayout = 0;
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
	if (scr->s->player.lesson != NULL && nw == 0 && !scr->narr_hidden) {
		/* Narrow: the narration takes the plots' place, whole width. */
		scr_place(scr, PANE_PLOT_R, 0, 0, 0, 0);
		scr_place(scr, PANE_PLOT_AY, 0, 0, 0, 0);
		scr_place(scr, PANE_NARR, 1 + TOP_ROWS, 0, ph, scr->cols);
	} else {
		scr_place(scr, PANE_PLOT_R, 1 + TOP_ROWS, 0, ph, half);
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
	/* The key hints, longest first: the first that fits is shown. */
	static const char *const hints[] = {
		"? help  : command  q quit ", "? help  q quit ", "? help "
	};
	struct session *s = scr->s;
	char u[FMT_NUMLEN], df[FMT_NUMLEN], *text, *place;
	int i, tw, hw;

	wbkgdset(pw->win, ' ' | crt_attr(CRT_TITLE));
	werase(pw->win);
	wattrset(pw->win, crt_attr(CRT_TITLE));
	if (s->player.lesson != NULL && scr->pane[PANE_NARR].win != NULL &&
	    scr->pane[PANE_NARR].x == 0) {
		/* The narration has the whole width: where it is, up here. */
		place = view_narr_place(scr);
		xasprintf(&text, " %s%s", place, s->dirty ? "  [modified]" :
		    "");
		free(place);
	} else
		xasprintf(&text, " steerlab  %s  law %s  u %s m/s  %sf %s "
		    "deg%s", s->preset[0] != '\0' ? s->preset :
		    "(own vehicle)", lawtext_name(s->law.kind),
		    fmt_num(u, s->u), crt_glyph->delta,
		    fmt_num(df, s->df * 180.0 / MDL_PI),
		    s->dirty ? "  [modified]" : "");
	tw = crt_width(text);
	for (i = 0; i < 2 && tw + 1 + (int)strlen(hints[i]) > pw->w; i++)
		;
	hw = (int)strlen(hints[i]);
	wmove(pw->win, 0, 0);
	scr_addfit(pw->win, text, pw->w - hw - 1);
	mvwaddstr(pw->win, 0, pw->w - hw, hints[i]);
	free(text);
}

/* The status line: the last message, a question, or the key hints. */
static void
scr_draw_status(struct scr *scr, struct scr_pane_win *pw)
{
	werase(pw->win);
	wmove(pw->win, 0, 0);
	if (scr->asking_quit) {
		wattrset(pw->win, crt_attr(CRT_ERROR));
		scr_addfit(pw->win, "Unsaved changes: quit anyway? y quits, "
		    "other keys stay (:save FILE keeps them)", pw->w - 1);
		return;
	}
	if (scr->status != NULL && *scr->status != '\0') {
		wattrset(pw->win, crt_attr(scr->status_err ? CRT_ERROR :
		    CRT_STATUS));
		crt_addstr(pw->win, scr->status, pw->w - 1);
		return;
	}
	wattrset(pw->win, crt_attr(CRT_UNIT));
	if (scr->s->player.lesson != NULL && lesson_player_waiting(scr->s))
		crt_addstr(pw->win, "a or a number: answer  t whole step  "
		    "e explain  : command  ? help", pw->w - 1);
	else if (scr->s->player.lesson != NULL)
		crt_addstr(pw->win, "n next  N back  t whole step  "
		    "Tab pane  e explain  p pin  : command  ? help", pw->w - 1);
	else
		crt_addstr(pw->win, "Tab pane  j/k move  +/- change  "
		    "Enter edit  e explain  p pin  : command  ? help",
		    pw->w - 1);
}

/*
 * The completions readline offers, in columns on the rows above the
 * status line, as many rows as they need up to the plots' height (then
 * the last row says how many more there are).
 */
static void
scr_draw_matches(struct scr *scr)
{
	const char *m, *p, *nl;
	WINDOW *w;
	int n, maxw, cw, ncol, nrow, down, room, i, len;

	if ((m = cmdline_matches()) == NULL || scr->rows < 3)
		return;
	n = maxw = 0;
	for (p = m; p != NULL; p = nl != NULL ? nl + 1 : NULL) {
		nl = strchr(p, '\n');
		len = (int)(nl != NULL ? (size_t)(nl - p) : strlen(p));
		maxw = len > maxw ? len : maxw;
		n++;
	}
	cw = maxw + 2;
	ncol = (scr->cols - 1) / cw > 0 ? (scr->cols - 1) / cw : 1;
	down = nrow = (n + ncol - 1) / ncol;
	room = scr->rows - 2 - TOP_ROWS;	/* the plots' rows */
	if (nrow > room && room >= 2) {
		nrow = room;
		down = room - 1;	/* the last row says how many more */
	} else if (nrow > room)
		down = nrow = 1;
	if ((w = newwin(nrow, scr->cols, scr->rows - 1 - nrow, 0)) == NULL)
		return;
	wbkgdset(w, ' ' | crt_attr(CRT_SELECT));
	werase(w);
	wattrset(w, crt_attr(CRT_SELECT));
	/* Down the columns, as readline lists them. */
	for (i = 0, p = m; p != NULL && i < n; i++, p = nl != NULL ? nl + 1 :
	    NULL) {
		nl = strchr(p, '\n');
		len = (int)(nl != NULL ? (size_t)(nl - p) : strlen(p));
		if (i >= ncol * down) {
			mvwprintw(w, nrow - 1, 0, "... and %d more: type more "
			    "of the word", n - i);
			break;
		}
		wmove(w, i % down, (i / down) * cw);
		waddnstr(w, p, len < scr->cols - 1 ? len : scr->cols - 1);
	}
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
	/* A new drive (:drive): show it, from its start. */
	if ((s->drive != NULL && s->drive != scr->car_drive) ||
	    (s->course != NULL && s->course != scr->car_course)) {
		scr->car_drive = s->drive;
		scr->car_course = s->course;
		scr->car = 1;
		scr->bode = 0;
		scr->locus = 0;
		scr->handling = 0;
		scr->car_t = 0;
		scr->car_paused = 0;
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
			if (scr->car)
				view_car_path_draw(scr, pw);
			else if (scr->locus)
				view_locus_draw(scr, pw, 0);
			else if (scr->handling)
				view_handling_draw(scr, pw, 0);
			else if (scr->bode)
				view_bode_draw(scr, pw, 0);
			else
				view_plot_draw(scr, pw, RESP_R);
			break;
		case PANE_PLOT_AY:
			if (scr->car)
				view_car_draw(scr, pw);
			else if (scr->locus)
				view_locus_draw(scr, pw, 1);
			else if (scr->handling)
				view_handling_draw(scr, pw, 1);
			else if (scr->bode)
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

/* The first start of a user, before any state: where to begin. */
static const char scr_welcome[] =
    "steerlab simulates the car of SAE paper 880643 (Bernard, Vanderploeg "
    "and Shannan, 1988): a linear two-degree-of-freedom vehicle whose rear "
    "wheels may steer too.\n\n"
    "New here? Start with the first lesson: leave with q and run\n\n"
    "    steerlab --lesson 00\n\n"
    "or type :lesson 00 and Enter now. Lessons go step by step; n goes on, "
    "N goes back.\n\n"
    "On this screen, Tab moves between the parameters, the laws and the "
    "readouts, + and - change the selected value, e explains it and : runs "
    "any command.\n\n"
    "? lists every key and q quits; Esc closes this.";

/*
 * Is this the user's first start: no state directory yet?  It is made
 * now, so that the welcome is shown once.
 */
static int
scr_first_start(const struct session *s)
{
	struct stat sb;
	char *dir, *cause = NULL;
	int first;

	if (statefile_dir_name(&dir, &cause) != 0) {
		free(cause);
		return (0);
	}
	first = stat(dir, &sb) == -1 && errno == ENOENT;
	free(dir);
	if (first && policy_check_state(s, &cause) == 0 &&
	    statefile_dir(&dir, &cause) == 0)
		free(dir);
	free(cause);
	return (first);
}

/* A signal ended the screen: save what a hang-up would lose, and leave. */
static int
scr_terminated(struct scr *scr, int sig)
{
	char *cause = NULL;
	int saved;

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
	scr.car_drive = s->drive;
	scr.car_course = s->course;
	co.mono = opts->mono;
	co.ascii = opts->ascii;
	if (crt_init(&co, &why) != 0) {
		fprintf(stderr, "steerlab: %s\n", why);
		return (1);
	}
	scr.ascii = !crt_utf8;
	scr_layout(&scr);	/* the size, which the first step's output needs */
	/* A first start into a lesson needs no pointer to lesson 00. */
	if (scr_first_start(s) && s->opts.lesson == NULL)
		scr_popup(&scr, "Welcome to steerlab", scr_welcome);
	if (s->opts.lesson != NULL && !s->opts.check) {
		scr_lesson_start(&scr, s->opts.lesson);
		scr_layout(&scr);	/* with the narration pane */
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
		if (!scr.drawn_ok)
			scr_task_watch(&scr);	/* the state changed */
		if (scr.relayout)
			scr_layout(&scr);
		scr_frame(&scr);
		/* the car runs at a frame every view_car_frame_ms() */
		if ((r = crt_wait_ms(scr.car && !scr.car_paused && !scr.small ?
		    view_car_frame_ms() : -1)) < 0) {
			rc = scr_terminated(&scr, SIGHUP);
			goto out;
		}
		if (r == 0)
			view_car_tick(&scr);
		for (i = 0; !scr.quit; i++) {
			if ((c = crt_getkey()) == ERR)
				break;
			if (c == KEY_RESIZE)
				scr_layout(&scr);
			else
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
	view_car_free(&scr);
	free(scr.status);
	free(scr.popup_title);
	free(scr.popup_text);
	free(scr.step_result);
	free(scr.step_output);
	return (rc);
}
