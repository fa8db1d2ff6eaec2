/*
 * view.h -- the parts of the full-screen simulator and the state they
 * share.  screen.c owns the loop, the layout and the keys; each view-*.c
 * draws one kind of pane from the session, and screen-cmdline.c runs the
 * ':' line.  A view is redrawn only when it is marked dirty, and only
 * its window is refreshed, so that a keystroke sends the terminal no
 * more than the cells that changed.
 */

#ifndef STEERLAB_VIEW_H
#define STEERLAB_VIEW_H

#include <stdio.h>

#include "crt.h"
#include "lesson.h"
#include "model/model.h"
#include "session.h"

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
	WINDOW	*win;		/* NULL when not shown in this layout */
	int	 y, x, h, w;
	int	 dirty;
};

/* What the plots were drawn from, to know when to draw them again. */
struct scr_key {
	struct veh_params	veh;
	struct law		law;
	double			u, df;
};

struct scr {
	struct session		*s;
	int			 ascii;		/* no UTF-8 glyphs */
	int			 rows, cols;	/* terminal size */
	int			 small;		/* below SCR_MIN_W x SCR_MIN_H */
	struct scr_pane_win	 pane[PANE_N];

	enum scr_focus		 focus;
	int			 psel;		/* selected parameter */
	int			 lsel;		/* highlighted law */
	int			 rsel;		/* selected readout */

	int			 show_ref;	/* draw the front-steer reference */
	int			 bode;		/* the plots show the frequency response */
	int			 pinned;	/* a pinned curve exists */
	struct resp		 pin;		/* the pinned response */
	struct scr_key		 drawn;		/* state the panes show */
	int			 drawn_ok;

	char			*status;	/* status text, allocated */
	int			 status_err;	/* status is an error */
	int			 asking_quit;	/* "quit without saving?" shown */
	int			 quit;		/* leave the loop */

	/* A pop-up pager over the screen (help, explanations, output). */
	WINDOW			*popup;
	char			*popup_title;
	char			*popup_text;
	int			 popup_lines;
	int			 popup_top;

	/* The lesson being played is scr->s->player. */
	int			 step_ran;	/* the step's commands have run */
	char			*step_result;	/* last run's summary */
	char			*step_output;	/* what its commands printed */

	/* Measurements for STEERLAB_TTY_LOG. */
	FILE			*log;
	unsigned long		 frames;
};

/* screen.c */
void	scr_mark(struct scr *, enum scr_pane);
void	scr_mark_state(struct scr *);
void	scr_set_status(struct scr *, int err, const char *fmt, ...)
	    __attribute__((format(printf, 3, 4)));
int	scr_run_command(struct scr *, const char *line, int popup);
void	scr_popup(struct scr *, const char *title, const char *text);
/* Draw s in at most maxw cells, cut with an ellipsis; the cells used. */
int	scr_addfit(WINDOW *, const char *s, int maxw);

/* view-panel.c: parameters and the law chooser. */
int	view_param_count(void);
const char *view_param_name(int i);
void	view_param_draw(struct scr *, struct scr_pane_win *);
void	view_param_step(struct scr *, int dir, int coarse);
void	view_param_edit(struct scr *);
int	view_law_count(void);
const char *view_law_word(int i);
void	view_law_step(struct scr *, int dir, int coarse);
void	view_law_choose(struct scr *, int i);
void	view_law_edit(struct scr *);
int	view_law_index(const struct law *);

/* view-readout.c: the law line and the readouts. */
int	view_readout_count(void);
void	view_info_draw(struct scr *, struct scr_pane_win *);
void	view_readout_explain(struct scr *);

/* view-plot.c: the step responses. */
void	view_plot_draw(struct scr *, struct scr_pane_win *, enum resp_var);
int	view_plot_pin(struct scr *);
/* The columns a plot may fill in pw: fewer when a pane follows. */
int	view_plot_width(const struct scr *, const struct scr_pane_win *);
/* Render a plot and draw it in pw, each series in its role's attribute. */
struct plot_spec;
void	view_plot_show(struct scr_pane_win *, const struct plot_spec *,
	    const attr_t *role);

/* view-bode.c: the frequency response. */
void	view_bode_draw(struct scr *, struct scr_pane_win *, int phase);

/* view-narr.c: lesson narration. */
void	view_narr_draw(struct scr *, struct scr_pane_win *);
/* The whole text of the current step in a pop-up. */
void	view_narr_popup(struct scr *);

/* screen-cmdline.c: the ':' line, with readline underneath. */
typedef void (*cmdline_done_fn)(struct scr *, const char *line,
    void *arg);
void	cmdline_open(struct scr *, const char *prompt, const char *prefill,
	    cmdline_done_fn, void *arg);
int	cmdline_active(void);
void	cmdline_key(struct scr *, int key);
void	cmdline_cancel(struct scr *);
void	cmdline_draw(struct scr *, struct scr_pane_win *);
const char *cmdline_matches(void);
void	cmdline_free(void);

#endif /* STEERLAB_VIEW_H */
