/*
 * test_course.c -- unit tests of the ISO 3888 courses: both courses'
 * lanes written out from the standard's rules for two widths, the
 * reference line (levels, blends, their ends), the margin line, and the
 * cone test on planted paths (a straight run a millimetre either side
 * of a line, a slanted run whose deepest corner is at a lane's end, a
 * weave checked against a brute-force search at a 10 um pitch).
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"
#include "tests/fixture.h"
#include "tests/tap.h"

#define PI	MDL_PI

/* The lanes by the rules, written out again. */
static void
test_geometry(void)
{
	struct course c;
	const char *why;
	double W, wA, wB, wC;
	int i;

	for (i = 0; i < 2; i++) {
		W = i == 0 ? 1.7 : 2.5;
		wA = 1.1 * W + 0.25;
		tap_ok(course_init(&c, COURSE_3888_1, COURSE_CENTRE, &T1, W,
		    &why) == 0, "3888-1 lays out for W = %g", W);
		wB = 1.2 * W + 0.25;
		wC = 1.3 * W + 0.25;
		tap_abs(c.length, 110, 0, "3888-1 is 110 m");
		tap_abs(c.E, 3, 0, "3888-1 blends 3 m into the lanes");
		tap_ok(c.lane[0].x0 == 0 && c.lane[0].x1 == 15 &&
		    c.lane[1].x0 == 45 && c.lane[1].x1 == 70 &&
		    c.lane[2].x0 == 95 && c.lane[2].x1 == 110,
		    "3888-1 lanes at 0-15, 45-70, 95-110 m");
		tap_abs(c.lane[0].w, wA, 1e-12, "3888-1 wA, W = %g", W);
		tap_abs(c.lane[1].w, wB, 1e-12, "3888-1 wB");
		tap_abs(c.lane[2].w, wC, 1e-12, "3888-1 wC");
		tap_abs(c.lane[0].yc, 0, 0, "3888-1 A centred on 0");
		tap_abs(course_side_y(&c, 3), 3.5, 1e-12,
		    "3888-1 B's right line at 3.5 m");
		tap_abs(course_side_y(&c, 5), course_side_y(&c, 1), 1e-12,
		    "3888-1 C's right line in line with A's");
		tap_abs(c.lane[2].yc, (wC - wA) / 2, 1e-12, "3888-1 C centre");
		tap_abs(c.front, T1.a + 0.8, 1e-12, "body a + 0.8 ahead");
		tap_abs(c.rear, T1.b + 0.8, 1e-12, "body b + 0.8 behind");

		tap_ok(course_init(&c, COURSE_3888_2, COURSE_CENTRE, &T1, W,
		    &why) == 0, "3888-2 lays out for W = %g", W);
		wB = W + 1;
		tap_abs(c.length, 61, 0, "3888-2 is 61 m");
		tap_abs(c.E, 0, 0, "3888-2 blends across the gaps only");
		tap_ok(c.lane[0].x0 == 0 && c.lane[0].x1 == 12 &&
		    c.lane[1].x0 == 25.5 && c.lane[1].x1 == 36.5 &&
		    c.lane[2].x0 == 49 && c.lane[2].x1 == 61,
		    "3888-2 lanes at 0-12, 25.5-36.5, 49-61 m");
		tap_abs(c.lane[0].w, wA, 1e-12, "3888-2 wA");
		tap_abs(c.lane[1].w, wB, 1e-12, "3888-2 wB = W + 1");
		tap_abs(c.lane[2].w, 3, 1e-12, "3888-2 wC = 3 m");
		tap_abs(c.lane[1].yc, wA / 2 + 1 + wB / 2, 1e-12,
		    "3888-2 B: 1 m gap left of A");
		tap_abs(c.lane[2].yc, (3 - wA) / 2, 1e-12,
		    "3888-2 C's right line in line with A's");
	}
	/* Table 1's car, W = 1.7 m, in figures */
	course_init(&c, COURSE_3888_1, COURSE_CENTRE, &T1, 1.7, &why);
	tap_abs(c.lane[1].yc, 4.645, 1e-12, "3888-1 B centre 4.645 m at 1.7");
	tap_abs(c.lane[2].yc, 0.17, 1e-12, "3888-1 C centre 0.17 m at 1.7");
	REFUSED(course_init(&c, COURSE_3888_1, COURSE_CENTRE, &T1, 0.99,
	    &why), "W = 0.99 m refused (%s)", why);
	REFUSED(course_init(&c, COURSE_3888_1, COURSE_CENTRE, &T1, 3.01,
	    &why), "W = 3.01 m refused");
	REFUSED(course_init(&c, COURSE_3888_1, COURSE_CENTRE, &T1, NAN,
	    &why), "W = NaN refused");
	REFUSED(course_init(&c, COURSE_NKINDS, COURSE_CENTRE, &T1, 1.7,
	    &why), "no such course refused");
	tap_ok(strcmp(course_name(COURSE_3888_1), "iso3888-1") == 0 &&
	    strcmp(course_name(COURSE_3888_2), "iso3888-2") == 0 &&
	    course_name(COURSE_NKINDS) == NULL, "course names");
	tap_ok(strcmp(course_side_name(3), "B right") == 0 &&
	    course_side_name(6) == NULL, "side names");
}

/* The blend of the issue, written out. */
static double
blend(double y0, double y1, double x0, double x1, double x)
{
	double s = (x - x0) / (x1 - x0);

	return (y0 + (y1 - y0) * (1 - cos(PI * s)) / 2);
}

/* The reference line: levels, blends from E before to E after each gap. */
static void
test_yref(void)
{
	struct course c;
	const char *why;
	double yB, yC, x;

	course_init(&c, COURSE_3888_1, COURSE_CENTRE, &T1, 1.7, &why);
	yB = c.lane[1].yc;
	yC = c.lane[2].yc;
	tap_abs(course_yref(&c, -20), 0, 0, "3888-1 y_ref 0 before");
	tap_abs(course_yref(&c, 12), 0, 0, "3888-1 y_ref 0 to 12 m");
	tap_abs(course_yref(&c, 30), yB / 2, 1e-12, "half way at 30 m");
	for (x = 12.5; x < 48; x += 3.5)
		tap_abs(course_yref(&c, x), blend(0, yB, 12, 48, x), 1e-12,
		    "3888-1 blend A-B at %g m", x);
	tap_abs(course_yref(&c, 48), yB, 1e-12, "B's centre from 48 m");
	tap_abs(course_yref(&c, 67), yB, 1e-12, "B's centre to 67 m");
	for (x = 68; x < 98; x += 4)
		tap_abs(course_yref(&c, x), blend(yB, yC, 67, 98, x), 1e-12,
		    "3888-1 blend B-C at %g m", x);
	tap_abs(course_yref(&c, 98), yC, 1e-12, "C's centre from 98 m");
	tap_abs(course_yref(&c, 130), yC, 0, "C's centre after the course");

	course_init(&c, COURSE_3888_2, COURSE_CENTRE, &T1, 1.7, &why);
	yB = c.lane[1].yc;
	yC = c.lane[2].yc;
	tap_abs(course_yref(&c, 12), 0, 0, "3888-2 0 to 12 m");
	for (x = 13; x < 25.5; x += 2.5)
		tap_abs(course_yref(&c, x), blend(0, yB, 12, 25.5, x), 1e-12,
		    "3888-2 blend A-B at %g m", x);
	tap_abs(course_yref(&c, 25.5), yB, 1e-12, "3888-2 B from 25.5 m");
	tap_abs(course_yref(&c, 36.5), yB, 1e-12, "3888-2 B to 36.5 m");
	for (x = 37; x < 49; x += 2.5)
		tap_abs(course_yref(&c, x), blend(yB, yC, 36.5, 49, x), 1e-12,
		    "3888-2 blend B-C at %g m", x);
	tap_abs(course_yref(&c, 81), yC, 0, "3888-2 C's centre after");

	/* the margin line: a quarter of the spare width off the near line */
	course_init(&c, COURSE_3888_1, COURSE_MARGIN, &T1, 1.7, &why);
	tap_abs(c.lane[0].yref, 0, 0, "margin: A at its centre");
	tap_abs(c.lane[1].yref, 3.5 + 0.85 + (2.29 - 1.7) / 4, 1e-12,
	    "margin: B near its right line");
	tap_abs(c.lane[2].yref, course_side_y(&c, 4) - 0.85 -
	    (2.46 - 1.7) / 4, 1e-12, "margin: C near its left line");
	tap_abs(course_yref(&c, 30), c.lane[1].yref / 2, 1e-12,
	    "margin: the same blends");
	tap_ok(strcmp(course_line_name(COURSE_MARGIN), "margin") == 0,
	    "line names");
}

/* A planted path: straight, slanted, or a weave; t is x for the first two. */
struct planted {
	int kind;		/* 0 straight at y0, 1 slanted, 2 weave */
	double y0, th;		/* offset [m], slant [rad] */
	double amp, wl;		/* weave amplitude, wavelength [m] */
};

static void
planted_pose(const void *arg, double t, struct course_pose *p)
{
	const struct planted *q = arg;
	double k;

	memset(p, 0, sizeof(*p));
	switch (q->kind) {
	case 0:
		p->x = t;
		p->y = q->y0;
		p->psi = 0;
		break;
	case 1:
		p->x = t * cos(q->th);
		p->y = q->y0 + t * sin(q->th);
		p->psi = q->th;
		break;
	default:
		k = 2 * PI / q->wl;
		p->x = t;
		p->y = q->y0 + q->amp * sin(k * t);
		p->psi = atan(q->amp * k * cos(k * t));
		p->extra[0] = q->amp * sin(k * t);
		break;
	}
}

/* Scan a planted path over [t0, t1], in calls of the given length. */
static void
scan(const struct course *c, const struct planted *q, double t0, double t1,
    double call, struct course_peaks *pk)
{
	struct course_scan sc;
	double t;

	course_scan_start(&sc, c, planted_pose, q, 1, t0);
	for (t = t0; t < t1;) {
		t = fmin(t1, t + call);
		course_scan_to(&sc, t);
	}
	*pk = sc.pk;
}

/* The deepest corner beyond each side by brute force at a fine pitch. */
static void
brute(const struct course *c, const struct planted *q, double t0, double t1,
    double pen[COURSE_SIDES], double *dev)
{
	struct course_pose p;
	double t, cx, cy, xc, yc, ys, v;
	int s, k;
	long i, n;

	for (s = 0; s < COURSE_SIDES; s++)
		pen[s] = -HUGE_VAL;
	*dev = 0;
	n = (long)((t1 - t0) / 1e-5);
	for (i = 0; i <= n; i++) {
		t = t0 + (t1 - t0) * i / n;
		planted_pose(q, t, &p);
		if (p.x >= 0 && p.x <= c->length)
			*dev = fmax(*dev, fabs(p.y - course_yref(c, p.x)));
		for (k = 0; k < 4; k++) {
			cx = k < 2 ? c->front : -c->rear;
			cy = (k == 0 || k == 3) ? c->W / 2 : -c->W / 2;
			xc = p.x + cx * cos(p.psi) - cy * sin(p.psi);
			yc = p.y + cx * sin(p.psi) + cy * cos(p.psi);
			for (s = 0; s < COURSE_SIDES; s++) {
				if (xc < c->lane[s / 2].x0 ||
				    xc > c->lane[s / 2].x1)
					continue;
				ys = course_side_y(c, s);
				v = s % 2 == 0 ? yc - ys : ys - yc;
				pen[s] = fmax(pen[s], v);
			}
		}
	}
}

/* The cone test on planted paths. */
static void
test_cones(void)
{
	struct course c;
	struct course_peaks pk;
	struct planted q;
	const char *why;
	double pen[COURSE_SIDES], dev, yc, best, cx, cy, xs;
	int mask, want, s, k;

	course_init(&c, COURSE_3888_1, COURSE_CENTRE, &T1, 1.7, &why);
	/* A's left line at 1.06 m: the body's left side at y0 + 0.85 */
	memset(&q, 0, sizeof(q));
	q.y0 = 0.209;
	scan(&c, &q, -20, 130, 0.7, &pk);
	tap_abs(pk.pen[0], -0.001, 1e-9, "straight 1 mm inside A's left line");
	tap_ok(!(pk.pen[0] > 0), "A left untouched at 1 mm inside");
	tap_abs(pk.pen[1], -(1.06 + 0.209 - 0.85), 1e-9, "A right clearance");
	q.y0 = 0.211;
	scan(&c, &q, -20, 130, 0.7, &pk);
	tap_abs(pk.pen[0], 0.001, 1e-9, "straight 1 mm beyond A's left line");
	course_hits(&pk, &mask);
	tap_ok(mask & 1, "A left touched at 1 mm beyond");
	/* straight at 0.211 passes right of B (3.5 m): B right touched */
	tap_ok(mask & (1 << 3), "B right touched by the straight run");
	tap_abs(pk.pen[3], 3.5 - (0.211 - 0.85), 1e-9, "B right depth");
	tap_abs(pk.dev, c.lane[1].yc - 0.211, 1e-9,
	    "dev_max: B's centre less the offset");

	/*
	 * Slanted at 3 deg from y0 = -0.3 at x = 0: the front left corner
	 * rises through A's left line and is deepest where it leaves A,
	 * at x = 12 m exactly.
	 */
	q.kind = 1;
	q.th = 3 * PI / 180;
	q.y0 = -0.3;
	course_init(&c, COURSE_3888_2, COURSE_CENTRE, &T1, 1.7, &why);
	scan(&c, &q, -10, 20, 0.33, &pk);
	best = -HUGE_VAL;
	for (k = 0; k < 4; k++) {
		cx = k < 2 ? c.front : -c.rear;
		cy = (k == 0 || k == 3) ? c.W / 2 : -c.W / 2;
		/* the corner's line: y = y0 + (x - x0) tan th, x0 at t = 0 */
		xs = cx * cos(q.th) - cy * sin(q.th);
		yc = q.y0 + cx * sin(q.th) + cy * cos(q.th) +
		    (12 - xs) * tan(q.th);
		best = fmax(best, yc - course_side_y(&c, 0));
	}
	tap_abs(pk.pen[0], best, 1e-9,
	    "slanted: deepest at A's end, %.4f m", best);

	/* a weave through 3888-1, against a brute-force search */
	course_init(&c, COURSE_3888_1, COURSE_CENTRE, &T1, 2.0, &why);
	q.kind = 2;
	q.y0 = 1.5;
	q.amp = 2.4;
	q.wl = 37;
	scan(&c, &q, -20, 130, 1.3, &pk);
	brute(&c, &q, -20, 130, pen, &dev);
	/*
	 * A sampled maximum falls short of the true one by at most the
	 * pitch times the slope (0.41 here: 4.1e-6 m) at a lane's end.
	 */
	for (want = 0, s = 0; s < COURSE_SIDES; s++) {
		tap_ok(pk.pen[s] >= pen[s] - 1e-9 &&
		    pk.pen[s] <= pen[s] + 5e-6, "weave: %s at %.4f m "
		    "(got %.7f, brute %.7f)", course_side_name(s), pen[s],
		    pk.pen[s], pen[s]);
		if (pen[s] > 1e-5)
			want |= 1 << s;
	}
	tap_abs(pk.dev, dev, 1e-6, "weave: dev_max %.4f m", dev);
	tap_abs(pk.extra[0], 2.4, 1e-9, "weave: the extra's peak");
	course_hits(&pk, &mask);
	tap_ok(mask == want && want != 0, "weave: sides touched %#o", mask);
	/* calls as long as the whole run change nothing */
	scan(&c, &q, -20, 130, 150, &pk);
	for (s = 0; s < COURSE_SIDES; s++)
		tap_ok(pk.pen[s] >= pen[s] - 1e-9 &&
		    pk.pen[s] <= pen[s] + 5e-6, "weave in one call: %s",
		    course_side_name(s));
}

int
main(void)
{
	test_geometry();
	test_yref();
	test_cones();
	return (tap_done());
}
