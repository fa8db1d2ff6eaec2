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

# A value that cannot be computed where it is shown stops the step there.
printf 'title: t\nThe yaw rate is {r_at(-1)}.\n' >"$T/other/late.lesson"
run --lesson-dir "$T/other" --lesson late --check
[ "$rc" -eq 1 ] &&
    has_err "$T/other/late.lesson:2: in {r_at(-1)}: r_at: the time must be >= 0 s"
ok $? "a value that cannot be computed is an error at its line"

tap_done
