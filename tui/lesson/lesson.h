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
 * Lessons are found by name in the lesson directories (policy.h): those
 * given with --lesson-dir (in order), then STEERLAB_LESSONS
 * (colon-separated), then for a program run from its build tree the
 * source tree's lessons, then the installed package data directory.  A
 * name may be given by its number ("5", "05"), a unique prefix, without
 * its number ("fourwheel") or as any unique part of it ("wheel").
 */

#ifndef STEERLAB_LESSON_H
#define STEERLAB_LESSON_H

#include "tui/out.h"
#include "tui/session.h"

struct lesson;

/* What playing a step came to. */
struct lesson_result {
	int error;				/* it stopped on an error (lesson_error) */
	int failed;				/* expectations that failed */
	int pending;				/* the step's task is still to do */
	int wrong;				/* questions answered wrongly (--answers) */
	int unanswered;				/* and not answered at all */
	char checks[LESSON_CHECKS_MAX + 1];	/* '+' passed, '-' failed */
};

/*
 * steerlab --list-lessons: print every lesson with its title and time,
 * then the total time of the paper's lessons and of all; exit status.
 * Each lesson takes one line when width is 0, else two lines that fit
 * width columns (the lesson command's list).
 */
int lesson_list_main(const struct session *, struct out *, int width);
/*
 * steerlab --lesson NAME --check [--answers FILE]: play NAME headless,
 * its questions answered from FILE (lines NAME VALUE [UNIT]) or, when
 * answers is NULL, the lesson's own way (asks from their answer:,
 * predictions from their example: or left out); exit status, 1 when a
 * check fails or a question is answered wrongly.
 */
int lesson_check_main(struct session *, const char *name,
	    const char *answers, struct out *);

/*
 * The questions of lesson name, their right answers and tolerances as
 * the lesson gives them when played headless as --check plays it (the
 * perfect student), into *k for the class view's --grade; nothing is
 * recorded in the progress.  0, or -1 with *cause allocated.
 */
struct class_key;
int lesson_key(struct session *, const char *name, struct class_key *k,
	    char **cause);

/*
 * Every lesson name in the lesson directories ld, sorted, each once: a
 * NULL-terminated allocated array, for listing and completion.  Free it
 * with lesson_names_free.
 */
char **lesson_names(const struct lesson_dirs *ld);
void lesson_names_free(char **);
/*
 * Load and parse a lesson by name or (outside restricted mode) by path,
 * for session s (in restricted mode, files outside the lesson directories
 * are not read).  On failure returns NULL with *cause an allocated
 * "FILE:LINE: message".
 */
struct lesson *lesson_load(const struct session *s, const char *name_or_path,
		    char **cause);
void lesson_free(struct lesson *);

const char *lesson_name(const struct lesson *);		/* "03-understeer" */
const char *lesson_title(const struct lesson *);	/* from the title: line */
int lesson_nsteps(const struct lesson *);
/* The first hex digits of the SHA-256 of its text, as progress keeps it. */
const char *lesson_sha(const struct lesson *);

/* The heading in force at step i (0-based), or "" before any heading. */
const char *lesson_step_heading(const struct lesson *, int i);
/*
 * The narration of step i as written: paragraphs separated by blank
 * lines, each paragraph one line of text (the pane wraps it), commands
 * shown as "> command" lines and a task as "Task: ...", with its {EXPR}
 * parts as they are in the file (lesson_player_text fills them in).
 */
const char *lesson_step_text(const struct lesson *, int i);
/*
 * The figure or table step i draws among its first n items (its tags,
 * "8a", and caption), or 0 when they draw none.
 */
int lesson_step_figure(const struct lesson *, int i, int n,
		     const char **tags, const char **caption);
/* Does step i end with a task the student must do before moving on? */
int lesson_step_task(const struct lesson *, int i);

/*
 * Run step i on s: its commands, captures and expectations in order,
 * writing a transcript to o (command output, and one "expect ... ok" or
 * "expect ... FAILED" line per expectation), with the narration when
 * narrate is set.  Fills *r (unless NULL) with what happened.  Returns
 * the number of failed expectations, or -1 when a command or an
 * expression failed (the "FILE:LINE: message" is in the transcript and
 * in lesson_error).
 */
int lesson_step_play(struct lesson *, int i, struct session *,
		     struct out *, int narrate, struct lesson_result *r);
/*
 * Do the task of step i the way the lesson's solution: lines say, then
 * check it (headless playback proves every task can be done).
 */
int lesson_task_solve(struct lesson *, int i, struct session *,
		     struct out *);
/* The last run-time error, "FILE:LINE: message", or NULL. */
const char *lesson_error(const struct lesson *);

/*
 * The session's lesson player (s->player), which the lesson command, the
 * ':' line and the full screen share.  Each records what its step came
 * to in the student's progress.
 *
 * lesson_player_start loads lesson name and makes it the one played, at
 * step (1-based, as typed) if that is not NULL, else where the student
 * left it if resume is set, else at its first step; the steps before are
 * played quietly and their tasks done the lesson's way.  A lesson already
 * playing is left (said on o).  Returns the step (0-based), or -1 with
 * *cause allocated, the player as it was.
 */
int lesson_player_start(struct session *, const char *name,
	    const char *step, int resume, struct out *, char **cause);
/* Leave the lesson (saying so on o unless it is NULL); the state stays. */
void lesson_player_stop(struct session *, struct out *);
/* Play the current step; as lesson_step_play. */
int lesson_player_play(struct session *, struct out *, int narrate);
/*
 * Check (or with solve, do) the current step's task: 0 when it is done,
 * 1 when not yet (o says what is still wrong), -1 on error; 0 for a step
 * without a task.  At a question waiting for an answer, solve shows the
 * right answer and how it is found, then goes on with the step.
 */
int lesson_player_check(struct session *, struct out *, int solve);
/*
 * Does the current step's task hold on the state now, as a check found
 * it done once?  Nothing is recorded; o gets what is still wrong.
 */
int lesson_player_task_holds(struct session *, struct out *);
/*
 * Has the student broken the current task's only: line (changed what it
 * does not let them)?  1 with o saying what changed and how to put it
 * back, 0 when not, or when no task waits.
 */
int lesson_player_task_broken(struct session *, struct out *);
/*
 * Is the current step waiting for the answer to a question: 'p' a
 * prediction, 'a' a graded question, 0 not?
 */
int lesson_player_waiting(const struct session *);
/*
 * Answer the waiting question with value in unit (NULL: the question's
 * unit): a prediction is taken as given, a graded question is right or
 * "not yet" (with its hint from the first wrong answer on).  The step then goes
 * on.  0 taken, 1 not yet, -1 with *cause allocated (nothing waits, a
 * wrong unit).
 */
int lesson_player_answer(struct session *, double value, const char *typed,
	    const char *unit, struct out *, char **cause);
/*
 * Show the next hint of the waiting question or of the step's task (the
 * first shows with the task, the question's after a wrong answer) and
 * count it in the progress: 0, or 1 with o saying there is none more.
 */
int lesson_player_hint(struct session *, struct out *);
/* Say what the student can do next in the lesson: "[lesson next, ...]". */
void lesson_player_keys(const struct session *, struct out *);
/*
 * The current step's text as far as the student has got in it, its
 * values filled in as each line was shown.
 */
const char *lesson_player_text(const struct session *);
/*
 * While the step's task is being done, fill in the values of its hints
 * shown so far again from the state now ("K is {K/deg} deg/g" follows
 * the car); 1 when that changed what the step shows.
 */
int lesson_player_hints_now(struct session *);
/*
 * The narration that follows the current step's last compare: line as
 * far as it was played, values filled in (it explains the comparison),
 * or NULL.
 */
const char *lesson_player_explain(const struct session *);

#endif /* STEERLAB_LESSON_H */
