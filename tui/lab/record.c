/*
 * record.c -- the transcript: a command file of what was run, with the
 * output as comments.  The format is described in record.h.
 *
 * Output is gathered in memory while a command runs (through a tee that
 * passes every byte on to the command's own out) and written with one
 * write() when it ends, so that a transcript never holds half an entry
 * and a hang-up loses at most the command being run.
 */

#include "config.h"

#include <sys/stat.h>

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "record.h"
#include "tui/cmd.h"
#include "tui/fmt.h"
#include "tui/lawtext.h"
#include "tui/param.h"
#include "tui/policy.h"
#include "tui/util.h"

/* A session's transcript: made by its first record_start(), then kept. */
struct record {
	int fd;		/* the transcript, or -1 */
	char *file;	/* its path */
	int ncmd;	/* commands written */
	int skip;	/* the running command is not written */
	char *as;	/* what to write for it instead, or NULL */
	struct buf out;	/* output of the top-level command */
	int width;	/* plot width noted last; 0: none yet */
	int ascii;	/* plot mode noted last */
	int failed;	/* a write failed: the exit status is 1 */
};

static struct out *rec_enter(struct cmd_frame *, struct out *);
static void rec_leave(struct cmd_frame *, int, char **,
			    const char *);

/* The hook around every command while a transcript is kept. */
static const struct cmd_hook rec_hook = { rec_enter, rec_leave };

/* Append every line of text to b, each after prefix (empty: bare). */
static void
rec_add_lines(struct buf *b, const char *text, size_t len,
    const char *prefix, const char *bare)
{
	const char *p = text, *end, *nl;

	if (len == 0)
		return;		/* text may be NULL then */
	end = text + len;
	while (p < end) {
		if ((nl = memchr(p, '\n', (size_t)(end - p))) == NULL)
			nl = end;
		if (nl == p)
			buf_adds(b, bare);
		else {
			buf_adds(b, prefix);
			buf_add(b, p, (size_t)(nl - p));
		}
		buf_adds(b, "\n");
		p = nl + 1;
	}
}

/* The local time as "2026-12-14 16:50:02 +0000" into buf. */
static void
rec_time(char *buf, size_t size)
{
	time_t now = time(NULL);
	struct tm tm;

	if (localtime_r(&now, &tm) == NULL ||
	    strftime(buf, size, "%Y-%m-%d %H:%M:%S %z", &tm) == 0)
		snprintf(buf, size, "%lld", (long long)now);
}

/*
 * Write all of b to the transcript; 0, or -1 with *cause allocated.  A
 * failed write (a full disk) is cut back to where the entry began, so
 * that the transcript ends at its last whole entry.
 */
static int
rec_flush(struct record *r, struct buf *b, char **cause)
{
	size_t done = 0;
	ssize_t n;
	off_t start;
	char *q;
	int err;

	start = lseek(r->fd, 0, SEEK_END);
	while (done < b->len) {
		n = write(r->fd, b->p + done, b->len - done);
		if (n < 0 && errno == EINTR)
			continue;
		if (n <= 0) {
			err = n < 0 ? errno : ENOSPC;
			if (done > 0 && start != (off_t)-1)
				(void)ftruncate(r->fd, start);
			q = policy_quote(r->file);
			xasprintf(cause, "writing the transcript %s failed: %s",
			    q, strerror(err));
			free(q);
			r->failed = 1;
			return (-1);
		}
		done += (size_t)n;
	}
	b->len = 0;
	return (0);
}

int
record_failed(const struct session *s)
{
	return (s->record != NULL && s->record->failed);
}

/* Close the transcript and forget it (what failed is kept). */
static void
rec_close(struct session *s)
{
	struct record *r = s->record;

	if (r->fd != -1)
		close(r->fd);
	r->fd = -1;
	free(r->file);
	r->file = NULL;
	r->ncmd = 0;
	r->width = 0;
	free(r->out.p);
	memset(&r->out, 0, sizeof r->out);
	cmd_set_hook(s, NULL);
}

/* Is c a byte that needs no quoting in a command word? */
static int
rec_plain(char c)
{
	return (strchr(" \t;#'\"\\", c) == NULL);
}

/* Append word to b quoted so that cmd_parse() gives it back. */
static void
rec_add_word(struct buf *b, const char *w)
{
	const char *p;

	for (p = w; *p != '\0' && rec_plain(*p); p++)
		;
	if (*p == '\0' && p != w) {
		buf_adds(b, w);
		return;
	}
	buf_adds(b, "\"");
	for (p = w; *p != '\0'; p++) {
		if (*p == '"' || *p == '\\')
			buf_adds(b, "\\");
		buf_add(b, p, 1);
	}
	buf_adds(b, "\"");
}

/* A number as the shortest text that reads back as the same double. */
static void
rec_num(char *buf, size_t size, double v)
{
	int digits;

	for (digits = 6; digits < 17; digits++) {
		snprintf(buf, size, "%.*g", digits, v);
		if (strtod(buf, NULL) == v)
			return;
	}
	snprintf(buf, size, "%.17g", v);
}

/*
 * The law as the law command takes it, with the fewest digits that give
 * back the same law.
 */
static char *
rec_law_text(const struct law *l)
{
	struct law back;
	char *exact, *text, *copy, *w[2 * LAW_TABLE_MAX + 16], *p, *cause;
	int digits, n, same;

	exact = lawtext_format(l, 17);
	for (digits = 6; digits < 17; digits++) {
		text = lawtext_format(l, digits);
		copy = xstrdup(text);
		n = 0;
		for (p = strtok(copy, " "); p != NULL &&
		    n < (int)(sizeof w / sizeof w[0]); p = strtok(NULL, " "))
			w[n++] = p;
		same = 0;
		cause = NULL;
		if (p == NULL && lawtext_parse(n, w, &back, &cause) == 0) {
			free(copy);
			copy = lawtext_format(&back, 17);
			same = strcmp(copy, exact) == 0;
		}
		free(cause);
		free(copy);
		if (same) {
			free(exact);
			return (text);
		}
		free(text);
	}
	return (exact);
}

/*
 * The commands that put a fresh session in the state of s (preset or
 * vehicle, u, df, law), one per line with numbers that read back
 * exactly; allocated.
 */
static char *
record_state_commands(const struct session *s)
{
	const struct veh_preset *vp = NULL;
	const struct param *p;
	struct buf b = { NULL, 0, 0 };
	struct session ps;
	char num[64], *law;

	ps = *s;
	if (s->preset[0] != '\0' && (vp = veh_preset_find(s->preset)) != NULL) {
		buf_adds(&b, "preset ");
		buf_adds(&b, vp->name);
		buf_adds(&b, "\n");
		ps.veh = vp->p;
	}
	for (p = param_table; p->name != NULL; p++) {
		/* After the preset, only what differs from it. */
		if (p->vehicle && vp != NULL &&
		    param_get(p, &ps) == param_get(p, s))
			continue;
		rec_num(num, sizeof num, param_get(p, s));
		buf_adds(&b, "set ");
		buf_adds(&b, p->name);
		buf_adds(&b, " ");
		buf_adds(&b, num);
		if (*p->unit != '\0') {
			buf_adds(&b, " ");
			buf_adds(&b, p->unit);
		}
		buf_adds(&b, "\n");
	}
	law = rec_law_text(&s->law);
	buf_adds(&b, "law ");
	buf_adds(&b, law);
	buf_adds(&b, "\n");
	free(law);
	return (b.p);
}

/* Open path for appending, refusing what a transcript must not be. */
static int
rec_open(const char *path, char **cause)
{
	struct stat sb;
	char *q;
	int fd, flags;

	q = policy_quote(path);
#ifdef STEERLAB_FUZZING
	(void)sb;
	(void)fd;
	(void)flags;
	xasprintf(cause, "%s: file writes are compiled out of this build", q);
	free(q);
	return (-1);
#else
	if (*path == '\0') {
		xasprintf(cause, "%s: not a file name", q);
		free(q);
		return (-1);
	}
	if (lstat(path, &sb) == 0 && !S_ISREG(sb.st_mode) &&
	    !S_ISLNK(sb.st_mode)) {
		xasprintf(cause, "%s is %s", q, S_ISDIR(sb.st_mode) ?
		    "a directory" : "not a regular file");
		free(q);
		return (-1);
	}
	/* O_NONBLOCK: a FIFO must not hang the open; it is refused below. */
	fd = open(path, O_WRONLY | O_CREAT | O_APPEND | O_NOFOLLOW |
	    O_NOCTTY | O_NONBLOCK | O_CLOEXEC, 0600);
	if (fd == -1) {
		if (errno == ELOOP)
			xasprintf(cause, "%s is a symbolic link; steerlab does "
			    "not write through links", q);
		else if (errno == EISDIR)
			xasprintf(cause, "%s is a directory", q);
		else
			xasprintf(cause, "%s: cannot open: %s", q,
			    strerror(errno));
		free(q);
		return (-1);
	}
	if (fstat(fd, &sb) != 0 || !S_ISREG(sb.st_mode)) {
		xasprintf(cause, "%s is not a regular file", q);
		goto fail;
	}
	if (sb.st_uid != geteuid()) {
		xasprintf(cause, "%s belongs to another user", q);
		goto fail;
	}
	if ((sb.st_mode & 077) != 0 && fchmod(fd, 0600) != 0) {
		xasprintf(cause, "%s: cannot make it private: %s", q,
		    strerror(errno));
		goto fail;
	}
	if ((flags = fcntl(fd, F_GETFL)) == -1 ||
	    fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) == -1) {
		xasprintf(cause, "%s: %s", q, strerror(errno));
		goto fail;
	}
	free(q);
	return (fd);

fail:
	close(fd);
	free(q);
	return (-1);
#endif
}

int
record_start(struct session *s, const char *path, char **cause)
{
	struct buf b = { NULL, 0, 0 };
	const struct veh_preset *vp;
	struct record *r = s->record;
	char when[64], *law, *state, *line;
	int fd;

	if (r != NULL && r->fd != -1) {
		line = policy_quote(r->file);
		xasprintf(cause, "already recording to %s (record off stops "
		    "it)", line);
		free(line);
		return (-1);
	}
	if (policy_check_write(s, path, cause) != 0)
		return (-1);
	if ((fd = rec_open(path, cause)) == -1)
		return (-1);

	rec_time(when, sizeof when);
	law = lawtext_format(&s->law, 4);
	vp = s->preset[0] != '\0' ? veh_preset_find(s->preset) : NULL;
	xasprintf(&line, "## %s transcript, started %s\n", PACKAGE_STRING,
	    when);
	buf_adds(&b, line);
	free(line);
	if (vp != NULL)
		xasprintf(&line, "## car: %s (%s)\n", vp->name, vp->desc);
	else
		xasprintf(&line, "## car: edited (no preset)\n");
	buf_adds(&b, line);
	free(line);
	xasprintf(&line, "## law: %s\n", law);
	buf_adds(&b, line);
	free(line);
	free(law);
	buf_adds(&b, "## Replay it with steerlab --replay FILE: each command "
	    "prints its \"# \"\n## lines; \"#! \" lines are errors.  The "
	    "state recording began in:\n");
	state = record_state_commands(s);
	buf_adds(&b, state);
	free(state);

	if (r == NULL) {
		r = s->record = xcalloc(1, sizeof *r);
		r->fd = -1;
	}
	r->fd = fd;
	cmd_set_hook(s, &rec_hook);
	r->file = xstrdup(path);
	r->ncmd = 0;
	r->width = 0;
	if (rec_flush(r, &b, cause) != 0) {
		rec_close(s);
		free(b.p);
		return (-1);
	}
	free(b.p);
	return (0);
}

int
record_stop(struct session *s, char **cause)
{
	struct buf b = { NULL, 0, 0 };
	struct record *r = s->record;
	char when[64], *line;
	int rv;

	if (r == NULL || r->fd == -1) {
		xasprintf(cause, "no transcript is being kept");
		return (-1);
	}
	rec_time(when, sizeof when);
	xasprintf(&line, "## stopped %s after %d command%s\n", when,
	    r->ncmd, r->ncmd == 1 ? "" : "s");
	buf_adds(&b, line);
	free(line);
	rv = rec_flush(r, &b, cause);
	free(b.p);
	rec_close(s);
	return (rv);
}

const char *
record_path(const struct session *s)
{
	return (s->record != NULL ? s->record->file : NULL);
}

int
record_count(const struct session *s)
{
	return (s->record != NULL ? s->record->ncmd : 0);
}

void
record_skip(struct session *s)
{
	if (s->record != NULL)
		s->record->skip = 1;
}

void
record_as(struct session *s, int argc, char **argv)
{
	struct buf b = { NULL, 0, 0 };
	struct record *r = s->record;
	int i;

	if (r == NULL || cmd_depth(s) != 1 || argc < 1)
		return;
	for (i = 0; i < argc; i++) {
		if (i > 0)
			buf_adds(&b, " ");
		rec_add_word(&b, argv[i]);
	}
	free(r->as);
	r->as = b.p;
}

/* struct out's write for the tee: pass on, and keep a copy. */
static void
rec_tee_write(void *ctx, const char *s, size_t len)
{
	struct cmd_frame *f = ctx;

	out_write(f->o, s, len);
	buf_add(&f->s->record->out, s, len);
}

/*
 * Before a command: a top-level one writes to a tee that keeps a copy of
 * its output for the transcript.
 */
static struct out *
rec_enter(struct cmd_frame *f, struct out *o)
{
	struct record *r = f->s->record;

	f->o = o;
	f->on = f->depth == 0 && r != NULL && r->fd != -1;
	if (!f->on)
		return (o);
	r->skip = 0;
	free(r->as);
	r->as = NULL;
	r->out.len = 0;
	f->tee.write = rec_tee_write;
	f->tee.ctx = f;
	f->tee.ascii = o != NULL ? o->ascii : 0;
	f->tee.width = o != NULL ? o->width : 80;
	return (&f->tee);
}

/*
 * After it ran: write the command (its words, quoted so that it parses
 * the same), its output and its error, if any.  A failure to write ends
 * the transcript with a message on the command's out.
 */
static void
rec_leave(struct cmd_frame *f, int argc, char **argv, const char *error)
{
	struct buf b = { NULL, 0, 0 };
	struct record *r = f->s->record;
	char *cause = NULL, *line;
	int i;

	if (r == NULL)
		return;
	if (!f->on || r->fd == -1 || r->skip || argc < 1) {
		r->skip = 0;
		return;
	}
	if (f->tee.width != r->width || f->tee.ascii != r->ascii) {
		xasprintf(&line, "## plots: %d columns, %s\n", f->tee.width,
		    f->tee.ascii ? "ASCII" : "UTF-8");
		buf_adds(&b, line);
		free(line);
		r->width = f->tee.width;
		r->ascii = f->tee.ascii;
	}
	if (r->as != NULL)
		buf_adds(&b, r->as);
	for (i = 0; r->as == NULL && i < argc; i++) {
		if (i > 0)
			buf_adds(&b, " ");
		rec_add_word(&b, argv[i]);
	}
	buf_adds(&b, "\n");
	free(r->as);
	r->as = NULL;
	rec_add_lines(&b, r->out.p, r->out.len, "# ", "#");
	if (error != NULL)
		rec_add_lines(&b, error, strlen(error), "#! ", "#!");
	r->out.len = 0;
	if (rec_flush(r, &b, &cause) != 0) {
		/* On stderr as well when the output is not in front of anyone. */
		out_printf(f->o, "record: %s; the transcript stops here\n",
		    cause);
		if (!isatty(STDOUT_FILENO)) {
			fflush(stdout);
			fprintf(stderr, "steerlab: record: %s; the transcript "
			    "stops here\n", cause);
			fflush(stderr);
		}
		free(cause);
		rec_close(f->s);
	} else
		r->ncmd++;
	free(b.p);
}
