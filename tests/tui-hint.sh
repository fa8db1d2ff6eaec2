#!/bin/sh
# tui-hint.sh -- hints on request in the full screen at 80x24, in UTF-8
# and in LANG=C: h on a question's empty answer prompt shows its hint in
# a pop-up over the prompt, then that there is none more; a task shows
# its first hint only, and h shows the next, in the narration and counted.
. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

mkdir -p "$T/les"
cat >"$T/les/hint.lesson" <<'LESSON'
title: Hints on request
== Ask
> preset table1
ask: q: What is two and two?
answer: 4 within 0.1
hint: HINT-ADD-THEM.
== Do
> set u 25
task: Set u to 30 m/s.
hint: FIRST-HINT.
hint: SECOND-HINT.
until: u == 30 within 1e-9
solution: set u 30
LESSON

tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
for loc in C.UTF-8 C; do
	rm -f "$XDG_STATE_HOME/steerlab/progress"
	tui_start xterm-256color $loc --lesson-dir "$T/les" --lesson hint
	tui_wait '^answer: *$'
	tui_keys h
	tui_wait 'HINT-ADD-THEM'
	ok $? "h on the empty answer prompt shows the question's hint ($loc)"
	tui_wait '^answer: *$'
	ok $? "and the prompt waits again ($loc)"
	tui_keys Escape		# the hint's pop-up
	tui_wait_not 'HINT-ADD-THEM'
	tui_keys h
	tui_wait 'No more hint: lesson solve shows how'
	ok $? "h again says there is none more ($loc)"
	tui_keys Escape
	tui_wait_not 'No more hint'
	tui_type 4
	tui_wait 'Right: 4'
	tui_keys Escape n
	tui_wait '^  Hint: FIRST-HINT'
	! grep -q 'SECOND-HINT' "$T/screen"
	ok $? "a task shows its first hint only ($loc)"
	tui_keys h
	tui_wait '^  Hint: SECOND-HINT'
	ok $? "h shows the next hint in the narration ($loc)"
	tui_leave_lesson
	grep -qx 'hints hint 1 1' "$XDG_STATE_HOME/steerlab/progress" &&
	    grep -qx 'hints hint 2 1' "$XDG_STATE_HOME/steerlab/progress"
	ok $? "each hint asked for is counted in the progress ($loc)"
done
tm kill-server 2>/dev/null
tap_done
