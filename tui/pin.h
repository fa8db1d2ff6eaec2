/*
 * pin.h -- pinned cars: the car of the moment (its vehicle parameters,
 * width, tyre and friction, and its steer law) kept under a label, so
 * that a later plot draws it next to the car as it has become
 * ("step r --vs rigid").  The operating point (u, df) is not part of a
 * pin: a pinned car is computed at the speed and step of the experiment.
 *
 * Pins live in the session only; state files do not hold them.  The pin
 * and unpin commands, show pins, --vs LABEL and the full screen's p key
 * all go through these.
 */

#ifndef STEERLAB_PIN_H
#define STEERLAB_PIN_H

#include "model/model.h"
#include "out.h"
#include "session.h"

/* The car of s as a pin labelled label (not checked). */
void pin_take(const struct session *, const char *label, struct pin *);
/* The tyre of p, for the model. */
void pin_tyre(const struct pin *, struct tyre *);
/* The pin of s labelled label, or NULL. */
const struct pin *pin_find(const struct session *, const char *label);
/*
 * Keep the car of s under label (NULL: the first free pinN); replaces a
 * pin of that label.  Returns the pin, or NULL with *cause (a label not
 * allowed, too many pins).  *replaced says whether one was replaced.
 */
const struct pin *pin_add(struct session *, const char *label,
	    int *replaced, char **cause);
/* Remove the pin label (NULL: all); -1 with *cause if there is none. */
int pin_remove(struct session *, const char *label, char **cause);
/*
 * Print the pins of s, each with what differs from the car of s: "Cf =
 * 0 rad/N (now 3.491e-06 rad/N), law front (now const 0.3)".
 */
void pin_list(struct out *, const struct session *);

#endif /* STEERLAB_PIN_H */
