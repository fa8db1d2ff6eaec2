#!/bin/sh
# tui-live-hint.sh -- a task's hint with a live value at 80x24, in UTF-8
# and in LANG=C: "K is now {K/deg:4} deg/g" is filled in again as the
# student changes the car on the full screen, the hint asked for with h
# as well as the one shown with the task, and it reads as the panel's K.
. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

mkdir -p "$T/les"
cat >"$T/les/live.lesson" <<'LESSON'
title: A hint that follows the car
== Compliance
> preset table1
> set u 25
task: Raise the front steering compliance Cf until K is 4 deg/g.
hint: K is now {K/deg:4} deg/g: more Cf, more understeer.
hint: LATER-HINT with K {K/deg:4} deg/g.
until: K/deg == 4 within 1%
only: Cf
solution: set Cf {(4*deg + Wr/Car)/Wf - 1/Caf}
LESSON

tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
for loc in C.UTF-8 C; do
	rm -f "$XDG_STATE_HOME/steerlab/progress"
	tui_start xterm-256color $loc --lesson-dir "$T/les" --lesson live
	tui_wait_all '^  Hint: K is now 2\.64 deg/g' 'K +2\.64 deg/g'
	ok $? "$loc: the task's hint reads K as the panel does"
	# Cf is the seventh parameter: type 2e-6 rad/N into it.
	tui_keys j j j j j j Enter
	tui_wait '^(Cf|C_f).*='
	tui_type '2e-6 rad/N'
	tui_wait 'K +3\.499 deg/g'
	ok $? "$loc: Cf 2e-6 rad/N takes K to 3.499 deg/g"
	tui_wait '^  Hint: K is now 3\.499 deg/g'
	ok $? "$loc: and the hint follows it"
	tui_keys h
	tui_wait '^  Hint: LATER-HINT with K 3\.499 deg/g'
	ok $? "$loc: h shows the next hint, filled in from the car now"
	tui_keys Enter
	tui_wait '^(Cf|C_f).*='
	tui_type '4e-6 rad/N'
	tui_wait_all 'K +4\.358 deg/g' '^  Hint: K is now 4\.358 deg/g' \
	    '^  Hint: LATER-HINT with K 4\.358 deg/g'
	ok $? "$loc: both hints follow the next change"
	! grep -q '2\.64 deg/g' "$T/screen"
	ok $? "$loc: no hint is left with the old K"
	tui_leave_lesson
done
tm kill-server 2>/dev/null
tap_done
