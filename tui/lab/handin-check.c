/*
 * handin-check.c -- the checks the spool box's helper makes of what it
 * is given, kept pure and apart from its main() so that steerlab shares
 * them and a fuzzer calls them.
 */

#include "config.h"

#include <stdio.h>
#include <string.h>

#include "handin-helper.h"

int
helper_word(const char *s, size_t max)
{
	size_t n = 0;

	if (*s == '\0' || *s == '.' || *s == '-')
		return (0);
	for (; *s != '\0'; s++, n++) {
		if (n >= max || !((*s >= 'a' && *s <= 'z') ||
		    (*s >= 'A' && *s <= 'Z') || (*s >= '0' && *s <= '9') ||
		    *s == '.' || *s == '_' || *s == '-'))
			return (0);
	}
	return (1);
}

const char *
helper_check(const char *lesson, const char *user, const char *buf,
    size_t len)
{
	char head[HELPER_WORD_MAX * 2 + 128];
	const char *p, *end = buf + len;
	size_t hlen;

	if (!helper_word(lesson, HELPER_WORD_MAX))
		return ("the lesson is not a plain name of letters, digits, "
		    "'.', '_' and '-'");
	if (!helper_word(user, HELPER_WORD_MAX))
		return ("the user name is not a plain name");
	if (len > HELPER_MAX)
		return ("the hand-in is too large");
	if (memchr(buf, '\0', len) != NULL)
		return ("the hand-in holds a NUL byte");
	hlen = (size_t)snprintf(head, sizeof head, "\n```steerlab-handin\n"
	    "steerlab-handin 1\nuser %s\nhanded-in %s\n", user, lesson);
	for (p = buf; (p = memchr(p, '\n', (size_t)(end - p))) != NULL; p++) {
		if ((size_t)(end - p) < hlen)
			break;
		if (memcmp(p, head, hlen) == 0)
			return (NULL);
	}
	return ("the input is not a hand-in of this user and this lesson");
}
