/*
 * keys.c -- the key table of the full screen, as tmux keeps its key
 * bindings: each row binds keys in one table to an action, and says
 * how the help pop-up lists them.  A key is looked up in the tables
 * that apply, in order: always (Ctrl-L), then the pop-up's when one is
 * shown, the lesson's while one is played, the car view's while it is
 * shown, and the screen's.  A pop-up takes only its own keys: any
 * other closes it and then does what it does on the screen beneath, so
 * that nothing typed over one is lost.  The ':' line and the quit
 * question take their keys before any table.
 */

#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tui/cmd.h"
#include "tui/fmt.h"
#include "cmdline.h"
#include "keys.h"
#include "play.h"
#include "view.h"

enum scr_keytable {
	KT_ALWAYS,	/* whatever is shown */
	KT_SMALL,	/* the window is too small */
	KT_POPUP,	/* a pop-up is shown */
	KT_CAR,		/* the path and the car are shown */
	KT_LESSON,	/* a lesson is played */
	KT_SCREEN	/* the screen itself */
};

/* How the help lists a row. */
enum scr_keyhelp {
	KH_NONE,	/* not at all */
	KH_ROW,		/* on a row of its own, the keys in a column */
	KH_SHORT,	/* on a row of its own, the text right after the keys */
	KH_JOIN		/* after the row before, on the same line */
};

#define SCR_KEYS_MAX	4

struct scr_binding {
	enum scr_keytable table;
	int key[SCR_KEYS_MAX];	/* 0 ends the list */
	void			(*fn)(struct scr *, int arg);
	int arg;
	enum scr_keyhelp how;
	const char *section;	/* a section starts here, or NULL */
	const char *keys;	/* the keys as the help names them */
	const char *help;	/* a newline continues it a row down */
};

#define CTRL(c)		((c) & 0x1f)
#define HELP_KEYS_W	15	/* the keys column, after the sections */
#define HELP_SECT_W	8	/* the sections column */

static char *scr_keys_help(void);

void
scr_quit_request(struct scr *scr)
{
	if (!scr->s->dirty) {
		scr->quit = 1;
		return;
	}
	scr->asking_quit = 1;
	scr_mark(scr, PANE_STATUS);
}

/* q: quit, asking first about unsaved work. */
static void
key_quit(struct scr *scr, int arg)
{
	(void)arg;
	scr_quit_request(scr);
}

/* Ctrl-L: send the whole screen again. */
static void
key_repaint(struct scr *scr, int arg)
{
	(void)arg;
	clearok(curscr, TRUE);
	scr_mark_all(scr);
}

/* ? F1: the keys. */
static void
key_help(struct scr *scr, int arg)
{
	char *text;

	(void)arg;
	text = scr_keys_help();
	scr_popup(scr, "steerlab keys", text);
	free(text);
}

/* Does line play the lesson's step again (lesson again, lesson r)? */
static int
key_line_again(const char *line)
{
	size_t len;

	if (!cmd_line_is(line, "lesson"))
		return (0);
	line += strspn(line, " \t");
	line += strcspn(line, " \t;");
	line += strspn(line, " \t");
	len = strcspn(line, " \t;");
	if (!((len == 5 && strncmp(line, "again", 5) == 0) ||
	    (len == 1 && *line == 'r')))
		return (0);
	line += len;
	return (line[strspn(line, " \t")] == '\0');	/* nothing after it */
}

/*
 * A line typed at ':' has arrived.  A question that waits opens its
 * prompt again after an answer or on a new step; after another command
 * (:show L while working the answer out) the status line keeps what the
 * command said, and a reopens the prompt.
 */
static void
key_typed(struct scr *scr, const char *line, void *arg)
{
	const struct lesson *l = scr->s->player.lesson;
	int step = scr->s->player.step, moved, answer = cmd_line_is(line, "answer");
	int waited = lesson_player_waiting(scr->s);

	(void)arg;
	if (l != NULL && key_line_again(line)) {
		/* As n plays a step: its figure shown, its transcript f's. */
		scr_step_go(scr, step, 0);
		return;
	}
	if (waited)
		scr_answer_run(scr, line);	/* keeps what the step prints */
	else
		scr_run_command(scr, line, 1);
	moved = scr->s->player.lesson != NULL &&
	    (scr->s->player.lesson != l || scr->s->player.step != step);
	if (moved)
		scr_step_arrived(scr);	/* :lesson NAME, next, back */
	if (moved || answer || (!waited && lesson_player_waiting(scr->s)))
		scr_step_ask(scr);	/* not yet, the next question, again */
}

/* In a lesson, a: the prompt of the question that waits. */
static void
key_answer(struct scr *scr, int arg)
{
	(void)arg;
	if (scr->s->player.lesson == NULL ||
	    lesson_player_waiting(scr->s) == 0) {
		scr_set_status(scr, 0, "no question waits for an answer in "
		    "this step");
		return;
	}
	scr_step_ask(scr);
}

/* In a lesson, h: the next hint of the question or the task. */
static void
key_hint(struct scr *scr, int arg)
{
	(void)arg;
	scr_hint(scr);
}

/* ':': the command line. */
static void
key_command(struct scr *scr, int arg)
{
	(void)arg;
	cmdline_open(scr, ":", NULL, key_typed, NULL);
}

/* Set the focus and redraw the panes whose highlight moves. */
static void
key_focus_set(struct scr *scr, int f)
{
	scr->focus = (enum scr_focus)f;
	if (scr->focus == FOCUS_LAW)
		scr->lsel = view_law_index(&scr->s->law);
	scr_mark(scr, PANE_PARAM);
	scr_mark(scr, PANE_INFO);
}

/* Tab Shift-Tab: the next (d = 1) or previous (-1) pane. */
static void
key_focus_next(struct scr *scr, int d)
{
	key_focus_set(scr, ((int)scr->focus + d + FOCUS_N) % FOCUS_N);
}

/* Up/Down: move the selection in the focused pane by d. */
static void
key_move(struct scr *scr, int d)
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

/* Left/Right: the previous, next law; the other readout column. */
static void
key_side(struct scr *scr, int d)
{
	if (scr->focus == FOCUS_PARAM)
		return;
	key_move(scr, scr->focus == FOCUS_READOUT ?
	    d * (view_readout_count() / 2) : d);
}

/* + - > <: change the selected value a fine (|d| = 1) or coarse step. */
static void
key_change(struct scr *scr, int d)
{
	int dir = d > 0 ? 1 : -1, coarse = d == 2 || d == -2;

	if (scr->focus == FOCUS_LAW)
		view_law_step(scr, dir, coarse);
	else if (scr->focus == FOCUS_PARAM)
		view_param_step(scr, dir, coarse);
	else
		scr_set_status(scr, 1, "readouts are computed, not set: "
		    "Tab to the parameters to change the car");
}

/* Enter: type a value, choose or edit the law, or explain a readout. */
static void
key_enter(struct scr *scr, int arg)
{
	(void)arg;
	if (scr->focus == FOCUS_PARAM)
		view_param_edit(scr);
	else if (scr->focus == FOCUS_LAW) {
		if (scr->lsel != view_law_index(&scr->s->law))
			view_law_choose(scr, scr->lsel);
		else
			view_law_edit(scr);
	} else
		view_readout_explain(scr);
}

/* e: explain the selected parameter or readout. */
static void
key_explain(struct scr *scr, int arg)
{
	(void)arg;
	if (scr->focus == FOCUS_PARAM)
		view_param_explain(scr);
	else
		view_readout_explain(scr);
}

/* Redraw both plots. */
static void
key_mark_plots(struct scr *scr)
{
	scr_mark(scr, PANE_PLOT_R);
	scr_mark(scr, PANE_PLOT_AY);
}

/* r R: show or hide the front-steer reference. */
static void
key_reference(struct scr *scr, int arg)
{
	(void)arg;
	scr->show_ref = !scr->show_ref;
	scr_set_status(scr, 0, "front-steer reference %s",
	    scr->show_ref ? "shown" : "hidden");
	key_mark_plots(scr);
}

/*
 * T: hold the time axis of the step responses where it is, or free it:
 * the setting t_end, as :set t_end would set it.
 */
static void
key_time_hold(struct scr *scr, int arg)
{
	char num[FMT_NUMLEN], *line;

	(void)arg;
	xasprintf(&line, "set t_end %s s", scr->s->t_end > 0.0 ? "0" :
	    fmt_num(num, view_plot_span(scr)));
	if (scr_run_command(scr, line, 0) == 0) {
		if (scr->s->t_end > 0.0)
			scr_set_status(scr, 0, "time axis held at %s s, "
			    "whatever the speed (t_end; T frees it)",
			    fmt_num(num, scr->s->t_end));
		else
			scr_set_status(scr, 0, "time axis follows the response "
			    "again (t_end 0)");
	}
	free(line);
	key_mark_plots(scr);
}

/* b B: the step responses or the Bode plots. */
static void
key_bode(struct scr *scr, int arg)
{
	(void)arg;
	scr->bode = !scr->bode;
	scr->car = 0;
	scr->locus = 0;
	scr->handling = 0;
	scr_set_status(scr, 0, "%s", scr->bode ? "Bode plots: gain and "
	    "phase of r/df and Ay/df, 0.1 to 10 Hz (b: step responses)" :
	    "step responses (b: Bode plots)");
	key_mark_plots(scr);
}

/* c C: the step responses, or the path and the car. */
static void
key_car(struct scr *scr, int arg)
{
	(void)arg;
	scr->car = !scr->car;
	scr->bode = 0;
	scr->locus = 0;
	scr->handling = 0;
	scr->car_paused = 0;
	scr_set_status(scr, 0, "%s", scr->car ? "the path and the car "
	    "(Space: pause, Left/Right: step; :drive chooses the manoeuvre)" :
	    "step responses (c: the path and the car)");
	key_mark_plots(scr);
}

/* x X: the step responses, or the poles and the gain against speed. */
static void
key_locus(struct scr *scr, int arg)
{
	(void)arg;
	scr->locus = !scr->locus;
	scr->bode = 0;
	scr->car = 0;
	scr->handling = 0;
	scr_set_status(scr, 0, "%s", scr->locus ? "the poles against speed, "
	    "1 to 60 m/s (@: at u; +/- on u moves them), and r_ss/df "
	    "against speed (x: step responses)" : "step responses (x: the "
	    "poles against speed)");
	key_mark_plots(scr);
}

/* d D: the step responses, or the handling diagram. */
static void
key_handling(struct scr *scr, int arg)
{
	(void)arg;
	scr->handling = !scr->handling;
	scr->bode = 0;
	scr->car = 0;
	scr->locus = 0;
	scr_set_status(scr, 0, "%s", scr->handling ? "the handling "
	    "diagram and df - L/R at u (d: step responses)" : "step "
	    "responses (d: the handling diagram)");
	key_mark_plots(scr);
}

/* Space: pause the car, or let it run on. */
static void
key_car_pause(struct scr *scr, int arg)
{
	(void)arg;
	scr->car_paused = !scr->car_paused;
	key_mark_plots(scr);
}

/* Left, Right: pause and step the car a frame back or on. */
static void
key_car_step(struct scr *scr, int dir)
{
	view_car_step(scr, dir);
}

/* p P: pin the curves, or unpin them. */
static void
key_pin(struct scr *scr, int arg)
{
	int rc;

	(void)arg;
	if ((rc = view_plot_pin(scr)) > 0)
		scr_set_status(scr, 0, "curves pinned as %s: the next change "
		    "is drawn against them (show pins)",
		    scr->s->pins[scr->s->npins - 1].label);
	else if (rc == 0)
		scr_set_status(scr, 0, "pin removed");
	key_mark_plots(scr);
}

/* Esc q in a pop-up: close it. */
static void
key_popup_close(struct scr *scr, int arg)
{
	(void)arg;
	scr_popup_close(scr);
}

/* A key that does nothing where it is bound (Left/Right in a pop-up). */
static void
key_none(struct scr *scr, int arg)
{
	(void)scr;
	(void)arg;
}

/* Scroll the pop-up by n lines, or n pages when n is 100 or more. */
static void
key_popup_scroll(struct scr *scr, int n)
{
	int page = scr->rows - 4;

	if (n >= 100 || n <= -100)
		n = n / 100 * page;
	scr_popup_scroll(scr, n);
}

/* In a lesson, n Space: the next step, once this one's task is done. */
static void
key_step_next(struct scr *scr, int arg)
{
	(void)arg;
	scr_step_go(scr, scr->s->player.step + 1, 1);
}

/* In a lesson, N Backspace: the step before. */
static void
key_step_back(struct scr *scr, int arg)
{
	(void)arg;
	scr_step_go(scr, scr->s->player.step - 1, 0);
}

/* In a lesson, q: leave it. */
static void
key_lesson_leave(struct scr *scr, int arg)
{
	(void)arg;
	scr_lesson_stop(scr);
}

/* In a lesson, t: the whole step in a pop-up. */
static void
key_step_text(struct scr *scr, int arg)
{
	(void)arg;
	view_narr_popup(scr);
}

/* In a lesson, g: the plots or the narration, where they share room. */
static void
key_narr_swap(struct scr *scr, int arg)
{
	(void)arg;
	scr->narr_hidden = !scr->narr_hidden;
	scr->relayout = 1;
	scr_set_status(scr, 0, "%s", scr->narr_hidden ? "the plots: g shows "
	    "the lesson again" : "the lesson: g shows the plots");
}

/* In a lesson, f: what the step's commands printed. */
static void
key_step_output(struct scr *scr, int arg)
{
	(void)arg;
	if (scr->step_output != NULL)
		scr_popup(scr, "what this step computed", scr->step_output);
	else
		scr_set_status(scr, 0, "this step printed nothing");
}

/* Every key, in the order the help lists them. */
static const struct scr_binding scr_bindings[] = {
	{ KT_SMALL, { 'q' }, key_quit, 0, KH_NONE, NULL, NULL, NULL },

	{ KT_SCREEN, { '\t' }, key_focus_next, 1, KH_NONE, NULL, NULL, NULL },
	{ KT_SCREEN, { KEY_BTAB }, key_focus_next, -1, KH_ROW, "Move",
	  "Tab Shift-Tab", "next, previous pane" },
	{ KT_SCREEN, { 'v' }, key_focus_set, FOCUS_PARAM, KH_NONE, NULL,
	  NULL, NULL },
	{ KT_SCREEN, { 'l' }, key_focus_set, FOCUS_LAW, KH_NONE, NULL, NULL,
	  NULL },
	{ KT_SCREEN, { 'o' }, key_focus_set, FOCUS_READOUT, KH_JOIN, NULL,
	  "v l o", "vehicle, law, output" },
	{ KT_SCREEN, { KEY_UP, 'k' }, key_move, -1, KH_NONE, NULL, NULL,
	  NULL },
	{ KT_SCREEN, { KEY_DOWN, 'j' }, key_move, 1, KH_ROW, NULL,
	  "Up/Down k/j", "select a parameter, a law or a readout" },
	{ KT_SCREEN, { KEY_LEFT, 'h' }, key_side, -1, KH_NONE, NULL, NULL,
	  NULL },
	{ KT_SCREEN, { KEY_RIGHT }, key_side, 1, KH_ROW, NULL, "Left/Right",
	  "the previous, next law; the other readout column" },

	{ KT_SCREEN, { '+', '=' }, key_change, 1, KH_NONE, NULL, NULL, NULL },
	{ KT_SCREEN, { '-', '_' }, key_change, -1, KH_ROW, "Change", "+ -",
	  "the selected value a fine step" },
	{ KT_SCREEN, { '>', '.', KEY_PPAGE }, key_change, 2, KH_NONE, NULL,
	  NULL, NULL },
	{ KT_SCREEN, { '<', ',', KEY_NPAGE }, key_change, -2, KH_ROW, NULL,
	  "> < PgUp PgDn", "a coarse step (law pane: k of the const law)" },
	{ KT_SCREEN, { '\r', '\n', KEY_ENTER }, key_enter, 0, KH_ROW, NULL,
	  "Enter", "type a value with a unit (1.2 m, 90 km/h); law\n"
	  "pane: edit the law's points; readouts: explain" },
	{ KT_SCREEN, { ':' }, key_command, 0, KH_ROW, NULL, ":",
	  "any command (Tab completes, Esc cancels)" },

	{ KT_SCREEN, { 'e' }, key_explain, 0, KH_ROW, "Look", "e",
	  "explain the selected parameter or readout" },
	{ KT_SCREEN, { 'r', 'R' }, key_reference, 0, KH_ROW, NULL, "r R",
	  "show or hide the front-steer reference curves" },
	{ KT_SCREEN, { 'p', 'P' }, key_pin, 0, KH_ROW, NULL, "p P",
	  "pin the curves to compare the next change; unpin" },
	{ KT_SCREEN, { 'T' }, key_time_hold, 0, KH_ROW, NULL, "T",
	  "hold the time axis (t_end); again: free it" },
	{ KT_SCREEN, { 'b', 'B' }, key_bode, 0, KH_SHORT, NULL, "b B",
	  "Bode plots" },
	{ KT_SCREEN, { 'c', 'C' }, key_car, 0, KH_JOIN, NULL, "c C",
	  "the car" },
	{ KT_SCREEN, { 'x', 'X' }, key_locus, 0, KH_JOIN, NULL, "x X",
	  "the poles" },
	{ KT_SCREEN, { 'd', 'D' }, key_handling, 0, KH_JOIN, NULL, "d D",
	  "handling" },
	{ KT_CAR, { ' ' }, key_car_pause, 0, KH_NONE, NULL, NULL, NULL },
	{ KT_CAR, { KEY_LEFT }, key_car_step, -1, KH_NONE, NULL, NULL, NULL },
	{ KT_CAR, { KEY_RIGHT }, key_car_step, 1, KH_SHORT, "Car",
	  "Space Left/Right", "the path and the car: pause, step 0.1 s" },
	{ KT_ALWAYS, { CTRL('l') }, key_repaint, 0, KH_SHORT, NULL, "Ctrl-L",
	  "repaint" },
	{ KT_SCREEN, { '?', KEY_F(1) }, key_help, 0, KH_JOIN, NULL, "? F1",
	  "this help" },
	{ KT_SCREEN, { 0 }, NULL, 0, KH_JOIN, NULL, "Ctrl-Z",
	  "suspend (fg: back)" },

	{ KT_LESSON, { 'n', ' ' }, key_step_next, 0, KH_SHORT, "Lesson",
	  "n Space", "next step" },
	{ KT_LESSON, { 'N', KEY_BACKSPACE, 127, 8 }, key_step_back, 0,
	  KH_JOIN, NULL, "N Backspace", "back" },
	{ KT_LESSON, { 'a' }, key_answer, 0, KH_JOIN, NULL, "a 0-9",
	  "answer" },
	{ KT_LESSON, { 'h' }, key_hint, 0, KH_JOIN, NULL, "h", "hint" },
	{ KT_LESSON, { 't' }, key_step_text, 0, KH_SHORT, NULL, "t",
	  "whole step" },
	{ KT_LESSON, { 'f' }, key_step_output, 0, KH_JOIN, NULL, "f",
	  "what it computed" },
	{ KT_LESSON, { 0 }, NULL, 0, KH_JOIN, NULL, ":lesson again",
	  "run again" },
	{ KT_LESSON, { 'g' }, key_narr_swap, 0, KH_NONE, NULL, NULL, NULL },
	{ KT_LESSON, { 'q' }, key_lesson_leave, 0, KH_NONE, NULL, NULL, NULL },

	{ KT_SCREEN, { 'q' }, key_quit, 0, KH_ROW, "Leave", "q",
	  "quit, asking first if there are unsaved changes;\n"
	  "in a lesson, leave the lesson (Ctrl-C quits)" },

	{ KT_POPUP, { KEY_DOWN }, key_popup_scroll, 1, KH_NONE, NULL, NULL,
	  NULL },
	{ KT_POPUP, { KEY_UP }, key_popup_scroll, -1, KH_NONE, NULL, NULL,
	  NULL },
	{ KT_POPUP, { KEY_LEFT, KEY_RIGHT }, key_none, 0, KH_NONE, NULL, NULL,
	  NULL },
	{ KT_POPUP, { 27, 'q' }, key_popup_close, 0, KH_NONE, NULL, NULL,
	  NULL },
	{ KT_POPUP, { KEY_NPAGE, ' ' }, key_popup_scroll, 100, KH_NONE, NULL,
	  NULL, NULL },
	{ KT_POPUP, { KEY_PPAGE }, key_popup_scroll, -100, KH_NONE, NULL,
	  NULL, NULL },
};

#define SCR_NBINDINGS	(sizeof scr_bindings / sizeof scr_bindings[0])

/* The last line of the help: the pop-up's own keys. */
static const char scr_keys_popup_help[] =
    "Pop-up  Up/Down Space PgUp scroll, Esc q close; other keys close, act";

/* The row of table t that binds key c, or NULL. */
static const struct scr_binding *
scr_key_find(enum scr_keytable t, int c)
{
	const struct scr_binding *b;
	int i;

	if (c == 0)
		return (NULL);
	for (b = scr_bindings; b < scr_bindings + SCR_NBINDINGS; b++) {
		if (b->table != t || b->fn == NULL)
			continue;
		for (i = 0; i < SCR_KEYS_MAX && b->key[i] != 0; i++)
			if (b->key[i] == c)
				return (b);
	}
	return (NULL);
}

/* Run what table t binds to c; 0 if it binds nothing. */
static int
scr_key_run(struct scr *scr, enum scr_keytable t, int c)
{
	const struct scr_binding *b;

	if ((b = scr_key_find(t, c)) == NULL)
		return (0);
	b->fn(scr, b->arg);
	return (1);
}

void
scr_key(struct scr *scr, int c)
{
	if (scr_key_run(scr, KT_ALWAYS, c))
		return;
	if (scr->small) {
		scr_key_run(scr, KT_SMALL, c);
		return;
	}
	if (scr->popup_text != NULL) {
		if (scr_key_run(scr, KT_POPUP, c))
			return;
		scr_popup_close(scr);	/* and the key acts beneath */
	}
	if (cmdline_active() && cmdline_key(scr, c))
		return;	/* else the line gave the key up: it acts here */
	if (scr->asking_quit) {
		scr->asking_quit = 0;
		scr_mark(scr, PANE_STATUS);
		if (c == 'y' || c == 'Y')
			scr->quit = 1;
		return;
	}
	scr_clear_status(scr);
	/* a digit while a question waits is the start of its answer */
	if (scr->s->player.lesson != NULL && scr_step_ask_key(scr, c))
		return;
	/* in a lesson Space goes on; the car still steps with Left, Right */
	if (scr->s->player.lesson != NULL && scr_key_run(scr, KT_LESSON, c))
		return;
	if (scr->car && scr_key_run(scr, KT_CAR, c))
		return;
	scr_key_run(scr, KT_SCREEN, c);
}

/* Add a row's help text, its continuation rows indented by indent. */
static void
scr_keys_help_text(struct buf *b, const char *help, int indent)
{
	const char *nl;

	while ((nl = strchr(help, '\n')) != NULL) {
		buf_add(b, help, (size_t)(nl - help));
		buf_printf(b, "\n%*s", indent, "");
		help = nl + 1;
	}
	buf_adds(b, help);
}

/* The help pop-up's text, made from the key table; allocated. */
static char *
scr_keys_help(void)
{
	const struct scr_binding *k;
	struct buf b = { NULL, 0, 0 };
	const char *sect;

	for (k = scr_bindings; k < scr_bindings + SCR_NBINDINGS; k++) {
		if (k->how == KH_NONE)
			continue;
		if (k->how == KH_JOIN) {
			buf_printf(&b, "   %s  ", k->keys);
			scr_keys_help_text(&b, k->help, HELP_SECT_W +
			    HELP_KEYS_W);
			continue;
		}
		if (b.len > 0)
			buf_adds(&b, "\n");
		sect = k->section != NULL ? k->section : "";
		if (k->how == KH_SHORT)
			buf_printf(&b, "%-*s%s  ", HELP_SECT_W, sect, k->keys);
		else
			buf_printf(&b, "%-*s%-*s", HELP_SECT_W, sect,
			    HELP_KEYS_W, k->keys);
		scr_keys_help_text(&b, k->help, HELP_SECT_W + HELP_KEYS_W);
	}
	buf_printf(&b, "\n%s", scr_keys_popup_help);
	return (b.p);
}
