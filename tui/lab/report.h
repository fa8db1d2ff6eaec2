/*
 * report.h -- the lab report: a self-contained Markdown file of the
 * session's state (parameters, the steer law and its table, every
 * readout with its equation in the paper), the step-response plots as
 * ASCII text in fenced blocks, and the lesson progress.
 */

#ifndef STEERLAB_REPORT_H
#define STEERLAB_REPORT_H

#include "progress.h"
#include "tui/session.h"

/* The report of s as Markdown with the lesson progress p; allocated. */
char *report_format_progress(const struct session *, const struct progress *);
/*
 * Write the report of s to path atomically (mode 0600), refused in
 * restricted mode.  0, or -1 with *cause allocated.
 */
int report_write(const struct session *, const char *path, char **cause);

#endif /* STEERLAB_REPORT_H */
