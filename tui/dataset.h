/*
 * dataset.h -- the last table a computing command produced (a step
 * response, a sweep, a virtual test or a frequency response), kept in the
 * session so that export can write it out, and the pieces the computing
 * commands share: their option parser, the --vs law syntax, and turning
 * columns of a dataset into text plots.
 *
 * A dataset is a set of named columns of equal length, each with a unit,
 * plus the panels a plot of it shows and the state (vehicle, law, speed,
 * step) it was computed at.  A value that does not exist (t* where
 * (1 - k)(1 - Qk) <= 0, a t90 of an unstable response) is stored as NaN; the CSV
 * export writes it as an empty field.
 */

#ifndef STEERLAB_DATASET_H
#define STEERLAB_DATASET_H

#include <stddef.h>

#include "model/model.h"
#include "cmd.h"
#include "out.h"
#include "plot.h"
#include "session.h"
#include "units.h"

#define DATASET_MAX_PANELS	4
#define DATASET_MAX_LAWS	4	/* the session's law and three --vs laws */

enum dataset_kind {
	DATASET_STEP,		/* step response against time */
	DATASET_SWEEP,		/* readouts against df or u */
	DATASET_TEST,		/* virtual test against Ay/g */
	DATASET_FREQ,		/* frequency response against f */
	DATASET_DRIVE,		/* a manoeuvre against time, and its path */
	DATASET_LOCUS,		/* the poles against speed */
	DATASET_HANDLING	/* the handling diagram against Ay/g */
};

struct dataset_col {
	char *name;	/* short, no spaces or commas: "t", "r.front" */
	char *unit;	/* "s", "deg/s", "-" for a pure number */
	char *label;	/* legend text: "r, law front" */
	double *v;	/* n values, NaN where none exists */
};

/* One plot of a dataset: columns against the x column. */
struct dataset_panel {
	char *ylabel;	/* with unit: "r [deg/s]" */
	int xlog;	/* logarithmic x axis */
	int ny;
	size_t y[PLOT_MAX_SERIES];	/* column indices */
	double clip;			/* text plot: y range of the data within +-clip; 0: all */
	int xcol;			/* this panel's x column; -1: the dataset's */
	int equal;			/* equal scales on x and y (a path) */
};

struct dataset {
	enum dataset_kind kind;
	char *title;	/* one line: what was computed */
	size_t n;	/* rows */
	size_t ncol;
	struct dataset_col *col;
	size_t xcol;	/* the x column of every panel */
	int npanel;
	struct dataset_panel panel[DATASET_MAX_PANELS];

	/* The state the dataset was computed at. */
	struct veh_params veh;
	struct law law;
	char lawname[64];			/* canonical law text */
	int nlaw;				/* the laws computed: 1 + --vs */
	struct law laws[DATASET_MAX_LAWS];	/* [0] is law */
	char lawnames[DATASET_MAX_LAWS][64];
	/* The car of each law's series ([0] is veh). */
	struct veh_params vehs[DATASET_MAX_LAWS];
	struct tyre tyres[DATASET_MAX_LAWS];
	double Ws[DATASET_MAX_LAWS];		/* vehicle width [m] */
	int cars[DATASET_MAX_LAWS];		/* a car of its own (a pin) */
	double u;	/* speed [m/s] */
	double df;	/* front steer step [rad] */
	struct tyre tyre;

	/* A drive of a manoeuvre (not a course): what export recomputes. */
	int drive;				/* man, span and met are set */
	struct drive_man man;
	double span;				/* [s] */
	struct drive_metrics met[DATASET_MAX_LAWS];	/* each law's end and peaks */

	/* A course run: the course, the driver, each law's figures. */
	int course;				/* crs, drv and cmet are set */
	struct course crs;
	struct driver drv;
	struct driver_metrics cmet[DATASET_MAX_LAWS];
};

/* A new empty dataset of n rows computed at the session's state. */
struct dataset *dataset_new(enum dataset_kind, size_t n,
		    const struct session *, const char *title);
/* Add a column (values zeroed) and return its index. */
size_t dataset_add(struct dataset *, const char *name,
		    const char *unit, const char *label);
/* Set every value of column i to NaN (none). */
void dataset_fill_nan(struct dataset *, size_t i);
/* The values of column i. */
double *dataset_col(struct dataset *, size_t i);
/* Add a panel showing the given columns; returns its index. */
int dataset_add_panel(struct dataset *, const char *ylabel,
		    int xlog);
/* Add column i to panel p (at most PLOT_MAX_SERIES). */
void dataset_panel_add(struct dataset *, int p, size_t i);
void dataset_free(struct dataset *);

/* ------------------------------------------------- the computing commands */

/* Which options a command accepts. */
#define CALC_OPT_PLOT	0x01	/* --size, --ascii, --no-plot, --title,
				   --ylim */
#define CALC_OPT_VS	0x02	/* --vs LAW, repeatable */
#define CALC_OPT_TIME	0x04	/* --time T */
#define CALC_OPT_SERIES	0x08	/* --plot NAME[,NAME...] */
#define CALC_OPT_EQUAL	0x10	/* --equal: a path at equal scales */
#define CALC_OPT_CARS	0x20	/* --vs PIN, --vs FILE.state: each series
				   computed with a car of its own */

struct calc_opts {
	int width, height;			/* plot size [cells]; 0: default */
	int ascii;				/* only ASCII bytes in plots */
	int noplot;				/* the table only */
	int equal;				/* --equal */
	const char *title;			/* --title, or NULL */
	int nylim;				/* --ylim given, once a plot */
	double ylo[DATASET_MAX_PANELS];		/* their y ranges, in the */
	double yhi[DATASET_MAX_PANELS];		/* plots' own units */
	const char *series;			/* --plot argument, or NULL */
	double time;				/* --time [s]; 0: default */
	int nlaw;				/* laws to compute: 1 + number of --vs */
	struct law law[DATASET_MAX_LAWS];	/* [0] is the session's law */
	char lawname[DATASET_MAX_LAWS][64];	/* a law, or a pin's label */
	/* The car of each series: the session's, or a pinned one. */
	struct veh_params veh[DATASET_MAX_LAWS];
	struct tyre tyre[DATASET_MAX_LAWS];
	double W[DATASET_MAX_LAWS];		/* vehicle width [m] */
	int car[DATASET_MAX_LAWS];		/* a car of its own */
	const char *cmd;	/* the command's name, for messages */
	int npos;	/* positional arguments left */
	char **pos;
};

/*
 * Parse a computing command's arguments (argv[0] is the command name):
 * the options allowed by flags anywhere, everything else positional.
 * Fills law[0] and the car of series 0 from the session; --vs gives a
 * law on the session's car, or (with CALC_OPT_CARS) a pin's label or a
 * state file, whose car and law make a series named by the label or the
 * file.  On error *cause says what was wrong.
 */
int calc_parse(struct session *, int argc, char **argv, int flags,
	    struct calc_opts *, char **cause);
void calc_opts_free(struct calc_opts *);
/*
 * What series l of o is, as a line about it names it: "law" (on the car
 * in use) or "car" (a pinned car or a state file, with its own law).
 */
const char *calc_row_kind(const struct calc_opts *, int l);
/* The heading of a column of series names: "law", or "law or car". */
const char *calc_rows_head(const struct calc_opts *);
/*
 * End a computing command that has printed its table: plot panel p of ds
 * (none if p is -1 or --no-plot was given), give ds the --title, keep it
 * as the session's last dataset and free the options.  On a plot error
 * ds is freed too and *cause says why.
 */
enum cmd_retval calc_finish(struct session *, struct dataset *ds, int p,
	    struct calc_opts *, struct out *, char **cause);
/* The canonical name of a law, in the --vs syntax. */
void calc_law_name(const struct law *, char *name, size_t namesize);
/* Parse a finite number strictly (no junk, nan, inf, hex, overflow). */
int calc_number(const char *, double *, const char *what, char **cause);
/* The unit of dimension dim that text names; NULL with *cause if none. */
const struct unit *calc_unit(enum unit_dim, const char *text,
	    const char *what, char **cause);
/* Parse a count between lo and hi. */
int calc_count(const char *, int lo, int hi, const char *what,
	    char **cause);
/* Set *cause to "BEFORE'TEXT'AFTER" with the user's TEXT quoted; -1. */
int calc_bad(char **cause, const char *before, const char *text,
	    const char *after);
/* A column name: base, or base.LAW with blanks and commas made '_'. */
void calc_colname(char *buf, size_t size, const char *base,
	    const char *law);
/* The plot size the options ask for, or the output's width and height rows. */
void calc_size(const struct calc_opts *, const struct out *, int height,
	    int *w, int *h);
/* -1 with *cause if --ylim was given for what, drawn at equal scales. */
int calc_no_ylim(const struct calc_opts *, const char *what, char **cause);
/* Print a rendered plot and free it. */
void calc_print_grid(struct out *, struct plot_grid *);
/* Print panel p of ds as a text plot with the options' size and mode. */
int calc_plot(const struct dataset *, int p, const struct calc_opts *,
	    struct out *, const double *hline, int nhline, const char *note,
	    char **cause);

#endif /* STEERLAB_DATASET_H */
