#!/bin/sh
# tui-start.sh -- how a student starts: a lesson named the way they
# remember it, a welcome on the first start, and a too-small window that
# says what works instead.
. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

# 12. Names: by number, by prefix, without the number, by any unique
# part, on the command line and at the prompt.
for name in 5 05 fourwheel wheel 05-four; do
	run --lesson-dir "$LESSONDIR" -c "lesson $name"
	[ "$rc" -eq 0 ] && has 'Lesson 05-fourwheel:'
	ok $? "lesson $name plays 05-fourwheel"
done
run --lesson-dir "$LESSONDIR" -c 'lesson 1'
has 'Lesson 01-model:'
ok $? "lesson 1 is lesson 01, not an ambiguous prefix of 10, 11 and 12"
run --lesson-dir "$LESSONDIR" -c 'lesson e'
[ "$rc" -ne 0 ] && has_err 'ambiguous lesson name e'
ok $? "a part that several names share is refused as ambiguous"

tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
tui_start xterm-256color C.UTF-8 --lesson-dir "$LESSONDIR" --lesson 5
tui_wait 'Four-wheel steer'
ok $? "--lesson 5 starts 05-fourwheel in the full screen"
tui_keys Escape : && tui_type 'lesson stop'
tui_wait 'Left lesson 05-fourwheel'
ok $? ":lesson stop leaves it"
# The panel names the understeer gradient in any case: wait for the
# lesson's own first step.
tui_keys : && tui_type 'lesson understeer'
tui_wait '^ 1/[0-9]+ A steady turn'
ok $? ":lesson understeer starts 03-understeer"
tui_keys Escape q q y
tui_wait '^tui-test\$ *$'

# 13. The first start of a user shows where to begin; the next does not.
rm -rf "$XDG_STATE_HOME/steerlab"
tui_start xterm-256color C.UTF-8
tui_wait_all 'Welcome to steerlab' 'steerlab --lesson 00' \
    '\? lists every key and q quits'
ok $? "the first start shows a welcome pointing to lesson 00, ? and q"
tui_keys Escape
tui_wait_not 'Welcome to steerlab'
tui_wait 'K +2\.64[0-9]* deg/g'
ok $? "Esc closes the welcome"
tui_keys q
tui_wait '^tui-test\$ *$'
tui_start xterm-256color C.UTF-8
tui_wait 'K +2\.64[0-9]* deg/g'
! grep -q 'Welcome' "$T/screen"
ok $? "the next start shows no welcome"
tui_keys q
tui_wait '^tui-test\$ *$'

# A first start straight into a lesson opens the lesson, not a welcome
# that tells the student to leave and start lesson 00.
rm -rf "$XDG_STATE_HOME/steerlab"
tui_start xterm-256color C.UTF-8 --lesson-dir "$LESSONDIR" --lesson 00
tui_wait 'A lesson is a list of steps'
! grep -q 'Welcome to steerlab' "$T/screen"
ok $? "a first start with --lesson shows the lesson and no welcome"
tui_keys q
tui_wait '^tui-test\$ *$'

# 13. Below 80x20 the screen says it is too small and names --repl.
tm resize-window -t 0 -x 60 -y 15
tui_start xterm-256color C.UTF-8
tui_wait_all 'too small' 'steerlab --repl'
ok $? "a too-small window names --repl"
tui_keys q
tui_wait '^tui-test\$ *$'
tm kill-server 2>/dev/null
tap_done
