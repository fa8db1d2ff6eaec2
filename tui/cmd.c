/*
 * cmd.c -- the command table, command lookup, the tokeniser, and running
 * a line of commands.
 */

#include "config.h"

#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "fmt.h"
#include "util.h"

extern const struct cmd_entry cmd_answer_entry;
extern const struct cmd_entry cmd_car_entry;
extern const struct cmd_entry cmd_drive_entry;
extern const struct cmd_entry cmd_expect_entry;
extern const struct cmd_entry cmd_handin_entry;
extern const struct cmd_entry cmd_handling_entry;
extern const struct cmd_entry cmd_help_entry;
extern const struct cmd_entry cmd_law_entry;
extern const struct cmd_entry cmd_lesson_entry;
extern const struct cmd_entry cmd_load_entry;
extern const struct cmd_entry cmd_locus_entry;
extern const struct cmd_entry cmd_pin_entry;
extern const struct cmd_entry cmd_preset_entry;
extern const struct cmd_entry cmd_quit_entry;
extern const struct cmd_entry cmd_save_entry;
extern const struct cmd_entry cmd_set_entry;
extern const struct cmd_entry cmd_show_entry;
extern const struct cmd_entry cmd_step_entry;
extern const struct cmd_entry cmd_sweep_entry;
extern const struct cmd_entry cmd_test_entry;
extern const struct cmd_entry cmd_unpin_entry;
extern const struct cmd_entry cmd_export_entry;
extern const struct cmd_entry cmd_freq_entry;
extern const struct cmd_entry cmd_record_entry;
extern const struct cmd_entry cmd_report_entry;

const struct cmd_entry *cmd_table[] = {
	&cmd_answer_entry,
	&cmd_car_entry,
	&cmd_drive_entry,
	&cmd_expect_entry,
	&cmd_handin_entry,
	&cmd_handling_entry,
	&cmd_help_entry,
	&cmd_law_entry,
	&cmd_lesson_entry,
	&cmd_load_entry,
	&cmd_locus_entry,
	&cmd_pin_entry,
	&cmd_preset_entry,
	&cmd_quit_entry,
	&cmd_save_entry,
	&cmd_set_entry,
	&cmd_show_entry,
	&cmd_step_entry,
	&cmd_sweep_entry,
	&cmd_test_entry,
	&cmd_unpin_entry,
	&cmd_export_entry,
	&cmd_freq_entry,
	&cmd_record_entry,
	&cmd_report_entry,
	NULL
};

/* cmd_ran() notes each command at its index: every one must have a slot. */
typedef char cmd_table_fits[sizeof cmd_table / sizeof cmd_table[0] - 1 <=
    SESSION_CMDS ? 1 : -1];

/* Order two names for the list of candidates. */
static int
cmd_cmp_names(const void *a, const void *b)
{
	return (strcmp(*(const char *const *)a, *(const char *const *)b));
}

/* Find a command by alias, exact name or unique prefix. */
const struct cmd_entry *
cmd_find(const char *name, char **cause)
{
	const struct cmd_entry **ce, *found = NULL;
	const char **cand;
	size_t len, n = 0, total = 0, i;
	char *list, *e;

	for (ce = cmd_table; *ce != NULL; ce++) {
		if ((*ce)->alias != NULL && strcmp((*ce)->alias, name) == 0)
			return (*ce);
	}
	for (ce = cmd_table; *ce != NULL; ce++) {
		if (strcmp((*ce)->name, name) == 0)
			return (*ce);
	}

	len = strlen(name);
	cand = xcalloc(sizeof cmd_table / sizeof cmd_table[0], sizeof *cand);
	for (ce = cmd_table; *ce != NULL; ce++) {
		if (len > 0 && strncmp((*ce)->name, name, len) == 0) {
			found = *ce;
			cand[n++] = (*ce)->name;
			total += strlen((*ce)->name) + 2;
		}
	}
	if (n == 1) {
		free(cand);
		return (found);
	}

	e = fmt_escape(name, len);
	if (n == 0)
		xasprintf(cause, "unknown command: %s (try help)", e);
	else {
		qsort(cand, n, sizeof *cand, cmd_cmp_names);
		list = xmalloc(total + 1);
		*list = '\0';
		for (i = 0; i < n; i++) {
			if (i > 0)
				strcat(list, ", ");
			strcat(list, cand[i]);
		}
		xasprintf(cause, "ambiguous command: %s, could be: %s", e, list);
		free(list);
	}
	free(e);
	free(cand);
	return (NULL);
}

int
cmd_line_is(const char *line, const char *name)
{
	const struct cmd_entry *e;
	char word[64], *cause = NULL;
	size_t len;

	line += strspn(line, " \t");
	len = strcspn(line, " \t;");
	if (len == 0 || len >= sizeof word)
		return (0);
	memcpy(word, line, len);
	word[len] = '\0';
	e = cmd_find(word, &cause);
	free(cause);
	return (e != NULL && strcmp(e->name, name) == 0);
}

/* A word being built by the tokeniser. */
struct cmd_buf {
	char *s;
	size_t len, size;
};

/* Append one byte to a word. */
static void
cmd_buf_add(struct cmd_buf *b, char c)
{
	if (b->len + 1 >= b->size) {
		b->size = b->size == 0 ? 64 : b->size * 2;
		b->s = xrealloc(b->s, b->size);
	}
	b->s[b->len++] = c;
	b->s[b->len] = '\0';
}

/*
 * Finish a word and add it to the list: to a new command if *newcmd is
 * set (at the start of the line and after a ';'), else to the last one.
 */
static void
cmd_add_word(struct cmd_list *list, struct cmd_buf *b, int *newcmd)
{
	struct cmd_words *w;

	if (*newcmd) {
		list->cmd = xrealloc(list->cmd,
		    (size_t)(list->n + 1) * sizeof *list->cmd);
		list->cmd[list->n].argc = 0;
		list->cmd[list->n].argv = NULL;
		list->n++;
		*newcmd = 0;
	}
	w = &list->cmd[list->n - 1];
	w->argv = xrealloc(w->argv, (size_t)(w->argc + 2) * sizeof *w->argv);
	w->argv[w->argc++] = b->s != NULL ? b->s : xstrdup("");
	w->argv[w->argc] = NULL;
	b->s = NULL;
	b->len = b->size = 0;
}

/* Free a parsed line. */
void
cmd_list_free(struct cmd_list *list)
{
	int i, j;

	for (i = 0; i < list->n; i++) {
		for (j = 0; j < list->cmd[i].argc; j++)
			free(list->cmd[i].argv[j]);
		free(list->cmd[i].argv);
	}
	free(list->cmd);
	list->cmd = NULL;
	list->n = 0;
}

/* Split a line into commands and words. */
int
cmd_parse(const char *line, struct cmd_list *list, char **cause)
{
	struct cmd_buf b = { NULL, 0, 0 };
	const char *p;
	size_t len;
	int inword = 0, newcmd = 1;
	char q;

	list->n = 0;
	list->cmd = NULL;
	len = strlen(line);
	if (len > CMD_LINE_MAX) {
		xasprintf(cause, "line too long (%zu bytes; the limit is %d)",
		    len, CMD_LINE_MAX);
		return (-1);
	}
	if (fmt_check_text(line, len, cause) != 0)
		return (-1);

	for (p = line; *p != '\0'; p++) {
		if (*p == ' ' || *p == '\t') {
			if (inword)
				cmd_add_word(list, &b, &newcmd);
			inword = 0;
			continue;
		}
		if (*p == ';') {
			if (inword)
				cmd_add_word(list, &b, &newcmd);
			inword = 0;
			newcmd = 1;
			continue;
		}
		if (*p == '#' && !inword)
			break;
		inword = 1;
		if (*p == '\\') {
			if (p[1] == '\0') {
				xasprintf(cause, "backslash at the end of the line");
				goto fail;
			}
			cmd_buf_add(&b, *++p);
			continue;
		}
		if (*p != '\'' && *p != '"') {
			cmd_buf_add(&b, *p);
			continue;
		}
		q = *p;
		if (b.s == NULL) {
			b.size = 64;
			b.s = xmalloc(b.size);
			b.s[0] = '\0';
		}
		for (p++; *p != q; p++) {
			if (*p == '\0') {
				xasprintf(cause, "missing closing %c", q);
				goto fail;
			}
			if (q == '"' && *p == '\\' &&
			    (p[1] == '"' || p[1] == '\\'))
				p++;
			cmd_buf_add(&b, *p);
		}
	}
	if (inword)
		cmd_add_word(list, &b, &newcmd);
	return (0);

fail:
	free(b.s);
	cmd_list_free(list);
	return (-1);
}

/* Note that ce ran without error, for a lesson task's ran: line. */
static void
cmd_ran(struct session *s, const struct cmd_entry *ce)
{
	int i;

	s->ncmds++;
	for (i = 0; i < SESSION_CMDS && cmd_table[i] != NULL; i++) {
		if (cmd_table[i] == ce)
			s->cmd_ran[i] = s->ncmds;
	}
}

/* Run one command given as words. */
static enum cmd_retval
cmd_run_one(struct session *s, int argc, char **argv, struct out *o,
    char **cause)
{
	const struct cmd_entry *ce;
	enum cmd_retval rv;
	char *c = NULL;
	int nargs = argc - 1;

	if (argc < 1)
		return (CMD_OK);
	if ((ce = cmd_find(argv[0], cause)) == NULL)
		return (CMD_ERROR);
	if (nargs < ce->lower || (ce->upper >= 0 && nargs > ce->upper)) {
		xasprintf(cause, "usage: %s%s%s", ce->name,
		    *ce->usage != '\0' ? " " : "", ce->usage);
		return (CMD_ERROR);
	}
	rv = ce->exec(s, argc, argv, o, &c);
	if (rv == CMD_OK)
		cmd_ran(s, ce);
	if (rv == CMD_ERROR) {
		xasprintf(cause, "%s: %s", ce->name,
		    c != NULL ? c : "failed");
	}
	free(c);
	return (rv);
}

void
cmd_set_hook(struct session *s, const struct cmd_hook *h)
{
	s->hook = h;
}

int
cmd_depth(const struct session *s)
{
	return (s->cmd_nest);
}

/* Run one command, with the hook (the transcript) around it. */
enum cmd_retval
cmd_run(struct session *s, int argc, char **argv, struct out *o,
    char **cause)
{
	const struct cmd_hook *h = s->hook;
	struct cmd_frame f;
	enum cmd_retval rv;

	memset(&f, 0, sizeof f);
	f.s = s;
	f.depth = s->cmd_nest;
	if (h != NULL)
		o = h->enter(&f, o);
	s->cmd_nest++;
	rv = cmd_run_one(s, argc, argv, o, cause);
	s->cmd_nest--;
	if (h != NULL)
		h->leave(&f, argc, argv, rv == CMD_ERROR ? *cause : NULL);
	return (rv);
}

/* Run a line of commands, stopping at the first failure or quit. */
enum cmd_retval
cmd_execute(struct session *s, const char *line, struct out *o,
    char **cause)
{
	struct cmd_list list;
	enum cmd_retval rv = CMD_OK;
	int i;

	if (cmd_parse(line, &list, cause) != 0)
		return (CMD_ERROR);
	for (i = 0; i < list.n && rv == CMD_OK; i++)
		rv = cmd_run(s, list.cmd[i].argc, list.cmd[i].argv, o, cause);
	cmd_list_free(&list);
	return (rv);
}
