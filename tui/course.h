/*
 * course.h -- the ISO 3888 courses as the faces of steerlab use them: a
 * drive of the course by the preview driver for several laws, kept with
 * the state it was computed at, its figures as NAME = VALUE lines, the
 * path plot with the cones, and the fastest clean speed.
 *
 * drive iso3888-1|iso3888-2, the car view's course and export all go
 * through these, so they show the same numbers the same way.
 */

#ifndef STEERLAB_COURSE_H
#define STEERLAB_COURSE_H

#include <stddef.h>

#include "model/model.h"
#include "cmd.h"
#include "manoeuvre.h"
#include "plot.h"

/* The sampled quantities: those of a drive, then y_ref and e_p. */
enum crs_var {
	CRS_YREF = DRV_NVAR,
	CRS_EP,
	CRS_NVAR
};

/* What the course's run is: the course, its line, the driver. */
struct crs_spec {
	enum course_kind kind;
	enum course_line line;
	struct driver drv;
};

struct crs_run {
	struct law law;
	char lawname[DRV_LAWNAME];
	size_t n;
	double *v[CRS_NVAR];
	struct driver_metrics met;
};

/* A drive of the course for up to DRV_MAX_LAWS laws. */
struct crs_set {
	struct crs_spec spec;
	struct course c;
	struct veh_params veh;
	struct tyre tyre;
	double u;		/* [m/s] */
	int nlaw;
	struct crs_run run[DRV_MAX_LAWS];
};

/* The words of a course: "iso3888-1"; 0 or -1 with *cause. */
int crs_parse_kind(const char *, enum course_kind *, char **cause);
/*
 * Drive the course for each law.  On failure *cause names the law and
 * the set holds nothing.
 */
int crs_compute(struct crs_set *, const struct crs_spec *,
	    const struct veh_params *, const struct tyre *, double W,
	    double u, int nlaw, const struct law *laws,
	    char names[][DRV_LAWNAME], char **cause);
void crs_free(struct crs_set *);
/* The value of variable var of run r at time t, by linear interpolation. */
double crs_value(const struct crs_run *, int var, double t);
/* "A left, C right", or "none". */
void crs_sides(int mask, char *buf, size_t size);

/*
 * The path plot: the cones (both lines of each lane, a mark every few
 * metres), the reference line, one path per law, and the car's outline
 * every so many metres when tcar is NaN, else once per law at tcar (a
 * touched cone in the pen of the law that touched it).
 */
int crs_path_plot(const struct crs_set *, int width, int height, int ascii,
	    const char *title, double tcar, struct plot_grid *, char **cause);

/* drive iso3888-1|iso3888-2 ...: the drive command's courses. */
enum cmd_retval cmd_course_exec(struct session *, int argc, char **argv,
	    struct out *, char **cause);

#endif /* STEERLAB_COURSE_H */
