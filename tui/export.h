/*
 * export.h -- what the export formats share: quoting and numbers for
 * Octave scripts (cmd-export.c), and the scripts that recompute a step,
 * sweep, test or frequency response with Octave's control package
 * (export-octave.c).
 */

#ifndef STEERLAB_EXPORT_H
#define STEERLAB_EXPORT_H

#include "dataset.h"
#include "util.h"

/* Append text as a single-quoted Octave string. */
void export_quote(struct buf *, const char *);
/* Append "var = [...]';", a column vector, NaN where a value is missing. */
void export_octave_col(struct buf *, const char *var, const double *v,
	    size_t n);
/* Append "NAME = VALUE;  % COMMENT" with every bit of the value. */
void export_octave_var(struct buf *, const char *name, double v,
	    const char *comment);
/* Append M a b I Caf Car Cf Cr g L, the vehicle, as Octave variables. */
void export_octave_vehicle(struct buf *, const struct veh_params *);
/* Append steerlab_plot, the figure's test, and a clean exit without a display. */
void export_octave_ending(struct buf *);
/* fmtnum(), steerlab's number format, in Octave. */
extern const char export_octave_fmt[];
/* The Octave script of a drive: recomputed, or a course run's samples. */
void export_octave_drive(struct buf *, const struct dataset *ds);
/* The Octave script that recomputes ds (not a drive); -1 and *cause if none. */
int export_octave_model(struct buf *, const struct dataset *ds,
	    char **cause);

#endif /* STEERLAB_EXPORT_H */
