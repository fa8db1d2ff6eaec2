/*
 * cmdline.c -- the ':' line of the full-screen simulator.
 *
 * GNU readline does the editing, the history and the completion through
 * its callback interface, while curses keeps the terminal: readline gets
 * no terminal set-up, no signal handlers and no output stream of its
 * own.  Keys come from curses; the few that curses decodes (arrows, Home,
 * End, Delete, Backspace) are turned back into the sequences readline
 * binds by default and fed to it one byte at a time.  Tab completes
 * through complete.c, as in the REPL.  Readline's
 * redisplay only marks the status pane for the next frame, which draws
 * the prompt and the line, scrolled so that the cursor stays in view.
 */

#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <readline/readline.h>
#include <readline/history.h>

#include "tui/complete.h"
#include "tui/repl.h"
#include "tui/util.h"
#include "cmdline.h"

#define CL_QUEUE	64

static struct scr *cl_scr;
static int cl_inited;
static int cl_on;	/* a line is being edited */
static unsigned char cl_queue[CL_QUEUE];
static int cl_head, cl_tail;
static char *cl_prompt;
static cmdline_done_fn cl_done;
static void *cl_arg;
static char *cl_matches;	/* completions on show, or NULL */
static FILE *cl_null;		/* readline's output goes nowhere */
static int cl_selected;		/* the prefill is selected: a key replaces it */
static const char *cl_keep;	/* keys an empty line keeps, or NULL */

/* Hand readline the next queued byte. */
static int
cl_getc(FILE *f)
{
	(void)f;
	if (cl_head == cl_tail)
		return (EOF);
	return (cl_queue[cl_head++ % CL_QUEUE]);
}

/* Are there bytes queued for readline? */
static int
cl_avail(void)
{
	return (cl_head != cl_tail);
}

/* Readline wants the line shown: draw it in the next frame. */
static void
cl_redisplay(void)
{
	if (cl_scr != NULL)
		scr_mark(cl_scr, PANE_STATUS);
}

/* Mark for redrawing what the line and its matches may have covered. */
static void
cl_mark(struct scr *scr)
{
	scr_mark(scr, PANE_STATUS);
	scr_mark(scr, PANE_PLOT_R);
	scr_mark(scr, PANE_PLOT_AY);
	scr_mark(scr, PANE_NARR);
}

/* Leave readline and give the status line back to the screen. */
static void
cl_close(struct scr *scr)
{
	rl_callback_handler_remove();
	cl_on = 0;
	cl_selected = 0;
	cl_keep = NULL;
	free(cl_matches);
	cl_matches = NULL;
	curs_set(0);
	cl_mark(scr);
}

/* Readline has a whole line, or NULL at end of input (Ctrl-D). */
static void
cl_accept(char *line)
{
	struct scr *scr = cl_scr;
	cmdline_done_fn done = cl_done;
	void *arg = cl_arg;

	cl_close(scr);
	if (line == NULL)
		return;
	if (*line != '\0')
		add_history(line);
	done(scr, line, arg);
	free(line);
}

/* Keep several completions, one a line, for the rows above the status. */
static void
cl_show_matches(char **matches, int n, int maxlen)
{
	size_t len;
	int i;

	(void)maxlen;
	free(cl_matches);
	len = 1;
	for (i = 1; i <= n; i++)
		len += strlen(matches[i]) + 1;
	cl_matches = xmalloc(len);
	cl_matches[0] = '\0';
	for (i = 1; i <= n; i++) {
		strcat(cl_matches, matches[i]);
		if (i < n)
			strcat(cl_matches, "\n");
	}
	cl_mark(cl_scr);
}

/* Complete the word that starts at start, as the REPL does. */
static char **
cl_complete(const char *text, int start, int end)
{
	(void)end;
	return (complete_readline(cl_scr->s, text, start));
}

/* Point readline's hooks at the ':' line's functions, or back at its own. */
static void
cl_hooks(int ours)
{
	rl_prep_term_function = ours ? NULL : rl_prep_terminal;
	rl_deprep_term_function = ours ? NULL : rl_deprep_terminal;
	rl_getc_function = ours ? cl_getc : rl_getc;
	rl_input_available_hook = ours ? cl_avail : NULL;
	rl_redisplay_function = ours ? cl_redisplay : rl_redisplay;
	rl_attempted_completion_function = ours ? cl_complete : NULL;
	rl_completion_display_matches_hook = ours ? cl_show_matches : NULL;
}

/* Set readline up once to live inside curses. */
static void
cl_init(const struct scr *scr)
{
	if (cl_inited)
		return;
	cl_inited = 1;
	rl_readline_name = "steerlab";
	rl_catch_signals = 0;
	rl_catch_sigwinch = 0;
	rl_change_environment = 0;
	cl_hooks(1);
	if ((cl_null = fopen("/dev/null", "w")) != NULL)
		rl_outstream = cl_null;
	rl_variable_bind("bell-style", "none");
	rl_variable_bind("enable-bracketed-paste", "off");
	rl_variable_bind("horizontal-scroll-mode", "on");
	repl_readline_restrict(scr->s);
}

void
cmdline_open(struct scr *scr, const char *prompt, const char *prefill,
    cmdline_done_fn done, void *arg)
{
	cl_init(scr);
	if (cl_on)
		rl_callback_handler_remove();
	cl_scr = scr;
	cl_done = done;
	cl_arg = arg;
	cl_head = cl_tail = 0;
	cl_selected = 0;
	cl_keep = NULL;
	free(cl_prompt);
	cl_prompt = xstrdup(prompt);
	/* The prompt is drawn by us; readline sees none. */
	rl_callback_handler_install("", cl_accept);
	cl_on = 1;
	if (prefill != NULL && *prefill != '\0') {
		rl_replace_line(prefill, 0);
		rl_point = rl_end;
	}
	scr_mark(scr, PANE_STATUS);
}

void
cmdline_select(struct scr *scr)
{
	if (cl_on && rl_end > 0) {
		cl_selected = 1;
		scr_mark(scr, PANE_STATUS);
	}
}

void
cmdline_pass(const char *keep)
{
	if (cl_on)
		cl_keep = keep;
}

int
cmdline_active(void)
{
	return (cl_on);
}

void
cmdline_cancel(struct scr *scr)
{
	if (!cl_on)
		return;
	cl_close(scr);
}

/* Queue the bytes of s for readline. */
static void
cl_push(const char *s)
{
	while (*s != '\0' && cl_tail - cl_head < CL_QUEUE)
		cl_queue[cl_tail++ % CL_QUEUE] = (unsigned char)*s++;
}

/*
 * A key on a selected prefill: a printable one replaces it; any other
 * (Left, Right, Backspace, Home, End) edits it from then on.
 */
static void
cl_unselect(struct scr *scr, int key)
{
	cl_selected = 0;
	scr_mark(scr, PANE_STATUS);
	if (key >= ' ' && key <= 255 && key != 127) {
		rl_replace_line("", 0);
		rl_point = 0;
	}
}

int
cmdline_key(struct scr *scr, int key)
{
	char one[2];

	if (!cl_on)
		return (1);
	if (cl_keep != NULL && rl_end == 0 && (key == 27 || (key > ' ' &&
	    key < 127 && strchr(cl_keep, key) == NULL) || key == ' ')) {
		/* An empty line gives up a key that cannot start it. */
		cmdline_cancel(scr);
		return (key == 27);
	}
	if (cl_selected)
		cl_unselect(scr, key);
	if (cl_matches != NULL && key != '\t') {
		free(cl_matches);
		cl_matches = NULL;
		scr_mark(scr, PANE_PLOT_R);
		scr_mark(scr, PANE_PLOT_AY);
		scr_mark(scr, PANE_NARR);
	}
	switch (key) {
	case 27:
	case 7:		/* Ctrl-G, as in readline and emacs */
		cmdline_cancel(scr);
		return (1);
	case KEY_UP:
		cl_push("\033[A");
		break;
	case KEY_DOWN:
		cl_push("\033[B");
		break;
	case KEY_RIGHT:
		cl_push("\033[C");
		break;
	case KEY_LEFT:
		cl_push("\033[D");
		break;
	case KEY_HOME:
		cl_push("\001");
		break;
	case KEY_END:
		cl_push("\005");
		break;
	case KEY_DC:
		if (rl_point < rl_end)
			cl_push("\004");
		break;
	case KEY_BACKSPACE:
	case 8:
		if (rl_end == 0) {	/* backspace on an empty line leaves it */
			cmdline_cancel(scr);
			return (1);
		}
		cl_push("\177");
		break;
	case KEY_ENTER:
	case '\n':
		cl_push("\r");
		break;
	default:
		if (key <= 0 || key > 255)
			return (1);
		one[0] = (char)key;
		one[1] = '\0';
		cl_push(one);
		break;
	}
	while (cl_on && cl_avail())
		rl_callback_read_char();
	if (cl_on)
		scr_mark(scr, PANE_STATUS);
	return (1);
}

/* The width of the first n bytes of s. */
static int
cl_width(const char *s, size_t n)
{
	char *t;
	int w;

	t = xstrndup(s, n);
	w = crt_width(t);
	free(t);
	return (w);
}

void
cmdline_draw(struct scr *scr, struct scr_pane_win *p)
{
	const char *buf;
	size_t start, point, len;
	int pw, room, cx;

	(void)scr;
	werase(p->win);
	wattrset(p->win, crt_attr(CRT_STATUS));
	wmove(p->win, 0, 0);
	/* The prompt may take the line but for room to type a value. */
	pw = scr_addfit(p->win, cl_prompt, p->w - 16);
	buf = rl_line_buffer != NULL ? rl_line_buffer : "";
	len = strlen(buf);
	point = (size_t)rl_point <= len ? (size_t)rl_point : len;
	room = p->w - pw - 1;
	start = 0;
	while (start < point && cl_width(buf + start, point - start) > room) {
		start++;
		while (start < point && ((unsigned char)buf[start] & 0xc0) ==
		    0x80)
			start++;
	}
	if (cl_selected)
		wattrset(p->win, crt_attr(CRT_STATUS) ^ A_REVERSE);
	crt_addstr(p->win, buf + start, room);
	wattrset(p->win, crt_attr(CRT_STATUS));
	cx = pw + cl_width(buf + start, point - start);
	wmove(p->win, 0, cx < p->w ? cx : p->w - 1);
}

const char *
cmdline_matches(void)
{
	return (cl_matches);
}

void
cmdline_free(void)
{
	if (cl_on)
		rl_callback_handler_remove();
	cl_on = 0;
	free(cl_prompt);
	cl_prompt = NULL;
	free(cl_matches);
	cl_matches = NULL;
	complete_readline_done();
	if (cl_null != NULL) {
		rl_outstream = NULL;
		fclose(cl_null);
		cl_null = NULL;
	}
	cl_hooks(0);
	cl_inited = 0;
}
