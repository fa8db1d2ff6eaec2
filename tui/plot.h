/*
 * plot.h -- text plots: series of (x, y) points rendered into a grid of
 * character cells, with axes, 1-2-5 ticks, units, reference levels and a
 * legend.  The REPL prints the grid; the TUI draws it, colouring each cell
 * by the series that owns it.  In ASCII mode every byte is ASCII; otherwise
 * braille cells (2x4 dots) give the curves their resolution.
 *
 * The layout, top to bottom: a title row (only when the title and the
 * y label do not share a line), a header row (y label at the left, the
 * title centred, the legend at the right when it fits there), the plot
 * area with the y tick labels on its left, the x axis, the x tick labels,
 * the x label (centred on its own row, or at the right of the tick row
 * when height is short), the legend rows (when it did not fit in the
 * header) and the note.  Rows with nothing to show are left out.  What
 * is left for the curves must be at least 3 rows by 8 columns, or the
 * plot is refused with a message saying so; 10 rows or more read well.
 *
 * Ranges: x spans the finite data, widened to whole ticks (whole decades
 * on a log axis).  y spans the finite data and the reference levels,
 * widened to whole ticks; it also takes in 0 when the data lies within
 * half its magnitude of it (0 < min <= max / 2, or the mirror image), so
 * a step response from rest always shows its start.  With clip set, y
 * spans [ymin, ymax] (widened to whole ticks) instead: what lies beyond
 * is cut off, a '^' or 'v' marks where a curve leaves or enters at the
 * edge, and reference levels outside are not drawn.  With box set the
 * ranges take in that box too, so that the frames of an animation keep
 * their axes.  With equal set (a path on the road) a metre is as long
 * across as up, a cell taken as twice as high as wide: the shorter range
 * is widened about its middle, the axes end at the data rather than at
 * whole ticks, and the ticks inside are kept; stretch draws y that many
 * times larger than x instead (a lane change, flat at equal scales).  Points are joined in the
 * order given; a non-finite sample breaks the line.  A series without a
 * label carries no markers.
 *
 * Ticks are 1-2-5 multiples; their labels all carry the decimals the step
 * needs (0.0 0.5 1.0), or share an exponent (2e7) for very large or small
 * values.  A log x axis labels each decade, and 2 and 5 where room.
 * Reference levels are dashed lines labelled on the line, at the end
 * that hides fewer curve cells.  In UTF-8 mode with several series, each
 * curve carries its pen character as a marker every few columns, so the
 * legend reads without colour.
 *
 * Where series cross, a cell goes to the series with the most dots in it,
 * the one listed first on a tie: list the curve to be seen on top first.
 *
 * Text is drawn as one cell per code point: labels should hold narrow
 * characters only.  Control characters and malformed UTF-8 become '?',
 * and so does every non-ASCII character in ASCII mode.  Numbers are
 * formatted without regard to the locale.
 */

#ifndef STEERLAB_PLOT_H
#define STEERLAB_PLOT_H

#include <stddef.h>

#define PLOT_MAX_SERIES	8
#define PLOT_MAX_HLINES	4

#define PLOT_MIN_WIDTH	20	/* smaller sizes are refused */
#define PLOT_MIN_HEIGHT	6
#define PLOT_MAX_WIDTH	1000	/* larger sizes are refused */
#define PLOT_MAX_HEIGHT	1000

/* The pen of series i in ASCII mode, and its marker in UTF-8 mode. */
#define PLOT_PENS	"*#o+x%@&"

struct plot_series {
	const double *x, *y;	/* n points; NaN or Inf ones skipped */
	size_t n;
	const char *label;	/* legend text, or NULL: not in it */
};

/*
 * A labelled point: its glyph drawn over the curves in the series'
 * colour, its text beside it, at the right or else at the left, where
 * that stays inside the area and clear of other text (else left out).
 * Marks do not widen the ranges: one outside the area is not drawn.
 */
#define PLOT_MAX_MARKS	256

struct plot_mark {
	double x, y;		/* in data units */
	const char *glyph;	/* one narrow character (UTF-8 allowed) */
	const char *text;	/* label beside it, or NULL */
	int series;		/* its colour: a series index, or -1 */
};

struct plot_spec {
	int width, height;		/* whole plot in cells */
	int ascii;			/* only ASCII bytes */
	const char *title;		/* or NULL */
	const char *xlabel;		/* with unit: "t [s]" */
	const char *ylabel;		/* with unit: "r [deg/s]" */
	int nseries;			/* 0 to PLOT_MAX_SERIES */
	struct plot_series series[PLOT_MAX_SERIES];
	int nhlines;			/* dashed reference levels */
	double hline[PLOT_MAX_HLINES];
	const char *hlabel[PLOT_MAX_HLINES];	/* NULL: value */
	const char *note;		/* one line under the plot */
	int xlog;			/* log10 x axis: needs x > 0 */
	int clip;			/* y fixed to [ymin, ymax] */
	double ymin, ymax;		/* used only with clip */
	int equal;			/* equal scales on x and y (a
					   cell twice as high as wide);
					   not with xlog or clip */
	double stretch;			/* with equal: a metre up drawn
					   this many times one across
					   (0 or 1: equal) */
	int box;			/* the ranges take in at least: */
	double bx0, bx1, by0, by1;	/* x and y from, to */
	int nmarks;			/* 0 to PLOT_MAX_MARKS, drawn in order */
	const struct plot_mark *marks;
};

/*
 * The rendered plot: height lines of NUL-terminated UTF-8 text, and for
 * each cell the series that owns it (0: frame, text or empty; 1 + i:
 * series i; a legend pen too), for colour.  Lines carry no trailing
 * spaces, so a line may be shorter than width; owner[] covers the full
 * width * height.  Text strings left NULL or empty are not shown.
 */
struct plot_grid {
	int width, height;
	char **line;
	unsigned char *owner;	/* width * height, row-major */
	int area_x, area_y;	/* first curve column, row */
	int area_w, area_h;	/* and their number */
	size_t nclipped;	/* with clip: samples beyond y axis */
};

/* A zeroed spec of width by height cells, its title and axis labels. */
void plot_spec_init(struct plot_spec *, int width, int height, int ascii,
	    const char *title, const char *xlabel, const char *ylabel);
/*
 * Render spec into grid; returns 0, or -1 with *cause an allocated
 * message (too small, bad data) and grid holding nothing to free.
 */
int plot_render(const struct plot_spec *, struct plot_grid *, char **cause);
/* Free what plot_render allocated; safe on a zeroed or freed grid. */
void plot_free(struct plot_grid *);

/*
 * A polyline grown point by point, NaN between its pieces, for one
 * series; zeroed, it is empty.  plot_poly_free gives the points back.
 */
struct plot_poly {
	double *x, *y;
	size_t n, cap;
};

/*
 * A body seen from above: the lengths ahead of and behind its centre,
 * its half width and the length of a pointed nose (0: square) [m].
 */
struct plot_body {
	double front, rear, halfw, nose;
};

void plot_poly_add(struct plot_poly *, double x, double y);
void plot_poly_break(struct plot_poly *);
void plot_poly_free(struct plot_poly *);
void plot_poly_series(struct plot_series *, const struct plot_poly *,
	    const char *label);
void plot_poly_body(struct plot_poly *, const struct plot_body *, double x,
	    double y, double th, double k);

#endif /* STEERLAB_PLOT_H */
