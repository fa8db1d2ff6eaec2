#!/bin/sh
# grade.sh -- grading straight from the hand-in box: --class DIR --lesson
# NAME --grade lists each student's answer to each question as typed,
# beside the lesson's answer and tolerance, right, wrong or not answered
# (never wrong for a question not reached), with the tries; the class
# view shows predictions in the unit the lesson asks in; --check
# --answers gives the answer and tolerance of a wrong answer and tells
# a question left out from one answered wrongly.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1
me=$(id -un)
if [ "$(id -u)" -ne 0 ]; then
	echo "1..0 # SKIP a box of another user needs root"
	exit 0
fi
mkdir L box
cat >L/qq.lesson <<'EOF'
title: Two questions and a prediction
== Predict
> preset table1
predict: rss deg/s: What steady yaw rate will a 1 deg step give at 25 m/s?
example: 4 deg/s
> step r --no-plot
compare: rss with r_ss
---
== Ask
ask: Kq deg/g: What is the understeer gradient K?
answer: K within 1%
---
== Ask again
ask: uq m/s: What is the characteristic speed?
answer: u_char within 0.5
EOF
chown nobody:"$(id -g nobody)" box
chmod 1733 box
# A student answers the prediction and the first question, wrongly once,
# and never reaches the second.
runin 'lesson qq
answer 4.2
lesson next
answer 1
answer 2.64
handin qq' --lesson-dir L --handin-dir box
f=$(ls box)
check "setup: a hand-in of lesson qq" [ -n "$f" ]

# A second student, forged from the first: a wrong answer in its
# record, a prediction of 5 deg/s.
other=nobody
sed -e "s/^user $me\$/user $other/" \
    -e 's/^answer qq 2 Kq ask 2 right .*/answer qq 2 Kq ask 3 wrong 0.017453292519943295/' \
    -e 's|^typed qq 2 Kq 2.64 deg/g|typed qq 2 Kq 1 deg/g|' \
    -e 's/^answer qq 1 rss predict 1 given [0-9.]*/answer qq 1 rss predict 1 given 0.087266462599716474/' \
    -e 's|^typed qq 1 rss 4.2 deg/s|typed qq 1 rss 5 deg/s|' \
    "box/$f" >"box/$other.md"
chown "$other" "box/$other.md"

P=$XDG_STATE_HOME/steerlab/progress
cp "$P" progress.before
run --lesson-dir L --class box --lesson qq --grade
[ "$rc" -eq 0 ] && has "Kq, step 2: the answer is 2.64 deg/g within 1%" &&
    printf '%s\n' "$out" | grep -qE "^  $me +2\\.64 deg/g +right +2\$" &&
    printf '%s\n' "$out" | grep -qE "^  $other +1 deg/g +wrong +3\$" &&
    has "1 right, 1 wrong, 0 shown the answer, 0 not answered"
ok $? "--grade: each student's answer as typed, the lesson's answer and tolerance, right or wrong, the tries"
has "uq, step 3: the answer is 23.25 m/s within 0.5 m/s" &&
    printf '%s\n' "$out" | grep -qE "^  $me +- +not answered +0\$" &&
    has "0 right, 0 wrong, 0 shown the answer, 2 not answered" &&
    ! printf '%s\n' "$out" | sed -n '/^uq,/,$p' | grep -q ' wrong '
ok $? "--grade: a question not reached is not answered, never wrong"
printf '%s\n' "$out" | grep -qE "^  $me +4\\.2 deg/s +predicted +1 +4\\.565 deg/s\$" &&
    printf '%s\n' "$out" | grep -qE "^  $other +5 deg/s +predicted +1 +4\\.565 deg/s\$"
ok $? "--grade: predictions as typed, beside the simulation's value in the lesson's unit"
cmp -s "$P" progress.before
ok $? "--grade plays the lesson for its answers without recording the instructor's progress"

run --lesson-dir L --class box --lesson qq
printf '%s\n' "$out" | grep -qE '^rss +1 +2 +4\.2 deg/s +4\.6 deg/s +5 deg/s +4\.565 deg/s +2$' &&
    has "in the lesson's units"
ok $? "--class --lesson: the class's predictions in the unit the lesson asks in, not SI"

# A hostile box: a malformed file and a record with an escape in a
# typed answer are skipped, and reach the terminal only escaped.
printf 'steerlab-handin 1\nuser %s\n\033]0;x\007\n' "$me" >box/bad.md
sed -e "s|^typed qq 2 Kq 2.64 deg/g|typed qq 2 Kq 2.64 $(printf '\033')[2J|" "box/$f" >box/esc.md
run --lesson-dir L --class box --lesson qq --grade
[ "$rc" -eq 0 ] && has 'skipped:' && has 'bad.md: ' && has 'esc.md: ' &&
    ! printf '%s' "$out$err" | grep -q "$(printf '\033')"
ok $? "--grade: malformed records are skipped, nothing of them reaches the terminal raw"
rm -f box/bad.md box/esc.md

run --lesson-dir L --class box --grade
[ "$rc" -eq 2 ] && has_err "--grade needs --lesson NAME"
ok $? "--grade without --lesson is a usage error"
run --lesson-dir L --grade --lesson qq
[ "$rc" -eq 2 ] && has_err "--csv, --watch and --grade need --class DIR"
ok $? "--grade without --class is a usage error"
run --class box --lesson qq --grade
[ "$rc" -eq 1 ] && has_err "steerlab: --class: --grade: no lesson named qq"
ok $? "--grade of a lesson not in the lesson directories says so"

# --check --answers: the answer and tolerance of a wrong answer; a
# question left out is not answered, not answered wrongly.
printf 'Kq 1 deg/g\n' >ans
run --lesson-dir L --lesson qq --check --answers ans
[ "$rc" -eq 1 ] &&
    has_err "answered 1 deg/g (ans:1), which is not right: the answer is 2.64 deg/g within 1%" &&
    has_err "ask uq: \"What is the characteristic speed?\" was not answered in ans" &&
    has_err "qq: 1 question answered wrongly" &&
    has_err "qq: 1 question not answered" && has "qq: 3 steps, 1 check, 1 failed"
ok $? "--check --answers: the expected answer and tolerance; not answered is counted apart"
printf 'Kq 2.64 deg/g\nuq 23.25 m/s\n' >ans
run --lesson-dir L --lesson qq --check --answers ans
[ "$rc" -eq 0 ] && has "answered 23.25 m/s: right"
ok $? "--check --answers: right answers pass"
tap_done
