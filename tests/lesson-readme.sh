#!/bin/sh
# lesson-readme.sh -- the README's worked example of a course's own
# lesson, as a lecturer would follow it: the lesson is taken from the
# README as printed there, checked with the command the README gives
# (which must end with the line the README quotes), broken at the line
# the README names, played at the prompt as a student who answers wrongly
# first and strays from the task's only:, listed under its directory,
# and, as root, handed in by students and read back in the class view.

. "$srcdir/tests/lib.sh"

readme=$srcdir/README.md
course=$T/course
mkdir -p "$course"
sed -n '/^<!-- worked example: 50-compliance.lesson -->$/,/^<!-- end of the worked example -->$/p' \
    "$readme" | sed '1d;$d' | sed 's/^    //' >"$course/50-compliance.lesson"
check "the README holds the worked example's lesson" \
    grep -q '^title: Steering compliance and understeer' "$course/50-compliance.lesson"

# 2. Check it: the last line is the one the README quotes.
quoted=$(sed -n 's/^    \(50-compliance: [0-9]* steps, .* errors\)$/\1/p' "$readme")
run --lesson-dir "$course" --lesson 50 --check
[ "$rc" -eq 0 ] && [ -n "$quoted" ] &&
    [ "$(printf '%s\n' "$out" | tail -n 1)" = "$quoted" ]
ok $? "--check passes and ends as the README says: $quoted"
has "Compared with the simulation: (6) (8) (15) (29)"
ok $? "its checks cover (6), (8), (15) and (29), each by a measured value"

# The mistake the README shows, at the line it names.
line=$(sed -n 's/.*`50-compliance.lesson:\([0-9]*\): answer:$/\1/p' "$readme")
mkdir -p "$T/broken"
sed "${line:-0}s/Caf\*Cf)/Caf*Cfx)/" "$course/50-compliance.lesson" \
    >"$T/broken/50-compliance.lesson"
run --lesson-dir "$T/broken" --lesson 50 --check
[ "$rc" -eq 1 ] && has_err "50-compliance.lesson:$line: answer: unknown name Cfx (not a parameter, readout or earlier let:)"
ok $? "a misspelt name is named at the line the README gives ($line)"

# 3. Played at the prompt by a student: wrong first, a detour through
# show, a unit of the wrong kind, a change the task forbids.
runin 'lesson 50
answer 3 deg/g
answer 40000 N/rad
show Caf_eff
answer 50407 N
answer 50407
lesson next
answer 250
lesson next
set a 1.2
lesson check
set a 1.113
set Cf 0.15 deg/kN
lesson check
lesson hint
set Cf 0.1814 deg/kN
lesson check
lesson next
answer 0.2
answer 0.1814
lesson next
answer 3.6
lesson next' --lesson-dir "$course" --ascii
has "You predicted 3 deg/g; the simulation gives 4.14 deg/g (28% off)." &&
    has "Not yet: 40000 N/rad is not the answer. Hint: C_f goes into (6a) in rad/N"
ok $? "a prediction is compared and a wrong answer gets the hint, not the value"
has_err "answer: Cpf is in N/rad, not N (one of: N/rad, N/deg, kN/rad, kN/deg)" &&
    has "Right: 50407 N/rad."
ok $? "an answer in a unit of another kind is refused and the question waits"
has "not this way: only Cf may change: a is 1.2 m, was 1.113 m; set a 1.113 m puts it back"
ok $? "a change the task does not allow is named with the command that puts it back"
has "Hint: Set Cf in deg/kN (set Cf 0.15 deg/kN)" && has "Task done." &&
    has "Right: 0.1814 deg/kN."
ok $? "the task's second hint comes when asked, and the task is done by experiment"
has "pinned rigid: table1" && has "rigid            4.565" &&
    has "That was the last step of 50-compliance."
ok $? "the last step draws the car with and without compliance"

# 4. Handed out: listed under its directory.
run --lesson-dir "$course" --list-lessons
has "In \"$course\" (--lesson-dir):" && has "50-compliance" &&
    [ "$(printf '%s\n' "$out" | grep -n '^In "' | head -n 1 | cut -d: -f2-)" = "In \"$course\" (--lesson-dir):" ]
ok $? "--list-lessons lists the lesson under the course's directory, before the shipped ones"

# 5. Handed in by students, read back by the instructor.
if [ "$(id -u)" -ne 0 ]; then
	TAP_N=$((TAP_N + 1))
	echo "ok $TAP_N - the class view reads a hand-in # SKIP a box of another user needs root"
	tap_done
	exit 0
fi
box=$T/box
mkdir "$box" "$T/student"
chown nobody:"$(id -g nobody)" "$box"
chmod 1733 "$box"
printf 'lesson 50\nanswer 3 deg/g\nanswer 40000\nanswer 50407\nlesson next\nanswer 250\nhandin 50\n' |
    XDG_STATE_HOME=$T/student STEERLAB_LESSONS=$course \
    "$STEERLAB" --handin-dir "$box" >"$T/hand" 2>&1
run --lesson-dir "$course" --class "$box" --lesson 50
[ "$rc" -eq 0 ] && has "lesson 50-compliance: handed in by 1 student" &&
    grep -q "handed in as" "$T/hand"
ok $? "a student hands lesson 50 in and the class view reads it"
# The grade table's header and the question the README shows.
me=$(id -un)
run --lesson-dir "$course" --class "$box" --lesson 50 --grade
want=$(sed -n '/^    Cpf, step 1: /,/^    *student /p' "$readme" | sed 's/^    //')
[ "$rc" -eq 0 ] && [ -n "$want" ] &&
    [ "$(printf '%s\n' "$out" | grep -A1 '^Cpf, step 1: ')" = "$want" ] &&
    printf '%s\n' "$out" | grep -Eq "^  $me +50407 N/rad +right +2\$" &&
    printf '%s\n' "$out" | grep -Eq "^  $me +- +not answered +0\$"
ok $? "--grade heads the question as the README shows it, with right after 2 tries and not answered"


# 6. Changed: the student's list and the class view say so.
echo "One more line." >>"$course/50-compliance.lesson"
XDG_STATE_HOME=$T/student "$STEERLAB" --lesson-dir "$course" --list-lessons \
    >"$T/list" 2>&1
grep -q "^50-compliance .*\[changed since you played it: it starts afresh, the record of the version you played kept\]" "$T/list"
ok $? "an edited lesson reads as changed in the student's --list-lessons, as the README says"
run --lesson-dir "$course" --class "$box"
printf '%s\n' "$out" | grep -Eq "^$me +2/5 2/2 0/1 .*\(changed\)"
ok $? "and the class view marks the hand-in (changed)"
run --lesson-dir "$course" --class "$box" --lesson 50 --grade
has "changed since they played it, so counted here in nothing: $me"
ok $? "--grade names the student and counts them in nothing"

tap_done
