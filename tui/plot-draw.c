/*
 * plot-draw.c -- drawing a laid-out canvas: each series goes as lines
 * between its points into a dot raster of its own, whose cells are then
 * composed with the others by priority (see plot.c); the frame, the
 * reference-level labels, the legend and the texts go around them.
 */

#include "config.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "plot-int.h"
#include "util.h"

/* The dot of a braille cell at row r (0-3), column c (0-1). */
static const unsigned char braille_bit[4][2] = {
	{ 0x01, 0x08 }, { 0x02, 0x10 }, { 0x04, 0x20 }, { 0x40, 0x80 }
};

/* The dot raster that series are drawn into, one series at a time. */
struct raster {
	int C, dw, dh, sx, sy, clip, xlog;
	double x0, xs, y0, y1, ys;	/* y0, y1: the y axis ends */
	double cache_lo, cache_hi;	/* x bounds of log dot column */
	int cache_ix;
	unsigned char *mask;		/* the current series' cells */
	unsigned char *top, *bot;	/* clip marks per column: 1 + series */
	int owner;
	size_t nclipped;
};

/* Set dot (ix, iy), which lies inside the raster. */
static void
dot_set(struct raster *r, int ix, int iy)
{
	unsigned char bit;

	bit = r->sx == 1 ? 1 : braille_bit[iy & 3][ix & 1];
	r->mask[(iy / r->sy) * r->C + ix / r->sx] |= bit;
}

/* Draw a line of dots between two dots inside the raster (Bresenham). */
static void
dot_line(struct raster *r, int x0, int y0, int x1, int y1)
{
	int dx = abs(x1 - x0), dy = -abs(y1 - y0);
	int stepx = x0 < x1 ? 1 : -1, stepy = y0 < y1 ? 1 : -1;
	int err = dx + dy, e2;

	for (;;) {
		dot_set(r, x0, y0);
		if (x0 == x1 && y0 == y1)
			break;
		e2 = 2 * err;
		if (e2 >= dy) {
			err += dy;
			x0 += stepx;
		}
		if (e2 <= dx) {
			err += dx;
			y0 += stepy;
		}
	}
}

/* Round a dot coordinate into [0, n). */
static int
dot_round(double f, int n)
{
	int i;

	if (f < 0)
		return (0);
	if (f > n - 1)
		return (n - 1);
	i = (int)(f + 0.5);
	return (i > n - 1 ? n - 1 : i);
}

/* Mark where a clipped curve meets the top or bottom edge. */
static void
clip_mark(struct raster *r, double fx, double fy)
{
	int col = dot_round(fx, r->dw) / r->sx;

	if (fy < 0)
		r->top[col] = (unsigned char)r->owner;
	else
		r->bot[col] = (unsigned char)r->owner;
}

/*
 * Draw the segment between two mapped points (the same point for a lone
 * one), clipped to the raster's height, marking where it leaves or
 * enters.
 */
static void
segment(struct raster *r, double ax, double ay, double bx, double by,
    int first)
{
	double lo = -0.5, hi = r->dh - 0.5, t0, t1, ta, tb;
	int ain, bin;

	ain = ay >= lo && ay < hi;
	bin = by >= lo && by < hi;
	if (ain && bin) {
		dot_line(r, dot_round(ax, r->dw), dot_round(ay, r->dh),
		    dot_round(bx, r->dw), dot_round(by, r->dh));
		return;
	}
	if (first && !ain)
		clip_mark(r, ax, ay);
	if (ay == by)
		return;
	ta = (lo - ay) / (by - ay);
	tb = (hi - ay) / (by - ay);
	t0 = ta < tb ? ta : tb;
	t1 = ta < tb ? tb : ta;
	if (t0 < 0)
		t0 = 0;
	if (t1 > 1)
		t1 = 1;
	if (t0 > t1)
		return;
	dot_line(r, dot_round(ax + t0 * (bx - ax), r->dw),
	    dot_round(ay + t0 * (by - ay), r->dh),
	    dot_round(ax + t1 * (bx - ax), r->dw),
	    dot_round(ay + t1 * (by - ay), r->dh));
	if (!ain)
		clip_mark(r, ax + t0 * (bx - ax), ay);
	if (!bin)
		clip_mark(r, ax + t1 * (bx - ax), by);
}

/*
 * The dot column of log axis value x (> 0).  Consecutive samples mostly
 * fall in the same column, so the column's bounds are kept and log10 is
 * only taken when x leaves them.
 */
static double
log_dot(struct raster *r, double x)
{
	double f;
	int ix;

	if (x >= r->cache_lo && x < r->cache_hi)
		return (r->cache_ix);
	f = (log10(x) - r->x0) * r->xs;
	ix = dot_round(f, r->dw);
	r->cache_ix = ix;
	r->cache_lo = ix == 0 ? 0 : pow(10.0, r->x0 + (ix - 0.5) / r->xs);
	r->cache_hi = ix == r->dw - 1 ? INFINITY :
	    pow(10.0, r->x0 + (ix + 0.5) / r->xs);
	return (ix);
}

/* Draw one series into r->mask, skipping points that are not finite. */
static void
raster_series(struct raster *r, const struct plot_series *s)
{
	double px = 0, py = 0, fx, fy, x, y;
	size_t j;
	int have = 0, ix, iy, pix = 0, piy = 0;

	r->cache_lo = r->cache_hi = 0;
	for (j = 0; j < s->n; j++) {
		x = s->x[j];
		y = s->y[j];
		if (!isfinite(x) || !isfinite(y)) {
			have = 0;
			continue;
		}
		fx = r->xlog ? log_dot(r, x) : (x - r->x0) * r->xs;
		fy = (r->y1 - y) * r->ys;
		if (!r->clip) {
			ix = dot_round(fx, r->dw);
			iy = dot_round(fy, r->dh);
			if (!have)
				dot_set(r, ix, iy);
			else if (ix != pix || iy != piy)
				dot_line(r, pix, piy, ix, iy);
			pix = ix;
			piy = iy;
			have = 1;
			continue;
		}
		if (fy < -1e9)
			fy = -1e9;
		else if (fy > 1e9)
			fy = 1e9;
		if (y > r->y1 || y < r->y0)
			r->nclipped++;
		if (!have)
			segment(r, fx, fy, fx, fy, 1);
		else
			segment(r, px, py, fx, fy, 0);
		px = fx;
		py = fy;
		have = 1;
	}
}

/* The number of bits set in b. */
static int
popcount8(unsigned char b)
{
	int n = 0;

	for (; b != 0; b &= b - 1)
		n++;
	return (n);
}

/* Draw the frame: the y axis with its ticks, the x axis with its ticks. */
void
pl_draw_frame(struct canvas *cv)
{
	int a = cv->ascii, r, c, i;

	for (r = 0; r < cv->R; r++)
		pl_cell_put(cv, cv->ay + r, cv->ax - 1, a ? '|' : GLYPH_VLINE,
		    0, PRIO_FRAME);
	for (i = 0; i < cv->y.n; i++)
		pl_cell_put(cv, cv->ay + cv->y.t[i].at, cv->ax - 1,
		    a ? '+' : GLYPH_VTICK, 0, PRIO_FRAME);
	pl_cell_put(cv, cv->axis_row, cv->ax - 1, a ? '+' : GLYPH_CORNER, 0,
	    PRIO_FRAME);
	for (c = 0; c < cv->C; c++)
		pl_cell_put(cv, cv->axis_row, cv->ax + c, a ? '-' : GLYPH_HLINE,
		    0, PRIO_FRAME);
	for (i = 0; i < cv->x.n; i++)
		pl_cell_put(cv, cv->axis_row, cv->ax + cv->x.t[i].at,
		    a ? '+' : GLYPH_HTICK, 0, PRIO_FRAME);
}

/* Set r up to draw into the area of cv; the masks are given per series. */
static void
raster_init(struct raster *r, const struct canvas *cv, unsigned char *top,
    unsigned char *bot)
{
	memset(r, 0, sizeof *r);
	r->C = cv->C;
	r->sx = cv->sx;
	r->sy = cv->sy;
	r->dw = cv->C * cv->sx;
	r->dh = cv->R * cv->sy;
	r->clip = cv->spec->clip;
	r->xlog = cv->spec->xlog;
	r->x0 = cv->x.lo;
	r->xs = (r->dw - 1) / (cv->x.hi - cv->x.lo);
	r->y0 = cv->y.lo;
	r->y1 = cv->y.hi;
	r->ys = (r->dh - 1) / (cv->y.hi - cv->y.lo);
	r->top = top;
	r->bot = bot;
}

/* Dash the reference levels within the y range into the dots of ref. */
static void
refs_dash(const struct canvas *cv, const struct raster *r, unsigned char *ref)
{
	const struct plot_spec *sp = cv->spec;
	unsigned char bits;
	int i, c, iy;

	for (i = 0; i < sp->nhlines; i++) {
		double v = sp->hline[i];

		if (!isfinite(v) || v < cv->y.lo || v > cv->y.hi)
			continue;
		iy = dot_round((cv->y.hi - v) * r->ys, r->dh);
		bits = cv->sy == 1 ? 1 :
		    braille_bit[iy & 3][0] | braille_bit[iy & 3][1];
		for (c = 0; c < cv->C; c++)
			if (c % 3 != 2)
				ref[(iy / cv->sy) * cv->C + c] |= bits;
	}
}

/*
 * Give each area cell to the series with most dots there (the earlier
 * one on a tie), showing the union of all dots over the reference dashes.
 */
static void
curves_compose(struct canvas *cv, const unsigned char *masks,
    const unsigned char *ref, size_t ncell)
{
	const struct plot_spec *sp = cv->spec;
	unsigned char bits, u;
	int i, c, row, best, bestn, n;
	uint32_t ch;

	for (row = 0; row < cv->R; row++) {
		for (c = 0; c < cv->C; c++) {
			size_t k = (size_t)row * cv->C + c;

			best = -1;
			bestn = 0;
			u = 0;
			for (i = 0; i < sp->nseries; i++) {
				if ((bits = masks[(size_t)i * ncell + k]) == 0)
					continue;
				u |= bits;
				n = popcount8(bits);
				if (n > bestn) {
					best = i;
					bestn = n;
				}
			}
			if (best >= 0) {
				ch = cv->ascii ?
				    (unsigned char)PLOT_PENS[best] :
				    GLYPH_BRAILLE | u | ref[k];
				pl_cell_put(cv, cv->ay + row, cv->ax + c, ch,
				    best + 1, PRIO_CURVE);
			} else if (ref[k] != 0) {
				ch = cv->ascii ? '-' : GLYPH_BRAILLE | ref[k];
				pl_cell_put(cv, cv->ay + row, cv->ax + c, ch, 0,
				    PRIO_REF);
			}
		}
	}
}

/*
 * Draw a series dotted, against the first one's solid line: each cell
 * keeps one column of its braille dots, the left one, the right one's
 * moved into it, so that a level line shows every other dot and a
 * steep one stays whole.  In ASCII every cell carries the series' pen.
 */
static void
curves_dot(unsigned char *mask, size_t ncell)
{
	size_t k;

	for (k = 0; k < ncell; k++)
		mask[k] = (unsigned char)((mask[k] & 0x47) |
		    ((mask[k] & 0x38) >> 3) | ((mask[k] & 0x80) >> 1));
}

/*
 * Markers name the series in UTF-8 mode, staggered between them;
 * a series without a label is named nowhere, so it has none.
 */
static void
curves_mark(struct canvas *cv, const unsigned char *masks, size_t ncell)
{
	const struct plot_spec *sp = cv->spec;
	int S = cv->C / 5 < 8 ? 8 : cv->C / 5;
	int i, c, row, lo, hi;

	for (i = 0; i < sp->nseries; i++) {
		if (sp->series[i].label == NULL ||
		    sp->series[i].label[0] == '\0')
			continue;
		for (c = S / 2 + i * S / sp->nseries; c < cv->C; c += S) {
			lo = hi = -1;
			for (row = 0; row < cv->R; row++) {
				if (masks[(size_t)i * ncell +
				    (size_t)row * cv->C + c] == 0)
					continue;
				if (lo < 0)
					lo = row;
				hi = row;
			}
			if (lo >= 0)
				pl_cell_put(cv, cv->ay + (lo + hi) / 2,
				    cv->ax + c, (unsigned char)PLOT_PENS[i],
				    i + 1, PRIO_MARK);
		}
	}
}

/*
 * Draw the curves: rasterize every series, then give each area cell to
 * the series with most dots there (the earlier one on a tie) and show the
 * union of all dots, with the reference levels' dashes beneath.
 */
void
pl_draw_curves(struct canvas *cv, struct plot_grid *g)
{
	const struct plot_spec *sp = cv->spec;
	struct raster r;
	size_t ncell = (size_t)cv->C * cv->R;
	unsigned char *masks, *ref, *top, *bot;
	int i, c;

	masks = xcalloc((size_t)(sp->nseries + 1) * ncell + 2 * cv->C, 1);
	ref = masks + (size_t)sp->nseries * ncell;
	top = ref + ncell;
	bot = top + cv->C;

	raster_init(&r, cv, top, bot);
	for (i = 0; i < sp->nseries; i++) {
		r.mask = masks + (size_t)i * ncell;
		r.owner = i + 1;
		raster_series(&r, &sp->series[i]);
	}
	g->nclipped = r.nclipped;
	if (!cv->ascii)
		for (i = 1; i < sp->nseries; i++)
			curves_dot(masks + (size_t)i * ncell, ncell);
	refs_dash(cv, &r, ref);
	curves_compose(cv, masks, ref, ncell);
	if (!cv->ascii && sp->nseries > 1)
		curves_mark(cv, masks, ncell);
	for (c = 0; c < cv->C; c++) {
		if (top[c] != 0)
			pl_cell_put(cv, cv->ay, cv->ax + c, '^', top[c],
			    PRIO_MARK);
		if (bot[c] != 0)
			pl_cell_put(cv, cv->ay + cv->R - 1, cv->ax + c, 'v',
			    bot[c], PRIO_MARK);
	}
	free(masks);
}

/* The number of cells in [col, col + w) of row owned by a series. */
static int
curve_cells(const struct canvas *cv, int row, int col, int w)
{
	int i, n = 0;

	for (i = col; i < col + w; i++)
		if (cv->cell[row * cv->W + i].owner != 0)
			n++;
	return (n);
}

/*
 * Label each reference level on its row, at whichever end of the area
 * hides fewer curve cells (the right on a tie), with a space of margin.
 */
static void
draw_hline_labels(struct canvas *cv)
{
	const struct plot_spec *sp = cv->spec;
	char buf[64];
	const char *s;
	int i, row, w, lcol, rcol, col;

	for (i = 0; i < sp->nhlines; i++) {
		double v = sp->hline[i];

		if (!isfinite(v) || v < cv->y.lo || v > cv->y.hi)
			continue;
		row = cv->ay + pl_y_row(cv, v);
		if ((s = sp->hlabel[i]) == NULL) {
			pl_fmt_value(buf, sizeof buf, v);
			s = buf;
		}
		w = pl_text_width(s, cv->ascii) + 1;
		if (w > cv->C)
			w = cv->C;
		lcol = cv->ax;
		rcol = cv->ax + cv->C - w;
		if (curve_cells(cv, row, lcol, w) <
		    curve_cells(cv, row, rcol, w))
			col = pl_text_free(cv, row, lcol, w) ? lcol : rcol;
		else
			col = pl_text_free(cv, row, rcol, w) ? rcol : lcol;
		if (!pl_text_free(cv, row, col, w))
			continue;
		if (col == rcol) {
			pl_cell_put(cv, row, col, ' ', 0, PRIO_TEXT);
			pl_text_put(cv, row, col + 1, s, w - 1);
		} else {
			pl_text_put(cv, row, col, s, w - 1);
			pl_cell_put(cv, row, col + w - 1, ' ', 0, PRIO_TEXT);
		}
	}
}

/* Draw legend entries from first on, in one row from col; returns the end. */
static int
draw_legend_row(struct canvas *cv, int row, int col, int first, int last)
{
	const struct plot_spec *sp = cv->spec;
	uint32_t pen[PLOT_PEN_CELLS];
	int i, k, n, w;

	for (i = first; i <= last; i++) {
		if (pl_legend_entry_width(cv, i) == 0)
			continue;
		n = pl_legend_pen(cv, i, pen);
		for (k = 0; k < n; k++)
			pl_cell_put(cv, row, col + k, pen[k], i + 1, PRIO_TEXT);
		col += n + 1;
		w = pl_text_put(cv, row, col, sp->series[i].label, cv->W - col);
		col += w + LEGEND_GAP;
	}
	return (col - LEGEND_GAP);
}

/* Draw the legend: at the right of the header, or wrapped at the bottom. */
static void
draw_legend(struct canvas *cv)
{
	int i, w, used, row, first;

	if (cv->legend_top) {
		draw_legend_row(cv, cv->header_row,
		    cv->W - pl_legend_width(cv), 0, cv->spec->nseries - 1);
		return;
	}
	if (cv->legend_row < 0)
		return;
	row = cv->legend_row;
	used = 0;
	first = 0;
	for (i = 0; i < cv->spec->nseries; i++) {
		if ((w = pl_legend_entry_width(cv, i)) == 0)
			continue;
		if (used > 0 && used + LEGEND_GAP + w > cv->W) {
			draw_legend_row(cv, row++, 0, first, i - 1);
			first = i;
			used = w;
		} else
			used += (used > 0 ? LEGEND_GAP : 0) + w;
	}
	draw_legend_row(cv, row, 0, first, cv->spec->nseries - 1);
}

/*
 * The marks, in order, each glyph with its label beside it (right, or
 * else left) inside the area and clear of other text: an earlier mark
 * keeps its cells, so the marks that matter most come first.
 */
static void
draw_marks(struct canvas *cv)
{
	const struct plot_spec *sp = cv->spec;
	const struct plot_mark *m;
	int i, row, col, w, at;
	double px;

	for (i = 0; i < sp->nmarks; i++) {
		m = &sp->marks[i];
		if (!isfinite(m->x) || !isfinite(m->y) ||
		    (sp->xlog && !(m->x > 0)))
			continue;
		px = sp->xlog ? log10(m->x) : m->x;
		col = pl_x_col(cv, px);
		row = pl_y_row(cv, m->y);
		if (col < 0 || col >= cv->C || row < 0 || row >= cv->R ||
		    !pl_text_free(cv, cv->ay + row, cv->ax + col, 1))
			continue;
		pl_glyph_put(cv, cv->ay + row, cv->ax + col, m->glyph,
		    m->series >= 0 ? 1 + m->series : 0);
		if ((w = pl_text_width(m->text, cv->ascii)) == 0)
			continue;
		at = cv->ax + col + 1;
		if (col + 1 + w > cv->C ||
		    !pl_text_free(cv, cv->ay + row, at, w)) {
			at = cv->ax + col - w;
			if (col - w < 0 ||
			    !pl_text_free(cv, cv->ay + row, at, w))
				continue;
		}
		pl_text_put(cv, cv->ay + row, at, m->text, w);
	}
}

/* Draw all the text: tick labels, header, title, x label, note, legend. */
void
pl_draw_text(struct canvas *cv)
{
	const struct plot_spec *sp = cv->spec;
	int i, w, col, lw, wy, wt, tcol, xl = -1;

	lw = cv->ax - 2;
	for (i = 0; i < cv->y.n; i++) {
		w = (int)strlen(cv->y.t[i].label);
		pl_text_put(cv, cv->ay + cv->y.t[i].at, lw - w,
		    cv->y.t[i].label, w);
	}

	w = pl_text_width(sp->xlabel, cv->ascii);
	if (cv->xlabel_merged && w > 0) {
		xl = w > cv->W ? 0 : cv->W - w;
		pl_text_put(cv, cv->tick_row, xl, sp->xlabel, cv->W);
	} else if (cv->xlabel_row >= 0) {
		col = cv->ax + (cv->C - w) / 2;
		if (col + w > cv->W)
			col = cv->W - w;
		pl_text_put(cv, cv->xlabel_row, col < 0 ? 0 : col, sp->xlabel,
		    cv->W);
	}
	for (i = 0; i < cv->x.n; i++) {
		struct tick *t = &cv->x.t[i];

		w = (int)strlen(t->label);
		if (t->lstart < 0)
			continue;
		if (xl >= 0 && t->lstart + w + TEXT_GAP > xl)
			continue;
		pl_text_put(cv, cv->tick_row, t->lstart, t->label, w);
	}

	wy = pl_text_width(sp->ylabel, cv->ascii);
	wt = pl_text_width(sp->title, cv->ascii);
	if (cv->title_row >= 0) {
		tcol = wt >= cv->W ? 0 : (cv->W - wt) / 2;
		pl_text_put(cv, cv->title_row, tcol, sp->title, cv->W);
	}
	if (cv->header_row >= 0) {
		pl_text_put(cv, cv->header_row, 0, sp->ylabel, cv->W);
		if (wt > 0 && cv->title_row < 0) {
			int minc = wy > 0 ? wy + TEXT_GAP : 0;
			int maxc = cv->W - wt;

			if (cv->legend_top)
				maxc -= pl_legend_width(cv) + LEGEND_GAP;
			tcol = (cv->W - wt) / 2;
			if (tcol > maxc)
				tcol = maxc;
			if (tcol < minc)
				tcol = minc;
			pl_text_put(cv, cv->header_row, tcol, sp->title,
			    cv->W - tcol);
		}
	}
	draw_legend(cv);
	if (cv->note_row >= 0)
		pl_text_put(cv, cv->note_row, 0, sp->note, cv->W);
	draw_hline_labels(cv);
	draw_marks(cv);
}
