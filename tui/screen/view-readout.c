/*
 * view-readout.c -- the law chooser line and the live readouts.
 *
 * Every number here is a field of the session's struct mdl_readouts,
 * named, scaled and explained by readout_table[]; this file only lays
 * them out.  A quantity that does not exist in the current state shows
 * "none"; the line under the readouts says what the selected one is, or
 * the model's reason for its "none", and the explain key shows the
 * paper's equation and the paragraph behind it.
 */

#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tui/fmt.h"
#include "tui/lawtext.h"
#include "tui/readout.h"
#include "tui/util.h"
#include "view.h"

/*
 * The readouts on the screen, in order, in two columns.  k is on the
 * law's line above them (with the reason for its "none" under them when
 * the law chooser has the focus), which leaves its cell to SM.
 */
static const char *const view_readouts[] = {
	"K", "u_char", "u_crit", "Q", "t*", "SM", "r_ss",
	"Ay_ss", "beta_ss", "R", "t90_r", "t90_Ay", "wn", "zeta"
};
#define VIEW_NREADOUTS	((int)(sizeof view_readouts / sizeof view_readouts[0]))
#define VIEW_RO_ROWS	7
#define VIEW_ABOUT_COL	21	/* where a wide cell says what it shows */
#define VIEW_ABOUT_MIN	16	/* and the room that needs */
#define VIEW_COL1_MAX	(VIEW_ABOUT_COL + 22)	/* the first column's longest */

int
view_readout_count(void)
{
	return (VIEW_NREADOUTS);
}

/* The readout's name as shown: Greek letters when UTF-8 is on. */
static const char *
view_readout_label(const char *name, char *buf, size_t len)
{
	if (strcmp(name, "beta_ss") == 0)
		snprintf(buf, len, "%s_ss", crt_glyph->beta);
	else if (strcmp(name, "wn") == 0)
		snprintf(buf, len, "%sn", crt_glyph->omega);
	else if (strcmp(name, "zeta") == 0)
		snprintf(buf, len, "%s", crt_glyph->zeta);
	else
		snprintf(buf, len, "%s", name);
	return (buf);
}

/* Draw the law chooser: every kind, the one in force marked. */
static void
view_law_draw(struct scr *scr, struct scr_pane_win *pw)
{
	const struct law_entry *k;
	int i, cur, room;
	char num[FMT_NUMLEN], *text;
	WINDOW *w = pw->win;

	cur = view_law_index(&scr->s->law);
	wmove(w, 0, 0);
	for (i = 0; (k = &law_table[i])->name != NULL; i++) {
		if (getcurx(w) + (int)strlen(k->name) + 3 > pw->w)
			break;
		wattrset(w, crt_attr(CRT_NORMAL));
		if (i > 0 || i != cur)
			waddch(w, ' ');
		if (i == cur)
			waddch(w, '[');
		if (scr->focus == FOCUS_LAW && i == scr->lsel)
			wattrset(w, crt_attr(CRT_SELECT));
		else if (i == cur)
			wattrset(w, crt_attr(CRT_CHOSEN));
		waddstr(w, k->name);
		wattrset(w, crt_attr(CRT_NORMAL));
		if (i == cur)
			waddch(w, ']');
	}

	/* The ratio in force and the law's settings. */
	wmove(w, 1, 1);
	wattrset(w, crt_attr(CRT_HEAD));
	waddstr(w, "Law ");
	wattrset(w, crt_attr(CRT_LABEL));
	waddstr(w, "k ");
	wattrset(w, crt_attr(CRT_NORMAL));
	waddstr(w, scr->s->ro_ok && scr->s->ro.k_none == NULL ?
	    fmt_num(num, scr->s->ro.k) : "none");
	wattrset(w, crt_attr(CRT_LABEL));
	waddstr(w, "  k_L ");
	wattrset(w, crt_attr(CRT_NORMAL));
	waddstr(w, scr->s->ro_ok && scr->s->ro.k_none == NULL ?
	    fmt_num(num, scr->s->ro.kL) : "none");
	waddstr(w, "  ");
	room = pw->w - getcurx(w) - 1;
	if (room > 4) {
		text = lawtext_format(&scr->s->law, 4);
		wattrset(w, crt_attr(CRT_UNIT));
		scr_addfit(w, text, room);
		free(text);
	}
}

/*
 * Draw readout i at (y, x), cw cells wide: its name, its value or
 * "none" (the reason is on the line under the readouts), and, when the
 * cell is wide enough, what it is.
 */
static void
view_readout_cell(struct scr *scr, WINDOW *w, int i, int y, int x, int cw)
{
	const struct readout *r;
	const char *none;
	char num[FMT_NUMLEN], lab[16];
	double v;
	int used, selected, about;

	selected = i == scr->rsel;
	wmove(w, y, x);
	wattrset(w, selected ? crt_attr(scr->focus == FOCUS_READOUT ?
	    CRT_SELECT : CRT_SELECT_IDLE) : crt_attr(CRT_LABEL));
	if ((r = readout_find(view_readouts[i])) == NULL) {
		crt_addstr(w, view_readouts[i], cw);
		return;
	}
	cw--;		/* a blank between the columns */
	used = crt_addstr(w, view_readout_label(r->name, lab, sizeof lab), 7);
	for (; used < 8; used++)
		waddch(w, ' ');
	if (readout_value(r, scr->s, &v, &none) == 0) {
		if (!selected)
			wattrset(w, crt_attr(CRT_NORMAL));
		fmt_num(num, v);
		used += crt_addstr(w, num, cw - used);
		if (*r->unit != '\0' && used + 1 < cw) {
			waddch(w, ' ');
			used++;
			if (!selected)
				wattrset(w, crt_attr(CRT_UNIT));
			used += crt_addstr(w, r->unit, cw - used);
		}
	} else {
		if (!selected)
			wattrset(w, crt_attr(CRT_NONE));
		used += crt_addstr(w, "none", cw - used);
	}
	about = cw - VIEW_ABOUT_COL >= VIEW_ABOUT_MIN;
	if (selected)
		for (; used < (about ? VIEW_ABOUT_COL - 1 : cw); used++)
			waddch(w, ' ');
	if (about && used < VIEW_ABOUT_COL) {
		wattrset(w, crt_attr(CRT_UNIT));
		wmove(w, y, x + VIEW_ABOUT_COL);
		scr_addfit(w, r->label, cw - VIEW_ABOUT_COL);
	}
}

/* The readout the line under the readouts and e are about. */
static const struct readout *
view_readout_current(const struct scr *scr)
{
	return (readout_find(scr->focus == FOCUS_LAW ? "k" :
	    view_readouts[scr->rsel]));
}

/*
 * The line under the readouts: what the selected readout is and where
 * the paper has it, or why it does not exist in this state; with the law
 * chooser in focus, the law's k, whose line has no room for its reason.
 */
static void
view_readout_about(struct scr *scr, WINDOW *w, int y, int width)
{
	const struct readout *r;
	const char *none;
	char *text;
	double v;

	if ((r = view_readout_current(scr)) == NULL)
		return;
	wmove(w, y, 1);
	if (readout_value(r, scr->s, &v, &none) != 0) {
		wattrset(w, crt_attr(CRT_NONE));
		xasprintf(&text, "%s none: %s", r->name, none);
	} else {
		wattrset(w, crt_attr(CRT_UNIT));
		xasprintf(&text, "%s: %s%s%s; e explains", r->name, r->label,
		    *r->eq != '\0' ? ", equation " : "", r->eq);
	}
	scr_addfit(w, text, width);
	free(text);
}

void
view_info_draw(struct scr *scr, struct scr_pane_win *pw)
{
	struct session *s = scr->s;
	WINDOW *w = pw->win;
	char num[FMT_NUMLEN], num2[FMT_NUMLEN];
	int i, cw, y;

	werase(w);
	view_law_draw(scr, pw);
	/*
	 * Two columns; when they are wide enough to say what each readout
	 * is, the first (short names) gives the second the room it spares.
	 */
	cw = (pw->w - 1) / 2;
	if (cw - 1 - VIEW_ABOUT_COL >= VIEW_ABOUT_MIN && cw > VIEW_COL1_MAX)
		cw = VIEW_COL1_MAX;
	for (i = 0; i < VIEW_NREADOUTS; i++) {
		y = 2 + i % VIEW_RO_ROWS;
		if (y >= pw->h)
			continue;
		if (i < VIEW_RO_ROWS)
			view_readout_cell(scr, w, i, y, 1, cw);
		else
			view_readout_cell(scr, w, i, y, 1 + cw, pw->w - 1 - cw);
	}

	if (2 + VIEW_RO_ROWS + 1 < pw->h)
		view_readout_about(scr, w, 2 + VIEW_RO_ROWS + 1, pw->w - 2);

	/* The stability flag, where nobody can miss it. */
	y = 2 + VIEW_RO_ROWS;
	if (y >= pw->h)
		return;
	wmove(w, y, 1);
	if (!s->ro_ok) {
		wattrset(w, crt_attr(CRT_ERROR));
		crt_addstr(w, s->ro_why, pw->w - 2);
	} else if (!s->ro.stable) {
		wattrset(w, crt_attr(CRT_UNSTABLE));
		waddstr(w, " UNSTABLE ");
		wattrset(w, crt_attr(CRT_ERROR));
		waddch(w, ' ');
		if (s->ro.ucrit.none == NULL) {
			wprintw(w, "u = %s m/s is above u_crit = %s m/s",
			    fmt_num(num, s->u), fmt_num(num2,
			    s->ro.ucrit.value));
		} else
			crt_addstr(w, "the response grows without bound",
			    pw->w - getcurx(w) - 1);
	} else {
		wattrset(w, crt_attr(CRT_NONE));
		wprintw(w, "stable: eigenvalues %s", fmt_num(num,
		    s->ro.eig_re[0]));
		if (s->ro.eig_im[0] != 0.0)
			wprintw(w, " %s %sj", s->ro.eig_im[0] < 0 ? "-" : "+",
			    fmt_num(num2, s->ro.eig_im[0] < 0 ?
			    -s->ro.eig_im[0] : s->ro.eig_im[0]));
		else
			wprintw(w, ", %s", fmt_num(num2, s->ro.eig_re[1]));
		waddstr(w, " 1/s");
	}
}

void
view_readout_explain(struct scr *scr)
{
	const struct readout *r;
	char *value, *title, *body;

	if ((r = view_readout_current(scr)) == NULL)
		return;
	value = readout_format(r, scr->s);
	if (*r->eq != '\0')
		xasprintf(&title, "%s: %s, equation %s", r->name, r->label,
		    r->eq);
	else
		xasprintf(&title, "%s: %s", r->name, r->label);
	xasprintf(&body, "%s = %s\n\n%s%s%s%s", r->name, value, r->text,
	    *r->eq != '\0' ? "\n\nPaper equation: " : "", r->eq,
	    *r->eq != '\0' ? " (SAE 880643)." : "");
	scr_popup(scr, title, body);
	free(value);
	free(title);
	free(body);
}
