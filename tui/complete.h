/*
 * complete.h -- what a word of a command line completes to, for the
 * REPL's readline and the full screen's ':' line alike.
 *
 * Each command's table entry says in .complete what its arguments are
 * (a parameter, a law, a file...); this module turns the words typed so
 * far into the candidates for the word under the cursor.  The command
 * word itself completes to every command name and alias; an argument is
 * looked up through cmd_find(), so that an alias or a unique prefix of
 * the command ("pre ov") completes as the whole name does.
 */

#ifndef STEERLAB_COMPLETE_H
#define STEERLAB_COMPLETE_H

#include "session.h"

/*
 * For readline's rl_attempted_completion_function: the matches for text,
 * the word that starts at byte start of rl_line_buffer.
 */
char **complete_readline(const struct session *, const char *text,
	    int start);
/* Free what the last completion kept. */
void complete_readline_done(void);

#endif /* STEERLAB_COMPLETE_H */
