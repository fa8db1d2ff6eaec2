/*
 * lesson.c -- lesson loading and playback (not yet written).
 */

#include "config.h"

#include "lesson.h"

void
lesson_add_dir(const char *dir)
{
	(void)dir;
}

int
lesson_list_main(struct out *o)
{
	out_printf(o, "no lessons yet\n");
	return (1);
}

int
lesson_check_main(struct session *s, const char *name, struct out *o)
{
	(void)s;
	out_printf(o, "no lesson %s\n", name);
	return (1);
}
