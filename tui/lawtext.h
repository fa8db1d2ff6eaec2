/*
 * lawtext.h -- steer laws as text, the syntax of the law command:
 *
 *	law NAME [ARGS] [delay T [s|ms]] [lag T [s|ms]] [feedback KR [s]]
 *
 * NAME is front, const K, zs, honda, phase [F [Hz]],
 * speed-table U1:K1 U2:K2 ... (speed in m/s, ratio), or
 * steer-table DF1:DR1 DF2:DR2 ... (front and rear angle in deg).
 * delay and lag act on the rear feed-forward path; feedback adds
 * KR times the yaw rate to the rear steer angle [rad per rad/s].
 * lawtext_format() writes the same syntax back, so that its output can
 * be typed again.
 */

#ifndef STEERLAB_LAWTEXT_H
#define STEERLAB_LAWTEXT_H

#include "model/model.h"

/*
 * The option words that may follow a law's own arguments ("delay",
 * "lag", "feedback"), ended by NULL: for the parser and completion.
 */
extern const char *const lawtext_options[];

/* The kind called name, or NULL. */
const struct law_entry *lawtext_find(const char *name);
/* Every law's name as an allocated "front, const, zs, ...". */
char *lawtext_names(void);
/* The names of the kinds that have every one of flags (LAW_F_*), likewise. */
char *lawtext_names_with(int flags);
/* The name of a kind ("zs"). */
const char *lawtext_name(enum law_kind);
/*
 * Parse argc words (argv[0] is the law's name) into *l and validate it
 * with law_validate().  On error returns -1 with *cause allocated and *l
 * untouched.
 */
int lawtext_parse(int argc, char **argv, struct law *l, char **cause);
/*
 * The law as an allocated string in the same syntax: "const 0.3 delay
 * 0.05 s".  digits is the least number of significant digits (4 for
 * show; 17 to keep every bit).
 */
char *lawtext_format(const struct law *l, int digits);

#endif /* STEERLAB_LAWTEXT_H */
