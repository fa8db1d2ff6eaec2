/*
 * crt.c -- the terminal under the full-screen simulator.
 *
 * One crt_init()/crt_done() pair owns curses.  The screen is opened with
 * newterm() rather than initscr(), so that a terminal curses cannot drive
 * is reported instead of ending the program.  SIGHUP, SIGTERM, SIGQUIT
 * and SIGINT get handlers that only record the signal; they are blocked
 * except while crt_wait_ms() sleeps in pselect(), so a signal can never slip
 * in between the check of the flags and the wait.  SIGWINCH and SIGTSTP
 * are left to curses, which turns the first into KEY_RESIZE and suspends
 * and repaints on the second.
 */

#include "config.h"

#include <sys/ioctl.h>
#include <sys/select.h>

#include <errno.h>
#include <stdio.h>
#include <locale.h>
#include <poll.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <wchar.h>
#ifdef HAVE_LANGINFO_H
#include <langinfo.h>
#endif

#include "crt.h"
#include "signals.h"
#include "util.h"

/* term.h, for setupterm(), last: it defines many short macros. */
#if defined(HAVE_NCURSESW_CURSES_H)
#include <ncursesw/term.h>
#else
#include <term.h>
#endif

static const struct crt_glyphs crt_glyphs_utf8 = {
	"\xe2\x94\x82", "\xce\xb2", "\xce\xb4", "\xcf\x89", "\xce\xb6",
	"\xce\xb1", "\xe2\x80\xa6", "\xe2\x96\xb2", "\xe2\x96\xbc"
};
static const struct crt_glyphs crt_glyphs_ascii = {
	"|", "beta", "d", "w", "zeta", "a", "...", "^", "v"
};

const struct crt_glyphs *crt_glyph = &crt_glyphs_ascii;
int crt_utf8;

/*
 * Put the terminal in keypad mode now, not at the first key: curses
 * sends smkx only when it first reads, so the keys of a first burst
 * (Tab and two arrows in one write) would come in the terminal's other
 * mode, ESC [ C for ESC O C, as three unknown bytes each.  The arrows,
 * Home and End of that mode are known too, for terminals that do not
 * switch.
 */
static void
crt_keys_now(WINDOW *in)
{
	static const struct {
		const char *seq;
		int key;
	} normal[] = {
		{ "\033[A", KEY_UP }, { "\033[B", KEY_DOWN },
		{ "\033[C", KEY_RIGHT }, { "\033[D", KEY_LEFT },
		{ "\033[H", KEY_HOME }, { "\033[F", KEY_END }
	};
	size_t i;
	int c;

	for (i = 0; i < sizeof normal / sizeof normal[0]; i++)
		if (key_defined(normal[i].seq) == 0)
			define_key(normal[i].seq, normal[i].key);
	if ((c = wgetch(in)) != ERR)
		ungetch(c);	/* a key typed already is kept for the loop */
}

/* Colour for a role: foreground, background (-1: default), attributes. */
struct crt_colour {
	short fg, bg;
	attr_t attr;
};

static const struct crt_colour crt_colour_table[CRT_NROLES] = {
	[CRT_NORMAL] = { -1, -1, A_NORMAL },
	[CRT_TITLE] = { COLOR_WHITE, COLOR_BLUE, A_BOLD },
	[CRT_HEAD] = { COLOR_YELLOW, -1, A_BOLD },
	[CRT_SELECT] = { COLOR_BLACK, COLOR_CYAN, A_NORMAL },
	[CRT_SELECT_IDLE] = { -1, -1, A_UNDERLINE },
	[CRT_LABEL] = { COLOR_CYAN, -1, A_NORMAL },
	[CRT_UNIT] = { -1, -1, A_NORMAL },
	[CRT_CHOSEN] = { COLOR_GREEN, -1, A_BOLD },
	[CRT_ERROR] = { COLOR_RED, -1, A_BOLD },
	[CRT_UNSTABLE] = { COLOR_WHITE, COLOR_RED, A_BOLD },
	[CRT_NONE] = { -1, -1, A_DIM },
	[CRT_CURVE] = { COLOR_YELLOW, -1, A_BOLD },
	[CRT_REF] = { COLOR_BLUE, -1, A_BOLD },
	[CRT_PIN] = { COLOR_MAGENTA, -1, A_NORMAL },
	[CRT_FRAME] = { -1, -1, A_NORMAL },
	[CRT_STATUS] = { -1, -1, A_NORMAL },
	[CRT_POPUP] = { -1, -1, A_NORMAL }
};

/* Without colour, attributes alone tell the roles apart. */
static const attr_t crt_mono_table[CRT_NROLES] = {
	[CRT_NORMAL] = A_NORMAL,
	[CRT_TITLE] = A_REVERSE,
	[CRT_HEAD] = A_BOLD,
	[CRT_SELECT] = A_REVERSE,
	[CRT_SELECT_IDLE] = A_UNDERLINE,
	[CRT_LABEL] = A_NORMAL,
	[CRT_UNIT] = A_NORMAL,
	[CRT_CHOSEN] = A_BOLD,
	[CRT_ERROR] = A_BOLD,
	[CRT_UNSTABLE] = A_REVERSE | A_BOLD,
	[CRT_NONE] = A_DIM,
	[CRT_CURVE] = A_BOLD,
	[CRT_REF] = A_DIM,
	[CRT_PIN] = A_UNDERLINE,
	[CRT_FRAME] = A_NORMAL,
	[CRT_STATUS] = A_NORMAL,
	[CRT_POPUP] = A_NORMAL
};

static attr_t crt_attrs[CRT_NROLES];
static SCREEN *crt_screen;
static WINDOW *crt_input;	/* a pad: reading never refreshes */
static int crt_altscreen;	/* the terminal has smcup/rmcup */
static sigset_t crt_waitmask;	/* the mask while waiting */
static sigset_t crt_oldmask;	/* the mask before crt_init */
static struct sigaction crt_oldact[4];
static const int crt_signals[4] = {
	SIGHUP, SIGTERM, SIGQUIT, SIGINT
};
static volatile sig_atomic_t crt_sig_term;	/* SIGHUP, SIGTERM or SIGQUIT */
static volatile sig_atomic_t crt_sig_int;

/* Record a signal for the main loop; nothing else is safe here. */
static void
crt_handler(int sig)
{
	if (sig == SIGINT) {
		crt_sig_int = 1;
		signals_note_interrupt();
	}
	else if (crt_sig_term == 0)
		crt_sig_term = sig;
}

/* Is the locale's character set UTF-8? */
static int
crt_locale_utf8(void)
{
#ifdef HAVE_NL_LANGINFO
	const char *cs;

	cs = nl_langinfo(CODESET);
	return (cs != NULL && (strcmp(cs, "UTF-8") == 0 ||
	    strcmp(cs, "utf8") == 0));
#else
	return (0);
#endif
}

int
crt_usable(const char **why)
{
	const char *term;
	char *cup;
	int err;

	term = getenv("TERM");
	if (term == NULL || *term == '\0') {
		*why = "TERM is not set";
		return (0);
	}
	if (strcmp(term, "dumb") == 0) {
		*why = "TERM=dumb cannot move the cursor";
		return (0);
	}
	if (setupterm(NULL, STDOUT_FILENO, &err) != OK) {
		*why = err == -1 ? "the terminfo database cannot be found" :
		    "the terminal type in TERM is unknown";
		return (0);
	}
	cup = tigetstr("cup");
	if (cup == NULL || cup == (char *)-1) {
		del_curterm(cur_term);
		*why = "the terminal in TERM cannot move the cursor";
		return (0);
	}
	if (tigetnum("cols") == 0 || tigetnum("lines") == 0) {
		del_curterm(cur_term);
		*why = "the terminal in TERM has no size";
		return (0);
	}
	del_curterm(cur_term);
	return (1);
}

/* Fill the attribute table from the colour or the monochrome row. */
static void
crt_set_colours(int colour)
{
	short bg;
	int i, deflt;

	if (!colour) {
		for (i = 0; i < CRT_NROLES; i++)
			crt_attrs[i] = crt_mono_table[i];
		return;
	}
	start_color();
	deflt = use_default_colors() == OK;
	for (i = 0; i < CRT_NROLES; i++) {
		const struct crt_colour *c = &crt_colour_table[i];

		if (c->fg == -1 && c->bg == -1) {
			crt_attrs[i] = c->attr;
			continue;
		}
		bg = c->bg;
		if (bg == -1 && !deflt)
			bg = COLOR_BLACK;
		if (i >= COLOR_PAIRS || init_pair((short)i, c->fg == -1 &&
		    !deflt ? COLOR_WHITE : c->fg, bg) != OK)
			crt_attrs[i] = crt_mono_table[i];
		else
			crt_attrs[i] = COLOR_PAIR(i) | c->attr;
	}
}

static void crt_cap_size(void);

int
crt_init(const struct crt_opts *opts, const char **why)
{
	struct sigaction sa;
	sigset_t block;
	size_t i;

	if (crt_screen != NULL)
		return (0);

	/*
	 * Handlers first: curses then leaves SIGINT and SIGTERM alone, and
	 * the signals stay blocked except inside crt_wait_ms().
	 */
	sigemptyset(&block);
	for (i = 0; i < 4; i++)
		sigaddset(&block, crt_signals[i]);
	sigaddset(&block, SIGWINCH);
	sigprocmask(SIG_BLOCK, &block, &crt_oldmask);
	crt_waitmask = crt_oldmask;
	for (i = 0; i < 4; i++)
		sigdelset(&crt_waitmask, crt_signals[i]);
	sigdelset(&crt_waitmask, SIGWINCH);
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = crt_handler;
	sigemptyset(&sa.sa_mask);
	sa.sa_flags = 0;	/* no SA_RESTART: the wait must return */
	for (i = 0; i < 4; i++)
		sigaction(crt_signals[i], &sa, &crt_oldact[i]);
	crt_sig_term = crt_sig_int = 0;

	crt_cap_size();
	if ((crt_screen = newterm(NULL, stdout, stdin)) == NULL) {
		for (i = 0; i < 4; i++)
			sigaction(crt_signals[i], &crt_oldact[i], NULL);
		sigprocmask(SIG_SETMASK, &crt_oldmask, NULL);
		*why = "curses cannot start on this terminal";
		return (-1);
	}
	set_term(crt_screen);
	fatal_cleanup = crt_done;
	{
		char *rmcup = tigetstr("rmcup");

		crt_altscreen = rmcup != NULL && rmcup != (char *)-1;
	}
	cbreak();
	noecho();
	nonl();
	intrflush(stdscr, FALSE);
	keypad(stdscr, TRUE);
	set_escdelay(25);
	typeahead(-1);		/* the loop reads every pending key first */
	curs_set(0);
	if ((crt_input = newpad(1, 1)) == NULL) {
		crt_done();
		*why = "curses cannot make its input window";
		return (-1);
	}
	keypad(crt_input, TRUE);
	nodelay(crt_input, TRUE);
	crt_keys_now(crt_input);

	crt_set_colours(!opts->mono && has_colors());
	crt_utf8 = !opts->ascii && crt_locale_utf8();
	crt_glyph = crt_utf8 ? &crt_glyphs_utf8 : &crt_glyphs_ascii;
	/*
	 * A screen fresh from newterm() flushes its output at every cursor
	 * movement (ncurses 6.4 treats it as not yet started), so that one
	 * frame leaves in dozens of small writes: packets over ssh, and a
	 * half-drawn screen for whoever looks in between.  Leaving it once
	 * before the first frame makes doupdate() resume it as a running
	 * screen, whose frames leave in a few large writes.
	 */
	endwin();
	return (0);
}

void
crt_done(void)
{
	size_t i;

	if (crt_screen == NULL)
		return;
	fatal_cleanup = NULL;
	if (!isendwin()) {
		/*
		 * Without an alternate screen (linux, vt100) the last frame
		 * would stay under the shell's prompt: blank it first.
		 */
		if (!crt_altscreen) {
			werase(stdscr);
			wnoutrefresh(stdscr);
			clearok(curscr, TRUE);
			doupdate();
		}
		curs_set(1);
		endwin();
	}
	delscreen(crt_screen);	/* frees every window, the input pad too */
	crt_screen = NULL;
	crt_input = NULL;
	for (i = 0; i < 4; i++)
		sigaction(crt_signals[i], &crt_oldact[i], NULL);
	sigprocmask(SIG_SETMASK, &crt_oldmask, NULL);
}

attr_t
crt_attr(enum crt_role role)
{
	return (crt_attrs[role]);
}

int
crt_wait_ms(int ms)
{
	struct pollfd pfd;
	struct timespec ts;
	fd_set rfds;
	int n;

	if (crt_sig_term != 0 || crt_sig_int)
		return (0);
	FD_ZERO(&rfds);
	FD_SET(STDIN_FILENO, &rfds);
	ts.tv_sec = ms / 1000;
	ts.tv_nsec = (long)(ms % 1000) * 1000000L;
	n = pselect(STDIN_FILENO + 1, &rfds, NULL, NULL, ms >= 0 ? &ts : NULL,
	    &crt_waitmask);
	if (n < 0)
		return (errno == EINTR ? 0 : -1);
	if (n == 0)
		return (0);
	pfd.fd = STDIN_FILENO;
	pfd.events = POLLIN;
	pfd.revents = 0;
	if (poll(&pfd, 1, 0) == 1 && (pfd.revents & (POLLHUP | POLLERR |
	    POLLNVAL)) && !(pfd.revents & POLLIN))
		return (-1);
	return (1);
}

/*
 * Hold curses to at most CRT_ROWS_MAX x CRT_COLS_MAX cells, whatever the
 * terminal's size: curses keeps three screens of the whole size, so a
 * 3000x3000 terminal would cost about 750 MB (and a hang-up seconds to
 * leave); beyond the cap the terminal stays blank.  curses takes LINES
 * and COLUMNS from the environment over the terminal's own size, so they
 * are set to the capped size before curses starts and before each read,
 * where it handles a change of size.
 */
static void
crt_cap_size(void)
{
	struct winsize ws;
	char num[16];

	if (ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) == -1 || ws.ws_row == 0 ||
	    ws.ws_col == 0)
		return;
	snprintf(num, sizeof num, "%d", ws.ws_row < CRT_ROWS_MAX ?
	    (int)ws.ws_row : CRT_ROWS_MAX);
	setenv("LINES", num, 1);
	snprintf(num, sizeof num, "%d", ws.ws_col < CRT_COLS_MAX ?
	    (int)ws.ws_col : CRT_COLS_MAX);
	setenv("COLUMNS", num, 1);
}

int
crt_getkey(void)
{
	if (crt_input == NULL)
		return (ERR);
	crt_cap_size();
	return (wgetch(crt_input));
}

int
crt_signal(void)
{
	return (crt_sig_term);
}

int
crt_interrupted(void)
{
	int was;

	was = crt_sig_int;
	crt_sig_int = 0;
	return (was);
}

/* The width of one character, and its length in bytes (0 at the end). */
static int
crt_char(const char *s, size_t *len)
{
	mbstate_t ps;
	wchar_t wc;
	size_t n;
	int w;

	if (*s == '\0') {
		*len = 0;
		return (0);
	}
	if (!crt_utf8 || (unsigned char)*s < 0x80) {
		*len = 1;
		return (1);
	}
	memset(&ps, 0, sizeof ps);
	n = mbrtowc(&wc, s, MB_CUR_MAX, &ps);
	if (n == (size_t)-1 || n == (size_t)-2 || n == 0) {
		*len = 1;
		return (1);
	}
	*len = n;
	w = wcwidth(wc);
	return (w < 0 ? 1 : w);
}

int
crt_width(const char *s)
{
	size_t len;
	int w;

	w = 0;
	while (*s != '\0') {
		w += crt_char(s, &len);
		s += len;
	}
	return (w);
}

void
crt_box(WINDOW *w)
{
	const char *h, *v, *c[4];
	int y, x, rows, cols;

	getmaxyx(w, rows, cols);
	if (crt_utf8) {
		h = "\xe2\x94\x80";
		v = "\xe2\x94\x82";
		c[0] = "\xe2\x94\x8c";
		c[1] = "\xe2\x94\x90";
		c[2] = "\xe2\x94\x94";
		c[3] = "\xe2\x94\x98";
	} else {
		h = "-";
		v = "|";
		c[0] = c[1] = c[2] = c[3] = "+";
	}
	for (x = 1; x < cols - 1; x++) {
		mvwaddstr(w, 0, x, h);
		mvwaddstr(w, rows - 1, x, h);
	}
	for (y = 1; y < rows - 1; y++) {
		mvwaddstr(w, y, 0, v);
		mvwaddstr(w, y, cols - 1, v);
	}
	mvwaddstr(w, 0, 0, c[0]);
	mvwaddstr(w, 0, cols - 1, c[1]);
	mvwaddstr(w, rows - 1, 0, c[2]);
	mvwaddstr(w, rows - 1, cols - 1, c[3]);
}

int
crt_addstr(WINDOW *w, const char *s, int maxw)
{
	const char *p;
	size_t len;
	int used, cw;

	used = 0;
	for (p = s; *p != '\0'; p += len) {
		cw = crt_char(p, &len);
		if (used + cw > maxw)
			break;
		used += cw;
	}
	if (p > s)
		waddnstr(w, s, (int)(p - s));
	return (used);
}
