#!/bin/sh
# tui-trap.sh -- a question waits with its prompt put away, at 80x24 in
# a UTF-8 and in the C locale: a digit, a sign or a decimal point opens
# the answer prompt with that key typed, so that the answer worked out
# with ':' commands is taken as an answer and moves no parameter ('.'
# alone would raise the selected one, M, by a coarse step).
. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

mkdir -p "$T/les"
cat >"$T/les/trap.lesson" <<EOF
title: Work an answer out
== Ask
> preset table1
> set u 25
ask: ratio: What is the speed over 20 m/s?
answer: u/20 within 0.01
== Done
The end.
EOF

tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
for loc in C.UTF-8 C; do
	tui_start xterm-256color $loc --lesson-dir "$T/les" --lesson trap
	tui_wait_all '^answer: *$' '^ M +1360 kg'
	ok $? "$loc: the question opens the answer prompt, M selected"
	tui_keys Escape
	tui_wait '^a or a number: answer'
	ok $? "$loc: put away, the last line says a number answers"
	tui_keys : && tui_type 'set u 30'
	tui_wait '(^| )u +30 m/s'
	ok $? "$loc: :set u 30 runs while the question waits"
	tm send-keys -t 0 -l '1'
	tui_wait '^answer: 1$'
	ok $? "$loc: a digit opens the answer prompt with the digit typed"
	tm send-keys -t 0 -l '.5'
	tui_wait '^answer: 1\.5$'
	ok $? "$loc: and the rest of the answer follows it"
	tui_keys Enter
	tui_wait 'Right: 1\.5'
	ok $? "$loc: Enter takes the answer"
	grep -Eq '^ M +1360 kg' "$T/screen"
	ok $? "$loc: and no parameter moved"
	tui_keys Escape
	tui_wait_not 'Right: 1\.5'
	tui_keys : && tui_type 'lesson again'
	tui_wait '^answer: *$'
	! grep -Eq '\[answer VALUE|^ *--- ' "$T/screen"
	ok $? "$loc: :lesson again plays the step again, its transcript kept for f"
	tui_keys Escape
	tui_wait '^a or a number: answer'
	for k in . - +; do
		tm send-keys -t 0 -l "$k"
		tui_wait "^answer: \\$k\$"
		ok $? "$loc: '$k' opens the answer prompt too"
		tui_keys Escape
		tui_wait '^a or a number: answer'
	done
	tui_wait_all '^ M +1360 kg' '(^| )u +25 m/s'
	ok $? "$loc: the car is as the step left it"
	tui_keys '?'
	tui_wait 'a 0-9 +answer'
	ok $? "$loc: the keys' help says a digit answers"
	tui_keys Escape
	tui_wait_not 'steerlab keys'
	tui_leave_lesson
done
tm kill-server 2>/dev/null
tap_done
