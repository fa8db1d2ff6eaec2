/*
 * complete.c -- the candidates for a word of a command line, from the
 * command table's .complete field and the tables of parameters,
 * readouts, laws, presets, units and lessons.  The REPL's readline hook
 * and the full screen's ':' line both call complete_readline(), so that
 * Tab offers the same words in each.
 */

#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <readline/readline.h>

#include "cmd.h"
#include "complete.h"
#include "lawtext.h"
#include "param.h"
#include "readout.h"
#include "tui/lesson/lesson.h"
#include "units.h"
#include "util.h"

/* Most words in a command before the one completed that matter. */
#define COMPLETE_WORDS	(CMD_COMPLETE_MAX + 1)

/* The candidates for one word. */
struct complete {
	char **cand;	/* sorted, without repeats, NULL-terminated */
	int n;
	int files;	/* the word may be a file name: the caller adds those */
};

/* Add s to the candidates if it starts with text. */
static void
complete_add(struct complete *c, const char *text, const char *s)
{
	if (strncmp(s, text, strlen(text)) != 0)
		return;
	c->cand = xrealloc(c->cand, (size_t)(c->n + 2) * sizeof *c->cand);
	c->cand[c->n++] = xstrdup(s);
	c->cand[c->n] = NULL;
}

/* Add each blank-separated word of list that starts with text. */
static void
complete_add_words(struct complete *c, const char *text, const char *list)
{
	const char *p;
	char *w;
	size_t len;

	for (p = list; p != NULL && *p != '\0'; p += len) {
		p += strspn(p, " ");
		if ((len = strcspn(p, " ")) == 0)
			break;
		w = xstrndup(p, len);
		complete_add(c, text, w);
		free(w);
	}
}

/* Add the units of the parameter called name (the first argument). */
static void
complete_add_units(struct complete *c, const char *text, const char *name)
{
	const struct param *p;
	const struct unit *un;
	int i;

	if (name == NULL || (p = param_find(name)) == NULL)
		return;
	for (i = 0; (un = units_at(i)) != NULL; i++) {
		/* A unit with a blank cannot be typed as one word. */
		if (un->dim == p->dim && strchr(un->name, ' ') == NULL)
			complete_add(c, text, un->name);
	}
}

/* Add every candidate of the kinds in what. */
static void
complete_add_kinds(const struct session *s, struct complete *c,
    const char *text, unsigned what, const struct cmd_entry *ce,
    const char *arg1)
{
	const struct cmd_entry **e;
	const struct law_entry *k;
	const struct veh_preset *vp;
	const struct param *p;
	const struct readout *r;
	const char *const *o;
	char **names;
	int i;

	if (what & CMD_C_COMMAND) {
		for (e = cmd_table; *e != NULL; e++) {
			complete_add(c, text, (*e)->name);
			if ((*e)->alias != NULL)
				complete_add(c, text, (*e)->alias);
		}
	}
	if (what & CMD_C_PARAM)
		for (p = param_table; p->name != NULL; p++)
			complete_add(c, text, p->name);
	if (what & CMD_C_READOUT)
		for (r = readout_table; r->name != NULL; r++)
			complete_add(c, text, r->name);
	if (what & CMD_C_LAW)
		for (k = law_table; k->name != NULL; k++)
			complete_add(c, text, k->name);
	if (what & CMD_C_LAW_OPTION)
		for (o = lawtext_options; *o != NULL; o++)
			complete_add(c, text, *o);
	if (what & CMD_C_PRESET)
		for (vp = veh_presets; vp->name != NULL; vp++)
			complete_add(c, text, vp->name);
	if (what & CMD_C_UNIT)
		complete_add_units(c, text, arg1);
	if (what & CMD_C_LESSON) {
		names = lesson_names(&s->opts.dirs);
		for (i = 0; names[i] != NULL; i++)
			complete_add(c, text, names[i]);
		lesson_names_free(names);
	}
	if ((what & CMD_C_WORDS) && ce != NULL)
		complete_add_words(c, text, ce->words);
}

/* What argument i (1 for the first) of ce completes to. */
static unsigned
complete_arg(const struct cmd_entry *ce, int i)
{
	int j;

	if (ce->upper >= 0 && i > ce->upper)
		return (0);
	if (i <= CMD_COMPLETE_MAX)
		return (ce->complete[i - 1] & ~CMD_C_MORE);
	/* Past the table: the last kind, if it says it repeats. */
	for (j = CMD_COMPLETE_MAX - 1; j >= 0; j--) {
		if (ce->complete[j] != 0)
			return ((ce->complete[j] & CMD_C_MORE) ?
			    ce->complete[j] & ~CMD_C_MORE : 0);
	}
	return (0);
}

/* Order two candidates. */
static int
complete_cmp(const void *a, const void *b)
{
	return (strcmp(*(char *const *)a, *(char *const *)b));
}

/* Sort the candidates and drop repeats. */
static void
complete_sort(struct complete *c)
{
	int i, j;

	if (c->n == 0)
		return;
	qsort(c->cand, (size_t)c->n, sizeof *c->cand, complete_cmp);
	for (i = j = 1; i < c->n; i++) {
		if (strcmp(c->cand[i], c->cand[j - 1]) == 0)
			free(c->cand[i]);
		else
			c->cand[j++] = c->cand[i];
	}
	c->n = j;
	c->cand[j] = NULL;
}

/*
 * The candidates for the word that starts at byte start of line and
 * begins with text: only those starting with text.  Where the word may
 * be a file name, c->files is set (never in restricted mode) and the
 * caller adds the files, which readline knows how to list.
 */
static void
complete_word(const struct session *s, const char *line, int start,
    const char *text, struct complete *c)
{
	const struct cmd_entry *ce;
	char *before, *semi, *w, *save = NULL, *cause = NULL;
	char *words[COMPLETE_WORDS];
	unsigned what;
	int nword = 0;

	c->cand = NULL;
	c->n = 0;
	c->files = 0;

	/* The words of this command before the one being completed. */
	before = xstrndup(line, (size_t)start);
	semi = strrchr(before, ';');
	for (w = strtok_r(semi != NULL ? semi + 1 : before, " \t", &save);
	    w != NULL; w = strtok_r(NULL, " \t", &save)) {
		if (nword < COMPLETE_WORDS)
			words[nword] = w;
		nword++;
	}
	if (nword == 0) {
		complete_add_kinds(s, c, text, CMD_C_COMMAND, NULL, NULL);
		goto done;
	}
	if ((ce = cmd_find(words[0], &cause)) == NULL) {
		free(cause);
		goto done;
	}
	what = complete_arg(ce, nword);
	/* File names are the caller's to add: readline knows them. */
	c->files = (what & CMD_C_FILE) && !s->restricted;
	complete_add_kinds(s, c, text, what, ce, nword > 1 ? words[1] : NULL);
done:
	complete_sort(c);
	free(before);
}

static void
complete_free(struct complete *c)
{
	int i;

	for (i = 0; i < c->n; i++)
		free(c->cand[i]);
	free(c->cand);
	c->cand = NULL;
	c->n = 0;
}

static struct complete complete_rl;	/* the readline completion in progress */

/* Hand readline the candidates, one per call, then any file names. */
static char *
complete_generator(const char *text, int state)
{
	static int i;

	if (state == 0)
		i = 0;
	if (i < complete_rl.n)
		return (xstrdup(complete_rl.cand[i++]));
	if (!complete_rl.files)
		return (NULL);
	/* Readline's own list of files, started afresh after ours. */
	return (rl_filename_completion_function(text, i++ - complete_rl.n));
}

char **
complete_readline(const struct session *s, const char *text, int start)
{
	rl_attempted_completion_over = 1;
	complete_free(&complete_rl);
	complete_word(s, rl_line_buffer, start, text, &complete_rl);
	return (rl_completion_matches(text, complete_generator));
}

void
complete_readline_done(void)
{
	complete_free(&complete_rl);
}
