/*
 * lesson.h -- lessons: plain-text scripts of narration, commands and
 * checks, played step by step in the TUI or headless.
 *
 * A lesson is a list of steps.  A step is what the student sees between
 * two pauses: a section heading, narration, the commands that set up an
 * experiment (run through cmd_execute, as if typed), and expectations
 * that compare a quantity measured on the simulation with a closed form.
 * A step may end with a task for the student, checked on the student's
 * own state.  The file format is described in lessons/00-lessons.lesson,
 * the README and steerlab(1).
 *
 * Lessons are found by name in the lesson directories: those given with
 * --lesson-dir (in order), then STEERLAB_LESSONS (colon-separated), then
 * the installed package data directory.  A name may be abbreviated to a
 * unique prefix ("03") or given without its number ("understeer").
 */

#ifndef STEERLAB_LESSON_H
#define STEERLAB_LESSON_H

#include "out.h"
#include "session.h"

struct lesson;

/* Add a directory to search for lessons (from --lesson-dir). */
void	lesson_add_dir(const char *dir);
/*
 * Restricted mode: lessons and their includes may be read only from the
 * lesson directories, never from a path the user names.
 */
void	lesson_set_restricted(int on);

/* steerlab --list-lessons: print every lesson with its title; exit status. */
int	lesson_list_main(struct out *);
/* steerlab --lesson NAME --check: play NAME headless; exit status. */
int	lesson_check_main(struct session *, const char *name, struct out *);

/*
 * Every lesson name in the search path, sorted, each once: a
 * NULL-terminated allocated array, for listing and completion.  Free it
 * with lesson_names_free.
 */
char	**lesson_names(void);
void	  lesson_names_free(char **);

/*
 * Load and parse a lesson by name or (outside restricted mode) by path.
 * On failure returns NULL with *cause an allocated "FILE:LINE: message".
 */
struct lesson	*lesson_load(const char *name_or_path, char **cause);
void		 lesson_free(struct lesson *);

const char	*lesson_name(const struct lesson *);	/* "03-understeer" */
const char	*lesson_title(const struct lesson *);	/* from the title: line */
const char	*lesson_path(const struct lesson *);
int		 lesson_nsteps(const struct lesson *);

/* The heading in force at step i (0-based), or "" before any heading. */
const char	*lesson_step_heading(const struct lesson *, int i);
/*
 * The narration of step i: paragraphs separated by blank lines, each
 * paragraph one line of text (the pane wraps it), commands shown as
 * "> command" lines and a task as "Task: ...".
 */
const char	*lesson_step_text(const struct lesson *, int i);
/*
 * The figure or table step i draws (its tags, "8a", and caption), or 0
 * when it draws none.
 */
int		 lesson_step_figure(const struct lesson *, int i,
		     const char **tags, const char **caption);
/* Does step i end with a task the student must do before moving on? */
int		 lesson_step_task(const struct lesson *, int i);

/*
 * Run step i on s: its commands, captures and expectations in order,
 * writing a transcript to o (command output, and one "expect ... ok" or
 * "expect ... FAILED" line per expectation).  Returns the number of
 * failed expectations, or -1 when a command or an expression failed (the
 * "FILE:LINE: message" is in the transcript and in lesson_error).
 */
int		 lesson_step_run(struct lesson *, int i, struct session *,
		     struct out *);
/* The same with the narration in the transcript (headless, the REPL). */
int		 lesson_step_play(struct lesson *, int i, struct session *,
		     struct out *, int narrate);
/*
 * Check the task of step i on the student's state s: 0 when it is done,
 * 1 when not yet (o says what is still wrong), -1 on error; 0 for a step
 * without a task.
 */
int		 lesson_task_check(struct lesson *, int i, struct session *,
		     struct out *);
/*
 * Do the task of step i the way the lesson's solution: lines say, then
 * check it (headless playback proves every task can be done).
 */
int		 lesson_task_solve(struct lesson *, int i, struct session *,
		     struct out *);
/* The last run-time error, "FILE:LINE: message", or NULL. */
const char	*lesson_error(const struct lesson *);

#endif /* STEERLAB_LESSON_H */
