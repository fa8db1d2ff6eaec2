/*
 * plot.c -- the text-plot canvas.  A plot is laid out row by row, its
 * ticks are chosen to fit the space (1-2-5 steps, Heckbert's loose
 * labelling), each series is drawn as lines between its points into a
 * dot raster of its own (2x4 braille dots per cell, or one dot per cell in
 * ASCII), and the cells are then composed by priority: text beats curve
 * markers, markers beat curves, curves beat reference levels, and those
 * beat the frame.  A cell shared by several series goes to the one with
 * the most dots in it, the one listed first on a tie (so series 0 is
 * drawn on top).  This file lays the canvas out and encodes it;
 * plot-draw.c draws into it.
 */

#include "config.h"

#include <locale.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot-int.h"
#include "util.h"

#define AREA_MIN_COLS	8	/* plot area must be at least this */
#define AREA_MIN_ROWS	3	/* room for three y ticks */
#define AREA_SHORT_ROWS	6	/* below this the x label joins the ticks */
#define STEP_TRIES	3	/* tick steps weighed against each other */

/* Decode the next code point of *sp, turning what cannot be shown into '?'. */
static uint32_t
text_next(const char **sp, int ascii)
{
	const unsigned char *s = (const unsigned char *)*sp;
	uint32_t c;
	int n, i;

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
int
pl_text_width(const char *s, int ascii)
{
	int n = 0;

	if (s == NULL)
		return (0);
	while (text_next(&s, ascii) != 0)
		n++;
	return (n);
}

/* Set a cell when p is at least its current priority. */
void
pl_cell_put(struct canvas *cv, int row, int col, uint32_t ch, int owner, int p)
{
	struct cell *c;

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
int
pl_text_put(struct canvas *cv, int row, int col, const char *s, int maxw)
{
	uint32_t ch;
	int n = 0;

	if (s == NULL)
		return (0);
	while (n < maxw && col + n < cv->W &&
	    (ch = text_next(&s, cv->ascii)) != 0) {
		pl_cell_put(cv, row, col + n, ch, 0, PRIO_TEXT);
		n++;
	}
	return (n);
}

/* Draw the first character of s at (row, col) as text owned by owner. */
void
pl_glyph_put(struct canvas *cv, int row, int col, const char *s, int owner)
{
	uint32_t ch;

	if (s != NULL && (ch = text_next(&s, cv->ascii)) != 0)
		pl_cell_put(cv, row, col, ch, owner, PRIO_TEXT);
}

/* Whether cells [col, col + w) of row hold no text yet. */
int
pl_text_free(const struct canvas *cv, int row, int col, int w)
{
	int i;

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
	const char *sign = i < 0 ? "-" : "";
	long long a = i < 0 ? -i : i, p = 1;
	int k;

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
void
pl_fmt_value(char *buf, size_t len, double v)
{
	const char *dp = localeconv()->decimal_point;
	char tmp[64], *p;
	size_t dl = dp != NULL ? strlen(dp) : 0;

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
	double f;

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
	double d = m * pow10i(e), maxabs;
	long long nlo, nhi, k, mant;
	int fixed, ex = 0, dec;
	char num[24];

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
		struct tick *t = &a->t[a->n++];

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

/*
 * A sub-cell position far outside any area held to one that still is,
 * so that it converts to an int: a mark a thousand million cells away
 * is as far out of the plot as one at 1e30 (locus 2 1e30 put one there).
 */
static double
pl_clamp_sub(double f)
{
	if (!(f > -1e9))
		return (-1e9);
	return (f < 1e9 ? f : 1e9);
}

/* The area row of value v on the y axis. */
int
pl_y_row(const struct canvas *cv, double v)
{
	double dh = (double)(cv->R * cv->sy - 1);
	double f = (cv->y.hi - v) / (cv->y.hi - cv->y.lo) * dh;

	return ((int)floor(pl_clamp_sub(f) + 0.5) / cv->sy);
}

/* The area column of position p (axis units) on the x axis. */
int
pl_x_col(const struct canvas *cv, double p)
{
	double dw = (double)(cv->C * cv->sx - 1);
	double f = (p - cv->x.lo) / (cv->x.hi - cv->x.lo) * dw;

	return ((int)floor(pl_clamp_sub(f) + 0.5) / cv->sx);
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
	double cov = (hi - lo) / (a->hi - a->lo);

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
	struct axis best;
	double bestcov = -1;
	int maxn, target, m, e, iter, i, row, prev, bestn;
	int found = 0;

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
			row = pl_y_row(cv, cv->y.t[i].pos);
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
	int len = (int)strlen(t->label), col = cv->ax + t->at, start, i;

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
	struct axis best;
	double bestcov = -1;
	int maxn, target, m, e, iter, i, found = 0, bestn;
	int used[2 * TICK_MAX], nused;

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
			struct tick *t = &cv->x.t[i];

			t->at = pl_x_col(cv, t->pos);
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
	long long v;
	int i;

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
	static const int minor[2] = { 2, 5 };
	int k0, k1, k, j, used[2 * TICK_MAX], nused = 0;
	struct tick *t;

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
		t->at = pl_x_col(cv, t->pos);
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
			t->at = pl_x_col(cv, t->pos);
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
	double mag = fmax(fabs(*lo), fabs(*hi));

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
	const struct plot_spec *sp = cv->spec;
	double xlo = INFINITY, xhi = -INFINITY;
	double ylo = INFINITY, yhi = -INFINITY, x, y;
	size_t j;
	int i;

	for (i = 0; i < sp->nseries; i++) {
		const struct plot_series *s = &sp->series[i];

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
				char v[32];

				pl_fmt_value(v, sizeof v, x);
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
int
pl_legend_pen(const struct canvas *cv, int i, uint32_t pen[PLOT_PEN_CELLS])
{
	/* Several series: the marker each carries along its line. */
	if (cv->ascii || cv->spec->nseries > 1) {
		pen[0] = (unsigned char)PLOT_PENS[i];
		return (1);
	}
	pen[0] = pen[1] = GLYPH_SAMPLE;
	return (2);
}

/* The width of legend entry i, or 0 when the series has no label. */
int
pl_legend_entry_width(const struct canvas *cv, int i)
{
	const char *label = cv->spec->series[i].label;
	uint32_t pen[PLOT_PEN_CELLS];

	if (label == NULL || *label == '\0')
		return (0);
	return (pl_legend_pen(cv, i, pen) + 1 +
	    pl_text_width(label, cv->ascii));
}

/* The width of the whole legend on one row. */
int
pl_legend_width(const struct canvas *cv)
{
	int i, w, total = 0;

	for (i = 0; i < cv->spec->nseries; i++) {
		if ((w = pl_legend_entry_width(cv, i)) == 0)
			continue;
		total += (total > 0 ? LEGEND_GAP : 0) + w;
	}
	return (total);
}

/* The rows the legend needs when wrapped to the width. */
static int
legend_rows(const struct canvas *cv)
{
	int i, w, used = 0, rows = 0;

	for (i = 0; i < cv->spec->nseries; i++) {
		if ((w = pl_legend_entry_width(cv, i)) == 0)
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
	const struct plot_spec *sp = cv->spec;
	int wy, wt, wl, row, rows, nleg, nxl, nnote;
	int header;

	wy = pl_text_width(sp->ylabel, cv->ascii);
	wt = pl_text_width(sp->title, cv->ascii);
	wl = pl_legend_width(cv);
	cv->title_row = cv->header_row = -1;
	row = 0;
	if (wt > 0 && wy > 0 && wy + TEXT_GAP + wt > cv->W)
		cv->title_row = row++;
	header = wy > 0 || (wt > 0 && cv->title_row < 0);
	cv->legend_top = 0;
	if (wl > 0) {
		int left = wy;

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
	nxl = pl_text_width(sp->xlabel, cv->ascii) > 0;
	nnote = pl_text_width(sp->note, cv->ascii) > 0;
	rows = row + 2 + nxl + nleg + nnote;
	cv->xlabel_merged = 0;
	if (nxl && cv->H - rows < AREA_SHORT_ROWS && !cv->xlabel_own) {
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

/*
 * Would the x label, merged at the right of the tick row, hide a tick
 * label there (the last ones, 5 and 10 on a log axis)?
 */
static int
xlabel_hides_ticks(const struct canvas *cv)
{
	int i, w = pl_text_width(cv->spec->xlabel, cv->ascii), xl;

	if (!cv->xlabel_merged || w == 0)
		return (0);
	xl = w > cv->W ? 0 : cv->W - w;
	for (i = 0; i < cv->x.n; i++)
		if (cv->x.t[i].lstart >= 0 && cv->x.t[i].lstart +
		    (int)strlen(cv->x.t[i].label) + TEXT_GAP > xl)
			return (1);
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
	const struct tick *t;
	int i, len, over = 0, o;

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
	int i, lw = 0, w, over;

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
	int i, n, prev, used[2 * TICK_MAX], nused;

	for (i = n = 0, prev = -1; i < cv->y.n; i++) {
		if (cv->y.t[i].pos < cv->y.lo || cv->y.t[i].pos > cv->y.hi)
			continue;
		cv->y.t[i].at = pl_y_row(cv, cv->y.t[i].pos);
		if (cv->y.t[i].at == prev)
			continue;
		prev = cv->y.t[i].at;
		cv->y.t[n++] = cv->y.t[i];
	}
	cv->y.n = n;
	for (i = n = nused = 0; i < cv->x.n; i++) {
		struct tick t = cv->x.t[i];

		if (t.pos < cv->x.lo || t.pos > cv->x.hi)
			continue;
		t.at = pl_x_col(cv, t.pos);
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
 * Equal scales: a metre as long across as up (or stretch times as long
 * up), a terminal cell taken as twice as high as wide.  The data's shorter range is widened about its
 * middle to match the longer and the plot laid out again for the new
 * ranges (the margin and so the widths change with the ticks), twice;
 * then the axes are set to exactly those ranges, without the widening
 * to whole ticks, and the ticks inside kept.
 */
static int
equalize(struct canvas *cv, char **cause)
{
	double wx, wy, mx, my, c, h, f;
	int it;

	f = cv->spec->stretch > 0 ? cv->spec->stretch : 1;
	for (it = 0;; it++) {
		wx = (double)(cv->C * cv->sx - 1) / cv->sx;
		wy = (double)(cv->R * cv->sy - 1) * 2 / cv->sy / f;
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
	size_t n, row, col, end;
	char *p;

	g->line = xcalloc((size_t)cv->H, sizeof *g->line);
	g->owner = xmalloc((size_t)cv->W * cv->H);
	for (row = 0; row < (size_t)cv->H; row++) {
		const struct cell *c = cv->cell + row * cv->W;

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
/* Find the ranges and lay the plot out, at equal scales if asked. */
static int
plot_lay(struct canvas *cv, char **cause)
{
	const struct plot_spec *sp = cv->spec;

	if (data_ranges(cv, cause) != 0 || layout(cv, cause) != 0)
		return (-1);
	if (sp->equal && !sp->xlog && !sp->clip && equalize(cv, cause) != 0)
		return (-1);
	return (0);
}

/* Start spec as a plot of width by height cells with its texts. */
void
plot_spec_init(struct plot_spec *spec, int width, int height, int ascii,
    const char *title, const char *xlabel, const char *ylabel)
{
	memset(spec, 0, sizeof *spec);
	spec->width = width;
	spec->height = height;
	spec->ascii = ascii;
	spec->title = title;
	spec->xlabel = xlabel;
	spec->ylabel = ylabel;
}

int
plot_render(const struct plot_spec *sp, struct plot_grid *g, char **cause)
{
	struct canvas cv;
	size_t i;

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
	if (sp->nmarks < 0 || sp->nmarks > PLOT_MAX_MARKS ||
	    (sp->nmarks > 0 && sp->marks == NULL)) {
		xasprintf(cause, "%d marks given (allowed: 0 to %d)",
		    sp->nmarks, PLOT_MAX_MARKS);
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
	if (plot_lay(&cv, cause) != 0)
		return (-1);
	if (xlabel_hides_ticks(&cv) && cv.R > AREA_MIN_ROWS) {
		/* A row of the curves, rather than tick labels, makes room. */
		cv.xlabel_own = 1;
		if (plot_lay(&cv, cause) != 0)
			return (-1);
	}

	cv.cell = xmalloc((size_t)cv.W * cv.H * sizeof *cv.cell);
	for (i = 0; i < (size_t)cv.W * cv.H; i++) {
		cv.cell[i].ch = ' ';
		cv.cell[i].owner = 0;
		cv.cell[i].prio = PRIO_EMPTY;
	}
	pl_draw_frame(&cv);
	pl_draw_curves(&cv, g);
	pl_draw_text(&cv);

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
	int i;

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
