/*
 * dataset.c -- the last computed table of a session, and what the
 * computing commands (step, sweep, test, freq) share: their options, the
 * --vs law syntax, strict numbers, and plots of a dataset's columns.
 */

#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"

#include "cmd.h"
#include "dataset.h"
#include "fmt.h"
#include "lawtext.h"
#include "pin.h"
#include "policy.h"
#include "statefile.h"
#include "units.h"
#include "util.h"

#define CALC_LAWS_ALLOWED \
	"front, zs, honda, const K, phase [F], speed-table U:K U:K ..., " \
	"steer-table DF:DR DF:DR ... (quoted, or as const:0.3, " \
	"speed-table:10:0.1,30:0.3), with delay T, lag T, feedback KR"
#define CALC_HEIGHT	20	/* default plot height [rows] */

static int calc_ylim_count(const struct dataset *, const struct calc_opts *,
		    const char *, char **);
static int calc_ylim_index(const struct dataset *, int);

/* A new empty dataset of n rows computed at the session's state. */
struct dataset *
dataset_new(enum dataset_kind kind, size_t n, const struct session *s,
    const char *title)
{
	struct dataset *ds;

	ds = xcalloc(1, sizeof *ds);
	ds->kind = kind;
	ds->title = xstrdup(title);
	ds->n = n;
	ds->veh = s->veh;
	ds->law = s->law;
	calc_law_name(&s->law, ds->lawname, sizeof ds->lawname);
	ds->nlaw = 1;
	ds->laws[0] = s->law;
	memcpy(ds->lawnames[0], ds->lawname, sizeof ds->lawname);
	ds->u = s->u;
	ds->df = s->df;
	session_tyre(s, &ds->tyre);
	ds->vehs[0] = s->veh;
	ds->tyres[0] = ds->tyre;
	ds->Ws[0] = s->W;
	return (ds);
}

/* Add a column of zeros and return its index. */
size_t
dataset_add(struct dataset *ds, const char *name, const char *unit,
    const char *label)
{
	struct dataset_col *c;

	ds->col = xrealloc(ds->col, (ds->ncol + 1) * sizeof *ds->col);
	c = &ds->col[ds->ncol];
	c->name = xstrdup(name);
	c->unit = xstrdup(unit);
	c->label = xstrdup(label != NULL ? label : name);
	c->v = xcalloc(ds->n, sizeof *c->v);
	return (ds->ncol++);
}

/* Set every value of column i to NaN. */
void
dataset_fill_nan(struct dataset *ds, size_t i)
{
	size_t j;

	for (j = 0; j < ds->n; j++)
		ds->col[i].v[j] = NAN;
}

/* The values of column i. */
double *
dataset_col(struct dataset *ds, size_t i)
{
	return (ds->col[i].v);
}

/* Add a panel and return its index. */
int
dataset_add_panel(struct dataset *ds, const char *ylabel, int xlog)
{
	struct dataset_panel *p;

	if (ds->npanel == DATASET_MAX_PANELS)
		fatal("too many panels in a dataset");
	p = &ds->panel[ds->npanel];
	p->ylabel = xstrdup(ylabel);
	p->xlog = xlog;
	p->ny = 0;
	p->clip = 0;
	p->xcol = -1;
	p->equal = 0;
	return (ds->npanel++);
}

/* Add column i to panel p. */
void
dataset_panel_add(struct dataset *ds, int p, size_t i)
{
	struct dataset_panel *pp = &ds->panel[p];

	if (pp->ny < PLOT_MAX_SERIES)
		pp->y[pp->ny++] = i;
}

/* Replace the title, if t is not NULL. */
static void
dataset_retitle(struct dataset *ds, const char *t)
{
	if (t == NULL)
		return;
	free(ds->title);
	ds->title = xstrdup(t);
}

/* Free a dataset and everything it holds. */
void
dataset_free(struct dataset *ds)
{
	size_t i;
	int p;

	if (ds == NULL)
		return;
	for (i = 0; i < ds->ncol; i++) {
		free(ds->col[i].name);
		free(ds->col[i].unit);
		free(ds->col[i].label);
		free(ds->col[i].v);
	}
	for (p = 0; p < ds->npanel; p++)
		free(ds->panel[p].ylabel);
	free(ds->col);
	free(ds->title);
	free(ds);
}

/* Make ds the session's last dataset, freeing the one before. */
static void
dataset_keep(struct session *s, struct dataset *ds)
{
	if (s->last != ds)
		dataset_free(s->last);
	s->last = ds;
}

/* ------------------------------------------------------------- helpers */

/* A copy of user text fit for a message: short and printable. */
static char *
calc_quote(const char *s)
{
	char *q, *r;
	size_t n;

	n = strlen(s);
	q = fmt_escape(s, n > 40 ? 40 : n);
	if (n <= 40)
		return (q);
	xasprintf(&r, "%s...", q);
	free(q);
	return (r);
}

/* Set *cause to "BEFORE'TEXT'AFTER", TEXT being the user's, made safe. */
int
calc_bad(char **cause, const char *before, const char *text,
    const char *after)
{
	char *q;

	q = calc_quote(text);
	xasprintf(cause, "%s'%s'%s", before, q, after);
	free(q);
	return (-1);
}

/* Parse a finite number strictly. */
int
calc_number(const char *s, double *v, const char *what, char **cause)
{
	const char *why;
	char *q;

	if (units_number(s, v, &why) != 0) {
		q = calc_quote(s);
		xasprintf(cause, "%s: bad number '%s': %s", what, q, why);
		free(q);
		return (-1);
	}
	return (0);
}

/* The unit of dimension dim that text names, for what. */
const struct unit *
calc_unit(enum unit_dim dim, const char *text, const char *what,
    char **cause)
{
	const struct unit *un;
	char *list, *q;

	if ((un = units_find(dim, text)) != NULL)
		return (un);
	list = units_list(dim);
	q = calc_quote(text);
	xasprintf(cause, "unknown unit '%s' for %s; allowed are %s", q, what,
	    list);
	free(list);
	free(q);
	return (NULL);
}

/* Parse a count between lo and hi. */
int
calc_count(const char *s, int lo, int hi, const char *what, char **cause)
{
	double x;

	if (calc_number(s, &x, what, cause) != 0)
		return (-1);
	if (x != floor(x) || x < lo || x > hi) {
		char *q = calc_quote(s);

		xasprintf(cause, "%s must be a whole number from %d to %d "
		    "(got %s)", what, lo, hi, q);
		free(q);
		return (-1);
	}
	return ((int)x);
}

/* ---------------------------------------------------------------- laws */

/* The law in the law command's syntax, cut to namesize bytes. */
void
calc_law_name(const struct law *l, char *name, size_t namesize)
{
	char *s;

	s = lawtext_format(l, 4);
	snprintf(name, namesize, "%s", s);
	free(s);
}

/* Split text at blanks into an allocated word list; returns the count. */
static int
calc_words(char *text, char ***argv)
{
	char *p;
	int n = 0;

	*argv = xcalloc(strlen(text) / 2 + 2, sizeof **argv);
	for (p = strtok(text, " \t"); p != NULL; p = strtok(NULL, " \t"))
		(*argv)[n++] = p;
	return (n);
}

/*
 * Parse a law given to --vs: the law command's words in one argument
 * ('const 0.3', 'speed-table 10:0.1 30:0.3 delay 0.05'), or the compact
 * form NAME:ARG,ARG,... (const:0.3, speed-table:10:0.1,30:0.3).
 */
static int
calc_parse_law(const char *s, const struct veh_params *veh, struct law *l,
    char *name, size_t namesize, char **cause)
{
	char *copy, **argv, *colon, *c, *e;
	const char *why;
	double k, kL;
	int argc, rc = -1;

	copy = xmalloc(2 * strlen(s) + 1);
	strcpy(copy, s);
	colon = strchr(copy, ':');
	if (strchr(copy, ' ') == NULL && colon != NULL) {
		*colon = '\0';
		if (lawtext_find(copy) != NULL) {
			*colon = ' ';
			for (c = colon; *c != '\0'; c++) {
				if (*c == ',')
					*c = ' ';
			}
		} else
			*colon = ':';
	}
	argc = calc_words(copy, &argv);
	if (argc == 0) {
		xasprintf(cause, "--vs needs a law: %s", CALC_LAWS_ALLOWED);
		goto out;
	}
	if (lawtext_parse(argc, argv, l, cause) != 0)
		goto out;
	/* A law that cannot give a ratio for this car is refused now. */
	if (law_ratio(l, veh, 25.0, MDL_DEG, &k, &kL, &why) != 0) {
		e = calc_quote(s);
		xasprintf(cause, "law '%s': %s", e, why);
		free(e);
		goto out;
	}
	calc_law_name(l, name, namesize);
	rc = 0;
out:
	free(argv);
	free(copy);
	return (rc);
}

/* ------------------------------------------------------------- options */

/* Does option s (without its value) match name, as --name or --name=? */
static int
calc_optmatch(const char *s, const char *name, const char **val)
{
	size_t n = strlen(name);

	if (strncmp(s, name, n) != 0)
		return (0);
	if (s[n] == '\0') {
		*val = NULL;
		return (1);
	}
	if (s[n] == '=') {
		*val = s + n + 1;
		return (1);
	}
	return (0);
}

/* Parse --size WxH. */
static int
calc_parse_size(const char *s, struct calc_opts *o, char **cause)
{
	char *copy, *x;
	int w, h, rc = -1;

	copy = xstrdup(s);
	if ((x = strchr(copy, 'x')) == NULL) {
		calc_bad(cause, "--size: ", s,
		    " is not WxH (for example 80x20)");
		goto out;
	}
	*x++ = '\0';
	if ((w = calc_count(copy, 30, 400, "--size width", cause)) < 0 ||
	    (h = calc_count(x, 8, 200, "--size height", cause)) < 0)
		goto out;
	o->width = w;
	o->height = h;
	rc = 0;
out:
	free(copy);
	return (rc);
}

/* Parse --ylim LO HI, the two words at argv[i + 1] and argv[i + 2]. */
static int
calc_parse_ylim(int argc, char **argv, int i, struct calc_opts *o,
    char **cause)
{
	double lo, hi;
	char b1[FMT_NUMLEN], b2[FMT_NUMLEN];

	if (o->nylim == DATASET_MAX_PANELS) {
		xasprintf(cause, "--ylim: at most %d, one for each plot in the "
		    "order drawn", DATASET_MAX_PANELS);
		return (-1);
	}
	if (i + 2 >= argc) {
		xasprintf(cause, "--ylim needs two numbers, LO and HI, in the "
		    "unit of the plot's y axis (for example --ylim -2 10)");
		return (-1);
	}
	if (calc_number(argv[i + 1], &lo, "--ylim LO", cause) != 0 ||
	    calc_number(argv[i + 2], &hi, "--ylim HI", cause) != 0)
		return (-1);
	if (!(lo < hi)) {
		xasprintf(cause, "--ylim: LO must be below HI (got %s and %s)",
		    fmt_num(b1, lo), fmt_num(b2, hi));
		return (-1);
	}
	o->ylo[o->nylim] = lo;
	o->yhi[o->nylim] = hi;
	o->nylim++;
	return (0);
}

/*
 * The car --vs val names, if it names one: a pin's label, or a state
 * file (a name ending in .state), read under the restricted mode's rules.
 * 1 with *p filled, 0 if val is no car, -1 with *cause.
 */
static int
calc_vs_car(const struct session *s, const char *val, struct pin *p,
    char **cause)
{
	const struct pin *found;
	struct session t;
	const char *base;
	size_t n = strlen(val);

	if ((found = pin_find(s, val)) != NULL) {
		*p = *found;
		return (1);
	}
	if (n < 6 || strcmp(val + n - 6, ".state") != 0)
		return (0);
	if (policy_check_read(s, val, cause) != 0)
		return (-1);
	session_init(&t);
	if (statefile_load(&t, val, cause) != 0)
		return (-1);
	base = strrchr(val, '/') != NULL ? strrchr(val, '/') + 1 : val;
	pin_take(&t, "", p);
	snprintf(p->label, sizeof p->label, "%.*s", (int)(strlen(base) - 6 <
	    PIN_LABEL_MAX ? strlen(base) - 6 : PIN_LABEL_MAX), base);
	if (p->label[0] == '\0')
		snprintf(p->label, sizeof p->label, "state");
	return (1);
}

/*
 * Add the law, pin or state file of --vs val to those o compares, unless
 * it is one of them already: two curves of one name would share a name
 * in the legend.
 */
static int
calc_add_vs(const struct session *s, struct calc_opts *o, const char *val,
    int flags, char **cause)
{
	struct pin p;
	int j, n = o->nlaw, rc;

	if (n == DATASET_MAX_LAWS) {
		xasprintf(cause, "at most %d --vs laws or cars",
		    DATASET_MAX_LAWS - 1);
		return (-1);
	}
	if ((rc = calc_vs_car(s, val, &p, cause)) < 0)
		return (-1);
	if (rc == 1 && !(flags & CALC_OPT_CARS)) {
		xasprintf(cause, "--vs %s: %s compares laws on the car in use; "
		    "a pinned car or a state file is drawn by step, freq, "
		    "drive and locus", val, o->cmd);
		return (-1);
	}
	if (rc == 1) {
		o->law[n] = p.law;
		snprintf(o->lawname[n], sizeof o->lawname[n], "%s", p.label);
		o->veh[n] = p.veh;
		pin_tyre(&p, &o->tyre[n]);
		o->W[n] = p.W;
		o->car[n] = 1;
	} else {
		if (calc_parse_law(val, &s->veh, &o->law[n], o->lawname[n],
		    sizeof o->lawname[0], cause) != 0) {
			if (s->npins > 0 || (flags & CALC_OPT_CARS)) {
				char *why = *cause;

				xasprintf(cause, "%s%s", why, flags &
				    CALC_OPT_CARS ? "; or a pin's label (show "
				    "pins) or a FILE.state" : "");
				free(why);
			}
			return (-1);
		}
		o->veh[n] = s->veh;
		session_tyre(s, &o->tyre[n]);
		o->W[n] = s->W;
		o->car[n] = 0;
	}
	for (j = 0; j < n; j++) {
		if (strcmp(o->lawname[j], o->lawname[n]) == 0) {
			xasprintf(cause, "--vs %s: that is %s; --vs adds "
			    "another %s to compare", val, j == 0 ?
			    "the law in use" : rc == 1 ? "a car given already" :
			    "a law given already", rc == 1 ? "car" : "law");
			return (-1);
		}
	}
	o->nlaw++;
	return (0);
}

/* Parse a computing command's arguments. */
int
calc_parse(struct session *s, int argc, char **argv, int flags,
    struct calc_opts *o, char **cause)
{
	const char *cmd = argv[0], *val;
	int i, vs;
	double t;

	memset(o, 0, sizeof *o);
	o->pos = xcalloc((size_t)argc + 1, sizeof *o->pos);
	o->cmd = argv[0];
	o->law[0] = s->law;
	calc_law_name(&s->law, o->lawname[0], sizeof o->lawname[0]);
	o->veh[0] = s->veh;
	session_tyre(s, &o->tyre[0]);
	o->W[0] = s->W;
	o->nlaw = 1;

	for (i = 1; i < argc; i++) {
		const char *a = argv[i];

		if (a[0] != '-' || a[1] != '-') {
			o->pos[o->npos++] = argv[i];
			continue;
		}
		val = NULL;
		if ((flags & CALC_OPT_PLOT) && strcmp(a, "--ascii") == 0) {
			o->ascii = 1;
			continue;
		}
		if ((flags & CALC_OPT_PLOT) && strcmp(a, "--no-plot") == 0) {
			o->noplot = 1;
			continue;
		}
		if ((flags & CALC_OPT_EQUAL) && strcmp(a, "--equal") == 0) {
			o->equal = 1;
			continue;
		}
		if ((flags & CALC_OPT_PLOT) && strcmp(a, "--ylim") == 0) {
			if (calc_parse_ylim(argc, argv, i, o, cause) != 0)
				goto fail;
			i += 2;
			continue;
		}
		vs = 0;
		if (!((flags & CALC_OPT_PLOT) &&
		    (calc_optmatch(a, "--size", &val) ||
		    calc_optmatch(a, "--title", &val))) &&
		    !((flags & CALC_OPT_VS) &&
		    (vs = calc_optmatch(a, "--vs", &val))) &&
		    !((flags & CALC_OPT_TIME) &&
		    calc_optmatch(a, "--time", &val)) &&
		    !((flags & CALC_OPT_SERIES) &&
		    calc_optmatch(a, "--plot", &val))) {
			char *q = calc_quote(a);

			xasprintf(cause, "unknown option '%s'; %s takes%s%s%s"
			    "%s%s%s", q, cmd,
			    (flags & CALC_OPT_PLOT) ?
			    " --size WxH, --ascii, --no-plot, --title TEXT, "
			    "--ylim LO HI" : "",
			    (flags & CALC_OPT_VS) ? (flags & CALC_OPT_CARS) ?
			    ", --vs LAW|PIN|FILE.state" : ", --vs LAW" : "",
			    (flags & CALC_OPT_TIME) ? ", --time T" : "",
			    (flags & CALC_OPT_SERIES) ? ", --plot NAME" : "",
			    (flags & CALC_OPT_EQUAL) ? ", --equal" : "",
			    (flags == 0) ? " no options" : "");
			free(q);
			goto fail;
		}
		if (val == NULL) {
			if (i + 1 == argc) {
				char *q = calc_quote(a);

				xasprintf(cause, "option %s needs a value", q);
				free(q);
				goto fail;
			}
			val = argv[++i];
		}
		if (strncmp(a, "--size", 6) == 0) {
			if (calc_parse_size(val, o, cause) != 0)
				goto fail;
		} else if (strncmp(a, "--title", 7) == 0) {
			o->title = val;
		} else if (vs) {
			if (calc_add_vs(s, o, val, flags, cause) != 0)
				goto fail;
		} else if (strncmp(a, "--time", 6) == 0) {
			if (calc_number(val, &t, "--time", cause) != 0)
				goto fail;
			if (!(t >= 0.01 && t <= 100)) {
				xasprintf(cause, "--time must be from 0.01 to "
				    "100 s (got %g)", t);
				goto fail;
			}
			o->time = t;
		} else
			o->series = val;
	}
	return (0);
fail:
	calc_opts_free(o);
	return (-1);
}

/* Free what calc_parse allocated. */
void
calc_opts_free(struct calc_opts *o)
{
	free(o->pos);
	o->pos = NULL;
}

const char *
calc_row_kind(const struct calc_opts *o, int l)
{
	return (o->car[l] ? "car" : "law");
}

const char *
calc_rows_head(const struct calc_opts *o)
{
	int l;

	for (l = 0; l < o->nlaw; l++)
		if (o->car[l])
			return ("law or car");
	return ("law");
}

#define CALC_NCAR	12	/* the columns of a pinned car */

/* Field k of the car of series l of ds, its name and unit. */
static double
calc_car_field(const struct dataset *ds, int l, int k, const char **name,
    const char **unit)
{
	static const char *const names[CALC_NCAR] = { "M", "a", "b", "I",
	    "Caf", "Car", "Cf", "Cr", "W", "tyre", "mu_f", "mu_r" };
	static const char *const units[CALC_NCAR] = { "kg", "m", "m",
	    "kg m^2", "N/rad", "N/rad", "rad/N", "rad/N", "m", "-", "-", "-" };
	const struct veh_params *v = &ds->vehs[l];
	const struct tyre *t = &ds->tyres[l];
	const double x[CALC_NCAR] = { v->M, v->a, v->b, v->I, v->Caf, v->Car,
	    v->Cf, v->Cr, ds->Ws[l], t->kind == TYRE_FIALA, t->mu_f, t->mu_r };

	*name = names[k];
	*unit = units[k];
	return (x[k]);
}

/*
 * The car of each pinned series as constant columns ("Cf.rigid"), so that
 * an export of ds carries the car each curve was computed with.
 */
static void
calc_car_cols(struct dataset *ds)
{
	const char *base, *unit;
	char name[96];
	double v;
	size_t c, r;
	int l, k;

	for (l = 1; l < ds->nlaw; l++) {
		if (!ds->cars[l])
			continue;
		for (k = 0; k < CALC_NCAR; k++) {
			v = calc_car_field(ds, l, k, &base, &unit);
			calc_colname(name, sizeof name, base, ds->lawnames[l]);
			c = dataset_add(ds, name, unit, ds->lawnames[l]);
			for (r = 0; r < ds->n; r++)
				ds->col[c].v[r] = v;
		}
	}
}

/* Plot panel p, retitle and keep ds, and free the options. */
enum cmd_retval
calc_finish(struct session *s, struct dataset *ds, int p,
    struct calc_opts *o, struct out *out, char **cause)
{
	if (p >= 0 && !o->noplot && calc_plot(ds, p, o, out, NULL, 0, NULL,
	    cause) != 0) {
		dataset_free(ds);
		calc_opts_free(o);
		return (CMD_ERROR);
	}
	if (calc_ylim_count(ds, o, o->cmd, cause) != 0) {
		dataset_free(ds);
		calc_opts_free(o);
		return (CMD_ERROR);
	}
	/* the laws it was computed for, for export */
	ds->nlaw = o->nlaw;
	memcpy(ds->laws, o->law, sizeof ds->laws);
	memcpy(ds->lawnames, o->lawname, sizeof ds->lawnames);
	memcpy(ds->vehs, o->veh, sizeof ds->vehs);
	memcpy(ds->tyres, o->tyre, sizeof ds->tyres);
	memcpy(ds->Ws, o->W, sizeof ds->Ws);
	memcpy(ds->cars, o->car, sizeof ds->cars);
	calc_car_cols(ds);
	dataset_retitle(ds, o->title);
	dataset_keep(s, ds);
	calc_opts_free(o);
	return (CMD_OK);
}

/* --------------------------------------------------------------- plots */

/* Print panel p of ds as a text plot. */
int
calc_plot(const struct dataset *ds, int p, const struct calc_opts *o,
    struct out *out, const double *hline, int nhline, const char *note,
    char **cause)
{
	const struct dataset_panel *pp = &ds->panel[p];
	const struct dataset_col *xc = &ds->col[pp->xcol >= 0 ?
	    (size_t)pp->xcol : ds->xcol];
	struct plot_spec spec;
	struct plot_grid grid;
	char xlabel[128];
	double v;
	size_t i;
	int j, k, any = 0;

	memset(&spec, 0, sizeof spec);
	calc_size(o, out, CALC_HEIGHT, &spec.width, &spec.height);
	spec.ascii = o->ascii || out->ascii;
	spec.title = o->title;	/* the command printed ds->title above */
	snprintf(xlabel, sizeof xlabel, "%s [%s]", xc->name, xc->unit);
	spec.xlabel = xlabel;
	spec.ylabel = pp->ylabel;
	spec.xlog = pp->xlog;
	spec.equal = pp->equal;
	spec.note = note;
	for (j = 0; j < nhline && j < PLOT_MAX_HLINES; j++)
		spec.hline[spec.nhlines++] = hline[j];
	for (j = 0; j < pp->ny; j++) {
		spec.series[j].x = xc->v;
		spec.series[j].y = ds->col[pp->y[j]].v;
		spec.series[j].n = ds->n;
		spec.series[j].label = ds->col[pp->y[j]].label;
	}
	spec.nseries = pp->ny;

	if (!pp->equal && (k = calc_ylim_index(ds, p)) < o->nylim) {
		spec.clip = 1;
		spec.ymin = o->ylo[k];
		spec.ymax = o->yhi[k];
	} else if (pp->clip > 0) {
		/* Clipped: the y range of what lies within the clip level. */
		spec.clip = 1;
		spec.ymin = spec.ymax = 0;
		for (j = 0; j < pp->ny; j++) {
			for (i = 0; i < ds->n; i++) {
				v = ds->col[pp->y[j]].v[i];
				if (!isfinite(v) || fabs(v) > pp->clip)
					continue;
				spec.ymin = fmin(spec.ymin, v);
				spec.ymax = fmax(spec.ymax, v);
				any = 1;
			}
		}
		if (!any || !(spec.ymax > spec.ymin))
			spec.clip = 0;
	}

	if (plot_render(&spec, &grid, cause) != 0)
		return (-1);
	calc_print_grid(out, &grid);
	return (0);
}

/* The --ylim that panel p takes: equal-scale panels before it take none. */
static int
calc_ylim_index(const struct dataset *ds, int p)
{
	int i, k = 0;

	for (i = 0; i < p && i < ds->npanel; i++) {
		if (!ds->panel[i].equal)
			k++;
	}
	return (k);
}

/* Refuse --ylim for a drawing at equal scales; 0 if not given. */
int
calc_no_ylim(const struct calc_opts *o, const char *what, char **cause)
{
	if (o->nylim == 0)
		return (0);
	xasprintf(cause, "--ylim: %s is drawn at equal scales and takes no y "
	    "limits; leave out --ylim", what);
	return (-1);
}

/* Refuse more --ylim than ds has plots with a y axis of their own. */
static int
calc_ylim_count(const struct dataset *ds, const struct calc_opts *o,
    const char *cmd, char **cause)
{
	int n;

	n = calc_ylim_index(ds, ds->npanel);
	if (o->noplot || o->nylim <= n)
		return (0);
	xasprintf(cause, "--ylim: given %d time%s, but %s drew %d plot%s "
	    "that take%s one (one --ylim a plot, in the order drawn; "
	    "drawings at equal scales take none)", o->nylim,
	    o->nylim == 1 ? "" : "s", cmd, n, n == 1 ? "" : "s",
	    n == 1 ? "s" : "");
	return (-1);
}

/* The plot size: the options', else the output's width and height rows. */
void
calc_size(const struct calc_opts *o, const struct out *out, int height,
    int *w, int *h)
{
	*w = o->width > 0 ? o->width :
	    (out->width >= PLOT_MIN_WIDTH ? out->width : 80);
	*h = o->height > 0 ? o->height : height;
}

/* Print a rendered plot and free it. */
void
calc_print_grid(struct out *out, struct plot_grid *g)
{
	int i;

	for (i = 0; i < g->height; i++)
		out_printf(out, "%s\n", g->line[i]);
	plot_free(g);
}

/* A column name: base, or base.LAW with the law's blanks as '_'. */
void
calc_colname(char *buf, size_t size, const char *base, const char *law)
{
	char *p;

	if (law == NULL)
		snprintf(buf, size, "%s", base);
	else
		snprintf(buf, size, "%s.%s", base, law);
	for (p = buf; *p != '\0'; p++) {
		if (*p == ' ' || *p == ',')
			*p = '_';
	}
}
