/*
 * lesson-int.h -- what the lesson files share inside the lesson player:
 * the parsed form of a lesson (steps of items) and of its expressions
 * (trees of nodes), and the functions that parse and evaluate those.
 * Nothing outside lesson*.c includes it; lesson.h is the API.
 *
 *	lesson.c	finding lessons by name, --list-lessons, accessors
 *	lesson-parse.c	reading a lesson file into steps
 *	lesson-expr.c	the expression language and its functions
 *	lesson-text.c	the text a student reads, its values filled in
 *	lesson-play.c	playing a step on a session, the lesson player
 */

#ifndef STEERLAB_LESSON_INT_H
#define STEERLAB_LESSON_INT_H

#include <stddef.h>

#include "lesson.h"
#include "tui/param.h"
#include "tui/readout.h"
#include "tui/units.h"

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
};

/* What a name in an expression stands for: one of the three. */
struct nameref {
	const struct builtin *bi;	/* a built-in */
	const struct param *par;	/* a parameter */
	const struct readout *ro;	/* a readout */
};

struct node {
	enum node_kind kind;
	int op;		/* N_BIN: the character; N_CMP: cmp_op */
	int rel;	/* N_CMP: tolerance in percent */
	double num;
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
};

struct evalctx {
	struct lesson *l;
	struct session *s;
	int nbound;
	const char *bname[EXPR_BOUND];
	double bval[EXPR_BOUND];
	long work;	/* nodes evaluated, against EXPR_WORK_MAX */
	char *cause;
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
	int task;	/* index of the task item, or -1 */
};

struct lesson {
	char *name;
	char *path;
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
};

/* lesson-expr.c */

/*
 * Parse text as an expression (cond = 0) or a condition (cond = 1); the
 * names of l's let: lines so far may be used.  Returns the tree, or NULL
 * with *cause allocated.
 */
struct node *expr_parse(struct lesson *l, const char *text, int cond,
		    char **cause);
/* Evaluate a tree on c->s; on failure -1 and c->cause says why. */
int expr_eval(struct evalctx *c, const struct node *n,
		    double *v);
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
/* The unit n's value is naturally shown in ("deg/s"), or "" for SI. */
const char *expr_unit(const struct lesson *l, const struct node *n);
/* The index of l's let: variable name (len bytes), or -1. */
int lesson_var_find(const struct lesson *l, const char *name,
		    size_t len);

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

#endif /* STEERLAB_LESSON_INT_H */
