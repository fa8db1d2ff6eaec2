/*
 * cmd-car.c -- car: the car seen from above at one instant of the last
 * drive, or in the steady turn of the current state: its body, wheels,
 * the velocity at beta, the slip angles and the tyre side forces.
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
#include "manoeuvre.h"
#include "util.h"

#define CAR_HEIGHT	18	/* default drawing height [rows] */

static enum cmd_retval cmd_car_exec(struct session *, int, char **,
			    struct out *, char **);

const struct cmd_entry cmd_car_entry = {
	.name = "car",
	.alias = NULL,
	.lower = 0,
	.upper = -1,
	.usage = "[T [s]] [--size WxH] [--ascii] [--no-plot] [--title TEXT]",
	.help = "draw the car from above at time T of the last drive, or in "
	    "the steady turn",
	.exec = cmd_car_exec
};

/* Print the numbers drawn, as NAME = VALUE UNIT. */
static void
car_values(struct out *out, const struct drv_car *c)
{
	const struct {
		const char *name;
		double v;
		const char *unit;
	} row[] = {
		{ "df", c->df * MDL_DEG_PER_RAD, "deg" },
		{ "dr", c->dr * MDL_DEG_PER_RAD, "deg" },
		{ "beta", c->beta * MDL_DEG_PER_RAD, "deg" },
		{ "r", c->r * MDL_DEG_PER_RAD, "deg/s" },
		{ "alpha_f", c->ty.af * MDL_DEG_PER_RAD, "deg" },
		{ "alpha_r", c->ty.ar * MDL_DEG_PER_RAD, "deg" },
		{ "Fyf", c->ty.Fyf, "N" },
		{ "Fyr", c->ty.Fyr, "N" },
	};
	char b1[FMT_NUMLEN];
	size_t i;

	for (i = 0; i < sizeof row / sizeof row[0]; i++)
		out_printf(out, "%s = %s %s\n", row[i].name,
		    fmt_num(b1, row[i].v), row[i].unit);
	if (c->sat_f)
		out_printf(out, "front axle at its limit: |alpha_f| >= "
		    "alpha_sl, it slides (Fyf = mu_f Wf)\n");
	if (c->sat_r)
		out_printf(out, "rear axle at its limit: |alpha_r| >= "
		    "alpha_sl, it slides (Fyr = mu_r Wr)\n");
}

/* Draw the car and print its numbers. */
static enum cmd_retval
cmd_car_exec(struct session *s, int argc, char **argv, struct out *out,
    char **cause)
{
	struct calc_opts o;
	struct drv_car c;
	struct plot_grid g;
	struct drv_carscale sc, *scp = NULL;
	struct tyre ty;
	const struct veh_params *v;
	char title[256], what[64], b1[FMT_NUMLEN];
	char b2[FMT_NUMLEN];
	double t, u;
	int w, h;

	if (calc_parse(s, argc, argv, CALC_OPT_PLOT, &o, cause) != 0)
		return (CMD_ERROR);
	if (calc_no_ylim(&o, "the car", cause) != 0)
		goto fail;
	if (o.npos > 2 || (o.npos == 2 && strcmp(o.pos[1], "s") != 0)) {
		xasprintf(cause, "usage: car %s", cmd_car_entry.usage);
		goto fail;
	}
	if (o.npos >= 1) {
		if (calc_number(o.pos[0], &t, "T", cause) != 0)
			goto fail;
		if (s->drive == NULL) {
			xasprintf(cause, "no drive yet: run drive first, or "
			    "give no time for the steady turn");
			goto fail;
		}
		if (drv_car_at(s->drive, t, &c, cause) != 0)
			goto fail;
		v = &s->drive->veh;
		u = s->drive->u;
		/* the drive's scale, so that two instants compare */
		drv_set_scale(s->drive, &sc);
		scp = &sc;
		drv_describe(&s->drive->man, what, sizeof what);
		snprintf(title, sizeof title, "car at t = %s s of the %s, law "
		    "%s, u = %s m/s", fmt_num(b1, t), what,
		    s->drive->run[0].lawname, fmt_num(b2, u));
	} else {
		session_tyre(s, &ty);
		if (drv_car_steady(&s->veh, &ty, &s->law, s->u, s->df, &c,
		    cause) != 0)
			goto fail;
		v = &s->veh;
		u = s->u;
		snprintf(title, sizeof title, "car in the steady turn: law %s, "
		    "u = %s m/s, df = %s deg", o.lawname[0], fmt_num(b1, u),
		    fmt_num(b2, s->df * MDL_DEG_PER_RAD));
	}
	out_printf(out, "%s\n", title);
	drv_law_notes(out, o.npos >= 1 ? &s->drive->run[0].law : &s->law, 1);
	if (!o.noplot) {
		calc_size(&o, out, CAR_HEIGHT, &w, &h);
		if (drv_car_plot(&c, v, u, scp, w, h, o.ascii || out->ascii,
		    o.title, 0, &g, cause) != 0)
			goto fail;
		calc_print_grid(out, &g);
	}
	car_values(out, &c);
	calc_opts_free(&o);
	return (CMD_OK);
fail:
	calc_opts_free(&o);
	return (CMD_ERROR);
}
