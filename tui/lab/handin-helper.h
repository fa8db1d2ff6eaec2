/*
 * handin-helper.h -- the spool box and its set-group-ID helper,
 * steerlab-handin, both fixed when steerlab is built (configure
 * --with-handin-spool=DIR, --with-handin-group=NAME): steerlab hands a
 * hand-in into the spool box only through the helper, run by its
 * absolute path, HANDIN_HELPER, with no environment.
 */

#ifndef STEERLAB_HANDIN_HELPER_H
#define STEERLAB_HANDIN_HELPER_H

#include <stddef.h>

#define HELPER_MAX	(1024 * 1024)	/* largest hand-in [bytes] */
#define HELPER_WORD_MAX	64		/* longest user or lesson name */

/* Is s a plain name: letters, digits, '.', '_', '-', not led by . or -? */
int helper_word(const char *s, size_t max);

/*
 * Is buf (of len bytes) a hand-in that user may give of lesson: NULL,
 * or what is wrong.  Pure: the helper's fuzzer calls it.
 */
const char *helper_check(const char *lesson, const char *user,
	    const char *buf, size_t len);

/* Is dir the spool box this steerlab was built for? */
int handin_spool_is(const char *dir);

/*
 * Hand text, the hand-in of lesson what, into the spool box through the
 * helper.  0 with *file the allocated name it was given, or -1 with
 * *cause allocated and nothing handed in.
 */
int handin_spool_write(const char *what, const char *text, char **file,
	    char **cause);

#endif /* STEERLAB_HANDIN_HELPER_H */
