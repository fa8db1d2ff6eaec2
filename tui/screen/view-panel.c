/*
 * view-panel.c -- the parameter panel and the steer-law chooser.
 *
 * The panel walks param_table[]: one row per parameter, its value in the
 * display unit, scrolled when the pane is shorter than the table so that
 * the selected row is always on the screen.  Every change, by a step key
 * or typed, becomes a "set" or "law" command run through cmd_execute(),
 * so that the screen checks and refuses values exactly as the REPL does.
 */

#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tui/fmt.h"
#include "tui/lawtext.h"
#include "tui/param.h"
#include "tui/util.h"
#include "cmdline.h"
#include "view.h"

int
view_param_count(void)
{
	int n;

	for (n = 0; param_table[n].name != NULL; n++)
		;
	return (n);
}

/* The name of a parameter as shown: Greek letters when UTF-8 is on. */
static const char *
view_param_label(const struct param *p, char *buf, size_t len)
{
	if (strcmp(p->name, "Caf") == 0 || strcmp(p->name, "Car") == 0) {
		snprintf(buf, len, "C%s%s", crt_glyph->alpha, p->name + 2);
		return (buf);
	}
	if (strcmp(p->name, "df") == 0) {
		snprintf(buf, len, "%sf", crt_glyph->delta);
		return (buf);
	}
	return (p->name);
}

void
view_param_draw(struct scr *scr, struct scr_pane_win *pw)
{
	const struct param *p;
	char num[FMT_NUMLEN], lab[16], *word;
	attr_t sel;
	int i, y, vw, top;

	werase(pw->win);
	wattrset(pw->win, crt_attr(CRT_HEAD));
	mvwaddstr(pw->win, 0, 1, "Vehicle");
	wattrset(pw->win, crt_attr(CRT_NORMAL));
	if (scr->s->preset[0] != '\0') {
		wprintw(pw->win, " ");
		crt_addstr(pw->win, scr->s->preset, pw->w - 10);
	}
	sel = crt_attr(scr->focus == FOCUS_PARAM ? CRT_SELECT :
	    CRT_SELECT_IDLE);
	vw = pw->w - 1 - 1 - 5 - 8;	/* room for the value */
	/* Scroll when the rows under the title cannot hold every one. */
	top = scr->psel - (pw->h - 1) + 1;
	if (top < 0)
		top = 0;
	for (i = top, y = 1; param_table[i].name != NULL && y < pw->h;
	    i++, y++) {
		p = &param_table[i];
		wmove(pw->win, y, 0);
		wattrset(pw->win, i == scr->psel ? sel : crt_attr(CRT_LABEL));
		waddch(pw->win, ' ');
		/* Five cells: the widest name, f_lag; no value needs ten. */
		crt_addstr(pw->win, view_param_label(p, lab, sizeof lab), 5);
		while (getcurx(pw->win) < 6)
			waddch(pw->win, ' ');
		if (i != scr->psel)
			wattrset(pw->win, crt_attr(CRT_NORMAL));
		if (p->choice != NULL) {
			word = param_format(p, scr->s);
			snprintf(num, sizeof num, "%s", word);
			free(word);
		} else
			fmt_num(num, param_get(p, scr->s));
		wprintw(pw->win, "%*.*s ", vw, vw, num);
		if (i != scr->psel)
			wattrset(pw->win, crt_attr(CRT_UNIT));
		crt_addstr(pw->win, p->unit, pw->w - 2 - getcurx(pw->win));
		if (i == scr->psel)
			while (getcurx(pw->win) < pw->w - 1)
				waddch(pw->win, ' ');
	}
	/* Rows scrolled out of the pane are marked at its edge. */
	wattrset(pw->win, crt_attr(CRT_HEAD));
	if (top > 0)
		mvwaddstr(pw->win, 1, pw->w - 2, crt_glyph->up);
	if (param_table[i].name != NULL)
		mvwaddstr(pw->win, y - 1, pw->w - 2, crt_glyph->down);
	wattrset(pw->win, crt_attr(CRT_FRAME));
	for (y = 0; y < pw->h; y++) {
		wmove(pw->win, y, pw->w - 1);
		waddstr(pw->win, crt_glyph->vline);
	}
}

/* Run "set NAME VALUE UNIT" for the selected parameter. */
static void
view_param_set(struct scr *scr, const struct param *p, const char *value)
{
	char *line;

	xasprintf(&line, "set %s %s %s", p->name, value, p->unit);
	scr_run_command(scr, line, 0);
	free(line);
}

/*
 * The fine step of + and - for the value v of parameter `which' (k of
 * the const law is VIEW_ADAPT_K), adapted to home in on a value: it
 * halves each time the direction turns back, and after two presses the
 * same way it doubles again, up to the coarse step.  A new parameter,
 * or a value changed some other way, starts again from the fine step.
 */
#define VIEW_ADAPT_K	(-1)

static double
view_adapt_fine(struct scr *scr, int which, double v, double fine,
    double coarse, int dir)
{
	struct scr_adapt *a = &scr->adapt;

	if (a->param != which || a->dir == 0 || v != a->value) {
		a->param = which;
		a->step = fine;
		a->run = 0;
	} else if (dir != a->dir) {
		a->step /= 2.0;
		a->run = 0;
	} else if (++a->run >= 2 && a->step < coarse) {
		a->step = a->step * 2.0 < coarse ? a->step * 2.0 : coarse;
	}
	a->dir = dir;
	return (a->step);
}

void
view_param_step(struct scr *scr, int dir, int coarse)
{
	const struct param *p = &param_table[scr->psel];
	char num[64], step[FMT_NUMLEN];
	double v, d;

	d = coarse ? p->coarse : view_adapt_fine(scr, scr->psel,
	    param_get(p, scr->s), p->fine, p->coarse, dir);
	if (coarse)
		scr->adapt.dir = 0;
	v = param_get(p, scr->s) + dir * d;
	/* Twelve digits drop the binary noise of the sum (1.1400000001). */
	snprintf(num, sizeof num, "%.12g", v);
	if (strcmp(num, "-0") == 0)
		strcpy(num, "0");
	view_param_set(scr, p, num);
	if (!coarse && scr->status != NULL && !scr->status_err) {
		scr->adapt.value = param_get(p, scr->s);
		scr_set_status(scr, 0, "%s = %s %s   (step %s %s: it halves "
		    "when you turn back)", p->name, num, p->unit,
		    fmt_num(step, d), p->unit);
	}
}

void
view_param_explain(struct scr *scr)
{
	const struct param *p = &param_table[scr->psel];
	char *value, *range, *title, *body;

	value = param_format(p, scr->s);
	range = param_range(p);
	if (*p->eq != '\0')
		xasprintf(&title, "%s: %s, equation%s %s", p->name, p->label,
		    strchr(p->eq, ' ') != NULL ? "s" : "", p->eq);
	else
		xasprintf(&title, "%s: %s", p->name, p->label);
	xasprintf(&body, "%s = %s\n\n%s [%s]; %s.%s%s%s\n\nEnter types a new "
	    "value; + and - step it.", p->name, value, p->text, p->unit,
	    range, *p->eq != '\0' ? "\n\nPaper equations: " : "", p->eq,
	    *p->eq != '\0' ? " (SAE 880643)." : "");
	scr_popup(scr, title, body);
	free(value);
	free(range);
	free(title);
	free(body);
}

/* The typed value of a parameter has arrived. */
static void
view_param_typed(struct scr *scr, const char *text, void *arg)
{
	const struct param *p = arg;
	char *line;

	while (*text == ' ')
		text++;
	if (*text == '\0')
		return;
	xasprintf(&line, "set %s %s", p->name, text);
	scr_run_command(scr, line, 0);
	free(line);
}

void
view_param_edit(struct scr *scr)
{
	const struct param *p = &param_table[scr->psel];
	char *prompt, num[FMT_NUMLEN], lo[FMT_NUMLEN], hi[FMT_NUMLEN];

	xasprintf(&prompt, "%s (%s to %s %s; typing replaces, arrows edit) "
	    "= ", p->name, fmt_num_digits(lo, p->min, 6),
	    fmt_num_digits(hi, p->max, 6), p->unit);
	/* Start from the value in force, selected: to replace or edit. */
	fmt_num(num, param_get(p, scr->s));
	cmdline_open(scr, prompt, num, view_param_typed, (void *)p);
	cmdline_select(scr);
	free(prompt);
}

int
view_law_count(void)
{
	int n;

	for (n = 0; law_table[n].name != NULL; n++)
		;
	return (n);
}

const char *
view_law_word(int i)
{
	return (law_table[i].name);
}

int
view_law_index(const struct law *l)
{
	return (law_entry_of(l->kind) != NULL ? (int)l->kind : 0);
}

/* Is law kind i a table that needs points before it can be chosen? */
static int
view_law_is_table(int i)
{
	return ((law_table[i].flags & LAW_F_USER) != 0);
}

/* The text of a law command for kind i, keeping the current settings. */
static char *
view_law_line(struct scr *scr, int i)
{
	struct law l;
	char *text, *line;

	if (law_table[i].kind == scr->s->law.kind)
		l = scr->s->law;
	else {
		law_init(&l, law_table[i].kind);
		if (law_table[i].arg == LAW_ARG_RATIO && scr->s->ro_ok &&
		    scr->s->ro.k_none == NULL)
			l.k = scr->s->ro.k;	/* start from the ratio in force */
	}
	text = lawtext_format(&l, 6);
	xasprintf(&line, "law %s", text);
	free(text);
	return (line);
}

/* A law command typed on the ':' line has arrived. */
static void
view_law_typed(struct scr *scr, const char *text, void *arg)
{
	(void)arg;
	scr_run_command(scr, text, 0);
}

void
view_law_choose(struct scr *scr, int i)
{
	char *line;

	scr->lsel = i;
	if (view_law_is_table(i) && law_table[i].kind !=
	    scr->s->law.kind) {
		/* A table needs its points: offer the defaults to edit. */
		line = view_law_line(scr, i);
		cmdline_open(scr, ":", line, view_law_typed, NULL);
		free(line);
		scr_set_status(scr, 0, "edit the points, then Enter "
		    "(Esc leaves the law as it is)");
		return;
	}
	line = view_law_line(scr, i);
	scr_run_command(scr, line, 0);
	free(line);
}

void
view_law_edit(struct scr *scr)
{
	char *line;

	line = view_law_line(scr, view_law_index(&scr->s->law));
	cmdline_open(scr, ":", line, view_law_typed, NULL);
	free(line);
}

void
view_law_step(struct scr *scr, int dir, int coarse)
{
	struct law l;
	char *text, *line, num[64], step[FMT_NUMLEN];
	double d;

	if (law_entry_of(scr->s->law.kind)->arg != LAW_ARG_RATIO) {
		scr_set_status(scr, 1, "+ and - change k of the const law; "
		    "Enter edits the %s law", lawtext_name(scr->s->law.kind));
		return;
	}
	l = scr->s->law;
	d = coarse ? 0.1 : view_adapt_fine(scr, VIEW_ADAPT_K, l.k, 0.01, 0.1,
	    dir);
	if (coarse)
		scr->adapt.dir = 0;
	l.k += dir * d;
	/* Round away the binary noise of repeated steps. */
	snprintf(num, sizeof num, "%.12g", l.k);
	l.k = strtod(num, NULL);
	text = lawtext_format(&l, 6);
	xasprintf(&line, "law %s", text);
	scr_run_command(scr, line, 0);
	if (!coarse && scr->status != NULL && !scr->status_err &&
	    law_entry_of(scr->s->law.kind)->arg == LAW_ARG_RATIO) {
		scr->adapt.value = scr->s->law.k;
		scr_set_status(scr, 0, "%s   (step %s: it halves when you "
		    "turn back)", line, fmt_num(step, d));
	}
	free(text);
	free(line);
}
