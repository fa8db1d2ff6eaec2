#!/bin/sh
# lesson-record.sh -- what the lesson record keeps of a student's work:
# the hints asked for (the first of a task shows with it, a question's
# after the first wrong answer, every further one only on lesson hint),
# counted per step; the tries at a question over every play of the
# lesson, a replay never rewriting the first play's tries and result;
# and the last answer as typed, in the unit typed.  The report, the
# hand-in record and the class view show them.
. "${srcdir:-.}/tests/lib.sh"

P=$XDG_STATE_HOME/steerlab/progress
mkdir -p "$T/les"
cat >"$T/les/hints.lesson" <<'LESSON'
title: Hints and plays
== A question
> preset table1
ask: Kq deg/g: What is K?
answer: K within 1%
hint: HINT-Q
solution: K = {K/deg} deg/g
== A task
> set u 25
task: Set u to 30 m/s.
hint: FIRST-HINT
hint: SECOND-HINT at {u} m/s
hint: THIRD-HINT
until: u == 30 within 1e-9
solution: set u 30
LESSON
L="--lesson-dir $T/les"

# Hints: one with the task, the others when asked, then none.
runin 'lesson hints 2
lesson hint
lesson hint
lesson hint' $L
has 'Hint: FIRST-HINT' && ! printf '%s\n' "$out" | sed -n '/^Task:/,/^\[/p' |
    grep -q 'SECOND-HINT'
ok $? "a task shows its first hint only"
has 'Hint: SECOND-HINT at 25 m/s' && has 'Hint: THIRD-HINT' &&
    has 'No more hint: lesson solve shows one way to do it.'
ok $? "lesson hint shows the next hint, its values the student's, then says there is none"
grep -qx 'hints hints 2 2' "$P"
ok $? "the two hints asked for are counted in the progress"

# A question's hint: asked for once, or shown by the first wrong answer.
runin 'lesson hints 1
lesson hint
lesson hint
answer 1' $L
[ "$(printf '%s\n' "$out" | grep -c 'HINT-Q')" -eq 2 ] &&
    has 'No more hint: lesson solve shows how it is worked out.' &&
    has 'Not yet: 1 deg/g is not the answer. Hint: HINT-Q'
ok $? "a question's hint shows when asked, and after a wrong answer"
grep -qx 'hints hints 1 1' "$P"
ok $? "... and counts once"
run $L --list-lessons
has '3 hints asked'
ok $? "the lesson list counts the hints"

# Plays: three tries in the first, two replays right at once.
rm -f "$P"
runin 'lesson hints 1
answer 1
answer 2
answer 0.04608 rad/g
lesson hints 1
answer 2.64
lesson hints 1
answer 2.64' $L
grep -q '^answer hints 1 Kq ask 5 right ' "$P" &&
    grep -qx 'again hints 1 Kq 3 3 right' "$P"
ok $? "a replay adds its tries and keeps the first play's 3 tries"
grep -qx 'typed hints 1 Kq 2.64 deg/g' "$P"
ok $? "the last answer is kept as typed, in the question's unit when none is typed"
runin 'lesson hints 1
answer 0.04608 rad/g' $L
grep -qx 'typed hints 1 Kq 0.04608 rad/g' "$P"
ok $? "an answer in another unit is kept in that unit"
cd "$T" || exit 1
run $L -c 'report rep.md'
grep -q '^| hints | 1 | Kq | question | 6 | 4 | right, 3 tries | right | 0.04608 rad/g | 0.04608 |$' rep.md
ok $? "the report gives tries, plays, the first play and the answer as typed and in SI"
grep -qE '^\| hints \| 1 of 2 \| [0-9]+ \| [0-9]+ \| 0 \|' rep.md
ok $? "and the hints asked for per lesson"

# The class view: right at the first try reads the first play.
if [ "$(id -u)" -ne 0 ]; then
	echo "ok $((TAP_N + 1)) - the class view # SKIP a box of another user needs root"
	TAP_N=$((TAP_N + 1))
	tap_done
	exit
fi
box=$T/box
mkdir "$box"
chown nobody:"$(id -g nobody)" "$box"
chmod 1733 "$box"
runin 'lesson hint
handin hints' $L --handin-dir "$box"
f=$(ls "$box")
grep -q '^again hints 1 Kq 4 3 right$' "$box/$f" &&
    grep -q '^typed hints 1 Kq 0.04608 rad/g$' "$box/$f"
ok $? "the hand-in record holds the plays and the answer as typed"
mkdir "$T/cls"
cp "$box/$f" "$T/cls/"
run $L --class "$T/cls" --csv
printf '%s\n' "$out" | sed -n 2p | grep -qE '^[^,]+,[^,]+,1,1,2,[0-9]+,[0-9]+,0,1,0,'
ok $? "--class: not right at the first try, for the first play took 3"
run $L --class "$T/cls" --lesson hints
printf '%s\n' "$out" | grep -qE '^[^ ]+ +Kq +1 +6 +4 +right, 3 +[0-9]+  0\.04608 rad/g$'
ok $? "--class --lesson: each answer as typed, with tries, plays and the first play"
tap_done
