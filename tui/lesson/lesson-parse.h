/*
 * lesson-parse.h -- what lesson-parse.c, which reads a lesson's lines,
 * shares with lesson-dir.c, which reads its directives: the parser's
 * state and the parts of a directive line.
 */

#ifndef STEERLAB_LESSON_PARSE_H
#define STEERLAB_LESSON_PARSE_H

#include "lesson-int.h"
#include "tui/util.h"

#define LESSON_DEPTH	8	/* deepest include nesting */

/* What a line after task:, ask: or predict: may be. */
enum block {
	BLOCK_NONE,
	BLOCK_TASK,	/* hint, until, only, ran, solution, to the step's end */
	BLOCK_ASK,	/* answer, hint, solution */
	BLOCK_PREDICT	/* example */
};

/* The parser's state while reading one lesson and its includes. */
struct parser {
	struct lesson *l;
	const struct session *s;	/* restricted mode limits includes */
	char *heading;			/* heading in force */
	int newstep;			/* the next item starts a step */
	char *para;			/* paragraph being collected */
	const char *para_file;
	int para_line;
	int para_shown;			/* its last line is a display line */
	enum block block;		/* after task:, ask: or predict: */
	int question;			/* the ask: or predict: item, in the step */
	char *stack[LESSON_DEPTH + 1];	/* real paths being read */
	int depth;
	char *cause;
	struct buf text;		/* every line read, for l->sha */
};

/* One directive line, split. */
struct dline {
	const char *file;
	int line;
	int top;	/* in the lesson file, not an include */
	const char *kw;
	const char *tags;	/* between the keyword and ':' */
	const char *arg;	/* after ':' */
};

/* lesson-parse.c */

/* Fail the parse with "FILE:LINE: message"; -1. */
int parse_fail(struct parser *p, const char *file, int line,
		    const char *fmt, ...) __attribute__((format(printf, 4, 5)));
/* Append an item to the current step, starting a step if needed. */
struct item *parse_item(struct parser *p, enum item_kind kind,
		    const char *file, int line);
/* End the paragraph being collected, if any. */
void parse_flush(struct parser *p);
/* Check the {EXPR} parts of a command line or a text; 0 or -1. */
int parse_interp(struct parser *p, const char *file, int line,
		    const char *text, int command);
/* Read the file at path, included from file from at line; 0 or -1. */
int parse_file(struct parser *p, const char *path, const char *from,
		    int line);

/* lesson-dir.c */

/* Is line "keyword [tags]: rest"?  Split it into d's parts if so. */
int dir_split(char *line, struct dline *d);
/* Read one directive line; 0 or -1. */
int dir_parse(struct parser *p, const struct dline *d);
/* The directive line looks like but is not ("expct:"), or NULL. */
const char *dir_near_miss(const char *line);

#endif /* STEERLAB_LESSON_PARSE_H */
