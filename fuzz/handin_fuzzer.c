/*
 * handin_fuzzer.c -- libFuzzer target for the checks the spool box's
 * helper, steerlab-handin, makes of what a student's steerlab gives it:
 * the input is a lesson name, a user name and the hand-in, one line
 * each but the last.  Beyond not crashing, it checks what the helper
 * relies on: what it accepts names a plain lesson and user, is within
 * the size limit, holds no NUL, and holds the record's header for them.
 */

#include "config.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tui/lab/handin-helper.h"

int LLVMFuzzerTestOneInput(const uint8_t *, size_t);

/* Split off one line of [*p, end) as an allocated string. */
static char *
fuzz_line(const char **p, const char *end)
{
	const char *nl = memchr(*p, '\n', (size_t)(end - *p));
	char *s;

	if (nl == NULL)
		nl = end;
	s = malloc((size_t)(nl - *p) + 1);
	if (s == NULL)
		abort();
	memcpy(s, *p, (size_t)(nl - *p));
	s[nl - *p] = '\0';
	*p = nl < end ? nl + 1 : end;
	return (s);
}

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const char *p = (const char *)data, *end = p + size, *why;
	char *lesson, *user, head[512];
	size_t len;

	if (size > HELPER_MAX + 256)
		return (0);
	lesson = fuzz_line(&p, end);
	user = fuzz_line(&p, end);
	len = (size_t)(end - p);
	why = helper_check(lesson, user, p, len);
	if (why == NULL) {
		snprintf(head, sizeof head, "\nuser %s\nhanded-in %s\n", user,
		    lesson);
		if (!helper_word(lesson, HELPER_WORD_MAX) ||
		    !helper_word(user, HELPER_WORD_MAX) ||
		    len > HELPER_MAX || memchr(p, '\0', len) != NULL ||
		    strchr(lesson, '/') != NULL || strchr(user, '/') != NULL)
			abort();	/* accepted what it must refuse */
		if (len < strlen(head) || memmem(p, len, head,
		    strlen(head)) == NULL)
			abort();	/* accepted a hand-in of someone else */
	}
	free(lesson);
	free(user);
	return (0);
}
