/*
 * cmd-export.c -- export: the session's last dataset (step response,
 * sweep, virtual test or frequency response) written as CSV, as a gnuplot
 * script that draws it, or as an Octave/MATLAB script that builds the
 * same state-space model from (7) and runs step() on it.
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
#include "fmt.h"
#include "policy.h"
#include "statefile.h"
#include "util.h"

static enum cmd_retval	cmd_export_exec(struct session *, int, char **,
			    struct out *, char **);

const struct cmd_entry cmd_export_entry = {
	.name = "export",
	.alias = NULL,
	.lower = 2,
	.upper = 2,
	.usage = "csv|gnuplot|octave FILE",
	.help = "write the last step, sweep, test or freq result to a file",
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
static void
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

/* Append a Octave/MATLAB row vector of one column. */
static void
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
static void
export_octave_var(struct buf *b, const char *name, double v,
    const char *comment)
{
	char line[64];

	snprintf(line, sizeof line, "%s = %.17g;", name, v);
	buf_printf(b, "%-30s%% %s\n", line, comment);
}

/*
 * The Octave/MATLAB script of a drive: every column as a vector (a name
 * like y.zs becomes y_zs) and the paths drawn with equal axes.
 */
static void
export_octave_drive(struct buf *b, const struct dataset *ds)
{
	const struct dataset_panel *pp;
	char var[96], *q;
	size_t j;
	int k, p;

	buf_printf(b, "%% %s: a drive, the samples as vectors, the paths "
	    "drawn.\n%% Run it in GNU Octave or MATLAB; set steerlab_noplot "
	    "= 1 first to skip the figure.\n", PACKAGE_STRING);
	buf_printf(b, "titletext = ");
	export_quote(b, ds->title);
	buf_printf(b, ";\n");
	for (j = 0; j < ds->ncol; j++) {
		snprintf(var, sizeof var, "%s", ds->col[j].name);
		for (q = var; *q != '\0'; q++)
			if (!(*q >= 'a' && *q <= 'z') && !(*q >= 'A' &&
			    *q <= 'Z') && !(*q >= '0' && *q <= '9'))
				*q = '_';
		buf_printf(b, "%% %s [%s]\n", ds->col[j].name, ds->col[j].unit);
		export_octave_col(b, var, ds->col[j].v, ds->n);
	}
	buf_printf(b, "\nif ~exist('steerlab_noplot', 'var')\n  figure;\n"
	    "  hold on;\n");
	for (p = 0; p < ds->npanel; p++) {
		pp = &ds->panel[p];
		if (!pp->equal)
			continue;
		for (k = 0; k < pp->ny; k++) {
			/* y.LAW goes with x.LAW */
			snprintf(var, sizeof var, "%s", ds->col[pp->y[k]].name);
			for (q = var; *q != '\0'; q++)
				if (!(*q >= 'a' && *q <= 'z') && !(*q >= 'A' &&
				    *q <= 'Z') && !(*q >= '0' && *q <= '9'))
					*q = '_';
			buf_printf(b, "  plot(x%s, %s);\n", var + 1, var);
		}
	}
	buf_printf(b, "  axis equal;\n  xlabel('x [m]');\n  ylabel('y [m]');\n"
	    "  title(titletext);\n  grid on;\nend\n");
}

/*
 * The Octave/MATLAB script: the parameters, the state-space model of (7)
 * with the law's rear path, its step response, and, for a step dataset,
 * the largest difference from steerlab's numbers.
 */
static int
export_octave(struct buf *b, const struct dataset *ds, char **cause)
{
	const struct veh_params *v = &ds->veh;
	const char *why;
	double k, kL, T;
	size_t j;
	char var[32];
	int c;

	if (ds->kind == DATASET_DRIVE) {
		export_octave_drive(b, ds);
		return (0);
	}
	if (law_ratio(&ds->law, v, ds->u, ds->df, &k, &kL, &why) != 0) {
		xasprintf(cause, "law %s: %s", ds->lawname, why);
		return (-1);
	}
	buf_printf(b, "%% %s: the linear model of SAE 880643, (7), as a "
	    "state-space system.\n", PACKAGE_STRING);
	buf_printf(b, "%% Run it in GNU Octave (with the control package) "
	    "or in MATLAB;\n%% set steerlab_noplot = 1 first to skip the "
	    "figure.\n");
	buf_printf(b, "%% States x = [beta; r] (rad, rad/s); outputs beta "
	    "[rad], r [rad/s], Ay [m/s^2].\n\n");
	buf_printf(b, "if exist('OCTAVE_VERSION', 'builtin')\n"
	    "  pkg load control\nend\n\n");
	buf_printf(b, "titletext = ");
	export_quote(b, ds->title);
	buf_printf(b, ";\nlawtext = ");
	export_quote(b, ds->lawname);
	buf_printf(b, ";\n\n");
	export_octave_var(b, "M", v->M, "mass [kg]");
	export_octave_var(b, "a", v->a, "cg to front axle [m]");
	export_octave_var(b, "b", v->b, "cg to rear axle [m]");
	export_octave_var(b, "I", v->I, "yaw moment of inertia [kg m^2]");
	export_octave_var(b, "Caf", v->Caf, "front cornering stiffness [N/rad]");
	export_octave_var(b, "Car", v->Car, "rear cornering stiffness [N/rad]");
	export_octave_var(b, "Cf", v->Cf, "front steering compliance [rad/N]");
	export_octave_var(b, "Cr", v->Cr, "rear steering compliance [rad/N]");
	export_octave_var(b, "u", ds->u, "forward speed [m/s]");
	export_octave_var(b, "df", ds->df, "front steer step [rad]");
	export_octave_var(b, "k", k, "ratio dr/df of the law at this u, df");
	export_octave_var(b, "delay", ds->law.delay, "rear path delay [s]");
	export_octave_var(b, "lag", ds->law.lag, "rear path lag [s]");
	export_octave_var(b, "kr", ds->law.kr,
	    "yaw-rate feedback [rad per rad/s]");
	buf_printf(b, "\n");

	buf_printf(b,
	    "Cafe = Caf / (1 + Caf * Cf);   %% (6a)\n"
	    "Care = Car / (1 + Car * Cr);   %% (6b)\n"
	    "%% (7a) and (7b) solved for dbeta/dt and dr/dt:\n"
	    "A = [-(Cafe + Care) / (M * u), -1 - (a * Cafe - b * Care) / "
	    "(M * u^2);\n"
	    "     -(a * Cafe - b * Care) / I, -(a^2 * Cafe + b^2 * Care) / "
	    "(I * u)];\n"
	    "Bf = [Cafe / (M * u); a * Cafe / I];    %% front steer input\n"
	    "Br = [Care / (M * u); -b * Care / I];   %% rear steer input\n"
	    "A = A + Br * [0 kr];                    %% dr = ... + kr r\n"
	    "if lag > 0\n"
	    "  %% a lag state z: dz/dt = (k df(t - delay) - z) / lag, dr = z\n"
	    "  A = [A, Br; 0, 0, -1 / lag];\n"
	    "  B = [Bf, [0; 0]; 0, k / lag];\n"
	    "else\n"
	    "  B = [Bf, k * Br];\n"
	    "end\n"
	    "n = size(A, 1);\n"
	    "%% Ay = u (dbeta/dt + r)\n"
	    "C = [eye(2), zeros(2, n - 2); u * A(1, :) + u * [0, 1, "
	    "zeros(1, n - 2)]];\n"
	    "D = [zeros(2, 2); u * B(1, :)];\n\n");

	T = 2.5;
	if (ds->kind == DATASET_STEP && ds->n > 1)
		T = ds->col[ds->xcol].v[ds->n - 1];
	if (ds->kind == DATASET_STEP)
		export_octave_col(b, "t", ds->col[ds->xcol].v, ds->n);
	else
		buf_printf(b, "t = linspace(0, %.17g, 2501)';\n", T);
	buf_printf(b,
	    "if delay == 0\n"
	    "  %% inputs df and k df act together: one input, step()\n"
	    "  sys = ss(A, B * [1; 1], C, D * [1; 1]);\n"
	    "  y = df * squeeze(step(sys, t));\n"
	    "else\n"
	    "  %% the rear path starts delay seconds later: the front and\n"
	    "  %% rear step responses added, the rear one shifted by delay\n"
	    "  yf = squeeze(step(ss(A, B(:, 1), C, D(:, 1)), t));\n"
	    "  yr = squeeze(step(ss(A, B(:, 2), C, D(:, 2)), t));\n"
	    "  y = df * (yf + interp1(t, yr, t - delay, 'spline', 0));\n"
	    "end\n"
	    "beta = y(:, 1) * 180 / pi;   %% [deg]\n"
	    "r = y(:, 2) * 180 / pi;      %% [deg/s]\n"
	    "Ay = y(:, 3) / %g;         %% [g]\n"
	    "fprintf('%%s\\n', titletext);\n"
	    "fprintf('law %%s: steady state r = %%.6g deg/s, Ay = %%.6g g\\n', "
	    "lawtext, r(end), Ay(end));\n", MDL_G);

	if (ds->kind == DATASET_STEP) {
		buf_printf(b, "\n%% steerlab's own numbers for the same law, "
		    "and the largest differences:\n");
		for (j = 0; j < ds->ncol; j++) {
			const char *nm = ds->col[j].name;

			if (strcmp(nm, "r") != 0 && strcmp(nm, "Ay") != 0 &&
			    strcmp(nm, "beta") != 0)
				continue;
			snprintf(var, sizeof var, "steerlab_%s", nm);
			export_octave_col(b, var, ds->col[j].v, ds->n);
			buf_printf(b, "fprintf('largest difference in %s: "
			    "%%.3g %s\\n', max(abs(%s - %s)));\n", nm,
			    ds->col[j].unit, var, nm);
		}
	}
	buf_printf(b, "\nif ~exist('steerlab_noplot', 'var')\n  figure;\n");
	c = 0;
	for (j = 0; j < ds->ncol; j++) {
		if (ds->kind == DATASET_STEP &&
		    strcmp(ds->col[j].name, "Ay") == 0)
			c = 1;
	}
	buf_printf(b, "  plot(t, %s);\n  xlabel('t [s]');\n  ylabel(%s);\n"
	    "  title(titletext);\n  grid on;\nend\n", c ? "Ay" : "r",
	    c ? "'Ay [g]'" : "'r [deg/s]'");
	return (0);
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
