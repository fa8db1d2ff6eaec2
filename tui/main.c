/*
 * main.c -- start-up: the options, the starting state, and the choice of
 * face: batch (-c, -f, or commands on a pipe), the line-mode prompt
 * (--repl, or a terminal the full screen cannot use), or the full-screen
 * simulator.
 */

#include "config.h"

#include <sys/stat.h>

#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <locale.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "batch.h"
#include "cmd.h"
#include "out.h"
#include "policy.h"
#include "repl.h"
#include "screen.h"
#include "session.h"
#include "signals.h"
#include "statefile.h"
#include "tui/lab/class.h"
#include "tui/lab/progress.h"
#include "tui/lab/record.h"
#include "tui/lesson/lesson.h"
#include "util.h"

#define EXIT_USAGE	2

/* One -c or -f, in the order given. */
struct source {
	int file;	/* -f: arg is a file name ("-": stdin) */
	const char *arg;
};

static const char *main_usage_text =
"Usage: steerlab [OPTION]...\n"
"A simulator of the linear vehicle with four-wheel steering of SAE paper\n"
"880643, driven by commands.  With a terminal it starts the full-screen\n"
"simulator; with commands on a pipe it runs them and exits.\n"
"\n"
"  -c, --command=CMDS     run CMDS (commands separated by ';') and exit\n"
"  -f, --file=FILE        run the commands in FILE ('-': stdin) and exit\n"
"  -e, --exit-on-error    stop at the first command that fails\n"
"      --repl             use the line-mode prompt, not the full screen\n"
"      --lesson=NAME      start lesson NAME (with --class: show it in detail)\n"
"      --check            with --lesson: play it headless and check it\n"
"      --answers=FILE     with --check: answer its questions from FILE\n"
"      --verbose          show a lesson's checks as written, with their\n"
"                         file and line (always so with --check)\n"
"      --list-lessons     list the lessons and exit\n"
"      --lesson-dir=DIR   look for lessons in DIR as well (repeatable)\n"
"      --resume           restore the state saved when a session was cut off\n"
"      --restricted[=strict]  write and read no files but lessons and the\n"
"                         user's own state (strict: not even that)\n"
"      --replay=FILE      play a transcript or command file as --restricted\n"
"                         =strict does, writing no files\n"
"      --handin-dir=DIR   the hand-in box for the handin command\n"
"      --class=DIR        show the class's hand-ins in DIR and exit\n"
"      --csv              with --class: as comma-separated values\n"
"      --watch            with --class: in the full screen, read again as\n"
"                         hand-ins arrive\n"
"      --grade            with --class and --lesson: each student's answers\n"
"                         against the lesson's, right, wrong or not answered\n"
"      --record=FILE      keep a transcript of the session in FILE\n"
"      --ascii            only ASCII characters in plots and on the screen\n"
"      --mono             no colour\n"
"  -h, --help             show this help and exit\n"
"  -V, --version          show the version and exit\n"
"\n"
"-c and -f may be given several times and run in order.  Exit status: 0\n"
"when every command succeeded, 1 when one failed, 2 for a usage error.\n"
"Type help at the prompt for the commands; see steerlab(1).\n";

enum {
	OPT_REPL = 256,
	OPT_LESSON,
	OPT_CHECK,
	OPT_ANSWERS,
	OPT_LIST_LESSONS,
	OPT_LESSON_DIR,
	OPT_RESUME,
	OPT_RESTRICTED,
	OPT_REPLAY,
	OPT_RECORD,
	OPT_ASCII,
	OPT_MONO,
	OPT_HANDIN_DIR,
	OPT_CLASS,
	OPT_CSV,
	OPT_WATCH,
	OPT_GRADE,
	OPT_VERBOSE
};

static const struct option main_options[] = {
	{ "command",		required_argument,	NULL, 'c' },
	{ "file",		required_argument,	NULL, 'f' },
	{ "exit-on-error",	no_argument,		NULL, 'e' },
	{ "repl",		no_argument,		NULL, OPT_REPL },
	{ "lesson",		required_argument,	NULL, OPT_LESSON },
	{ "check",		no_argument,		NULL, OPT_CHECK },
	{ "answers",		required_argument,	NULL, OPT_ANSWERS },
	{ "verbose",		no_argument,		NULL, OPT_VERBOSE },
	{ "list-lessons",	no_argument,		NULL, OPT_LIST_LESSONS },
	{ "lesson-dir",		required_argument,	NULL, OPT_LESSON_DIR },
	{ "resume",		no_argument,		NULL, OPT_RESUME },
	{ "restricted",		optional_argument,	NULL, OPT_RESTRICTED },
	{ "replay",		required_argument,	NULL, OPT_REPLAY },
	{ "record",		required_argument,	NULL, OPT_RECORD },
	{ "ascii",		no_argument,		NULL, OPT_ASCII },
	{ "mono",		no_argument,		NULL, OPT_MONO },
	{ "handin-dir",		required_argument,	NULL, OPT_HANDIN_DIR },
	{ "class",		required_argument,	NULL, OPT_CLASS },
	{ "csv",		no_argument,		NULL, OPT_CSV },
	{ "watch",		no_argument,		NULL, OPT_WATCH },
	{ "grade",		no_argument,		NULL, OPT_GRADE },
	{ "help",		no_argument,		NULL, 'h' },
	{ "version",		no_argument,		NULL, 'V' },
	{ NULL,			0,			NULL, 0 }
};

/* Say how to get help after a usage error, and exit 2. */
static void __attribute__((noreturn))
main_usage_error(const char *msg)
{
	if (msg != NULL)
		fprintf(stderr, "steerlab: %s\n", msg);
	fprintf(stderr, "Try 'steerlab --help' for more information.\n");
	exit(EXIT_USAGE);
}

/*
 * Open a -f or --replay file, refusing what is not a readable regular
 * file.  Restricted mode reads it: the command line is not the session's.
 */
static FILE *
main_open(const char *path)
{
	struct stat sb;
	FILE *f;
	char *cause = NULL;
	int fd;

	if ((fd = statefile_open_read(path, &sb, &cause)) == -1) {
		fprintf(stderr, "steerlab: %s\n", cause);
		free(cause);
		return (NULL);
	}
	if ((f = fdopen(fd, "r")) == NULL) {
		fprintf(stderr, "steerlab: %s: %s\n", path, strerror(errno));
		close(fd);
	}
	return (f);
}

/* Run the -c and -f sources in order; the exit status. */
static int
main_batch(struct session *s, struct source *src, int nsrc, struct out *o,
    struct batch_state *st)
{
	FILE *f;
	char name[32];
	int i, ncmd = 0;

	for (i = 0; i < nsrc && !st->quit; i++) {
		if (!src[i].file) {
			ncmd++;
			snprintf(name, sizeof name, "-c");
			batch_line(s, src[i].arg, name, ncmd, o, st);
			continue;
		}
		if (strcmp(src[i].arg, "-") == 0) {
			batch_file(s, stdin, "<stdin>", o, st);
			continue;
		}
		if ((f = main_open(src[i].arg)) == NULL) {
			st->failed = 1;
			if (st->stop)
				break;
			continue;
		}
		batch_file(s, f, src[i].arg, o, st);
		fclose(f);
	}
	signals_flush_stdout(s);
	return (st->failed ? 1 : 0);
}

/* --lesson NAME without --check, in the line modes: start it. */
static void
main_lesson(struct session *s, struct out *o, struct batch_state *st)
{
	char *argv[3], *cause = NULL;

	if (s->opts.lesson == NULL)
		return;
	argv[0] = (char *)"lesson";
	argv[1] = (char *)s->opts.lesson;
	argv[2] = NULL;
	if (cmd_run(s, 2, argv, o, &cause) == CMD_ERROR) {
		batch_error("--lesson", 1, cause);
		st->failed = 1;
	}
	free(cause);
	fflush(stdout);
}

/* What the command line asked for beyond struct opts. */
struct main_args {
	struct source *src;	/* the -c and -f, in order */
	int nsrc;
	int repl;			/* --repl */
	int list;			/* --list-lessons */
	int restricted;			/* RESTRICT_*: --restricted[=strict], --replay */
	struct class_opts class;	/* --class DIR and its options */
	const char *answers;		/* --answers FILE */
};

/* Refuse options that --class does not go with, or that need it. */
static void
main_check_class(const struct opts *opts, const struct main_args *a)
{
	if (a->class.dir == NULL) {
		if (a->class.csv || a->class.watch || a->class.grade)
			main_usage_error("--csv, --watch and --grade need "
			    "--class DIR");
		return;
	}
	if (a->class.grade && (opts->lesson == NULL || a->class.csv))
		main_usage_error("--grade needs --lesson NAME and cannot "
		    "be used with --csv");
	if (a->nsrc > 0 || a->repl || a->list || opts->check ||
	    opts->resume || opts->record != NULL)
		main_usage_error("--class goes only with --lesson, --csv, "
		    "--watch, --grade, --ascii and --mono");
	if (a->class.csv && a->class.watch)
		main_usage_error("--csv and --watch cannot be used together");
}

/* Take option c (with optarg); --help and --version exit. */
static void
main_option(int c, struct opts *opts, struct main_args *a)
{
	int r;

	switch (c) {
	case 'c':
	case 'f':
		a->src[a->nsrc].file = c == 'f';
		a->src[a->nsrc].arg = optarg;
		a->nsrc++;
		break;
	case 'e':
		opts->exit_on_error = 1;
		break;
	case OPT_REPL:
		a->repl = 1;
		break;
	case OPT_LESSON:
		opts->lesson = optarg;
		break;
	case OPT_CHECK:
		opts->check = 1;
		break;
	case OPT_ANSWERS:
		a->answers = optarg;
		break;
	case OPT_VERBOSE:
		opts->verbose = 1;
		break;
	case OPT_LIST_LESSONS:
		a->list = 1;
		break;
	case OPT_LESSON_DIR:
		policy_add_lesson_dir(&opts->dirs, optarg);
		break;
	case OPT_RESUME:
		opts->resume = 1;
		break;
	case OPT_RESTRICTED:
		if (optarg != NULL && strcmp(optarg, "strict") != 0)
			main_usage_error("--restricted takes no value "
			    "but strict");
		r = optarg != NULL ? RESTRICT_STRICT : RESTRICT_LAB;
		if (r > a->restricted)
			a->restricted = r;
		break;
	case OPT_REPLAY:
		a->src[a->nsrc].file = 1;
		a->src[a->nsrc].arg = optarg;
		a->nsrc++;
		a->restricted = RESTRICT_REPLAY;
		break;
	case OPT_RECORD:
		opts->record = optarg;
		break;
	case OPT_ASCII:
		opts->ascii = 1;
		break;
	case OPT_MONO:
		opts->mono = 1;
		break;
	case OPT_HANDIN_DIR:
		opts->handin = optarg;
		break;
	case OPT_CLASS:
		a->class.dir = optarg;
		break;
	case OPT_CSV:
		a->class.csv = 1;
		break;
	case OPT_WATCH:
		a->class.watch = 1;
		break;
	case OPT_GRADE:
		a->class.grade = 1;
		break;
	case 'h':
		fputs(main_usage_text, stdout);
		exit(0);
	case 'V':
		printf("%s\n", PACKAGE_STRING);
		exit(0);
	default:
		main_usage_error(NULL);
	}
}

/*
 * Refuse options that do not go together, and take what the environment
 * adds (NO_COLOR, STEERLAB_HANDIN, the lesson directories) and what
 * follows from the options.
 */
static void
main_settle(struct opts *opts, struct main_args *a)
{
	const char *env;

	if (opts->check && opts->lesson == NULL)
		main_usage_error("--check needs --lesson NAME");
	if (a->answers != NULL && !opts->check)
		main_usage_error("--answers needs --lesson NAME --check");
	if (a->repl && a->nsrc > 0)
		main_usage_error("--repl cannot be used with -c or -f");
	main_check_class(opts, a);
	if ((env = getenv("NO_COLOR")) != NULL && *env != '\0')
		opts->mono = 1;
	if (opts->handin == NULL && (env = getenv("STEERLAB_HANDIN")) != NULL &&
	    *env != '\0')
		opts->handin = env;
	policy_find_lesson_dirs(&opts->dirs);
	a->class.lesson = opts->lesson;
	a->class.ascii = opts->ascii;
	a->class.mono = opts->mono;
	opts->batch = a->nsrc > 0 || (!a->repl && !isatty(STDIN_FILENO));
}

/* Parse the command line; --help, --version and usage errors exit. */
static void
main_parse(int argc, char **argv, struct opts *opts, struct main_args *a)
{
	int c;

	memset(opts, 0, sizeof *opts);
	memset(a, 0, sizeof *a);
	a->src = xcalloc((size_t)argc, sizeof *a->src);
	while ((c = getopt_long(argc, argv, "c:f:ehV", main_options,
	    NULL)) != -1)
		main_option(c, opts, a);
	if (optind < argc) {
		fprintf(stderr, "steerlab: unexpected argument: %s\n",
		    argv[optind]);
		main_usage_error(NULL);
	}
	main_settle(opts, a);
}

/* Restore the resumed state and start the transcript, as asked. */
static void
main_restore(struct session *s, struct batch_state *st)
{
	char *cause = NULL;

	if (s->opts.resume && statefile_load_resume(s, &cause) != 0) {
		fprintf(stderr, "steerlab: --resume: %s\n", cause);
		free(cause);
		st->failed = 1;
	}
	if (s->opts.record != NULL && record_start(s, s->opts.record,
	    &cause) != 0) {
		fprintf(stderr, "steerlab: --record: %s\n", cause);
		free(cause);
		st->failed = 1;
	}
}

/*
 * Run the face the command line and the terminal call for: the -c and
 * -f sources, commands on a pipe, the full screen, or the prompt.
 */
static int
main_face(struct session *s, const struct main_args *a, struct out *o,
    struct batch_state *st)
{
	struct screen_opts so;
	const char *why;

	if (a->nsrc > 0 || !isatty(STDIN_FILENO) || a->repl)
		signals_init();
	if (a->nsrc > 0)
		return (main_batch(s, a->src, a->nsrc, o, st));
	if (!a->repl && !isatty(STDIN_FILENO)) {
		main_lesson(s, o, st);
		batch_file(s, stdin, "<stdin>", o, st);
		signals_flush_stdout(s);
		return (st->failed ? 1 : 0);
	}
	if (!a->repl && isatty(STDOUT_FILENO)) {
		if (screen_usable(&why)) {
			so.ascii = s->opts.ascii;
			so.mono = s->opts.mono;
			s->opts.screen = 1;
			return (screen_run(s, &so));
		}
		fprintf(stderr, "steerlab: %s; using the line-mode prompt\n",
		    why);
	}
	main_lesson(s, o, st);
	return (repl_run(s, o));
}

/*
 * Open /dev/null on a standard descriptor that is missing, so that no
 * file opened later (a transcript) takes its number and its output.  It
 * is opened against its use, as gnulib's stdopen does, so that output
 * to a closed stdout still fails (EBADF) and is reported.
 */
static void
main_std_fds(void)
{
	int fd;

	for (fd = STDIN_FILENO; fd <= STDERR_FILENO; fd++) {
		if (fcntl(fd, F_GETFD) != -1 || errno != EBADF)
			continue;
		if (open("/dev/null", fd == STDIN_FILENO ? O_WRONLY :
		    O_RDONLY) != fd)
			_exit(EXIT_USAGE);
	}
}

/*
 * Say on stderr which of the lesson directories a person named does not
 * exist: a mistyped --lesson-dir would otherwise show only as a lesson
 * that cannot be found.
 */
static void
main_warn_lesson_dirs(const struct lesson_dirs *ld)
{
	const char *dir;
	char *q;
	int i;

	for (i = 0; (dir = policy_lesson_dir(ld, i)) != NULL; i++) {
		if (!policy_lesson_dir_missing(ld, i))
			continue;
		q = policy_quote(dir);
		fprintf(stderr, "steerlab: lesson directory %s (from %s) is "
		    "not a directory: no lessons are read from it\n", q,
		    policy_lesson_dir_origin(ld, i));
		free(q);
	}
}

/*
 * steerlab --class DIR: the lessons in the lesson directories, and with
 * --lesson NAME its questions as the lesson answers them (for --grade,
 * and for showing the class's answers in the lesson's units).
 */
static int
main_class(struct session *s, struct main_args *a, struct out *o)
{
	struct class_key key;
	struct lesson *l;
	char *cause = NULL, **sha;
	int i, n, rv, have = 0;

	a->class.known = lesson_names(&s->opts.dirs);
	/* What each lesson is now, to tell records of an earlier version. */
	for (n = 0; a->class.known[n] != NULL; n++)
		continue;
	sha = xcalloc((size_t)n + 1, sizeof *sha);
	for (i = 0; i < n; i++) {
		if ((l = lesson_load(s, a->class.known[i], &cause)) != NULL) {
			sha[i] = xstrdup(lesson_sha(l));
			lesson_free(l);
		} else
			sha[i] = xstrdup("");
		free(cause);
		cause = NULL;
	}
	a->class.known_sha = sha;
	if (a->class.lesson != NULL) {
		if (lesson_key(s, a->class.lesson, &key, &cause) == 0)
			have = 1;
		else if (a->class.grade) {
			fprintf(stderr, "steerlab: --class: --grade: %s\n",
			    cause);
			free(cause);
			cause = NULL;
			rv = 1;
			goto out;
		}
		free(cause);
	}
	a->class.key = have ? &key : NULL;
	rv = class_main(&a->class, o);
out:
	if (have)
		class_key_free(&key);
	for (i = 0; i < n; i++)
		free(sha[i]);
	free(sha);
	lesson_names_free(a->class.known);
	return (rv);
}

/* Parse the options, set up the session, and run the chosen face. */
int
main(int argc, char **argv)
{
	static struct session s;
	static struct progress_keep progress;
	struct opts opts;
	struct main_args a;
	struct out o;
	struct batch_state st = { 0, 0, 0 };
	int rv;

	main_std_fds();
	atexit(out_stdout_close);
	setlocale(LC_CTYPE, "");
	main_parse(argc, argv, &opts, &a);
	opts.started = util_now();

	session_init(&s);
	s.opts = opts;
	s.progress = &progress;
	st.stop = opts.exit_on_error;
	s.restricted = a.restricted > policy_env_restricted() ? a.restricted :
	    policy_env_restricted();
	out_stdout(&o, opts.ascii);
	if (a.class.dir == NULL)
		main_warn_lesson_dirs(&s.opts.dirs);

	if (a.class.dir != NULL)
		rv = main_class(&s, &a, &o);
	else if (a.list)
		rv = lesson_list_main(&s, &o, 0);
	else if (opts.lesson != NULL && opts.check)
		rv = lesson_check_main(&s, opts.lesson, a.answers, &o);
	else {
		main_restore(&s, &st);
		rv = main_face(&s, &a, &o, &st);
	}
	free(a.src);
	if (progress_unsaved(&s) != NULL) {
		fprintf(stderr, "steerlab: progress: not saved: %s\n",
		    progress_unsaved(&s));
		if (rv == 0)
			rv = 1;
	}
	return (rv == 0 && record_failed(&s) ? 1 : rv);
}
