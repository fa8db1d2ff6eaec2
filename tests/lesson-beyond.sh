#!/bin/sh
# lesson-beyond.sh -- lessons 14, 15 and 16 as a student plays them:
# every step asks something (a prediction, a question or a task), every
# compare: is followed by the text that explains it (the first thing its
# pop-up shows after the comparison), every check line names what it
# checks, in its unit, and the hints give units that are right.  And the
# locus table fits a lesson's pop-up at 80 columns.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1

for n in 14-poles 15-limit 16-driver; do
	f="$LESSONDIR/$n.lesson"
	# The steps that ask nothing, as "step N".
	quiet=$(awk '
	    function done_step() { if (started && !asks) printf "step %d ", s }
	    /^== / || /^---$/ { if (/^== / && prev_rule) { prev_rule = 0; next }
		done_step(); s++; started = 1; asks = 0; prev_rule = /^---$/; next }
	    /^$/ { next }
	    { prev_rule = 0 }
	    /^(predict|ask|task):/ { asks = 1 }
	    END { done_step() }' "$f")
	[ -z "$quiet" ]
	ok $? "$n: every step asks something${quiet:+ (not: $quiet)}"

	# What follows each compare: (blank lines aside) is its explanation.
	after=$(awk '/^compare:/ { c = 1; next } c && /^$/ { next }
	    c { if ($0 ~ /^(expect|let|>|compare|ask|predict|task|hint|---|== )/)
		print NR; c = 0 }' "$f")
	[ -z "$after" ]
	ok $? "$n: each compare: is explained right after it${after:+ (not at line $after)}"

	# Played at the prompt: each question answered 1, then solved.
	(echo "lesson $n"; i=0; while [ $i -lt 25 ]; do
		echo "answer 1"; echo "lesson solve"; echo "lesson next"
		i=$((i + 1))
	done) | "$STEERLAB" >"$T/play" 2>&1
	grep -q "That was the last step of $n" "$T/play"
	ok $? "$n: played to its end at the prompt"
	grep -E '^ *(ok|not yet|FAILED): ' "$T/play" >"$T/checks"
	[ -s "$T/checks" ]
	ok $? "$n: its checks are shown"
	! grep -Ev '^ *(ok|not yet|FAILED): [A-Za-z|]' "$T/checks" |
	    grep -q .
	ok $? "$n: each check line starts with the name of what it checks"
	! grep -Eq 'simulated|stable = (yes|no), (above|below)|gpk|_peak = [-0-9.e]+[,;] ' \
	    "$T/checks"
	ok $? "$n: no check line reads as source or shows an angle in rad"
done

grep -q 'rad/g\. u T_p' "$LESSONDIR/16-driver.lesson"
ok $? "16: the hint gives K in rad/g, not rad"
! grep -q 'lane change at about 1 Hz' "$LESSONDIR/16-driver.lesson"
ok $? "16: 1 Hz is not called the lane change's frequency"
grep -Eq '^hint: At df = [{]df( in deg|/deg)' "$LESSONDIR/15-limit.lesson"
ok $? "15: the task's hint names the df its values are for, as they follow it"

# Left on ice (lesson 15 left at its last question), 16 sets its road.
runin 'set tyre fiala
set mu_f 0.3
set mu_r 0.3
lesson 16-driver 5
'
check "16 sets mu itself: after an icy road it still reaches step 5" \
    has "Starting at step 5"

run -c 'preset oversteer' -c 'locus 10 60 6 --no-plot'
w=$(printf '%s\n' "$out" | awk '/^ +u +lambda1/ { t = 1 } t && /^ +[0-9[]/ {
    if (length($0) > m) m = length($0) } END { print m + 0 }')
[ "$w" -gt 0 ] && [ "$w" -le 70 ]
ok $? "the locus table fits a pop-up at 80 columns ($w columns)"

tap_done
