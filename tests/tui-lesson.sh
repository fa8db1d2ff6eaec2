#!/bin/sh
# tui-lesson.sh -- a lesson played in the full screen at 80x24, as a
# student follows it: keys typed over a figure, a task that says when it
# is done, a long step read whole, the same keys as outside a lesson.
. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

mkdir -p "$T/les"
# A paragraph of 600 characters, then a task and its hint: over 700.
para=$(awk 'BEGIN { s = "";
	while (length(s) < 565) s = s "The yaw rate settles where the tyres balance the turn. ";
	print s "LAST-WORDS." }')
cat >"$T/les/keys.lesson" <<EOF
title: Keys in a lesson
== A figure
> preset table1
figure 8a: a figure of the test
> show k
task: Set u to 30 m/s.
hint: type :set u 30
until: u == 30 within 1e-9
solution: set u 30
== A long step
$para
task: Now set u back to {u - 5} m/s, as at the start of the lesson.
hint: type :set u 25, or press + and - on u until it reads 25
until: u == 25 within 1e-9
solution: set u 25
EOF
cat >"$T/les/predfig.lesson" <<EOF
title: A prediction before a figure
== Guess first
> preset table1
predict: kg: What will the panel's k be?
figure 8a: the figure that answers it
> show k
compare: kg with k
> set u 30
EOF
P="$XDG_STATE_HOME/steerlab/progress"
n=$("$STEERLAB" --lesson-dir "$T/les" -c 'lesson keys 2' | sed -n '/^--- /,$p' |
    sed '1d;$d' | tr -d '\n' | wc -c)
[ "$n" -ge 700 ] && [ "$n" -le 740 ]
ok $? "the long step has about 700 characters ($n)"
rm -f "$P"

tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
tui_start xterm-256color C.UTF-8 --lesson-dir "$T/les" --lesson keys
tui_wait 'Figure 8a: a figure of the test'
ok $? "the first step opens its figure by itself"

# 6. Entering a lesson is not a change of the student's.
! sed -n 1p "$T/screen" | grep -q 'modified'
ok $? "no [modified] on entering a lesson"

# 1. Keys typed over the figure are not lost: the first closes it and
# does what it does beneath, so the whole command runs.
tui_keys : && tui_type 'set u 30'
tui_wait_not '(─|-) Figure 8a'	# the pop-up's title, not the pane's line
tui_wait '^ u +30 m/s'
ok $? ":set u 30 typed over a pop-up runs set u 30"

# 3. The task says at once that it is done, without n.
tui_wait_all 'Task done: n goes on' '^Task done: n goes on'
ok $? "a task says Task done as soon as it is done"

# A task undone again (a press too far) no longer says it is done, since
# n would refuse to go on; done again, it says so again.
tui_keys : && tui_type 'set u 31'
tui_wait_all 'the task is not done any more' '^ +Hint: type :set u 30'
! grep -q 'Task done' "$T/screen"
ok $? "a task undone again no longer says Task done, and its hint is back"
tui_keys : && tui_type 'set u 30'
tui_wait_all 'Task done: n goes on' '^Task done: n goes on'
ok $? "done again, it says Task done again"

# 5. r and p are the reference and the pin, as outside a lesson.
tui_keys r
tui_wait 'front-steer reference (hidden|shown)'
ok $? "r in a lesson shows or hides the reference"
tui_keys p
tui_wait 'curves pinned'
ok $? "p in a lesson pins the curves"
tui_keys n
tui_wait '2/2 A long step'
ok $? "n goes on"
tui_keys N
tui_wait 'Figure 8a'
tui_keys Escape
tui_wait '1/2 A figure'
ok $? "N goes back a step"
tui_keys n
tui_wait '2/2 A long step'

# 4. A step of 700 characters is shown whole at 80x24, its task and hint
# with it, its value filled in.
tui_wait_all 'LAST-WORDS' '^ +Task: Now set u back to 25 m/s' \
    '^ +Hint: type :set u 25'
ok $? "a 700-character step is shown whole, task (its value filled in) and hint included"
! grep -q 'more: t shows' "$T/screen"
ok $? "and nothing of it is hidden"

# 3. The task of the last step is recorded when it is done; :lesson
# check knows the lesson on the screen.
tui_keys : && tui_type 'set u 25'
tui_wait 'Task done'
ok $? "the last step's task says when it is done"
grep -qx 'step keys 2 done.*' "$P"
ok $? "the last step's task is recorded in the progress"
tui_keys : && tui_type 'lesson check'
tui_wait '^(lesson check: )?.*[Dd]one'
! grep -q 'no lesson is playing' "$T/screen"
ok $? ":lesson check knows the lesson on the screen"

# 5. Running a step again is :lesson again.
tui_keys Escape N
tui_wait 'Figure 8a'
tui_keys Escape
tui_wait_not '(─|-) Figure 8a'	# the pop-up's title, not the pane's line
tui_keys : && tui_type 'lesson again'
tui_wait 'k = 0'
ok $? ":lesson again runs the step again"

# 6. What the student typed is a change, asked about on quitting.
tui_keys Escape q
tui_wait 'left the lesson'
tui_keys q
tui_wait 'quit anyway'
ok $? "a change the student made is asked about on quitting"
tui_keys y
tui_wait '^tui-test\$ *$'

# A prediction asked before the step's figure waits for its answer
# without the figure's pop-up (it would show the question under the
# figure's caption, and no figure); the answer's pop-up shows the figure.
tui_start xterm-256color C.UTF-8 --lesson-dir "$T/les" --lesson predfig
tui_wait '^prediction:'
! grep -q 'Figure 8a' "$T/screen"
ok $? "a prediction before a figure waits without the figure's pop-up"
tui_type '0.5'
tui_wait_all 'You predicted 0.5' 'Figure 8a: the figure that answers it'
ok $? "its answer shows the figure"
tui_keys Escape q
tui_wait 'left the lesson'
! sed -n 1p "$T/screen" | grep -q 'modified'
ok $? "what the step ran after the answer is not a change of the student's"
tui_keys q
tui_wait '^tui-test\$ *$'
ok $? "so the screen quits without asking"

# 6. Entering and leaving a lesson without a change quits at once.
tui_start xterm-256color C.UTF-8 --lesson-dir "$T/les" --lesson keys
tui_wait 'Figure 8a'
tui_keys Escape q
tui_wait 'left the lesson'
tui_keys q
tui_wait '^tui-test\$ *$'
ok $? "a lesson entered and left without a change quits without asking"

# 6. The same for a lesson started on the ':' line.
tui_start xterm-256color C.UTF-8 --lesson-dir "$T/les"
tui_wait 'deg/g'
tui_keys Escape : && tui_type 'lesson keys'
tui_wait 'Figure 8a'
! sed -n 1p "$T/screen" | grep -q 'modified'
ok $? "no [modified] on entering a lesson with :lesson"
tui_keys Escape q
tui_wait 'left the lesson'
! sed -n 1p "$T/screen" | grep -q 'modified'
ok $? "nor after leaving it"
tui_keys q
tui_wait '^tui-test\$ *$'
ok $? "and q quits without asking"
tm kill-server 2>/dev/null
tap_done
