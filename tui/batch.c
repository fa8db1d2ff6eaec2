/*
 * batch.c -- running lines of commands from -c, a file or a pipe.
 */

#include "config.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "batch.h"
#include "cmd.h"
#include "signals.h"
#include "util.h"

/* Print NAME:LINE: MESSAGE on stderr. */
void
batch_error(const char *name, long lineno, const char *msg)
{
	fflush(stdout);
	if (name != NULL)
		fprintf(stderr, "%s:%ld: %s\n", name, lineno, msg);
	else
		fprintf(stderr, "%s\n", msg);
	fflush(stderr);
}

/* Run a line's commands one by one, carrying on after a failure. */
void
batch_line(struct session *s, const char *line, const char *name,
    long lineno, struct out *o, struct batch_state *st)
{
	struct cmd_list list;
	enum cmd_retval rv;
	char *cause = NULL;
	int i;

	if (cmd_parse(line, &list, &cause) != 0) {
		batch_error(name, lineno, cause);
		free(cause);
		st->failed = 1;
		if (st->stop)
			st->quit = 1;
		return;
	}
	for (i = 0; i < list.n && !st->quit; i++) {
		signals_check(s);
		cause = NULL;
		rv = cmd_run(s, list.cmd[i].argc, list.cmd[i].argv, o, &cause);
		if (rv == CMD_ERROR) {
			batch_error(name, lineno, cause != NULL ? cause :
			    "failed");
			st->failed = 1;
			if (st->stop)
				st->quit = 1;
		} else if (rv == CMD_QUIT)
			st->quit = 1;
		free(cause);
	}
	cmd_list_free(&list);
	signals_flush_stdout(s);
}

/*
 * The next byte of f; a read that a signal interrupted is handled
 * (signals_check() ends the program on a hang-up) and tried again.
 */
static int
batch_getc(FILE *f, const struct session *s)
{
	int c;

	while ((c = getc(f)) == EOF && ferror(f) && errno == EINTR) {
		signals_check(s);
		clearerr(f);
	}
	return (c);
}

/* Read one line, however long, keeping at most CMD_LINE_MAX + 1 bytes. */
int
batch_read_line(const struct session *s, FILE *f, char **line, size_t *len,
    int *nul)
{
	size_t n = 0, size = 128;
	char *buf;
	int c;

	*nul = 0;
	buf = xmalloc(size);
	while ((c = batch_getc(f, s)) != EOF && c != '\n') {
		if (c == '\0')
			*nul = 1;
		if (n < CMD_LINE_MAX + 1) {
			if (n + 1 >= size) {
				size *= 2;
				buf = xrealloc(buf, size);
			}
			buf[n] = (char)c;
		}
		n++;
	}
	if (c == EOF && n == 0) {
		free(buf);
		return (-1);
	}
	if (n > 0 && n <= CMD_LINE_MAX && buf[n - 1] == '\r')
		n--;
	buf[n < CMD_LINE_MAX + 1 ? n : CMD_LINE_MAX + 1] = '\0';
	*line = buf;
	*len = n;
	return (0);
}

/* Run a whole stream of commands. */
int
batch_file(struct session *s, FILE *f, const char *name, struct out *o,
    struct batch_state *st)
{
	char *line, *msg;
	size_t len;
	long lineno = 0;
	int nul;

	while (!st->quit && batch_read_line(s, f, &line, &len, &nul) == 0) {
		signals_check(s);
		lineno++;
		/* A UTF-8 byte order mark, as some editors write, is no text. */
		if (lineno == 1 && strncmp(line, "\xef\xbb\xbf", 3) == 0) {
			memmove(line, line + 3, strlen(line + 3) + 1);
			len -= 3;
		}
		if (len > CMD_LINE_MAX || nul) {
			if (nul)
				xasprintf(&msg, "NUL byte in the line");
			else
				xasprintf(&msg, "line too long (%zu bytes; "
				    "the limit is %d)", len, CMD_LINE_MAX);
			batch_error(name, lineno, msg);
			free(msg);
			st->failed = 1;
			if (st->stop)
				st->quit = 1;
		} else
			batch_line(s, line, name, lineno, o, st);
		free(line);
	}
	if (ferror(f)) {
		xasprintf(&msg, "%s: read error: %s", name, strerror(errno));
		batch_error(NULL, 0, msg);
		free(msg);
		st->failed = 1;
		return (-1);
	}
	return (0);
}
