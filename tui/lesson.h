/*
 * lesson.h -- lessons: plain-text scripts of narration, commands and
 * checks, played step by step in the TUI or headless.
 */

#ifndef STEERLAB_LESSON_H
#define STEERLAB_LESSON_H

#include "out.h"
#include "session.h"

/* Add a directory to search for lessons (from --lesson-dir). */
void	lesson_add_dir(const char *dir);
/* steerlab --list-lessons: print every lesson with its title; exit status. */
int	lesson_list_main(struct out *);
/* steerlab --lesson NAME --check: play NAME headless; exit status. */
int	lesson_check_main(struct session *, const char *name, struct out *);

#endif /* STEERLAB_LESSON_H */
