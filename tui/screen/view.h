/*
 * view.h -- the panes of the full screen.  Each view-*.c draws one kind
 * of pane from the session and, for the panes a student works in, turns
 * keys into commands; they call the core (core.h) and the ':' line,
 * never the loop.  A view is redrawn only when it is marked dirty, and
 * only its window is refreshed, so that a keystroke sends the terminal
 * no more than the cells that changed.
 */

#ifndef STEERLAB_SCREEN_VIEW_H
#define STEERLAB_SCREEN_VIEW_H

#include "core.h"

/* view-panel.c: parameters and the law chooser. */
int view_param_count(void);
void view_param_draw(struct scr *, struct scr_pane_win *);
void view_param_step(struct scr *, int dir, int coarse);
void view_param_edit(struct scr *);
/* Explain the selected parameter in a pop-up: what it is, its equations. */
void view_param_explain(struct scr *);
int view_law_count(void);
const char *view_law_word(int i);
void view_law_step(struct scr *, int dir, int coarse);
void view_law_choose(struct scr *, int i);
void view_law_edit(struct scr *);
int view_law_index(const struct law *);

/* view-readout.c: the law line and the readouts. */
int view_readout_count(void);
void view_info_draw(struct scr *, struct scr_pane_win *);
void view_readout_explain(struct scr *);

/* view-plot.c: the step responses. */
void view_plot_draw(struct scr *, struct scr_pane_win *, enum resp_var);
/* p: pin the car (pin.h) as pinN, or remove the newest pin: 1, 0, -1. */
int view_plot_pin(struct scr *);
/* The time span of the step-response plots [s]: t_end (T) or the model's. */
double view_plot_span(const struct scr *);
/* The columns a plot may fill in pw: fewer when a pane follows. */
int view_plot_width(const struct scr *, const struct scr_pane_win *);
/* Render a plot and draw it in pw, each series in its role's attribute. */
struct plot_spec;
/* A zeroed spec to fill pw, with its title and axis labels. */
void view_plot_spec(const struct scr *, const struct scr_pane_win *,
	    struct plot_spec *, const char *title, const char *xlabel,
	    const char *ylabel);
void view_plot_show(struct scr_pane_win *, const struct plot_spec *,
	    const attr_t *role);

/* Draw a rendered plot into pw, each series' cells in its role's attribute. */
struct plot_grid;
void view_grid_draw(struct scr_pane_win *, const struct plot_grid *,
	    const attr_t *role, int nseries);
/*
 * The laws the car view drives: the session's and, when the reference is
 * shown and the law steers the rear, front steer; how many.
 */
int view_car_laws(const struct scr *, struct law laws[2],
	    char names[2][DRV_LAWNAME]);
/* Say in the pane why nothing can be drawn: what, then why, in red. */
void view_pane_error(struct scr_pane_win *, const char *what,
	    const char *why);
/* Draw a rendered grid and free it, or its error and free cause. */
void view_grid_show(struct scr_pane_win *, struct plot_grid *, int rc,
	    char *cause, const attr_t *role, int nseries);

/* view-car.c: the path of the manoeuvre and the car from above. */
void view_car_path_draw(struct scr *, struct scr_pane_win *);
void view_car_draw(struct scr *, struct scr_pane_win *);
/* The next frame of the animation, when it runs. */
void view_car_tick(struct scr *);
/* Pause and step the time one frame back (dir -1) or on (1). */
void view_car_step(struct scr *, int dir);
/* The time between frames [ms]. */
int view_car_frame_ms(void);
/* Free the car view's drive and course. */
void view_car_free(struct scr *);

/* view-course.c: an ISO 3888 course in the car view. */
/* Is the view on a course (the last drive was of one)? */
int view_course_on(const struct scr *);
void view_course_path_draw(struct scr *, struct scr_pane_win *);
void view_course_figures_draw(struct scr *, struct scr_pane_win *);
/* The run's length [s], driving again if the state changed; -1: no run. */
double view_course_span(struct scr *);
void view_course_free(struct scr *);

/* view-bode.c: the frequency response. */
void view_bode_draw(struct scr *, struct scr_pane_win *, int phase);

/* view-locus.c: the poles (gains = 0) or the yaw-rate gain against speed. */
void view_locus_draw(struct scr *, struct scr_pane_win *, int gains);

/* view-handling.c: the handling diagram (steer = 0) or df - L/R at u. */
void view_handling_draw(struct scr *, struct scr_pane_win *, int steer);

/* view-narr.c: lesson narration. */
void view_narr_draw(struct scr *, struct scr_pane_win *);
/* Where the lesson is: "2/5 heading  (title)"; allocated. */
char *view_narr_place(const struct scr *);
/*
 * The pop-up of an answer: the comparison, then explain (the step's
 * words on it, or NULL), then the evidence, its long tables cut to
 * VIEW_TABLE_ROWS rows evenly spaced (f shows them whole); allocated.
 */
char *view_narr_answer(const char *text, const char *explain);
/* Text with its tables cut as view_narr_answer cuts them; allocated. */
char *view_narr_cut_tables(const char *text);
#define VIEW_TABLE_ROWS	12
/* The whole text of the current step in a pop-up. */
void view_narr_popup(struct scr *);

#endif /* STEERLAB_SCREEN_VIEW_H */
