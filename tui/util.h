/*
 * util.h -- allocation that cannot fail, formatted strings, and the one
 * fatal-error path.  Allocation failure ends the program through fatal(),
 * which restores the terminal first, so callers never check for NULL.
 */

#ifndef STEERLAB_UTIL_H
#define STEERLAB_UTIL_H

#include <stdarg.h>
#include <stddef.h>

void *xmalloc(size_t);
void *xcalloc(size_t, size_t);
void *xrealloc(void *, size_t);
char *xstrdup(const char *);
char *xstrndup(const char *, size_t);
int xasprintf(char **, const char *, ...)
	    __attribute__((format(printf, 2, 3)));
int xvasprintf(char **, const char *, va_list)
	    __attribute__((format(printf, 2, 0)));

/* A growing byte buffer, NUL-terminated once anything is in it. */
struct buf {
	char *p;
	size_t len, size;
};

void buf_add(struct buf *, const char *, size_t);
void buf_adds(struct buf *, const char *);
void buf_printf(struct buf *, const char *, ...)
	    __attribute__((format(printf, 2, 3)));
/* A struct out write function: ctx is a struct buf. */
void buf_write(void *ctx, const char *, size_t);

/*
 * The time now in whole seconds since 1970, read as date(1) reads it.
 * time() may read the kernel's coarse clock, which at the turn of a
 * second can be a tick behind: a time recorded by it could then fall
 * before one that date +%s gave a moment earlier.
 */
long long util_now(void);

/*
 * Called by fatal() before it prints, to give the terminal back; the
 * screen code sets it while curses is active.
 */
extern void	(*fatal_cleanup)(void);
void fatal(const char *, ...)
	    __attribute__((format(printf, 1, 2), noreturn));

#endif /* STEERLAB_UTIL_H */
