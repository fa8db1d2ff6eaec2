/*
 * plot-int.h -- what the two files of the text-plot canvas share, the
 * canvas itself and the cells it is composed of.  Nothing outside
 * plot*.c includes it; plot.h is the API.
 *
 *	plot.c		the layout: ranges, ticks, rows, text; rendering
 *	plot-draw.c	drawing: the dot raster of each series, the frame,
 *			the curves, the labels and the legend
 */

#ifndef STEERLAB_PLOT_INT_H
#define STEERLAB_PLOT_INT_H

#include <stdint.h>

#include "plot.h"

#define TICK_MAX	64	/* ticks on one axis */
#define LABEL_MAX	40	/* bytes of one tick label */
#define LEGEND_GAP	3	/* spaces between legend entries */
#define TEXT_GAP	2	/* spaces between texts on one row */


/* What a cell holds, in increasing priority. */
enum {
	PRIO_EMPTY,
	PRIO_FRAME,
	PRIO_REF,
	PRIO_CURVE,
	PRIO_MARK,
	PRIO_TEXT
};

struct cell {
	uint32_t ch;		/* code point */
	unsigned char owner;	/* 0, or 1 + series */
	unsigned char prio;
};

struct tick {
	double pos;	/* in axis units: value, or its log10 */
	int at;		/* cell in the area: column or row */
	int lstart;	/* first column of the label, or -1 */
	char label[LABEL_MAX];
};

struct axis {
	double lo, hi;	/* graph range in axis units */
	int n;
	struct tick t[TICK_MAX];
};

/* Where everything goes; filled by layout(). */
struct canvas {
	const struct plot_spec *spec;
	int W, H;
	int ascii;
	struct cell *cell;	/* W * H */

	int title_row;	/* rows, or -1 when absent */
	int header_row;
	int axis_row;
	int tick_row;
	int xlabel_row;
	int legend_row;	/* first legend row below */
	int note_row;
	int legend_top;		/* legend in the header row */
	int xlabel_merged;	/* x label ends tick_row */
	int xlabel_own;		/* never merged: it hid ticks */

	int ax, ay;	/* area origin */
	int C, R;	/* area size in cells */
	int sx, sy;	/* dots per cell */
	struct axis x, y;
	double ylo, yhi;	/* y range to be ticked */
	double xlo, xhi;	/* x range (log10 if log) */
};

#define GLYPH_VLINE	0x2502
#define GLYPH_VTICK	0x2524
#define GLYPH_HLINE	0x2500
#define GLYPH_HTICK	0x252c
#define GLYPH_CORNER	0x2514
#define GLYPH_BRAILLE	0x2800
#define GLYPH_SAMPLE	0x2812	/* braille line sample for a lone series */
#define PLOT_PEN_CELLS	2	/* cells of a legend's pen */

/* plot.c */

/* The width of s in cells: one per code point. */
int pl_text_width(const char *s, int ascii);
/* Set a cell when p is at least its current priority. */
void pl_cell_put(struct canvas *cv, int row, int col, uint32_t ch,
	    int owner, int p);
/* Write at most maxw cells of s from (row, col) as text; returns the count. */
int pl_text_put(struct canvas *cv, int row, int col, const char *s,
	    int maxw);
/* Whether cells [col, col + w) of row hold no text yet. */
int pl_text_free(const struct canvas *cv, int row, int col, int w);
/*
 * Format v with four significant digits as %g would in the C locale,
 * whatever LC_NUMERIC the caller has set.
 */
void pl_fmt_value(char *buf, size_t len, double v);
/* The area row of value v on the y axis. */
int pl_y_row(const struct canvas *cv, double v);
/* The area column of position p (axis units) on the x axis. */
int pl_x_col(const struct canvas *cv, double p);
/* Draw the first character of s at (row, col) as text owned by owner. */
void pl_glyph_put(struct canvas *cv, int row, int col, const char *s,
	    int owner);
/* The cells of the legend pen of series i. */
int pl_legend_pen(const struct canvas *cv, int i,
    uint32_t pen[PLOT_PEN_CELLS]);
/* The width of legend entry i, or 0 when the series has no label. */
int pl_legend_entry_width(const struct canvas *cv, int i);
/* The width of the whole legend on one row. */
int pl_legend_width(const struct canvas *cv);

/* plot-draw.c */

/* Draw the frame: the y axis with its ticks, the x axis with its ticks. */
void pl_draw_frame(struct canvas *cv);
/*
 * Draw the curves: rasterize every series, then give each area cell to
 * the series with most dots there (the earlier one on a tie) and show the
 * union of all dots, with the reference levels' dashes beneath.
 */
void pl_draw_curves(struct canvas *cv, struct plot_grid *g);
/* Draw all the text: tick labels, header, title, x label, note, legend. */
void pl_draw_text(struct canvas *cv);

#endif /* STEERLAB_PLOT_INT_H */
