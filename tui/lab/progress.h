/*
 * progress.h -- how far each student has got in each lesson: which steps
 * ran and were done, and which of their expectations passed.  Kept in
 * the user's state directory, STATEDIR/progress (mode 0600, written
 * atomically), so that it survives a restart, the lesson list can show
 * it, and a lesson resumes where it was left.
 *
 * The file is text:
 *
 *	steerlab-progress 2
 *	lesson NAME STEPS AT [STARTED]
 *	step NAME N STATE RESULTS [DONE]
 *
 * One "lesson" line per lesson (STEPS: how many steps it had, AT: the
 * step played last, 1-based; STARTED: when a step of it was first
 * played), then one "step" line per step played (N, 1-based; STATE ran,
 * done or error; RESULTS one character per expectation in order, '+'
 * passed and '-' failed, or "." for none; DONE: when it was first done),
 * and one "answer" line per question the student answered:
 *
 *	answer NAME N QUESTION KIND TRIES RESULT VALUE [SIM]
 *
 * (KIND predict or ask; TRIES the answers given, over every play of
 * the lesson; RESULT given for a prediction, right, wrong or solved for
 * a question; VALUE the last answer in SI; SIM, for a prediction, what
 * the simulation gave at the lesson's compare: line, once it ran).  After
 * it, for the same question, optionally
 *
 *	typed NAME N QUESTION NUMBER [UNIT]
 *	again NAME N QUESTION PLAYS FIRSTTRIES FIRSTRESULT
 *
 * the last answer as the student typed it (NUMBER as typed, UNIT the
 * unit typed, if any), and for a question answered again when the lesson
 * was played again, how many plays there were and the tries and result
 * of the first (what "right at the first try" reads).  And per step
 *
 *	hints NAME N COUNT
 *
 * the hints the student asked for in step N.  And per lesson, after its
 * lesson line,
 *
 *	content NAME SHA
 *
 * the first 16 hex digits of the SHA-256 of the lesson's text (its
 * includes in with it) when it was played, "-" when not known.  A lesson
 * whose content changed since starts a record afresh, and the record of
 * the version played before is kept: a second lesson line of the same
 * NAME, after the first's content line, starts the new record, and the
 * lines after it are the new one's.  At most one earlier record of a
 * lesson is kept.  Times are whole seconds since
 * 1970 (UTC); a step without a task or a question is done when it is
 * played, one with a task when the task is checked done, one with a
 * question when the question is answered.
 *
 * The first line gives the format's version.  Version 4 adds the
 * content lines to version 3, which adds the typed,
 * again and hints lines to version 2, which adds STARTED and DONE to
 * version 1, whose files load with the times unknown (a lesson
 * of one gets its STARTED when a step of it is next played).  A field
 * keeps its meaning in later versions, which may only add fields: this
 * steerlab writes version 4, reads 1 to 4, and reads a later version's
 * file when every line in it is one it knows; otherwise it says so and
 * leaves the file as it is, saving nothing.
 * Blank lines and lines starting with '#' are ignored.  Loading is
 * strict: any other line refuses the whole file, naming the line.  A
 * damaged file is moved aside to "progress.bad" (with a message) the next
 * time progress is saved, and progress starts afresh.
 *
 * In restricted mode nothing is read or written: progress is kept for
 * the life of the process only.  Every function here is safe to call
 * with any lesson name: names that are not a plain word of at most
 * PROGRESS_NAME_MAX bytes of letters, digits, '-', '_' and '.' are not
 * recorded.
 */

#ifndef STEERLAB_PROGRESS_H
#define STEERLAB_PROGRESS_H

#include "tui/out.h"
#include "tui/session.h"

#define PROGRESS_VERSION	4
#define PROGRESS_SHA_LEN	16	/* hex digits of a lesson's SHA-256 kept */
#define PROGRESS_TYPED_MAX	32	/* longest typed number or unit kept */
#define PROGRESS_FILE		"progress"	/* in the state directory */
#define PROGRESS_MAX		(256 * 1024)	/* largest file read [bytes] */
#define PROGRESS_NAME_MAX	64	/* longest lesson name kept [bytes] */
#define PROGRESS_MAX_STEPS	1000	/* steps of a lesson kept */
#define PROGRESS_MAX_LESSONS	200	/* lessons kept */
#define PROGRESS_MAX_ALLSTEPS	20000	/* steps of all lessons kept */
#define PROGRESS_MAX_EXPECT	64	/* expectations of a step kept */
#define PROGRESS_STEP_CAP	(30 * 60)	/* a step's time counts at most
						   this [s] */

enum progress_state {
	PROGRESS_NONE,		/* not played */
	PROGRESS_RAN,		/* played; its task (if any) not done yet */
	PROGRESS_DONE,		/* played without error, and its task done */
	PROGRESS_ERROR		/* stopped on an error */
};

/* What became of a question. */
enum progress_result {
	PROGRESS_GIVEN,		/* a prediction was made */
	PROGRESS_RIGHT,		/* answered right */
	PROGRESS_WRONG,		/* answered, not right yet */
	PROGRESS_SOLVED		/* the student asked for the solution */
};

/* The student's answer to one predict: or ask: */
struct progress_answer {
	int step;	/* 0-based */
	char name[PROGRESS_NAME_MAX + 1];
	int ask;	/* graded, not a prediction */
	int tries;
	enum progress_result result;
	double value;	/* the last answer [SI] */
	int has_sim;	/* sim is known */
	double sim;	/* compare: gave this [SI] */
	char typed[PROGRESS_TYPED_MAX + 1];	/* the number as typed, or "" */
	char unit[PROGRESS_TYPED_MAX + 1];	/* the unit typed, or "" */
	int plays;	/* plays of the lesson that answered it, from 1 */
	int first_tries;	/* the first play's tries (plays > 1) */
	enum progress_result first_result;	/* and its result */
};

/* One step of a lesson. */
struct progress_step {
	enum progress_state state;
	char results[PROGRESS_MAX_EXPECT + 1];	/* '+' and '-' */
	long long done_at;	/* first done [s since 1970],
				   0: not known */
	int hints;	/* hints asked for */
};

/* One lesson. */
struct progress_lesson {
	char name[PROGRESS_NAME_MAX + 1];
	char sha[PROGRESS_SHA_LEN + 1];	/* its content when played: hex,
					   "-" or "" not known */
	int old;	/* the record of an earlier version, kept */
	int nsteps;
	int at;	/* step played last, 0-based */
	long long started;	/* first played [s since 1970],
				   0: not known */
	struct progress_step *step;	/* nsteps of them */
	struct progress_answer *answer;	/* in the order first given */
	int nanswers;
};

/* Every lesson with progress, in the order first played. */
struct progress {
	int n;
	struct progress_lesson *lesson;
};

/*
 * What a program keeps of the progress beside the file, for its session
 * (s->progress; main() owns it): the copy in memory that strict mode,
 * replays and a file that cannot be written fall back on, and what was
 * said of the file's problems.
 */
struct progress_keep {
	struct progress seen;	/* the last progress seen */
	int warned;		/* a problem has been said */
	char *unsaved;		/* why progress was not saved */
	int locked_out;		/* another session held the lock */
};

/* What one lesson's progress adds up to. */
struct progress_sum {
	int played;		/* steps played */
	int done;		/* steps done */
	int passed, failed;	/* expectations, as last played */
	int at;			/* step played last, 0-based */
	int asked, right;	/* questions answered, and right first or later */
	int predicted;		/* predictions made */
	int hints;		/* hints asked for */
};

/*
 * Step (0-based) of lesson name, which has nsteps steps and the content
 * sha (PROGRESS_SHA_LEN hex digits, or NULL when not known), was played
 * or its task was checked: record its state and, unless results is NULL
 * (keep those of the last run), its expectations ('+' passed, '-'
 * failed, in order), then save (in memory only when s is restricted).
 * A lesson whose number of steps or content changed starts afresh, the
 * record of the version played before kept (progress_find skips it).  Problems (a damaged file, an unwritable state
 * directory) are said once per process, as a line on o.  0, or -1 if
 * the progress could not be saved.
 */
int progress_mark(const struct session *s, const char *name, int nsteps,
	    const char *sha, int step, enum progress_state state, const char *results,
	    struct out *o);

/* What the student did at a question, for progress_answer. */
struct progress_try {
	int tried;		/* an answer was given (not lesson solve) */
	int fresh;		/* the first of this play of the lesson */
	const char *typed;	/* the number as typed, or NULL */
	const char *unit;	/* the unit typed, or NULL */
};

/*
 * The student answered question qname (ask: graded, else a prediction)
 * of step (0-based) of lesson name: add the try t to those before (a
 * fresh try at a question answered before starts a new play of it, and
 * the first play is kept), record the result and the value [SI], and
 * save as progress_mark does.
 */
int progress_answer(const struct session *s, const char *name, int nsteps,
	    const char *sha, int step, const char *qname, int ask, const struct progress_try *t,
	    enum progress_result result, double value, struct out *o);
/* Step (0-based) of lesson name: the student asked for a hint. */
int progress_hint(const struct session *s, const char *name, int nsteps,
	    const char *sha, int step, struct out *o);
/*
 * Question qname of step (0-based) of lesson name as recorded: its
 * record into *a; 0, or -1 when it was never answered.
 */
int progress_answer_get(const struct session *s, const char *name,
	    int nsteps, const char *sha, int step, const char *qname,
	    struct progress_answer *a);
/* Was question a right at the first try of the lesson's first play? */
int progress_first_try(const struct progress_answer *a);
/* The tries and result of the first play of question a. */
int progress_first(const struct progress_answer *a,
	    enum progress_result *result);

/*
 * The lesson's compare: line set the student's prediction qname of step
 * (0-based) of lesson name beside sim, the simulation's value [SI]:
 * record it with the prediction, and save as progress_mark does.
 */
int progress_compared(const struct session *s, const char *name,
	    int nsteps, int step, const char *qname, double sim,
	    struct out *o);

/*
 * The step (0-based) at which lesson name of nsteps steps and content
 * sha resumes: the step played last, or 0 if it was never played, has a
 * different number of steps or content now, or was finished (every step
 * done).
 */
int progress_resume(const struct session *, const char *name, int nsteps,
	    const char *sha);
/*
 * A count from 1 to max written as plain digits (a STEPS or AT field, a
 * step typed after lesson NAME), or -1.
 */
int progress_count(const char *word, int max);
/*
 * A time in seconds since 1970 written as plain digits (a STARTED or
 * DONE field, a time in a hand-in record) into *t: 0, or -1.
 */
int progress_time(const char *word, long long *t);

/*
 * A short allocated description for the lesson list ("3/7 steps done,
 * 12/13 checks passed, at step 4", or "finished: ..." when every step
 * is done; "changed since you played it" when the record is of another
 * number of steps or content than sha), or NULL if never played.
 */
char *progress_describe(const struct session *, const char *name,
	    int nsteps, const char *sha);
/*
 * The record of lesson name in p (the current one, not an earlier
 * version's), or NULL.
 */
struct progress_lesson *progress_find(const struct progress *,
	    const char *name);
/*
 * Is the record l of another version of a lesson than the one of nsteps
 * steps and content sha (NULL: not known)?  A record whose content is
 * not known is judged by its number of steps alone.
 */
int progress_changed(const struct progress_lesson *l, int nsteps,
	    const char *sha);

/*
 * The progress of every lesson (a copy of the saved one, or in restricted
 * mode of the one in memory), for reports; free with progress_free().
 * If the file is damaged, returns an empty progress with *problem set
 * to an allocated message (else NULL).
 */
void progress_get(const struct session *, struct progress *,
	    char **problem);

/*
 * The time spent on each step of l into t (l->nsteps of them [s], -1
 * where not known; t may be NULL) and the count of steps that reached
 * the cap into *capped.  A step's time runs from the step done before it
 * (the one done last before it in time, or the lesson's start for the
 * first) to its own first done, and counts at most PROGRESS_STEP_CAP:
 * a student who stops and goes on the next day is not taken to have
 * spent the night on the step where they came back.  Returns the
 * lesson's time, the sum of its steps' (from its start to its last step
 * done when there was no such break) [s], or -1 if no step's time is
 * known (progress from before times were kept, or no step done).
 */
long long progress_times(const struct progress_lesson *l, long long *t,
		    int *capped);
/* A time taken t [s] as "45 s" or "38 min", or "-" when t < 0; buf. */
const char *progress_duration(char *buf, size_t size, double t);

/*
 * Parse progress text (name for messages) into p; 0, or with *cause an
 * allocated "NAME:LINE: message" and p empty -1 if it is damaged, -2 if
 * it is of a later version with a line this steerlab does not know.
 */
int progress_parse(struct progress *, const char *name, const char *buf,
	    size_t len, char **cause);
/* The file text of p; allocated. */
char *progress_format(const struct progress *);
void progress_free(struct progress *);

/*
 * Why a lesson's progress could not be written to the progress file (a
 * full disk), or NULL: the program says it again at its end and exits 1.
 */
const char *progress_unsaved(const struct session *);

#endif /* STEERLAB_PROGRESS_H */
