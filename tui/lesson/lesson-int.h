/*
 * lesson-int.h -- what the lesson files share inside the lesson player:
 * the parsed form of a lesson (steps of items) and of its expressions
 * (trees of nodes), and the functions that parse and evaluate those.
 * Nothing outside lesson*.c includes it; lesson.h is the API.
 *
 *	lesson.c	finding lessons by name, --list-lessons, accessors
 *	lesson-parse.c	reading a lesson file into steps, line by line
 *	lesson-dir.c	its directives (lesson-parse.h is theirs)
 *	lesson-expr.c	parsing the expression language into trees
 *	lesson-dim.c	the dimension of an expression, and its unit
 *	lesson-func.c	the names and functions an expression may use
 *	lesson-eval.c	evaluating a tree on the session
 *	lesson-text.c	the text a student reads, its values filled in
 *	lesson-play.c	the item walk: playing a step's items in order
 *	lesson-grade.c	judging expectations, answers and tasks
 *	lesson-check.c	a lesson played whole without a person (--check)
 *	lesson-player.c	the session's lesson player
 */

#ifndef STEERLAB_LESSON_INT_H
#define STEERLAB_LESSON_INT_H

#include <stddef.h>

#include "lesson.h"
#include "tui/param.h"
#include "tui/readout.h"
#include "tui/units.h"
#include "tui/lab/progress.h"

#define LESSON_SUFFIX	".lesson"
#define EXPR_ARGS	4	/* most arguments a function takes */
#define EXPR_BOUND	2	/* nested solve() variables: each costs 200 runs */
#define EXPR_WORK_MAX	2000000	/* terms one step's expressions may evaluate */
#define EXPR_CALL_WORK	32	/* what a function call counts for */

/* ------------------------------------------------------------ expressions */

enum node_kind {
	N_NUM,		/* a number */
	N_BUILTIN,	/* a parameter, readout or constant */
	N_VAR,		/* a let: value or solve() variable */
	N_NEG,
	N_BIN,		/* + - * / ^ */
	N_CALL,		/* a function of evaluated arguments */
	N_SOLVE,	/* solve(NAME, LO, HI, EXPR) */
	N_EXISTS,	/* exists(NAME) */
	N_CMP,		/* a comparison, possibly with a tolerance */
	N_AND,
	N_OR
};

enum cmp_op { OP_LT, OP_LE, OP_GT, OP_GE, OP_EQ, OP_NE };

struct evalctx;
typedef int (*func_fn)(struct evalctx *, const double *, int, double *);

struct func {
	const char *name;
	int lower, upper;	/* argument counts */
	func_fn fn;
	const char *usage;
	int sim;		/* runs the model: a measured number */
	const char *unit;	/* the unit a value is shown in, or "" */
};

/* Where an expression's numbers come from (expr_sources). */
#define SRC_SIM		0x1	/* a simulation: a response, a test, a fit */
#define SRC_READOUT	0x2	/* a readout of the model */
#define SRC_PARAM	0x4	/* a parameter of the car or the experiment */
#define SRC_STUDENT	0x8	/* a prediction or an answer */

struct builtin {
	const char *name;
	int		(*get)(struct evalctx *, double *);	/* or NULL */
	const char *readout;					/* else: the readout this names */
	const char *unit;	/* what its SI value is shown in, "" none */
};

/* What a name in an expression stands for: one of the three. */
struct nameref {
	const struct builtin *bi;	/* a built-in */
	const struct param *par;	/* a parameter */
	const struct readout *ro;	/* a readout */
};

/*
 * A dimension: exponents of kg, m and s, and of two flavours SI counts
 * as pure numbers, the radian and "per g", which pick how a value is
 * shown (rad/s in deg/s, rad/g in deg/g).  A bare number is free: it
 * takes the dimension of what it is added to or compared with; in a
 * product it may be a factor or a quantity in SI (M*a*25^2, 25 m/s
 * squared), so a product with one is soft: a guess, shown in no unit
 * of its own and never refused (1/R is no guess: a one is a one).
 */
#define DIM_KG		0
#define DIM_M		1
#define DIM_S		2
#define DIM_RAD		3
#define DIM_PERG	4
#define DIM_NBASE	3	/* the exponents that must agree */
#define DIM_NE		5

enum dim_kind { DIM_UNKNOWN, DIM_FREE, DIM_KNOWN };

struct dim {
	enum dim_kind kind;
	int soft;	/* a bare number multiplies it: a guess */
	int one;	/* DIM_FREE: the number 1 */
	signed char e[DIM_NE];
	const struct unit *hint;	/* the unit a name is shown in, or NULL */
};

struct node {
	enum node_kind kind;
	int op;		/* N_BIN: the character; N_CMP: cmp_op */
	int rel;	/* N_CMP: tolerance in percent */
	double num;	/* N_NUM: SI */
	const struct unit *unit;	/* N_NUM: the unit written after it */
	int off, len;	/* where it is in the text parsed */
	char *name;		/* N_VAR, N_SOLVE, N_EXISTS, N_BUILTIN */
	struct nameref ref;	/* N_BUILTIN, N_EXISTS */
	const struct func *fn;	/* N_CALL */
	int nargs;
	struct node *arg[EXPR_ARGS];	/* operands, arguments, tolerance */
};

/* A captured value. */
struct var {
	char *name;
	double value;
	int set;
	int src;		/* SRC_* of its expression */
	const char *unit;	/* the unit it is shown in, or "" */
	struct dim dim;		/* its dimension */
};

struct evalctx {
	struct lesson *l;
	struct session *s;
	int nbound;
	const char *bname[EXPR_BOUND];
	double bval[EXPR_BOUND];
	long work;	/* nodes evaluated, against EXPR_WORK_MAX */
	char *cause;
	/* A quantity with no value in this state, said for a student. */
	char missing[160];
};

/* ----------------------------------------------------------------- lessons */

enum item_kind {
	IT_TEXT,	/* a narration paragraph */
	IT_CMD,		/* a command */
	IT_LET,
	IT_EXPECT,
	IT_FIGURE,	/* figure N: or table N: */
	IT_TASK,
	IT_HINT,
	IT_UNTIL,
	IT_SOLUTION,
	IT_PREDICT,	/* predict: NAME [UNIT]: QUESTION */
	IT_ASK,		/* ask: NAME [UNIT]: QUESTION, with answer: */
	IT_COMPARE	/* compare: NAME with EXPR */
};

struct item {
	enum item_kind kind;
	const char *file;	/* owned by the lesson */
	int line;
	char *text;		/* as written, after the keyword */
	char *tags;		/* expect: "(8) (9)"; figure: "8a" */
	char *var;		/* let:, predict:, ask:, compare: the name */
	struct node *expr;	/* ask: the answer: expression */
	int covers;		/* expect: compares a measurement */

	/* predict: and ask: */
	const struct unit *unit;	/* the answer's unit, or NULL for SI */
	struct node *tol;		/* ask: the answer's tolerance */
	int rel;			/* ask: tol is in percent */
	char *hint;			/* ask: */
	char *solution;			/* ask: how it is worked out */
	double example;			/* predict: the example: answer [SI] */
	int has_example;

	/* task: */
	char *only;	/* what the student may change, or NULL */
	char *ran;	/* commands that must have run, or NULL */
};

struct step {
	char *heading;
	struct item *item;
	int n, cap;
	char *text;	/* its text as written */
	char *shown;	/* as last played, values filled in */
	int shown_prev;	/* the kind of shown's last piece */
	char *explain;	/* the text right after its last compare: */
	int explaining;	/* the items played last are that text */
	int task;	/* index of the task item, or -1 */
	size_t task_end; /* shown's length up to its task, hints after */
};

struct lesson {
	char *name;
	char *path;
	char *root;	/* the real path of its directory */
	int by_name;	/* found in the lesson directories */
	char *title;
	struct step *step;
	int nsteps, cap;
	char **file;	/* every file read, for item->file */
	int nfiles;
	struct var *var;
	int nvars;
	char *error;
	int nchecks;	/* checks played, for the summary */
	int nfailed;
	int minutes;		/* time: the expected time, or 0 */
	char covered[43];	/* (N) compared with the simulation */
	char sha[PROGRESS_SHA_LEN + 1];	/* of its text, as progress keeps it */
};

/* lesson-func.c */

/* What name stands for: 0 with *ref filled, or -1 for no such name. */
int builtin_find(const char *name, struct nameref *ref);
/* Is name a parameter, readout or built-in? */
int builtin_known(const char *name);
/* The unit of built-in name (not a parameter or readout), or "". */
const char *builtin_unit(const char *name);
/*
 * The SI value of name (as ref resolves it) in the current state; -1
 * with c->cause set when the readout does not exist here.
 */
int builtin_eval(struct evalctx *c, const char *name,
		    const struct nameref *ref, double *v);
/* The function called name, or NULL. */
const struct func *func_find(const char *name);

/* lesson-expr.c */

/*
 * Parse text as an expression (cond = 0) or a condition (cond = 1); the
 * names of l's let: lines so far may be used.  Returns the tree, or NULL
 * with *cause allocated.
 */
struct node *expr_parse(struct lesson *l, const char *text, int cond,
		    char **cause);
void expr_free(struct node *);
/* The spelling of a comparison operator ("<=") */
const char *expr_cmp_name(int op);
/* May name not be a let: name (a parameter, readout, function, keyword)? */
int expr_name_taken(const char *name);
/* Where the numbers of n come from: SRC_* bits. */
int expr_sources(const struct lesson *l, const struct node *n);
/* Are the two trees the same expression? */
int expr_same(const struct node *, const struct node *);
/* The unit called name exactly ("deg/s"), of any dimension, or NULL. */
const struct unit *lesson_unit(const char *name);
/* The index of l's let: variable name (len bytes), or -1. */
int lesson_var_find(const struct lesson *l, const char *name,
		    size_t len);

/* lesson-dim.c */

/* The dimension of unit u (NULL: unknown), and of the unit called name. */
struct dim dim_of_unit(const struct unit *u);
struct dim dim_of_name(const char *name);
/* May values of dimensions a and b be added or compared? */
int dim_agree(const struct dim *a, const struct dim *b);
/*
 * The unit a value of dimension d is shown in ("deg/s"), or "" for a
 * pure number or a dimension that cannot be told.
 */
const char *dim_unit(const struct dim *d);
/* The SI unit of d as save files write it ("rad/g"), or "" for none. */
const char *dim_si(const struct dim *d);
/* How a message names d: "a gradient (deg/g)", with the unit if unit. */
void dim_say(char *buf, size_t len, const struct dim *d, int unit);
/*
 * May a value named ta, of dimension a, stand for one named tb of b (an
 * answer for its question's unit)?  0, or -1 with *cause naming both.
 */
int dim_pair(const char *ta, const struct dim *a, const char *tb,
		    const struct dim *b, char **cause);
/*
 * The dimension of n, parsed from text (NULL: no message wanted): 0
 * with *d (when d is not NULL), or -1 with *cause allocated when two
 * sides of a sum or comparison differ ("K == 4 m: K is a gradient
 * (deg/g), 4 m is a length").
 */
int expr_dim(const struct lesson *l, const struct node *n,
		    const char *text, struct dim *d, char **cause);
/* The unit n's value is shown in ("deg/s"), or "" when none can be told. */
const char *expr_unit(const struct lesson *l, const struct node *n);

/* lesson-eval.c */

/* Evaluate a tree on c->s; on failure -1 and c->cause says why. */
int expr_eval(struct evalctx *c, const struct node *n,
		    double *v);

/* lesson-parse.c */

/*
 * Parse the lesson at path, named name, for s (whose restricted mode
 * decides which includes may be read).  NULL with *cause allocated
 * "FILE:LINE: message" on failure.
 */
struct lesson *lesson_parse(const struct session *s, const char *path,
		    const char *name, char **cause);

/* lesson-text.c */

/*
 * Fill in the {EXPR} parts of a command (command set) or of a text a
 * person reads: the value in full ("%.17g") in a command; in a text as
 * fmt_num shows it, or to N significant digits for {EXPR:N}; "{{" and
 * "}}" are a brace.  With c NULL the parts are only parsed, with the
 * names of l so far (a lesson is checked as it loads); else they are
 * evaluated on c.  0 with *res allocated (unless res is NULL), or -1
 * with *cause allocated ("in {K/dg}: unknown name dg").
 */
int text_interp(struct lesson *l, struct evalctx *c,
		    const char *text, int command, char **res, char **cause);
/* The piece of a step's text item it shows with text, or NULL. */
char *text_piece(const struct item *it, const char *text);
/*
 * Append piece (taken over; NULL adds nothing) of item it to the step
 * text *t (NULL is empty), whose last piece was an item of kind *prev.
 */
void text_add(char **t, int *prev, const struct item *it,
		    char *piece);
/*
 * Print text on o wrapped at 76 columns, or at the output's width when
 * that is narrower (a pop-up), with a prefix on its first line and the
 * others indented as far.
 */
void text_wrap(struct out *o, const char *prefix, const char *text);

/* lesson-play.c */

struct lesson_answers;

/* Record a run-time error at an item and show it; -1. */
int play_fail(struct lesson *l, const struct item *it, struct out *o,
		    const char *msg);
/*
 * The text of item it (what its keyword, or NULL) with its {EXPR} parts
 * filled in, allocated; NULL after play_fail.
 */
char *play_text(struct evalctx *c, const struct item *it, const char *what,
		    const char *text, struct out *o);
/* Set up an evaluation context. */
void play_ctx(struct evalctx *c, struct lesson *l, struct session *s);
/* Give lesson variable name the value v. */
void play_set_var(struct lesson *l, const char *name, double v);
/*
 * Play step i from item from on, the questions answered by ans (NULL: a
 * person answers): the index of the question it stopped at, the number
 * of items when the step is over, or -1.
 */
int play_items(struct lesson *l, int i, int from, struct session *s,
		    struct out *o, int narrate, const struct lesson_answers *ans,
		    struct lesson_result *r);
/* Play step i whole, the questions answered by ans; as lesson_step_play. */
int play_step(struct lesson *l, int i, struct session *s, struct out *o,
		    int narrate, const struct lesson_answers *ans,
		    struct lesson_result *r);

/* lesson-grade.c */

/* v (SI) in unit ("4.565 deg/s"); a student's (typed) in plain digits. */
void grade_value(char *buf, size_t len, double v, const char *unit,
		    int typed);
/* A student's answer v (SI) to it as typed, in unit typed (NULL: its own). */
void grade_typed(char *buf, size_t len, const struct item *it, double v,
		    const struct unit *typed);
/*
 * Are a lesson's checks shown as written, their let: values and the
 * file and line of a failure too (--verbose, --check)?  Else a student
 * sees only what each check found.
 */
int grade_verbose(const struct session *);
/* Evaluate an expect: or until: item; 1 passed, 0 failed, -1 error. */
int grade_check(struct evalctx *c, const struct item *it, struct out *o,
		    const char *word);
/*
 * The units the two sides of comparison n are shown in: each its own,
 * or, of one dimension, both in the unit of the side that has one.
 */
void grade_units(const struct lesson *l, const struct node *n,
		    const char **ux, const char **uy);
/* Note one expectation's outcome in r. */
void grade_note(struct lesson_result *r, int passed);
/* A student's answer v in unit u (NULL: the question's) as SI; 0 or -1. */
int grade_answer_si(const struct item *it, double v, const struct unit *u,
		    double *si, char **cause);
/* The right answer of ask: item it and its tolerance, both SI. */
int grade_right(struct evalctx *c, const struct item *it, double *right,
		    double *tol);
/* Is answer v to ask: item it right?  1 yes, 0 no, -1 error. */
int grade_answer(struct evalctx *c, const struct item *it, double v);
/* Show how ask: item it is worked out (its solution: line); 0 or -1. */
int grade_worked(struct evalctx *c, const struct item *it, struct out *o,
		    const char *prefix);
/* compare: NAME with EXPR: what the student predicted, and the model. */
int grade_compare(struct evalctx *c, const struct item *it, struct out *o);
/* Evaluate the until: lines of step i's task: 1 all hold, 0 not, -1. */
int grade_until(struct lesson *l, int i, struct session *s, struct out *o);
/*
 * Check the task of step i on the student's state s: 0 done (or no
 * task), 1 not yet (o says what is still wrong), -1 on error.
 */
int grade_task(struct lesson *l, int i, struct session *s, struct out *o);
/*
 * Do the only: and ran: lines of task hold against the state the task
 * started from (s->player's task_* fields)?  1, or 0 with o saying what
 * broke them and, for a change only: does not allow, how to undo it.
 */
int grade_rules(const struct item *task, struct session *s, struct out *o);

/* lesson-check.c */

/* The perfect student: the lesson's own answers and examples. */
extern const struct lesson_answers check_perfect;
/*
 * Answer question it, asked as text, without a person: as the perfect
 * student or from a student's answers.  0, or -1 on an error; r->wrong
 * counts a wrong answer, r->unanswered one the student did not give.
 */
int check_answer(struct evalctx *c, const struct item *it, const char *text,
		    struct out *o, const struct lesson_answers *ans,
		    struct lesson_result *r);

/* lesson-player.c */

/* Record what the current step came to in the student's progress. */
void player_mark(struct session *s, const struct lesson_result *r,
		    struct out *o);
/* The step's task starts: keep the state for its only: and ran: lines. */
void player_task_start(struct session *s);

#endif /* STEERLAB_LESSON_INT_H */
