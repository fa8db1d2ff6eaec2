#!/bin/sh
# lesson-course.sh -- what a course's own lessons need beyond the paper's:
# figures of its own, answer tolerances that a student can meet, lesson
# directories that are checked, and lessons told apart from the shipped
# ones.

. "$srcdir/tests/lib.sh"

D="$T/course"
mkdir -p "$D"

# lesson NAME: write stdin to $D/NAME.lesson.
lesson() { cat >"$D/$1.lesson"; }
# play NAME: --check the lesson NAME from $D.
play() { run --lesson-dir "$D" --lesson "$1" --check; }
# err_case NAME LINE MESSAGE: the lesson is refused at LINE with MESSAGE.
err_case() {
	play "$1"
	[ "$rc" -eq 1 ] && has_err "$D/$1.lesson:$2: $3"
	ok $? "$1: $D/$1.lesson:$2: $3"
	[ "$rc" -eq 1 ] && has_err "$D/$1.lesson:$2: $3" || diag "$err"
}

# A course names its own figures and tables with a letter first; they
# play and are shown as the paper's are.
lesson figs <<'L'
title: a course's own figures
== Compliance
figure C1: Yaw rate with and without compliance
> step r --no-plot
table W3-b: The car of week 3
> show M a b
L
play figs
[ "$rc" -eq 0 ] && has "Figure C1: Yaw rate with and without compliance" &&
    has "Table W3-b: The car of week 3"
ok $? "a course's figure C1 and table W3-b play"

printf 'title: t\nfigure 10: not the paper\n' | lesson fig10
err_case fig10 2 "figure 10: the paper's figures are 1 to 7, 8a, 8b and 9; a course's own figure is named with a letter first, as in figure C1"
printf 'title: t\ntable 2: not the paper\n' | lesson tab2
err_case tab2 2 "table 2: the paper's only table is table 1; a course's own table is named with a letter first"
printf 'title: t\nfigure C1/x: bad name\n' | lesson figslash
err_case figslash 2 "figure C1/x: the paper's figures"

# The coverage of the paper counts only the paper's figures: a course's
# C1 is not the paper's Figure 1.
run --lesson-dir "$D" --lesson figs --check
! has "Figure 1:"
ok $? "figure C1 is not the paper's Figure 1"

# A question's tolerance of 0 takes only the exact binary number.
printf 'title: t\nask: x deg/g: K?\nanswer: K within 0\n' | lesson within0
err_case within0 3 "answer: within 0 takes only the exact binary number, which no student types"
printf 'title: t\nask: x deg/g: K?\nanswer: K within 0%%\n' | lesson within0p
err_case within0p 3 "answer: within 0% takes only the exact binary number"
printf 'title: t\nask: x deg/g: K?\nanswer: K\n' | lesson nowithin
err_case nowithin 3 "answer: write answer: EXPR within TOL"

# A lesson directory that does not exist is said to, at start and where
# a lesson is not found; the defaults may be absent without a word.
run --lesson-dir "$T/nosuch" --lesson 20 --check
[ "$rc" -eq 1 ] &&
    has_err "steerlab: lesson directory \"$T/nosuch\" (from --lesson-dir) is not a directory" &&
    has_err "no lesson named 20; the lesson directory \"$T/nosuch\" (from --lesson-dir) is not a directory"
ok $? "a mistyped --lesson-dir is named, at start and where the lesson is not found"
mkdir -p "$T/good"
cp "$D/figs.lesson" "$T/good/"
export STEERLAB_LESSONS="$T/good:$T/gone"
run --list-lessons
unset STEERLAB_LESSONS
[ "$rc" -eq 0 ] &&
    has_err "lesson directory \"$T/gone\" (from STEERLAB_LESSONS) is not a directory"
ok $? "a STEERLAB_LESSONS entry that does not exist is named"
run --lesson-dir "$T/good" --list-lessons
[ "$rc" -eq 0 ] && [ -z "$err" ]
ok $? "directories that exist give no warning"

# --list-lessons says where each lesson comes from, and which of the
# shipped ones a course's lesson hides.
mkdir -p "$T/pack"
printf 'title: Steering compliance and understeer\ntime: 20 min\n== A\nText.\n' \
    >"$T/pack/50-compliance.lesson"
printf 'title: a clash\n== A\nText.\n' >"$T/pack/03-understeer.lesson"
run --lesson-dir "$T/pack" --list-lessons
first=$(printf '%s\n' "$out" | sed -n 1p)
pack=$(printf '%s\n' "$out" | sed -n '2,3p')
[ "$first" = "In \"$T/pack\" (--lesson-dir):" ] &&
    printf '%s\n' "$pack" | grep -q '^50-compliance  *Steering compliance and understeer (20 min)$' &&
    printf '%s\n' "$pack" | grep -q '^03-understeer  *a clash$' &&
    has "In \"$LESSONDIR\" (the source tree):" &&
    has "note: 03-understeer in \"$LESSONDIR\" is hidden by the one above;" &&
    has "a course numbers its own lessons from 50, or gives them a prefix of its own"
ok $? "--list-lessons names each directory and the shipped lesson a course's hides"
[ "$rc" -eq 0 ] || diag "$out" "$err"
run --lesson-dir "$T/pack" --lesson 50 --check
[ "$rc" -eq 0 ] && has "Lesson 50-compliance"
ok $? "a course's lesson 50 is played by its number"

# A task's only: rule broken: the message says what changed, what it was
# and the command that puts it back, whole.
cat >"$T/good/50-comp.lesson" <<'L'
title: compliance
== Compliance
> preset table1
task: Give the front axle a steering compliance of 2 deg/kN.
until: Cf == 2*deg/1000 within 1%
only: Cf
solution: set Cf 2 deg/kN
L
runin 'lesson 50-comp
set a 1.2
lesson check
set a 1.113
set Cf 2 deg/kN
lesson check' --lesson-dir "$T/good"
has "  not this way: only Cf may change: a is 1.2 m, was 1.113 m; set a 1.113 m puts it back" &&
    has "Task done."
ok $? "a broken only: says what changed, its old value and the command that puts it back"
[ "$rc" -eq 0 ] || diag "$out" "$err"
runin 'lesson 50-comp
law zs
lesson check' --lesson-dir "$T/good"
has "  not this way: only Cf may change: the law is zs, was front; law front puts it back"
ok $? "a law changed against only: says which law, and how to put it back"

tap_done
