/*
 * export-drive.c -- export octave for a drive: a script for GNU Octave
 * (or MATLAB) that drives the manoeuvre again for every law and prints
 * where each car ends up and its peaks as steerlab printed them, then
 * steerlab's own numbers beside its own and the largest differences.
 *
 * On the paper's linear tyre the script builds (7) with the heading and
 * the law's lag as states and runs lsim() of the control package over
 * each piece of time where the inputs keep one form, on a fine grid (a
 * first-order hold, exact for a step or a ramp).  On the Fiala tyre it
 * writes the same nonlinear equations steerlab integrates, each axle's
 * force from its slip angle with the compliance solved by Newton's
 * method, and runs ode45() piece by piece at tight tolerances, each
 * peak found again on a fine grid about the step that holds it.
 *
 * What the script takes from steerlab rather than recomputing: the
 * law's ratio k at this speed and steer (the phase law and zero
 * sideslip are steerlab's definitions) and a steer law's table, which
 * it interpolates with pchip() mirrored to negative angles, as
 * steerlab's odd table is.  A course run, the driver in the loop, is
 * integrated with ode45() on either tyre, the driver's steer a state
 * beside the car's, to the event where the cg is past the course; where
 * a law has a rear delay the loop is a delay equation, integrated a delay
 * at a time with the driver's past steer as a spline of the steps before.
 */

#include "config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "model/model.h"

#include "dataset.h"
#include "export.h"
#include "util.h"

/*
 * The head of the script, the vehicle and the tyre; lsim: the linear
 * tyre's drive, which needs the control package.
 */
static void
drv_vehicle(struct buf *b, const struct dataset *ds, const char *what,
    int lsim)
{
	int fiala = ds->tyre.kind == TYRE_FIALA;

	buf_printf(b, "%% %s: %s,\n%% and printed as steerlab printed it, "
	    "then steerlab's numbers beside these.\n"
	    "%% Run it in GNU Octave%s (or MATLAB%s).\n\n", PACKAGE_STRING,
	    what, lsim ? " with the control package" : "",
	    lsim ? " with the Control System Toolbox" : "");
	buf_printf(b, "if exist('OCTAVE_VERSION', 'builtin')\n%s  more off\n"
	    "end\n", lsim ? "  pkg load control\n" : "");
	export_octave_ending(b);
	buf_printf(b, "\ntitletext = ");
	export_quote(b, ds->title);
	buf_printf(b, ";\n\n");
	export_octave_vehicle(b, &ds->veh);
	export_octave_var(b, "u", ds->u, "forward speed [m/s]");
	if (ds->drive) {
		export_octave_var(b, "df", ds->df, "the manoeuvre's front "
		    "steer [rad]");
		export_octave_var(b, "span", ds->span, "driven from 0 to span "
		    "[s]");
	}
	if (fiala) {
		export_octave_var(b, "mu_f", ds->tyre.mu_f,
		    "front peak friction coefficient [-]");
		export_octave_var(b, "mu_r", ds->tyre.mu_r,
		    "rear peak friction coefficient [-]");
	}
}

/* The head, the vehicle, the tyre and the manoeuvre. */
static void
drv_head(struct buf *b, const struct dataset *ds)
{
	const struct drive_man *m = &ds->man;
	int fiala = ds->tyre.kind == TYRE_FIALA;

	drv_vehicle(b, ds, fiala ? "a drive, driven again with ode45() on "
	    "the Fiala tyre's nonlinear equations" : "a drive, driven again "
	    "with lsim() of the linear model (7)", !fiala);
	buf_printf(b, "\n%% the front steer on a piece of time whose middle is "
	    "tm (tm picks the form\n%% the manoeuvre has there; t1: where "
	    "it ends)\n");
	switch (m->shape) {
	case DRIVE_STEP:
		buf_printf(b, "t1 = 0;   %% a step: df from t = 0 on\n"
		    "dfat = @(t, tm) (tm >= 0) * df * ones(size(t));\n"
		    "wmax = 0;   %% the fastest input [rad/s]\n");
		break;
	case DRIVE_SINE:
	case DRIVE_LANE:
		if (m->shape == DRIVE_SINE) {
			export_octave_var(b, "f", m->f, "the sine's frequency "
			    "[Hz]");
			buf_printf(b, "nper = %d;                     %% periods "
			    "of it\nw = 2 * pi * f; t1 = nper / f;\n", m->n);
		} else {
			export_octave_var(b, "T", m->T, "the lane change: one "
			    "period of a sine [s]");
			buf_printf(b, "w = 2 * pi / T; t1 = T;\n");
		}
		buf_printf(b, "dfat = @(t, tm) (tm >= 0 && tm < t1) * df * "
		    "sin(w * t);\nwmax = w;   %% the fastest input [rad/s]\n");
		break;
	case DRIVE_RAMP:
		export_octave_var(b, "rate", m->rate, "the ramp's steer rate "
		    "[rad/s]");
		buf_printf(b, "t1 = abs(df) / rate;   %% then held at df\n"
		    "dfat = @(t, tm) (tm >= 0 && tm < t1) * sign(df) * rate * "
		    "t + ...\n    (tm >= t1) * df * ones(size(t));\n"
		    "wmax = 0;   %% the fastest input [rad/s]\n");
		break;
	}
}

/* The laws, steerlab's numbers for each, and the script's own arrays. */
static void
drv_laws(struct buf *b, const struct dataset *ds)
{
	double kr[DATASET_MAX_LAWS], dl[DATASET_MAX_LAWS], lg[DATASET_MAX_LAWS];
	double k[DATASET_MAX_LAWS];
	double xt[2 * LAW_TABLE_MAX], yt[2 * LAW_TABLE_MAX], kL;
	const struct law *l;
	const char *why;
	char name[48];
	int j, i, n;

	buf_printf(b, "\n%% the laws: name, yaw-rate feedback kr [rad per "
	    "rad/s], rear delay and lag [s]\nlawtext = {");
	for (j = 0; j < ds->nlaw; j++) {
		l = &ds->laws[j];
		buf_printf(b, "%s", j > 0 ? ", " : "");
		export_quote(b, ds->lawnames[j]);
		kr[j] = l->kr;
		dl[j] = l->delay;
		lg[j] = l->lag;
		k[j] = NAN;
		if ((law_entry_of(l->kind)->flags & LAW_F_STEER) == 0 &&
		    law_ratio(l, &ds->veh, ds->u, ds->df, &k[j], &kL, &why) != 0)
			k[j] = NAN;
	}
	buf_printf(b, "};\n");
	export_octave_col(b, "kr", kr, (size_t)ds->nlaw);
	export_octave_col(b, "delay", dl, (size_t)ds->nlaw);
	export_octave_col(b, "lag", lg, (size_t)ds->nlaw);
	buf_printf(b, "%% each law's ratio k = dr/df at this u and df, from "
	    "steerlab; NaN: the rear\n%% angle against the front is the "
	    "law's table, odd in df, held beyond its end\n");
	export_octave_col(b, "klaw", k, (size_t)ds->nlaw);
	buf_printf(b, "steertab = cell(1, %d);\n", ds->nlaw);
	for (j = 0; j < ds->nlaw; j++) {
		l = &ds->laws[j];
		if ((law_entry_of(l->kind)->flags & LAW_F_STEER) == 0)
			continue;
		/* mirrored: x from -x[n-1] to x[n-1], y odd */
		for (n = 0, i = l->n - 1; i > 0; i--, n++) {
			xt[n] = -l->x[i];
			yt[n] = -l->y[i];
		}
		for (i = 0; i < l->n; i++, n++) {
			xt[n] = l->x[i];
			yt[n] = l->y[i];
		}
		snprintf(name, sizeof name, "steertab{%d}", j + 1);
		buf_printf(b, "%s = struct('x', [], 'y', []);\n", name);
		snprintf(name, sizeof name, "steertab{%d}.x", j + 1);
		export_octave_col(b, name, xt, (size_t)n);
		snprintf(name, sizeof name, "steertab{%d}.y", j + 1);
		export_octave_col(b, name, yt, (size_t)n);
	}
}

/* Steerlab's end point and peaks of a drive, a row per law. */
static void
drv_met(struct buf *b, const struct dataset *ds)
{
	double m[6];
	char name[48];
	int j;

	buf_printf(b, "\n%% steerlab's numbers, a row per law: x_end, y_end "
	    "[m], psi_end [rad],\n%% beta_peak [rad], r_peak [rad/s], "
	    "Ay_peak [m/s^2]\nsteerlab_met = zeros(%d, 6);\n", ds->nlaw);
	for (j = 0; j < ds->nlaw; j++) {
		m[0] = ds->met[j].x_end;
		m[1] = ds->met[j].y_end;
		m[2] = ds->met[j].psi_end;
		m[3] = ds->met[j].beta_peak;
		m[4] = ds->met[j].r_peak;
		m[5] = ds->met[j].Ay_peak;
		snprintf(name, sizeof name, "steerlab_met(%d, :)", j + 1);
		buf_printf(b, "%s = [%.17g, %.17g, %.17g, %.17g, %.17g, "
		    "%.17g];\n", name, m[0], m[1], m[2], m[3], m[4], m[5]);
	}
}

/*
 * One law's rear input on a piece, before its lag: gat(t, tm), the
 * ratio times the delayed front steer, or the table at it.
 */
static const char drv_rear[] =
    "  dl = delay(l);\n"
    "  if isnan(klaw(l))\n"
    "    pp = pchip(steertab{l}.x, steertab{l}.y);\n"
    "    xe = steertab{l}.x(end);\n"
    "    gat = @(t, tm) ppval(pp, max(min(dfat(t - dl, tm - dl), xe), "
    "-xe));\n"
    "  else\n"
    "    gat = @(t, tm) klaw(l) * dfat(t - dl, tm - dl);\n"
    "  end\n"
    "  % the pieces: where the front or the delayed rear input changes "
    "form\n"
    "  knots = unique([0, t1, dl, t1 + dl, span]);\n"
    "  knots = knots(knots >= 0 & knots <= span);\n";

/* The vertex of the parabola through three samples, for a peak between them. */
static const char drv_vertex[] =
    "% a peak between samples: the vertex of the parabola through the "
    "largest\n% |y| and its neighbours\n"
    "parab = @(y0, y1, y2) abs(y1 - (y2 - y0).^2 ./ (8 * (y2 - 2 * y1 + "
    "y0)));\n";

/* The linear tyre: lsim() of (7) with the heading and the lag as states. */
static void
drv_linear(struct buf *b, const struct dataset *ds)
{
	buf_printf(b, "\nCafe = Caf / (1 + Caf * Cf);   %% (6a)\n"
	    "Care = Car / (1 + Car * Cr);   %% (6b)\n");
	buf_adds(b, drv_vertex);
	buf_printf(b, "met = zeros(%d, 6);\nfor l = 1:%d\n", ds->nlaw,
	    ds->nlaw);
	buf_adds(b,
	    "  % (7), the heading psi' = r, and dr = q + kr r with the lag's\n"
	    "  % state q' = (g - q) / lag (without a lag, dr = g + kr r)\n"
	    "  A = [-(Cafe + Care) / (M * u), -1 - (a * Cafe - b * Care) / "
	    "(M * u^2);\n"
	    "       -(a * Cafe - b * Care) / I, -(a^2 * Cafe + b^2 * Care) / "
	    "(I * u)];\n"
	    "  Bf = [Cafe / (M * u); a * Cafe / I];\n"
	    "  Br = [Care / (M * u); -b * Care / I];\n"
	    "  A = [A + Br * [0, kr(l)], [0; 0]; 0, 1, 0];\n"
	    "  if lag(l) > 0\n"
	    "    A = [A, [Br; 0]; 0, 0, 0, -1 / lag(l)];\n"
	    "    B = [Bf, [0; 0]; 0, 0; 0, 1 / lag(l)];\n"
	    "  else\n"
	    "    B = [Bf, Br; 0, 0];\n"
	    "  end\n"
	    "  n = size(A, 1);\n"
	    "  % outputs beta, r, Ay = u (beta' + r) and psi\n"
	    "  C = [eye(2), zeros(2, n - 2); u * A(1, :) + [0, u, zeros(1, "
	    "n - 2)];\n"
	    "       0, 0, 1, zeros(1, n - 3)];\n"
	    "  D = [zeros(2, 2); u * B(1, :); 0, 0];\n"
	    "  sys = ss(A, B, C, D);\n");
	buf_adds(b, drv_rear);
	buf_adds(b,
	    "  % a fine grid: a first-order hold is exact for a step or a "
	    "ramp, and\n"
	    "  % within (h w)^2 / 12 of a sine; at most 4e5 steps\n"
	    "  h = max(min(1e-4, 2e-4 / wmax), span / 4e5);\n"
	    "  x0 = zeros(n, 1); pk = zeros(3, 1); xy = [0, 0];\n"
	    "  for p = 1:numel(knots) - 1\n"
	    "    ta = knots(p); tb = knots(p + 1); tm = (ta + tb) / 2;\n"
	    "    m = max(4, 2 * ceil((tb - ta) / (2 * h)));\n"
	    "    tt = linspace(ta, tb, m + 1)';\n"
	    "    [y, ~, x] = lsim(sys, [dfat(tt, tm), gat(tt, tm)], tt, x0);\n"
	    "    x0 = x(end, :)';\n"
	    "    Y = y(:, 1:3)';\n"
	    "    pk = max(pk, max(abs(Y), [], 2));\n"
	    "    % at each sample above both neighbours, two further from "
	    "the piece's ends,\n"
	    "    % where the second differences about it agree (no corner "
	    "of a table)\n"
	    "    Ya = abs(Y); d2 = diff(Ya, 2, 2);\n"
	    "    i = find(Ya(:, 3:end - 2) >= Ya(:, 2:end - 3) & Ya(:, 3:end - "
	    "2) >= Ya(:, 4:end - 1) & ...\n"
	    "        abs(d2(:, 1:end - 2) - d2(:, 3:end)) <= 0.5 * abs(d2(:, "
	    "2:end - 1)));\n"
	    "    [row, col] = ind2sub([3, m - 3], i);\n"
	    "    for q = 1:numel(row)\n"
	    "      c = col(q) + 2;\n"
	    "      pk(row(q)) = max(pk(row(q)), parab(Y(row(q), c - 1), "
	    "Y(row(q), c), Y(row(q), c + 1)));\n"
	    "    end\n"
	    "    % the path, x' = u cos(psi + beta), y' = u sin(psi + beta), "
	    "by Simpson's rule\n"
	    "    th = y(:, 4) + y(:, 1);\n"
	    "    sw = [1; repmat([4; 2], m / 2 - 1, 1); 4; 1] * (tb - ta) / "
	    "(3 * m);\n"
	    "    xy = xy + u * sw' * [cos(th), sin(th)];\n"
	    "  end\n"
	    "  met(l, :) = [xy, x0(3), pk'];\n"
	    "end\n");
}

/*
 * The Fiala tyre: each axle's force at its slip angle, the slip angle
 * from the compliance equation.
 */
static void
drv_fiala_forces(struct buf *b, const struct dataset *ds)
{
	const struct veh_params *v = &ds->veh;

	buf_adds(b,
	    "\n% the axles, front row and rear row: stiffness, static load "
	    "Wf = M g b / L,\n"
	    "% Wr = M g a / L, peak friction, compliance\n"
	    "Cv = [Caf; Car]; W = [M * g * b / L; M * g * a / L];\n"
	    "muv = [mu_f; mu_r]; Cc = [Cf; Cr];\n"
	    "asl = 3 * muv .* W ./ Cv;   % the slip angle where the axle "
	    "slides\n"
	    "% Fiala's force in the slip angle al:\n"
	    "% -C al + C^2 al |al| / (3 mu W) - C^3 al^3 / (27 mu^2 W^2), "
	    "then -mu W sgn(al)\n"
	    "fiala = @(al) (abs(al) < asl) .* (-Cv .* al + Cv.^2 .* al .* "
	    "abs(al) ./ (3 * muv .* W) ...\n"
	    "    - Cv.^3 .* al.^3 ./ (27 * muv.^2 .* W.^2)) - (abs(al) >= "
	    "asl) .* muv .* W .* sign(al);\n");
	if (v->Cf == 0 && v->Cr == 0)
		buf_adds(b, "% no compliance: the slip angle is the direction "
		    "of the axle less its steer\nslip = @(x) x;\n");
	else
		buf_adds(b,
		    "% with compliance, al = x + C_f Fy(al) (C_r at the "
		    "rear): |al| = s - Cc F(|al|),\n"
		    "% s = |x|, F the force's size, by Newton's method from "
		    "the linear tyre's\n"
		    "% root, which lies below it (F is concave, so the "
		    "steps rise to the root);\n"
		    "% the axle slides where s >= asl + Cc mu W\n"
		    "fsz = @(aa) Cv .* aa - Cv.^2 .* aa.^2 ./ (3 * muv .* W) + "
		    "Cv.^3 .* aa.^3 ./ (27 * muv.^2 .* W.^2);\n"
		    "nstep = @(aa, s) min(aa - (aa - s + Cc .* fsz(aa)) ./ "
		    "(1 + Cc .* Cv .* (1 - aa ./ asl).^2), asl);\n"
		    "solve = @(s) s ./ (1 + Cc .* Cv);\n"
		    "for it = 1:10\n  solve = @(s) nstep(solve(s), s);\nend\n"
		    "slides = @(s) s >= asl + Cc .* muv .* W;\n"
		    "slip = @(x) sign(x) .* (slides(abs(x)) .* (abs(x) - Cc "
		    ".* muv .* W) + ...\n"
		    "    ~slides(abs(x)) .* solve(abs(x)));\n");
	buf_adds(b,
	    "% the state: beta, r, psi, x, y and the lag's output q; the "
	    "forces for rear\n% steer dr, and the derivative for front steer "
	    "dfv and rear input gv\n"
	    "forces = @(X, dfv, dr) fiala(slip([X(1, :) + a * X(2, :) / u - "
	    "dfv; X(1, :) - b * X(2, :) / u - dr]));\n");
}

/* The Fiala tyre: ode45() of the car, piece by piece. */
static void
drv_fiala(struct buf *b, const struct dataset *ds)
{
	drv_fiala_forces(b, ds);
	buf_printf(b, "opts = odeset('RelTol', 1e-10, 'AbsTol', 1e-12);\n"
	    "met = zeros(%d, 6);\nfor l = 1:%d\n", ds->nlaw, ds->nlaw);
	buf_adds(b, drv_rear);
	buf_adds(b,
	    "  rearof = @(X, gv) (lag(l) > 0) * X(6, :) + (lag(l) == 0) * gv "
	    "+ kr(l) * X(2, :);\n"
	    "  dX = @(X, F, gv) [(F(1, :) + F(2, :)) / (M * u) - X(2, :);\n"
	    "      (a * F(1, :) - b * F(2, :)) / I; X(2, :);\n"
	    "      u * cos(X(3, :) + X(1, :)); u * sin(X(3, :) + X(1, :));\n"
	    "      (lag(l) > 0) * (gv - X(6, :)) / max(lag(l), eps)];\n"
	    "  % beta, r and Ay = (Fyf + Fyr) / M of states X at times t\n"
	    "  outs = @(t, X, tm, gv) [X(1:2, :); sum(forces(X, dfat(t, tm), "
	    "rearof(X, gv)), 1) / M];\n"
	    "  x0 = zeros(6, 1); pk = zeros(3, 1);\n"
	    "  for p = 1:numel(knots) - 1\n"
	    "    ta = knots(p); tb = knots(p + 1); tm = (ta + tb) / 2;\n"
	    "    rhs = @(t, X, gv) dX(X, forces(X, dfat(t, tm), rearof(X, gv)), "
	    "gv);\n"
	    "    f = @(t, X) rhs(t, X, gat(t, tm));\n"
	    "    sol = ode45(f, [ta, tb], x0, opts);\n"
	    "    ts = sol.x; Xs = sol.y;\n"
	    "    x0 = Xs(:, end);\n"
	    "    Y = outs(ts, Xs, tm, gat(ts, tm));\n"
	    "    pk = max(pk, max(abs(Y), [], 2));\n"
	    "    % each step point above both neighbours and near the top: "
	    "the two steps\n"
	    "    % about it driven again on a grid of 1000, within (w h / "
	    "2000)^2 of the peak\n"
	    "    ns = numel(ts);\n"
	    "    for row = 1:3\n"
	    "      ya = abs(Y(row, :));\n"
	    "      for c = find(ya > [0, ya(1:end - 1)] & ya >= [ya(2:end), 0] "
	    "& ya >= (1 - 1e-3) * pk(row))\n"
	    "        c0 = max(c - 1, 1); c1 = min(c + 1, ns);\n"
	    "        tf = linspace(ts(c0), ts(c1), 1001);\n"
	    "        [~, Xf] = ode45(f, tf, Xs(:, c0), opts);\n"
	    "        Xf = Xf';\n"
	    "        yf = outs(tf, Xf, tm, gat(tf, tm));\n"
	    "        pk(row) = max(pk(row), max(abs(yf(row, :))));\n"
	    "      end\n"
	    "    end\n"
	    "  end\n"
	    "  met(l, :) = [x0(4), x0(5), x0(3), pk'];\n"
	    "end\n");
}

/*
 * Print the first six columns of met, law by law, as steerlab prints
 * them: names, units and scale say what and in what unit.
 */
static void
drv_print_met(struct buf *b, int nlaw)
{
	buf_printf(b,
	    "fprintf('%%s\\n', titletext);\n"
	    "for l = 1:%d\n"
	    "  for c = 1:6\n"
	    "    nm = names{c};\n"
	    "    if l > 1\n"
	    "      nm = [nm, '.', regexprep(lawtext{l}, '[ ,]', '_')];\n"
	    "    end\n"
	    "    fprintf('%%s = %%s %%s\\n', nm, fmtnum(met(l, c) * "
	    "scale(c)), units{c});\n"
	    "  end\n"
	    "end\n", nlaw);
}

/* Print the numbers as steerlab did, then beside steerlab's. */
static void
drv_print(struct buf *b, const struct dataset *ds)
{
	buf_adds(b, export_octave_fmt);
	buf_adds(b,
	    "names = {'x_end', 'y_end', 'psi_end', 'beta_peak', 'r_peak', "
	    "'Ay_peak'};\n"
	    "units = {'m', 'm', 'deg', 'deg', 'deg/s', 'g'};\n"
	    "scale = [1, 1, 180 / pi, 180 / pi, 180 / pi, 1 / g];\n");
	drv_print_met(b, ds->nlaw);
	buf_printf(b,
	    "%% steerlab's peaks and these, and the largest differences: the "
	    "peaks' relative\n%% to each peak, the end point's in metres and "
	    "degrees\n"
	    "rel = 0; dxy = 0; dpsi = 0;\n"
	    "for l = 1:%d\n"
	    "  for c = 1:6\n"
	    "    s = steerlab_met(l, c) * scale(c); o = met(l, c) * scale(c);\n"
	    "    if c >= 4\n"
	    "      d = abs(s - o) / max(abs(s), realmin);\n"
	    "      rel = max(rel, d);\n"
	    "      fprintf('steerlab %%s = %%.10g %%s, law %%s; here %%.10g: "
	    "%%.2g of the peak\\n', names{c}, s, units{c}, lawtext{l}, o, d);\n"
	    "    elseif c == 3\n"
	    "      dpsi = max(dpsi, abs(s - o));\n"
	    "    else\n"
	    "      dxy = max(dxy, abs(s - o));\n"
	    "    end\n"
	    "  end\n"
	    "end\n"
	    "fprintf('largest difference in the peaks, relative: %%.3g "
	    "-\\n', rel);\n"
	    "fprintf('largest difference in x_end, y_end: %%.3g m\\n', dxy);\n"
	    "fprintf('largest difference in psi_end: %%.3g deg\\n', dpsi);\n",
	    ds->nlaw);
}

/* The columns as vectors, y.zs as y_zs, for the figure and the user. */
static void
drv_samples(struct buf *b, const struct dataset *ds)
{
	const struct dataset_panel *pp;
	char var[96], *q;
	size_t j;
	int k, p;

	buf_printf(b, "\n%% steerlab's samples, a vector a column\n");
	for (j = 0; j < ds->ncol; j++) {
		snprintf(var, sizeof var, "%s", ds->col[j].name);
		for (q = var; *q != '\0'; q++)
			if (!(*q >= 'a' && *q <= 'z') && !(*q >= 'A' &&
			    *q <= 'Z') && !(*q >= '0' && *q <= '9'))
				*q = '_';
		buf_printf(b, "%% %s [%s]\n", ds->col[j].name, ds->col[j].unit);
		export_octave_col(b, var, ds->col[j].v, ds->n);
	}
	buf_printf(b, "\nif steerlab_plot\n  figure;\n  hold on;\n");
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

/* ------------------------------------------------------------- a course */

/* The course, the driver and the reference line y_ref(x). */
static void
crs_head(struct buf *b, const struct dataset *ds)
{
	const struct course *c = &ds->crs;
	double x0[COURSE_LANES], x1[COURSE_LANES], yr[COURSE_LANES];
	double G[DATASET_MAX_LAWS];
	int i, j;

	for (i = 0; i < COURSE_LANES; i++) {
		x0[i] = c->lane[i].x0;
		x1[i] = c->lane[i].x1;
		yr[i] = c->lane[i].yref;
	}
	for (j = 0; j < ds->nlaw; j++)
		G[j] = ds->cmet[j].G;
	buf_printf(b, "\n%% the course: its lanes' spans [m] and the reference "
	    "line's level in each [m];\n%% across each gap the line blends by "
	    "(1 - cos(pi s)) / 2 from E before it to E after\n");
	export_octave_col(b, "lanex0", x0, COURSE_LANES);
	export_octave_col(b, "lanex1", x1, COURSE_LANES);
	export_octave_col(b, "laney", yr, COURSE_LANES);
	export_octave_var(b, "E", c->E, "the blends' overhang into the "
	    "lanes [m]");
	export_octave_var(b, "clen", c->length, "the course's length [m]");
	export_octave_var(b, "xrun", COURSE_RUN, "run-in before it, run-out "
	    "after it [m]");
	buf_printf(b, "%% the driver: preview time and lag, each law's gain "
	    "(steerlab's: the circle\n%% through the preview point unless "
	    "given), the steer's lock\n");
	export_octave_var(b, "Tp", ds->drv.Tp, "preview time [s]");
	export_octave_var(b, "Td", ds->drv.Td, "the driver's lag [s]");
	export_octave_col(b, "Gd", G, (size_t)ds->nlaw);
	export_octave_var(b, "dfmax", MDL_DF_MAX, "the front steer's lock "
	    "[rad]");
	buf_printf(b, "yref = @(x) laney(1)");
	for (i = 1; i < COURSE_LANES; i++)
		buf_printf(b, " ...\n    + (laney(%d) - laney(%d)) * (1 - cos(pi "
		    "* min(max((x - lanex1(%d) + E) / (lanex0(%d) - lanex1(%d) "
		    "+ 2 * E), 0), 1))) / 2", i + 1, i, i, i + 1, i);
	buf_printf(b, ";\nxe = clen + xrun;   %% the run ends here\n"
	    "tmax = 3 * (clen + 2 * xrun) / u;   %% or then, if it never gets "
	    "there\n");
}

/* Steerlab's figures of a course run, a row per law. */
static void
crs_laws(struct buf *b, const struct dataset *ds)
{
	const struct driver_metrics *m;
	char name[48];
	int j;

	buf_printf(b, "\n%% steerlab's figures, a row per law: dev_max [m], "
	    "df_peak, dr_peak, beta_peak [rad],\n%% r_peak [rad/s], Ay_peak "
	    "[m/s^2], and when the run ended, t_end [s]\n"
	    "steerlab_met = zeros(%d, 7);\n", ds->nlaw);
	for (j = 0; j < ds->nlaw; j++) {
		m = &ds->cmet[j];
		snprintf(name, sizeof name, "steerlab_met(%d, :)", j + 1);
		buf_printf(b, "%s = [%.17g, %.17g, %.17g, %.17g, %.17g, %.17g, "
		    "%.17g];\n", name, m->dev_max, m->df_peak, m->dr_peak,
		    m->beta_peak, m->r_peak, m->Ay_peak, m->t_end);
	}
}

/*
 * The closed loop: the car's state, its rear lag's q and the driver's df
 * (T_d df' = G e_p - df, the demand within the lock, e_p the preview
 * error), integrated with ode45() to the event x = xe; each peak over
 * the run refined as a drive's, the deviation |y - y_ref(x)| over the
 * course alone (0 <= x <= clen) with its values where x crosses the
 * ends.
 */
static void
crs_run(struct buf *b, const struct dataset *ds)
{
	if (ds->tyre.kind == TYRE_FIALA)
		drv_fiala_forces(b, ds);
	else
		buf_adds(b,
		    "\n% the linear tyre, (2) with compliance: Fy = -C' x, x "
		    "the direction of the axle\n% less its steer, C' of (6)\n"
		    "Cev = [Caf / (1 + Caf * Cf); Car / (1 + Car * Cr)];\n"
		    "forces = @(X, dfv, dr) -Cev .* [X(1, :) + a * X(2, :) / u - "
		    "dfv; X(1, :) - b * X(2, :) / u - dr];\n");
	buf_printf(b, "opts = odeset('RelTol', 1e-10, 'AbsTol', 1e-12);\n"
	    "oev = odeset(opts, 'Events', @(t, X) deal(X(4) - xe, 1, 1));\n"
	    "met = zeros(%d, 7);\nsp = u * Tp;   %% the preview distance\n"
	    "for l = 1:%d\n", ds->nlaw, ds->nlaw);
	buf_adds(b,
	    "  if isnan(klaw(l))\n"
	    "    pp = pchip(steertab{l}.x, steertab{l}.y);\n"
	    "    xe1 = steertab{l}.x(end);\n"
	    "    gof = @(d) ppval(pp, max(min(d, xe1), -xe1));\n"
	    "  else\n"
	    "    gof = @(d) klaw(l) * d;\n"
	    "  end\n"
	    "  G = Gd(l);\n"
	    "  % D: the front steer the rear follows, the driver's df or, with a "
	    "delay, its past\n"
	    "  rearof = @(X, D) (lag(l) > 0) * X(6, :) + (lag(l) == 0) * gof(D) "
	    "+ kr(l) * X(2, :);\n"
	    "  ep = @(X) yref(X(4, :) + sp * cos(X(3, :))) - (X(5, :) + sp * "
	    "sin(X(3, :)));\n"
	    "  dX = @(X, F, D) [(F(1, :) + F(2, :)) / (M * u) - X(2, :);\n"
	    "      (a * F(1, :) - b * F(2, :)) / I; X(2, :);\n"
	    "      u * cos(X(3, :) + X(1, :)); u * sin(X(3, :) + X(1, :));\n"
	    "      (lag(l) > 0) * (gof(D) - X(6, :)) / max(lag(l), eps);\n"
	    "      (max(-dfmax, min(dfmax, G * ep(X))) - X(7, :)) / Td];\n"
	    "  fD = @(t, X, Dt) dX(X, forces(X, X(7, :), rearof(X, Dt(t, X))), "
	    "Dt(t, X));\n"
	    "  % Octave warns when an event ends the run, as it should here\n"
	    "  ws = warning('off', 'integrate_adaptive:unexpected_termination');\n"
	    "  X0 = [0; 0; 0; -xrun; 0; 0; 0];\n"
	    "  if delay(l) == 0\n"
	    "    Dt = @(t, X) X(7, :);\n"
	    "    sol = ode45(@(t, X) fD(t, X, Dt), [0, tmax], X0, oev);\n"
	    "    ts = sol.x; Xs = sol.y;\n"
	    "  else\n"
	    "    % a delay equation, solved a delay at a time: df before t = 0 "
	    "is 0, and\n"
	    "    % df(t - delay) is a spline of the step before, sampled every "
	    "1 ms\n"
	    "    dpast = @(pp, t0, d) @(t, X) (t > d) .* ppval(pp, max(t - d, "
	    "t0));\n"
	    "    ts = 0; Xs = X0; Dt = @(t, X) zeros(size(t)); t0 = 0;\n"
	    "    while t0 < tmax\n"
	    "      t1 = min(t0 + delay(l), tmax);\n"
	    "      tg = linspace(t0, t1, ceil((t1 - t0) / 1e-3) + 1);\n"
	    "      [tt, XX, te] = ode45(@(t, X) fD(t, X, Dt), tg, Xs(:, end), "
	    "oev);\n"
	    "      ts = [ts, tt(2:end)']; Xs = [Xs, XX(2:end, :)'];\n"
	    "      if ~isempty(te)\n"
	    "        break;\n"
	    "      end\n"
	    "      % the next step reads this one's df: a spline of it alone\n"
	    "      k0 = find(ts >= t0 - 2e-3, 1);\n"
	    "      Dt = dpast(spline(ts(k0:end), Xs(7, k0:end)), ts(k0), "
	    "delay(l));\n"
	    "      t0 = t1;\n"
	    "    end\n"
	    "    Dt = dpast(spline(ts, Xs(7, :)), 0, delay(l));\n"
	    "  end\n"
	    "  warning(ws);\n"
	    "  f = @(t, X) fD(t, X, Dt);\n"
	    "  % the figures of states X at times t: |df|, |dr|, |beta|, |r|, "
	    "|Ay|, and the\n"
	    "  % deviation from the reference line, -Inf off the course\n"
	    "  figs = @(t, X) [abs(X(7, :)); abs(rearof(X, Dt(t, X))); "
	    "abs(X(1:2, :));\n"
	    "      abs(sum(forces(X, X(7, :), rearof(X, Dt(t, X))), 1)) / M];\n"
	    "  dev = @(X) abs(X(5, :) - yref(X(4, :)));\n"
	    "  onc = @(X) X(4, :) >= 0 & X(4, :) <= clen;\n"
	    "  ns = numel(ts);\n"
	    "  Y = [figs(ts, Xs); dev(Xs)];\n"
	    "  Y(6, ~onc(Xs)) = -Inf;\n"
	    "  pk = max(Y, [], 2);\n"
	    "  for row = 1:6\n"
	    "    ya = Y(row, :);\n"
	    "    % near the top, or where the cg crosses an end of the course\n"
	    "    cand = find(ya > [-Inf, ya(1:end - 1)] & ya >= [ya(2:end), "
	    "-Inf] & ...\n"
	    "        ya >= (1 - 1e-3) * pk(row) & ya > 0);\n"
	    "    if row == 6\n"
	    "      xs = Xs(4, :);\n"
	    "      cand = [cand, find((xs(1:end - 1) < 0 & xs(2:end) >= 0) | "
	    "...\n"
	    "          (xs(1:end - 1) <= clen & xs(2:end) > clen))];\n"
	    "    end\n"
	    "    for c = cand\n"
	    "      c0 = max(c - 1, 1); c1 = min(c + 1, ns);\n"
	    "      tf = linspace(ts(c0), ts(c1), 1001);\n"
	    "      [~, Xf] = ode45(f, tf, Xs(:, c0), opts);\n"
	    "      Xf = Xf';\n"
	    "      if row < 6\n"
	    "        yf = figs(tf, Xf); yf = yf(row, :);\n"
	    "      else\n"
	    "        yf = dev(Xf); yf(~onc(Xf)) = -Inf;\n"
	    "        % at an end of the course: the deviation there, "
	    "interpolated in x\n"
	    "        xf = Xf(4, :); dv = abs(Xf(5, :) - yref(xf));\n"
	    "        for xb = [0, clen]\n"
	    "          k = find(xf(1:end - 1) < xb & xf(2:end) >= xb, 1);\n"
	    "          if ~isempty(k)\n"
	    "            pk(6) = max(pk(6), interp1(xf(k:k + 1), dv(k:k + 1), "
	    "xb));\n"
	    "          end\n"
	    "        end\n"
	    "      end\n"
	    "      pk(row) = max(pk(row), max(yf));\n"
	    "    end\n"
	    "  end\n"
	    "  met(l, :) = [pk(6), pk(1:5)', ts(end)];\n"
	    "end\n");
}

/* Print the figures as steerlab did, then beside steerlab's. */
static void
crs_print(struct buf *b, const struct dataset *ds)
{
	buf_adds(b, export_octave_fmt);
	buf_adds(b,
	    "names = {'dev_max', 'df_peak', 'dr_peak', 'beta_peak', 'r_peak', "
	    "'Ay_peak', 't_end'};\n"
	    "units = {'m', 'deg', 'deg', 'deg', 'deg/s', 'g', 's'};\n"
	    "scale = [1, 180 / pi, 180 / pi, 180 / pi, 180 / pi, 1 / g, 1];\n");
	drv_print_met(b, ds->nlaw);
	buf_printf(b,
	    "%% steerlab's figures and these, and the largest differences: "
	    "the peaks' relative\n%% to each peak, the time the run ended in "
	    "seconds\n"
	    "rel = 0; dt_end = 0;\n"
	    "for l = 1:%d\n"
	    "  for c = 1:7\n"
	    "    s = steerlab_met(l, c) * scale(c); o = met(l, c) * scale(c);\n"
	    "    if c < 7\n"
	    "      d = abs(s - o) / max(abs(s), realmin);\n"
	    "      rel = max(rel, d);\n"
	    "      fprintf('steerlab %%s = %%.10g %%s, law %%s; here %%.10g: "
	    "%%.2g of the peak\\n', names{c}, s, units{c}, lawtext{l}, o, d);\n"
	    "    else\n"
	    "      dt_end = max(dt_end, abs(s - o));\n"
	    "    end\n"
	    "  end\n"
	    "end\n"
	    "fprintf('largest difference in the peaks, relative: %%.3g "
	    "-\\n', rel);\n"
	    "fprintf('largest difference in t_end: %%.3g s\\n', dt_end);\n",
	    ds->nlaw);
}

/* The script of a drive: see the top of the file. */
void
export_octave_drive(struct buf *b, const struct dataset *ds)
{
	int j, cars;

	for (cars = 0, j = 0; j < ds->nlaw; j++)
		cars |= ds->cars[j];
	if (ds->course) {
		drv_vehicle(b, ds, "a course run, driven again with ode45() "
		    "with the driver in the loop", 0);
		drv_laws(b, ds);
		crs_head(b, ds);
		crs_laws(b, ds);
		crs_run(b, ds);
		crs_print(b, ds);
		drv_samples(b, ds);
		return;
	}
	/* A pinned car's drive is not driven again: its samples only. */
	if (cars) {
		buf_printf(b, "%% %s: a drive against a pinned car, the "
		    "samples as vectors, the paths drawn.\n%% Run it in GNU "
		    "Octave or MATLAB.\n", PACKAGE_STRING);
		export_octave_ending(b);
		buf_printf(b, "titletext = ");
		export_quote(b, ds->title);
		buf_printf(b, ";\nfprintf('%%s\\n', titletext);\n");
		drv_samples(b, ds);
		return;
	}
	drv_head(b, ds);
	drv_laws(b, ds);
	drv_met(b, ds);
	if (ds->tyre.kind == TYRE_FIALA)
		drv_fiala(b, ds);
	else
		drv_linear(b, ds);
	drv_print(b, ds);
	drv_samples(b, ds);
}
