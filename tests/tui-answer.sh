#!/bin/sh
# tui-answer.sh -- a question in the full screen at 80x24, in a UTF-8
# and in the C locale: the answer prompt opens by itself, Esc puts it
# away and the last line says how to bring it back, a command typed at
# ':' while the question waits (:show u, to work the answer out) leaves
# what it said on the status line instead of opening the prompt over
# it, a brings the prompt back, an answer refused for its unit says why
# in view of the prompt, and a right answer lets the lesson go on.
. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

mkdir -p "$T/les"
cat >"$T/les/work.lesson" <<EOF
title: Work an answer out
== Ask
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
	tui_wait '^answer:'
	ok $? "$loc: the question opens the answer prompt"
	tui_keys Escape
	tui_wait '^a or a number: answer'
	ok $? "$loc: put away, the last line says a answers"
	tui_keys : && tui_type 'show u'
	tui_wait '^u = 25 m/s'
	ok $? "$loc: :show u while the question waits leaves its answer in view"
	tui_keys a
	tui_wait '^answer:'
	ok $? "$loc: a opens the prompt again"
	tui_type '40'
	tui_wait 'Not yet: 40 m/s'
	ok $? "$loc: a wrong answer says not yet"
	tui_keys Escape && tui_type '40 kg'
	tui_wait_all 'answer refused' 'twice is in m/s, not kg' '^answer:'
	ok $? "$loc: an answer in a unit of another kind says why, over the prompt"
	tui_keys Escape Enter
	tui_wait '^answer:'
	! grep -q 'usage: answer' "$T/screen"
	ok $? "$loc: Enter on an empty answer keeps the prompt, without a usage message"
	tui_keys Escape Escape
	tui_wait '^a or a number: answer'
	tui_keys a && tui_type '50'
	tui_wait 'Right: 50 m/s'
	ok $? "$loc: a right answer says so"
	! grep -q '\[lesson next' "$T/screen"
	ok $? "$loc: without the prompt's [lesson next, ...], which are keys here"
	tui_keys Escape a
	tui_wait '^no question waits'
	ok $? "$loc: and then a has no question to answer"
	tui_keys n
	tui_wait '2/2 Done'
	ok $? "$loc: and n goes on"
	tui_keys q
	tui_wait 'left the lesson'
	tui_keys q
	tui_wait '^tui-test\$ *$'
done
tm kill-server 2>/dev/null
tap_done
