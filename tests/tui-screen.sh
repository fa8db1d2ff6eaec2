#!/bin/sh
# tui-screen.sh -- the full-screen simulator in a real terminal, UTF-8.
. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

tui_standard_checks C.UTF-8

# The parameter pane at 80x24 has fewer rows than parameters: whichever
# is selected is on the screen, the last two too.  The parameters are
# those help lists, in its order, which is the table's.
params=$("$STEERLAB" -c help </dev/null | awk '/^Parameters:$/ { p = 1; next }
    p && /^  / { for (i = 1; i <= NF; i++) print $i; next } { p = 0 }')
np=$(printf '%s\n' "$params" | wc -l)
first=$(printf '%s\n' "$params" | sed -n 1p)
prev=$(printf '%s\n' "$params" | sed -n "$((np - 1))p")
last=$(printf '%s\n' "$params" | sed -n "${np}p")
# row NAME: an ERE for the pane's row of NAME with its starting value
# (and the mark of rows scrolled out, on the pane's first or last row)
row() {
	v=$("$STEERLAB" -c "show $1" </dev/null | sed -n "s/^$1 = //p" |
	    sed 's/[][\.*^$+?(){}|]/\\&/g')
	printf '^ %s +%s +(▲|▼)?│' "$1" "$v"
}
[ "$np" -ge 3 ] && [ -n "$(row "$last")" ]
ok $? "help lists the $np parameters, $first to $last"
tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
tui_start xterm-256color C.UTF-8
tui_wait 'K +2\.64[0-9]* deg/g'
i=2
while [ "$i" -lt "$np" ]; do
	tui_keys j
	i=$((i + 1))
done
tui_wait "$(row "$prev")"
ok $? "Down to $prev shows it at 80x24"
tui_keys '>'
tui_wait_not "$(row "$prev")" && grep -Eq "^ $prev +[^ ].* +(▲|▼)?│" "$T/screen"
ok $? "> steps the $prev shown"
tui_keys j
tui_wait "$(row "$last")"
ok $? "Down to the last parameter shows $last at 80x24"
tui_keys '>'
tui_wait_not "$(row "$last")" && grep -Eq "^ $last +[^ ].* +│" "$T/screen"
ok $? "> steps the $last shown"
# the row as it is now, the stepped value in it
lastrow="^ $last +$(sed -n "s/^ $last  *\([^ │][^│]*[^ │]\)  *│.*/\1/p" \
    "$T/screen" | sed 's/[][\.*^$+?(){}|]/\\&/g') +│"
tui_keys j
tui_wait "$(row "$first")"
ok $? "Down from $last goes back to $first, shown"
tui_keys k
tui_wait "$lastrow"
ok $? "Up from $first wraps to $last, shown"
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
