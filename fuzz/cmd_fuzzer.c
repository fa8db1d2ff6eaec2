/*
 * cmd_fuzzer.c -- libFuzzer target for the command interpreter: the
 * tokeniser, command lookup, argument checks and every command, on one
 * session, a line of input at a time.  The session is restricted, and
 * file writes are compiled out of fuzzing builds, so that no input can
 * write a file.
 */

#include "config.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "tui/cmd.h"
#include "tui/dataset.h"
#include "tui/manoeuvre.h"

#define FUZZ_INPUT_MAX	16384	/* longer inputs teach nothing new [bytes] */
#define FUZZ_LINES_MAX	64

int LLVMFuzzerTestOneInput(const uint8_t *, size_t);

/* Throw command output away. */
static void
fuzz_discard(void *ctx, const char *s, size_t len)
{
	(void)ctx;
	(void)s;
	(void)len;
}

/* Run each line of data as a command line on a fresh session. */
int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct out o = { fuzz_discard, NULL, 0, 80 };
	struct session s;
	char *buf, *line, *next, *cause;
	int n;

	if (size > FUZZ_INPUT_MAX)
		return (0);
	buf = malloc(size + 1);
	if (buf == NULL)
		return (0);
	memcpy(buf, data, size);
	buf[size] = '\0';

	session_init(&s);
	s.restricted = 1;
	o.ascii = size > 0 && (data[0] & 1);
	for (line = buf, n = 0; line != NULL && n < FUZZ_LINES_MAX; n++) {
		if ((next = strchr(line, '\n')) != NULL)
			*next++ = '\0';
		cause = NULL;
		if (cmd_execute(&s, line, &o, &cause) == CMD_QUIT)
			break;
		free(cause);
		line = next;
	}
	if (s.last != NULL)
		dataset_free(s.last);
	if (s.drive != NULL) {
		drv_free(s.drive);
		free(s.drive);
	}
	free(buf);
	return (0);
}
