/*
 * cmd-answer.c -- answer: give the answer to the question a lesson step
 * waits on (a predict: or an ask: line), at the prompt, on the full
 * screen's ':' line or in a script.  The number is read as set reads
 * one; a unit, if given, must be one of the question's dimension.
 */

#include "config.h"

#include <stdlib.h>

#include "lesson.h"
#include "tui/cmd.h"
#include "tui/policy.h"
#include "tui/units.h"
#include "tui/util.h"

static enum cmd_retval cmd_answer_exec(struct session *, int, char **,
			    struct out *, char **);

const struct cmd_entry cmd_answer_entry = {
	.name = "answer",
	.alias = NULL,
	.lower = 1,
	.upper = 2,
	.usage = "VALUE [UNIT]",
	.help = "answer the question the lesson step asks",
	.exec = cmd_answer_exec
};

/* answer VALUE [UNIT] */
static enum cmd_retval
cmd_answer_exec(struct session *s, int argc, char **argv, struct out *o,
    char **cause)
{
	const char *why;
	char *q;
	double v;
	int rv;

	if (units_number(argv[1], &v, &why) != 0) {
		q = policy_quote(argv[1]);
		xasprintf(cause, "%s is not a number (%s)", q, why);
		free(q);
		return (CMD_ERROR);
	}
	rv = lesson_player_answer(s, v, argv[1], argc > 2 ? argv[2] : NULL, o,
	    cause);
	if (rv == 0)
		lesson_player_keys(s, o);
	if (rv > 0) {
		*cause = xstrdup("not yet");
		return (CMD_ERROR);
	}
	return (rv < 0 ? CMD_ERROR : CMD_OK);
}
