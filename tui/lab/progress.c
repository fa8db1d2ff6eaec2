/*
 * progress.c -- lesson progress in the state directory.  The format and
 * the rules are in progress.h.
 *
 * Each mark takes a lock (progress.lock, flock()), reads the file
 * afresh, changes the one step and writes the file back atomically, so
 * that sessions of the same student running at once lose no step.  A copy of the last
 * progress seen is kept in memory: in strict restricted mode and in a
 * replay it is the only one, and it answers when the file cannot be read.
 */

#include "config.h"

#include <sys/file.h>
#include <sys/stat.h>

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "progress.h"
#include "tui/policy.h"
#include "tui/signals.h"
#include "tui/statefile.h"
#include "tui/units.h"
#include "tui/util.h"

#define PROG_LOCK_WAIT	5	/* seconds to wait for another session [s] */

static const char *const prog_states[] = { "none", "ran", "done", "error" };
static const char *const prog_results[] = {
	"given", "right", "wrong", "solved"
};

/* One change to the progress: a step's state or an answer. */
struct prog_change {
	int step;
	enum progress_state state;	/* PROGRESS_NONE: an answer */
	const char *results;
	const struct progress_answer *answer;
	int sim_only;	/* only answer's sim is new */
	const struct progress_try *try;	/* how the answer was given */
	int hint;	/* a hint was asked for (state PROGRESS_NONE) */
	const char *sha;	/* the lesson's content, or NULL: not known */
};

/* SIGALRM while waiting for the lock: only to end the wait in flock(). */
static void
prog_alarm(int sig)
{
	(void)sig;
}

/*
 * Lock the progress file at path against the other sessions of the same
 * user (two ssh windows) for one read-modify-write: path.lock beside it,
 * held with flock() until the descriptor is closed (the file itself is
 * replaced by each write, so it cannot hold the lock).  Another session
 * is waited for at most PROG_LOCK_WAIT seconds, saying so on o after the
 * first; a
 * hang-up during the wait ends the program as between commands.  The
 * descriptor; -1 when the lock cannot be had (the change then goes ahead
 * as it would without one); -2 when the other session held it too long.
 */
static int
prog_lock(const struct session *s, const char *path, struct out *o)
{
	struct sigaction sa, old;
	char *lock;
	int fd, rv, e, waited = 0;

	xasprintf(&lock, "%s.lock", path);
	fd = open(lock, O_RDWR | O_CREAT | O_NOFOLLOW | O_NOCTTY | O_CLOEXEC,
	    0600);
	free(lock);
	if (fd == -1)
		return (-1);
	if (flock(fd, LOCK_EX | LOCK_NB) == 0)
		return (fd);
	/* Wait in flock(), woken each second by an alarm to look around. */
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = prog_alarm;
	sigemptyset(&sa.sa_mask);
	sigaction(SIGALRM, &sa, &old);
	for (;;) {
		alarm(1);
		rv = flock(fd, LOCK_EX);
		e = errno;
		alarm(0);
		if (rv == 0 || e != EINTR)
			break;
		signals_check(s);	/* a hang-up ends the program */
		if (++waited == 1) {
			out_printf(o, "progress: waiting for another steerlab "
			    "of yours (it holds %s.lock)\n", path);
			fflush(stdout);	/* said now, not after the wait */
		}
		if (waited >= PROG_LOCK_WAIT)
			break;
	}
	sigaction(SIGALRM, &old, NULL);
	if (rv == 0)
		return (fd);
	close(fd);
	return (e == EINTR ? -2 : -1);
}

/* Is s kept from the progress file (strict, a replay, a fuzzed build)? */
static int
prog_memory_only(const struct session *s)
{
#ifdef STEERLAB_FUZZING
	(void)s;
	return (1);
#else
	return (policy_check_state(s, NULL) != 0);
#endif
}

void
progress_free(struct progress *p)
{
	int i;

	for (i = 0; i < p->n; i++) {
		free(p->lesson[i].step);
		free(p->lesson[i].answer);
	}
	free(p->lesson);
	p->lesson = NULL;
	p->n = 0;
}

/* A deep copy of src into dst (which holds nothing). */
static void
prog_copy(struct progress *dst, const struct progress *src)
{
	int i;
	size_t sz;

	dst->n = src->n;
	dst->lesson = NULL;
	if (src->n == 0)
		return;
	dst->lesson = xcalloc((size_t)src->n, sizeof *dst->lesson);
	for (i = 0; i < src->n; i++) {
		dst->lesson[i] = src->lesson[i];
		sz = (size_t)src->lesson[i].nsteps * sizeof *dst->lesson[i].step;
		dst->lesson[i].step = xmalloc(sz);
		memcpy(dst->lesson[i].step, src->lesson[i].step, sz);
		sz = (size_t)src->lesson[i].nanswers *
		    sizeof *dst->lesson[i].answer;
		dst->lesson[i].answer = sz > 0 ? xmalloc(sz) : NULL;
		if (sz > 0)
			memcpy(dst->lesson[i].answer, src->lesson[i].answer, sz);
	}
}

/* Is name a lesson name that can be kept? */
static int
prog_name_ok(const char *name)
{
	const char *p;

	if (name == NULL || *name == '\0' || *name == '.' || *name == '-' ||
	    strlen(name) > PROGRESS_NAME_MAX)
		return (0);
	for (p = name; *p != '\0'; p++) {
		if (!((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') ||
		    (*p >= '0' && *p <= '9') || *p == '-' || *p == '_' ||
		    *p == '.'))
			return (0);
	}
	return (1);
}

struct progress_lesson *
progress_find(const struct progress *p, const char *name)
{
	int i;

	for (i = p->n - 1; i >= 0; i--)
		if (!p->lesson[i].old && strcmp(p->lesson[i].name, name) == 0)
			return (&p->lesson[i]);
	return (NULL);
}

/* Is sha a content kept, PROGRESS_SHA_LEN lowercase hex digits? */
static int
prog_sha_ok(const char *sha)
{
	return (sha != NULL && strlen(sha) == PROGRESS_SHA_LEN &&
	    strspn(sha, "0123456789abcdef") == PROGRESS_SHA_LEN);
}

int
progress_changed(const struct progress_lesson *l, int nsteps, const char *sha)
{
	return (l->nsteps != nsteps || (prog_sha_ok(sha) &&
	    prog_sha_ok(l->sha) && strcmp(l->sha, sha) != 0));
}

/* Add a lesson of nsteps unplayed steps to p; returns it. */
static struct progress_lesson *
prog_add(struct progress *p, const char *name, int nsteps)
{
	struct progress_lesson *l;

	p->lesson = xrealloc(p->lesson, (size_t)(p->n + 1) * sizeof *p->lesson);
	l = &p->lesson[p->n++];
	memset(l, 0, sizeof *l);
	snprintf(l->name, sizeof l->name, "%s", name);
	l->nsteps = nsteps;
	l->step = xcalloc((size_t)nsteps, sizeof *l->step);
	return (l);
}

int
progress_count(const char *w, int max)
{
	long v = 0;
	const char *p;

	if (*w == '\0' || strlen(w) > 7 || *w == '0')
		return (-1);
	for (p = w; *p != '\0'; p++) {
		if (*p < '0' || *p > '9')
			return (-1);
		v = v * 10 + (*p - '0');
	}
	return (v <= max ? (int)v : -1);
}

int
progress_time(const char *w, long long *t)
{
	long long v = 0;
	const char *p;

	if (*w == '\0' || strlen(w) > 12)
		return (-1);
	for (p = w; *p != '\0'; p++) {
		if (*p < '0' || *p > '9')
			return (-1);
		v = v * 10 + (*p - '0');
	}
	*t = v;
	return (0);
}

/* Split line into at most max blank-separated words; the count. */
static int
prog_words(char *line, char **w, int max)
{
	char *p = line;
	int n = 0;

	for (;;) {
		while (*p == ' ' || *p == '\t')
			p++;
		if (*p == '\0')
			return (n);
		if (n == max)
			return (max + 1);
		w[n++] = p;
		while (*p != '\0' && *p != ' ' && *p != '\t')
			p++;
		if (*p != '\0')
			*p++ = '\0';
	}
}

/* Does s hold a control character other than a tab? */
static int
prog_has_control(const char *s)
{
	for (; *s != '\0'; s++)
		if (((unsigned char)*s < 0x20 && *s != '\t') || *s == 0x7f)
			return (1);
	return (0);
}

/* The answer to question name of step (0-based) in l, or NULL. */
static struct progress_answer *
prog_find_answer(const struct progress_lesson *l, int step, const char *name)
{
	int i;

	for (i = 0; i < l->nanswers; i++) {
		if (l->answer[i].step == step &&
		    strcmp(l->answer[i].name, name) == 0)
			return (&l->answer[i]);
	}
	return (NULL);
}

/* Add a to l, or replace the answer to the same question. */
static void
prog_put_answer(struct progress_lesson *l, const struct progress_answer *a)
{
	struct progress_answer *old = prog_find_answer(l, a->step, a->name);

	if (old == NULL) {
		l->answer = xrealloc(l->answer, (size_t)(l->nanswers + 1) *
		    sizeof *l->answer);
		old = &l->answer[l->nanswers++];
	}
	*old = *a;
}

/* Parse an "answer" line into p; NULL, or the error. */
static const char *
prog_answer_line(struct progress *p, char **w, int n)
{
	struct progress_lesson *l;
	struct progress_answer a;
	const char *why;
	int i, k;

	if (n != 8 && n != 9)
		return ("an answer line is: answer NAME N QUESTION KIND TRIES "
		    "RESULT VALUE [SIM]");
	if ((l = progress_find(p, w[1])) == NULL)
		return ("an answer in a lesson not listed before it");
	if ((i = progress_count(w[2], l->nsteps)) < 0)
		return ("N must be a step of the lesson");
	memset(&a, 0, sizeof a);
	a.step = i - 1;
	if (!prog_name_ok(w[3]))
		return ("bad question name");
	snprintf(a.name, sizeof a.name, "%s", w[3]);
	if (strcmp(w[4], "ask") != 0 && strcmp(w[4], "predict") != 0)
		return ("KIND must be predict or ask");
	a.ask = w[4][0] == 'a';
	/* 0 tries: solved (lesson solve) before any answer. */
	if (strcmp(w[5], "0") == 0)
		a.tries = 0;
	else if ((a.tries = progress_count(w[5], 100000)) < 0)
		return ("TRIES must be a count");
	for (k = PROGRESS_GIVEN; k <= PROGRESS_SOLVED; k++)
		if (strcmp(w[6], prog_results[k]) == 0)
			break;
	if (k > PROGRESS_SOLVED)
		return ("RESULT must be given, right, wrong or solved");
	a.result = (enum progress_result)k;
	if (units_number(w[7], &a.value, &why) != 0)
		return ("VALUE must be a number");
	if (n == 9 && units_number(w[8], &a.sim, &why) != 0)
		return ("SIM must be a number");
	a.has_sim = n == 9;
	a.plays = 1;
	if (prog_find_answer(l, a.step, a.name) != NULL)
		return ("the question is listed twice");
	prog_put_answer(l, &a);
	return (NULL);
}

/* The question of a typed or again line (w[1] to w[3]), or NULL. */
static struct progress_answer *
prog_line_answer(struct progress *p, char **w, const char **why)
{
	struct progress_lesson *l;
	struct progress_answer *a;
	int i;

	if ((l = progress_find(p, w[1])) == NULL) {
		*why = "a line of a lesson not listed before it";
		return (NULL);
	}
	if ((i = progress_count(w[2], l->nsteps)) < 0) {
		*why = "N must be a step of the lesson";
		return (NULL);
	}
	if ((a = prog_find_answer(l, i - 1, w[3])) == NULL)
		*why = "a line of a question not answered before it";
	return (a);
}

/* Parse a "typed", "again" or "hints" line into p; NULL, or the error. */
static const char *
prog_extra_line(struct progress *p, char **w, int n)
{
	struct progress_lesson *l;
	struct progress_answer *a;
	const char *why = NULL;
	double v;
	int i, k;

	if (strcmp(w[0], "hints") == 0) {
		if (n != 4)
			return ("a hints line is: hints NAME N COUNT");
		if ((l = progress_find(p, w[1])) == NULL)
			return ("hints of a lesson not listed before it");
		if ((i = progress_count(w[2], l->nsteps)) < 0)
			return ("N must be a step of the lesson");
		if ((k = progress_count(w[3], 100000)) < 0)
			return ("COUNT must be a count");
		l->step[i - 1].hints = k;
		return (NULL);
	}
	if (strcmp(w[0], "typed") == 0) {
		if (n != 5 && n != 6)
			return ("a typed line is: typed NAME N QUESTION NUMBER "
			    "[UNIT]");
		if ((a = prog_line_answer(p, w, &why)) == NULL)
			return (why);
		if (strlen(w[4]) > PROGRESS_TYPED_MAX ||
		    units_number(w[4], &v, &why) != 0)
			return ("NUMBER must be a number");
		if (n == 6 && (strlen(w[5]) > PROGRESS_TYPED_MAX ||
		    strspn(w[5], "abcdefghijklmnopqrstuvwxyz"
		    "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789/^*_-") !=
		    strlen(w[5])))
			return ("UNIT must be a unit");
		snprintf(a->typed, sizeof a->typed, "%s", w[4]);
		snprintf(a->unit, sizeof a->unit, "%s", n == 6 ? w[5] : "");
		return (NULL);
	}
	if (n != 7)
		return ("an again line is: again NAME N QUESTION PLAYS "
		    "FIRSTTRIES FIRSTRESULT");
	if ((a = prog_line_answer(p, w, &why)) == NULL)
		return (why);
	if ((a->plays = progress_count(w[4], 100000)) < 2)
		return ("PLAYS must be a count from 2");
	if (strcmp(w[5], "0") == 0)
		a->first_tries = 0;
	else if ((a->first_tries = progress_count(w[5], 100000)) < 0)
		return ("FIRSTTRIES must be a count");
	for (k = PROGRESS_GIVEN; k <= PROGRESS_SOLVED; k++)
		if (strcmp(w[6], prog_results[k]) == 0)
			break;
	if (k > PROGRESS_SOLVED)
		return ("FIRSTRESULT must be given, right, wrong or solved");
	a->first_result = (enum progress_result)k;
	return (NULL);
}

/* Parse one "lesson" or "step" line into p; NULL, or the error. */
static const char *
prog_line(struct progress *p, char **w, int n)
{
	struct progress_lesson *l;
	struct progress_step *st;
	long long t = 0;
	int steps, at, i, k;

	if (strcmp(w[0], "lesson") == 0) {
		if (n != 4 && n != 5)
			return ("a lesson line is: lesson NAME STEPS AT "
			    "[STARTED]");
		if (!prog_name_ok(w[1]))
			return ("bad lesson name");
		/* A second record: the first is of an earlier version. */
		if ((l = progress_find(p, w[1])) != NULL) {
			if (l->sha[0] == '\0')
				return ("the lesson is listed twice (without a "
				    "content line, which an earlier version's "
				    "record needs)");
			for (i = 0; i < p->n; i++)
				if (p->lesson[i].old &&
				    strcmp(p->lesson[i].name, w[1]) == 0)
					return ("the lesson is listed three "
					    "times (one earlier version is "
					    "kept)");
			l->old = 1;
		}
		if (p->n >= PROGRESS_MAX_LESSONS)
			return ("more lessons than the 200 kept");
		if ((steps = progress_count(w[2], PROGRESS_MAX_STEPS)) < 0)
			return ("STEPS must be a count from 1 to 1000");
		for (i = 0, k = steps; i < p->n; i++)
			k += p->lesson[i].nsteps;
		if (k > PROGRESS_MAX_ALLSTEPS)
			return ("more steps in all than the 20000 kept");
		if ((at = progress_count(w[3], steps)) < 0)
			return ("AT must be a step from 1 to STEPS");
		if (n == 5 && progress_time(w[4], &t) != 0)
			return ("STARTED must be a time in seconds since 1970");
		l = prog_add(p, w[1], steps);
		l->at = at - 1;
		l->started = n == 5 ? t : 0;
		return (NULL);
	}
	if (strcmp(w[0], "step") == 0) {
		if (n != 5 && n != 6)
			return ("a step line is: step NAME N STATE RESULTS "
			    "[DONE]");
		if ((l = progress_find(p, w[1])) == NULL)
			return ("a step of a lesson not listed before it");
		if ((i = progress_count(w[2], l->nsteps)) < 0)
			return ("N must be a step of the lesson");
		st = &l->step[i - 1];
		if (st->state != PROGRESS_NONE)
			return ("the step is listed twice");
		for (k = PROGRESS_RAN; k <= PROGRESS_ERROR; k++)
			if (strcmp(w[3], prog_states[k]) == 0)
				break;
		if (k > PROGRESS_ERROR)
			return ("STATE must be ran, done or error");
		if (strcmp(w[4], ".") != 0) {
			if (strlen(w[4]) > PROGRESS_MAX_EXPECT ||
			    strspn(w[4], "+-") != strlen(w[4]))
				return ("RESULTS must be '.' or up to 64 of "
				    "'+' and '-'");
			snprintf(st->results, sizeof st->results, "%s", w[4]);
		}
		if (n == 6 && progress_time(w[5], &st->done_at) != 0)
			return ("DONE must be a time in seconds since 1970");
		st->state = (enum progress_state)k;
		return (NULL);
	}
	if (strcmp(w[0], "content") == 0) {
		if (n != 3)
			return ("a content line is: content NAME SHA");
		if ((l = progress_find(p, w[1])) == NULL)
			return ("the content of a lesson not listed before it");
		if (l->sha[0] != '\0')
			return ("the lesson's content is listed twice");
		if (strcmp(w[2], "-") != 0 && !prog_sha_ok(w[2]))
			return ("SHA must be 16 hex digits or -");
		snprintf(l->sha, sizeof l->sha, "%s", w[2]);
		return (NULL);
	}
	if (strcmp(w[0], "answer") == 0)
		return (prog_answer_line(p, w, n));
	if (strcmp(w[0], "typed") == 0 || strcmp(w[0], "again") == 0 ||
	    strcmp(w[0], "hints") == 0)
		return (prog_extra_line(p, w, n));
	return ("unknown line (lesson, content, step or answer expected)");
}

int
progress_parse(struct progress *p, const char *name, const char *buf,
    size_t len, char **cause)
{
	const char *q = buf, *end = buf + len, *nl, *err;
	char *line, *w[10];
	long lineno = 0;
	int n, header = 0, version = 0;

	p->n = 0;
	p->lesson = NULL;
	if (memchr(buf, '\0', len) != NULL) {
		xasprintf(cause, "%s: NUL byte in the file", name);
		return (-1);
	}
	while (q < end) {
		lineno++;
		if ((nl = memchr(q, '\n', (size_t)(end - q))) == NULL)
			nl = end;
		line = xstrndup(q, (size_t)(nl - q));
		q = nl + 1;
		if (prog_has_control(line)) {
			err = "control character in the line";
			goto bad;
		}
		n = prog_words(line, w, 9);
		if (n == 0 || w[0][0] == '#') {
			free(line);
			continue;
		}
		if (!header) {
			if (n != 2 || strcmp(w[0], "steerlab-progress") != 0) {
				err = "not a progress file (the first line "
				    "must be steerlab-progress VERSION)";
				goto bad;
			}
			if ((version = progress_count(w[1], 100000)) < 0) {
				err = "the version must be a whole number "
				    "from 1";
				goto bad;
			}
			header = 1;
			free(line);
			continue;
		}
		if (n > 9) {
			err = "too many words";
			goto bad;
		}
		if ((err = prog_line(p, w, n)) != NULL)
			goto bad;
		free(line);
	}
	if (!header) {
		xasprintf(cause, "%s: empty (the first line must be "
		    "steerlab-progress VERSION)", name);
		return (-1);
	}
	return (0);

bad:
	free(line);
	progress_free(p);
	if (version > PROGRESS_VERSION) {
		xasprintf(cause, "%s:%ld: %s: the file is format %d, from a "
		    "newer steerlab; this one reads format %d and the lines it "
		    "knows", name, lineno, err, version, PROGRESS_VERSION);
		return (-2);
	}
	xasprintf(cause, "%s:%ld: %s", name, lineno, err);
	return (-1);
}

/* A known time t as " SECONDS" into buf, else nothing. */
static void
prog_stamp(char *buf, size_t size, long long t)
{
	if (t > 0)
		snprintf(buf, size, " %lld", t);
	else
		buf[0] = '\0';
}

char *
progress_format(const struct progress *p)
{
	const struct progress_lesson *l;
	const struct progress_step *st;
	const struct progress_answer *a;
	char *s, *add, sim[40], when[24];
	int i, j;

	xasprintf(&s, "steerlab-progress %d\n", PROGRESS_VERSION);
	for (i = 0; i < p->n; i++) {
		l = &p->lesson[i];
		prog_stamp(when, sizeof when, l->started);
		xasprintf(&add, "%slesson %s %d %d%s\n", s, l->name,
		    l->nsteps, l->at + 1, when);
		free(s);
		s = add;
		if (l->sha[0] != '\0' || l->old) {
			xasprintf(&add, "%scontent %s %s\n", s, l->name,
			    l->sha[0] != '\0' ? l->sha : "-");
			free(s);
			s = add;
		}
		for (j = 0; j < l->nsteps; j++) {
			st = &l->step[j];
			if (st->state == PROGRESS_NONE)
				continue;
			prog_stamp(when, sizeof when, st->done_at);
			xasprintf(&add, "%sstep %s %d %s %s%s\n", s, l->name,
			    j + 1, prog_states[st->state],
			    st->results[0] != '\0' ? st->results : ".", when);
			free(s);
			s = add;
		}
		for (j = 0; j < l->nanswers; j++) {
			a = &l->answer[j];
			sim[0] = '\0';
			if (a->has_sim)
				snprintf(sim, sizeof sim, " %.17g", a->sim);
			xasprintf(&add, "%sanswer %s %d %s %s %d %s %.17g%s\n", s,
			    l->name, a->step + 1, a->name, a->ask ? "ask" :
			    "predict", a->tries, prog_results[a->result],
			    a->value, sim);
			free(s);
			s = add;
			if (a->typed[0] != '\0') {
				xasprintf(&add, "%styped %s %d %s %s%s%s\n", s,
				    l->name, a->step + 1, a->name, a->typed,
				    a->unit[0] != '\0' ? " " : "", a->unit);
				free(s);
				s = add;
			}
			if (a->plays > 1) {
				xasprintf(&add, "%sagain %s %d %s %d %d %s\n", s,
				    l->name, a->step + 1, a->name, a->plays,
				    a->first_tries,
				    prog_results[a->first_result]);
				free(s);
				s = add;
			}
		}
		for (j = 0; j < l->nsteps; j++) {
			if (l->step[j].hints <= 0)
				continue;
			xasprintf(&add, "%shints %s %d %d\n", s, l->name, j + 1,
			    l->step[j].hints);
			free(s);
			s = add;
		}
	}
	return (s);
}

/* Keep why the progress was lost (the first reason), for the exit. */
static void
prog_lost(const struct session *s, char *cause)
{
	if (s->progress != NULL && s->progress->unsaved == NULL)
		s->progress->unsaved = cause;
	else
		free(cause);
}

const char *
progress_unsaved(const struct session *s)
{
	return (s->progress != NULL ? s->progress->unsaved : NULL);
}

/* Say a problem once per process (each time without a keeper), on o. */
static void
prog_warn(const struct session *s, struct out *o, const char *msg)
{
	if (s->progress != NULL) {
		if (s->progress->warned)
			return;
		s->progress->warned = 1;
	}
	out_printf(o, "progress: %s\n", msg);
}

/* Forget that a problem was said: the next one is said again. */
static void
prog_unwarn(const struct session *s)
{
	if (s->progress != NULL)
		s->progress->warned = 0;
}

/*
 * Read the progress file into p.  0 (p empty if there is no file yet);
 * 1 if it is damaged (*cause says how, p empty); -1 if it cannot be
 * read or is of a later version that cannot be read (*cause): such a
 * file is not to be replaced.
 */
static int
prog_read(struct progress *p, const char *path, char **cause)
{
	struct stat sb;
	char *buf, *q;
	size_t len;
	int rv;

	p->n = 0;
	p->lesson = NULL;
	if (lstat(path, &sb) != 0) {
		if (errno == ENOENT)
			return (0);
		q = policy_quote(path);
		xasprintf(cause, "%s: %s", q, strerror(errno));
		free(q);
		return (-1);
	}
	if (S_ISLNK(sb.st_mode)) {
		q = policy_quote(path);
		xasprintf(cause, "%s is a symbolic link; steerlab does not "
		    "follow links in its state directory", q);
		free(q);
		return (-1);
	}
	if (statefile_read(path, PROGRESS_MAX, &buf, &len, cause) != 0)
		return (-1);
	rv = progress_parse(p, path, buf, len, cause);
	free(buf);
	return (rv == 0 ? 0 : rv == -2 ? -1 : 1);
}

/* Replace the copy in memory by p. */
static void
prog_remember(const struct session *s, const struct progress *p)
{
	if (s->progress == NULL)
		return;
	progress_free(&s->progress->seen);
	prog_copy(&s->progress->seen, p);
}

/*
 * Put answer a, given as t says, in l: its tries added to those of the
 * plays before, a fresh try at a question already answered a new play
 * (the first play's tries and result kept for "at the first try").
 */
static void
prog_add_try(struct progress_lesson *l, const struct progress_answer *a,
    const struct progress_try *t)
{
	const struct progress_answer *old = prog_find_answer(l, a->step,
	    a->name);
	struct progress_answer n = *a;

	n.plays = 1;
	n.tries = t->tried;
	if (old != NULL) {
		n.plays = old->plays;
		n.first_tries = old->first_tries;
		n.first_result = old->first_result;
		n.tries = old->tries + t->tried;
		if (t->fresh && old->result != PROGRESS_WRONG) {
			if (old->plays == 1) {
				n.first_tries = old->tries;
				n.first_result = old->result;
			}
			n.plays = old->plays + 1;
		}
		if (!n.has_sim && old->has_sim) {
			n.has_sim = 1;
			n.sim = old->sim;
		}
		if (t->typed == NULL) {
			/* lesson solve: the last answer typed stays */
			memcpy(n.typed, old->typed, sizeof n.typed);
			memcpy(n.unit, old->unit, sizeof n.unit);
		}
	}
	if (t->typed != NULL) {
		snprintf(n.typed, sizeof n.typed, "%s", t->typed);
		snprintf(n.unit, sizeof n.unit, "%s", t->unit != NULL ?
		    t->unit : "");
		if (strlen(t->typed) > PROGRESS_TYPED_MAX ||
		    strchr(n.typed, ' ') != NULL || strchr(n.unit, ' ') != NULL)
			n.typed[0] = n.unit[0] = '\0';
	}
	prog_put_answer(l, &n);
}

int
progress_first(const struct progress_answer *a, enum progress_result *result)
{
	*result = a->plays > 1 ? a->first_result : a->result;
	return (a->plays > 1 ? a->first_tries : a->tries);
}

int
progress_answer_get(const struct session *s, const char *name, int nsteps,
    const char *sha, int step, const char *qname, struct progress_answer *a)
{
	struct progress p;
	const struct progress_lesson *l;
	const struct progress_answer *found = NULL;
	char *problem;

	progress_get(s, &p, &problem);
	free(problem);
	if ((l = progress_find(&p, name)) != NULL &&
	    !progress_changed(l, nsteps, sha) &&
	    (found = prog_find_answer(l, step, qname)) != NULL)
		*a = *found;
	progress_free(&p);
	return (found != NULL ? 0 : -1);
}

int
progress_first_try(const struct progress_answer *a)
{
	enum progress_result r;

	return (progress_first(a, &r) == 1 && r == PROGRESS_RIGHT);
}

/* Drop record i of p. */
static void
prog_drop(struct progress *p, int i)
{
	free(p->lesson[i].step);
	free(p->lesson[i].answer);
	memmove(&p->lesson[i], &p->lesson[i + 1], (size_t)(p->n - i - 1) *
	    sizeof *p->lesson);
	p->n--;
}

/*
 * The record of lesson name in p for the version of nsteps steps and
 * content sha: the one there, or a new one when there is none or it is
 * of another version, which is then kept as the earlier version's (the
 * one kept before dropped) while the bounds allow.
 */
static struct progress_lesson *
prog_current(struct progress *p, const char *name, int nsteps,
    const char *sha)
{
	struct progress_lesson *l;
	int i, k;

	if ((l = progress_find(p, name)) != NULL &&
	    progress_changed(l, nsteps, sha)) {
		for (i = 0; i < p->n; i++) {
			if (p->lesson[i].old &&
			    strcmp(p->lesson[i].name, name) == 0) {
				prog_drop(p, i);
				break;
			}
		}
		l = progress_find(p, name);
		for (i = 0, k = nsteps; i < p->n; i++)
			k += p->lesson[i].nsteps;
		if (p->n < PROGRESS_MAX_LESSONS && k <= PROGRESS_MAX_ALLSTEPS)
			l->old = 1;
		else
			prog_drop(p, (int)(l - p->lesson));
		l = NULL;
	}
	if (l == NULL)
		l = prog_add(p, name, nsteps);
	if (l->sha[0] == '\0' && prog_sha_ok(sha))
		snprintf(l->sha, sizeof l->sha, "%s", sha);
	return (l);
}

/* Record one change in p. */
static void
prog_update(struct progress *p, const char *name, int nsteps,
    const struct prog_change *ch)
{
	struct progress_lesson *l;
	struct progress_step *st;
	struct progress_answer *a;
	enum progress_state state = ch->state;
	const char *results = ch->results;
	long long now = util_now();
	size_t n;

	l = prog_current(p, name, nsteps, ch->sha);
	if (l->started == 0)
		l->started = now;
	if (ch->answer != NULL && ch->sim_only) {
		if ((a = prog_find_answer(l, ch->answer->step,
		    ch->answer->name)) != NULL) {
			a->has_sim = 1;
			a->sim = ch->answer->sim;
		}
		return;
	}
	if (ch->hint) {
		l->step[ch->step].hints++;
		return;
	}
	l->at = ch->step;
	if (ch->answer != NULL) {
		prog_add_try(l, ch->answer, ch->try);
		return;
	}
	st = &l->step[ch->step];
	/*
	 * A step once done stays done when it is played again, and keeps
	 * the time it was first done (none if that was before times were
	 * kept).
	 */
	if (state == PROGRESS_DONE && st->state != PROGRESS_DONE &&
	    st->done_at == 0)
		st->done_at = now;
	if (!(st->state == PROGRESS_DONE && state == PROGRESS_RAN))
		st->state = state;
	if (results != NULL) {
		n = strspn(results, "+-");
		if (n > PROGRESS_MAX_EXPECT)
			n = PROGRESS_MAX_EXPECT;
		memcpy(st->results, results, n);
		st->results[n] = '\0';
	}
}

/* Record one change in the copy in memory. */
static void
prog_update_mem(const struct session *s, const char *name, int nsteps,
    const struct prog_change *ch)
{
	if (s->progress != NULL)
		prog_update(&s->progress->seen, name, nsteps, ch);
}

static int prog_commit(const struct session *, const char *, int,
		    const struct prog_change *, struct out *);

int
progress_mark(const struct session *s, const char *name, int nsteps,
    const char *sha, int step, enum progress_state state, const char *results,
    struct out *o)
{
	struct prog_change ch = { step, state, results, NULL, 0, NULL, 0, sha };

	if (state < PROGRESS_RAN || state > PROGRESS_ERROR)
		return (0);
	return (prog_commit(s, name, nsteps, &ch, o));
}

/*
 * Start the record of question qname at step, all else zero: 0 when
 * qname is not a name progress keeps.
 */
static int
prog_answer_init(struct progress_answer *a, int step, const char *qname)
{
	if (!prog_name_ok(qname))
		return (0);
	memset(a, 0, sizeof *a);
	a->step = step;
	snprintf(a->name, sizeof a->name, "%s", qname);
	return (1);
}

int
progress_answer(const struct session *s, const char *name, int nsteps,
    const char *sha, int step, const char *qname, int ask,
    const struct progress_try *t, enum progress_result result, double value,
    struct out *o)
{
	struct progress_answer a;
	struct prog_change ch = { step, PROGRESS_NONE, NULL, &a, 0, t, 0, sha };

	if (!isfinite(value) || !prog_answer_init(&a, step, qname))
		return (0);
	a.ask = ask;
	a.result = result;
	a.value = value;
	return (prog_commit(s, name, nsteps, &ch, o));
}

int
progress_compared(const struct session *s, const char *name, int nsteps,
    int step, const char *qname, double sim, struct out *o)
{
	struct progress_answer a;
	struct prog_change ch = { step, PROGRESS_NONE, NULL, &a, 1, NULL, 0,
	    NULL };

	if (!isfinite(sim) || !prog_answer_init(&a, step, qname))
		return (0);
	a.sim = sim;
	return (prog_commit(s, name, nsteps, &ch, o));
}

int
progress_hint(const struct session *s, const char *name, int nsteps,
    const char *sha, int step, struct out *o)
{
	struct prog_change ch = { step, PROGRESS_NONE, NULL, NULL, 0, NULL, 1,
	    sha };

	if (step < 0 || step >= nsteps)
		return (0);
	return (prog_commit(s, name, nsteps, &ch, o));
}

/* Make change ch to the progress of lesson name, and save it. */
static int
prog_commit(const struct session *s, const char *name, int nsteps,
    const struct prog_change *ch, struct out *o)
{
	struct progress p;
	char *path, *bad, *cause = NULL, *text, *msg;
	int rv, lock, step = ch->step;

	if (!prog_name_ok(name) || nsteps < 1 || nsteps > PROGRESS_MAX_STEPS ||
	    step < 0 || step >= nsteps)
		return (0);
	if (prog_memory_only(s) || (s->progress != NULL &&
	    s->progress->locked_out)) {
		prog_update_mem(s, name, nsteps, ch);
		return (0);
	}
	if (statefile_path(PROGRESS_FILE, &path, &cause) != 0) {
		prog_update_mem(s, name, nsteps, ch);
		xasprintf(&msg, "not saved: %s", cause);
		prog_warn(s, o, msg);
		free(msg);
		prog_lost(s, cause);
		return (-1);
	}
	if ((lock = prog_lock(s, path, o)) == -2) {
		if (s->progress != NULL)
			s->progress->locked_out = 1;
		prog_update_mem(s, name, nsteps, ch);
		prog_unwarn(s);		/* the other session may save later */
		xasprintf(&msg, "not saved: another steerlab of yours held "
		    "the progress file for %d s; this one goes on without "
		    "saving it", PROG_LOCK_WAIT);
		prog_warn(s, o, msg);
		free(msg);
		free(path);
		return (-1);
	}
	rv = prog_read(&p, path, &cause);
	if (rv < 0) {
		/* Never overwrite a file that could not be read. */
		if (lock != -1)
			close(lock);
		prog_update_mem(s, name, nsteps, ch);
		xasprintf(&msg, "not saved: %s", cause);
		prog_warn(s, o, msg);
		free(msg);
		free(cause);
		free(path);
		return (-1);
	}
	if (rv > 0) {
		xasprintf(&bad, "%s.bad", path);
		if (rename(path, bad) == 0)
			xasprintf(&msg, "%s; kept as %s, starting afresh",
			    cause, bad);
		else
			xasprintf(&msg, "%s; starting afresh", cause);
		/* Said even if an earlier problem was: this one is new. */
		prog_unwarn(s);
		prog_warn(s, o, msg);
		free(msg);
		free(bad);
		free(cause);
		cause = NULL;
	}
	prog_update(&p, name, nsteps, ch);
	prog_remember(s, &p);
	text = progress_format(&p);
	rv = statefile_write_atomic(path, text, strlen(text), &cause);
	if (lock != -1)
		close(lock);
	if (rv != 0) {
		xasprintf(&msg, "not saved: %s", cause);
		prog_warn(s, o, msg);
		free(msg);
		prog_lost(s, cause);
	}
	free(text);
	free(path);
	progress_free(&p);
	return (rv == 0 ? 0 : -1);
}

void
progress_get(const struct session *s, struct progress *p, char **problem)
{
	char *path, *cause = NULL;
	int rv;

	*problem = NULL;
	if (!prog_memory_only(s) &&
	    statefile_path(PROGRESS_FILE, &path, &cause) == 0) {
		rv = prog_read(p, path, &cause);
		free(path);
		if (rv == 0) {
			prog_remember(s, p);
			return;
		}
		if (rv > 0) {
			*problem = cause;
			return;
		}
	}
	*problem = cause;
	if (s->progress != NULL)
		prog_copy(p, &s->progress->seen);
	else
		memset(p, 0, sizeof *p);
}
