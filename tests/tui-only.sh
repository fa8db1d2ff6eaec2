#!/bin/sh
# tui-only.sh -- a task's only: rule in the full screen at 80x24, in a
# UTF-8 and in the C locale: the moment the student changes what the
# task does not let them, the status line says what changed, what it was
# and the command that puts it back; the command puts it back, and the
# task is then done by the change it asks for.
. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

mkdir -p "$T/les"
cat >"$T/les/50-comp.lesson" <<EOF
title: Compliance
== Compliance
> preset table1
task: Give the front axle a steering compliance of 2 deg/kN.
until: Cf == 2*deg/1000 within 1%
only: Cf
solution: set Cf 2 deg/kN
== Done
The end.
EOF

tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
for loc in C.UTF-8 C; do
	tui_start xterm-256color $loc --lesson-dir "$T/les" --lesson 50
	tui_wait 'Task: Give the front axle'
	ok $? "$loc: the task is shown"
	tui_keys : && tui_type 'set a 1.2'
	tui_wait 'only Cf may change: a is 1.2 m, was 1.113 m'
	ok $? "$loc: a forbidden change is named at once, with its old value"
	grep -q 'was 1.113 m; set a 1.113 m puts it back' "$T/screen"
	ok $? "$loc: ... and the command that puts it back, whole at 80 columns"
	tui_keys : && tui_type 'set a 1.113 m'
	tui_wait_not 'only Cf may change'
	ok $? "$loc: put back, the message goes"
	tui_keys : && tui_type 'set Cf 2 deg/kN'
	tui_wait 'Task done'
	ok $? "$loc: the change the task asks for does it"
	tui_leave_lesson
done
tap_done
