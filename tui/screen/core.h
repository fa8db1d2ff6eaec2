/*
 * core.h -- the state of the full-screen simulator and the small core
 * that every part of it uses: marking panes for the next frame, the
 * status line, pop-ups, and running commands.  screen.c owns the loop,
 * the layout and the frame; keys.c the key table; play.c lesson
 * playback; each view-*.c draws one kind of pane; cmdline.c runs the
 * ':' line.  They all call down into this core, never up: a view marks
 * a pane and the next frame draws it.
 */

#ifndef STEERLAB_SCREEN_CORE_H
#define STEERLAB_SCREEN_CORE_H

#include <stdio.h>

#include "model/model.h"
#include "tui/course.h"
#include "tui/crt.h"
#include "tui/lesson/lesson.h"
#include "tui/manoeuvre.h"
#include "tui/out.h"
#include "tui/session.h"
#include "tui/util.h"

/* Smallest usable window, in cells. */
#define SCR_MIN_W	80
#define SCR_MIN_H	20

enum scr_pane {
	PANE_TITLE,	/* title bar */
	PANE_PARAM,	/* vehicle, speed and steer parameters */
	PANE_INFO,	/* law chooser and readouts */
	PANE_PLOT_R,	/* yaw-rate step response */
	PANE_PLOT_AY,	/* lateral-acceleration step response */
	PANE_NARR,	/* lesson narration */
	PANE_STATUS,	/* status line and ':' line */
	PANE_N
};

enum scr_focus {
	FOCUS_PARAM,
	FOCUS_LAW,
	FOCUS_READOUT,
	FOCUS_N
};

struct scr_pane_win {
	WINDOW *win;	/* NULL when not shown in this layout */
	int y, x, h, w;
	int dirty;
};

/* The adaptive fine step of + and - (view-panel.c). */
struct scr_adapt {
	int param;	/* the parameter it is for */
	int dir;	/* the last press: 1, -1, or 0: none */
	int run;	/* presses the same way since a turn */
	double step;	/* the step [display unit] */
	double value;	/* the value the last press gave */
};

/* What the plots were drawn from, to know when to draw them again. */
struct scr_key {
	struct veh_params veh;
	struct law law;
	double u, df;
};

/* A step response the plots draw: what it is computed from. */
struct scr_curve {
	struct veh_params veh;
	struct tyre ty;
	struct law law;
	double u;		/* speed [m/s] */
	double df;		/* front steer step [rad] */
};

/* The drive the car view shows, and what it was computed from. */
struct scr_car {
	struct drv_set set;
	int have;			/* set holds a drive */
	struct scr_key key;		/* the state it was driven at */
	struct tyre tyre;		/* and its tyre */
	struct drive_man man;
	double time;			/* --time of that drive, 0: default */
	int ref;			/* it has the front-steer reference */
	struct drv_carscale scale;	/* the car's, over the whole drive */
	char why[160];			/* why there is none, when !have */
};

/* The course the car view runs, and the state it was driven at. */
struct scr_crs {
	struct crs_set set;
	int have;			/* set holds a run */
	struct scr_key key;		/* the state it was driven at */
	struct tyre tyre;		/* and its tyre */
	struct crs_spec spec;		/* the course, line and driver */
	double W;			/* the width it was driven at [m] */
	int ref;			/* it has the front-steer reference */
	char why[160];			/* why there is none, when !have */
};

struct scr {
	struct session *s;
	int ascii;	/* no UTF-8 glyphs */
	int rows, cols;	/* terminal size */
	int small;	/* below SCR_MIN_W x SCR_MIN_H */
	struct scr_pane_win pane[PANE_N];

	enum scr_focus focus;
	int psel;		/* selected parameter */
	int lsel;		/* highlighted law */
	int rsel;		/* selected readout */
	struct scr_adapt adapt;	/* the step of + and - */

	int show_ref;		/* draw the front-steer reference */
	int bode;		/* the plots show the frequency response */
	int car;		/* the plots show the path and the car */
	int locus;		/* the plots show the poles and the gain against speed */
	int handling;		/* the plots show the handling diagram */
	int car_paused;		/* the car stands still */
	double car_t;		/* the car's time on the path [s] */
	const void *car_drive;	/* the last drive seen (s->drive) */
	struct scr_car cv;	/* view-car.c's drive */
	const void *car_course;	/* the last course seen (s->course) */
	struct scr_crs crs;	/* view-course.c's run */
	int pinned;		/* a pinned curve exists */
	struct scr_curve pin;	/* the pinned response */
	struct scr_key drawn;	/* state the panes show */
	int drawn_ok;

	char *status;		/* status text, allocated */
	int status_err;		/* status is an error */
	int asking_quit;	/* "quit without saving?" shown */
	int quit;		/* leave the loop */
	int relayout;		/* tile the screen afresh first */

	/* A pop-up pager over the screen (help, explanations, output). */
	WINDOW *popup;
	char *popup_title;
	char *popup_text;
	int popup_lines;
	int popup_top;

	/* The lesson being played is scr->s->player. */
	int step_ran;		/* the step's commands have run */
	int task_done;		/* its task has been seen done */
	int answered;		/* a question of it was answered */
	int narr_hidden;	/* g: the plots in its place */
	char *step_result;	/* last run's summary */
	char *step_output;	/* what its commands printed */

	/* Measurements for STEERLAB_TTY_LOG. */
	FILE *log;
	unsigned long frames;
};

/* Redraw pane p in the next frame. */
void scr_mark(struct scr *, enum scr_pane p);
/* Redraw every pane in the next frame. */
void scr_mark_all(struct scr *);
/* The session has changed: redraw what shows it. */
void scr_mark_state(struct scr *);
/* Say something on the status line (err: in the error colour). */
void scr_set_status(struct scr *, int err, const char *fmt, ...)
	    __attribute__((format(printf, 3, 4)));
/* Clear the status line, for the key hints. */
void scr_clear_status(struct scr *);
/*
 * Run a line of commands on the session and say on the status line what
 * came of it; output of more than one line goes in a pop-up if popup is
 * set.  0, or -1 when a command failed.
 */
int scr_run_command(struct scr *, const char *line, int popup);
/* The same, with what the line printed left in *output (allocated). */
int scr_run_output(struct scr *, const char *line, int popup,
	    char **output);
/* An out that collects what commands print, at the pop-up's width. */
void scr_out(struct scr *, struct out *, struct buf *);

/* Show text in a pop-up pager over the screen. */
void scr_popup(struct scr *, const char *title, const char *text);
/* Close the pop-up and repaint what it covered. */
void scr_popup_close(struct scr *);
/* Scroll the pop-up by n lines (negative: up). */
void scr_popup_scroll(struct scr *, int n);
/* Draw the pop-up, sized to its text and the screen. */
void scr_popup_draw(struct scr *);

/* Draw s in at most maxw cells, cut with an ellipsis; the cells used. */
int scr_addfit(WINDOW *, const char *s, int maxw);

#endif /* STEERLAB_SCREEN_CORE_H */
