#!/bin/sh
# tui-narration.sh -- a lesson's narration read at 80x24: every step of
# lesson 00, whole but for the one too long to be, its commands folded
# into one line, what its checks found after the text, the task and its
# hint and the question asked never cut; a long step of another lesson
# with its results behind f; and a prediction's comparison first, in the
# pop-up and in the narration.  In a UTF-8 locale and in plain C.
. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

# no_more: is none of the narration (rows 13 to 23) left out?
no_more() {
	! tui_rows 13 23 | grep -q 'more: '
}

# A check that fails says so in the narration too, less its file and line.
mkdir -p "$T/les"
cat >"$T/les/fail.lesson" <<'EOF'
title: A failing check
== One
A step whose first check fails.
> law front
> set u 25
expect (8): r_at(60) == 2 * u / R within 1%
expect: K > 0
EOF

# The answer to step 3's question, L/df in m, from the model's L.
R0=$("$STEERLAB" -c 'show L' | awk '{ printf "%.2f m\n", $3 / (atan2(0, -1) / 180) }')

for loc in C.UTF-8 C; do
	rm -f "$XDG_STATE_HOME/steerlab/progress"
	tui_shell 80 24 || { ok 1 "a shell starts in tmux"; continue; }
	tui_start xterm-256color "$loc" --lesson-dir "$T/les" --lesson 00

	# Step 1: the five commands that set the car up take one row.
	tui_wait_all '^ 1/5 Welcome' \
	    '^  > preset table1; law front; set u 25; set df 1; show K R$' \
	    'lesson next, lesson back, lesson again, lesson stop\.'
	ok $? "lesson 00 step 1 is whole, its commands on one line ($loc)"
	no_more
	ok $? "and says nothing is left out ($loc)"

	# Step 2: what the check found follows the text.
	tui_keys n
	tui_wait_all '^ 2/5 Welcome' 'that the readouts show: r = u / R\.' \
	    '^  ok: r_sim = 4\.565 deg/s; the formula gives 4\.565 deg/s$'
	ok $? "step 2 shows what its check found after its text ($loc)"
	no_more
	ok $? "and nothing is left out ($loc)"

	# Step 3 asks a question and a prediction.  Its 944 characters wrap
	# to 16 lines at 77 columns and the pane has 11 rows, so it cannot
	# be whole: the question waiting is kept on the screen, and once
	# the step has run its end, with the comparison, the note saying
	# that t shows the rest.
	tui_keys n
	tui_wait_all '^ 3/5 Questions and predictions' \
	    '^  Question \(in m\): What is L/df' '^answer:'
	ok $? "step 3 shows its question when it asks it ($loc)"
	no_more
	ok $? "and, as far as it has got, nothing is left out ($loc)"
	if [ "$loc" = C ]; then
		# lesson solve on the ':' line answers the question as well.
		tui_keys Escape :
		tui_type 'lesson solve'
		tui_wait 'The answer: '
		tui_keys q
		tui_wait_not 'The answer: '
		tui_keys f
		tui_wait_all 'what this step computed' 'Solution: R = L/df'
		ok $? "after :lesson solve, f shows the solution ($loc)"
		tui_keys q
		tui_wait_not 'what this step computed'
	else
		tui_type "$R0"
		tui_wait 'Right: '
		tui_keys q	# the pop-up of what the answer gave
	fi
	tui_wait_all '^  Predict \(in m\): On what radius will it turn at 2 m/s' \
	    '^  more: t shows the whole step$'
	ok $? "the prediction asked next stays on the screen, the start cut ($loc)"
	if [ "$loc" = C ]; then
		tui_keys a	# the prompt again, which the ':' line closed
	fi
	tui_wait '^prediction:'
	tui_type '150 m'
	tui_wait 'You predicted 150 m'
	tui_keys q
	tui_wait_all '^  much, and why\.$' \
	    '^  You predicted 150 m; the simulation gives [0-9.]+ m \([0-9.]+% off\)\.$' \
	    '^  more: t shows the whole step$'
	ok $? "after the answer: the step's end and the comparison ($loc)"
	tui_keys t
	tui_wait 'Some steps ask you to work a number out'
	tui_keys Space
	tui_wait_all 'much, and why\.' 'You predicted 150 m'
	ok $? "and t shows the whole step, the comparison with it ($loc)"
	tui_keys Escape

	# Step 4: the task and its hint are there, and stay when it is done.
	tui_keys n
	tui_wait_all '^ 4/5 Tasks' 'the commands you know \(set, law, show\)\.' \
	    '^  Task: Make the car turn on a circle of 100 m radius' \
	    '^  Hint: The radius is inversely proportional to df'
	ok $? "step 4 shows its text, its task and its hint ($loc)"
	no_more
	ok $? "and nothing is left out ($loc)"
	tui_keys : && tui_type 'set df 3.1376'
	tui_wait_all '^  Task done: n goes on to the next step\.' \
	    '^  Task: Make the car turn on a circle of 100 m radius'
	ok $? "a done task says so under the task ($loc)"
	! grep -q '^  Hint: ' "$T/screen"
	ok $? "and its hint, no longer needed, goes ($loc)"

	# Step 5, 676 characters: every lesson to 16, named.
	tui_keys n
	tui_wait_all '^ 5/5 What next' '^  The lessons that follow' \
	    'Lessons 09 to 16 go beyond the paper' '14 the poles' \
	    'tyres that saturate, the car at the limit; 16 a driver' \
	    'among cones\.'
	ok $? "step 5, of 676 characters, names lessons 01 to 16, whole ($loc)"
	no_more
	ok $? "and nothing is left out ($loc)"

	# A long step of another lesson: 676 characters, its commands on
	# two rows, and four results that must wait behind f.
	tui_keys : && tui_type 'lesson 12 4'
	tui_wait_all '^ 4/6 Feedback can also destabilise' \
	    '^  With the sign turned round, kr < 0' \
	    '^  > law front feedback -0\.3; set u' 'set u 25$' \
	    '^  4 more results: f shows them$'
	ok $? "a long step of lesson 12 is whole, its results behind f ($loc)"
	no_more
	ok $? "and none of its text is left out ($loc)"
	tui_keys f
	tui_wait 'what this step computed'
	tui_keys Space
	tui_wait '^ .(│|\|)   ok: u_crit = 10\.05 m/s; u_lo = 10\.05 m/s \(the same\)'
	ok $? "f shows the results that did not fit ($loc)"
	tui_keys Escape

	# A prediction: what the simulation gives comes first in the
	# pop-up, before the sweep that computes it, and then in the
	# narration after the text, the text whole.
	# Step 1's question first, the front axle's load M g b/L in N.
	tui_keys : && tui_type 'lesson 01 1'
	tui_wait '^answer:'
	tui_type "$(awk -v r="$R0" 'BEGIN { print 1360 * 9.81 * 1.427 / 2.54 }') N"
	tui_wait 'Right: '
	tui_keys n
	tui_wait 'prediction:'
	tui_type 0.2
	tui_wait '┌─ answer 0\.2|\+- answer 0\.2'
	sed -n '/answer 0\.2 /{n;p;}' "$T/screen" | grep -Eq \
	    '^ .(│|\|) You predicted 0\.2; the simulation gives -0\.86[0-9]* \([0-9]+% off\)'
	ok $? "the comparison is the pop-up's first line ($loc)"
	# Its explanation follows at once, in the first screen of the
	# pop-up, and the sweep's 39 rows are cut to 12, evenly spaced.
	sed -n '/answer 0\.2 /,$p' "$T/screen" | sed -n '3,8p' |
	    grep -q 'At low speed (1) tends to -b/a = -1\.28'
	ok $? "the step's explanation follows the comparison ($loc)"
	tui_keys Space
	tui_wait '\(12 of its 39 rows: f shows them all\)'
	ok $? "a long sweep table shows 12 rows of 39, the rest behind f ($loc)"
	n=$(grep -cE '^ .(│|\|) +[0-9]+ +-?0\.[0-9]+ +0\.[0-9]+' "$T/screen")
	[ "$n" -le 12 ]
	ok $? "no more than 12 rows of a table in the pop-up's page ($loc, $n)"
	tui_keys q
	tui_wait_all '^  You predicted 0\.2; the simulation gives -0\.86' \
	    'At low speed \(1\) tends to -b/a = -1\.28' 'C.ar\)\.$'
	ok $? "and it leads the results in the narration ($loc)"
	tui_keys f
	tui_wait_all 'what this step computed' 'Your prediction: 0\.2'
	ok $? "f shows what the step computed after the answer too ($loc)"
	tui_keys Escape

	tui_keys : && tui_type 'lesson fail'
	tui_wait_all '^  FAILED: r at 60 s = 4\.565 deg/s; \(8\) gives 9\.13[0-9]* deg/s \(50% apart, within 1%\)' \
	    '^  ok: K = 2\.64 deg/g, above 0 deg/g$' '^  1 check FAILED$'
	ok $? "a failed check shows what it found, the next one too ($loc)"

	tui_leave_lesson
	tm kill-server 2>/dev/null
done
tap_done
