#!/bin/sh
# tui-screen.sh -- the full-screen simulator in a real terminal, UTF-8.
. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

tui_standard_checks C.UTF-8

# The parameter pane at 80x24 has fewer rows than parameters: whichever
# is selected is on the screen, the last two (f_lag, t_end) too.
tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
tui_start xterm-256color C.UTF-8
tui_wait 'K +2\.64[0-9]* deg/g'
tui_keys j j j j j j j j j j j
tui_wait '^ f_lag +1 Hz +│'
ok $? "Down to f_lag shows it at 80x24"
tui_keys '>'
tui_wait '^ f_lag +2 Hz +│'
ok $? "> steps the f_lag shown"
tui_keys j
tui_wait '^ t_end +0 s +│'
ok $? "Down to the last parameter shows t_end at 80x24"
tui_keys '>'
tui_wait '^ t_end +1 s +│'
ok $? "> steps the t_end shown"
tui_keys j
tui_wait '^ M +1360 kg +│'
ok $? "Down from t_end goes back to M, shown"
tui_keys k
tui_wait '^ t_end +1 s +│'
ok $? "Up from M wraps to t_end, shown"
tui_keys q y
tui_wait '^tui-test\$ *$'

# A lesson step with a task: n before the task is done says what to do
# (the task's hint), not the check behind it; once done, n moves on.
mkdir -p "$T/les"
cat >"$T/les/task.lesson" <<'EOF'
title: A task
== Go faster
> set u 25
task: Set u to 30 m/s.
hint: type :set u 30
until: u == 30 within 1e-9
solution: set u 30
== Done
The end.
figure 8a: a figure of the test
> show k
EOF
tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
tui_start xterm-256color C.UTF-8 --lesson-dir "$T/les" --lesson task
tui_wait 'Go faster'
tui_keys n
tui_wait 'Not yet: the task is not done\. Hint: type :set u 30'
ok $? "n before a lesson task is done shows its hint"
tui_keys : && tui_type 'set u 30'
tui_wait 'u +30 m/s'
tui_keys n
tui_wait_all 'Figure 8a: a figure of the test' 'k = 0'
ok $? "with the task done, n goes on, and a step's figure opens by itself"
tui_keys Escape
tui_wait 'The end\.'
ok $? "a key closes the figure and the narration is there"
tui_keys f
tui_wait_all 'what this step computed' 'k = 0'
ok $? "f shows again what the step computed"
tui_keys Escape q q y
tm kill-server 2>/dev/null
tap_done
