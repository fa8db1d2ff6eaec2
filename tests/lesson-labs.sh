#!/bin/sh
# lesson-labs.sh -- the lessons are labs, not proof scripts: each lesson of
# the paper (01 to 08) gives the student at least three things to do
# (task:, predict: or ask:), one of them a prediction; all the lessons
# together give at least 45; every group of the paper's equations and every
# figure is met by something the student does, in the step that checks or
# draws it or next to it; and every lesson says how long it takes.

. "$srcdir/tests/lib.sh"

# steps DIR: one line per step of every lesson in DIR:
#   FILE STEP ACTIONS PREDICTIONS TAGS FIGURES
# (TAGS and FIGURES as comma lists, "-" when empty).
steps() {
	for f in "$1"/*.lesson; do
		awk -v file="$(basename "$f" .lesson)" '
		function flush() {
			printf "%s %d %d %d %s %s\n", file, n, act, pred,
			    tags == "" ? "-" : tags, figs == "" ? "-" : figs
			n++; act = pred = 0; tags = figs = ""
		}
		BEGIN { n = 1 }
		/^---/ || (/^== / && seen) { flush() }
		/^(task|predict|ask):/ { act++ }
		/^predict:/ { pred++ }
		/^expect[ \t]*\(/ {
			s = $0; sub(/:.*/, "", s); gsub(/[^0-9 ]/, " ", s)
			m = split(s, w, / +/)
			for (i = 1; i <= m; i++)
				if (w[i] != "") tags = tags "," w[i]
		}
		/^figure [^ :]+:/ { split($0, w, /[ :]/); figs = figs "," w[2] }
		/^[^#]/ { seen = 1 }
		END { flush() }' "$f"
	done
}

# missing DIR: what in DIR falls short of a lab, one line each.
missing() {
	steps "$1" | awk -v min_total=45 '
	{
		file[NR] = $1; act[NR] = $3; tag[NR] = "," $5 ","
		fig[NR] = "," $6 ","
		lact[$1] += $3; lpred[$1] += $4; total += $3
	}
	# A group or figure is met in a step with an action, or one step
	# before or after it in the same lesson.
	function met(i) {
		return act[i] > 0 || (i > 1 && file[i - 1] == file[i] &&
		    act[i - 1] > 0) || (file[i + 1] == file[i] && act[i + 1] > 0)
	}
	END {
		for (l in lact) {
			if (l !~ /^0[1-8]-/)
				continue
			if (lact[l] < 3)
				print l ": " lact[l] " student actions, want 3"
			if (lpred[l] < 1)
				print l ": no prediction"
		}
		if (total < min_total)
			print "all lessons: " total " student actions, want " \
			    min_total
		ng = split("1-1 2-7 8-16 17-27 28-33 34-35 36-42", grp, " ")
		for (j = 1; j <= ng; j++) {
			split(grp[j], b, "-"); ok = 0
			for (i = 1; i <= NR && !ok; i++)
				for (e = b[1] + 0; e <= b[2] + 0 && !ok; e++)
					if (index(tag[i], "," e ",") && met(i))
						ok = 1
			if (!ok)
				print "equations (" b[1] ")-(" b[2] "): " \
				    "nothing for the student to do"
		}
		nf = split("1 5 6 7 8a 8b 9", want, " ")
		for (j = 1; j <= nf; j++) {
			ok = 0
			for (i = 1; i <= NR && !ok; i++)
				if (index(fig[i], "," want[j] ",") && met(i))
					ok = 1
			if (!ok)
				print "Figure " want[j] ": nothing for the " \
				    "student to do"
		}
	}' | sort
	for f in "$1"/*.lesson; do
		grep -q '^time:' "$f" || echo "$(basename "$f"): no time: line"
	done
}

m=$(missing "$LESSONDIR")
[ -z "$m" ]
ok $? "every lesson is a lab: actions, predictions, every group and figure"
[ -z "$m" ] || diag "$m"

# The paper's lessons fit a two-hour lab.
t=$(cat "$LESSONDIR"/0[1-8]-*.lesson |
    sed -n 's/^time:[[:space:]]*\([0-9][0-9]*\).*/\1/p' |
    awk '{ s += $1 } END { print s + 0 }')
[ "$t" -gt 0 ] && [ "$t" -le 120 ]
ok $? "lessons 01 to 08 take $t minutes, at most 120"
all=$(cat "$LESSONDIR"/*.lesson |
    sed -n 's/^time:[[:space:]]*\([0-9][0-9]*\).*/\1/p' |
    awk '{ s += $1 } END { print s + 0 }')
run --lesson-dir "$LESSONDIR" --list-lessons
[ "$rc" -eq 0 ] && [ "$all" -gt "$t" ] &&
    [ "$(printf '%s\n' "$out" | tail -n 1)" = \
    "paper lessons 01-08: $t min; all: $all min" ]
ok $? "--list-lessons ends with the paper lessons' $t min and all $all min"
[ "$rc" -eq 0 ] || diag "$err"
printf 'title: t\nA step.\n' >"$T/untimed.lesson"
run --lesson-dir "$T" --list-lessons
printf '%s\n' "$out" | tail -n 1 | grep -q "; all: $all min (and 1 without a time)$"
ok $? "--list-lessons counts a lesson without a time: line apart"

# The check can fail: without the predictions of 04 and everything the
# student does in 08, the shortfalls are named.
mkdir -p "$T/less"
for f in "$LESSONDIR"/*.lesson; do
	case $(basename "$f") in
	04-*) sed 's/^predict:/# predict:/' "$f" ;;
	08-*) sed -e 's/^predict:/# predict:/' -e 's/^task:/# task:/' "$f" ;;
	*) cat "$f" ;;
	esac >"$T/less/$(basename "$f")"
done
m=$(missing "$T/less")
printf '%s\n' "$m" | grep -q '^04-tests: no prediction$' &&
    printf '%s\n' "$m" | grep -q '^08-figures: 0 student actions, want 3$' &&
    printf '%s\n' "$m" | grep -q '^Figure 7: nothing for the student to do$' &&
    printf '%s\n' "$m" | grep -q '^Figure 9: nothing for the student to do$'
r=$?
ok $r "lessons without their predictions and tasks are reported as such"
[ $r -eq 0 ] || diag "$m"

tap_done
