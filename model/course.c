/*
 * course.c -- the ISO 3888 lane-change courses: their lanes for a car
 * of a given width, the reference line a driver follows through them,
 * and the cone test, the body's corners against the lanes' lines, found
 * on a path to far better than a millimetre.
 *
 * Beyond the paper, which has no course and no driver.
 */

#include <math.h>

#include "model/model.h"
#include "model/model_int.h"

#define GOLDEN		28	/* golden-section steps of a peak: 1e-6 of its span */
#define BISECT		50	/* bisections of a lane's entry or exit */
#define SUB_MAX		256	/* most samples of one call */
#define TOL_M		0.01	/* a sample this near the best is refined [m] */
#define TOL_REL		0.05	/* the same for the extras, relative */

static const char *const course_names[] = { "iso3888-1", "iso3888-2", NULL };
static const char *const line_names[] = { "centre", "margin", NULL };
static const char *const side_names[COURSE_SIDES] = {
	"A left", "A right", "B left", "B right", "C left", "C right"
};

/* The course's name. */
const char *
course_name(enum course_kind k)
{
	if ((int)k < 0 || k >= COURSE_NKINDS)
		return (NULL);
	return (course_names[k]);
}

/* The reference line's name. */
const char *
course_line_name(enum course_line l)
{
	if ((int)l < 0 || l >= COURSE_NLINES)
		return (NULL);
	return (line_names[l]);
}

/* The name of a side. */
const char *
course_side_name(int s)
{
	if (s < 0 || s >= COURSE_SIDES)
		return (NULL);
	return (side_names[s]);
}

/* The y of a side's line. */
double
course_side_y(const struct course *c, int s)
{
	const struct course_lane *l = &c->lane[s / 2];

	return (s % 2 == 0 ? l->yc + l->w / 2 : l->yc - l->w / 2);
}

/* Set one lane. */
static void
lane_set(struct course_lane *l, double x0, double x1, double w, double yc)
{
	l->x0 = x0;
	l->x1 = x1;
	l->w = w;
	l->yc = yc;
	l->yref = yc;
}

/* Lay out a course. */
int
course_init(struct course *c, enum course_kind kind, enum course_line line,
    const struct veh_params *v, double W, const char **why)
{
	struct course_lane *l;
	double wA, wB, wC, spare, near;
	int i;

	if ((int)kind < 0 || kind >= COURSE_NKINDS) {
		*why = "the course must be iso3888-1 or iso3888-2";
		return (-1);
	}
	if ((int)line < 0 || line >= COURSE_NLINES) {
		*why = "the reference line must be centre or margin";
		return (-1);
	}
	if (!(W >= COURSE_W_MIN && W <= COURSE_W_MAX)) {
		*why = "the vehicle width W must be between 1 and 3 m";
		return (-1);
	}
	if (veh_validate(v, why) == -1)
		return (-1);
	c->kind = kind;
	c->line = line;
	c->W = W;
	c->front = v->a + COURSE_OVERHANG;
	c->rear = v->b + COURSE_OVERHANG;
	wA = 1.1 * W + 0.25;
	if (kind == COURSE_3888_1) {
		wB = 1.2 * W + 0.25;
		wC = 1.3 * W + 0.25;
		lane_set(&c->lane[0], 0, 15, wA, 0);
		lane_set(&c->lane[1], 45, 70, wB, wB / 2 + 3.5);
		lane_set(&c->lane[2], 95, 110, wC, (wC - wA) / 2);
		c->length = 110;
		c->E = 3;
	} else {
		wB = W + 1;
		wC = 3;
		lane_set(&c->lane[0], 0, 12, wA, 0);
		lane_set(&c->lane[1], 25.5, 36.5, wB, wA / 2 + 1 + wB / 2);
		lane_set(&c->lane[2], 49, 61, wC, (wC - wA) / 2);
		c->length = 61;
		c->E = 0;
	}
	if (line == COURSE_MARGIN) {
		/* B lies left of A, C right of B: the near lines */
		for (i = 1; i < COURSE_LANES; i++) {
			l = &c->lane[i];
			spare = (l->w - W) / 4;
			near = (i == 1 ? -1 : 1) * (l->w / 2 - W / 2 - spare);
			l->yref = l->yc + near;
		}
	}
	return (0);
}

/* The reference line at x. */
double
course_yref(const struct course *c, double x)
{
	const struct course_lane *l0, *l1;
	double x0, x1, s;
	int i;

	for (i = 0; i + 1 < COURSE_LANES; i++) {
		l0 = &c->lane[i];
		l1 = &c->lane[i + 1];
		x0 = l0->x1 - c->E;
		x1 = l1->x0 + c->E;
		if (x <= x0)
			return (l0->yref);
		if (x < x1) {
			s = (x - x0) / (x1 - x0);
			return (l0->yref + (l1->yref - l0->yref) *
			    (1 - cos(MDL_PI * s)) / 2);
		}
	}
	return (c->lane[COURSE_LANES - 1].yref);
}

/* The sides touched. */
int
course_hits(const struct course_peaks *pk, int *mask)
{
	int s, n, m;

	for (n = m = s = 0; s < COURSE_SIDES; s++)
		if (pk->pen[s] > 0) {
			m |= 1 << s;
			n++;
		}
	if (mask != NULL)
		*mask = m;
	return (n);
}

/* ------------------------------------------------------------- the scan */

/*
 * Figure f of a scan is, for f < 4 COURSE_SIDES, corner f % 4 of the body
 * against side f / 4; then the cg's deviation from the reference line;
 * then the extras.  Each has a window: the span of x (of its corner, of
 * the cg) where it counts.
 */
#define F_DEV	(4 * COURSE_SIDES)

/* Every figure at time t: value v[f] and window coordinate w[f]. */
static void
scan_eval(const struct course_scan *sc, double t, double *v, double *w)
{
	const struct course *c = sc->c;
	struct course_pose p;
	double cp, sp, cx[4], cy[4], xc[4], yc[4], ys;
	int k, s, f;

	sc->pose(sc->arg, t, &p);
	cp = cos(p.psi);
	sp = sin(p.psi);
	cx[0] = cx[1] = c->front;
	cx[2] = cx[3] = -c->rear;
	cy[0] = cy[3] = c->W / 2;
	cy[1] = cy[2] = -c->W / 2;
	for (k = 0; k < 4; k++) {
		xc[k] = p.x + cx[k] * cp - cy[k] * sp;
		yc[k] = p.y + cx[k] * sp + cy[k] * cp;
	}
	for (s = 0; s < COURSE_SIDES; s++) {
		ys = course_side_y(c, s);
		for (k = 0; k < 4; k++) {
			f = 4 * s + k;
			v[f] = s % 2 == 0 ? yc[k] - ys : ys - yc[k];
			w[f] = xc[k];
		}
	}
	v[F_DEV] = fabs(p.y - course_yref(c, p.x));
	w[F_DEV] = p.x;
	for (f = F_DEV + 1; f < sc->nf; f++) {
		v[f] = fabs(p.extra[f - F_DEV - 1]);
		w[f] = 0;
	}
}

/* The window of figure f. */
static void
scan_window(const struct course_scan *sc, int f, double *lo, double *hi)
{
	const struct course_lane *l;

	if (f < F_DEV) {
		l = &sc->c->lane[f / 8];
		*lo = l->x0;
		*hi = l->x1;
	} else if (f == F_DEV) {
		*lo = 0;
		*hi = sc->c->length;
	} else {
		*lo = -HUGE_VAL;
		*hi = HUGE_VAL;
	}
}

/* Figure f at time t, -HUGE_VAL outside its window. */
static double
scan_one(const struct course_scan *sc, int f, double t)
{
	double v[COURSE_NF], w[COURSE_NF], lo, hi;

	scan_eval(sc, t, v, w);
	scan_window(sc, f, &lo, &hi);
	return (w[f] >= lo && w[f] <= hi ? v[f] : -HUGE_VAL);
}

/* Keep v as figure f's best. */
static void
scan_keep(struct course_scan *sc, int f, double v)
{
	if (v > sc->best[f])
		sc->best[f] = v;
}

/* Figure f of a scan at a time, for the peak finder. */
struct scan_at {
	const struct course_scan *sc;
	int f;
};

static double
scan_fn(double t, const void *arg)
{
	const struct scan_at *at = arg;

	return (scan_one(at->sc, at->f, t));
}

/* Golden section for figure f's largest value on [a, b]. */
static void
scan_golden(struct course_scan *sc, int f, double a, double b)
{
	struct scan_at at = { sc, f };
	double v;

	mdl_golden(scan_fn, &at, a, b, GOLDEN, &v);
	scan_keep(sc, f, v);
}

/*
 * Figure f where its window coordinate crosses the edge e between times
 * a (coordinate wa) and b (wb): found by regula falsi (the Illinois
 * variant; the coordinate is all but linear in t), and taken on the
 * side inside the window.
 */
static void
scan_edge(struct course_scan *sc, int f, double a, double wa, double b,
    double wb, double e)
{
	double v[COURSE_NF], w[COURSE_NF], lo, hi, fa, fb, fm, m, in;
	int i, side;

	fa = wa - e;
	fb = wb - e;
	side = 0;
	for (i = 0; i < BISECT && fa != fb; i++) {
		m = b - fb * (b - a) / (fb - fa);
		if (!(m > a && m < b))
			m = (a + b) / 2;
		scan_eval(sc, m, v, w);
		fm = w[f] - e;
		if (fabs(fm) < 1e-12) {
			a = b = m;
			fa = fb = fm;
			break;
		}
		if ((fm > 0) == (fb > 0)) {
			b = m;
			fb = fm;
			if (side == -1)
				fa /= 2;
			side = -1;
		} else {
			a = m;
			fa = fm;
			if (side == 1)
				fb /= 2;
			side = 1;
		}
	}
	scan_window(sc, f, &lo, &hi);
	/* the value at the crossing, which is the window's edge */
	scan_eval(sc, fabs(fa) < fabs(fb) ? a : b, v, w);
	in = v[f];
	(void)lo;
	(void)hi;
	scan_keep(sc, f, in);
}

/* Take the sample (t, v, w) after the last two. */
static void
scan_take(struct course_scan *sc, double t, const double *v,
    const double *w)
{
	double lo, hi, tol, va, vb, vc;
	int f, ina, inb, inc;

	for (f = 0; f < sc->nf; f++) {
		scan_window(sc, f, &lo, &hi);
		inc = w[f] >= lo && w[f] <= hi;
		if (inc)
			scan_keep(sc, f, v[f]);
		if (sc->ns < 1)
			continue;
		inb = sc->w[1][f] >= lo && sc->w[1][f] <= hi;
		if (inb != inc)
			scan_edge(sc, f, sc->t[1], sc->w[1][f], t, w[f],
			    (sc->w[1][f] < lo || w[f] < lo) ? lo : hi);
		if (sc->ns < 2 || !inb)
			continue;
		ina = sc->w[0][f] >= lo && sc->w[0][f] <= hi;
		va = ina ? sc->v[0][f] : -HUGE_VAL;
		vb = sc->v[1][f];
		vc = inc ? v[f] : -HUGE_VAL;
		tol = f <= F_DEV ? TOL_M : TOL_REL * sc->best[f];
		/* a peak, not a level stretch */
		if (((vb > va && vb >= vc) || (vb >= va && vb > vc)) &&
		    vb >= sc->best[f] - tol)
			scan_golden(sc, f, sc->t[0], t);
	}
	sc->t[0] = sc->t[1];
	sc->t[1] = t;
	for (f = 0; f < sc->nf; f++) {
		sc->v[0][f] = sc->v[1][f];
		sc->w[0][f] = sc->w[1][f];
		sc->v[1][f] = v[f];
		sc->w[1][f] = w[f];
	}
	sc->ns++;
}

/* Copy the best figures into the result. */
static void
scan_result(struct course_scan *sc)
{
	int s, k, f;

	for (s = 0; s < COURSE_SIDES; s++) {
		sc->pk.pen[s] = -HUGE_VAL;
		for (k = 0; k < 4; k++)
			sc->pk.pen[s] = fmax(sc->pk.pen[s], sc->best[4 * s + k]);
	}
	sc->pk.dev = fmax(0, sc->best[F_DEV]);
	for (f = F_DEV + 1; f < COURSE_NF; f++)
		sc->pk.extra[f - F_DEV - 1] = f < sc->nf ?
		    fmax(0, sc->best[f]) : 0;
}

/* Start a scan. */
void
course_scan_start(struct course_scan *sc, const struct course *c,
    course_pose_fn pose, const void *arg, int nextra, double t0)
{
	double v[COURSE_NF], w[COURSE_NF];
	int f;

	sc->c = c;
	sc->pose = pose;
	sc->arg = arg;
	if (nextra < 0)
		nextra = 0;
	if (nextra > COURSE_EXTRA)
		nextra = COURSE_EXTRA;
	sc->nf = F_DEV + 1 + nextra;
	sc->ns = 0;
	for (f = 0; f < COURSE_NF; f++)
		sc->best[f] = -HUGE_VAL;
	scan_eval(sc, t0, v, w);
	scan_take(sc, t0, v, w);
	scan_result(sc);
}

/* Sample on to t1. */
void
course_scan_to(struct course_scan *sc, double t1)
{
	struct course_pose p0, p1;
	double v[COURSE_NF], w[COURSE_NF], t0, d, t;
	int m, j;

	t0 = sc->t[1];
	if (!(t1 > t0))
		return;
	sc->pose(sc->arg, t0, &p0);
	sc->pose(sc->arg, t1, &p1);
	d = hypot(p1.x - p0.x, p1.y - p0.y);
	m = (int)ceil(d / COURSE_DS);
	if (m < 2)
		m = 2;
	if (m > SUB_MAX)
		m = SUB_MAX;
	for (j = 1; j <= m; j++) {
		t = j == m ? t1 : t0 + (t1 - t0) * j / m;
		scan_eval(sc, t, v, w);
		scan_take(sc, t, v, w);
	}
	scan_result(sc);
}
