/*
 * lesson_fuzzer.c -- libFuzzer target for the lesson parser, and for
 * playing the steps of any lesson that parses.  The input is handed to
 * lesson_load() as an in-memory file (memfd), so the target writes no
 * file; the session that plays it is restricted.
 */

#include "config.h"

#include <sys/mman.h>

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "tui/dataset.h"
#include "tui/lesson.h"

#define FUZZ_INPUT_MAX	65536	/* [bytes] */
#define FUZZ_STEPS_MAX	16

int	LLVMFuzzerTestOneInput(const uint8_t *, size_t);

/* Throw lesson output away. */
static void
fuzz_discard(void *ctx, const char *s, size_t len)
{
	(void)ctx;
	(void)s;
	(void)len;
}

/* Load data as a lesson and play its first steps. */
int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct out o = { fuzz_discard, NULL, 1, 80 };
	struct lesson *l;
	struct session s;
	char path[64], *cause = NULL;
	int fd, i;

	if (size > FUZZ_INPUT_MAX)
		return (0);
	if ((fd = memfd_create("lesson", MFD_CLOEXEC)) == -1)
		abort();
	if (size > 0 && write(fd, data, size) != (ssize_t)size)
		abort();
	snprintf(path, sizeof path, "/proc/self/fd/%d", fd);

	if ((l = lesson_load(path, &cause)) == NULL) {
		free(cause);
		close(fd);
		return (0);
	}
	session_init(&s);
	s.restricted = 1;
	for (i = 0; i < lesson_nsteps(l) && i < FUZZ_STEPS_MAX; i++) {
		(void)lesson_step_heading(l, i);
		(void)lesson_step_text(l, i);
		if (lesson_step_run(l, i, &s, &o) < 0)
			break;
		if (lesson_step_task(l, i))
			(void)lesson_task_solve(l, i, &s, &o);
	}
	if (s.last != NULL)
		dataset_free(s.last);
	lesson_free(l);
	close(fd);
	return (0);
}
