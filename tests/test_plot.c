/*
 * test_plot.c -- checks of the text-plot canvas: byte sets in both modes,
 * line widths, tick choice, where known series land, the legend, the
 * refusals, non-finite samples, the log axis, clipping, and one golden
 * ASCII plot compared byte for byte.
 */

#include "config.h"

#include <locale.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tests/tap.h"
#include "tui/plot.h"

#define N	501

static double t_s[N], step1[N], step2[N], ramp[N], freq[N], gain[N];

/* Fill the sample series: two step responses, a ramp, a Bode band. */
static void
fill(void)
{
	int i;

	for (i = 0; i < N; i++) {
		t_s[i] = 3.0 * i / (N - 1);
		step1[i] = 0.35 * (1 - exp(-3 * t_s[i]) * cos(5 * t_s[i]));
		step2[i] = 0.33 * (1 - exp(-4 * t_s[i]));
		ramp[i] = t_s[i] / 3.0;
		freq[i] = pow(10.0, -1 + 2.0 * i / (N - 1));
		gain[i] = -10 * log10(1 + freq[i] * freq[i]);
	}
}

/* A two-series step plot with every decoration. */
static void
spec_step(struct plot_spec *sp, int w, int h, int ascii)
{
	memset(sp, 0, sizeof *sp);
	sp->width = w;
	sp->height = h;
	sp->ascii = ascii;
	sp->title = "Step response";
	sp->xlabel = "t [s]";
	sp->ylabel = "r [rad/s]";
	sp->nseries = 2;
	sp->series[0] = (struct plot_series){ t_s, step1, N, "front" };
	sp->series[1] = (struct plot_series){ t_s, step2, N, "zs" };
	sp->nhlines = 1;
	sp->hline[0] = 0.35;
	sp->note = "t90 = 0.41 s";
}

/* A bare plot of one series: no title, labels or legend. */
static void
spec_bare(struct plot_spec *sp, int w, int h, int ascii, const double *x,
    const double *y, size_t n)
{
	memset(sp, 0, sizeof *sp);
	sp->width = w;
	sp->height = h;
	sp->ascii = ascii;
	sp->nseries = 1;
	sp->series[0] = (struct plot_series){ x, y, n, NULL };
}

/* Render, reporting a failure as a TAP diagnostic; returns 0 on success. */
static int
render(const struct plot_spec *sp, struct plot_grid *g)
{
	char *cause = NULL;

	if (plot_render(sp, g, &cause) != 0) {
		printf("# render %dx%d failed: %s\n", sp->width, sp->height,
		    cause);
		free(cause);
		return (-1);
	}
	return (0);
}

/* Decode one UTF-8 code point at *sp, or return -1 when malformed. */
static long
utf8_next(const char **sp)
{
	const unsigned char *s = (const unsigned char *)*sp;
	long c;
	int n, i;

	if (s[0] < 0x80) {
		(*sp)++;
		return (s[0]);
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
	} else
		return (-1);
	for (i = 1; i <= n; i++) {
		if ((s[i] & 0xc0) != 0x80)
			return (-1);
		c = c << 6 | (s[i] & 0x3f);
	}
	if ((n == 1 && c < 0x80) || (n == 2 && c < 0x800) ||
	    (n == 3 && c < 0x10000) || c > 0x10ffff ||
	    (c >= 0xd800 && c <= 0xdfff))
		return (-1);
	*sp += n + 1;
	return (c);
}

/* The code point at column col of line s, or ' ' past its end. */
static long
cell_at(const char *s, int col)
{
	long c = ' ';
	int i;

	for (i = 0; i <= col; i++) {
		if (*s == '\0')
			return (' ');
		if ((c = utf8_next(&s)) < 0)
			return (-1);
	}
	return (c);
}

/*
 * Check the shape of g: height lines, each valid UTF-8 (only ASCII when
 * ascii), at most width code points, no trailing space, no control
 * bytes.  Returns a description of the first fault, or NULL.
 */
static const char *
grid_fault(const struct plot_grid *g, int w, int h, int ascii)
{
	static char why[128];
	const char *s;
	long c;
	int r, n;

	if (g->width != w || g->height != h)
		return ("grid size differs from the spec");
	for (r = 0; r < h; r++) {
		s = g->line[r];
		n = 0;
		while (*s != '\0') {
			if ((c = utf8_next(&s)) < 0) {
				snprintf(why, sizeof why, "row %d: bad UTF-8",
				    r);
				return (why);
			}
			if (ascii && c >= 0x80) {
				snprintf(why, sizeof why, "row %d: byte beyond "
				    "ASCII", r);
				return (why);
			}
			if (c < 0x20 || c == 0x7f) {
				snprintf(why, sizeof why, "row %d: control "
				    "byte", r);
				return (why);
			}
			n++;
		}
		if (n > w) {
			snprintf(why, sizeof why, "row %d: %d cells > %d", r, n,
			    w);
			return (why);
		}
		n = (int)strlen(g->line[r]);
		if (n > 0 && g->line[r][n - 1] == ' ') {
			snprintf(why, sizeof why, "row %d: trailing space", r);
			return (why);
		}
	}
	return (NULL);
}

/* Parse the y tick labels to the left of the axis; returns how many. */
static int
y_labels(const struct plot_grid *g, double *v, int *row, int max)
{
	char buf[64], *end;
	int r, n = 0, len;

	for (r = g->area_y; r < g->area_y + g->area_h && n < max; r++) {
		len = g->area_x - 1;
		if (len >= (int)sizeof buf)
			len = sizeof buf - 1;
		memcpy(buf, g->line[r], (size_t)len);
		buf[len] = '\0';
		if (strspn(buf, " ") == strlen(buf))
			continue;
		v[n] = strtod(buf, &end);
		if (end == buf || strspn(end, " ") != strlen(end))
			return (-1);
		row[n++] = r;
	}
	return (n);
}

/* Parse every number on the x tick row; returns how many, -1 on junk. */
static int
x_labels(const struct plot_grid *g, double *v, int *col, int max)
{
	const char *s = g->line[g->area_y + g->area_h + 1], *p;
	char *end;
	int n = 0;

	for (p = s; *p != '\0' && n < max;) {
		if (*p == ' ') {
			p++;
			continue;
		}
		v[n] = strtod(p, &end);
		if (end == p || (*end != ' ' && *end != '\0'))
			return (-1);
		col[n++] = (int)(p - s);
		p = end;
	}
	return (n);
}

/* Whether d is 1, 2 or 5 times a power of ten. */
static int
is_125(double d)
{
	double f = d / pow(10.0, floor(log10(d) + 1e-9));

	return (fabs(f - 1) < 1e-6 || fabs(f - 2) < 1e-6 ||
	    fabs(f - 5) < 1e-6);
}

/*
 * Check labels v[0..n) form an evenly spaced 1-2-5 sequence (ascending
 * when up, else descending) that covers [lo, hi] with at most one step
 * to spare at either end.
 */
static int
ticks_ok(const double *v, int n, double lo, double hi, int up)
{
	double d, first, last;
	int i;

	if (n < 2)
		return (0);
	d = fabs(v[1] - v[0]);
	if (!is_125(d))
		return (0);
	for (i = 1; i < n; i++)
		if (fabs(fabs(v[i] - v[i - 1]) - d) > d * 1e-6 ||
		    (up ? v[i] < v[i - 1] : v[i] > v[i - 1]))
			return (0);
	first = up ? v[0] : v[n - 1];
	last = up ? v[n - 1] : v[0];
	return (first <= lo + d * 1e-9 && first > lo - d &&
	    last >= hi - d * 1e-9 && last < hi + d);
}

/* Every row and size of the decorated plot has the right shape. */
static void
test_shapes(void)
{
	static const int ws[] = { 20, 21, 27, 40, 57, 76, 80, 133, 300 };
	static const int hs[] = { 6, 7, 8, 11, 16, 24, 50, 100 };
	struct plot_spec sp;
	struct plot_grid g;
	const char *fault = NULL;
	char *cause;
	size_t wi, hi;
	int ascii, rendered = 0, refused = 0, rc;

	for (ascii = 0; ascii <= 1; ascii++) {
		for (wi = 0; wi < sizeof ws / sizeof ws[0]; wi++) {
			for (hi = 0; hi < sizeof hs / sizeof hs[0]; hi++) {
				spec_step(&sp, ws[wi], hs[hi], ascii);
				cause = NULL;
				rc = plot_render(&sp, &g, &cause);
				if (rc != 0) {
					if (cause == NULL || *cause == '\0')
						fault = "refusal without cause";
					free(cause);
					if (ws[wi] >= 27 && hs[hi] >= 8)
						refused++;
					continue;
				}
				rendered++;
				if (fault == NULL)
					fault = grid_fault(&g, ws[wi], hs[hi],
					    ascii);
				plot_free(&g);
			}
		}
	}
	if (!tap_ok(fault == NULL, "decorated plots 20x6..300x100 have the "
	    "requested shape in both modes"))
		printf("#   %s\n", fault);
	tap_ok(refused == 0 && rendered > 100, "with every decoration, all "
	    "sizes from 27x8 up render (%d rendered, %d refused)", rendered,
	    refused);

	spec_step(&sp, 300, 100, 1);
	if (render(&sp, &g) == 0) {
		tap_ok(grid_fault(&g, 300, 100, 1) == NULL &&
		    g.area_w > 250 && g.area_h > 90,
		    "300x100 ASCII uses the space (area %dx%d)", g.area_w,
		    g.area_h);
		plot_free(&g);
	} else
		tap_ok(0, "300x100 ASCII renders");
}

/* A small deterministic generator for the random specs. */
static unsigned long rnd_state = 12345;

/* The next pseudo-random number in [0, n). */
static unsigned long
rnd(unsigned long n)
{
	rnd_state = rnd_state * 6364136223846793005UL + 1442695040888963407UL;
	return ((rnd_state >> 33) % n);
}

/* A pseudo-random sample: ordinary, huge, tiny, zero or not finite. */
static double
rnd_value(void)
{
	switch (rnd(12)) {
	case 0:
		return (NAN);
	case 1:
		return (rnd(2) ? INFINITY : -INFINITY);
	case 2:
		return ((rnd(2) ? 1 : -1) * 1e300);
	case 3:
		return (1e-300 * (double)rnd(100));
	case 4:
		return (0);
	default:
		return ((double)rnd(2001) / 100 - 10);
	}
}

/* Random sizes, flags and data never crash and keep the shape. */
static void
test_random(void)
{
	static double x[PLOT_MAX_SERIES][40], y[PLOT_MAX_SERIES][40];
	struct plot_spec sp;
	struct plot_grid g;
	const char *fault = NULL;
	char *cause;
	int iter, i, j, ok = 0, refused = 0;

	for (iter = 0; iter < 400 && fault == NULL; iter++) {
		memset(&sp, 0, sizeof sp);
		sp.width = 20 + (int)rnd(120);
		sp.height = 6 + (int)rnd(40);
		sp.ascii = (int)rnd(2);
		sp.xlog = rnd(4) == 0;
		sp.clip = rnd(3) == 0;
		sp.ymin = -(double)rnd(5);
		sp.ymax = 1 + (double)rnd(5);
		sp.title = rnd(2) ? "a title" : NULL;
		sp.ylabel = rnd(2) ? "y [m]" : NULL;
		sp.xlabel = rnd(2) ? "x [s]" : NULL;
		sp.note = rnd(3) == 0 ? "note" : NULL;
		sp.nseries = 1 + (int)rnd(PLOT_MAX_SERIES);
		for (i = 0; i < sp.nseries; i++) {
			for (j = 0; j < 40; j++) {
				x[i][j] = sp.xlog ? pow(10.0,
				    (double)rnd(600) / 100 - 3) : rnd_value();
				y[i][j] = rnd_value();
			}
			sp.series[i] = (struct plot_series){ x[i], y[i],
			    rnd(41), rnd(2) ? "s" : NULL };
		}
		sp.nhlines = (int)rnd(PLOT_MAX_HLINES + 1);
		for (i = 0; i < sp.nhlines; i++)
			sp.hline[i] = rnd_value();
		cause = NULL;
		if (plot_render(&sp, &g, &cause) != 0) {
			if (cause == NULL || *cause == '\0')
				fault = "refusal without a cause";
			free(cause);
			refused++;
			continue;
		}
		fault = grid_fault(&g, sp.width, sp.height, sp.ascii);
		plot_free(&g);
		ok++;
	}
	if (!tap_ok(fault == NULL && ok > 100, "400 random specs with "
	    "extreme and non-finite data keep the shape or say why (%d "
	    "rendered, %d refused)", ok, refused))
		printf("#   iteration %d: %s\n", iter, fault ? fault : "");
}

/* ASCII mode gives ASCII only; UTF-8 mode gives valid braille. */
static void
test_modes(void)
{
	struct plot_spec sp;
	struct plot_grid g;
	const char *s;
	long c;
	int r, braille = 0, other = 0, ok;

	spec_step(&sp, 76, 20, 1);
	sp.title = "Step \xce\xb2 response";	/* a beta, made '?' */
	if (render(&sp, &g) == 0) {
		ok = 1;
		for (r = 0; r < g.height; r++)
			for (s = g.line[r]; *s != '\0'; s++)
				if ((unsigned char)*s >= 0x80)
					ok = 0;
		tap_ok(ok, "ASCII mode writes only ASCII bytes");
		tap_ok(strstr(g.line[0], "Step ? response") != NULL,
		    "ASCII mode shows a non-ASCII title character as '?'");
		plot_free(&g);
	} else {
		tap_ok(0, "ASCII mode renders");
		tap_ok(0, "ASCII mode title");
	}

	spec_step(&sp, 76, 20, 0);
	sp.title = "Step \xce\xb2 \x1b[31m";	/* beta kept, ESC made '?' */
	if (render(&sp, &g) == 0) {
		tap_ok(grid_fault(&g, 76, 20, 0) == NULL,
		    "UTF-8 mode lines are valid UTF-8 of the right width");
		for (r = g.area_y; r < g.area_y + g.area_h; r++) {
			s = g.line[r];
			while (*s != '\0' && (c = utf8_next(&s)) >= 0) {
				if (c > 0x2800 && c <= 0x28ff)
					braille++;
				else if (c >= 0x80 && c != 0x2502 &&
				    c != 0x2524)
					other++;
			}
		}
		tap_ok(braille > 50 && other == 0, "UTF-8 curves are braille "
		    "(%d cells, %d other non-ASCII)", braille, other);
		tap_ok(strstr(g.line[0], "Step \xce\xb2 ?[31m") != NULL,
		    "UTF-8 mode keeps a beta and defuses an escape");
		plot_free(&g);
	} else {
		tap_ok(0, "UTF-8 mode renders");
		tap_ok(0, "UTF-8 braille");
		tap_ok(0, "UTF-8 title");
	}
}

/* Ticks are 1-2-5 steps that cover the data, on both axes. */
static void
test_ticks(void)
{
	static const struct {
		double lo, hi;
	} ranges[] = {
		{ 0, 0.42 }, { -3.7, 12.9 }, { 1000, 1730 }, { -0.003, -0.001 },
		{ 0.5, 1 }, { 5, 6 }, { 1e7, 3.3e7 }, { 2e-7, 9e-7 },
		{ -1e-3, 1e-3 }, { 7, 7 }, { -0.2, 0.25 }
	};
	static const int heights[] = { 6, 8, 19, 30 };
	struct plot_spec sp;
	struct plot_grid g;
	double x[2] = { 0, 2.9 }, y[2], v[64], lo, hi;
	int at[64], i, n, h, bad = 0, zero_in = 1;
	size_t k, hk;

	for (k = 0; k < sizeof ranges / sizeof ranges[0]; k++) {
		for (hk = 0; hk < sizeof heights / sizeof heights[0]; hk++) {
			h = heights[hk];
			y[0] = ranges[k].lo;
			y[1] = ranges[k].hi;
			spec_bare(&sp, 60, h, 1, x, y, 2);
			if (render(&sp, &g) != 0) {
				bad++;
				continue;
			}
			lo = y[0];
			hi = y[1];
			if (lo > 0 && lo <= hi / 2)
				lo = 0;
			if (hi < 0 && hi >= lo / 2)
				hi = 0;
			if (lo == hi)
				lo = 0;
			n = y_labels(&g, v, at, 64);
			if (n < 2 || !ticks_ok(v, n, fmin(lo, hi),
			    fmax(lo, hi), 0)) {
				printf("# y ticks for [%g, %g] at height %d:",
				    lo, hi, h);
				for (i = 0; i < n; i++)
					printf(" %g", v[i]);
				printf("\n");
				bad++;
			}
			for (i = 1; i < n; i++)
				if (at[i] - at[i - 1] < (h >= 8 ? 2 : 1))
					bad++;
			if (k == 4 && v[n - 1] != 0)
				zero_in = 0;
			if (k == 5 && v[n - 1] == 0)
				zero_in = 0;
			n = x_labels(&g, v, at, 64);
			if (n < 2 || !ticks_ok(v, n, 0, 2.9, 1)) {
				printf("# x ticks for [0, 2.9]:");
				for (i = 0; i < n; i++)
					printf(" %g", v[i]);
				printf("\n");
				bad++;
			}
			plot_free(&g);
		}
	}
	tap_ok(bad == 0, "ticks are 1-2-5 steps covering the data, rows "
	    "apart, on both axes");

	bad = 0;
	for (k = 0; k < sizeof ranges / sizeof ranges[0]; k++) {
		x[0] = ranges[k].lo;
		x[1] = ranges[k].hi;
		y[0] = 0;
		y[1] = 1;
		spec_bare(&sp, 20, 6, 0, x, y, 2);
		if (render(&sp, &g) != 0) {
			bad++;
			continue;
		}
		lo = x[0];
		hi = x[1];
		if (lo == hi) {
			lo -= fabs(lo) / 2;
			hi += fabs(hi) / 2;
		}
		n = x_labels(&g, v, at, 64);
		if (n < 2 || v[0] > lo || v[n - 1] < hi) {
			printf("# x labels for [%g, %g] at 20x6:", lo, hi);
			for (i = 0; i < n; i++)
				printf(" %g", v[i]);
			printf("\n");
			bad++;
		}
		plot_free(&g);
	}
	tap_ok(bad == 0, "at 20x6 the x labels still reach both ends of the "
	    "data");
	tap_ok(zero_in, "y takes in 0 for data in [0.5, 1] but not for "
	    "[5, 6]");
}

/* A straight line and a step land on the cells they should. */
static void
test_placement(void)
{
	struct plot_spec sp;
	struct plot_grid g;
	double x[2] = { 0, 1 }, y[2] = { 0, 1 }, want;
	double sx[201], sy[201];
	int r, c, n, row, ok = 1, mid;

	spec_bare(&sp, 50, 14, 1, x, y, 2);
	if (render(&sp, &g) == 0) {
		for (c = 0; c < g.area_w; c++) {
			n = 0;
			row = -1;
			for (r = 0; r < g.area_h; r++)
				if (cell_at(g.line[g.area_y + r],
				    g.area_x + c) == '*') {
					n++;
					row = r;
				}
			want = (g.area_h - 1) -
			    (double)c * (g.area_h - 1) / (g.area_w - 1);
			if (n != 1 || fabs(row - want) > 0.5 + 1e-9) {
				printf("# column %d: %d stars, row %d, want "
				    "%g\n", c, n, row, want);
				ok = 0;
			}
		}
		tap_ok(ok, "the line y = x runs corner to corner, one cell per "
		    "column, on the nearest row");
		plot_free(&g);
	} else
		tap_ok(0, "the line y = x renders");

	for (n = 0; n < 201; n++) {
		sx[n] = n * 0.01;
		sy[n] = sx[n] >= 1 ? 1 : 0;
	}
	spec_bare(&sp, 50, 14, 1, sx, sy, 201);
	ok = 1;
	if (render(&sp, &g) == 0) {
		mid = (int)floor((g.area_w - 1) / 2.0 + 0.5);
		for (c = 0; c < g.area_w; c++) {
			for (r = 0; r < g.area_h; r++) {
				int star = cell_at(g.line[g.area_y + r],
				    g.area_x + c) == '*';
				int want_star;

				if (c < mid - 1)
					want_star = r == g.area_h - 1;
				else if (c > mid)
					want_star = r == 0;
				else
					continue;
				if (star != want_star)
					ok = 0;
			}
		}
		for (r = 0; r < g.area_h; r++)
			if (cell_at(g.line[g.area_y + r], g.area_x + mid - 1)
			    != '*' && cell_at(g.line[g.area_y + r],
			    g.area_x + mid) != '*')
				ok = 0;
		tap_ok(ok, "a unit step at x = 1 lies on the bottom row, rises "
		    "at the middle column and runs along the top");
		plot_free(&g);
	} else
		tap_ok(0, "the step renders");
}

/* The legend names every series with its pen; owners match the pens. */
static void
test_legend(void)
{
	struct plot_spec sp;
	struct plot_grid g;
	int r, c, ok = 1, found = 0, stars = 0;
	long ch;
	char all[8192];

	spec_step(&sp, 76, 20, 1);
	if (render(&sp, &g) == 0) {
		all[0] = '\0';
		for (r = 0; r < g.height; r++) {
			strncat(all, g.line[r], sizeof all - strlen(all) - 2);
			strcat(all, "\n");
		}
		tap_ok(strstr(all, "* front") != NULL &&
		    strstr(all, "# zs") != NULL,
		    "the ASCII legend names each series by its pen");
		for (r = g.area_y; r < g.area_y + g.area_h; r++) {
			for (c = g.area_x; c < g.width; c++) {
				ch = cell_at(g.line[r], c);
				unsigned char o = g.owner[r * g.width + c];

				if (ch == '*') {
					stars++;
					if (o != 1)
						ok = 0;
				}
				if (ch == '#' && o != 2)
					ok = 0;
				if ((ch == ' ' || ch == '-') && o != 0)
					ok = 0;
			}
		}
		tap_ok(ok && stars > 10, "owner[] gives '*' cells to series 1, "
		    "'#' to series 2, others to none");
		plot_free(&g);
	} else {
		tap_ok(0, "legend plot renders");
		tap_ok(0, "owners");
	}

	spec_step(&sp, 76, 20, 0);
	if (render(&sp, &g) == 0) {
		for (r = g.area_y; r < g.area_y + g.area_h; r++)
			for (c = g.area_x; c < g.width; c++)
				if (cell_at(g.line[r], c) == '#')
					found++;
		tap_ok(strstr(g.line[0], "* front   # zs") != NULL && found > 0,
		    "the UTF-8 legend names each series by the marker on its "
		    "curve");
		plot_free(&g);
	} else
		tap_ok(0, "UTF-8 legend renders");

	spec_step(&sp, 40, 12, 0);
	sp.nseries = 1;
	sp.title = NULL;
	if (render(&sp, &g) == 0) {
		tap_ok(strstr(g.line[0], "\xe2\xa0\x92\xe2\xa0\x92 front") !=
		    NULL, "a lone UTF-8 series is named beside a braille "
		    "sample");
		plot_free(&g);
	} else
		tap_ok(0, "lone series renders");

	spec_step(&sp, 30, 16, 1);
	sp.series[0].label = "front steer only";
	sp.series[1].label = "zero sideslip";
	if (render(&sp, &g) == 0) {
		all[0] = '\0';
		for (r = g.area_y + g.area_h; r < g.height; r++) {
			strncat(all, g.line[r], sizeof all - strlen(all) - 2);
			strcat(all, "\n");
		}
		tap_ok(strstr(all, "* front steer only\n") != NULL &&
		    strstr(all, "# zero sideslip\n") != NULL,
		    "a legend too wide for the header wraps under the plot");
		plot_free(&g);
	} else
		tap_ok(0, "wrapped legend renders");
}

/* Tiny, huge and malformed requests are refused with a message. */
static void
test_refusals(void)
{
	static const int bad[][2] = {
		{ 19, 6 }, { 20, 5 }, { 0, 0 }, { -5, 10 }, { 10, -1 },
		{ 1001, 10 }
	};
	struct plot_spec sp;
	struct plot_grid g;
	double x[3] = { 0, 1, 2 }, y[3] = { 0, 1, 0 };
	double nan3[3] = { NAN, NAN, NAN };
	char *cause;
	size_t k;
	int ok = 1, rc;

	for (k = 0; k < sizeof bad / sizeof bad[0]; k++) {
		spec_bare(&sp, bad[k][0], bad[k][1], 1, x, y, 3);
		cause = NULL;
		if (plot_render(&sp, &g, &cause) != -1 || cause == NULL ||
		    (k < 5 && strstr(cause, "too small (need at least 20x6)")
		    == NULL) || g.line != NULL)
			ok = 0;
		if (k == 0)
			printf("# %s\n", cause);
		free(cause);
		plot_free(&g);
	}
	tap_ok(ok, "sizes below 20x6 or above the maximum are refused with "
	    "the limit named");

	spec_bare(&sp, 20, 6, 0, x, y, 3);
	sp.xlabel = "t [s]";
	sp.ylabel = "r";
	if (render(&sp, &g) == 0) {
		tap_ok(grid_fault(&g, 20, 6, 0) == NULL && g.area_h >= 2,
		    "20x6 with axis labels renders (area %dx%d)", g.area_w,
		    g.area_h);
		plot_free(&g);
	} else
		tap_ok(0, "20x6 renders");

	spec_step(&sp, 20, 6, 1);
	cause = NULL;
	rc = plot_render(&sp, &g, &cause);
	tap_ok(rc == -1 && cause != NULL &&
	    strstr(cause, "height 6") != NULL,
	    "a 20x6 plot with too much around it says why: %s",
	    cause ? cause : "(none)");
	free(cause);

	spec_bare(&sp, 40, 10, 1, nan3, y, 3);
	cause = NULL;
	rc = plot_render(&sp, &g, &cause);
	tap_ok(rc == -1 && cause != NULL &&
	    strstr(cause, "finite") != NULL, "all-NaN data is refused: %s",
	    cause ? cause : "(none)");
	free(cause);

	spec_bare(&sp, 40, 10, 1, NULL, NULL, 3);
	cause = NULL;
	rc = plot_render(&sp, &g, &cause);
	tap_ok(rc == -1 && cause != NULL,
	    "a series without data pointers is refused: %s",
	    cause ? cause : "(none)");
	free(cause);

	spec_bare(&sp, 40, 10, 1, x, y, 3);
	sp.nseries = PLOT_MAX_SERIES + 1;
	cause = NULL;
	rc = plot_render(&sp, &g, &cause);
	tap_ok(rc == -1 && cause != NULL,
	    "too many series are refused: %s", cause ? cause : "(none)");
	free(cause);

	spec_bare(&sp, 40, 10, 1, x, y, 3);
	sp.clip = 1;
	sp.ymin = 1;
	sp.ymax = 1;
	cause = NULL;
	rc = plot_render(&sp, &g, &cause);
	tap_ok(rc == -1 && cause != NULL,
	    "an empty clip range is refused: %s", cause ? cause : "(none)");
	free(cause);
}

/* NaN and Inf samples are skipped, not drawn and not ranged. */
static void
test_nonfinite(void)
{
	struct plot_spec sp;
	struct plot_grid g;
	double x[N], y[N], v[64];
	int at[64], i, n, r, ok = 1;

	for (i = 0; i < N; i++) {
		x[i] = t_s[i];
		y[i] = ramp[i];
	}
	y[10] = NAN;
	y[200] = INFINITY;
	y[201] = -INFINITY;
	x[300] = NAN;
	x[301] = INFINITY;
	y[N - 1] = NAN;
	spec_bare(&sp, 60, 16, 1, x, y, N);
	if (render(&sp, &g) == 0) {
		for (r = 0; r < g.height; r++)
			if (strstr(g.line[r], "nan") || strstr(g.line[r],
			    "inf") || strstr(g.line[r], "NaN"))
				ok = 0;
		n = y_labels(&g, v, at, 64);
		tap_ok(ok && n >= 2 && v[0] == 1 && v[n - 1] == 0,
		    "NaN and Inf samples are skipped: the y axis spans the "
		    "finite data, 0 to 1");
		plot_free(&g);
	} else
		tap_ok(0, "a series with NaN and Inf renders");

	for (i = 0; i < N; i++)
		y[i] = i % 2 ? NAN : ramp[i];
	spec_bare(&sp, 60, 16, 0, x, y, N);
	if (render(&sp, &g) == 0) {
		tap_ok(grid_fault(&g, 60, 16, 0) == NULL,
		    "isolated finite points between NaNs render as dots");
		plot_free(&g);
	} else
		tap_ok(0, "alternating NaN renders");
}

/* The log axis puts the decades in place and refuses x <= 0. */
static void
test_log(void)
{
	struct plot_spec sp;
	struct plot_grid g;
	double one[1] = { 1 }, half[1] = { -5 }, v[64];
	double xbad[3] = { 0, 1, 2 }, ybad[3] = { 1, 2, 3 };
	char *cause;
	int at[64], n, i, col, found = 0, mark = 0, r, rc;

	spec_bare(&sp, 60, 14, 1, freq, gain, N);
	sp.xlog = 1;
	sp.xlabel = "f [Hz]";
	sp.nseries = 2;
	sp.series[1] = (struct plot_series){ one, half, 1, NULL };
	if (render(&sp, &g) == 0) {
		col = g.area_x + (int)floor((2 * g.area_w - 1) / 2.0 + 0.5) / 2;
		n = x_labels(&g, v, at, 64);
		for (i = 0; i < n; i++)
			if (v[i] == 1)
				found = at[i];
		tap_abs(found, col, 0, "the label 1 of a 0.1-10 Hz log axis "
		    "sits in the middle column");
		for (r = g.area_y; r < g.area_y + g.area_h; r++)
			if (cell_at(g.line[r], col) == '#')
				mark++;
		tap_ok(mark == 1 && cell_at(g.line[g.area_y + g.area_h], col)
		    == '+', "a tick and a point at x = 1 are in that column "
		    "(%d) too", col);
		found = 0;
		for (i = 0; i < n; i++)
			if (v[i] == 0.1 || v[i] == 10 || v[i] == 2 ||
			    v[i] == 5 || v[i] == 0.2 || v[i] == 0.5)
				found++;
		tap_ok(found == 6 && n == 7, "decades 0.1 1 10 and their 2 "
		    "and 5 are labelled (%d labels)", n);
		plot_free(&g);
	} else {
		tap_ok(0, "log plot renders");
		tap_ok(0, "log labels");
	}

	spec_bare(&sp, 20, 8, 0, freq, gain, N);
	sp.xlog = 1;
	if (render(&sp, &g) == 0) {
		n = x_labels(&g, v, at, 64);
		tap_ok(grid_fault(&g, 20, 8, 0) == NULL && n >= 2,
		    "a narrow log axis keeps what labels fit (%d)", n);
		plot_free(&g);
	} else
		tap_ok(0, "narrow log renders");

	/*
	 * A short pane with a legend row and a note, as the Bode view at
	 * 80x24 with a 4WS law: a row of the curves, not the labels 5 and
	 * 10, gives way to the x label.
	 */
	spec_bare(&sp, 40, 11, 1, freq, gain, N);
	sp.xlog = 1;
	sp.xlabel = "f [Hz]";
	sp.ylabel = "phase [deg] of r/df, Ay/df";
	sp.note = "lag at 1 Hz";
	sp.nseries = 4;
	for (i = 0; i < 4; i++)
		sp.series[i] = (struct plot_series){ freq, gain, N,
		    i == 0 ? "r" : i == 1 ? "Ay" : i == 2 ? "front r" :
		    "front Ay" };
	if (render(&sp, &g) == 0) {
		n = x_labels(&g, v, at, 64);
		found = 0;
		for (i = 0; i < n; i++)
			found += v[i] == 1 || v[i] == 5 || v[i] == 10;
		tap_ok(found == 3 && strstr(g.line[g.area_y + g.area_h + 2],
		    "f [Hz]") != NULL, "a short log plot with a legend row "
		    "labels 1, 5 and 10 and keeps f [Hz] on its own row "
		    "(%d of 3, %d rows of curves)", found, g.area_h);
		plot_free(&g);
	} else
		tap_ok(0, "short log plot renders");

	spec_bare(&sp, 60, 14, 1, xbad, ybad, 3);
	sp.xlog = 1;
	cause = NULL;
	rc = plot_render(&sp, &g, &cause);
	tap_ok(rc == -1 && cause != NULL &&
	    strstr(cause, "x > 0") != NULL && strstr(cause, "x = 0") != NULL,
	    "x = 0 on a log axis is refused: %s", cause ? cause : "(none)");
	free(cause);
}

/* Reference levels are dashed and labelled, and beat the curves. */
static void
test_hlines(void)
{
	struct plot_spec sp;
	struct plot_grid g;
	int r, labelled = 0, dashed = 0;

	spec_step(&sp, 76, 20, 1);
	if (render(&sp, &g) == 0) {
		for (r = g.area_y; r < g.area_y + g.area_h; r++) {
			if (strstr(g.line[r], "0.35") != NULL)
				labelled = r;
			if (strstr(g.line[r], "-- --") != NULL)
				dashed = r;
		}
		tap_ok(labelled > 0 && labelled == dashed,
		    "the steady state 0.35 is a dashed line labelled with its "
		    "value");
		plot_free(&g);
	} else
		tap_ok(0, "hline plot renders");

	spec_step(&sp, 76, 20, 0);
	sp.hlabel[0] = "r_ss";
	sp.series[1].y = step1;	/* both curves end on the level */
	if (render(&sp, &g) == 0) {
		labelled = 0;
		for (r = g.area_y; r < g.area_y + g.area_h; r++)
			if (strstr(g.line[r], "r_ss") != NULL)
				labelled++;
		tap_ok(labelled == 1, "a reference label stays whole where "
		    "curves run along it");
		plot_free(&g);
	} else
		tap_ok(0, "hline label plot renders");
}

/* Clipping cuts a growing response at the edge and marks it. */
static void
test_clip(void)
{
	struct plot_spec sp;
	struct plot_grid g;
	double y[N], v[64];
	size_t k;
	int at[64], i, n, ok;

	for (i = 0; i < N; i++)
		y[i] = i < N / 2 ? exp(4 * t_s[i]) - 1 : 1e300 * i;
	spec_bare(&sp, 60, 14, 1, t_s, y, N);
	sp.clip = 1;
	sp.ymin = -1;
	sp.ymax = 5;
	if (render(&sp, &g) == 0) {
		n = y_labels(&g, v, at, 64);
		ok = n >= 2 && v[0] >= 5 && v[0] < 10 && v[n - 1] <= -1 &&
		    v[n - 1] > -5;
		tap_ok(ok && strchr(g.line[g.area_y], '^') != NULL,
		    "a clipped response keeps the fixed range and marks the "
		    "edge with '^'");
		for (i = 0, k = 0; n >= 2 && i < N; i++)
			if (y[i] > v[0] || y[i] < v[n - 1])
				k++;
		tap_rel((double)g.nclipped, (double)k, 0, "nclipped counts the "
		    "samples beyond the axis (%zu)", k);
		plot_free(&g);
	} else
		tap_ok(0, "clipped plot renders");

	for (i = 0; i < N; i++)
		y[i] = i % 3 ? 1e308 : -1e308;
	spec_bare(&sp, 60, 14, 0, t_s, y, N);
	sp.clip = 1;
	sp.ymin = 0;
	sp.ymax = 1;
	if (render(&sp, &g) == 0) {
		tap_ok(grid_fault(&g, 60, 14, 0) == NULL &&
		    g.nclipped == (size_t)N, "samples at +-1e308 are clipped, "
		    "not drawn to the end of the world");
		plot_free(&g);
	} else
		tap_ok(0, "extreme clipped plot renders");

	y[0] = -1e308;
	y[1] = 1e308;
	spec_bare(&sp, 60, 14, 0, t_s, y, 2);
	{
		char *cause = NULL;
		int rc;

		rc = plot_render(&sp, &g, &cause);
	tap_ok(rc == -1 && cause != NULL,
		    "an unclipped range wider than a double is refused: %s",
		    cause ? cause : "(none)");
		free(cause);
	}
}

/* The same spec renders the same text, whatever LC_NUMERIC says. */
static void
test_determinism(void)
{
	static const char *locales[] = { "de_DE.UTF-8", "fr_FR.UTF-8",
	    "de_DE", "fr_FR", "ru_RU.UTF-8" };
	struct plot_spec sp;
	struct plot_grid a, b;
	size_t k;
	int r, same = 1;
	const char *got = NULL;

	spec_step(&sp, 76, 20, 0);
	sp.hline[0] = 0.3509;
	if (render(&sp, &a) != 0 || render(&sp, &b) != 0) {
		tap_ok(0, "determinism renders");
		tap_ok(0, "locale");
		return;
	}
	for (r = 0; r < a.height; r++)
		if (strcmp(a.line[r], b.line[r]) != 0)
			same = 0;
	tap_ok(same && memcmp(a.owner, b.owner, (size_t)a.width * a.height)
	    == 0, "two renders of one spec are identical");
	plot_free(&b);

	for (k = 0; k < sizeof locales / sizeof locales[0] && got == NULL; k++)
		if (setlocale(LC_NUMERIC, locales[k]) != NULL &&
		    strcmp(localeconv()->decimal_point, ".") != 0)
			got = locales[k];
	if (got == NULL)
		tap_ok(1, "# SKIP no locale with a decimal comma installed");
	else {
		same = render(&sp, &b) == 0;
		for (r = 0; same && r < a.height; r++)
			if (strcmp(a.line[r], b.line[r]) != 0)
				same = 0;
		tap_ok(same, "LC_NUMERIC=%s changes nothing", got);
		if (same || b.line != NULL)
			plot_free(&b);
	}
	setlocale(LC_NUMERIC, "C");
	plot_free(&a);
}

/* Print text as TAP diagnostics, one "# " line per line. */
static void
print_commented(const char *s)
{
	const char *nl;

	while (*s != '\0') {
		nl = strchr(s, '\n');
		if (nl == NULL)
			nl = s + strlen(s);
		printf("# %.*s\n", (int)(nl - s), s);
		s = *nl != '\0' ? nl + 1 : nl;
	}
}

/* One small ASCII plot matches the reviewed golden text exactly. */
static void
test_golden(void)
{
	struct plot_spec sp;
	struct plot_grid g;
	const char *dir = getenv("srcdir");
	char path[4096], got[8192], want[8192];
	double t[101], y1[101], y2[101];
	size_t n;
	FILE *f;
	int i;

	for (i = 0; i <= 100; i++) {
		t[i] = i * 0.01;
		y1[i] = 1 - exp(-t[i] / 0.2);
		y2[i] = 1 - exp(-t[i] / 0.1) * cos(t[i] * 20);
	}
	memset(&sp, 0, sizeof sp);
	sp.width = 44;
	sp.height = 14;
	sp.ascii = 1;
	sp.title = "Step";
	sp.xlabel = "t [s]";
	sp.ylabel = "y [-]";
	sp.nseries = 2;
	sp.series[0] = (struct plot_series){ t, y1, 101, "lag" };
	sp.series[1] = (struct plot_series){ t, y2, 101, "osc" };
	sp.nhlines = 1;
	sp.hline[0] = 1;
	sp.hlabel[0] = "ss";
	sp.note = "golden";
	if (render(&sp, &g) != 0) {
		tap_ok(0, "golden plot renders");
		return;
	}
	got[0] = '\0';
	for (i = 0; i < g.height; i++) {
		strcat(got, g.line[i]);
		strcat(got, "\n");
	}
	plot_free(&g);
	snprintf(path, sizeof path, "%s/tests/golden/plot-step-ascii.txt",
	    dir != NULL ? dir : ".");
	if ((f = fopen(path, "r")) == NULL) {
		tap_ok(0, "golden file %s is readable", path);
		print_commented(got);
		return;
	}
	n = fread(want, 1, sizeof want - 1, f);
	want[n] = '\0';
	fclose(f);
	if (!tap_ok(strcmp(got, want) == 0, "a 44x14 ASCII plot matches "
	    "tests/golden/plot-step-ascii.txt"))
		print_commented(got);
}

/* Run every check and print the plan. */
int
main(void)
{
	fill();
	test_shapes();
	test_random();
	test_modes();
	test_ticks();
	test_placement();
	test_legend();
	test_refusals();
	test_nonfinite();
	test_log();
	test_hlines();
	test_clip();
	test_determinism();
	test_golden();
	return (tap_done());
}
