#!/bin/sh
# lesson-early.sh -- every task of every lesson checked before it is
# done, as a student pressing n too early does: the answer says in plain
# words what is still to do, as a goal with its quantity's name and unit
# ("|K| = 3.164 deg/g; wanted below 0.01 deg/g"), never a FILE:LINE, an
# error of the lesson language, a bare "0.05 < 0.0002" or a quantity that
# "does not exist here".  The questions the
# step asks before its task are answered first (a prediction with 1, a
# question with lesson solve).
. "${srcdir:-.}/tests/lib.sh"

ntask=0
for f in "$LESSONDIR"/[0-9]*.lesson; do
	name=$(basename "$f" .lesson)
	"$STEERLAB" --lesson-dir "$LESSONDIR" --lesson "$name" --check \
	    2>/dev/null >"$T/played"
	# "STEP TASK ANSWERS": the answers to give before the task.
	awk '
	    /^--- step [0-9]+ of [0-9]+/ {
		if (i) print i, t, (q == "" ? "-" : q); i = $3; t = 0; q = ""
	    }
	    /^Task: / { t = 1 }
	    /^Predict/ { q = q "p" }
	    /^Question/ { q = q "q" }
	    END { if (i) print i, t, (q == "" ? "-" : q) }' "$T/played" \
	    >"$T/steps"
	while read -r i task answers; do
		[ "$task" = 1 ] || continue
		ntask=$((ntask + 1))
		{
			echo "lesson $name $i"
			printf '%s\n' "$answers" | fold -w1 | while read -r a; do
				case $a in
				p) echo "answer 1" ;;
				q) echo "lesson solve" ;;
				esac
			done
			echo "lesson check"
			echo "lesson next"
		} >"$T/in"
		rm -rf "$XDG_STATE_HOME"/* "$HOME"/.[a-z]* 2>/dev/null
		"$STEERLAB" --lesson-dir "$LESSONDIR" <"$T/in" >"$T/out" \
		    2>"$T/err"
		# What the student reads after the step is shown.
		sed -n '/^\[lesson check: /,$p' "$T/out" >"$T/said"
		grep -v '^<stdin>:[0-9]*: lesson: not done yet$' "$T/err" \
		    >>"$T/said"
		bad=$(grep -nE '\.lesson:[0-9]|does not exist here|FAILED|exists\(|lesson solve shows|^  (ok|not yet): [^(]* [<>]=? |\(SI\)' "$T/said")
		[ -z "$bad" ] && grep -q '^Not yet: the task is not done' \
		    "$T/said"
		ok $? "$name step $i: an early check says what is still to do"
		[ -n "$bad" ] && diag "$bad"
		case $name.$i in
		06-speeds.5)
			grep -q '^  not yet: no critical speed u_crit: understeer' \
			    "$T/said"
			ok $? "06 step 5: a critical speed that is none is said in words"
			;;
		02-motion.5)
			grep -q '^  not yet: |K| = 3\.164 deg/g; wanted below 0\.01 deg/g$' \
			    "$T/said"
			ok $? "02 step 5: the goal names its quantity and unit"
			;;
		esac
	done <"$T/steps"
done
[ "$ntask" -ge 10 ]
ok $? "the lessons have at least ten tasks ($ntask)"
tap_done
