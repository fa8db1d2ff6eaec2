#!/bin/sh
# tui-signals.sh -- the full-screen simulator and signals: Ctrl-Z
# suspends and fg restores, Ctrl-C leaves, SIGTERM restores the terminal,
# and a hang-up saves the session for --resume.
. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

# tui_start_pid ARGS...: start steerlab and leave its pid in $T/pid.
tui_start_pid() {
	rm -f "$T/pid"
	tui_type "sh -c 'echo \$\$ >\"$T/pid\"; TERM=xterm LC_ALL=C.UTF-8 exec \"$STEERLAB\" $*'"
	tui_wait 'K +2\.64[0-9]* deg/g|u [0-9.]+ m/s'
}

tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
tui_start xterm C.UTF-8
tui_wait 'K +2\.64[0-9]* deg/g'
tui_keys C-z
tui_wait '^tui-test\$ *$'
ok $? "Ctrl-Z suspends to the shell"
tui_type fg
tui_wait 'K +2\.64[0-9]* deg/g'
ok $? "fg brings the screen back"
tui_keys C-c
tui_wait '^tui-test\$ *$'
ok $? "Ctrl-C leaves when nothing is unsaved"
tui_sane
ok $? "the terminal is sane after Ctrl-C"

tui_start_pid
tui_keys :
tui_type 'set u 27'
tui_wait 'u 27 m/s'
kill -TERM "$(cat "$T/pid")"
tui_wait '^tui-test\$ *$'
ok $? "SIGTERM ends the screen"
tui_sane
ok $? "the terminal is sane after SIGTERM"

tui_start_pid
tui_keys :
tui_type 'set u 31'
tui_wait 'u 31 m/s'
kill -HUP "$(cat "$T/pid")"
tui_wait '^tui-test\$ *$'
ok $? "SIGHUP ends the screen"
[ -s "$XDG_STATE_HOME/steerlab/resume.state" ]
ok $? "a hang-up saves the session to the state directory"
tui_start_pid --resume
tui_wait 'u 31 m/s'
ok $? "steerlab --resume brings the hung-up session back"
tui_keys q
tui_wait 'quit anyway|^tui-test\$ *$'
tui_keys y
tm kill-server 2>/dev/null
tap_done
