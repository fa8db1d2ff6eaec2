/*
 * plot.c -- the text-plot canvas.  A plot is laid out row by row, its
 * ticks are chosen to fit the space (1-2-5 steps, Heckbert's loose
 * labelling), each series is drawn as lines between its points into a
 * dot raster of its own (2x4 braille dots per cell, or one dot per cell in
 * ASCII), and the cells are then composed by priority: text beats curve
 * markers, markers beat curves, curves beat reference levels, and those
 * beat the frame.  A cell shared by several series goes to the one with
 * the most dots in it, the one listed first on a tie (so series 0 is
 * drawn on top).
 */

#include "config.h"

#include <locale.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot.h"
#include "util.h"

#define TICK_MAX	64	/* ticks on one axis */
#define LABEL_MAX	40	/* bytes of one tick label */
#define AREA_MIN_COLS	8	/* plot area must be at least this */
#define AREA_MIN_ROWS	3	/* room for three y ticks */
#define AREA_SHORT_ROWS	6	/* below this the x label joins the ticks */
#define LEGEND_GAP	3	/* spaces between legend entries */
#define TEXT_GAP	2	/* spaces between texts on one row */
#define STEP_TRIES	3	/* tick steps weighed against each other */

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
	uint32_t	ch;		/* code point */
	unsigned char	owner;		/* 0, or 1 + series */
	unsigned char	prio;
};

struct tick {
	double	pos;			/* in axis units: value, or its log10 */
	int	at;			/* cell in the area: column or row */
	int	lstart;			/* first column of the label, or -1 */
	char	label[LABEL_MAX];
};

struct axis {
	double		lo, hi;		/* graph range in axis units */
	int		n;
	struct tick	t[TICK_MAX];
};

/* Where everything goes; filled by layout(). */
struct canvas {
	const struct plot_spec	*spec;
	int			 W, H;
	int			 ascii;
	struct cell		*cell;		/* W * H */

	int			 title_row;	/* rows, or -1 when absent */
	int			 header_row;
	int			 axis_row;
	int			 tick_row;
	int			 xlabel_row;
	int			 legend_row;	/* first legend row below */
	int			 note_row;
	int			 legend_top;	/* legend in the header row */
	int			 xlabel_merged;	/* x label ends tick_row */

	int			 ax, ay;	/* area origin */
	int			 C, R;		/* area size in cells */
	int			 sx, sy;	/* dots per cell */
	struct axis		 x, y;
	double			 ylo, yhi;	/* y range to be ticked */
	double			 xlo, xhi;	/* x range (log10 if log) */
};

/* The dot of a braille cell at row r (0-3), column c (0-1). */
static const unsigned char braille_bit[4][2] = {
	{ 0x01, 0x08 }, { 0x02, 0x10 }, { 0x04, 0x20 }, { 0x40, 0x80 }
};

#define GLYPH_VLINE	0x2502
#define GLYPH_VTICK	0x2524
#define GLYPH_HLINE	0x2500
#define GLYPH_HTICK	0x252c
#define GLYPH_CORNER	0x2514
#define GLYPH_BRAILLE	0x2800
#define GLYPH_SAMPLE	0x2812	/* braille line sample for a lone series */

/* Decode the next code point of *sp, turning what cannot be shown into '?'. */
static uint32_t
text_next(const char **sp, int ascii)
{
	const unsigned char	*s = (const unsigned char *)*sp;
	uint32_t		 c;
	int			 n, i;

	if (s[0] == 0)
		return (0);
	if (s[0] < 0x80) {
		(*sp)++;
		return (s[0] < 0x20 || s[0] == 0x7f ? '?' : s[0]);
	}
	if ((s[0] & 0xe0) == 0xc0) {
		n = 1;
		c = s[0] & 0x1f;
	} else if ((s[0] & 0xf0) == 0xe0) {
		n = 2;
		c = s[0] & 0x0f;
	} else if ((s[0] & 0xf8) == 0xf0) {
		n = 3;
		c = s[0] & 0x07;
	} else {
		(*sp)++;
		return ('?');
	}
	for (i = 1; i <= n; i++) {
		if ((s[i] & 0xc0) != 0x80) {
			*sp += i;
			return ('?');
		}
		c = c << 6 | (s[i] & 0x3f);
	}
	*sp += n + 1;
	if ((n == 1 && c < 0x80) || (n == 2 && c < 0x800) ||
	    (n == 3 && c < 0x10000) || c > 0x10ffff ||
	    (c >= 0xd800 && c <= 0xdfff) || c < 0xa0 || ascii)
		return ('?');
	return (c);
}

/* The width of s in cells: one per code point. */
static int
text_width(const char *s, int ascii)
{
	int	n = 0;

	if (s == NULL)
		return (0);
	while (text_next(&s, ascii) != 0)
		n++;
	return (n);
}

/* Set a cell when p is at least its current priority. */
static void
cell_put(struct canvas *cv, int row, int col, uint32_t ch, int owner, int p)
{
	struct cell	*c;

	if (row < 0 || row >= cv->H || col < 0 || col >= cv->W)
		return;
	c = &cv->cell[row * cv->W + col];
	if (p < c->prio)
		return;
	c->ch = ch;
	c->owner = (unsigned char)owner;
	c->prio = (unsigned char)p;
}

/* Write at most maxw cells of s from (row, col) as text; returns the count. */
static int
text_put(struct canvas *cv, int row, int col, const char *s, int maxw)
{
	uint32_t	ch;
	int		n = 0;

	if (s == NULL)
		return (0);
	while (n < maxw && col + n < cv->W &&
	    (ch = text_next(&s, cv->ascii)) != 0) {
		cell_put(cv, row, col + n, ch, 0, PRIO_TEXT);
		n++;
	}
	return (n);
}

/* Whether cells [col, col + w) of row hold no text yet. */
static int
text_free(const struct canvas *cv, int row, int col, int w)
{
	int	i;

	if (col < 0 || col + w > cv->W)
		return (0);
	for (i = col; i < col + w; i++)
		if (cv->cell[row * cv->W + i].prio == PRIO_TEXT)
			return (0);
	return (1);
}

/* Format i / 10^dec in fixed point, with exactly dec decimals. */
static void
fmt_scaled(char *buf, size_t len, long long i, int dec)
{
	const char	*sign = i < 0 ? "-" : "";
	long long	 a = i < 0 ? -i : i, p = 1;
	int		 k;

	for (k = 0; k < dec; k++)
		p *= 10;
	if (dec == 0)
		snprintf(buf, len, "%s%lld", sign, a);
	else
		snprintf(buf, len, "%s%lld.%0*lld", sign, a / p, dec, a % p);
}

/*
 * Format v with four significant digits as %g would in the C locale,
 * whatever LC_NUMERIC the caller has set.
 */
static void
fmt_value(char *buf, size_t len, double v)
{
	const char	*dp = localeconv()->decimal_point;
	char		 tmp[64], *p;
	size_t		 dl = dp != NULL ? strlen(dp) : 0;

	snprintf(tmp, sizeof tmp, "%.4g", v == 0 ? 0.0 : v);
	if (dl > 0 && strcmp(dp, ".") != 0 && (p = strstr(tmp, dp)) != NULL) {
		*p = '.';
		memmove(p + 1, p + dl, strlen(p + dl) + 1);
	}
	snprintf(buf, len, "%s", tmp);
}

/* 10^e for a small integer e. */
static double
pow10i(int e)
{
	return (pow(10.0, (double)e));
}

/* The smallest 1-2-5 step m 10^e at least d. */
static void
step_first(double d, int *m, int *e)
{
	double	f;

	*e = (int)floor(log10(d));
	f = d / pow10i(*e);
	if (f <= 1 + 1e-9)
		*m = 1;
	else if (f <= 2 + 1e-9)
		*m = 2;
	else if (f <= 5 + 1e-9)
		*m = 5;
	else {
		*m = 1;
		(*e)++;
	}
}

/* The next larger 1-2-5 step. */
static void
step_next(int *m, int *e)
{
	if (*m == 1)
		*m = 2;
	else if (*m == 2)
		*m = 5;
	else {
		*m = 1;
		(*e)++;
	}
}

/*
 * Fill a with the multiples of the step m 10^e that cover [lo, hi], one
 * beyond at each end unless the data ends on a tick.  Labels carry the
 * decimals the step needs: fixed point for ordinary magnitudes, a shared
 * exponent otherwise.  Returns -1 when there would be too many ticks.
 */
static int
ticks_linear(struct axis *a, double lo, double hi, int m, int e)
{
	double		d = m * pow10i(e), maxabs;
	long long	nlo, nhi, k, mant;
	int		fixed, ex = 0, dec;
	char		num[24];

	nlo = (long long)floor(lo / d + 1e-9);
	nhi = (long long)ceil(hi / d - 1e-9);
	if (nhi <= nlo)
		nhi = nlo + 1;
	if (nhi - nlo + 1 > TICK_MAX)
		return (-1);
	maxabs = fmax(fabs((double)nlo), fabs((double)nhi)) * d;
	fixed = e >= -5 && maxabs < 1e7;
	if (!fixed)
		ex = (int)floor(log10(maxabs) + 1e-9);
	a->n = 0;
	for (k = nlo; k <= nhi; k++) {
		struct tick	*t = &a->t[a->n++];

		t->pos = (double)k * d;
		t->lstart = -1;
		if (fixed && e >= 0) {
			mant = k * m;
			for (dec = 0; dec < e; dec++)
				mant *= 10;
			fmt_scaled(t->label, sizeof t->label, mant, 0);
		} else if (fixed)
			fmt_scaled(t->label, sizeof t->label, k * m, -e);
		else if (k == 0)
			strcpy(t->label, "0");
		else {
			fmt_scaled(num, sizeof num, k * m, ex - e);
			snprintf(t->label, sizeof t->label, "%se%d", num, ex);
		}
	}
	a->lo = (double)nlo * d;
	a->hi = (double)nhi * d;
	return (0);
}

/* The area row of value v on the y axis. */
static int
y_row(const struct canvas *cv, double v)
{
	double	dh = (double)(cv->R * cv->sy - 1);
	double	f = (cv->y.hi - v) / (cv->y.hi - cv->y.lo) * dh;

	return ((int)floor(f + 0.5) / cv->sy);
}

/* The area column of position p (axis units) on the x axis. */
static int
x_col(const struct canvas *cv, double p)
{
	double	dw = (double)(cv->C * cv->sx - 1);
	double	f = (p - cv->x.lo) / (cv->x.hi - cv->x.lo) * dw;

	return ((int)floor(f + 0.5) / cv->sx);
}

/*
 * Whether candidate axis a (a coarser step than the best so far) is
 * better: it covers the data more tightly, or as tightly with a tick
 * count no further from the target.
 */
static int
ticks_better(const struct axis *a, double lo, double hi, int target,
    double *bestcov, int *bestn)
{
	double	cov = (hi - lo) / (a->hi - a->lo);

	if (*bestcov >= 0 && cov < *bestcov + 1e-9 && (cov < *bestcov - 1e-9 ||
	    abs(a->n - target) > abs(*bestn - target)))
		return (0);
	*bestcov = cov;
	*bestn = a->n;
	return (1);
}

/*
 * Choose the y ticks: among the finest 1-2-5 steps that leave two rows
 * between labels on distinct rows, the one covering the data best.
 */
static int
ticks_y(struct canvas *cv)
{
	struct axis	best;
	double		bestcov = -1;
	int		maxn, target, m, e, iter, i, row, prev, bestn;
	int		found = 0;

	maxn = (cv->R - 1) / 2 + 1;
	if (maxn < 3)
		maxn = 3;	/* a step as wide as the data needs three */
	if (maxn > TICK_MAX)
		maxn = TICK_MAX;
	target = cv->R / 5 + 2;
	bestn = target;
	step_first((cv->yhi - cv->ylo) / (maxn - 1), &m, &e);
	for (iter = 0; iter < 100 && found < STEP_TRIES &&
	    m * pow10i(e) <= 10 * (cv->yhi - cv->ylo); iter++,
	    step_next(&m, &e)) {
		if (ticks_linear(&cv->y, cv->ylo, cv->yhi, m, e) != 0 ||
		    cv->y.n > maxn)
			continue;
		prev = -1;
		for (i = 0; i < cv->y.n; i++) {
			row = y_row(cv, cv->y.t[i].pos);
			if (row == prev)
				break;
			cv->y.t[i].at = prev = row;
		}
		if (i < cv->y.n)
			continue;
		found++;
		if (ticks_better(&cv->y, cv->ylo, cv->yhi, target, &bestcov,
		    &bestn))
			best = cv->y;
	}
	if (found == 0)
		return (-1);
	cv->y = best;
	return (0);
}

/*
 * Try to give tick t a label centred under its column, kept inside the
 * width and at least gap columns clear of text already placed on the
 * tick row; returns whether it found room.
 */
static int
xlabel_place(struct canvas *cv, struct tick *t, int gap, int *used, int nused)
{
	int	len = (int)strlen(t->label), col = cv->ax + t->at, start, i;

	start = col - len / 2;
	if (start + len > cv->W)
		start = cv->W - len;
	if (start < 0)
		start = 0;
	if (start + len > cv->W)
		return (0);
	for (i = 0; i < nused; i += 2)
		if (start < used[i + 1] + gap && used[i] < start + len + gap)
			return (0);
	t->lstart = start;
	return (1);
}

/*
 * Choose linear x ticks: among the finest 1-2-5 steps with at least six
 * columns between ticks and labels two spaces apart, the one covering the
 * data best.  When strict is off, ticks may crowd and go unlabelled.
 */
static int
ticks_x_linear(struct canvas *cv, int strict)
{
	struct axis	best;
	double		bestcov = -1;
	int		maxn, target, m, e, iter, i, found = 0, bestn;
	int		used[2 * TICK_MAX], nused;

	maxn = cv->C / 6 + 1;
	if (maxn < 3)
		maxn = 3;	/* a step as wide as the data needs three */
	if (maxn > TICK_MAX)
		maxn = TICK_MAX;
	target = cv->C / 10 + 1;
	bestn = target;
	step_first((cv->xhi - cv->xlo) / (maxn - 1), &m, &e);
	for (iter = 0; iter < 100 && found < STEP_TRIES &&
	    m * pow10i(e) <= 10 * (cv->xhi - cv->xlo); iter++,
	    step_next(&m, &e)) {
		if (ticks_linear(&cv->x, cv->xlo, cv->xhi, m, e) != 0 ||
		    cv->x.n > maxn)
			continue;
		nused = 0;
		for (i = 0; i < cv->x.n; i++) {
			struct tick	*t = &cv->x.t[i];

			t->at = x_col(cv, t->pos);
			if (strict && i > 0 && t->at - cv->x.t[i - 1].at < 6)
				break;
			if (!xlabel_place(cv, t, TEXT_GAP, used, nused)) {
				if (strict)
					break;
				continue;
			}
			used[nused++] = t->lstart;
			used[nused++] = t->lstart + (int)strlen(t->label);
		}
		if (i < cv->x.n)
			continue;
		found++;
		if (ticks_better(&cv->x, cv->xlo, cv->xhi, target, &bestcov,
		    &bestn))
			best = cv->x;
	}
	if (found == 0)
		return (-1);
	cv->x = best;
	return (0);
}

/* Label 10^d times m (1, 2 or 5) the way a log axis shows it. */
static void
fmt_decade(char *buf, size_t len, int m, int d)
{
	long long	v;
	int		i;

	if (d >= 0 && d <= 6) {
		for (v = m, i = 0; i < d; i++)
			v *= 10;
		fmt_scaled(buf, len, v, 0);
	} else if (d < 0 && d >= -5)
		fmt_scaled(buf, len, m, -d);
	else
		snprintf(buf, len, "%de%d", m, d);
}

/*
 * Choose log x ticks: every decade whose label fits, then the 2 and 5 of
 * each decade where there is room for them too.
 */
static int
ticks_x_log(struct canvas *cv)
{
	static const int	 minor[2] = { 2, 5 };
	int			 k0, k1, k, j, used[2 * TICK_MAX], nused = 0;
	struct tick		*t;

	k0 = (int)floor(cv->xlo + 1e-9);
	k1 = (int)ceil(cv->xhi - 1e-9);
	if (k1 <= k0)
		k1 = k0 + 1;
	if (k1 - k0 + 1 > TICK_MAX / 3)
		return (-1);
	cv->x.lo = k0;
	cv->x.hi = k1;
	cv->x.n = 0;
	for (k = k0; k <= k1; k++) {
		t = &cv->x.t[cv->x.n];
		t->pos = k;
		t->at = x_col(cv, t->pos);
		fmt_decade(t->label, sizeof t->label, 1, k);
		t->lstart = -1;
		cv->x.n++;
		if (!xlabel_place(cv, t, TEXT_GAP, used, nused))
			continue;
		used[nused++] = t->lstart;
		used[nused++] = t->lstart + (int)strlen(t->label);
	}
	for (k = k0; k < k1; k++) {
		for (j = 0; j < 2; j++) {
			t = &cv->x.t[cv->x.n];
			t->pos = k + log10((double)minor[j]);
			t->at = x_col(cv, t->pos);
			fmt_decade(t->label, sizeof t->label, minor[j], k);
			if (!xlabel_place(cv, t, TEXT_GAP, used, nused))
				continue;
			used[nused++] = t->lstart;
			used[nused++] = t->lstart + (int)strlen(t->label);
			cv->x.n++;
		}
	}
	return (0);
}

/* Widen a degenerate range [lo, hi] (all data equal, near enough). */
static void
range_fix(double *lo, double *hi, int keep_zero)
{
	double	mag = fmax(fabs(*lo), fabs(*hi));

	if (*hi - *lo > mag * 1e-9)
		return;
	if (mag == 0) {
		*lo = -1;
		*hi = 1;
	} else if (keep_zero) {
		*lo = fmin(*lo, 0.0);
		*hi = fmax(*hi, 0.0);
	} else {
		*lo -= mag / 2;
		*hi += mag / 2;
	}
}

/* Check the spec and find the data's ranges; -1 with *cause when bad. */
static int
data_ranges(struct canvas *cv, char **cause)
{
	const struct plot_spec	*sp = cv->spec;
	double			 xlo = INFINITY, xhi = -INFINITY;
	double			 ylo = INFINITY, yhi = -INFINITY, x, y;
	size_t			 j;
	int			 i;

	for (i = 0; i < sp->nseries; i++) {
		const struct plot_series	*s = &sp->series[i];

		if (s->n > 0 && (s->x == NULL || s->y == NULL)) {
			xasprintf(cause, "series %d has %zu points but no data",
			    i + 1, s->n);
			return (-1);
		}
		for (j = 0; j < s->n; j++) {
			x = s->x[j];
			y = s->y[j];
			if (!isfinite(x) || !isfinite(y))
				continue;
			if (sp->xlog && x <= 0) {
				char	v[32];

				fmt_value(v, sizeof v, x);
				xasprintf(cause, "a log x axis needs x > 0, "
				    "but series %d has x = %s at point %zu",
				    i + 1, v, j + 1);
				return (-1);
			}
			if (x < xlo)
				xlo = x;
			if (x > xhi)
				xhi = x;
			if (y < ylo)
				ylo = y;
			if (y > yhi)
				yhi = y;
		}
	}
	if (sp->box && !sp->xlog) {
		/* a fixed frame: an animation keeps its axes */
		xlo = fmin(xlo, sp->bx0);
		xhi = fmax(xhi, sp->bx1);
		ylo = fmin(ylo, sp->by0);
		yhi = fmax(yhi, sp->by1);
	}
	if (xlo > xhi) {
		xasprintf(cause, "nothing to plot: no series has a finite "
		    "point");
		return (-1);
	}
	if (sp->xlog) {
		xlo = log10(xlo);
		xhi = log10(xhi);
	}
	if (sp->clip) {
		if (!isfinite(sp->ymin) || !isfinite(sp->ymax) ||
		    sp->ymin >= sp->ymax) {
			xasprintf(cause, "a clipped y range needs finite "
			    "ymin < ymax");
			return (-1);
		}
		ylo = sp->ymin;
		yhi = sp->ymax;
	} else {
		for (i = 0; i < sp->nhlines; i++) {
			if (!isfinite(sp->hline[i]))
				continue;
			ylo = fmin(ylo, sp->hline[i]);
			yhi = fmax(yhi, sp->hline[i]);
		}
		if (ylo > 0 && ylo <= yhi / 2)
			ylo = 0;
		if (yhi < 0 && yhi >= ylo / 2)
			yhi = 0;
	}
	range_fix(&xlo, &xhi, 0);
	range_fix(&ylo, &yhi, 1);
	if (!isfinite(xhi - xlo) || !isfinite(yhi - ylo)) {
		xasprintf(cause, "the data span too wide a range to plot");
		return (-1);
	}
	cv->xlo = xlo;
	cv->xhi = xhi;
	cv->ylo = ylo;
	cv->yhi = yhi;
	return (0);
}

/* The cells of the legend pen of series i. */
static int
legend_pen(const struct canvas *cv, int i, uint32_t pen[2])
{
	if (cv->ascii || cv->spec->nseries > 1) {
		pen[0] = (unsigned char)PLOT_PENS[i];
		return (1);
	}
	pen[0] = pen[1] = GLYPH_SAMPLE;
	return (2);
}

/* The width of legend entry i, or 0 when the series has no label. */
static int
legend_entry_width(const struct canvas *cv, int i)
{
	const char	*label = cv->spec->series[i].label;
	uint32_t	 pen[2];

	if (label == NULL || *label == '\0')
		return (0);
	return (legend_pen(cv, i, pen) + 1 + text_width(label, cv->ascii));
}

/* The width of the whole legend on one row. */
static int
legend_width(const struct canvas *cv)
{
	int	i, w, total = 0;

	for (i = 0; i < cv->spec->nseries; i++) {
		if ((w = legend_entry_width(cv, i)) == 0)
			continue;
		total += (total > 0 ? LEGEND_GAP : 0) + w;
	}
	return (total);
}

/* The rows the legend needs when wrapped to the width. */
static int
legend_rows(const struct canvas *cv)
{
	int	i, w, used = 0, rows = 0;

	for (i = 0; i < cv->spec->nseries; i++) {
		if ((w = legend_entry_width(cv, i)) == 0)
			continue;
		if (rows == 0 || used + LEGEND_GAP + w > cv->W) {
			rows++;
			used = w;
		} else
			used += LEGEND_GAP + w;
	}
	return (rows);
}

/* Lay the rows out and size the plot area; -1 with *cause if too small. */
static int
layout_rows(struct canvas *cv, char **cause)
{
	const struct plot_spec	*sp = cv->spec;
	int			 wy, wt, wl, row, rows, nleg, nxl, nnote;
	int			 header;

	wy = text_width(sp->ylabel, cv->ascii);
	wt = text_width(sp->title, cv->ascii);
	wl = legend_width(cv);
	cv->title_row = cv->header_row = -1;
	row = 0;
	if (wt > 0 && wy > 0 && wy + TEXT_GAP + wt > cv->W)
		cv->title_row = row++;
	header = wy > 0 || (wt > 0 && cv->title_row < 0);
	cv->legend_top = 0;
	if (wl > 0) {
		int	left = wy;

		if (wt > 0 && cv->title_row < 0)
			left = (wy > 0 ? wy + TEXT_GAP : 0) + wt;
		if (left == 0 || left + LEGEND_GAP + wl <= cv->W) {
			cv->legend_top = 1;
			header = 1;
		}
	}
	if (header)
		cv->header_row = row++;
	nleg = wl > 0 && !cv->legend_top ? legend_rows(cv) : 0;
	nxl = text_width(sp->xlabel, cv->ascii) > 0;
	nnote = text_width(sp->note, cv->ascii) > 0;
	rows = row + 2 + nxl + nleg + nnote;
	cv->xlabel_merged = 0;
	if (nxl && cv->H - rows < AREA_SHORT_ROWS) {
		cv->xlabel_merged = 1;
		nxl = 0;
		rows--;
	}
	cv->R = cv->H - rows;
	if (cv->R < AREA_MIN_ROWS) {
		xasprintf(cause, "plot height %d leaves %d rows for the curves "
		    "(need %d): make it taller or drop the title, legend or "
		    "note", cv->H, cv->R < 0 ? 0 : cv->R, AREA_MIN_ROWS);
		return (-1);
	}
	cv->ay = row;
	cv->axis_row = cv->ay + cv->R;
	cv->tick_row = cv->axis_row + 1;
	row = cv->tick_row + 1;
	cv->xlabel_row = nxl ? row++ : -1;
	cv->legend_row = nleg ? row : -1;
	row += nleg;
	cv->note_row = nnote ? row : -1;
	return (0);
}

/* Choose the x ticks for the current area width. */
static int
ticks_x(struct canvas *cv)
{
	if (cv->spec->xlog)
		return (ticks_x_log(cv));
	if (ticks_x_linear(cv, 1) == 0)
		return (0);
	return (ticks_x_linear(cv, 0));
}

/* How far the rightmost label was pushed left of centre to fit. */
static int
ticks_x_overhang(const struct canvas *cv)
{
	const struct tick	*t;
	int			 i, len, over = 0, o;

	for (i = 0; i < cv->x.n; i++) {
		t = &cv->x.t[i];
		if (t->lstart < 0)
			continue;
		len = (int)strlen(t->label);
		o = cv->ax + t->at - len / 2 - t->lstart;
		if (o > over)
			over = o;
	}
	return (over);
}

/* Lay the plot out: rows, y ticks, margin, x ticks. */
static int
layout(struct canvas *cv, char **cause)
{
	int	i, lw = 0, w, over;

	if (layout_rows(cv, cause) != 0)
		return (-1);
	if (ticks_y(cv) != 0) {
		xasprintf(cause, "no y ticks fit in %d rows", cv->R);
		return (-1);
	}
	for (i = 0; i < cv->y.n; i++)
		if ((w = (int)strlen(cv->y.t[i].label)) > lw)
			lw = w;
	cv->ax = lw + 2;
	cv->C = cv->W - cv->ax;
	if (cv->C < AREA_MIN_COLS) {
		xasprintf(cause, "plot width %d leaves %d columns for the "
		    "curves beside %d-column labels (need %d)", cv->W,
		    cv->C < 0 ? 0 : cv->C, lw, AREA_MIN_COLS);
		return (-1);
	}
	if (ticks_x(cv) != 0) {
		xasprintf(cause, "no x ticks fit in %d columns", cv->C);
		return (-1);
	}
	/* Make room for the last label to sit centred under its tick. */
	if ((over = ticks_x_overhang(cv)) > 0 &&
	    cv->C - over >= AREA_MIN_COLS) {
		cv->C -= over;
		if (ticks_x(cv) != 0) {
			xasprintf(cause, "no x ticks fit in %d columns", cv->C);
			return (-1);
		}
	}
	return (0);
}

/*
 * Re-place the ticks of both axes after their ranges were set anew:
 * ticks outside dropped, rows and columns found again, a tick that would
 * share a row with the one before dropped, x labels placed where they
 * fit.
 */
static void
ticks_replace(struct canvas *cv)
{
	int	i, n, prev, used[2 * TICK_MAX], nused;

	for (i = n = 0, prev = -1; i < cv->y.n; i++) {
		if (cv->y.t[i].pos < cv->y.lo || cv->y.t[i].pos > cv->y.hi)
			continue;
		cv->y.t[i].at = y_row(cv, cv->y.t[i].pos);
		if (cv->y.t[i].at == prev)
			continue;
		prev = cv->y.t[i].at;
		cv->y.t[n++] = cv->y.t[i];
	}
	cv->y.n = n;
	for (i = n = nused = 0; i < cv->x.n; i++) {
		struct tick	t = cv->x.t[i];

		if (t.pos < cv->x.lo || t.pos > cv->x.hi)
			continue;
		t.at = x_col(cv, t.pos);
		t.lstart = -1;
		if (xlabel_place(cv, &t, TEXT_GAP, used, nused)) {
			used[nused++] = t.lstart;
			used[nused++] = t.lstart + (int)strlen(t.label);
		}
		cv->x.t[n++] = t;
	}
	cv->x.n = n;
}

/*
 * Equal scales: a metre as long across as up, a terminal cell taken as
 * twice as high as wide.  The data's shorter range is widened about its
 * middle to match the longer and the plot laid out again for the new
 * ranges (the margin and so the widths change with the ticks), twice;
 * then the axes are set to exactly those ranges, without the widening
 * to whole ticks, and the ticks inside kept.
 */
static int
equalize(struct canvas *cv, char **cause)
{
	double	wx, wy, mx, my, c, h;
	int	it;

	for (it = 0;; it++) {
		wx = (double)(cv->C * cv->sx - 1) / cv->sx;
		wy = (double)(cv->R * cv->sy - 1) * 2 / cv->sy;
		mx = (cv->xhi - cv->xlo) / wx;
		my = (cv->yhi - cv->ylo) / wy;
		if (mx > my) {
			c = (cv->ylo + cv->yhi) / 2;
			h = mx * wy / 2;
			cv->ylo = c - h;
			cv->yhi = c + h;
		} else {
			c = (cv->xlo + cv->xhi) / 2;
			h = my * wx / 2;
			cv->xlo = c - h;
			cv->xhi = c + h;
		}
		if (it == 2)
			break;
		if (layout(cv, cause) != 0)
			return (-1);
	}
	cv->x.lo = cv->xlo;
	cv->x.hi = cv->xhi;
	cv->y.lo = cv->ylo;
	cv->y.hi = cv->yhi;
	ticks_replace(cv);
	return (0);
}

/* The dot raster that series are drawn into, one series at a time. */
struct raster {
	int		 C, dw, dh, sx, sy, clip, xlog;
	double		 x0, xs, y0, y1, ys;	/* y0, y1: the y axis ends */
	double		 cache_lo, cache_hi;	/* x bounds of log dot column */
	int		 cache_ix;
	unsigned char	*mask;		/* the current series' cells */
	unsigned char	*top, *bot;	/* clip marks per column: 1 + series */
	int		 owner;
	size_t		 nclipped;
};

/* Set dot (ix, iy), which lies inside the raster. */
static void
dot_set(struct raster *r, int ix, int iy)
{
	unsigned char	bit;

	bit = r->sx == 1 ? 1 : braille_bit[iy & 3][ix & 1];
	r->mask[(iy / r->sy) * r->C + ix / r->sx] |= bit;
}

/* Draw a line of dots between two dots inside the raster (Bresenham). */
static void
dot_line(struct raster *r, int x0, int y0, int x1, int y1)
{
	int	dx = abs(x1 - x0), dy = -abs(y1 - y0);
	int	stepx = x0 < x1 ? 1 : -1, stepy = y0 < y1 ? 1 : -1;
	int	err = dx + dy, e2;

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
	int	i;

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
	int	col = dot_round(fx, r->dw) / r->sx;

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
	double	lo = -0.5, hi = r->dh - 0.5, t0, t1, ta, tb;
	int	ain, bin;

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
	double	f;
	int	ix;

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
	double	px = 0, py = 0, fx, fy, x, y;
	size_t	j;
	int	have = 0, ix, iy, pix = 0, piy = 0;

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
	int	n = 0;

	for (; b != 0; b &= b - 1)
		n++;
	return (n);
}

/* Draw the frame: the y axis with its ticks, the x axis with its ticks. */
static void
draw_frame(struct canvas *cv)
{
	int	a = cv->ascii, r, c, i;

	for (r = 0; r < cv->R; r++)
		cell_put(cv, cv->ay + r, cv->ax - 1, a ? '|' : GLYPH_VLINE, 0,
		    PRIO_FRAME);
	for (i = 0; i < cv->y.n; i++)
		cell_put(cv, cv->ay + cv->y.t[i].at, cv->ax - 1,
		    a ? '+' : GLYPH_VTICK, 0, PRIO_FRAME);
	cell_put(cv, cv->axis_row, cv->ax - 1, a ? '+' : GLYPH_CORNER, 0,
	    PRIO_FRAME);
	for (c = 0; c < cv->C; c++)
		cell_put(cv, cv->axis_row, cv->ax + c, a ? '-' : GLYPH_HLINE, 0,
		    PRIO_FRAME);
	for (i = 0; i < cv->x.n; i++)
		cell_put(cv, cv->axis_row, cv->ax + cv->x.t[i].at,
		    a ? '+' : GLYPH_HTICK, 0, PRIO_FRAME);
}

/*
 * Draw the curves: rasterize every series, then give each area cell to
 * the series with most dots there (the earlier one on a tie) and show the
 * union of all dots, with the reference levels' dashes beneath.
 */
static void
draw_curves(struct canvas *cv, struct plot_grid *g)
{
	const struct plot_spec	*sp = cv->spec;
	struct raster		 r;
	size_t			 ncell = (size_t)cv->C * cv->R;
	unsigned char		*masks, *ref, *top, *bot, bits, u;
	int			 i, c, row, iy, best, bestn, n;
	uint32_t		 ch;

	masks = xcalloc((size_t)(sp->nseries + 1) * ncell + 2 * cv->C, 1);
	ref = masks + (size_t)sp->nseries * ncell;
	top = ref + ncell;
	bot = top + cv->C;

	memset(&r, 0, sizeof r);
	r.C = cv->C;
	r.sx = cv->sx;
	r.sy = cv->sy;
	r.dw = cv->C * cv->sx;
	r.dh = cv->R * cv->sy;
	r.clip = sp->clip;
	r.xlog = sp->xlog;
	r.x0 = cv->x.lo;
	r.xs = (r.dw - 1) / (cv->x.hi - cv->x.lo);
	r.y0 = cv->y.lo;
	r.y1 = cv->y.hi;
	r.ys = (r.dh - 1) / (cv->y.hi - cv->y.lo);
	r.top = top;
	r.bot = bot;
	for (i = 0; i < sp->nseries; i++) {
		r.mask = masks + (size_t)i * ncell;
		r.owner = i + 1;
		raster_series(&r, &sp->series[i]);
	}
	g->nclipped = r.nclipped;

	for (i = 0; i < sp->nhlines; i++) {
		double	v = sp->hline[i];

		if (!isfinite(v) || v < cv->y.lo || v > cv->y.hi)
			continue;
		iy = dot_round((cv->y.hi - v) * r.ys, r.dh);
		bits = cv->sy == 1 ? 1 :
		    braille_bit[iy & 3][0] | braille_bit[iy & 3][1];
		for (c = 0; c < cv->C; c++)
			if (c % 3 != 2)
				ref[(iy / cv->sy) * cv->C + c] |= bits;
	}

	for (row = 0; row < cv->R; row++) {
		for (c = 0; c < cv->C; c++) {
			size_t	k = (size_t)row * cv->C + c;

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
				cell_put(cv, cv->ay + row, cv->ax + c, ch,
				    best + 1, PRIO_CURVE);
			} else if (ref[k] != 0) {
				ch = cv->ascii ? '-' : GLYPH_BRAILLE | ref[k];
				cell_put(cv, cv->ay + row, cv->ax + c, ch, 0,
				    PRIO_REF);
			}
		}
	}

	/*
	 * Markers name the series in UTF-8 mode, staggered between them;
	 * a series without a label is named nowhere, so it has none.
	 */
	if (!cv->ascii && sp->nseries > 1) {
		int	S = cv->C / 5 < 8 ? 8 : cv->C / 5, lo, hi;

		for (i = 0; i < sp->nseries; i++) {
			if (sp->series[i].label == NULL ||
			    sp->series[i].label[0] == '\0')
				continue;
			for (c = S / 2 + i * S / sp->nseries; c < cv->C;
			    c += S) {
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
					cell_put(cv, cv->ay + (lo + hi) / 2,
					    cv->ax + c,
					    (unsigned char)PLOT_PENS[i], i + 1,
					    PRIO_MARK);
			}
		}
	}

	for (c = 0; c < cv->C; c++) {
		if (top[c] != 0)
			cell_put(cv, cv->ay, cv->ax + c, '^', top[c],
			    PRIO_MARK);
		if (bot[c] != 0)
			cell_put(cv, cv->ay + cv->R - 1, cv->ax + c, 'v',
			    bot[c], PRIO_MARK);
	}
	free(masks);
}

/* The number of cells in [col, col + w) of row owned by a series. */
static int
curve_cells(const struct canvas *cv, int row, int col, int w)
{
	int	i, n = 0;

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
	const struct plot_spec	*sp = cv->spec;
	char			 buf[64];
	const char		*s;
	int			 i, row, w, lcol, rcol, col;

	for (i = 0; i < sp->nhlines; i++) {
		double	v = sp->hline[i];

		if (!isfinite(v) || v < cv->y.lo || v > cv->y.hi)
			continue;
		row = cv->ay + y_row(cv, v);
		if ((s = sp->hlabel[i]) == NULL) {
			fmt_value(buf, sizeof buf, v);
			s = buf;
		}
		w = text_width(s, cv->ascii) + 1;
		if (w > cv->C)
			w = cv->C;
		lcol = cv->ax;
		rcol = cv->ax + cv->C - w;
		if (curve_cells(cv, row, lcol, w) <
		    curve_cells(cv, row, rcol, w))
			col = text_free(cv, row, lcol, w) ? lcol : rcol;
		else
			col = text_free(cv, row, rcol, w) ? rcol : lcol;
		if (!text_free(cv, row, col, w))
			continue;
		if (col == rcol) {
			cell_put(cv, row, col, ' ', 0, PRIO_TEXT);
			text_put(cv, row, col + 1, s, w - 1);
		} else {
			text_put(cv, row, col, s, w - 1);
			cell_put(cv, row, col + w - 1, ' ', 0, PRIO_TEXT);
		}
	}
}

/* Draw legend entries from first on, in one row from col; returns the end. */
static int
draw_legend_row(struct canvas *cv, int row, int col, int first, int last)
{
	const struct plot_spec	*sp = cv->spec;
	uint32_t		 pen[2];
	int			 i, k, n, w;

	for (i = first; i <= last; i++) {
		if (legend_entry_width(cv, i) == 0)
			continue;
		n = legend_pen(cv, i, pen);
		for (k = 0; k < n; k++)
			cell_put(cv, row, col + k, pen[k], i + 1, PRIO_TEXT);
		col += n + 1;
		w = text_put(cv, row, col, sp->series[i].label, cv->W - col);
		col += w + LEGEND_GAP;
	}
	return (col - LEGEND_GAP);
}

/* Draw the legend: at the right of the header, or wrapped at the bottom. */
static void
draw_legend(struct canvas *cv)
{
	int	i, w, used, row, first;

	if (cv->legend_top) {
		draw_legend_row(cv, cv->header_row, cv->W - legend_width(cv), 0,
		    cv->spec->nseries - 1);
		return;
	}
	if (cv->legend_row < 0)
		return;
	row = cv->legend_row;
	used = 0;
	first = 0;
	for (i = 0; i < cv->spec->nseries; i++) {
		if ((w = legend_entry_width(cv, i)) == 0)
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

/* Draw all the text: tick labels, header, title, x label, note, legend. */
static void
draw_text(struct canvas *cv)
{
	const struct plot_spec	*sp = cv->spec;
	int			 i, w, col, lw, wy, wt, tcol, xl = -1;

	lw = cv->ax - 2;
	for (i = 0; i < cv->y.n; i++) {
		w = (int)strlen(cv->y.t[i].label);
		text_put(cv, cv->ay + cv->y.t[i].at, lw - w, cv->y.t[i].label,
		    w);
	}

	w = text_width(sp->xlabel, cv->ascii);
	if (cv->xlabel_merged && w > 0) {
		xl = w > cv->W ? 0 : cv->W - w;
		text_put(cv, cv->tick_row, xl, sp->xlabel, cv->W);
	} else if (cv->xlabel_row >= 0) {
		col = cv->ax + (cv->C - w) / 2;
		if (col + w > cv->W)
			col = cv->W - w;
		text_put(cv, cv->xlabel_row, col < 0 ? 0 : col, sp->xlabel,
		    cv->W);
	}
	for (i = 0; i < cv->x.n; i++) {
		struct tick	*t = &cv->x.t[i];

		w = (int)strlen(t->label);
		if (t->lstart < 0)
			continue;
		if (xl >= 0 && t->lstart + w + TEXT_GAP > xl)
			continue;
		text_put(cv, cv->tick_row, t->lstart, t->label, w);
	}

	wy = text_width(sp->ylabel, cv->ascii);
	wt = text_width(sp->title, cv->ascii);
	if (cv->title_row >= 0) {
		tcol = wt >= cv->W ? 0 : (cv->W - wt) / 2;
		text_put(cv, cv->title_row, tcol, sp->title, cv->W);
	}
	if (cv->header_row >= 0) {
		text_put(cv, cv->header_row, 0, sp->ylabel, cv->W);
		if (wt > 0 && cv->title_row < 0) {
			int	minc = wy > 0 ? wy + TEXT_GAP : 0;
			int	maxc = cv->W - wt;

			if (cv->legend_top)
				maxc -= legend_width(cv) + LEGEND_GAP;
			tcol = (cv->W - wt) / 2;
			if (tcol > maxc)
				tcol = maxc;
			if (tcol < minc)
				tcol = minc;
			text_put(cv, cv->header_row, tcol, sp->title,
			    cv->W - tcol);
		}
	}
	draw_legend(cv);
	if (cv->note_row >= 0)
		text_put(cv, cv->note_row, 0, sp->note, cv->W);
	draw_hline_labels(cv);
}

/* Encode code point c as UTF-8 at p; returns the bytes written. */
static int
utf8_put(char *p, uint32_t c)
{
	if (c < 0x80) {
		p[0] = (char)c;
		return (1);
	}
	if (c < 0x800) {
		p[0] = (char)(0xc0 | c >> 6);
		p[1] = (char)(0x80 | (c & 0x3f));
		return (2);
	}
	if (c < 0x10000) {
		p[0] = (char)(0xe0 | c >> 12);
		p[1] = (char)(0x80 | (c >> 6 & 0x3f));
		p[2] = (char)(0x80 | (c & 0x3f));
		return (3);
	}
	p[0] = (char)(0xf0 | c >> 18);
	p[1] = (char)(0x80 | (c >> 12 & 0x3f));
	p[2] = (char)(0x80 | (c >> 6 & 0x3f));
	p[3] = (char)(0x80 | (c & 0x3f));
	return (4);
}

/* Turn the cells into lines without trailing spaces, and the owners. */
static void
encode(const struct canvas *cv, struct plot_grid *g)
{
	size_t	 n, row, col, end;
	char	*p;

	g->line = xcalloc((size_t)cv->H, sizeof *g->line);
	g->owner = xmalloc((size_t)cv->W * cv->H);
	for (row = 0; row < (size_t)cv->H; row++) {
		const struct cell	*c = cv->cell + row * cv->W;

		for (end = cv->W; end > 0 && c[end - 1].ch == ' '; end--)
			continue;
		n = 1;
		for (col = 0; col < end; col++)
			n += c[col].ch < 0x80 ? 1 : 4;
		p = g->line[row] = xmalloc(n);
		for (col = 0; col < end; col++)
			p += utf8_put(p, c[col].ch);
		*p = '\0';
		for (col = 0; col < (size_t)cv->W; col++)
			g->owner[row * cv->W + col] = c[col].owner;
	}
}

/* Render a plot: check, lay out, draw by priority, encode. */
int
plot_render(const struct plot_spec *sp, struct plot_grid *g, char **cause)
{
	struct canvas	cv;
	size_t		i;

	memset(g, 0, sizeof *g);
	if (sp->width < PLOT_MIN_WIDTH || sp->height < PLOT_MIN_HEIGHT) {
		xasprintf(cause, "plot size %dx%d is too small (need at least "
		    "%dx%d)", sp->width, sp->height, PLOT_MIN_WIDTH,
		    PLOT_MIN_HEIGHT);
		return (-1);
	}
	if (sp->width > PLOT_MAX_WIDTH || sp->height > PLOT_MAX_HEIGHT) {
		xasprintf(cause, "plot size %dx%d is too large (at most "
		    "%dx%d)", sp->width, sp->height, PLOT_MAX_WIDTH,
		    PLOT_MAX_HEIGHT);
		return (-1);
	}
	if (sp->nseries < 0 || sp->nseries > PLOT_MAX_SERIES) {
		xasprintf(cause, "%d series given (allowed: 0 to %d)",
		    sp->nseries, PLOT_MAX_SERIES);
		return (-1);
	}
	if (sp->nhlines < 0 || sp->nhlines > PLOT_MAX_HLINES) {
		xasprintf(cause, "%d reference levels given (allowed: 0 to %d)",
		    sp->nhlines, PLOT_MAX_HLINES);
		return (-1);
	}

	memset(&cv, 0, sizeof cv);
	cv.spec = sp;
	cv.W = sp->width;
	cv.H = sp->height;
	cv.ascii = sp->ascii;
	cv.sx = cv.ascii ? 1 : 2;
	cv.sy = cv.ascii ? 1 : 4;
	if (data_ranges(&cv, cause) != 0 || layout(&cv, cause) != 0)
		return (-1);
	if (sp->equal && !sp->xlog && !sp->clip && equalize(&cv, cause) != 0)
		return (-1);

	cv.cell = xmalloc((size_t)cv.W * cv.H * sizeof *cv.cell);
	for (i = 0; i < (size_t)cv.W * cv.H; i++) {
		cv.cell[i].ch = ' ';
		cv.cell[i].owner = 0;
		cv.cell[i].prio = PRIO_EMPTY;
	}
	draw_frame(&cv);
	draw_curves(&cv, g);
	draw_text(&cv);

	g->width = cv.W;
	g->height = cv.H;
	g->area_x = cv.ax;
	g->area_y = cv.ay;
	g->area_w = cv.C;
	g->area_h = cv.R;
	encode(&cv, g);
	free(cv.cell);
	return (0);
}

/* Free a rendered plot's lines and owners. */
void
plot_free(struct plot_grid *g)
{
	int	i;

	if (g->line != NULL) {
		for (i = 0; i < g->height; i++)
			free(g->line[i]);
		free(g->line);
	}
	free(g->owner);
	g->line = NULL;
	g->owner = NULL;
	g->height = 0;
}
