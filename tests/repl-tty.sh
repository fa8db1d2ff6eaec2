#!/bin/sh
# repl-tty.sh -- the line-mode prompt in a real terminal: commands and
# their output, Tab completion of a command, a parameter and a law,
# Ctrl-C abandoning a line, Ctrl-D leaving, the history kept across runs
# in a private file, and the prompt that TERM=dumb falls back to.
. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

P='steerlab> '
H=$XDG_STATE_HOME/steerlab/history

# tui_last: the last row of the pane that is not blank.
tui_last() {
	grep -v '^ *$' "$T/screen" | tail -n 1
}

# at_prompt TEXT: is the last row the prompt with TEXT typed after it?
at_prompt() {
	[ "$(tui_last | sed 's/ *$//')" = "$(printf '%s' "$P$1" | sed 's/ *$//')" ]
}

# repl_start ARGS...: start the prompt and wait for it.
repl_start() {
	tui_type "TERM=xterm LC_ALL=C.UTF-8 '$STEERLAB' $*"
	tui_until at_prompt ''
}

tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
repl_start --repl
ok $? "steerlab --repl shows its prompt"

tui_type 'show K'
tui_wait '^K = 2\.64[0-9]* deg/g'
ok $? "show K prints K = 2.64 deg/g"
tui_type 'set a -5'
tui_wait 'a must be'
ok $? "a refused value prints why"

# Completion: a command, a parameter, a law.
tm send-keys -t 0 -l 'pres'
tui_keys Tab
tui_until at_prompt 'preset '
ok $? "Tab completes a command name (pres -> preset)"
tui_keys C-u
tm send-keys -t 0 -l 'set d'
tui_keys Tab
tui_until at_prompt 'set df '
ok $? "Tab completes a parameter name (set d -> set df)"
tm send-keys -t 0 -l '2'
tui_keys Enter
tui_type 'show df'
tui_wait '^df = 2 deg'
ok $? "and the completed line runs (df = 2 deg)"
tm send-keys -t 0 -l 'law ho'
tui_keys Tab
tui_until at_prompt 'law honda '
ok $? "Tab completes a law name (law ho -> law honda)"
tui_keys Enter
want=$("$STEERLAB" -c 'set df 2; law honda; show k' </dev/null)
tui_type 'show k'
tui_wait "^$want\$"
ok $? "and the law is in force ($want, as in batch mode)"

# Ctrl-C throws the line away and gives a fresh prompt.
tm send-keys -t 0 -l 'set u 99'
tui_until at_prompt 'set u 99'
tui_keys C-c
tui_until at_prompt ''
ok $? "Ctrl-C abandons the line and the prompt stays"
tui_type 'show u'
tui_wait '^u = 25 m/s'
ok $? "the abandoned line was not run (u = 25 m/s)"

# Ctrl-D leaves.
tui_type 'show Q'
tui_wait '^Q = 1\.603'
tui_keys C-d
tui_wait '^tui-test\$ *$'
ok $? "Ctrl-D leaves and the shell prompt is back"
tui_sane
ok $? "the terminal is sane after Ctrl-D"

# The history: kept in the state directory, private, and read back.
[ -f "$H" ] && [ "$(stat -c %a "$H")" = 600 ]
ok $? "the history file is \$XDG_STATE_HOME/steerlab/history, mode 0600"
[ "$(tail -n 1 "$H")" = 'show Q' ] && grep -Eqx 'law honda *' "$H"
ok $? "it holds the lines typed, the last one last"
tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
repl_start --repl
tui_keys Up
tui_until at_prompt 'show Q'
ok $? "after a restart Up recalls the last command"
tui_keys Up
tui_until at_prompt 'show u'
ok $? "and Up again the one before"
tui_keys C-u C-d
tui_wait '^tui-test\$ *$'
[ "$(stat -c %a "$H")" = 600 ]
ok $? "the history file stays mode 0600"

# TERM=dumb: the full screen cannot run; the prompt takes its place.
tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
tui_type "TERM=dumb LC_ALL=C.UTF-8 '$STEERLAB'"
tui_wait 'using the line-mode prompt'
ok $? "TERM=dumb falls back to the prompt with a message"
tui_until at_prompt ''
ok $? "and shows the prompt"
tui_type 'law zs'
tui_type 'show k'
tui_wait '^k = 0\.386'
ok $? "TERM=dumb: the prompt runs commands (law zs: k = 0.386)"
tm send-keys -t 0 -l 'law ho'
tui_keys Tab
tui_until at_prompt 'law honda '
ok $? "TERM=dumb: Tab completes too"
tui_keys C-u
tui_keys C-d
tui_wait '^tui-test\$ *$'
ok $? "TERM=dumb: Ctrl-D leaves"
tui_sane
ok $? "TERM=dumb: the terminal is sane afterwards"
tm kill-server 2>/dev/null
tap_done
