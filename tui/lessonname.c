/*
 * lessonname.c -- how a person names a lesson: exactly, by its number,
 * a unique prefix, the name without its number, or a unique part of it.
 */

#include "config.h"

#include <ctype.h>
#include <stdlib.h>
#include <string.h>

#include "lessonname.h"
#include "util.h"

/* The part of a name after its "NN-" number, or the name. */
static const char *
name_bare(const char *name)
{
	const char *p = name;

	while (isdigit((unsigned char)*p))
		p++;
	if (p != name && *p == '-')
		return (p + 1);
	return (name);
}

/* The ways a name may be given, in the order they are tried. */
enum lesson_match {
	MATCH_NUMBER,	/* "5" or "05": the lesson numbered 5 */
	MATCH_PREFIX,	/* "05-four" */
	MATCH_BARE,	/* "fourwheel": the name without its number */
	MATCH_PART,	/* "wheel": any part of the name */
	MATCH_N
};

/* Does lesson name match want the way m says? */
static int
lesson_match(const char *name, const char *want, enum lesson_match m)
{
	switch (m) {
	case MATCH_NUMBER:
		return (want[strspn(want, "0123456789")] == '\0' &&
		    isdigit((unsigned char)*name) &&
		    strtol(name, NULL, 10) == strtol(want, NULL, 10) &&
		    strlen(want) < 6);
	case MATCH_PREFIX:
		return (strncmp(name, want, strlen(want)) == 0);
	case MATCH_BARE:
		return (strcmp(name_bare(name), want) == 0);
	default:
		return (strstr(name, want) != NULL);
	}
}

int
lesson_name_pick(const char *const *names, int n, const char *want,
    char **cause)
{
	char *list = NULL, *tmp;
	int i, m, hits = 0, hit = -1;

	for (i = 0; i < n; i++) {
		if (strcmp(names[i], want) == 0)
			return (i);
	}
	for (m = 0; m < MATCH_N && hits == 0; m++) {
		for (i = 0; i < n; i++) {
			if (*want == '\0' || !lesson_match(names[i], want, m))
				continue;
			hit = i;
			if (list == NULL)
				list = xstrdup(names[i]);
			else {
				xasprintf(&tmp, "%s, %s", list, names[i]);
				free(list);
				list = tmp;
			}
			hits++;
		}
	}
	if (hits > 1)
		xasprintf(cause, "ambiguous lesson name %s: could be %s",
		    want, list);
	free(list);
	return (hits == 1 ? hit : hits > 1 ? -2 : -1);
}
