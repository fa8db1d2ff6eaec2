#!/bin/sh
# tui-prompt.sh -- the answer prompt and the value prompt at 80x24, in a
# UTF-8 and in the C locale.  On an empty answer prompt a key that cannot
# start a number does what it does without the prompt: ':' opens the
# command line (a command typed there runs, not "answer refused"), n
# tries to go on and says why it cannot, ? shows the keys, t the step,
# q leaves the lesson, and one Esc closes the prompt without a message.
# Enter on a parameter shows its value selected: the first key typed
# replaces it (14 on df = 3 gives 14, not 314), Left or Backspace edit
# it in place instead, and the prompt says so.
. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

mkdir -p "$T/les"
cat >"$T/les/work.lesson" <<EOF
title: Work an answer out
== Ask
Some text to show.
> preset table1
> set u 25
ask: twice m/s: What is twice the speed?
answer: 2*u within 0.1
== Done
The end.
EOF

tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
for loc in C.UTF-8 C; do
	tui_start xterm-256color $loc --lesson-dir "$T/les" --lesson work
	tui_wait '^answer: *$'
	ok $? "$loc: the question opens the answer prompt"

	# ':' on the empty prompt: the command line, and the command runs.
	tui_keys :
	tui_wait '^: *$'
	ok $? "$loc: ':' on the empty answer prompt opens the command line"
	tui_type 'set Car 90000'
	tui_wait_all '^set Car 90000' '(Cαr|Car) +90000 N/rad'
	ok $? "$loc: and :set Car 90000 runs"
	! grep -q 'answer refused' "$T/screen"
	ok $? "$loc: instead of being refused as an answer"

	# n: tries to go on; the question still waits, and says so.
	tui_keys a
	tui_wait '^answer: *$'
	tui_keys n
	tui_wait '^answer the question first: a opens'
	ok $? "$loc: n on the empty prompt tries to go on and says why not"
	! grep -q '^answer: n' "$T/screen"
	ok $? "$loc: without typing n as an answer"

	# ? and t: the keys and the whole step, over the closed prompt.
	tui_keys a
	tui_wait '^answer: *$'
	tui_keys '?'
	tui_wait 'steerlab keys'
	ok $? "$loc: ? on the empty prompt shows the keys"
	tui_keys Escape a
	tui_wait '^answer: *$'
	tui_keys t
	tui_wait 'Some text to show'
	tui_wait_not '^answer:'
	ok $? "$loc: t on the empty prompt shows the whole step"
	tui_keys Escape

	# One Esc closes the prompt, without a message.
	tui_keys a
	tui_wait '^answer: *$'
	tui_keys Escape
	tui_wait '^a or a number: answer'
	ok $? "$loc: one Esc closes the prompt, the key hints back"

	# q on the empty prompt leaves the lesson.
	tui_keys a
	tui_wait '^answer: *$'
	tui_keys q
	tui_wait 'left the lesson'
	ok $? "$loc: q on the empty prompt leaves the lesson"

	# Back in it, a digit starts an answer; a unit's letters follow it.
	tui_keys :
	tui_type 'lesson work'
	tui_wait '^answer: *$'
	tui_type '50 m/s'
	tui_wait 'Right: 50 m/s'
	ok $? "$loc: a number typed on the prompt is the answer"
	tui_keys Escape q
	tui_wait 'left the lesson'

	# The value prompt: the value selected, replaced by what is typed.
	tui_keys v j j j j j j j j j
	tui_wait '^ (δf|df) +1 deg'
	tui_keys Enter
	tui_wait '^df \(-45 to 45 deg; typing replaces, arrows edit\) = 1 *$'
	ok $? "$loc: Enter shows the value and says typing replaces it"
	tm capture-pane -e -p -t 0 | sed -n 24p | grep -q '7m1'
	ok $? "$loc: the value is shown selected"
	tui_type '3'
	tui_wait '^ (δf|df) +3 deg'
	tui_keys Enter
	tui_wait '= 3 *$'
	tui_type '14'
	tui_wait '^ (δf|df) +14 deg'
	ok $? "$loc: typing 14 on df = 3 gives 14, not 314"
	tui_keys Enter
	tui_wait '= 14 *$'
	tui_keys Left BSpace
	tui_type '2'
	tui_wait '^ (δf|df) +24 deg'
	ok $? "$loc: Left and Backspace edit the value in place (14 to 24)"
	tui_keys Enter
	tui_wait '= 24 *$'
	tui_keys BSpace
	tui_type '0'
	tui_wait '^ (δf|df) +20 deg'
	ok $? "$loc: Backspace first deletes the last digit (24 to 20)"

	tui_keys q
	tui_wait 'quit anyway'
	tui_keys y
	tui_wait '^tui-test\$ *$'
done
tm kill-server 2>/dev/null
tap_done
