/*
 * lesson.c -- lesson files: finding them, parsing them into steps, and
 * playing a step on a session.
 *
 * A lesson file is read line by line.  A line is one of: a comment
 * ("# ..."), a blank line (ends a paragraph), a heading ("== Title"), a
 * pause ("---"), a command ("> set u 25"), a directive ("keyword: ..."),
 * or narration (anything else).  Headings and pauses separate steps.
 * The directives are title, include, let, expect, figure, table, task,
 * hint, until and solution.  let, expect and until hold expressions in a
 * small language evaluated here on the session: arithmetic over numbers,
 * the session's parameters and readouts, captured values, and functions
 * that run the model (a response at a time, a virtual test's fitted
 * slope, eigenvalues, a root found by bisection).  Everything the
 * expressions see comes from the model; nothing is computed twice here.
 *
 * Parse errors and run-time errors are "FILE:LINE: message".
 */

#include "config.h"

#include <sys/stat.h>

#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "model/model.h"

#include "cmd.h"
#include "fmt.h"
#include "lesson.h"
#include "param.h"
#include "progress.h"
#include "readout.h"
#include "statefile.h"
#include "util.h"

#define LESSON_SUFFIX	".lesson"
#define LESSON_DEPTH	8	/* deepest include nesting */
#define LESSON_DIRS	32	/* --lesson-dir directories kept */
#define LESSON_WRAP	76	/* transcript narration width */
#define EXPR_ARGS	4	/* most arguments a function takes */
#define EXPR_BOUND	2	/* nested solve() variables: each costs 200 runs */
#define EXPR_DEPTH	64	/* deepest nesting of parentheses and calls */
#define VTEST_LEVELS	11	/* Ay/g levels of a virtual test */
#define VTEST_AYMAX	0.5	/* highest Ay/g of a virtual test, as in the paper */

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
	const char	*name;
	int		 lower, upper;	/* argument counts */
	func_fn		 fn;
	const char	*usage;
};

struct builtin {
	const char	*name;
	int		(*get)(struct evalctx *, double *);	/* or NULL */
	const char	*readout;	/* else: the readout this names */
};

/* What a name in an expression stands for: one of the three. */
struct nameref {
	const struct builtin	*bi;	/* a built-in */
	const struct param	*par;	/* a parameter */
	const struct readout	*ro;	/* a readout */
};

struct node {
	enum node_kind	 kind;
	int		 op;		/* N_BIN: the character; N_CMP: cmp_op */
	int		 rel;		/* N_CMP: tolerance in percent */
	double		 num;
	char		*name;		/* N_VAR, N_SOLVE, N_EXISTS, N_BUILTIN */
	struct nameref	 ref;		/* N_BUILTIN, N_EXISTS */
	const struct func *fn;		/* N_CALL */
	int		 nargs;
	struct node	*arg[EXPR_ARGS];	/* operands, arguments, tolerance */
};

/* A captured value. */
struct var {
	char	*name;
	double	 value;
	int	 set;
};

struct evalctx {
	struct lesson	*l;
	struct session	*s;
	int		 nbound;
	const char	*bname[EXPR_BOUND];
	double		 bval[EXPR_BOUND];
	char		*cause;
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
	IT_SOLUTION
};

struct item {
	enum item_kind	 kind;
	const char	*file;		/* owned by the lesson */
	int		 line;
	char		*text;		/* as written, after the keyword */
	char		*tags;		/* expect: "(8) (9)"; figure: "8a" */
	char		*var;		/* let: the name */
	struct node	*expr;
};

struct step {
	char		*heading;
	struct item	*item;
	int		 n, cap;
	char		*text;		/* narration, built after parsing */
	int		 task;		/* index of the task item, or -1 */
};

struct lesson {
	char		*name;
	char		*path;
	char		*title;
	struct step	*step;
	int		 nsteps, cap;
	char		**file;		/* every file read, for item->file */
	int		 nfiles;
	struct var	*var;
	int		 nvars;
	char		*error;
	int		 nchecks;	/* checks played, for the summary */
	int		 nfailed;
};

/* The parser's state while reading one lesson and its includes. */
struct parser {
	struct lesson	*l;
	char		*heading;	/* heading in force */
	int		 newstep;	/* the next item starts a step */
	char		*para;		/* paragraph being collected */
	const char	*para_file;
	int		 para_line;
	int		 intask;	/* after task: in this step */
	char		*stack[LESSON_DEPTH + 1];	/* real paths being read */
	int		 depth;
	char		*cause;
};

static char	*lesson_dirs[LESSON_DIRS];
static int	 lesson_ndirs;
static int	 lesson_restricted;

static int	 expr_eval(struct evalctx *, const struct node *, double *);
static void	 node_free(struct node *);

/* --------------------------------------------------------- the search path */

void
lesson_add_dir(const char *dir)
{
	if (lesson_ndirs < LESSON_DIRS)
		lesson_dirs[lesson_ndirs++] = xstrdup(dir);
}

void
lesson_set_restricted(int on)
{
	lesson_restricted = on;
	progress_set_restricted(on);
}

/* Append dir to a growing NULL-terminated list, unless it is empty. */
static void
dirs_push(char ***v, int *n, const char *dir)
{
	if (dir == NULL || *dir == '\0')
		return;
	*v = xrealloc(*v, (size_t)(*n + 2) * sizeof **v);
	(*v)[(*n)++] = xstrdup(dir);
	(*v)[*n] = NULL;
}

/*
 * The lesson directories in search order: --lesson-dir, STEERLAB_LESSONS,
 * the package data directory, and for a program run from its build
 * directory the lessons/ directory beside it.
 */
static char **
dirs_get(void)
{
	char **v = NULL, *env, *p, *next, exe[PATH_MAX], *slash;
	int i, n = 0;
	ssize_t len;

	for (i = 0; i < lesson_ndirs; i++)
		dirs_push(&v, &n, lesson_dirs[i]);
	if ((env = getenv("STEERLAB_LESSONS")) != NULL) {
		env = xstrdup(env);
		for (p = env; p != NULL; p = next) {
			if ((next = strchr(p, ':')) != NULL)
				*next++ = '\0';
			dirs_push(&v, &n, p);
		}
		free(env);
	}
	dirs_push(&v, &n, PKGDATADIR);
	len = readlink("/proc/self/exe", exe, sizeof exe - 1);
	if (len > 0 && !lesson_restricted) {
		exe[len] = '\0';
		if ((slash = strrchr(exe, '/')) != NULL) {
			strcpy(slash, "/lessons");
			if (access(exe, R_OK | X_OK) == 0)
				dirs_push(&v, &n, exe);
		}
	}
	if (v == NULL)
		v = xcalloc(1, sizeof *v);
	return (v);
}

/* Free a NULL-terminated list of strings. */
static void
strv_free(char **v)
{
	int i;

	if (v == NULL)
		return;
	for (i = 0; v[i] != NULL; i++)
		free(v[i]);
	free(v);
}

/* Is name a plausible lesson name: letters, digits, '-', '_', '.'? */
static int
name_valid(const char *name)
{
	const char *p;

	if (*name == '\0' || *name == '.')
		return (0);
	for (p = name; *p != '\0'; p++) {
		if (!isalnum((unsigned char)*p) && strchr("-_.", *p) == NULL)
			return (0);
	}
	return (1);
}

/* Order strings for qsort. */
static int
strp_cmp(const void *a, const void *b)
{
	return (strcmp(*(char *const *)a, *(char *const *)b));
}

char **
lesson_names(void)
{
	char **dirs = dirs_get(), **v = NULL, *name;
	struct dirent *de;
	struct stat sb;
	size_t len, slen = strlen(LESSON_SUFFIX);
	int i, j, n = 0;
	DIR *d;
	char *path;

	for (i = 0; dirs[i] != NULL; i++) {
		if ((d = opendir(dirs[i])) == NULL)
			continue;
		while ((de = readdir(d)) != NULL) {
			len = strlen(de->d_name);
			if (len <= slen ||
			    strcmp(de->d_name + len - slen, LESSON_SUFFIX) != 0)
				continue;
			name = xstrndup(de->d_name, len - slen);
			xasprintf(&path, "%s/%s", dirs[i], de->d_name);
			if (!name_valid(name) || stat(path, &sb) != 0 ||
			    !S_ISREG(sb.st_mode)) {
				free(name);
				free(path);
				continue;
			}
			free(path);
			for (j = 0; j < n; j++) {
				if (strcmp(v[j], name) == 0)
					break;
			}
			if (j < n) {
				free(name);
				continue;
			}
			v = xrealloc(v, (size_t)(n + 2) * sizeof *v);
			v[n++] = name;
			v[n] = NULL;
		}
		closedir(d);
	}
	strv_free(dirs);
	if (v == NULL)
		return (xcalloc(1, sizeof *v));
	qsort(v, (size_t)n, sizeof *v, strp_cmp);
	return (v);
}

void
lesson_names_free(char **v)
{
	strv_free(v);
}

/* The file of lesson name in the first directory that has it, or NULL. */
static char *
lesson_find_exact(const char *name)
{
	char **dirs = dirs_get(), *path;
	struct stat sb;
	int i;

	for (i = 0; dirs[i] != NULL; i++) {
		xasprintf(&path, "%s/%s%s", dirs[i], name, LESSON_SUFFIX);
		if (stat(path, &sb) == 0 && S_ISREG(sb.st_mode)) {
			strv_free(dirs);
			return (path);
		}
		free(path);
	}
	strv_free(dirs);
	return (NULL);
}

/* The part of a name after its "NN-" number, or the name. */
static const char *
name_bare(const char *name)
{
	const char *p = name;

	while (isdigit((unsigned char)*p))
		p++;
	if (p != name && *p == '-')
		return (p + 1);
	return (name);
}

/*
 * Resolve a lesson name: exact, then a unique prefix, then a unique name
 * without its number.  Returns the path and sets *found to the full name.
 */
static char *
lesson_resolve(const char *want, char **found, char **cause)
{
	char **names, *path, *list = NULL, *tmp;
	int i, n = 0, pass;
	const char *hit = NULL;

	if ((path = lesson_find_exact(want)) != NULL) {
		*found = xstrdup(want);
		return (path);
	}
	names = lesson_names();
	for (pass = 0; pass < 2 && n == 0; pass++) {
		for (i = 0; names[i] != NULL; i++) {
			if (pass == 0 ? strncmp(names[i], want,
			    strlen(want)) != 0 :
			    strcmp(name_bare(names[i]), want) != 0)
				continue;
			hit = names[i];
			if (list == NULL)
				list = xstrdup(names[i]);
			else {
				xasprintf(&tmp, "%s, %s", list, names[i]);
				free(list);
				list = tmp;
			}
			n++;
		}
	}
	if (n == 1) {
		*found = xstrdup(hit);
		path = lesson_find_exact(hit);
	} else if (n > 1)
		xasprintf(cause, "ambiguous lesson name %s: could be %s",
		    want, list);
	else
		xasprintf(cause, "no lesson named %s (steerlab "
		    "--list-lessons shows them)", want);
	free(list);
	lesson_names_free(names);
	return (path);
}

/* Is the file at path inside one of the lesson directories? */
static int
path_in_dirs(const char *path)
{
	char **dirs = dirs_get(), real[PATH_MAX], dreal[PATH_MAX];
	size_t len;
	int i, yes = 0;

	if (realpath(path, real) == NULL) {
		strv_free(dirs);
		return (0);
	}
	for (i = 0; dirs[i] != NULL && !yes; i++) {
		if (realpath(dirs[i], dreal) == NULL)
			continue;
		len = strlen(dreal);
		if (strncmp(real, dreal, len) == 0 &&
		    (real[len] == '/' || dreal[len - 1] == '/'))
			yes = 1;
	}
	strv_free(dirs);
	return (yes);
}

/* --------------------------------------------------- the expression parser */

/*
 * The names an expression may use besides its own: every parameter of
 * param_table[] and every readout of readout_table[], both in SI, and the
 * built-ins below: constants, the vehicle's weight, and spellings of
 * readouts whose table name is not a name here (t*) or that lessons
 * have long used (kL).
 */
static int b_g(struct evalctx *c, double *v) { (void)c; *v = MDL_G; return (0); }
static int b_pi(struct evalctx *c, double *v) { (void)c; *v = MDL_PI; return (0); }
static int b_deg(struct evalctx *c, double *v) { (void)c; *v = MDL_PI / 180; return (0); }
static int b_W(struct evalctx *c, double *v) { *v = c->s->veh.M * MDL_G; return (0); }

static const struct builtin builtins[] = {
	{ "g", b_g, NULL }, { "pi", b_pi, NULL }, { "deg", b_deg, NULL },
	{ "W", b_W, NULL },
	{ "kL", NULL, "k_L" }, { "tstar", NULL, "t*" }, { "t_star", NULL, "t*" },
	{ NULL, NULL, NULL }
};

/* What name stands for: 0 with *ref filled, or -1 for no such name. */
static int
builtin_find(const char *name, struct nameref *ref)
{
	const struct builtin *b;

	memset(ref, 0, sizeof *ref);
	for (b = builtins; b->name != NULL; b++) {
		if (strcmp(b->name, name) != 0)
			continue;
		if (b->readout != NULL)
			ref->ro = readout_find(b->readout);
		else
			ref->bi = b;
		return (ref->ro != NULL || ref->bi != NULL ? 0 : -1);
	}
	if ((ref->par = param_find(name)) != NULL ||
	    (ref->ro = readout_find(name)) != NULL)
		return (0);
	return (-1);
}

/* Is name a parameter, readout or built-in? */
static int
builtin_known(const char *name)
{
	struct nameref ref;

	return (builtin_find(name, &ref) == 0);
}

/*
 * The SI value of a name (written as name) in the current state: a
 * parameter as the session holds it, a readout of the state as it is now,
 * or an error when the readout does not exist here.
 */
static int
builtin_eval(struct evalctx *c, const char *name, const struct nameref *ref,
    double *v)
{
	const char *none;
	double x;

	if (ref->bi != NULL)
		return (ref->bi->get(c, v));
	if (ref->par != NULL) {
		*v = *(const double *)((const char *)c->s + ref->par->off);
		return (0);
	}
	session_update(c->s);
	if (!c->s->ro_ok) {
		xasprintf(&c->cause, "%s: no readouts for this state (%s)",
		    name, c->s->ro_why != NULL ? c->s->ro_why : "unknown");
		return (-1);
	}
	if (readout_value(ref->ro, c->s, &x, &none) != 0) {
		xasprintf(&c->cause, "%s does not exist here (%s)", name, none);
		return (-1);
	}
	*v = x / ref->ro->mul;
	return (0);
}

/* ------------------------------------------------ functions of the model */

/* Fail a function with a message from the model. */
static int
fn_fail(struct evalctx *c, const char *what, const char *why)
{
	xasprintf(&c->cause, "%s: %s", what, why != NULL ? why : "failed");
	return (-1);
}

/* Speed and steer from optional arguments v[first], v[first + 1]. */
static int
fn_state(struct evalctx *c, const char *what, const double *v, int argc,
    int first, double *u, double *df)
{
	const char *why;

	*u = argc > first ? v[first] : c->s->u;
	*df = argc > first + 1 ? v[first + 1] : c->s->df;
	if (veh_validate_speed(*u, &why) != 0)
		return (fn_fail(c, what, why));
	return (0);
}

/* The step response prepared at the requested speed and steer. */
static int
fn_resp(struct evalctx *c, const char *what, const double *v, int argc,
    struct resp *rp)
{
	const char *why;
	double u, df;

	if (!isfinite(v[0]) || v[0] < 0) {
		xasprintf(&c->cause, "%s: the time must be >= 0 s", what);
		return (-1);
	}
	if (fn_state(c, what, v, argc, 1, &u, &df) != 0)
		return (-1);
	if (resp_init(rp, &c->s->veh, &c->s->law, u, df, &why) != 0)
		return (fn_fail(c, what, why));
	return (0);
}

/* r_at(t [,u [,df]]): yaw rate of the step response at time t [rad/s]. */
static int
fn_r_at(struct evalctx *c, const double *v, int argc, double *res)
{
	struct resp rp;

	if (fn_resp(c, "r_at", v, argc, &rp) != 0)
		return (-1);
	resp_at(&rp, v[0], NULL, res, NULL);
	return (0);
}

/* Ay_at(t [,u [,df]]): lateral acceleration at time t [m/s^2]. */
static int
fn_Ay_at(struct evalctx *c, const double *v, int argc, double *res)
{
	struct resp rp;

	if (fn_resp(c, "Ay_at", v, argc, &rp) != 0)
		return (-1);
	resp_at(&rp, v[0], NULL, NULL, res);
	return (0);
}

/* beta_at(t [,u [,df]]): sideslip at time t [rad]. */
static int
fn_beta_at(struct evalctx *c, const double *v, int argc, double *res)
{
	struct resp rp;

	if (fn_resp(c, "beta_at", v, argc, &rp) != 0)
		return (-1);
	resp_at(&rp, v[0], res, NULL, NULL);
	return (0);
}

/* rdot_at(t [,u [,df]]): yaw acceleration at time t [rad/s^2]. */
static int
fn_rdot_at(struct evalctx *c, const double *v, int argc, double *res)
{
	struct resp rp;

	if (fn_resp(c, "rdot_at", v, argc, &rp) != 0)
		return (-1);
	resp_rate_at(&rp, v[0], NULL, res);
	return (0);
}

/* betadot_at(t [,u [,df]]): sideslip rate at time t [rad/s]. */
static int
fn_betadot_at(struct evalctx *c, const double *v, int argc, double *res)
{
	struct resp rp;

	if (fn_resp(c, "betadot_at", v, argc, &rp) != 0)
		return (-1);
	resp_rate_at(&rp, v[0], res, NULL);
	return (0);
}

/* Every readout at a speed and steer, for the functions below. */
static int
fn_readouts(struct evalctx *c, const char *what, const double *v, int argc,
    int first, struct mdl_readouts *ro)
{
	const char *why;
	double u, df;

	if (fn_state(c, what, v, argc, first, &u, &df) != 0)
		return (-1);
	if (mdl_update(&c->s->veh, &c->s->law, u, df, ro, &why) != 0)
		return (fn_fail(c, what, why));
	return (0);
}

/* An optional readout's value, or an error naming why it is missing. */
static int
fn_opt(struct evalctx *c, const char *what, const struct mdl_opt *o,
    double *res)
{
	if (o->none != NULL) {
		xasprintf(&c->cause, "%s: does not exist here (%s)", what,
		    o->none);
		return (-1);
	}
	*res = o->value;
	return (0);
}

/* The eigenvalue part named by the first argument (1 or 2). */
static int
fn_eig(struct evalctx *c, const char *what, const double *v, int argc,
    int im, double *res)
{
	struct mdl_readouts ro;
	int i = (int)v[0];

	if (v[0] != 1 && v[0] != 2) {
		xasprintf(&c->cause, "%s: the first argument is 1 or 2", what);
		return (-1);
	}
	if (fn_readouts(c, what, v, argc, 1, &ro) != 0)
		return (-1);
	*res = im ? ro.eig_im[i - 1] : ro.eig_re[i - 1];
	return (0);
}

/* eig_re(i [,u [,df]]): real part of eigenvalue i of (7) [1/s]. */
static int
fn_eig_re(struct evalctx *c, const double *v, int argc, double *res)
{
	return (fn_eig(c, "eig_re", v, argc, 0, res));
}

/* eig_im(i [,u [,df]]): imaginary part of eigenvalue i of (7) [1/s]. */
static int
fn_eig_im(struct evalctx *c, const double *v, int argc, double *res)
{
	return (fn_eig(c, "eig_im", v, argc, 1, res));
}

/* k_at([u [,df]]): the law's ratio delta_r / delta_f. */
static int
fn_k_at(struct evalctx *c, const double *v, int argc, double *res)
{
	const char *why;
	double u, df, kL;

	if (fn_state(c, "k_at", v, argc, 0, &u, &df) != 0)
		return (-1);
	if (law_ratio(&c->s->law, &c->s->veh, u, df, res, &kL, &why) != 0)
		return (fn_fail(c, "k_at", why));
	return (0);
}

/* kL_at([u [,df]]): the law's local ratio d delta_r / d delta_f (24). */
static int
fn_kL_at(struct evalctx *c, const double *v, int argc, double *res)
{
	const char *why;
	double u, df, k;

	if (fn_state(c, "kL_at", v, argc, 0, &u, &df) != 0)
		return (-1);
	if (law_ratio(&c->s->law, &c->s->veh, u, df, &k, res, &why) != 0)
		return (fn_fail(c, "kL_at", why));
	return (0);
}

/* t90r_at([u [,df]]): 90% yaw-rate response time [s]. */
static int
fn_t90r_at(struct evalctx *c, const double *v, int argc, double *res)
{
	struct mdl_readouts ro;

	if (fn_readouts(c, "t90r_at", v, argc, 0, &ro) != 0)
		return (-1);
	return (fn_opt(c, "t90r_at", &ro.t90_r, res));
}

/* t90ay_at([u [,df]]): 90% lateral-acceleration response time [s]. */
static int
fn_t90ay_at(struct evalctx *c, const double *v, int argc, double *res)
{
	struct mdl_readouts ro;

	if (fn_readouts(c, "t90ay_at", v, argc, 0, &ro) != 0)
		return (-1);
	return (fn_opt(c, "t90ay_at", &ro.t90_Ay, res));
}

/* tstar_at([u [,df]]): the approximate response time t* (36) [s]. */
static int
fn_tstar_at(struct evalctx *c, const double *v, int argc, double *res)
{
	struct mdl_readouts ro;

	if (fn_readouts(c, "tstar_at", v, argc, 0, &ro) != 0)
		return (-1);
	return (fn_opt(c, "tstar_at", &ro.tstar, res));
}

/* Run a virtual test of the session's car and law. */
static int
fn_vtest(struct evalctx *c, const char *what, enum vtest_kind kind,
    double arg, struct vtest_result *vr)
{
	const char *why;

	if (vtest_run(&c->s->veh, &c->s->law, kind, arg, VTEST_LEVELS,
	    VTEST_AYMAX, vr, &why) != 0)
		return (fn_fail(c, what, why));
	return (0);
}

/* The virtual-test functions: kind, and which fitted number. */
enum vt_field { VT_DF, VT_NET, VT_LR, VT_K };

/* One virtual-test number. */
static int
fn_vt(struct evalctx *c, const char *what, enum vtest_kind kind,
    enum vt_field f, double arg, double *res)
{
	struct vtest_result vr;

	if (fn_vtest(c, what, kind, arg, &vr) != 0)
		return (-1);
	switch (f) {
	case VT_DF:
		*res = vr.slope_df;
		break;
	case VT_NET:
		*res = vr.slope_net;
		break;
	case VT_LR:
		*res = vr.slope_LR;
		break;
	case VT_K:
		*res = vr.K_fit;
		break;
	}
	return (0);
}

#define VTFN(n, kind, f)						\
	static int fn_##n(struct evalctx *c, const double *v, int argc,	\
	    double *res)						\
	{ (void)argc; return (fn_vt(c, #n, kind, f, v[0], res)); }
VTFN(speedtest, VTEST_SPEED, VT_DF)
VTFN(speedtest_net, VTEST_SPEED, VT_NET)
VTFN(speedtest_K, VTEST_SPEED, VT_K)
VTFN(radiustest, VTEST_RADIUS, VT_DF)
VTFN(radiustest_net, VTEST_RADIUS, VT_NET)
VTFN(radiustest_LR, VTEST_RADIUS, VT_LR)
VTFN(radiustest_K, VTEST_RADIUS, VT_K)
VTFN(steertest, VTEST_STEER, VT_LR)
VTFN(steertest_K, VTEST_STEER, VT_K)
#undef VTFN

/* A frequency-response point at f [Hz] and an optional speed. */
static int
fn_freq(struct evalctx *c, const char *what, const double *v, int argc,
    struct freq_point *fp)
{
	const char *why;
	double u, df;

	if (!isfinite(v[0]) || v[0] <= 0) {
		xasprintf(&c->cause, "%s: the frequency must be > 0 Hz", what);
		return (-1);
	}
	if (fn_state(c, what, v, argc, 1, &u, &df) != 0)
		return (-1);
	if (freq_at(&c->s->veh, &c->s->law, u, df, v[0], fp, &why) != 0)
		return (fn_fail(c, what, why));
	return (0);
}

#define FREQFN(n, field)						\
	static int fn_##n(struct evalctx *c, const double *v, int argc,	\
	    double *res)						\
	{ struct freq_point fp;						\
	  if (fn_freq(c, #n, v, argc, &fp) != 0) return (-1);		\
	  *res = fp.field; return (0); }
FREQFN(rgain, r_gain)
FREQFN(rphase, r_phase)
FREQFN(aygain, ay_gain)
FREQFN(ayphase, ay_phase)
FREQFN(betagain, beta_gain)
FREQFN(betaphase, beta_phase)
#undef FREQFN

/* Check a math function's result. */
static int
fn_math(struct evalctx *c, const char *what, double x, double *res)
{
	if (!isfinite(x)) {
		xasprintf(&c->cause, "%s: result out of range", what);
		return (-1);
	}
	*res = x;
	return (0);
}

#define MATH1(n, expr)							\
	static int fn_##n(struct evalctx *c, const double *v, int argc,	\
	    double *res)						\
	{ (void)argc; return (fn_math(c, #n, expr, res)); }
MATH1(abs, fabs(v[0]))
MATH1(sqrt, v[0] >= 0 ? sqrt(v[0]) : NAN)
MATH1(exp, exp(v[0]))
MATH1(log, v[0] > 0 ? log(v[0]) : NAN)
MATH1(sin, sin(v[0]))
MATH1(cos, cos(v[0]))
MATH1(tan, tan(v[0]))
MATH1(atan, atan(v[0]))
MATH1(atan2, atan2(v[0], v[1]))
#undef MATH1

/* min(x, y, ...) */
static int
fn_min(struct evalctx *c, const double *v, int argc, double *res)
{
	int i;

	(void)c;
	*res = v[0];
	for (i = 1; i < argc; i++)
		*res = v[i] < *res ? v[i] : *res;
	return (0);
}

/* max(x, y, ...) */
static int
fn_max(struct evalctx *c, const double *v, int argc, double *res)
{
	int i;

	(void)c;
	*res = v[0];
	for (i = 1; i < argc; i++)
		*res = v[i] > *res ? v[i] : *res;
	return (0);
}

static const struct func funcs[] = {
	{ "abs", 1, 1, fn_abs, "abs(x)" },
	{ "sqrt", 1, 1, fn_sqrt, "sqrt(x)" },
	{ "exp", 1, 1, fn_exp, "exp(x)" },
	{ "log", 1, 1, fn_log, "log(x)" },
	{ "sin", 1, 1, fn_sin, "sin(x)" },
	{ "cos", 1, 1, fn_cos, "cos(x)" },
	{ "tan", 1, 1, fn_tan, "tan(x)" },
	{ "atan", 1, 1, fn_atan, "atan(x)" },
	{ "atan2", 2, 2, fn_atan2, "atan2(y, x)" },
	{ "min", 1, EXPR_ARGS, fn_min, "min(x, y, ...)" },
	{ "max", 1, EXPR_ARGS, fn_max, "max(x, y, ...)" },
	{ "r_at", 1, 3, fn_r_at, "r_at(t [, u [, df]])" },
	{ "Ay_at", 1, 3, fn_Ay_at, "Ay_at(t [, u [, df]])" },
	{ "beta_at", 1, 3, fn_beta_at, "beta_at(t [, u [, df]])" },
	{ "rdot_at", 1, 3, fn_rdot_at, "rdot_at(t [, u [, df]])" },
	{ "betadot_at", 1, 3, fn_betadot_at, "betadot_at(t [, u [, df]])" },
	{ "eig_re", 1, 3, fn_eig_re, "eig_re(1|2 [, u [, df]])" },
	{ "eig_im", 1, 3, fn_eig_im, "eig_im(1|2 [, u [, df]])" },
	{ "k_at", 0, 2, fn_k_at, "k_at([u [, df]])" },
	{ "kL_at", 0, 2, fn_kL_at, "kL_at([u [, df]])" },
	{ "t90r_at", 0, 2, fn_t90r_at, "t90r_at([u [, df]])" },
	{ "t90ay_at", 0, 2, fn_t90ay_at, "t90ay_at([u [, df]])" },
	{ "tstar_at", 0, 2, fn_tstar_at, "tstar_at([u [, df]])" },
	{ "speedtest", 1, 1, fn_speedtest, "speedtest(U)" },
	{ "speedtest_net", 1, 1, fn_speedtest_net, "speedtest_net(U)" },
	{ "speedtest_K", 1, 1, fn_speedtest_K, "speedtest_K(U)" },
	{ "radiustest", 1, 1, fn_radiustest, "radiustest(R)" },
	{ "radiustest_net", 1, 1, fn_radiustest_net, "radiustest_net(R)" },
	{ "radiustest_LR", 1, 1, fn_radiustest_LR, "radiustest_LR(R)" },
	{ "radiustest_K", 1, 1, fn_radiustest_K, "radiustest_K(R)" },
	{ "steertest", 1, 1, fn_steertest, "steertest(DF)" },
	{ "steertest_K", 1, 1, fn_steertest_K, "steertest_K(DF)" },
	{ "rgain", 1, 3, fn_rgain, "rgain(f [, u [, df]])" },
	{ "rphase", 1, 3, fn_rphase, "rphase(f [, u [, df]])" },
	{ "aygain", 1, 3, fn_aygain, "aygain(f [, u [, df]])" },
	{ "ayphase", 1, 3, fn_ayphase, "ayphase(f [, u [, df]])" },
	{ "betagain", 1, 3, fn_betagain, "betagain(f [, u [, df]])" },
	{ "betaphase", 1, 3, fn_betaphase, "betaphase(f [, u [, df]])" },
	{ NULL, 0, 0, NULL, NULL }
};

/* Find a function by name. */
static const struct func *
func_find(const char *name)
{
	const struct func *f;

	for (f = funcs; f->name != NULL; f++) {
		if (strcmp(f->name, name) == 0)
			return (f);
	}
	return (NULL);
}

/* ------------------------------------------------------- parsing exprs */

/* The state of parsing one expression. */
struct xparse {
	const char	*s;		/* the whole text */
	const char	*p;		/* where we are */
	struct lesson	*l;		/* for names of earlier let: lines */
	int		 nbound;
	const char	*bound[EXPR_BOUND];
	size_t		 blen[EXPR_BOUND];
	int		 depth;		/* nesting, against EXPR_DEPTH */
	char		*cause;
};

static struct node	*xp_expr(struct xparse *);

/* Skip blanks. */
static void
xp_skip(struct xparse *x)
{
	while (*x->p == ' ' || *x->p == '\t')
		x->p++;
}

/* Fail with a message naming the column. */
static struct node *
xp_fail(struct xparse *x, const char *fmt, const char *arg)
{
	char *msg;

	if (x->cause == NULL) {
		xasprintf(&msg, fmt, arg);
		xasprintf(&x->cause, "%s (at column %d of the expression)",
		    msg, (int)(x->p - x->s) + 1);
		free(msg);
	}
	return (NULL);
}

/* A new node. */
static struct node *
node_new(enum node_kind kind)
{
	struct node *n = xcalloc(1, sizeof *n);

	n->kind = kind;
	return (n);
}

static void
node_free(struct node *n)
{
	int i;

	if (n == NULL)
		return;
	for (i = 0; i < EXPR_ARGS; i++)
		node_free(n->arg[i]);
	free(n->name);
	free(n);
}

/* Does the lesson have a let: of this name so far? */
static int
var_find(const struct lesson *l, const char *name, size_t len)
{
	int i;

	for (i = 0; i < l->nvars; i++) {
		if (strlen(l->var[i].name) == len &&
		    strncmp(l->var[i].name, name, len) == 0)
			return (i);
	}
	return (-1);
}

/* Does the next thing read as the keyword w (a whole word)? */
static int
xp_word(struct xparse *x, const char *w)
{
	size_t len = strlen(w);

	xp_skip(x);
	if (strncmp(x->p, w, len) == 0 &&
	    !isalnum((unsigned char)x->p[len]) && x->p[len] != '_') {
		x->p += len;
		return (1);
	}
	return (0);
}

/* An identifier at x->p: its length, 0 if none. */
static size_t
xp_ident(struct xparse *x)
{
	const char *q = x->p;

	if (!isalpha((unsigned char)*q) && *q != '_')
		return (0);
	while (isalnum((unsigned char)*q) || *q == '_')
		q++;
	return ((size_t)(q - x->p));
}

/* A number: digits, a point, an exponent; strictly. */
static struct node *
xp_number(struct xparse *x)
{
	struct node *n;
	char *end;
	double v;

	errno = 0;
	v = strtod(x->p, &end);
	if (end == x->p || errno == ERANGE || !isfinite(v))
		return (xp_fail(x, "bad number%s", ""));
	if (isalpha((unsigned char)*end) || *end == '_')
		return (xp_fail(x, "junk after a number%s", ""));
	x->p = end;
	n = node_new(N_NUM);
	n->num = v;
	return (n);
}

/* A call: the arguments in parentheses after a function name. */
static struct node *
xp_call(struct xparse *x, const char *name, size_t len)
{
	char fname[64];
	const struct func *f;
	struct node *n;
	size_t vlen;

	if (len >= sizeof fname)
		return (xp_fail(x, "name too long%s", ""));
	memcpy(fname, name, len);
	fname[len] = '\0';
	x->p++;		/* '(' */
	if (strcmp(fname, "solve") == 0 || strcmp(fname, "exists") == 0) {
		xp_skip(x);
		if ((vlen = xp_ident(x)) == 0)
			return (xp_fail(x, "%s: the first argument is a name",
			    fname));
		n = node_new(fname[0] == 's' ? N_SOLVE : N_EXISTS);
		n->name = xstrndup(x->p, vlen);
		if (n->kind == N_EXISTS) {
			x->p += vlen;
			xp_skip(x);
			if (builtin_find(n->name, &n->ref) != 0 ||
			    *x->p != ')') {
				node_free(n);
				return (xp_fail(x, "exists(NAME): NAME is a "
				    "readout such as u_crit%s", ""));
			}
			x->p++;
			return (n);
		}
		if (builtin_known(n->name) ||
		    var_find(x->l, x->p, vlen) >= 0 ||
		    x->nbound == EXPR_BOUND) {
			node_free(n);
			return (xp_fail(x, "solve: pick a new name for the "
			    "unknown, not %s", "a readout or a let: name"));
		}
		x->bound[x->nbound] = x->p;
		x->blen[x->nbound] = vlen;
		x->p += vlen;
		for (n->nargs = 0; n->nargs < 3; n->nargs++) {
			xp_skip(x);
			if (*x->p != ',') {
				node_free(n);
				return (xp_fail(x, "solve(NAME, LO, HI, EXPR): "
				    "expected ','%s", ""));
			}
			x->p++;
			if (n->nargs == 2)
				x->nbound++;
			n->arg[n->nargs] = xp_expr(x);
			if (n->nargs == 2)
				x->nbound--;
			if (n->arg[n->nargs] == NULL) {
				node_free(n);
				return (NULL);
			}
		}
		xp_skip(x);
		if (*x->p != ')') {
			node_free(n);
			return (xp_fail(x, "solve: expected ')'%s", ""));
		}
		x->p++;
		return (n);
	}
	if ((f = func_find(fname)) == NULL)
		return (xp_fail(x, "unknown function %s", fname));
	n = node_new(N_CALL);
	n->fn = f;
	xp_skip(x);
	if (*x->p != ')') {
		for (;;) {
			if (n->nargs == EXPR_ARGS) {
				node_free(n);
				return (xp_fail(x, "too many arguments: %s",
				    f->usage));
			}
			if ((n->arg[n->nargs++] = xp_expr(x)) == NULL) {
				node_free(n);
				return (NULL);
			}
			xp_skip(x);
			if (*x->p != ',')
				break;
			x->p++;
		}
	}
	if (*x->p != ')') {
		node_free(n);
		return (xp_fail(x, "expected ')' or ','%s", ""));
	}
	x->p++;
	if (n->nargs < f->lower || n->nargs > f->upper) {
		node_free(n);
		return (xp_fail(x, "wrong number of arguments: %s", f->usage));
	}
	return (n);
}

/* primary := NUMBER | NAME | NAME(ARGS) | (EXPR) */
static struct node *
xp_primary(struct xparse *x)
{
	struct node *n;
	const char *name;
	char buf[64];
	size_t len;
	int i;

	xp_skip(x);
	if (x->depth >= EXPR_DEPTH)
		return (xp_fail(x, "the expression is nested too deeply%s", ""));
	if (*x->p == '(') {
		x->p++;
		x->depth++;
		n = xp_expr(x);
		x->depth--;
		if (n == NULL)
			return (NULL);
		xp_skip(x);
		if (*x->p != ')') {
			node_free(n);
			return (xp_fail(x, "expected ')'%s", ""));
		}
		x->p++;
		return (n);
	}
	if (isdigit((unsigned char)*x->p) || *x->p == '.')
		return (xp_number(x));
	if ((len = xp_ident(x)) == 0) {
		if (*x->p == '\0')
			return (xp_fail(x, "the expression ends too soon%s",
			    ""));
		return (xp_fail(x, "unexpected '%.1s'", x->p));
	}
	name = x->p;
	x->p += len;
	if (*x->p == '(') {
		x->depth++;
		n = xp_call(x, name, len);
		x->depth--;
		return (n);
	}
	for (i = x->nbound - 1; i >= 0; i--) {
		if (x->blen[i] == len && strncmp(x->bound[i], name, len) == 0)
			break;
	}
	if (i >= 0 || var_find(x->l, name, len) >= 0) {
		n = node_new(N_VAR);
		n->name = xstrndup(name, len);
		return (n);
	}
	snprintf(buf, sizeof buf, "%.*s", (int)len, name);
	if (func_find(buf) != NULL)
		return (xp_fail(x, "%s is a function: write it with "
		    "arguments in ()", buf));
	n = node_new(N_BUILTIN);
	if (builtin_find(buf, &n->ref) != 0) {
		free(n);
		x->p = name;
		return (xp_fail(x, "unknown name %s (not a parameter, readout "
		    "or earlier let:)", buf));
	}
	n->name = xstrdup(buf);
	return (n);
}

/* power := primary [^ unary] */
static struct node *
xp_unary(struct xparse *x);
static struct node *
xp_power(struct xparse *x)
{
	struct node *n, *p;

	if ((n = xp_primary(x)) == NULL)
		return (NULL);
	xp_skip(x);
	if (*x->p != '^')
		return (n);
	x->p++;
	p = node_new(N_BIN);
	p->op = '^';
	p->arg[0] = n;
	x->depth++;
	p->arg[1] = x->depth > EXPR_DEPTH ? xp_fail(x, "the expression is "
	    "nested too deeply%s", "") : xp_unary(x);
	x->depth--;
	if (p->arg[1] == NULL) {
		node_free(p);
		return (NULL);
	}
	return (p);
}

/* unary := -unary | +unary | power */
static struct node *
xp_unary(struct xparse *x)
{
	struct node *n;

	xp_skip(x);
	if (*x->p == '-' || *x->p == '+') {
		int neg = *x->p == '-';

		x->p++;
		if (x->depth >= EXPR_DEPTH)
			return (xp_fail(x, "the expression is nested too "
			    "deeply%s", ""));
		x->depth++;
		n = xp_unary(x);
		x->depth--;
		if (n == NULL)
			return (NULL);
		if (neg) {
			struct node *m = node_new(N_NEG);

			m->arg[0] = n;
			n = m;
		}
		return (n);
	}
	return (xp_power(x));
}

/* A left-associative chain of binary operators from ops. */
static struct node *
xp_chain(struct xparse *x, const char *ops, struct node *(*sub)(struct xparse *))
{
	struct node *n, *b;

	if ((n = sub(x)) == NULL)
		return (NULL);
	for (;;) {
		xp_skip(x);
		if (*x->p == '\0' || strchr(ops, *x->p) == NULL)
			return (n);
		b = node_new(N_BIN);
		b->op = *x->p++;
		b->arg[0] = n;
		if ((b->arg[1] = sub(x)) == NULL) {
			node_free(b);
			return (NULL);
		}
		n = b;
	}
}

/* term := unary { (*|/) unary } */
static struct node *
xp_term(struct xparse *x)
{
	return (xp_chain(x, "*/", xp_unary));
}

/* expr := term { (+|-) term } */
static struct node *
xp_expr(struct xparse *x)
{
	return (xp_chain(x, "+-", xp_term));
}

/* A comparison operator at x->p, or -1. */
static int
xp_cmpop(struct xparse *x)
{
	static const struct {
		const char	*s;
		int		 op;
	} ops[] = {
		{ "<=", OP_LE }, { ">=", OP_GE }, { "==", OP_EQ },
		{ "!=", OP_NE }, { "<", OP_LT }, { ">", OP_GT }
	};
	size_t i;

	xp_skip(x);
	for (i = 0; i < sizeof ops / sizeof ops[0]; i++) {
		if (strncmp(x->p, ops[i].s, strlen(ops[i].s)) == 0) {
			x->p += strlen(ops[i].s);
			return (ops[i].op);
		}
	}
	return (-1);
}

/* cmp := expr OP expr [within TOL [%]] */
static struct node *
xp_cmp(struct xparse *x)
{
	struct node *n, *c;
	int op;

	if ((n = xp_expr(x)) == NULL)
		return (NULL);
	if ((op = xp_cmpop(x)) < 0) {
		node_free(n);
		return (xp_fail(x, "expected a comparison (==, <, >, <=, >=, "
		    "!=)%s", ""));
	}
	c = node_new(N_CMP);
	c->op = op;
	c->arg[0] = n;
	if ((c->arg[1] = xp_expr(x)) == NULL) {
		node_free(c);
		return (NULL);
	}
	if (xp_word(x, "within")) {
		if ((c->arg[2] = xp_expr(x)) == NULL) {
			node_free(c);
			return (NULL);
		}
		xp_skip(x);
		if (*x->p == '%') {
			c->rel = 1;
			x->p++;
		}
	}
	if ((op == OP_EQ || op == OP_NE) && c->arg[2] == NULL) {
		node_free(c);
		return (xp_fail(x, "== and != need a tolerance: "
		    "... within TOL or ... within PERCENT%%%s", ""));
	}
	if (c->arg[2] != NULL && op != OP_EQ && op != OP_NE) {
		node_free(c);
		return (xp_fail(x, "within goes with == or != only%s", ""));
	}
	return (c);
}

/* conj := cmp { and cmp } */
static struct node *
xp_conj(struct xparse *x)
{
	struct node *n, *a;

	if ((n = xp_cmp(x)) == NULL)
		return (NULL);
	while (xp_word(x, "and")) {
		a = node_new(N_AND);
		a->arg[0] = n;
		if ((a->arg[1] = xp_cmp(x)) == NULL) {
			node_free(a);
			return (NULL);
		}
		n = a;
	}
	return (n);
}

/* cond := conj { or conj } */
static struct node *
xp_cond(struct xparse *x)
{
	struct node *n, *a;

	if ((n = xp_conj(x)) == NULL)
		return (NULL);
	while (xp_word(x, "or")) {
		a = node_new(N_OR);
		a->arg[0] = n;
		if ((a->arg[1] = xp_conj(x)) == NULL) {
			node_free(a);
			return (NULL);
		}
		n = a;
	}
	return (n);
}

/*
 * Parse text as an expression (cond = 0) or a condition (cond = 1).
 * Returns the tree, or NULL with *cause allocated.
 */
static struct node *
expr_parse(struct lesson *l, const char *text, int cond, char **cause)
{
	struct xparse x;
	struct node *n;

	memset(&x, 0, sizeof x);
	x.s = x.p = text;
	x.l = l;
	n = cond ? xp_cond(&x) : xp_expr(&x);
	if (n != NULL) {
		xp_skip(&x);
		if (*x.p != '\0') {
			node_free(n);
			n = xp_fail(&x, "unexpected '%.1s'", x.p);
		}
	}
	if (n == NULL)
		*cause = x.cause;
	return (n);
}

/* ---------------------------------------------------------- evaluation */

/* The value of a let: or solve() variable. */
static int
eval_var(struct evalctx *c, const char *name, double *v)
{
	int i;

	for (i = c->nbound - 1; i >= 0; i--) {
		if (strcmp(c->bname[i], name) == 0) {
			*v = c->bval[i];
			return (0);
		}
	}
	i = var_find(c->l, name, strlen(name));
	if (i < 0 || !c->l->var[i].set) {
		xasprintf(&c->cause, "%s has no value yet (its let: line has "
		    "not run)", name);
		return (-1);
	}
	*v = c->l->var[i].value;
	return (0);
}

/* Evaluate f(x) for solve(), with the unknown bound to x. */
static int
eval_bound(struct evalctx *c, const struct node *n, double x, double *v)
{
	int rv;

	c->bname[c->nbound] = n->name;
	c->bval[c->nbound] = x;
	c->nbound++;
	rv = expr_eval(c, n->arg[2], v);
	c->nbound--;
	return (rv);
}

/* solve(X, LO, HI, F): the X in [LO, HI] where F = 0, by bisection. */
static int
eval_solve(struct evalctx *c, const struct node *n, double *v)
{
	double lo, hi, flo, fhi, mid, fmid;
	int i;

	if (c->nbound == EXPR_BOUND) {
		xasprintf(&c->cause, "solve: nested too deeply");
		return (-1);
	}
	if (expr_eval(c, n->arg[0], &lo) != 0 ||
	    expr_eval(c, n->arg[1], &hi) != 0)
		return (-1);
	if (!(lo < hi)) {
		xasprintf(&c->cause, "solve: need LO < HI (got %g, %g)", lo, hi);
		return (-1);
	}
	if (eval_bound(c, n, lo, &flo) != 0 || eval_bound(c, n, hi, &fhi) != 0)
		return (-1);
	if ((flo > 0) == (fhi > 0) && flo != 0 && fhi != 0) {
		xasprintf(&c->cause, "solve: no sign change of the expression "
		    "between %s = %g (%g) and %g (%g)", n->name, lo, flo, hi,
		    fhi);
		return (-1);
	}
	for (i = 0; i < 200 && hi - lo > 1e-13 * (fabs(lo) + fabs(hi)); i++) {
		mid = 0.5 * (lo + hi);
		if (eval_bound(c, n, mid, &fmid) != 0)
			return (-1);
		if (fmid == 0) {
			lo = hi = mid;
			break;
		}
		if ((fmid > 0) == (flo > 0)) {
			lo = mid;
			flo = fmid;
		} else
			hi = mid;
	}
	*v = 0.5 * (lo + hi);
	return (0);
}

/* Evaluate a binary operator. */
static int
eval_bin(struct evalctx *c, int op, double x, double y, double *v)
{
	switch (op) {
	case '+':
		*v = x + y;
		break;
	case '-':
		*v = x - y;
		break;
	case '*':
		*v = x * y;
		break;
	case '/':
		if (y == 0) {
			xasprintf(&c->cause, "division by zero");
			return (-1);
		}
		*v = x / y;
		break;
	default:
		*v = pow(x, y);
		break;
	}
	if (!isfinite(*v)) {
		xasprintf(&c->cause, "result out of range (%g %c %g)", x, op, y);
		return (-1);
	}
	return (0);
}

/* Evaluate a comparison: 1 true, 0 false. */
static int
eval_cmp(struct evalctx *c, const struct node *n, double *v)
{
	double x, y, tol = 0, d;

	if (expr_eval(c, n->arg[0], &x) != 0 ||
	    expr_eval(c, n->arg[1], &y) != 0)
		return (-1);
	if (n->arg[2] != NULL && expr_eval(c, n->arg[2], &tol) != 0)
		return (-1);
	if (n->rel)
		tol = fabs(y) * tol / 100;
	d = fabs(x - y);
	switch (n->op) {
	case OP_LT:
		*v = x < y;
		break;
	case OP_LE:
		*v = x <= y;
		break;
	case OP_GT:
		*v = x > y;
		break;
	case OP_GE:
		*v = x >= y;
		break;
	case OP_EQ:
		*v = d <= tol;
		break;
	default:
		*v = d > tol;
		break;
	}
	return (0);
}

/* Evaluate a tree; on failure c->cause says why. */
static int
expr_eval(struct evalctx *c, const struct node *n, double *v)
{
	double a[EXPR_ARGS], x;
	int i;

	switch (n->kind) {
	case N_NUM:
		*v = n->num;
		return (0);
	case N_BUILTIN:
		return (builtin_eval(c, n->name, &n->ref, v));
	case N_VAR:
		return (eval_var(c, n->name, v));
	case N_NEG:
		if (expr_eval(c, n->arg[0], &x) != 0)
			return (-1);
		*v = -x;
		return (0);
	case N_BIN:
		if (expr_eval(c, n->arg[0], &a[0]) != 0 ||
		    expr_eval(c, n->arg[1], &a[1]) != 0)
			return (-1);
		return (eval_bin(c, n->op, a[0], a[1], v));
	case N_CALL:
		for (i = 0; i < n->nargs; i++) {
			if (expr_eval(c, n->arg[i], &a[i]) != 0)
				return (-1);
		}
		if (n->fn->fn(c, a, n->nargs, v) != 0)
			return (-1);
		if (!isfinite(*v)) {
			xasprintf(&c->cause, "%s: no finite value here",
			    n->fn->name);
			return (-1);
		}
		return (0);
	case N_SOLVE:
		return (eval_solve(c, n, v));
	case N_EXISTS:
		if (builtin_eval(c, n->name, &n->ref, &x) == 0) {
			*v = 1;
			return (0);
		}
		free(c->cause);
		c->cause = NULL;
		if (!c->s->ro_ok)
			return (builtin_eval(c, n->name, &n->ref, &x));
		*v = 0;
		return (0);
	case N_CMP:
		return (eval_cmp(c, n, v));
	case N_AND:
		if (expr_eval(c, n->arg[0], &a[0]) != 0 ||
		    expr_eval(c, n->arg[1], &a[1]) != 0)
			return (-1);
		*v = a[0] != 0 && a[1] != 0;
		return (0);
	case N_OR:
		if (expr_eval(c, n->arg[0], &a[0]) != 0 ||
		    expr_eval(c, n->arg[1], &a[1]) != 0)
			return (-1);
		*v = a[0] != 0 || a[1] != 0;
		return (0);
	}
	return (-1);
}

/* ------------------------------------------------------- parsing files */

static const char *const directives[] = {
	"title", "include", "let", "expect", "figure", "table", "task",
	"hint", "until", "solution", NULL
};

/* Record the file name for items; the lesson owns the copy. */
static const char *
lesson_file(struct lesson *l, const char *path)
{
	int i;

	for (i = 0; i < l->nfiles; i++) {
		if (strcmp(l->file[i], path) == 0)
			return (l->file[i]);
	}
	l->file = xrealloc(l->file, (size_t)(l->nfiles + 1) * sizeof *l->file);
	l->file[l->nfiles] = xstrdup(path);
	return (l->file[l->nfiles++]);
}

/* Fail the parse with "FILE:LINE: message". */
static int
parse_fail(struct parser *p, const char *file, int line, const char *fmt,
    ...) __attribute__((format(printf, 4, 5)));
static int
parse_fail(struct parser *p, const char *file, int line, const char *fmt,
    ...)
{
	va_list ap;
	char *msg;

	if (p->cause != NULL)
		return (-1);
	va_start(ap, fmt);
	xvasprintf(&msg, fmt, ap);
	va_end(ap);
	xasprintf(&p->cause, "%s:%d: %s", file, line, msg);
	free(msg);
	return (-1);
}

/* Append an item to the current step, starting a step if needed. */
static struct item *
parse_item(struct parser *p, enum item_kind kind, const char *file, int line)
{
	struct lesson *l = p->l;
	struct step *st;
	struct item *it;

	if (p->newstep || l->nsteps == 0) {
		if (l->nsteps == l->cap) {
			l->cap = l->cap == 0 ? 8 : l->cap * 2;
			l->step = xrealloc(l->step, (size_t)l->cap *
			    sizeof *l->step);
		}
		st = &l->step[l->nsteps++];
		memset(st, 0, sizeof *st);
		st->heading = xstrdup(p->heading != NULL ? p->heading : "");
		st->task = -1;
		p->newstep = 0;
	}
	st = &l->step[l->nsteps - 1];
	if (st->n == st->cap) {
		st->cap = st->cap == 0 ? 8 : st->cap * 2;
		st->item = xrealloc(st->item, (size_t)st->cap * sizeof *st->item);
	}
	it = &st->item[st->n++];
	memset(it, 0, sizeof *it);
	it->kind = kind;
	it->file = lesson_file(l, file);
	it->line = line;
	return (it);
}

/* End the paragraph being collected, if any. */
static void
parse_flush(struct parser *p)
{
	struct item *it;

	if (p->para == NULL)
		return;
	it = parse_item(p, IT_TEXT, p->para_file, p->para_line);
	it->text = p->para;
	p->para = NULL;
}

/* End a step: a heading or a pause follows. */
static void
parse_break(struct parser *p)
{
	parse_flush(p);
	p->newstep = 1;
	p->intask = 0;
}

/* Check the {EXPR} parts of a command line. */
static int
parse_interp(struct parser *p, const char *file, int line, const char *text)
{
	const char *q = text, *end;
	struct node *n;
	char *inner, *why;

	while ((q = strchr(q, '{')) != NULL) {
		if ((end = strchr(q, '}')) == NULL)
			return (parse_fail(p, file, line, "'{' without '}'"));
		inner = xstrndup(q + 1, (size_t)(end - q - 1));
		n = expr_parse(p->l, inner, 0, &why);
		free(inner);
		if (n == NULL) {
			parse_fail(p, file, line, "in {...}: %s", why);
			free(why);
			return (-1);
		}
		node_free(n);
		q = end + 1;
	}
	return (0);
}

/* Check equation tags "(8) (9)": numbers 1 to 42, each in parentheses. */
static int
parse_tags(struct parser *p, const char *file, int line, const char *tags)
{
	const char *q = tags;
	char *end;
	long n;

	while (*q != '\0') {
		if (*q == ' ') {
			q++;
			continue;
		}
		if (*q != '(')
			return (parse_fail(p, file, line, "expect: equation "
			    "numbers are written (8) (9) before the ':'"));
		errno = 0;
		n = strtol(q + 1, &end, 10);
		if (end == q + 1 || errno != 0 || n < 1 || n > 42)
			return (parse_fail(p, file, line, "expect: the paper's "
			    "equations are (1) to (42)"));
		if (*end == 'a' || *end == 'b')
			end++;
		if (*end != ')')
			return (parse_fail(p, file, line, "expect: missing ')' "
			    "after the equation number"));
		q = end + 1;
	}
	return (0);
}

static int	parse_file(struct parser *, const char *, const char *, int);

/* include: FILE, relative to the including file. */
static int
parse_include(struct parser *p, const char *file, int line, const char *arg)
{
	char *path, *slash;
	int rv;

	if (*arg == '\0')
		return (parse_fail(p, file, line, "include: which file?"));
	if (arg[0] == '/')
		path = xstrdup(arg);
	else if ((slash = strrchr(file, '/')) != NULL)
		xasprintf(&path, "%.*s/%s", (int)(slash - file), file, arg);
	else
		path = xstrdup(arg);
	if (p->depth >= LESSON_DEPTH) {
		free(path);
		return (parse_fail(p, file, line, "include: nested more than "
		    "%d deep", LESSON_DEPTH));
	}
	if (lesson_restricted && !path_in_dirs(path)) {
		free(path);
		return (parse_fail(p, file, line, "include: restricted mode "
		    "reads only files inside the lesson directories"));
	}
	rv = parse_file(p, path, file, line);
	free(path);
	return (rv);
}

/* let: NAME = EXPR */
static int
parse_let(struct parser *p, struct item *it, const char *arg)
{
	struct lesson *l = p->l;
	const char *q = arg;
	char *why;
	size_t len;

	while (isalnum((unsigned char)*q) || *q == '_')
		q++;
	len = (size_t)(q - arg);
	while (*q == ' ' || *q == '\t')
		q++;
	if (len == 0 || isdigit((unsigned char)*arg) || *q != '=' ||
	    q[1] == '=')
		return (parse_fail(p, it->file, it->line, "let: write "
		    "let: NAME = EXPRESSION"));
	it->var = xstrndup(arg, len);
	if (builtin_known(it->var) || func_find(it->var) != NULL ||
	    strcmp(it->var, "within") == 0 || strcmp(it->var, "and") == 0 ||
	    strcmp(it->var, "or") == 0 ||
	    strcmp(it->var, "solve") == 0 || strcmp(it->var, "exists") == 0)
		return (parse_fail(p, it->file, it->line, "let: %s is a "
		    "built-in name; pick another", it->var));
	it->text = xstrdup(q + 1);
	if ((it->expr = expr_parse(l, it->text, 0, &why)) == NULL) {
		parse_fail(p, it->file, it->line, "let: %s", why);
		free(why);
		return (-1);
	}
	if (var_find(l, it->var, len) < 0) {
		l->var = xrealloc(l->var, (size_t)(l->nvars + 1) *
		    sizeof *l->var);
		l->var[l->nvars].name = xstrdup(it->var);
		l->var[l->nvars].value = 0;
		l->var[l->nvars].set = 0;
		l->nvars++;
	}
	return (0);
}

/* One "keyword [tags]: rest" line. */
static int
parse_directive(struct parser *p, const char *file, int line, int top,
    const char *kw, const char *tags, const char *arg)
{
	struct lesson *l = p->l;
	struct step *st;
	struct item *it;
	char *why;
	int cond;

	if (strcmp(kw, "expect") != 0 && strcmp(kw, "figure") != 0 &&
	    strcmp(kw, "table") != 0 && *tags != '\0')
		return (parse_fail(p, file, line, "%s: nothing goes between "
		    "%s and ':'", kw, kw));
	if (strcmp(kw, "title") == 0) {
		parse_flush(p);
		if (!top)
			return (parse_fail(p, file, line, "title: belongs in "
			    "the lesson itself, not in an included file"));
		if (l->title != NULL)
			return (parse_fail(p, file, line, "title: given twice"));
		if (*arg == '\0')
			return (parse_fail(p, file, line, "title: is empty"));
		l->title = xstrdup(arg);
		return (0);
	}
	if (strcmp(kw, "include") == 0) {
		parse_flush(p);
		return (parse_include(p, file, line, arg));
	}
	if (strcmp(kw, "hint") == 0 || strcmp(kw, "until") == 0 ||
	    strcmp(kw, "solution") == 0) {
		parse_flush(p);
		if (!p->intask)
			return (parse_fail(p, file, line, "%s: only after a "
			    "task: line, in the same step", kw));
	} else if (p->intask)
		return (parse_fail(p, file, line, "after task: only hint:, "
		    "until: and solution: lines, up to the next --- or =="));
	parse_flush(p);
	if (*arg == '\0')
		return (parse_fail(p, file, line, "%s: is empty", kw));
	if (strcmp(kw, "let") == 0) {
		it = parse_item(p, IT_LET, file, line);
		return (parse_let(p, it, arg));
	}
	if (strcmp(kw, "figure") == 0 || strcmp(kw, "table") == 0) {
		if (*tags == '\0' || strchr(tags, ' ') != NULL)
			return (parse_fail(p, file, line, "%s: write %s ID: "
			    "CAPTION, as in %s", kw, kw, kw[0] == 'f' ?
			    "figure 8a: Yaw-rate response times" :
			    "table 1: Parameters"));
		it = parse_item(p, IT_FIGURE, file, line);
		xasprintf(&it->tags, "%s %s", kw[0] == 'f' ? "Figure" :
		    "Table", tags);
		it->text = xstrdup(arg);
		return (0);
	}
	if (strcmp(kw, "task") == 0) {
		it = parse_item(p, IT_TASK, file, line);
		it->text = xstrdup(arg);
		st = &l->step[l->nsteps - 1];
		st->task = st->n - 1;
		p->intask = 1;
		return (0);
	}
	if (strcmp(kw, "hint") == 0) {
		it = parse_item(p, IT_HINT, file, line);
		it->text = xstrdup(arg);
		return (0);
	}
	if (strcmp(kw, "solution") == 0) {
		if (parse_interp(p, file, line, arg) != 0)
			return (-1);
		it = parse_item(p, IT_SOLUTION, file, line);
		it->text = xstrdup(arg);
		return (0);
	}
	/* expect and until: conditions. */
	cond = 1;
	if (strcmp(kw, "expect") == 0 && parse_tags(p, file, line, tags) != 0)
		return (-1);
	it = parse_item(p, kw[0] == 'e' ? IT_EXPECT : IT_UNTIL, file, line);
	it->tags = xstrdup(tags);
	it->text = xstrdup(arg);
	if ((it->expr = expr_parse(l, arg, cond, &why)) == NULL) {
		parse_fail(p, file, line, "%s: %s", kw, why);
		free(why);
		return (-1);
	}
	return (0);
}

/* Is line "keyword [tags]: rest"?  Fill the three parts if so. */
static int
parse_is_directive(char *line, char **kw, char **tags, char **arg)
{
	char *colon, *q, *e;
	int i;

	for (q = line; islower((unsigned char)*q); q++)
		;
	if (q == line || (*q != ':' && *q != ' '))
		return (0);
	for (i = 0; directives[i] != NULL; i++) {
		if (strlen(directives[i]) == (size_t)(q - line) &&
		    strncmp(directives[i], line, (size_t)(q - line)) == 0)
			break;
	}
	if (directives[i] == NULL || (colon = strchr(q, ':')) == NULL)
		return (0);
	*kw = line;
	*colon = '\0';
	if (*q == ' ')
		*q++ = '\0';
	else
		*q = '\0';
	while (*q == ' ')
		q++;
	for (e = q + strlen(q); e > q && e[-1] == ' '; e--)
		*--e = '\0';
	*tags = q;
	for (q = colon + 1; *q == ' ' || *q == '\t'; q++)
		;
	*arg = q;
	return (1);
}

/* Read one file (the lesson or an include) into the parser. */
static int
parse_file(struct parser *p, const char *path, const char *from,
    int fromline)
{
	char real[PATH_MAX], *buf = NULL, *line, *kw, *tags, *arg, *tmp;
	char *why = NULL;
	size_t cap = 0, len;
	struct item *it, *last = NULL;
	struct stat sb;
	ssize_t n;
	int i, fd, lineno = 0, rv = 0, top = p->depth == 0;
	FILE *f;

	f = NULL;
	if ((fd = statefile_open_read(path, &sb, &why)) == -1 ||
	    (f = fdopen(fd, "r")) == NULL || realpath(path, real) == NULL) {
		if (fd != -1 && f == NULL)
			close(fd);
		if (f != NULL)
			fclose(f);
		if (why == NULL)
			why = xstrdup(strerror(errno));
		if (from != NULL)
			rv = parse_fail(p, from, fromline, "include: %s", why);
		else {
			xasprintf(&p->cause, "%s", why);
			rv = -1;
		}
		free(why);
		return (rv);
	}
	for (i = 0; i < p->depth; i++) {
		if (strcmp(p->stack[i], real) == 0) {
			fclose(f);
			return (parse_fail(p, from, fromline, "include: %s "
			    "includes itself (through %d file%s)", path,
			    p->depth - i, p->depth - i == 1 ? "" : "s"));
		}
	}
	p->stack[p->depth++] = xstrdup(real);
	path = lesson_file(p->l, path);
	while (rv == 0 && (n = getline(&buf, &cap, f)) != -1) {
		lineno++;
		len = (size_t)n;
		while (len > 0 && (buf[len - 1] == '\n' ||
		    buf[len - 1] == '\r' || buf[len - 1] == ' ' ||
		    buf[len - 1] == '\t'))
			buf[--len] = '\0';
		if (fmt_check_text(buf, len, &why) != 0) {
			rv = parse_fail(p, path, lineno, "%s", why);
			free(why);
			break;
		}
		line = buf;
		if (*line == '#')
			continue;
		if (*line == '\0') {
			parse_flush(p);
			last = NULL;
			continue;
		}
		if (strspn(line, "-") >= 3 && line[strspn(line, "-")] == '\0') {
			parse_break(p);
			last = NULL;
			continue;
		}
		if (strncmp(line, "==", 2) == 0) {
			parse_break(p);
			last = NULL;
			line += strspn(line, "= ");
			len = strlen(line);
			while (len > 0 && (line[len - 1] == '=' ||
			    line[len - 1] == ' '))
				line[--len] = '\0';
			if (*line == '\0') {
				rv = parse_fail(p, path, lineno, "a heading "
				    "needs a title: == Title");
				break;
			}
			free(p->heading);
			p->heading = xstrdup(line);
			continue;
		}
		if (*line == '>') {
			last = NULL;
			line += 1 + strspn(line + 1, " \t");
			if (p->intask) {
				rv = parse_fail(p, path, lineno, "after task: "
				    "only hint:, until: and solution: lines, "
				    "up to the next --- or ==");
				break;
			}
			if (*line == '\0') {
				rv = parse_fail(p, path, lineno, "'>' without "
				    "a command");
				break;
			}
			parse_flush(p);
			if ((rv = parse_interp(p, path, lineno, line)) != 0)
				break;
			it = parse_item(p, IT_CMD, path, lineno);
			it->text = xstrdup(line);
			continue;
		}
		if (parse_is_directive(line, &kw, &tags, &arg)) {
			rv = parse_directive(p, path, lineno, top, kw, tags,
			    arg);
			last = NULL;
			if (rv == 0 && strcmp(kw, "task") == 0)
				last = &p->l->step[p->l->nsteps - 1].item[
				    p->l->step[p->l->nsteps - 1].n - 1];
			continue;
		}
		line += strspn(line, " \t");
		if (last != NULL) {
			/* A line right under task: continues it. */
			xasprintf(&tmp, "%s %s", last->text, line);
			free(last->text);
			last->text = tmp;
			continue;
		}
		if (p->intask) {
			rv = parse_fail(p, path, lineno, "after task: only "
			    "hint:, until: and solution: lines, up to the "
			    "next --- or ==");
			break;
		}
		if (p->para == NULL) {
			p->para = xstrdup(line);
			p->para_file = path;
			p->para_line = lineno;
		} else {
			xasprintf(&tmp, "%s %s", p->para, line);
			free(p->para);
			p->para = tmp;
		}
	}
	if (rv == 0 && ferror(f))
		rv = parse_fail(p, path, lineno, "read error");
	fclose(f);
	free(buf);
	if (rv == 0)
		parse_flush(p);
	free(p->stack[--p->depth]);
	return (rv);
}

/* Build the narration text of each step, and check each task. */
static int
parse_finish(struct parser *p, const char *path)
{
	struct lesson *l = p->l;
	struct step *st;
	struct item *it, *task;
	char *t, *piece, *tmp;
	int i, j, nuntil, nsol, prev;

	if (l->title == NULL)
		return (parse_fail(p, path, 1, "no title: line (a lesson "
		    "starts with title: WHAT IT TEACHES)"));
	if (l->nsteps == 0)
		return (parse_fail(p, path, 1, "the lesson has no steps"));
	for (i = 0; i < l->nsteps; i++) {
		st = &l->step[i];
		t = xstrdup("");
		prev = -1;
		nuntil = nsol = 0;
		for (j = 0; j < st->n; j++) {
			it = &st->item[j];
			piece = NULL;
			switch (it->kind) {
			case IT_TEXT:
				piece = xstrdup(it->text);
				break;
			case IT_CMD:
				xasprintf(&piece, "> %s", it->text);
				break;
			case IT_FIGURE:
				xasprintf(&piece, "%s: %s", it->tags, it->text);
				break;
			case IT_TASK:
				xasprintf(&piece, "Task: %s", it->text);
				break;
			case IT_HINT:
				xasprintf(&piece, "Hint: %s", it->text);
				break;
			case IT_UNTIL:
				nuntil++;
				break;
			case IT_SOLUTION:
				nsol++;
				break;
			default:
				break;
			}
			if (piece == NULL)
				continue;
			xasprintf(&tmp, "%s%s%s", t, *t == '\0' ? "" :
			    (prev == IT_CMD && it->kind == IT_CMD) ? "\n" :
			    "\n\n", piece);
			free(t);
			free(piece);
			t = tmp;
			prev = (int)it->kind;
		}
		st->text = t;
		if (st->task >= 0 && (nuntil == 0 || nsol == 0)) {
			task = &st->item[st->task];
			return (parse_fail(p, task->file, task->line,
			    "task: needs an until: line (what counts as done) "
			    "and a solution: line (a way to do it, played by "
			    "--check)"));
		}
	}
	return (0);
}

void
lesson_free(struct lesson *l)
{
	struct step *st;
	int i, j;

	if (l == NULL)
		return;
	for (i = 0; i < l->nsteps; i++) {
		st = &l->step[i];
		for (j = 0; j < st->n; j++) {
			free(st->item[j].text);
			free(st->item[j].tags);
			free(st->item[j].var);
			node_free(st->item[j].expr);
		}
		free(st->item);
		free(st->heading);
		free(st->text);
	}
	free(l->step);
	for (i = 0; i < l->nfiles; i++)
		free(l->file[i]);
	free(l->file);
	for (i = 0; i < l->nvars; i++)
		free(l->var[i].name);
	free(l->var);
	free(l->name);
	free(l->path);
	free(l->title);
	free(l->error);
	free(l);
}

/* Parse the lesson at path, named name. */
static struct lesson *
lesson_parse(const char *path, const char *name, char **cause)
{
	struct parser p;
	struct lesson *l;

	memset(&p, 0, sizeof p);
	l = xcalloc(1, sizeof *l);
	l->name = xstrdup(name);
	l->path = xstrdup(path);
	p.l = l;
	if (parse_file(&p, path, NULL, 0) != 0 || parse_finish(&p, path) != 0) {
		*cause = p.cause;
		free(p.para);
		free(p.heading);
		lesson_free(l);
		return (NULL);
	}
	free(p.heading);
	return (l);
}

struct lesson *
lesson_load(const char *what, char **cause)
{
	struct lesson *l;
	struct stat sb;
	const char *base;
	char *path, *name, *found;
	size_t len, slen = strlen(LESSON_SUFFIX);

	*cause = NULL;
	len = strlen(what);
	if (strchr(what, '/') != NULL ||
	    (len > slen && strcmp(what + len - slen, LESSON_SUFFIX) == 0 &&
	    stat(what, &sb) == 0)) {
		if (lesson_restricted && !path_in_dirs(what)) {
			xasprintf(cause, "%s: restricted mode plays only "
			    "lessons from the lesson directories, by name", what);
			return (NULL);
		}
		base = strrchr(what, '/') != NULL ? strrchr(what, '/') + 1 : what;
		len = strlen(base);
		if (len > slen && strcmp(base + len - slen, LESSON_SUFFIX) == 0)
			len -= slen;
		name = xstrndup(base, len);
		path = xstrdup(what);
	} else {
		name = xstrdup(what);
		if (len > slen && strcmp(name + len - slen, LESSON_SUFFIX) == 0)
			name[len - slen] = '\0';
		if (!name_valid(name)) {
			xasprintf(cause, "bad lesson name '%s': letters, digits, "
			    "'-', '_' and '.' only", what);
			free(name);
			return (NULL);
		}
		found = NULL;
		path = lesson_resolve(name, &found, cause);
		free(name);
		if (path == NULL) {
			free(found);
			return (NULL);
		}
		name = found;
	}
	l = lesson_parse(path, name, cause);
	free(path);
	free(name);
	return (l);
}

/* ------------------------------------------------------------- accessors */

const char *
lesson_name(const struct lesson *l)
{
	return (l->name);
}

const char *
lesson_title(const struct lesson *l)
{
	return (l->title);
}

const char *
lesson_path(const struct lesson *l)
{
	return (l->path);
}

int
lesson_nsteps(const struct lesson *l)
{
	return (l->nsteps);
}

const char *
lesson_step_heading(const struct lesson *l, int i)
{
	if (i < 0 || i >= l->nsteps)
		return ("");
	return (l->step[i].heading);
}

const char *
lesson_step_text(const struct lesson *l, int i)
{
	if (i < 0 || i >= l->nsteps)
		return ("");
	return (l->step[i].text);
}

int
lesson_step_figure(const struct lesson *l, int i, const char **tags,
    const char **caption)
{
	int j;

	if (i < 0 || i >= l->nsteps)
		return (0);
	for (j = 0; j < l->step[i].n; j++) {
		if (l->step[i].item[j].kind == IT_FIGURE) {
			*tags = l->step[i].item[j].tags;
			*caption = l->step[i].item[j].text;
			return (1);
		}
	}
	return (0);
}

int
lesson_step_task(const struct lesson *l, int i)
{
	return (i >= 0 && i < l->nsteps && l->step[i].task >= 0);
}

const char *
lesson_error(const struct lesson *l)
{
	return (l->error);
}

/* --------------------------------------------------------------- playing */

/* Record a run-time error at an item and show it in the transcript. */
static int
play_fail(struct lesson *l, const struct item *it, struct out *o,
    const char *msg)
{
	free(l->error);
	xasprintf(&l->error, "%s:%d: %s", it->file, it->line, msg);
	out_printf(o, "%s\n", l->error);
	return (-1);
}

/* Print text wrapped at LESSON_WRAP columns, with a prefix on each line. */
static void
play_wrap(struct out *o, const char *prefix, const char *text)
{
	const char *p = text, *q, *brk;
	size_t width = LESSON_WRAP - strlen(prefix);
	int first = 1;

	while (*p != '\0') {
		brk = NULL;
		for (q = p; *q != '\0' && *q != '\n'; q++) {
			if (*q == ' ' && (size_t)(q - p) <= width)
				brk = q;
			if ((size_t)(q - p) >= width && brk != NULL)
				break;
		}
		if (*q == '\0' || *q == '\n' || brk == NULL)
			brk = q;
		out_printf(o, "%*s%.*s\n", first ? 0 : (int)strlen(prefix),
		    first ? prefix : "", (int)(brk - p), p);
		first = 0;
		p = brk;
		if (*p == ' ' || *p == '\n')
			p++;
	}
}

/* Replace each {EXPR} of a command with its value. */
static int
play_interp(struct evalctx *c, const char *text, char **res)
{
	const char *q = text, *open, *end;
	char *out = xstrdup(""), *inner, *tmp, num[FMT_NUMLEN];
	struct node *n;
	double v;

	while ((open = strchr(q, '{')) != NULL &&
	    (end = strchr(open, '}')) != NULL) {
		inner = xstrndup(open + 1, (size_t)(end - open - 1));
		n = expr_parse(c->l, inner, 0, &c->cause);
		free(inner);
		if (n == NULL || expr_eval(c, n, &v) != 0) {
			node_free(n);
			free(out);
			return (-1);
		}
		node_free(n);
		snprintf(num, sizeof num, "%.17g", v);
		xasprintf(&tmp, "%s%.*s%s", out, (int)(open - q), q, num);
		free(out);
		out = tmp;
		q = end + 1;
	}
	xasprintf(&tmp, "%s%s", out, q);
	free(out);
	*res = tmp;
	return (0);
}

/* Is the first command of line the expect command? */
static int
play_is_expect(const char *line)
{
	const struct cmd_entry *e;
	char word[64], *cause = NULL;
	size_t len;

	line += strspn(line, " \t");
	len = strcspn(line, " \t;");
	if (len == 0 || len >= sizeof word)
		return (0);
	memcpy(word, line, len);
	word[len] = '\0';
	e = cmd_find(word, &cause);
	free(cause);
	return (e != NULL && strcmp(e->name, "expect") == 0);
}

/* Run one command line; *failed counts a failed expect command. */
static int
play_cmd(struct evalctx *c, const struct item *it, struct out *o,
    const char *mark, int *failed)
{
	enum cmd_retval rv;
	char *line, *cause = NULL, *msg;

	if (play_interp(c, it->text, &line) != 0) {
		play_fail(c->l, it, o, c->cause);
		return (-1);
	}
	out_printf(o, "> %s%s\n", line, mark);
	rv = cmd_execute(c->s, line, o, &cause);
	if (rv == CMD_QUIT) {
		free(line);
		free(cause);
		return (play_fail(c->l, it, o, "quit has no place in a lesson"));
	}
	if (rv == CMD_ERROR) {
		xasprintf(&msg, "%s", cause != NULL ? cause : "failed");
		if (play_is_expect(line)) {
			out_printf(o, "  FAILED at %s:%d: %s\n", it->file,
			    it->line, msg);
			(*failed)++;
			c->l->nfailed++;
		} else {
			play_fail(c->l, it, o, msg);
			free(msg);
			free(line);
			free(cause);
			return (-1);
		}
		free(msg);
	}
	if (play_is_expect(line))
		c->l->nchecks++;
	free(line);
	free(cause);
	return (0);
}

static const char *const cmp_names[] = { "<", "<=", ">", ">=", "==", "!=" };

/*
 * Evaluate a condition and report each comparison on its own line:
 * 1 true, 0 false, -1 error.
 */
static int
play_cond(struct evalctx *c, const struct node *n, struct out *o,
    const char *where)
{
	char bx[FMT_NUMLEN], by[FMT_NUMLEN], bd[FMT_NUMLEN], bt[FMT_NUMLEN];
	double x, y, tol = 0, v;
	int r0, r1;

	if (n->kind == N_AND || n->kind == N_OR) {
		if ((r0 = play_cond(c, n->arg[0], o, where)) < 0 ||
		    (r1 = play_cond(c, n->arg[1], o, where)) < 0)
			return (-1);
		return (n->kind == N_AND ? r0 && r1 : r0 || r1);
	}
	if (expr_eval(c, n, &v) != 0 || expr_eval(c, n->arg[0], &x) != 0 ||
	    expr_eval(c, n->arg[1], &y) != 0 ||
	    (n->arg[2] != NULL && expr_eval(c, n->arg[2], &tol) != 0))
		return (-1);
	if (n->rel)
		tol = fabs(y) * tol / 100;
	snprintf(bx, sizeof bx, "%.7g", x);
	snprintf(by, sizeof by, "%.7g", y);
	if (n->arg[2] != NULL) {
		snprintf(bd, sizeof bd, "%.2g", fabs(x - y));
		snprintf(bt, sizeof bt, "%.2g", tol);
		out_printf(o, "  %s%s%s %s %s %s (difference %s, allowed %s)\n",
		    v != 0 ? "ok" : "FAILED", v != 0 ? "" : " at ",
		    v != 0 ? ":" : where, bx, cmp_names[n->op], by, bd, bt);
	} else
		out_printf(o, "  %s%s%s %s %s %s\n", v != 0 ? "ok" : "FAILED",
		    v != 0 ? "" : " at ", v != 0 ? ":" : where, bx,
		    cmp_names[n->op], by);
	return (v != 0);
}

/* Evaluate an expect: or until: item; 1 passed, 0 failed, -1 error. */
static int
play_check(struct evalctx *c, const struct item *it, struct out *o,
    const char *word)
{
	char *where;
	int rv;

	xasprintf(&where, "%s:%d:", it->file, it->line);
	out_printf(o, "%s%s%s: %s\n", word, *it->tags != '\0' ? " " : "",
	    it->tags, it->text);
	rv = play_cond(c, it->expr, o, where);
	free(where);
	if (rv < 0)
		return (play_fail(c->l, it, o, c->cause));
	return (rv);
}

/* Set up an evaluation context. */
static void
play_ctx(struct evalctx *c, struct lesson *l, struct session *s)
{
	memset(c, 0, sizeof *c);
	c->l = l;
	c->s = s;
}

int
lesson_step_play(struct lesson *l, int i, struct session *s, struct out *o,
    int narrate)
{
	struct evalctx c;
	const struct item *it;
	struct step *st;
	char num[FMT_NUMLEN], res[PROGRESS_MAX_EXPECT + 1];
	int j, failed = 0, rv, var, nres = 0, before;
	double v;

	free(l->error);
	l->error = NULL;
	if (i < 0 || i >= l->nsteps) {
		xasprintf(&l->error, "%s: no step %d (the lesson has %d)",
		    l->path, i + 1, l->nsteps);
		out_printf(o, "%s\n", l->error);
		return (-1);
	}
	st = &l->step[i];
	for (j = 0; j < st->n; j++) {
		it = &st->item[j];
		play_ctx(&c, l, s);
		rv = 0;
		switch (it->kind) {
		case IT_TEXT:
			if (narrate) {
				if (j > 0 && st->item[j - 1].kind != IT_TEXT)
					out_printf(o, "\n");
				play_wrap(o, "", it->text);
				out_printf(o, "\n");
			}
			break;
		case IT_CMD:
			before = failed;
			rv = play_cmd(&c, it, o, "", &failed);
			if (rv == 0 && play_is_expect(it->text) &&
			    nres < PROGRESS_MAX_EXPECT)
				res[nres++] = failed > before ? '-' : '+';
			break;
		case IT_LET:
			if (expr_eval(&c, it->expr, &v) != 0) {
				rv = play_fail(l, it, o, c.cause);
				break;
			}
			var = var_find(l, it->var, strlen(it->var));
			l->var[var].value = v;
			l->var[var].set = 1;
			snprintf(num, sizeof num, "%.7g", v);
			out_printf(o, "let %s = %s\n", it->var, num);
			break;
		case IT_EXPECT:
			l->nchecks++;
			if ((rv = play_check(&c, it, o, "expect")) == 0) {
				failed++;
				l->nfailed++;
			}
			if (rv >= 0 && nres < PROGRESS_MAX_EXPECT)
				res[nres++] = rv == 0 ? '-' : '+';
			rv = rv < 0 ? -1 : 0;
			break;
		case IT_FIGURE:
			out_printf(o, "%s: %s\n", it->tags, it->text);
			break;
		case IT_TASK:
			play_wrap(o, "Task: ", it->text);
			break;
		case IT_HINT:
			if (narrate)
				play_wrap(o, "Hint: ", it->text);
			break;
		case IT_UNTIL:
		case IT_SOLUTION:
			break;
		}
		free(c.cause);
		if (rv < 0) {
			res[nres] = '\0';
			progress_mark(l->name, l->nsteps, i, PROGRESS_ERROR, res, o);
			return (-1);
		}
	}
	res[nres] = '\0';
	progress_mark(l->name, l->nsteps, i, st->task >= 0 ? PROGRESS_RAN :
	    PROGRESS_DONE, res, o);
	return (failed);
}

int
lesson_step_run(struct lesson *l, int i, struct session *s, struct out *o)
{
	return (lesson_step_play(l, i, s, o, 0));
}

int
lesson_task_check(struct lesson *l, int i, struct session *s, struct out *o)
{
	struct evalctx c;
	struct step *st;
	const char *hint = NULL;
	int j, rv, done = 1;

	if (i < 0 || i >= l->nsteps || l->step[i].task < 0)
		return (0);
	st = &l->step[i];
	for (j = st->task; j < st->n; j++) {
		if (st->item[j].kind == IT_HINT && hint == NULL)
			hint = st->item[j].text;
		if (st->item[j].kind != IT_UNTIL)
			continue;
		play_ctx(&c, l, s);
		rv = play_check(&c, &st->item[j], o, "until");
		free(c.cause);
		if (rv < 0)
			return (-1);
		if (rv == 0)
			done = 0;
	}
	if (done)
		out_printf(o, "Task done.\n");
	else if (hint != NULL)
		out_printf(o, "Not yet: the task is not done. Hint: %s\n", hint);
	else
		out_printf(o, "Not yet: the task is not done.\n");
	if (done)
		progress_mark(l->name, l->nsteps, i, PROGRESS_DONE, NULL, o);
	return (done ? 0 : 1);
}

int
lesson_task_solve(struct lesson *l, int i, struct session *s, struct out *o)
{
	struct evalctx c;
	struct step *st;
	int j, failed = 0, rv;

	if (i < 0 || i >= l->nsteps || l->step[i].task < 0)
		return (0);
	st = &l->step[i];
	for (j = st->task; j < st->n; j++) {
		if (st->item[j].kind != IT_SOLUTION)
			continue;
		play_ctx(&c, l, s);
		rv = play_cmd(&c, &st->item[j], o, "   (solution)", &failed);
		free(c.cause);
		if (rv < 0)
			return (-1);
	}
	return (lesson_task_check(l, i, s, o));
}

/* ------------------------------------------------------ the two mains */

int
lesson_list_main(struct out *o)
{
	char **names = lesson_names(), *cause, *desc;
	struct lesson *l;
	int i, rv = 0;

	if (names[0] == NULL) {
		out_printf(o, "no lessons found (looked in --lesson-dir, "
		    "STEERLAB_LESSONS and %s)\n", PKGDATADIR);
		lesson_names_free(names);
		return (1);
	}
	for (i = 0; names[i] != NULL; i++) {
		if ((l = lesson_load(names[i], &cause)) == NULL) {
			out_printf(o, "%-24s (cannot be played: %s)\n",
			    names[i], cause);
			free(cause);
			rv = 1;
			continue;
		}
		if ((desc = progress_describe(l->name, l->nsteps)) != NULL)
			out_printf(o, "%-24s %s [%s]\n", names[i], l->title, desc);
		else
			out_printf(o, "%-24s %s\n", names[i], l->title);
		free(desc);
		lesson_free(l);
	}
	lesson_names_free(names);
	return (rv);
}

int
lesson_check_main(struct session *s, const char *name, struct out *o)
{
	struct lesson *l;
	char *cause;
	int i, rv, errors = 0, tasks = 0;

	if (s->restricted)
		lesson_set_restricted(1);
	if ((l = lesson_load(name, &cause)) == NULL) {
		fprintf(stderr, "%s\n", cause);
		free(cause);
		return (1);
	}
	out_printf(o, "Lesson %s: %s\n", l->name, l->title);
	for (i = 0; i < l->nsteps; i++) {
		out_printf(o, "\n--- step %d of %d%s%s\n", i + 1, l->nsteps,
		    *l->step[i].heading != '\0' ? ": " : "",
		    l->step[i].heading);
		rv = lesson_step_play(l, i, s, o, 1);
		if (rv < 0) {
			fprintf(stderr, "%s\n", l->error);
			errors++;
			continue;
		}
		if (l->step[i].task < 0)
			continue;
		tasks++;
		l->nchecks++;
		rv = lesson_task_solve(l, i, s, o);
		if (rv < 0) {
			fprintf(stderr, "%s\n", l->error);
			errors++;
		} else if (rv > 0) {
			out_printf(o, "  FAILED: the solution does not do the "
			    "task\n");
			l->nfailed++;
		}
	}
	out_printf(o, "\n%s: %d step%s, %d check%s, %d failed, %d error%s\n",
	    l->name, l->nsteps, l->nsteps == 1 ? "" : "s", l->nchecks,
	    l->nchecks == 1 ? "" : "s", l->nfailed, errors,
	    errors == 1 ? "" : "s");
	rv = l->nfailed > 0 || errors > 0;
	if (l->nfailed > 0)
		fprintf(stderr, "%s: %d of %d checks failed\n", l->name,
		    l->nfailed, l->nchecks);
	lesson_free(l);
	(void)tasks;
	return (rv);
}
