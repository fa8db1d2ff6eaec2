/*
 * export-octave.c -- export octave for a step response, sweep, virtual
 * test, frequency response or root locus: a script for GNU Octave's
 * control package (or MATLAB's Control System Toolbox) that builds the
 * state-space model (7) of every law at every row again, recomputes what
 * steerlab computed from it (ss, step, dcgain, freqresp, eig), prints
 * the table steerlab printed
 * in the same format, so that the two outputs can be diffed, and ends
 * with the largest differences from steerlab's own numbers.
 *
 * What the script takes from steerlab rather than recomputing: the
 * law's ratio k at each row (the phase law, the tables and zero
 * sideslip are steerlab's definitions, not the control package's), and
 * for a virtual test the speed and steer of each row, which steerlab
 * found by root search; everything that follows from (7) is recomputed.
 * The steady state is dcgain(), given only where the system is stable;
 * elsewhere the script prints none, as steerlab does.
 */

#include "config.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"

#include "dataset.h"
#include "export.h"
#include "util.h"

/* The number format of fmt_num(): four significant digits, more for big integers. */
const char export_octave_fmt[] =
    "% steerlab's number format: 4 significant digits (every integer\n"
    "% digit up to 1e9), none where no value exists\n"
    "fmte = @(v) floor(log10(abs(str2double(sprintf('%.3e', v)))));\n"
    "fmtnum = @(v) regexprep(sprintf('%.*g', max(4, (fmte(v) >= 4 & "
    "fmte(v) < 9) * (fmte(v) + 1)), v + 0), '^-?(NaN|Inf)$', 'none');\n\n";

/*
 * (7) for law l at speed u and ratio kk: A with the feedback folded in,
 * the lag as a third state, the front input and the rear input (which
 * starts delay(l) later) as two systems, outputs beta, r, Ay.
 */
static const char oct_model[] =
    "    A = [-(Cafe + Care) / (M * u), -1 - (a * Cafe - b * Care) / "
    "(M * u^2);\n"
    "         -(a * Cafe - b * Care) / I, -(a^2 * Cafe + b^2 * Care) / "
    "(I * u)];\n"
    "    Bf = [Cafe / (M * u); a * Cafe / I];    % front steer input\n"
    "    Br = [Care / (M * u); -b * Care / I];   % rear steer input\n"
    "    A = A + Br * [0, kr(l)];                % dr = k df + kr r\n"
    "    if lag(l) > 0\n"
    "      % a lag state z: dz/dt = (k df(t - delay) - z) / lag, dr = z\n"
    "      A = [A, Br; 0, 0, -1 / lag(l)];\n"
    "      B = [Bf, [0; 0]; 0, kk / lag(l)];\n"
    "    else\n"
    "      B = [Bf, kk * Br];\n"
    "    end\n"
    "    n = size(A, 1);\n"
    "    % outputs beta, r and Ay = u (dbeta/dt + r)\n"
    "    C = [eye(2), zeros(2, n - 2); u * A(1, :) + u * [0, 1, "
    "zeros(1, n - 2)]];\n"
    "    D = [zeros(2, 2); u * B(1, :)];\n"
    "    sysf = ss(A, B(:, 1), C, D(:, 1));\n"
    "    sysr = ss(A, B(:, 2), C, D(:, 2));\n"
    "    stable = all(real(eig(A)) < 0);\n";

/*
 * The step response of output j of the system just built, to a front
 * step df at t = 0 and the rear step delay(l) later: steady state by
 * dcgain(), t90 (the first time at 90% of it) and the first peak above
 * it bracketed on step()'s samples and refined on the closed form x(t)
 * = A^-1 (e^{At} - I) B (fzero, fminbnd).  Sets yss, t90, tpk, ypk.
 */
static const char oct_metrics[] =
    "    yss = NaN; t90 = NaN; tpk = NaN; ypk = NaN;\n"
    "    if stable && df ~= 0\n"
    "      gf = dcgain(sysf); gr = dcgain(sysr);\n"
    "      yss = df * (gf(j) + gr(j));\n"
    "      % front and rear parts that cancel (zero sideslip) to within\n"
    "      % dcgain's rounding give zero, as in steerlab\n"
    "      if abs(yss) <= 1e-8 * abs(df) * (abs(gf(j)) + abs(gr(j)))\n"
    "        yss = 0;\n"
    "      end\n"
    "    end\n"
    "    if isfinite(yss) && yss ~= 0\n"
    "      ev = eig(A);\n"
    "      slow = min(abs(real(ev)));\n"
    "      tg = linspace(0, delay(l) + 40 / slow, 8001)';\n"
    "      yf = squeeze(step(sysf, tg));\n"
    "      yr = squeeze(step(sysr, tg));\n"
    "      yg = df * (yf(:, j) + interp1(tg, yr(:, j), tg - delay(l), "
    "'linear', 0)) / yss;\n"
    "      yat = @(t) df * (C(j, :) * (A \\ ((expm(A * t) - eye(n)) * "
    "B(:, 1))) + D(j, 1) + (t >= delay(l)) * (C(j, :) * (A \\ "
    "((expm(A * max(t - delay(l), 0)) - eye(n)) * B(:, 2))) + "
    "D(j, 2))) / yss;\n"
    "      if yat(0) >= 0.9\n"
    "        t90 = 0;\n"
    "      else\n"
    "        ii = find(yg >= 0.9, 1);\n"
    "        if ~isempty(ii)\n"
    "          t90 = fzero(@(t) yat(t) - 0.9, [tg(max(ii - 2, 1)), "
    "tg(min(ii + 1, end))], optimset('TolX', 1e-14));\n"
    "        end\n"
    "      end\n"
    "      dy = diff(yg);\n"
    "      ii = find(dy(1:end - 1) > 0 & dy(2:end) <= 0 & yg(2:end - 1) > "
    "1 + 1e-10, 1);\n"
    "      if ~isempty(ii)\n"
    "        tpk = fminbnd(@(t) -yat(t), tg(ii), tg(ii + 2), "
    "optimset('TolX', 1e-14));\n"
    "        ypk = yat(tpk) * yss;\n"
    "      end\n"
    "    end\n";

/* Does a series of ds have a car of its own (a pinned one)? */
static int
oct_has_cars(const struct dataset *ds)
{
	int l;

	for (l = 0; l < ds->nlaw; l++) {
		if (ds->cars[l])
			return (1);
	}
	return (0);
}

/* With pinned cars, the vehicle of each series, as columns. */
static void
oct_cars(struct buf *b, const struct dataset *ds)
{
	static const struct {
		const char *name;
		size_t off;
	} f[] = {
		{ "M", offsetof(struct veh_params, M) },
		{ "a", offsetof(struct veh_params, a) },
		{ "b", offsetof(struct veh_params, b) },
		{ "I", offsetof(struct veh_params, I) },
		{ "Caf", offsetof(struct veh_params, Caf) },
		{ "Car", offsetof(struct veh_params, Car) },
		{ "Cf", offsetof(struct veh_params, Cf) },
		{ "Cr", offsetof(struct veh_params, Cr) },
	};
	double v[DATASET_MAX_LAWS];
	char name[16];
	size_t i;
	int l;

	if (!oct_has_cars(ds))
		return;
	buf_adds(b, "% the car of each series (a pinned car has its own)\n");
	for (i = 0; i < sizeof f / sizeof f[0]; i++) {
		for (l = 0; l < ds->nlaw; l++)
			v[l] = *(const double *)((const char *)&ds->vehs[l] +
			    f[i].off);
		snprintf(name, sizeof name, "car%s", f[i].name);
		export_octave_col(b, name, v, (size_t)ds->nlaw);
	}
	buf_adds(b, "\n");
}

/* The model of series l: its own car first, when the series have cars. */
static void
oct_add_model(struct buf *b, const struct dataset *ds)
{
	if (oct_has_cars(ds))
		buf_adds(b, "    M = carM(l); a = cara(l); b = carb(l); "
		    "I = carI(l);\n"
		    "    Caf = carCaf(l); Car = carCar(l); Cf = carCf(l); "
		    "Cr = carCr(l);\n"
		    "    L = a + b; Cafe = Caf / (1 + Caf * Cf); "
		    "Care = Car / (1 + Car * Cr);\n");
	buf_adds(b, oct_model);
}

/* The header, the vehicle, the laws and the model's effective stiffnesses. */
static void
oct_head(struct buf *b, const struct dataset *ds, const char *what)
{
	double kr[DATASET_MAX_LAWS], dl[DATASET_MAX_LAWS], lg[DATASET_MAX_LAWS];
	int l;

	buf_printf(b, "%% %s: %s, recomputed from the linear model of SAE "
	    "880643, (7),\n%% with the control package, and printed as "
	    "steerlab printed it: diff the two.\n", PACKAGE_STRING, what);
	buf_adds(b, "% Run it in GNU Octave with the control package (or "
	    "MATLAB with the Control\n% System Toolbox).\n\n"
	    "if exist('OCTAVE_VERSION', 'builtin')\n"
	    "  pkg load control\n  more off\nend\n");
	export_octave_ending(b);
	buf_adds(b, "\n");
	buf_adds(b, "titletext = ");
	export_quote(b, ds->title);
	buf_adds(b, ";\n\n");
	export_octave_vehicle(b, &ds->veh);
	buf_adds(b, "Cafe = Caf / (1 + Caf * Cf);   % (6a)\n"
	    "Care = Car / (1 + Car * Cr);   % (6b)\n\n");
	buf_adds(b, export_octave_fmt);
	buf_adds(b, "% the laws: name, yaw-rate feedback kr [rad per rad/s], "
	    "rear delay and lag [s]\nlawtext = {");
	for (l = 0; l < ds->nlaw; l++) {
		buf_adds(b, l > 0 ? ", " : "");
		export_quote(b, ds->lawnames[l]);
		kr[l] = ds->laws[l].kr;
		dl[l] = ds->laws[l].delay;
		lg[l] = ds->laws[l].lag;
	}
	buf_adds(b, "};\n% what each series is: a law on the car, or a car of "
	    "its own\nkindtext = {");
	for (l = 0; l < ds->nlaw; l++)
		buf_printf(b, "%s'%s'", l > 0 ? ", " : "", ds->cars[l] ? "car" :
		    "law");
	buf_adds(b, "};\n");
	export_octave_col(b, "kr", kr, (size_t)ds->nlaw);
	export_octave_col(b, "delay", dl, (size_t)ds->nlaw);
	export_octave_col(b, "lag", lg, (size_t)ds->nlaw);
	buf_adds(b, "\n");
	oct_cars(b, ds);
}

/* The column called base for law l, or -1. */
static int
oct_col(const struct dataset *ds, const char *base, int l)
{
	char name[160];
	size_t j;

	calc_colname(name, sizeof name, base, l == 0 ? NULL :
	    ds->lawnames[l]);
	for (j = 0; j < ds->ncol; j++)
		if (strcmp(ds->col[j].name, name) == 0)
			return ((int)j);
	return (-1);
}

/*
 * Embed steerlab's column base of every law as steerlab_VAR (rows by
 * laws, NaN where none) and print the largest difference from the
 * recomputed matrix VAR.
 */
static void
oct_compare(struct buf *b, const struct dataset *ds, const char *base,
    const char *var, const char *unit)
{
	char name[64];
	int c, l;

	if (oct_col(ds, base, 0) < 0)
		return;
	buf_printf(b, "steerlab_%s = NaN(%zu, %d);\n", var, ds->n, ds->nlaw);
	for (l = 0; l < ds->nlaw; l++) {
		if ((c = oct_col(ds, base, l)) < 0)
			return;
		snprintf(name, sizeof name, "steerlab_%s(:, %d)", var, l + 1);
		export_octave_col(b, name, ds->col[c].v, ds->n);
	}
	buf_printf(b, "d = abs(steerlab_%s - %s);\n"
	    "if any(isnan(steerlab_%s(:)) ~= isnan(%s(:)))\n"
	    "  fprintf('%s: none in different rows\\n');\n"
	    "else\n"
	    "  fprintf('largest difference in %s: %%.3g %s\\n', "
	    "max([0; d(~isnan(d))]));\nend\n", var, var, var, var, base,
	    base, unit);
}

/* The heading of the series column: "law", or "law or car" with a car. */
static const char *
oct_rows_head(const struct dataset *ds)
{
	int l;

	for (l = 0; l < ds->nlaw; l++)
		if (ds->cars[l])
			return ("law or car");
	return ("law");
}

/* The ratio k of law l at speed u and steer df, NaN where it has none. */
static double
oct_k(const struct dataset *ds, int l, double u, double df)
{
	const char *why;
	double k, kL;

	if (law_ratio(&ds->laws[l], &ds->vehs[l], u, df, &k, &kL, &why) != 0)
		return (NAN);
	return (k);
}

/* Step responses: the samples, and the metrics table of each output. */
static void
oct_step(struct buf *b, const struct dataset *ds)
{
	static const struct {
		const char *name, *what, *unit;
		int j;
		double scale;
	} vars[] = {
		{ "r", "yaw rate", "deg/s", 2, 180 / MDL_PI },
		{ "Ay", "lateral acceleration", "g", 3, 1 / MDL_G },
		{ "beta", "sideslip", "deg", 1, 180 / MDL_PI },
	};
	double k[DATASET_MAX_LAWS];
	int l, w, vi;

	export_octave_var(b, "u", ds->u, "forward speed [m/s]");
	export_octave_var(b, "df", ds->df, "front steer step [rad]");
	for (l = 0; l < ds->nlaw; l++)
		k[l] = oct_k(ds, l, ds->u, ds->df);
	buf_adds(b, "% the ratio k = dr/df of each law at this u and df, "
	    "from steerlab\n");
	export_octave_col(b, "klaw", k, (size_t)ds->nlaw);
	for (l = 0, w = 12; l < ds->nlaw; l++)
		if ((int)strlen(ds->lawnames[l]) + 1 > w)
			w = (int)strlen(ds->lawnames[l]) + 1;
	buf_printf(b, "w = %d;\n", w);
	export_octave_col(b, "t", ds->col[ds->xcol].v, ds->n);
	buf_adds(b, "fprintf('%s\\n', titletext);\n");
	for (vi = 0; vi < 3; vi++) {
		if (oct_col(ds, vars[vi].name, 0) < 0)
			continue;
		buf_printf(b, "\n%% %s: the step response and its metrics\n"
		    "j = %d; scale = %.17g;\n%s = zeros(%zu, %d);\n"
		    "fprintf('%s %s: steady state, time to 90%%%% of it, first "
		    "peak, overshoot\\n');\n"
		    "fprintf('  %%-*s%%10s%%10s%%11s%%10s%%11s\\n', w, '%s', "
		    "'steady', 't90', 'peak at', 'peak', 'overshoot');\n"
		    "fprintf('  %%-*s%%10s%%10s%%11s%%10s%%11s\\n', w, '', "
		    "'[%s]', '[s]', '[s]', '[%s]', '[%%]');\n",
		    vars[vi].name, vars[vi].j, vars[vi].scale, vars[vi].name,
		    ds->n, ds->nlaw, vars[vi].what, vars[vi].name,
		    oct_rows_head(ds), vars[vi].unit, vars[vi].unit);
		buf_printf(b, "for l = 1:%d\n    kk = klaw(l);\n", ds->nlaw);
		oct_add_model(b, ds);
		buf_adds(b, oct_metrics);
		buf_printf(b, "    yf = squeeze(step(sysf, t));\n"
		    "    yr = squeeze(step(sysr, t));\n"
		    "    if delay(l) == 0\n"
		    "      y = yf(:, j) + yr(:, j);\n"
		    "    else\n"
		    "      %% the rear step starts delay seconds later\n"
		    "      y = yf(:, j) + interp1(t, yr(:, j), t - delay(l), "
		    "'spline', 0);\n"
		    "    end\n"
		    "    %s(:, l) = df * y * scale;\n"
		    "    fprintf('  %%-*s%%10s%%10s%%11s%%10s%%11s\\n', w, "
		    "lawtext{l}, fmtnum(yss * scale), fmtnum(t90), fmtnum(tpk), "
		    "fmtnum(ypk * scale), fmtnum((ypk - yss) / yss * 100));\n"
		    "end\n", vars[vi].name);
		oct_compare(b, ds, vars[vi].name, vars[vi].name, vars[vi].unit);
	}
	buf_adds(b, "\nif steerlab_plot\n  figure;\n"
	    "  plot(t, ");
	buf_adds(b, oct_col(ds, "r", 0) >= 0 ? "r" : oct_col(ds, "Ay", 0) >= 0 ?
	    "Ay" : "beta");
	buf_adds(b, ");\n  xlabel('t [s]');\n  legend(lawtext);\n"
	    "  title(titletext);\n  grid on;\nend\n");
}

/*
 * With --vs laws, the plotted columns of every law side by side, as
 * steerlab prints them after the session law's table.
 */
static void
oct_sweep_compare(struct buf *b, const struct dataset *ds)
{
	static const char *base[] = { "k", "t*", "t90_r", "t90_Ay", "r_ss",
	    "Ay_ss", "dr" };
	const struct dataset_panel *pp = &ds->panel[0];
	const struct dataset_col *xc = &ds->col[ds->xcol];
	char head[32], label[16];
	int j, l, c;

	if (ds->nlaw < 2 || ds->npanel < 1)
		return;
	snprintf(head, sizeof head, "%s [%s]", xc->name, xc->unit);
	buf_adds(b, "fprintf('\\nby law:\\n');\nfprintf('%12s', ");
	export_quote(b, head);
	buf_adds(b, ");\n");
	buf_adds(b, "cmp = [");
	for (j = 0; j < pp->ny; j++)
		for (l = 0; l < ds->nlaw; l++)
			for (c = 0; c < 7; c++)
				if (oct_col(ds, base[c], l) == (int)pp->y[j])
					buf_printf(b, "%s%d, %d", j > 0 ? "; " : "",
					    c + 1, l + 1);
	buf_adds(b, "];\n");
	for (j = 0; j < pp->ny; j++) {
		snprintf(label, sizeof label, "%s", ds->col[pp->y[j]].label);
		buf_adds(b, "fprintf(' %15s', ");
		export_quote(b, label);
		buf_adds(b, ");\n");
	}
	buf_adds(b, "fprintf('\\n');\n"
	    "for i = 1:numel(x)\n  fprintf('%12s', fmtnum(x(i)));\n"
	    "  for j = 1:size(cmp, 1)\n"
	    "    fprintf(' %15s', fmtnum(tab(i, cmp(j, 1), cmp(j, 2))));\n"
	    "  end\n  fprintf('\\n');\nend\n");
}

/* A sweep: every row and law recomputed, the table as steerlab prints it. */
static void
oct_sweep(struct buf *b, const struct dataset *ds)
{
	const struct dataset_col *xc = &ds->col[ds->xcol];
	char name[32];
	double *k;
	size_t i;
	int byu, c, l;

	byu = strcmp(xc->name, "u") == 0;
	k = xcalloc(ds->n * (size_t)ds->nlaw, sizeof *k);
	buf_printf(b, "ksw = NaN(%zu, %d);\n", ds->n, ds->nlaw);
	for (l = 0; l < ds->nlaw; l++) {
		c = oct_col(ds, "k", l);
		for (i = 0; i < ds->n; i++)
			k[(size_t)l * ds->n + i] = c < 0 ? NAN : ds->col[c].v[i];
		snprintf(name, sizeof name, "ksw(:, %d)", l + 1);
		export_octave_col(b, name, k + (size_t)l * ds->n, ds->n);
	}
	free(k);
	buf_adds(b, "% the ratio k of each law at each row is steerlab's\n");
	export_octave_col(b, "x", xc->v, ds->n);
	if (byu)
		export_octave_var(b, "df", ds->df, "front steer step [rad]");
	else
		export_octave_var(b, "u", ds->u, "forward speed [m/s]");
	buf_printf(b, "names = {'k', 't*', 't90_r', 't90_Ay', 'r_ss', 'Ay_ss', "
	    "'dr'};\nunits = {'-', 's', 's', 's', 'deg/s', 'g', 'deg'};\n"
	    "tab = NaN(%zu, 7, %d);\n", ds->n, ds->nlaw);
	buf_printf(b, "for l = 1:%d\n  for i = 1:%zu\n", ds->nlaw, ds->n);
	buf_adds(b, byu ? "    u = x(i);\n" : "    df = x(i) * pi / 180;\n");
	buf_adds(b, "    kk = ksw(i, l);\n"
	    "    if isnan(kk)\n      continue;   % the law has no k here: none\n"
	    "    end\n");
	oct_add_model(b, ds);
	buf_adds(b, "    j = 2;\n");
	buf_adds(b, oct_metrics);
	buf_adds(b, "    rss = yss; t90r = t90;\n    j = 3;\n");
	buf_adds(b, oct_metrics);
	buf_adds(b,
	    "    % (36) t* = r_ss / dr/dt(0+), only where the two have one sign;\n"
	    "    % a delayed or lagged rear input does not act at 0+\n"
	    "    m = df * (B(2, 1) + (delay(l) == 0) * B(2, 2));\n"
	    "    ts = NaN;\n"
	    "    if isfinite(rss) && rss / m > 0\n      ts = rss / m;\n    end\n"
	    "    dr = kk * df + kr(l) * rss;\n"
	    "    if ~isfinite(rss) && kr(l) == 0\n      dr = kk * df;\n    end\n"
	    "    tab(i, :, l) = [kk, ts, t90r, t90, rss * 180 / pi, "
	    "yss / g, dr * 180 / pi];\n"
	    "  end\nend\n");
	buf_printf(b, "fprintf('%%s\\n', titletext);\n"
	    "l = 1;   %% the table of the session's law\n"
	    "if true\n"
	    "  fprintf('%%9s', '%s');\n"
	    "  fprintf('%%10s', names{:});\n"
	    "  fprintf('\\n%%9s', '[%s]');\n"
	    "  for c = 1:7\n    fprintf('%%10s', ['[' units{c} ']']);\n  end\n"
	    "  fprintf('\\n');\n"
	    "  for i = 1:%zu\n"
	    "    fprintf('%%9s', fmtnum(x(i)));\n"
	    "    for c = 1:7\n      fprintf('%%10s', fmtnum(tab(i, c, l)));\n"
	    "    end\n    fprintf('\\n');\n  end\nend\n",
	    xc->name, xc->unit, ds->n);
	oct_sweep_compare(b, ds);
	buf_adds(b, "k = squeeze(tab(:, 1, :)); tstar = squeeze(tab(:, 2, :));\n"
	    "t90_r = squeeze(tab(:, 3, :)); t90_Ay = squeeze(tab(:, 4, :));\n"
	    "r_ss = squeeze(tab(:, 5, :)); Ay_ss = squeeze(tab(:, 6, :));\n"
	    "dr = squeeze(tab(:, 7, :));\n");
	oct_compare(b, ds, "t*", "tstar", "s");
	oct_compare(b, ds, "t90_r", "t90_r", "s");
	oct_compare(b, ds, "t90_Ay", "t90_Ay", "s");
	oct_compare(b, ds, "r_ss", "r_ss", "deg/s");
	oct_compare(b, ds, "Ay_ss", "Ay_ss", "g");
	oct_compare(b, ds, "dr", "dr", "deg");
	buf_adds(b, "\nif steerlab_plot\n  figure;\n"
	    "  plot(x, r_ss);\n  legend(lawtext);\n  ylabel('r_ss [deg/s]');\n"
	    "  title(titletext);\n  grid on;\nend\n");
}

/* A virtual test: each row's steady state again, its fits and K. */
static void
oct_test(struct buf *b, const struct dataset *ds)
{
	char name[32];
	double *k;
	size_t i;
	int ca, cu, cd, ck, l;

	k = xcalloc(ds->n, sizeof *k);
	buf_adds(b, "% each row's speed u [m/s] and front steer df [deg] are "
	    "steerlab's (found by\n% root search), as are the law's ratio k "
	    "and local ratio k_L there\n");
	buf_printf(b, "ayt = NaN(%zu, %d); ut = ayt; dft = ayt; kLt = ayt; "
	    "kt = ayt;\n", ds->n, ds->nlaw);
	for (l = 0; l < ds->nlaw; l++) {
		cu = oct_col(ds, "u", l);
		cd = oct_col(ds, "df", l);
		ck = oct_col(ds, "k_L", l);
		ca = oct_col(ds, "Ay", l);
		if (ca < 0 || cu < 0 || cd < 0 || ck < 0)
			continue;
		snprintf(name, sizeof name, "ayt(:, %d)", l + 1);
		export_octave_col(b, name, ds->col[ca].v, ds->n);
		snprintf(name, sizeof name, "ut(:, %d)", l + 1);
		export_octave_col(b, name, ds->col[cu].v, ds->n);
		snprintf(name, sizeof name, "dft(:, %d)", l + 1);
		export_octave_col(b, name, ds->col[cd].v, ds->n);
		snprintf(name, sizeof name, "kLt(:, %d)", l + 1);
		export_octave_col(b, name, ds->col[ck].v, ds->n);
		for (i = 0; i < ds->n; i++)
			k[i] = oct_k(ds, l, ds->col[cu].v[i],
			    ds->col[cd].v[i] * MDL_DEG);
		snprintf(name, sizeof name, "kt(:, %d)", l + 1);
		export_octave_col(b, name, k, ds->n);
	}
	free(k);
	buf_printf(b, "names = {'Ay', 'u', 'df', 'dr', 'df-dr', 'L/R', "
	    "'k_L'};\nunits = {'g', 'm/s', 'deg', 'deg', 'deg', 'deg', "
	    "'-'};\ntab = NaN(%zu, 7, %d);\nKt = NaN(1, %d);\n"
	    "%% (11) K = Wf/C'af - Wr/C'ar [deg/g]\n"
	    "K11 = ((M * g * b / L) / Cafe - (M * g * a / L) / Care) * 180 / pi;\n"
	    "fprintf('%%s, Ay/g from 0 to %g\\n', titletext);\n", ds->n,
	    ds->nlaw, ds->nlaw, ds->n > 0 ?
	    round(ds->col[oct_col(ds, "Ay", 0)].v[ds->n - 1] * 100) / 100 : 0);
	buf_printf(b, "for l = 1:%d\n  for i = 1:%zu\n", ds->nlaw, ds->n);
	buf_adds(b, "    u = ut(i, l); df = dft(i, l) * pi / 180; kk = kt(i, l);\n"
	    "    if isnan(kk) || isnan(df)\n      tab(i, 1:2, l) = [ayt(i, l), u];\n"
	    "      continue;   % the law has no k at this speed: none\n    end\n");
	oct_add_model(b, ds);
	buf_adds(b,
	    "    % the steady turn: dcgain of the front and rear inputs\n"
	    "    y = df * (dcgain(sysf) + dcgain(sysr));\n"
	    "    dr = kk * df + kr(l) * y(2);\n"
	    "    tab(i, :, l) = [u * y(2) / g, u, df, dr, df - dr, "
	    "L * y(2) / u, 0] .* [1, 1, 180 / pi * [1, 1, 1, 1], 0];\n"
	    "    tab(i, 7, l) = kLt(i, l);\n"
	    "  end\n"
	    "  if l > 1\n    fprintf('\\nthe same test, law %s\\n', lawtext{l});\n"
	    "  end\n"
	    "  fprintf('%10s', names{:});\n  fprintf('\\n');\n"
	    "  for c = 1:7\n    fprintf('%10s', ['[' units{c} ']']);\n  end\n"
	    "  fprintf('\\n');\n"
	    "  for i = 1:size(tab, 1)\n"
	    "    for c = 1:7\n      fprintf('%10s', fmtnum(tab(i, c, l)));\n"
	    "    end\n    fprintf('\\n');\n  end\n"
	    "  % the least-squares slopes against Ay/g over the rows that exist\n"
	    "  ok = ~isnan(tab(:, 3, l));\n"
	    "  s = zeros(1, 3);\n"
	    "  cols = [3, 5, 6];   % df, df - dr, L/R\n"
	    "  for c = 1:3\n"
	    "    p = polyfit(tab(ok, 1, l), tab(ok, cols(c), l), 1);\n"
	    "    s(c) = p(1);\n  end\n"
	    "  % a slope of a quantity the test holds is zero but for rounding\n"
	    "  s(abs(s) <= 1e-9 * sum(abs(s))) = 0;\n"
	    "  fprintf('slopes fitted against Ay/g [deg/g]: d(df) = %s, "
	    "d(df-dr) = %s, d(L/R) = %s\\n', fmtnum(s(1)), fmtnum(s(2)), "
	    "fmtnum(s(3)));\n"
	    "  Kt(l) = s(2) - s(3);   % (18): K = d(df - dr) - d(L/R)\n"
	    "  fprintf('  K from this test = %s deg/g;  K from (11), Wf/C''af - "
	    "Wr/C''ar = %s deg/g\\n', fmtnum(Kt(l)), fmtnum(K11));\n"
	    "end\n");
	buf_adds(b, "df = squeeze(tab(:, 3, :)); dr = squeeze(tab(:, 4, :));\n"
	    "LR = squeeze(tab(:, 6, :));\n");
	oct_compare(b, ds, "dr", "dr", "deg");
	oct_compare(b, ds, "L/R", "LR", "deg");
	buf_adds(b, "\nif steerlab_plot\n  figure;\n"
	    "  plot(squeeze(tab(:, 1, :)), df);\n  legend(lawtext);\n"
	    "  xlabel('Ay [g]');\n  ylabel('df [deg]');\n"
	    "  title(titletext);\n  grid on;\nend\n");
}

/* A frequency response: freqresp() of every law over the band. */
static void
oct_freq(struct buf *b, const struct dataset *ds)
{
	double k[DATASET_MAX_LAWS];
	int l, w;

	export_octave_var(b, "u", ds->u, "forward speed [m/s]");
	export_octave_var(b, "df", ds->df, "front steer amplitude [rad]");
	for (l = 0; l < ds->nlaw; l++)
		k[l] = oct_k(ds, l, ds->u, ds->df);
	buf_adds(b, "% the ratio k = dr/df of each law at this u and df, "
	    "from steerlab\n");
	export_octave_col(b, "klaw", k, (size_t)ds->nlaw);
	export_octave_col(b, "f", ds->col[ds->xcol].v, ds->n);
	for (l = 0, w = 18; l < ds->nlaw; l++)
		if ((int)strlen(ds->lawnames[l]) > w)
			w = (int)strlen(ds->lawnames[l]);
	buf_printf(b, "tab = NaN(%zu, 6, %d);\nfor l = 1:%d\n"
	    "    kk = klaw(l);\n"
	    "    if isnan(kk)\n      continue;   %% no k at this speed: none\n"
	    "    end\n", ds->n, ds->nlaw, ds->nlaw);
	oct_add_model(b, ds);
	buf_adds(b,
	    "    % the rear input lags by the delay: e^{-jw delay}\n"
	    "    wv = 2 * pi * f;\n"
	    "    H = squeeze(freqresp(sysf, wv)) + squeeze(freqresp(sysr, wv)) "
	    ".* repmat(exp(-1i * wv' * delay(l)), 3, 1);\n"
	    "    H = reshape(H, 3, []);\n"
	    "    rg = abs(H(2, :))';\n"
	    "    ag = abs(H(3, :))' / g * pi / 180;\n"
	    "    ph = angle(H([2, 3], :))' * 180 / pi;\n"
	    "    % unwrapped as steerlab does: no jump of 360 deg between rows\n"
	    "    for c = 1:2\n"
	    "      for i = 2:numel(f)\n"
	    "        ph(i, c) = ph(i, c) - 360 * floor((ph(i, c) - ph(i - 1, c) "
	    "+ 180) / 360);\n"
	    "      end\n    end\n"
	    "    tab(:, :, l) = [rg, 20 * log10(rg), ph(:, 1), ag, "
	    "20 * log10(ag), ph(:, 2)];\nend\n");
	buf_adds(b, "fprintf('%s\\n', titletext);\n");
	if (ds->n == 1)
		buf_printf(b, "fprintf('  %%-*s %%9s %%7s %%9s %%9s %%7s %%9s\\n', "
		    "%d, '%s', 'r/df', 'r/df', 'r phase', 'Ay/df', 'Ay/df', "
		    "'Ay phase');\n"
		    "fprintf('  %%-*s %%9s %%7s %%9s %%9s %%7s %%9s\\n', %d, '', "
		    "'[1/s]', '[dB]', '[deg]', '[g/deg]', '[dB]', '[deg]');\n"
		    "for l = 1:%d\n"
		    "  v = cellfun(fmtnum, num2cell(tab(1, :, l)), "
		    "'UniformOutput', false);\n"
		    "  fprintf('  %%-*s %%9s %%7s %%9s %%9s %%7s %%9s\\n', %d, "
		    "lawtext{l}, v{:});\nend\n"
		    "fprintf('  phase below 0 is a lag behind the steer\\n');\n",
		    w, oct_rows_head(ds), w, ds->nlaw, w);
	else
		buf_printf(b, "names = {'r_gain', 'r_dB', 'r_phase', 'Ay_gain', "
		    "'Ay_dB', 'Ay_phase'};\n"
		    "units = {'1/s', 'dB', 'deg', 'g/deg', 'dB', 'deg'};\n"
		    "for l = 1:%d\n"
		    "  if %d > 1\n    fprintf('%%s %%s\\n', kindtext{l}, "
		    "lawtext{l});\n  end\n"
		    "  fprintf('%%10s', 'f');\n  fprintf('%%11s', names{:});\n"
		    "  fprintf('\\n%%10s', '[Hz]');\n"
		    "  for c = 1:6\n    fprintf('%%11s', ['[' units{c} ']']);\n"
		    "  end\n  fprintf('\\n');\n"
		    "  for i = 1:numel(f)\n    fprintf('%%10s', fmtnum(f(i)));\n"
		    "    for c = 1:6\n      fprintf('%%11s', fmtnum(tab(i, c, l)));\n"
		    "    end\n    fprintf('\\n');\n  end\nend\n",
		    ds->nlaw, ds->nlaw);
	buf_adds(b, "r_gain = squeeze(tab(:, 1, :)); r_phase = "
	    "squeeze(tab(:, 3, :));\nAy_gain = squeeze(tab(:, 4, :)); "
	    "Ay_phase = squeeze(tab(:, 6, :));\n");
	if (ds->n > 1) {
		oct_compare(b, ds, "r_gain", "r_gain", "1/s");
		oct_compare(b, ds, "r_phase", "r_phase", "deg");
		oct_compare(b, ds, "Ay_gain", "Ay_gain", "g/deg");
		oct_compare(b, ds, "Ay_phase", "Ay_phase", "deg");
	}
	buf_adds(b, "\nif steerlab_plot && numel(f) > 1\n"
	    "  figure;\n  semilogx(f, 20 * log10(r_gain));\n"
	    "  legend(lawtext);\n  xlabel('f [Hz]');\n  ylabel('r/df [dB]');\n"
	    "  title(titletext);\n  grid on;\nend\n");
}

/*
 * A root locus: the poles at each of steerlab's speeds again, as eig()
 * of the same state matrix (the feedback folded in, the lag a third
 * state), wn and zeta from their product and sum, printed as steerlab
 * printed them.  Feed-forward (k, the delay) moves no pole: the script
 * needs only the feedback and the lag of each law.
 */
static void
oct_locus(struct buf *b, const struct dataset *ds)
{
	export_octave_col(b, "uu", ds->col[ds->xcol].v, ds->n);
	buf_printf(b, "%% steerlab's text of a pole: re, or re + im i\n"
	    "poletext = @(p) regexprep(sprintf('%%s %%s %%si', "
	    "fmtnum(real(p)), char(43 + 2 * (imag(p) < 0)), "
	    "fmtnum(abs(imag(p)))), ' [+-] 0i$', '');\n"
	    "re1 = NaN(%zu, %d); im1 = re1; re2 = re1; im2 = re1;\n"
	    "wn = re1; zeta = re1; stable = re1; lag_pole = re1;\n"
	    "fprintf('%%s\\n', titletext);\n"
	    "for l = 1:%d\n"
	    "  if %d > 1\n"
	    "    if l > 1\n      fprintf('\\n');\n    end\n"
	    "    fprintf('%%s %%s:\\n', kindtext{l}, lawtext{l});\n"
	    "  end\n", ds->n, ds->nlaw, ds->nlaw, ds->nlaw);
	buf_adds(b,
	    "  fprintf('%6s %17s %17s %8s %8s %6s\\n', 'u', 'lambda1', "
	    "'lambda2', 'wn', 'zeta', 'stable');\n"
	    "  fprintf('%6s %17s %17s %8s %8s\\n', '[m/s]', '[1/s]', "
	    "'[1/s]', '[rad/s]', '[-]');\n"
	    "  for i = 1:numel(uu)\n"
	    "    u = uu(i);\n"
	    "    A = [-(Cafe + Care) / (M * u), -1 - (a * Cafe - b * Care) / "
	    "(M * u^2);\n"
	    "         -(a * Cafe - b * Care) / I, -(a^2 * Cafe + b^2 * Care) / "
	    "(I * u)];\n"
	    "    Br = [Care / (M * u); -b * Care / I];   % rear steer input\n"
	    "    A = A + Br * [0, kr(l)];                % dr = k df + kr r\n"
	    "    if lag(l) > 0\n"
	    "      A = [A, Br; 0, 0, -1 / lag(l)];      % the lag state\n"
	    "    end\n"
	    "    ev = eig(A);\n"
	    "    if lag(l) > 0\n"
	    "      % the lag's pole is the eigenvalue nearest -1/lag: take it "
	    "out\n"
	    "      [~, il] = min(abs(ev + 1 / lag(l)));\n"
	    "      lag_pole(i, l) = real(ev(il));\n"
	    "      ev(il) = [];\n"
	    "    end\n"
	    "    % steerlab's order: +imaginary first, or the larger real "
	    "pole\n"
	    "    if any(imag(ev) ~= 0)\n"
	    "      ev = real(ev(1)) + [1i; -1i] * abs(imag(ev(1)));\n"
	    "    else\n"
	    "      ev = sort(real(ev), 'descend');\n"
	    "    end\n"
	    "    % s^2 + 2 zeta wn s + wn^2 = (s - ev(1)) (s - ev(2)), where "
	    "the product > 0\n"
	    "    pr = real(ev(1) * ev(2));\n"
	    "    if pr > 0\n"
	    "      wn(i, l) = sqrt(pr);\n"
	    "      zeta(i, l) = -real(ev(1) + ev(2)) / (2 * wn(i, l));\n"
	    "    end\n"
	    "    stable(i, l) = all(real(ev) < 0);\n"
	    "    re1(i, l) = real(ev(1)); im1(i, l) = imag(ev(1));\n"
	    "    re2(i, l) = real(ev(2)); im2(i, l) = imag(ev(2));\n"
	    "    yesno = {'no', 'yes'};\n"
	    "    fprintf('%6s %17s %17s %8s %8s %6s\\n', fmtnum(u), "
	    "poletext(ev(1)), poletext(ev(2)), fmtnum(wn(i, l)), "
	    "fmtnum(zeta(i, l)), yesno{stable(i, l) + 1});\n"
	    "  end\n"
	    "  if lag(l) > 0\n"
	    "    fprintf('the lag''s pole: %s 1/s at every speed\\n', "
	    "fmtnum(lag_pole(1, l)));\n"
	    "  end\n"
	    "end\n");
	oct_compare(b, ds, "re1", "re1", "1/s");
	oct_compare(b, ds, "im1", "im1", "1/s");
	oct_compare(b, ds, "re2", "re2", "1/s");
	oct_compare(b, ds, "im2", "im2", "1/s");
	oct_compare(b, ds, "wn", "wn", "rad/s");
	oct_compare(b, ds, "zeta", "zeta", "-");
	oct_compare(b, ds, "stable", "stable", "-");
	oct_compare(b, ds, "lag_pole", "lag_pole", "1/s");
	buf_printf(b, "\nif steerlab_plot\n  figure;\n"
	    "  %% both branches of each law, one line\n"
	    "  plot([re1; NaN(1, %d); re2], [im1; NaN(1, %d); im2], '.-');\n"
	    "  legend(lawtext);\n  xlabel('Re [1/s]');\n  ylabel('Im [1/s]');\n"
	    "  title(titletext);\n  grid on;\nend\n", ds->nlaw, ds->nlaw);
}

/*
 * The script for a step, sweep, test or frequency response dataset, or
 * a root locus.
 */
int
export_octave_model(struct buf *b, const struct dataset *ds, char **cause)
{
	/* The poles are the linear model's whatever the tyre: no refusal. */
	if (ds->kind == DATASET_LOCUS) {
		oct_head(b, ds, "a root locus");
		oct_locus(b, ds);
		return (0);
	}
	if (ds->tyre.kind == TYRE_FIALA) {
		xasprintf(cause, "no Octave script for a result on the fiala "
		    "tyre, whose steady state Octave's linear models do not "
		    "give (export csv writes it)");
		return (-1);
	}
	switch (ds->kind) {
	case DATASET_STEP:
		oct_head(b, ds, "a step response");
		oct_step(b, ds);
		return (0);
	case DATASET_SWEEP:
		oct_head(b, ds, "a sweep of the readouts");
		oct_sweep(b, ds);
		return (0);
	case DATASET_TEST:
		oct_head(b, ds, "a virtual test");
		oct_test(b, ds);
		return (0);
	case DATASET_FREQ:
		oct_head(b, ds, "a frequency response");
		oct_freq(b, ds);
		return (0);
	default:
		xasprintf(cause, "no Octave script for this result");
		return (-1);
	}
}
