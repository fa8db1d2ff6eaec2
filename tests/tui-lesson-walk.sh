#!/bin/sh
# tui-lesson-walk.sh -- every step of every lesson opened in the full
# screen at 80x24: a step's task is on the screen, and so is the question
# it asks when it waits for an answer, however long the step.  The steps
# too long to be shown whole (the pane has 11 rows of 77 columns) are
# listed in the log, with the note the pane shows.
. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
tui_start xterm-256color C.UTF-8 --lesson 00
tui_wait '^ 1/[0-9]+ '

nsteps=0
nwant=0
ncut=0
for f in "$srcdir"/lessons/[0-9]*.lesson; do
	name=$(basename "$f" .lesson)
	# What each step holds, from headless playback: "I task ask".
	"$STEERLAB" --lesson-dir "$srcdir/lessons" --lesson "$name" --check \
	    2>/dev/null >"$T/played"
	nwant=$((nwant + $(sed -n "s/^$name: \([0-9]*\) steps,.*/\1/p" \
	    "$T/played")))
	awk '
	    /^--- step [0-9]+ of [0-9]+/ { if (i) print i, t, q; i = $3; t = q = 0 }
	    /^Task: / { t = 1 }
	    /^(Question|Predict)/ { q = 1 }
	    END { if (i) print i, t, q }' "$T/played" >"$T/steps"
	n=$(wc -l <"$T/steps")
	while read -r i task ask; do
		nsteps=$((nsteps + 1))
		# Out of a prompt or a pop-up, then to the step.
		tui_keys Escape Escape
		tui_keys :
		tui_type "lesson $name $i"
		tui_wait "^ $i/$n " || { ok 1 "$name step $i opens"; continue; }
		if grep -q '┌─' "$T/screen"; then
			tui_keys Escape	# the figure the step draws
			tui_wait_not '┌─'
		fi
		if [ "$ask" = 1 ]; then
			tui_wait '^(answer|prediction): *$'
			tui_wait '^  (Question|Predict)'
			ok $? "$name step $i shows the question it waits on"
		fi
		if [ "$task" = 1 ] && [ "$ask" = 0 ]; then
			tui_wait '^  Task: '
			ok $? "$name step $i shows its task"
		fi
		cut=$(tui_rows 13 23 | grep -E '^  (more: |[0-9]+ more results?:)')
		if [ -n "$cut" ]; then
			ncut=$((ncut + 1))
			diag "$name step $i:$cut"
		fi
	done <"$T/steps"
done
diag "$ncut of $nsteps steps do not fit the pane whole, as far as they show before a question is answered"
[ "$nsteps" -eq "$nwant" ] && [ "$nsteps" -ge 60 ]
ok $? "every step of every lesson was opened ($nsteps of $nwant)"
tui_leave_lesson
tm kill-server 2>/dev/null
tap_done
