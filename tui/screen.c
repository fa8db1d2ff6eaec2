/*
 * screen.c -- the full-screen simulator (not yet drawn).
 */

#include "config.h"

#include "screen.h"

int
screen_usable(const char **why)
{
	*why = "the full-screen simulator is not built yet";
	return (0);
}

int
screen_run(struct session *s, const struct screen_opts *opts)
{
	(void)s;
	(void)opts;
	return (1);
}
