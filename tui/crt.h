/*
 * crt.h -- the terminal under the full-screen simulator: curses set-up
 * and tear-down, the attribute table (colour or monochrome), the glyph
 * set (UTF-8 or ASCII), and the signals that end the screen.
 *
 * This is also the one place that includes the curses header, whichever
 * name configure found it under.
 */

#ifndef STEERLAB_CRT_H
#define STEERLAB_CRT_H

#if defined(HAVE_NCURSESW_CURSES_H)
#include <ncursesw/curses.h>
#elif defined(HAVE_NCURSES_H)
#include <ncurses.h>
#elif defined(HAVE_CURSES_H)
#include <curses.h>
#else
#error "configure found no curses header"
#endif

#define CRT_ROWS_MAX	160	/* the most rows curses is given */
#define CRT_COLS_MAX	400	/* the most columns */

#include <signal.h>

/* What a piece of the screen is, to pick its attribute. */
enum crt_role {
	CRT_NORMAL,
	CRT_TITLE,	/* the title bar */
	CRT_HEAD,	/* a section heading */
	CRT_SELECT,	/* the selected row of the focused pane */
	CRT_SELECT_IDLE,	/* the selected row of another pane */
	CRT_LABEL,	/* a quantity's name */
	CRT_UNIT,	/* a unit */
	CRT_CHOSEN,	/* the steer law in force */
	CRT_ERROR,	/* a refused command */
	CRT_UNSTABLE,	/* the UNSTABLE flag */
	CRT_NONE,	/* a quantity that does not exist here */
	CRT_CURVE,	/* the current response */
	CRT_REF,	/* the front-steer reference */
	CRT_PIN,	/* the pinned response */
	CRT_FRAME,	/* plot axes and ticks */
	CRT_STATUS,	/* the status line */
	CRT_POPUP,	/* a pop-up's body */
	CRT_NROLES
};

/* The glyphs that differ between UTF-8 and ASCII. */
struct crt_glyphs {
	const char *vline;	/* pane separator */
	const char *beta, *delta, *omega, *zeta, *alpha;
	const char *ellipsis;
	const char *up, *down;	/* more rows above, below the fold */
};

struct crt_opts {
	int mono;	/* no colour, whatever the terminal has (--mono, NO_COLOR) */
	int ascii;	/* only ASCII glyphs */
};

/* Set while the screen is up: the glyphs and whether output is UTF-8. */
extern const struct crt_glyphs *crt_glyph;
extern int crt_utf8;

/*
 * Can stdin/stdout run curses?  0 with *why (static text) when TERM is
 * unset, unknown or dumb, or cannot address the cursor.
 */
int crt_usable(const char **why);
/*
 * Start curses on stdin/stdout, pick colours and glyphs and install the
 * signal handlers; 0, or -1 with *why.  Sets fatal_cleanup.
 */
int crt_init(const struct crt_opts *, const char **why);
/* Give the terminal back; safe to call twice and from fatal(). */
void crt_done(void);
/* The attribute for a role. */
attr_t crt_attr(enum crt_role);

/*
 * Wait until a key can be read, a signal arrived or ms milliseconds
 * passed (-1: no limit).  Returns 1 for input, 0 for a signal (see
 * crt_signal) or the time, -1 when the terminal has gone.
 */
int crt_wait_ms(int ms);
/* The next key if one has arrived, or ERR; never waits nor refreshes. */
int crt_getkey(void);
/*
 * The terminating signal that arrived (SIGHUP, SIGTERM, SIGQUIT), or 0;
 * crt_interrupted() reports and clears a SIGINT.
 */
int crt_signal(void);
int crt_interrupted(void);

/* The display width in cells of the UTF-8 (or ASCII) string s. */
int crt_width(const char *s);
/*
 * Add s to w, at most maxw cells wide, and return the cells used; the
 * string is cut on a character boundary.
 */
int crt_addstr(WINDOW *w, const char *s, int maxw);

/*
 * Draw a frame round the edge of w in the glyph set's own characters
 * (not the alternate character set, which some terminals lack).
 */
void crt_box(WINDOW *w);

#endif /* STEERLAB_CRT_H */
