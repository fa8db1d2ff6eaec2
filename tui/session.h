/*
 * session.h -- the state a student works on: the vehicle, the steer law,
 * the speed and the step, and what the last command computed.  Every face
 * of steerlab (REPL, batch, TUI, lessons) acts on one struct session
 * through cmd_execute().
 *
 * The options main() parsed from the command line live in s->opts, for
 * the code that acts on them later (resume, transcripts, the screen).
 *
 * All of a program's state is here or reached from here, but for what
 * the C library, ncurses, readline and signal handling keep per process
 * and call back into without a context pointer:
 *
 *	signals.c	what a handler has seen, and the terminal to give
 *			back: a handler and atexit() reach only file scope;
 *	repl.c,		the line handed over and the session to complete
 *	screen/cmdline.c  for: readline's callback interface and its
 *			completion hooks take no context; cmdline.c also
 *			queues the keys it feeds readline, and repl.c notes
 *			a SIGINT;
 *	complete.c	the candidates readline's generator hands out, one
 *			per call with no context;
 *	crt.c		ncurses' SCREEN and input pad, the attributes of its
 *			one terminal, and the signal masks and actions its
 *			wait swaps in and gives back;
 *	out.c		the first error writing stdout, which the atexit()
 *			close reports.
 */

#ifndef STEERLAB_SESSION_H
#define STEERLAB_SESSION_H

#include "model/model.h"

/* A lesson directory: as it was given, and its real path (policy.h). */
struct lesson_dir {
	char *path;
	char *real;		/* NULL while it does not exist */
	const char *origin;	/* who named it: "--lesson-dir", ... */
};

/*
 * Where lessons are looked for (policy.h): those a person gave with
 * --lesson-dir, then the ones policy_find_lesson_dirs() adds.
 */
struct lesson_dirs {
	struct lesson_dir *given;	/* --lesson-dir, in order */
	int ngiven;
	struct lesson_dir *found;	/* the environment and defaults */
	int nfound;
	int ready;			/* found is filled */
};

/* What the command line asked for; all zero/NULL by default. */
struct opts {
	int resume;		/* --resume: restore the resume file first */
	const char *record;	/* --record FILE: keep a transcript, or NULL */
	int ascii;		/* --ascii: only ASCII in plots and screen */
	int mono;		/* --mono or NO_COLOR: no colour */
	const char *lesson;	/* --lesson NAME, or NULL */
	int check;		/* --check: play the lesson headless */
	int verbose;		/* --verbose: a lesson's checks as written */
	int batch;		/* commands from -c, -f or a pipe */
	int exit_on_error;	/* -e: stop at the first failed command */
	int screen;		/* the full screen is up: stderr is not free */
	const char *handin;	/* the hand-in box (--handin-dir or
				   STEERLAB_HANDIN), or NULL */
	struct lesson_dirs dirs;	/* --lesson-dir, STEERLAB_LESSONS and
					   the defaults */
	long long started;	/* when steerlab started, for a hand-in's
				   record [s since 1970]; 0: not noted */
};

struct lesson;

/* The lesson being played, at the prompt or in the full screen. */
#define LESSON_CHECKS_MAX	64	/* expectations of a step noted */
#define SESSION_CMDS		64	/* commands whose last run is kept */

struct lesson_player {
	struct lesson *lesson;			/* or NULL */
	int step;				/* the current step, 0-based */
	int busy;				/* a step is running: lessons do not nest */
	int pos;				/* the step's next item to play */
	int waiting;				/* pos is a question waiting for answer */
	int tries;				/* wrong answers to it so far */
	int hint_shown;				/* its hint has been shown */
	int task_hints;				/* hints of the task shown */
	int failed;				/* expectations of the step that failed */
	char checks[LESSON_CHECKS_MAX + 1];	/* '+' and '-' */

	/* The state a task started from, for its only: and ran: lines. */
	unsigned long task_cmds;	/* session ncmds then */
	struct veh_params task_veh;
	struct law task_law;
	double task_u, task_df, task_f_lag;
};

/*
 * How far a session is restricted (policy.h): not at all; a lab account,
 * which writes only its own state files; a kiosk, which writes nothing;
 * the replay of someone's transcript, which writes nothing either.
 */
enum {
	RESTRICT_OFF,
	RESTRICT_LAB,
	RESTRICT_STRICT,
	RESTRICT_REPLAY
};

/*
 * A pinned car (pin.h): everything of the car that a plot computes
 * with, but not the operating point (u, df), which belongs to the
 * experiment.
 */
#define SESSION_PINS	8
#define PIN_LABEL_MAX	15	/* bytes of a label */

struct pin {
	char label[PIN_LABEL_MAX + 1];
	struct veh_params veh;
	struct law law;
	double W;		/* vehicle width [m] */
	double tyre;		/* 0 linear, 1 fiala */
	double mu_f, mu_r;	/* peak friction coefficients [-] */
	char preset[32];	/* the preset it was, or "" */
};

struct drv_set;		/* drive.h */
struct record;		/* lab/record.h */
struct crs_set;		/* course.h */
struct cmd_hook;	/* cmd.h */
struct progress_keep;	/* lab/progress.h */

struct session {
	struct veh_params veh;
	struct law law;
	double u;				/* forward speed [m/s] */
	double df;				/* front steer step amplitude [rad] */
	double f_lag;				/* frequency of the phase-lag readouts [Hz] */
	double t_end;				/* end of the step plots' time axis [s]; 0: from the response */
	double W;				/* vehicle width, for the courses [m] */
	double tyre;				/* the tyre model: 0 linear, 1 fiala (param_table's choice) */
	double mu_f, mu_r;			/* peak friction coefficients [-] */
	char preset[32];			/* last preset loaded, or "" */
	int dirty;				/* changed since last save */
	int restricted;				/* RESTRICT_*: which files it may touch */
	int lesson_cmd;				/* running a command of a lesson pack */
	const char *lesson_root;		/* running a lesson's command: its directory's real path */
	struct mdl_readouts ro;			/* readouts of the current state */
	int ro_ok;				/* ro is valid */
	const char *ro_why;			/* why not, when !ro_ok */
	struct dataset *last;			/* last table computed, for export */
	struct drv_set *drive;			/* last drive: for car and the car view */
	struct record *record;			/* the transcript, once one was started */
	struct crs_set *course;			/* last drive of a course: for the car view */
	int course_last;			/* the last drive was of a course */
	double u_fastest;			/* the session's law's last --fastest [m/s]; NAN: none */
	struct pin pins[SESSION_PINS];		/* pinned cars, oldest first */
	int npins;
	struct progress_keep *progress;		/* beside the progress file, or NULL */
	const struct cmd_hook *hook;		/* around every command, or NULL */
	int cmd_nest;				/* commands running, one inside another */
	struct opts opts;			/* the command-line options */
	struct lesson_player player;		/* lesson_player_*() in lesson.h */
	unsigned long ncmds;			/* commands run without error */
	unsigned long cmd_ran[SESSION_CMDS];	/* ncmds after each */
};

/*
 * The paper's conditions: Table 1, front steer only, 25 m/s, 1 deg, with
 * the readouts computed (the phase lags at MDL_F_EQ).  Clears everything else, opts included.
 */
void session_init(struct session *);
/* Recompute the readouts after any change of state. */
void session_update(struct session *);
/* The session's tyre for the model. */
void session_tyre(const struct session *, struct tyre *);
/*
 * The tyre for a title: "" for the paper's linear tyre, else
 * ", fiala tyres, mu_f = 1, mu_r = 0.8".
 */
void session_tyre_text(const struct session *, char *, size_t);

#endif /* STEERLAB_SESSION_H */
