/*
 * plot-poly.c -- polylines built point by point for a plot series: the
 * outlines of cars, the cones of a course, arrows.  A NaN point ends one
 * piece and starts the next, which the plot draws as a break.
 */

#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "plot.h"
#include "util.h"

/* Add the point (x, y), growing the arrays as needed. */
void
plot_poly_add(struct plot_poly *p, double x, double y)
{
	if (p->n == p->cap) {
		p->cap = p->cap ? 2 * p->cap : 64;
		p->x = xrealloc(p->x, p->cap * sizeof *p->x);
		p->y = xrealloc(p->y, p->cap * sizeof *p->y);
	}
	p->x[p->n] = x;
	p->y[p->n] = y;
	p->n++;
}

/* End the current piece. */
void
plot_poly_break(struct plot_poly *p)
{
	plot_poly_add(p, NAN, NAN);
}

/* Free the points; p is empty again. */
void
plot_poly_free(struct plot_poly *p)
{
	free(p->x);
	free(p->y);
	memset(p, 0, sizeof *p);
}

/* Make p the series s, under label (NULL: not in the legend). */
void
plot_poly_series(struct plot_series *s, const struct plot_poly *p,
    const char *label)
{
	s->x = p->x;
	s->y = p->y;
	s->n = p->n;
	s->label = label;
}

/*
 * A point (px, py) of a body's frame put at (x, y) turned by th, on a
 * plot whose y is drawn k times its x: the body keeps its shape there.
 */
static void
plot_poly_addrot(struct plot_poly *p, double x, double y, double th,
    double px, double py, double k)
{
	plot_poly_add(p, x + px * cos(th) - py * sin(th),
	    y + (px * sin(th) + py * cos(th)) / k);
}

/*
 * The outline of body b as one closed piece, its centre at (x, y), drawn
 * at angle th on a plot whose y is drawn k times its x (1: equal
 * scales); the caller turns a heading into th for that plot.  A nose of
 * zero length leaves the front square.
 */
void
plot_poly_body(struct plot_poly *p, const struct plot_body *b, double x,
    double y, double th, double k)
{
	double f = b->front, r = -b->rear, w = b->halfw;

	plot_poly_addrot(p, x, y, th, r, -w, k);
	plot_poly_addrot(p, x, y, th, f - b->nose, -w, k);
	if (b->nose > 0)
		plot_poly_addrot(p, x, y, th, f, 0, k);
	plot_poly_addrot(p, x, y, th, f - b->nose, w, k);
	plot_poly_addrot(p, x, y, th, r, w, k);
	plot_poly_addrot(p, x, y, th, r, -w, k);
	plot_poly_break(p);
}
