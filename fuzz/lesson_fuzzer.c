/*
 * lesson_fuzzer.c -- libFuzzer target for the lesson parser, and for
 * playing the steps of any lesson that parses.  The harness writes each
 * input to one file in a private temporary directory (the parser reads
 * lessons by path and resolves it, so an in-memory file will not do);
 * the program itself writes nothing, and the session that plays the
 * lesson is restricted.
 */

#include "config.h"

#include <sys/stat.h>

#include <fcntl.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "tui/course.h"
#include "tui/dataset.h"
#include "tui/lesson/lesson.h"
#include "tui/manoeuvre.h"
#include "tui/lab/progress.h"
#include "tui/policy.h"

#define FUZZ_INPUT_MAX	65536	/* [bytes] */
#define FUZZ_STEPS_MAX	16

int LLVMFuzzerTestOneInput(const uint8_t *, size_t);

/* Throw lesson output away. */
static void
fuzz_discard(void *ctx, const char *s, size_t len)
{
	(void)ctx;
	(void)s;
	(void)len;
}

static char fuzz_dir[] = "/tmp/steerlab-fuzz.XXXXXX";
static char fuzz_path[64];
static struct lesson_dirs fuzz_dirs;	/* fuzz_dir, then the defaults */
static struct progress_keep fuzz_progress;	/* kept across inputs */

/* Remove the private directory at exit. */
static void
fuzz_cleanup(void)
{
	unlink(fuzz_path);
	rmdir(fuzz_dir);
}

/* Write data to the lesson file, replacing what was there. */
static void
fuzz_write(const uint8_t *data, size_t size)
{
	int fd;

	if (fuzz_path[0] == '\0') {
		if (mkdtemp(fuzz_dir) == NULL)
			abort();
		snprintf(fuzz_path, sizeof fuzz_path, "%s/fuzz.lesson",
		    fuzz_dir);
		/* Readable when restricted. */
		policy_add_lesson_dir(&fuzz_dirs, fuzz_dir);
		policy_find_lesson_dirs(&fuzz_dirs);
		atexit(fuzz_cleanup);
	}
	fd = open(fuzz_path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
	if (fd == -1 || (size > 0 && write(fd, data, size) != (ssize_t)size))
		abort();
	close(fd);
}

/* Load data as a lesson and play its first steps. */
int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct out o = { fuzz_discard, NULL, 1, 80 };
	struct lesson *l;
	struct session s;
	char *cause = NULL;
	int i;

	if (size > FUZZ_INPUT_MAX)
		return (0);
	fuzz_write(data, size);
	session_init(&s);
	s.opts.dirs = fuzz_dirs;
	s.progress = &fuzz_progress;
	s.restricted = 1;
	if ((l = lesson_load(&s, fuzz_path, &cause)) == NULL) {
		free(cause);
		return (0);
	}
	for (i = 0; i < lesson_nsteps(l) && i < FUZZ_STEPS_MAX; i++) {
		(void)lesson_step_heading(l, i);
		(void)lesson_step_text(l, i);
		if (lesson_step_play(l, i, &s, &o, 0, NULL) < 0)
			break;
		if (lesson_step_task(l, i))
			(void)lesson_task_solve(l, i, &s, &o);
	}
	if (s.last != NULL)
		dataset_free(s.last);
	if (s.drive != NULL) {
		drv_free(s.drive);
		free(s.drive);
	}
	if (s.course != NULL) {
		crs_free(s.course);
		free(s.course);
	}
	lesson_free(l);
	return (0);
}
