/*
 * state_fuzzer.c -- libFuzzer target for the save-file loader.  Beyond
 * not crashing, it checks the loader's two promises: a refused file
 * leaves the session exactly as it was, and an accepted one saves back
 * to text that loads to the same text again.
 */

#include "config.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "tui/statefile.h"

int LLVMFuzzerTestOneInput(const uint8_t *, size_t);

/* Parse data as a save file and check what the loader promises. */
int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct session s, before;
	char *cause = NULL, *text, *again;

	if (size > STATEFILE_MAX)
		return (0);
	session_init(&s);
	memcpy(&before, &s, sizeof before);
	if (statefile_parse(&s, "fuzz", (const char *)data, size,
	    &cause) != 0) {
		if (cause == NULL || memcmp(&before.veh, &s.veh,
		    sizeof s.veh) != 0 || memcmp(&before.law, &s.law,
		    sizeof s.law) != 0 || memcmp(&before.u, &s.u,
		    sizeof s.u) != 0 || memcmp(&before.df, &s.df,
		    sizeof s.df) != 0)
			abort();	/* a refused file changed the session */
		free(cause);
		return (0);
	}
	text = statefile_format(&s);
	if (statefile_parse(&s, "again", text, strlen(text), &cause) != 0)
		abort();		/* what we wrote we cannot read */
	again = statefile_format(&s);
	if (strcmp(text, again) != 0)
		abort();		/* the round trip changed a value */
	free(again);
	free(text);
	return (0);
}
