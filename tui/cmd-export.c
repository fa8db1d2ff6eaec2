/*
 * cmd-export.c -- export: the session's last dataset (step response,
 * sweep, virtual test or frequency response) written as CSV, as a gnuplot
 * script that draws it, or as an Octave/MATLAB script that recomputes it
 * from the state-space model (7) with the control package
 * (export-octave.c), or drives a drive again (export-drive.c).
 *
 * Every file goes through statefile_write_atomic() after the restricted
 * mode check.  Text that a person could have typed (a --title) reaches
 * the scripts only inside quoted strings, control characters replaced.
 * Octave's are single-quoted, quotes doubled: it has no escapes there.
 * gnuplot's are double-quoted, since gnuplot 5.4 misreads a doubled
 * quote at the start of a single-quoted string; there a backquote, which
 * would run a shell command, is written as \140, and " and \ escaped.
 */

#include "config.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"

#include "cmd.h"
#include "dataset.h"
#include "export.h"
#include "fmt.h"
#include "policy.h"
#include "statefile.h"
#include "util.h"

static enum cmd_retval cmd_export_exec(struct session *, int, char **,
			    struct out *, char **);

const struct cmd_entry cmd_export_entry = {
	.name = "export",
	.alias = NULL,
	.lower = 2,
	.upper = 2,
	.usage = "csv|gnuplot|octave FILE",
	.help = "write the last result to a file: a step, sweep, test, freq, "
	    "drive, course, locus or handling diagram",
	.exec = cmd_export_exec,
	.complete = { CMD_C_WORDS, CMD_C_FILE },
	.words = "csv gnuplot octave"
};

/* Append text as a double-quoted gnuplot string, read back as it was. */
static void
export_gnuplot_quote(struct buf *b, const char *s)
{
	const unsigned char *p;

	buf_printf(b, "\"");
	for (p = (const unsigned char *)s; *p != '\0'; p++) {
		if (*p == '"' || *p == '\\')
			buf_printf(b, "\\%c", *p);
		else if (*p == '`')
			buf_printf(b, "\\140");
		else if (*p < 0x20 || *p == 0x7f)
			buf_printf(b, "?");
		else
			buf_printf(b, "%c", *p);
	}
	buf_printf(b, "\"");
}

/* Append text as a single-quoted Octave string. */
void
export_quote(struct buf *b, const char *s)
{
	const unsigned char *p;

	buf_printf(b, "'");
	for (p = (const unsigned char *)s; *p != '\0'; p++) {
		if (*p == '\'')
			buf_printf(b, "''");
		else if (*p < 0x20 || *p == 0x7f)
			buf_printf(b, "?");
		else
			buf_printf(b, "%c", *p);
	}
	buf_printf(b, "'");
}

/* Append a CSV field, quoted when it holds a comma, quote or blank. */
static void
export_csv_field(struct buf *b, const char *s)
{
	const char *p;

	if (strpbrk(s, ",\"\r\n") == NULL) {
		buf_printf(b, "%s", s);
		return;
	}
	buf_printf(b, "\"");
	for (p = s; *p != '\0'; p++) {
		if (*p == '"')
			buf_printf(b, "\"\"");
		else
			buf_printf(b, "%c", *p);
	}
	buf_printf(b, "\"");
}

/* Append a number that reads back to nearly every bit, or missing. */
static void
export_num(struct buf *b, double v, const char *missing)
{
	if (isfinite(v))
		buf_printf(b, "%.10g", v == 0 ? 0.0 : v);
	else
		buf_printf(b, "%s", missing);
}

/* The CSV text: a header of "name [unit]" and one line per row. */
static void
export_csv(struct buf *b, const struct dataset *ds)
{
	char head[160];
	size_t i, j;

	for (j = 0; j < ds->ncol; j++) {
		if (j > 0)
			buf_printf(b, ",");
		snprintf(head, sizeof head, "%s [%s]", ds->col[j].name,
		    ds->col[j].unit);
		export_csv_field(b, head);
	}
	buf_printf(b, "\n");
	for (i = 0; i < ds->n; i++) {
		for (j = 0; j < ds->ncol; j++) {
			if (j > 0)
				buf_printf(b, ",");
			export_num(b, ds->col[j].v[i], "");
		}
		buf_printf(b, "\n");
	}
}

/* The gnuplot script: the data inline, then one plot per panel. */
static void
export_gnuplot(struct buf *b, const struct dataset *ds)
{
	const struct dataset_col *xc;
	char text[160];
	size_t i, j;
	int p, k;

	buf_printf(b, "# %s: a gnuplot script drawing the last computed "
	    "result.\n", PACKAGE_STRING);
	buf_printf(b, "# Run it with gnuplot -persist followed by this "
	    "file's name.\n");
	buf_printf(b, "# The data follow inline, one column per quantity:\n");
	for (j = 0; j < ds->ncol; j++)
		buf_printf(b, "#   column %zu: %s [%s]\n", j + 1,
		    ds->col[j].name, ds->col[j].unit);
	buf_printf(b, "$steerlab << EOD\n");
	for (i = 0; i < ds->n; i++) {
		for (j = 0; j < ds->ncol; j++) {
			if (j > 0)
				buf_printf(b, " ");
			export_num(b, ds->col[j].v[i], "NaN");
		}
		buf_printf(b, "\n");
	}
	buf_printf(b, "EOD\n\n");
	buf_printf(b, "set grid\nset key top right\n");
	if (ds->npanel > 1)
		buf_printf(b, "set multiplot layout %d,1 title ", ds->npanel);
	else
		buf_printf(b, "set title ");
	export_gnuplot_quote(b, ds->title);
	buf_printf(b, " noenhanced\n");
	for (p = 0; p < ds->npanel; p++) {
		const struct dataset_panel *pp = &ds->panel[p];
		size_t xcol = pp->xcol >= 0 ? (size_t)pp->xcol : ds->xcol;

		xc = &ds->col[xcol];
		snprintf(text, sizeof text, "%s [%s]", xc->name, xc->unit);
		buf_printf(b, "set xlabel ");
		export_gnuplot_quote(b, text);
		buf_printf(b, " noenhanced\n");
		buf_printf(b, "%sset logscale x\n", pp->xlog ? "" : "un");
		/* a path: a metre as long across as up */
		buf_printf(b, "set size ratio %s\n", pp->equal ? "-1" : "0");
		buf_printf(b, "set ylabel ");
		export_gnuplot_quote(b, pp->ylabel);
		buf_printf(b, " noenhanced\nplot ");
		for (k = 0; k < pp->ny; k++) {
			buf_printf(b, "%s$steerlab using %zu:%zu with lines "
			    "title ", k > 0 ? ", \\\n     " : "",
			    xcol + 1, pp->y[k] + 1);
			export_gnuplot_quote(b, ds->col[pp->y[k]].label);
			buf_printf(b, " noenhanced");
		}
		buf_printf(b, "\n");
	}
	if (ds->npanel > 1)
		buf_printf(b, "unset multiplot\n");
}

/* Append an Octave/MATLAB column vector. */
void
export_octave_col(struct buf *b, const char *var, const double *v,
    size_t n)
{
	size_t i;

	buf_printf(b, "%s = [", var);
	for (i = 0; i < n; i++) {
		buf_printf(b, "%s", i == 0 ? "" : (i % 8 == 0 ? " ...\n  " :
		    " "));
		export_num(b, v[i], "NaN");
	}
	buf_printf(b, "]';\n");
}

/* Append "NAME = VALUE;  % COMMENT" with every bit of the value. */
void
export_octave_var(struct buf *b, const char *name, double v,
    const char *comment)
{
	char line[64];

	snprintf(line, sizeof line, "%s = %.17g;", name, v);
	buf_printf(b, "%-30s%% %s\n", line, comment);
}

/* Append the vehicle's parameters (and g, L) as Octave variables. */
void
export_octave_vehicle(struct buf *b, const struct veh_params *v)
{
	export_octave_var(b, "M", v->M, "mass [kg]");
	export_octave_var(b, "a", v->a, "cg to front axle [m]");
	export_octave_var(b, "b", v->b, "cg to rear axle [m]");
	export_octave_var(b, "I", v->I, "yaw moment of inertia [kg m^2]");
	export_octave_var(b, "Caf", v->Caf, "front cornering stiffness [N/rad]");
	export_octave_var(b, "Car", v->Car, "rear cornering stiffness [N/rad]");
	export_octave_var(b, "Cf", v->Cf, "front steering compliance [rad/N]");
	export_octave_var(b, "Cr", v->Cr, "rear steering compliance [rad/N]");
	export_octave_var(b, "g", MDL_G, "gravity [m/s^2]");
	export_octave_var(b, "L", veh_L(v), "wheelbase a + b [m]");
}

/*
 * Append what lets a script end cleanly where Octave has no display:
 * steerlab_plot, the test its figure waits on (no figure with
 * steerlab_noplot set, nor where Octave has nothing to draw it with,
 * octave-cli with no display or graphics toolkit, where figure() fails),
 * and no saving of the command history where its folder does not
 * exist (a fresh account), which Octave 7 reports on leaving as "error:
 * ignoring const execution_exception& while preparing to exit".
 */
void
export_octave_ending(struct buf *b)
{
	buf_printf(b, "%% the figure at the end: not with steerlab_noplot set, "
	    "nor where Octave\n%% has no window or graphics toolkit to draw "
	    "it with (octave-cli, no display)\n"
	    "steerlab_plot = ~exist('steerlab_noplot', 'var');\n"
	    "if exist('OCTAVE_VERSION', 'builtin')\n"
	    "  steerlab_plot = steerlab_plot && have_window_system() && "
	    "...\n      ~isempty(available_graphics_toolkits());\n"
	    "  %% Octave saves its history on leaving and, where the history's "
	    "folder\n  %% does not exist, fails with an error as it exits: "
	    "a script has none to save\n"
	    "  if ~exist(fileparts(history_file()), 'dir')\n"
	    "    history_save(false);\n  end\nend\n");
}

/*
 * The Octave/MATLAB script: for a drive the samples and the paths, for
 * every other result a script that recomputes it (export-octave.c).
 */
static int
export_octave(struct buf *b, const struct dataset *ds, char **cause)
{
	if (ds->kind == DATASET_DRIVE) {
		export_octave_drive(b, ds);
		return (0);
	}
	return (export_octave_model(b, ds, cause));
}

/* Write the last dataset as csv, gnuplot or octave. */
static enum cmd_retval
cmd_export_exec(struct session *s, int argc, char **argv, struct out *out,
    char **cause)
{
	struct buf b = { NULL, 0, 0 };
	const char *fmt = argv[1], *path = argv[2];
	char *e;
	int rc;

	(void)argc;
	if (strcmp(fmt, "csv") != 0 && strcmp(fmt, "gnuplot") != 0 &&
	    strcmp(fmt, "octave") != 0 && strcmp(fmt, "matlab") != 0) {
		e = fmt_escape(fmt, strlen(fmt) > 40 ? 40 : strlen(fmt));
		xasprintf(cause, "unknown format '%s'; allowed are csv, "
		    "gnuplot, octave", e);
		free(e);
		return (CMD_ERROR);
	}
	if (s->last == NULL) {
		xasprintf(cause, "nothing to export yet: run step, sweep, test, "
		    "freq or drive first");
		return (CMD_ERROR);
	}
	if (*path == '\0') {
		xasprintf(cause, "empty file name");
		return (CMD_ERROR);
	}
	if (policy_check_write(s, path, cause) != 0)
		return (CMD_ERROR);

	if (strcmp(fmt, "csv") == 0)
		export_csv(&b, s->last);
	else if (strcmp(fmt, "gnuplot") == 0)
		export_gnuplot(&b, s->last);
	else if (export_octave(&b, s->last, cause) != 0) {
		free(b.p);
		return (CMD_ERROR);
	}
	rc = statefile_write_atomic(path, b.p, b.len, cause);
	free(b.p);
	if (rc != 0)
		return (CMD_ERROR);
	e = fmt_escape(path, strlen(path));
	out_printf(out, "exported %s (%zu rows, %zu columns) as %s to %s\n",
	    s->last->title, s->last->n, s->last->ncol, fmt, e);
	free(e);
	return (CMD_OK);
}
