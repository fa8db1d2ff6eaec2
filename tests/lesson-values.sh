#!/bin/sh
# lesson-values.sh -- the numbers a lesson's text shows come from the
# model: {EXPR} in narration, tasks, hints, questions and solutions is
# filled in when the line is shown, for people (fmt_num, or N digits
# with {EXPR:N}), while commands get the value in full.

. "$srcdir/tests/lib.sh"

Q="$srcdir/tests"
L="--lesson-dir $Q"

run $L --lesson values --check
[ "$rc" -eq 0 ] && has "At 20 m/s twice the speed is 40 m/s; a third of 100 is 33.33 or" &&
    has "33 to two" && has "0.3 reads plainly; braces: {u}." &&
    has "Now at 25 m/s twice the speed is 50 m/s, and K is 2.64 deg/g."
ok $? "narration shows the values of the state at its line, formatted for people"
! has "{u*2}" && ! has "0.3000" && ! has "33.333"
ok $? "no {EXPR} is left in the text and no value has more digits than it needs"
has "> set df 1" && has "Task: Set the speed to 30 m/s." &&
    has "Question (in m/s): What is twice 30 m/s?" &&
    has "Solution: 30 + 30 = 60 m/s." && has "The step goes on at 30 m/s."
ok $? "commands, tasks, questions and solutions are filled in where they are shown"

# The values follow the lesson: another speed, other numbers.
mkdir -p "$T/other"
sed 's/^> set u 20$/> set u 15/' "$Q/values.lesson" >"$T/other/values.lesson"
run --lesson-dir "$T/other" --lesson values --check
[ "$rc" -eq 0 ] && has "At 15 m/s twice the speed is 30 m/s" && ! has "At 20 m/s"
ok $? "a value in the narration changes when the lesson changes the state"

# The hints are filled in with the student's state when they are shown.
runin 'lesson values 2
set u 27
lesson check
set u 30
lesson check
lesson next
answer 1
answer 2
lesson solve' $L
has "Hint: You are at 27 m/s now; the task wants 30 m/s." && has "Task done."
ok $? "a task's hint shows the values of the student's state as it is checked"
has "Not yet: 2 m/s is not the answer. Hint: Add 30 m/s to itself." &&
    has "Solution: 30 + 30 = 60 m/s." && has "The answer: 60 m/s."
ok $? "a question's hint and solution show the values when they are shown"

printf 'twice 7 m/s\n' >"$T/wrong"
run $L --lesson values --check --answers "$T/wrong"
[ "$rc" -eq 1 ] && has_err "ask twice: \"What is twice 30 m/s?\" answered 7 m/s"
ok $? "a wrong answer is reported with the question as the student read it"


# Units: {EXPR in UNIT} shows the value in the unit named, with it; a
# number may carry a unit; a check shows each side in its dimension's
# unit, a let: value in SI only to --verbose.
cat >"$T/other/units.lesson" <<'LESSON'
title: units
> preset table1
> set Cf 0.2 deg/kN
> set u 25
Cf is {Cf in deg/kN}, u is {u in km/h:3}, {Cf} in SI.
> set u {u in km/h}
let: c = 1/R
let: Kg = K
expect: K > 0.4 deg/g and K < 40 deg/g
expect: c == 1/R within 1e-9%
expect: Kg == K within 1e-9%
LESSON
run --lesson-dir "$T/other" --lesson units --check
[ "$rc" -eq 0 ] && has "Cf is 0.2 deg/kN, u is 90 km/h," &&
    has "> set u 90 km/h"
ok $? "{EXPR in UNIT} shows the value in that unit, with the unit"
has "let c = 0.00" && has " 1/m (" && has " 1/km)" && has " rad/g (" &&
    has " deg/g)"
ok $? "--check gives a let: value in SI and in the unit a student sees"
runin 'lesson units' --repl --lesson-dir "$T/other"
has "ok: c = " && has " 1/km; " && ! has "rad/g" && ! has "1/m;" &&
    has "ok: Kg = " && has " deg/g; "
ok $? "a student sees let: values in their natural unit, not SI"
has "ok: K = 4.14 deg/g, above 0.4 deg/g" && has "ok: K = 4.14 deg/g, below 40 deg/g"
ok $? "a bound written with a unit reads in it"
run --lesson-dir "$LESSONDIR" --lesson 06-speeds --check
has "ok: simulated 2.063 1/km; (28) gives 2.063 1/km" && ! has "163.7 deg/s"
ok $? "06's 1/R is shown in 1/km, from its dimension, never in deg/s"

# A value that cannot be computed where it is shown stops the step there.
printf 'title: t\nThe yaw rate is {r_at(-1)}.\n' >"$T/other/late.lesson"
run --lesson-dir "$T/other" --lesson late --check
[ "$rc" -eq 1 ] &&
    has_err "$T/other/late.lesson:2: in {r_at(-1)}: r_at: the time must be >= 0 s"
ok $? "a value that cannot be computed is an error at its line"

tap_done
