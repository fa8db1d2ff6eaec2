#!/bin/sh
# lesson-questions.sh -- predictions, graded questions and tasks with
# rules, as a student, a perfect student (--check) and an instructor
# grading a student's answers (--check --answers) meet them; and the
# format's strictness: near-miss directives and tolerances that cannot
# be checked are errors with FILE:LINE.

. "$srcdir/tests/lib.sh"

Q="$srcdir/tests"
P=$XDG_STATE_HOME/steerlab/progress
L="--lesson-dir $Q"

# --check plays it as a perfect student.
run $L --lesson questions --check
[ "$rc" -eq 0 ] && has "predicted 4 deg/s" &&
    has "You predicted 4 deg/s; the simulation gives 4.565 deg/s" &&
    has "answered 2.64 deg/g: right" && has "Task done." &&
    has "Compared with the simulation: (8)"
ok $? "--check answers the questions as the lesson does and does the task"
has "ok: simulated 4.565 deg/s; (8) gives 4.565 deg/s"
ok $? "a check reads as what was simulated and what the paper gives"

run $L --list-lessons
has "Predictions, questions and a task with rules (10 min)"
ok $? "--list-lessons shows the lesson's expected time"

# An instructor grades a student's answers.
printf 'rss 4.2\nKq 1 deg/g\n' >"$T/wrong"
run $L --lesson questions --check --answers "$T/wrong"
[ "$rc" -eq 1 ] &&
    has_err "questions.lesson:23: ask Kq: \"From Table 1, what is the understeer" &&
    has_err "answered 1 deg/g ($T/wrong:2), which is not right"
ok $? "--check --answers exits 1 naming the question and its lesson line"
printf 'rss 4.2\nKq 0.04608 rad/g\n' >"$T/right"
run $L --lesson questions --check --answers "$T/right"
[ "$rc" -eq 0 ] && has "predicted 4.2 deg/s" &&
    has "answered 0.04608 rad/g: right"
ok $? "--check --answers takes right answers in any unit of their kind"
# A student's tokens reach the instructor's terminal only escaped.
printf 'rss \033]0;ATITLE\007\n' >"$T/osc"
run $L --lesson questions --check --answers "$T/osc"
[ "$rc" -eq 1 ] && has_err '\x1b]0;ATITLE\x07: not a number' &&
    ! printf '%s' "$err" | grep -q "$(printf '[\033\007]')"
ok $? "--answers: a token with escape sequences is shown escaped"
printf 'rss 4.2 \342\200\256g/deg\n' >"$T/bidi"
LC_ALL=C.UTF-8 run $L --lesson questions --check --answers "$T/bidi"
[ "$rc" -eq 1 ] && has_err '\u202eg/deg is not a unit'
ok $? "--answers: a bidi override in a unit is shown escaped"
printf 'rss 4.2\n' >"$T/none"
run $L --lesson questions --check --answers "$T/none"
[ "$rc" -eq 1 ] && has_err "was not answered in $T/none"
ok $? "a question the student left out is wrong"
printf 'Kq 2.64 m/s\n' >"$T/unit"
run $L --lesson questions --check --answers "$T/unit"
[ "$rc" -eq 1 ] && has "Kq is in deg/g, not m/s"
ok $? "an answer in a unit of another kind is wrong, and says so"
run $L --lesson questions --answers "$T/right"
[ "$rc" -eq 2 ]
ok $? "--answers without --check is a usage error"

# A student at the prompt.
rm -f "$P"
runin 'lesson questions
lesson next
answer 4.2
lesson next
answer 1
answer 2 deg/g
answer 2.64
lesson next
lesson check
set M 1500
set df 1.1
lesson check
set M 1360
lesson check
step r --no-plot
lesson check
lesson next' $L
has "[answer VALUE deg/s: your prediction]" &&
    has_err "the question waits for an answer" &&
    has "Your prediction: 4.2 deg/s." &&
    has "You predicted 4.2 deg/s; the simulation gives 4.565 deg/s (8% off)."
ok $? "a prediction stops the step until answer gives it"

has "Not yet: 1 deg/g is not the answer. Hint: Wf = M g b / L" &&
    has "Not yet: 2 deg/g is not the answer. Hint: Wf = M g b / L" &&
    has "Right: 2.64 deg/g." && ! printf '%s\n' "$out" | grep "Not yet" |
    grep -q "2.64"
ok $? "a wrong answer is not yet, with the hint from the first, never the answer"
has "not this way: only df may change: M is 1500 kg, was 1360 kg; set M 1360 kg puts it back" &&
    has "not yet: run step first" && has "Task done." &&
    has "That was the last step of questions."
ok $? "a task's only: and ran: lines are checked on the student's work"
grep -q '^answer questions 1 rss predict 1 given ' "$P" &&
    grep -q '^answer questions 2 Kq ask 3 right ' "$P"
ok $? "predictions and answers go into progress with their tries"

runin 'lesson questions 2
answer 9
lesson solve
lesson next' $L
has "Solution: Wf/C'af - Wr/C'ar = 2.6" && has "The answer: 2.64 deg/g." &&
    has "--- questions, step 3 of 3"
ok $? "lesson solve at a question shows how and the answer, and goes on"
grep -q '^answer questions 2 Kq ask 4 solved ' "$P" &&
    grep -qx 'again questions 2 Kq 2 3 right' "$P"
ok $? "a question played again is kept as solved, its first play's 3 tries kept"
runin 'answer 3' $L
[ "$rc" -eq 1 ] && has_err "no lesson is playing"
ok $? "answer without a lesson is refused"

# The transcript and the report hold the answers.
cd "$T" || exit 1
runin 'record tr.txt
lesson questions 1
answer 4.2
record off
report rep.md' $L
grep -q 'answer 4.2' tr.txt && grep -q 'Your prediction: 4.2 deg/s' tr.txt &&
    grep -q '| questions | 1 | rss | prediction | 2 | 2 | predicted, 1 try | predicted | 4.2 deg/s | 0.0733' rep.md
ok $? "the transcript and the report hold the student's answers"

# A value is echoed as the student typed it, in plain notation, wherever
# it is shown: never "6e+04 N/rad" for 60000.
E="$T/echo"
mkdir -p "$E"
cat >"$E/echo.lesson" <<'EOF'
title: Echoes
> preset table1
predict: cp N/rad: What is the front cornering stiffness?
example: 60000 N/rad
compare: cp with Caf
ask: tq s: What is 12.3 ms in seconds?
answer: 0.0123 within 1%
EOF
printf 'cp 60000\ntq 0.0125\n' >"$T/echoes"
run --lesson-dir "$E" --lesson echo --check --answers "$T/echoes"
[ "$rc" -eq 1 ] && has "predicted 60000 N/rad" &&
    has "You predicted 60000 N/rad; the simulation gives 61170 N/rad" &&
    has_err "answered 0.0125 s ($T/echoes:2), which is not right" &&
    ! printf '%s\n' "$out$err" | grep -q 'e[-+]0'
ok $? "--check --answers echoes 60000 and 0.0125 as typed"
rm -f "$P"
runin 'record echo.txt
lesson echo
answer 60 furlongs
answer 60000
answer 0.0125
answer 12.3 ms
record off
report echo.md' --lesson-dir "$E"
has "Your prediction: 60000 N/rad." &&
    has "You predicted 60000 N/rad; the simulation gives 61170 N/rad (1.9% off)." &&
    has "Not yet: 0.0125 s is not the answer." && has "Right: 12.3 ms." &&
    ! printf '%s\n' "$out$err" | grep -q 'e[-+]0'
ok $? "the prompt echoes a prediction of 60000 and answers of 0.0125 s and 12.3 ms plainly"
has_err "furlongs is not a unit; cp is in N/rad (one of: N/rad, N/deg, kN/rad, kN/deg)"
ok $? "an answer in an unknown unit names the question's unit and the ones allowed"
grep -q 'Your prediction: 60000 N/rad' echo.txt &&
    grep -q 'Not yet: 0.0125 s is not the answer' echo.txt &&
    grep -q '| echo | 1 | cp | prediction | 1 | 1 | predicted, 1 try | predicted | 60000 N/rad | 60000 |' echo.md &&
    grep -q '| echo | 1 | tq | question | 2 | 1 | right, 2 tries | right | 12.3 ms | 0.0123 |' echo.md &&
    ! grep -q 'e[-+]0' echo.txt echo.md
ok $? "the transcript and the report echo them plainly too"

# Strict directives and checked tolerances.
D="$T/bad"
mkdir -p "$D"
# err_case NAME LINE TEXT LESSON: LESSON must fail to load with TEXT.
err_case() {
	printf "$4" >"$D/$1.lesson"
	run --lesson-dir "$D" --lesson "$1" --check
	[ "$rc" -eq 1 ] && has_err "$D/$1.lesson:$2: $3"
	ok $? "$1: $3"
	[ "$rc" -eq 1 ] && has_err "$D/$1.lesson:$2: $3" || diag "$err"
}
err_case typo 2 "expct: is not a directive (the nearest is expect:" \
    'title: t\nexpct: K > 0\n'
err_case case 2 "Expect: is not a directive (the nearest is expect:" \
    'title: t\nExpect: K > 0\n'
err_case indent 2 "expect: is not a directive (the nearest is expect:" \
    'title: t\n expect: K > 0\n'
err_case nospace 2 "expect(8): is not a directive (the nearest is expect:" \
    'title: t\nexpect(8): 1 > 2\n'
err_case figure42 2 "figure 42: the paper's figures are" \
    'title: t\nfigure 42: no such figure\n> step r\n'
err_case negtol 2 "expect: a tolerance is not negative" \
    'title: t\nexpect: K == 1 within -5%%\n'
err_case zerorel 2 "expect: a percentage of 0 is 0" \
    'title: t\nexpect: K == 0 within 1%%\n'
err_case bigtol 2 "the tolerance 1e+09 is as large as the value" \
    'title: t\nexpect: K == Q within 1e9\n'
err_case noanswer 2 "ask: needs an answer: line" \
    'title: t\nask: x: what?\nSome text.\n'
err_case looseanswer 2 "answer: only right after an ask: line" \
    'title: t\nanswer: K within 1%%\n'
err_case already 3 "task: its until: lines already hold when it starts" \
    'title: t\n> law front\ntask: use front steer\nuntil: k == 0 within 1e-9\nsolution: law front\n'
err_case badunit 2 "predict: furlongs is not a unit" \
    'title: t\npredict: x furlongs: how far?\n'
err_case badonly 4 "only: Mass is not a parameter or law" \
    'title: t\ntask: t\nuntil: u > 1\nonly: Mass\nsolution: set u 2\n'
printf 'title: t\nNarration: with a colon is narration.\nNote: so is this.\n> show K\n' >"$D/fine.lesson"
run --lesson-dir "$D" --lesson fine --check
[ "$rc" -eq 0 ]
ok $? "narration that starts with a word and a colon is still narration"

# Against a result of zero or near it a percentage says nothing: 0 for
# 0.0001 deg is not "100% off", 0.5 for it not "5e+05% off".
mkdir -p "$T/zero"
cat >"$T/zero/zero.lesson" <<'EOF'
title: next to nothing
== Nothing
predict: z deg: How far does the car turn?
compare: z with 1e-4*deg
EOF
run --lesson-dir "$T/zero" -c 'lesson zero' -c 'answer 0'
has "You predicted 0 deg; the simulation gives 0.0001 deg (off by 0.0001 deg)."
ok $? "a prediction of 0 is given the difference, not 100% off"
run --lesson-dir "$T/zero" -c 'lesson zero' -c 'answer 0.5'
has "You predicted 0.5 deg; the simulation gives 0.0001 deg (off by 0.4999 deg)."
ok $? "a result near 0 gives the difference, not a percentage in thousands"
cat >"$T/zero/far.lesson" <<'EOF'
title: a long way
== Far
ask: d m: How far is a thousand metres?
answer: 1000 within 1%
EOF
run --lesson-dir "$T/zero" -c 'lesson far' -c 'answer 1 km'
has "Right: 1 km"
ok $? "a radius asked in m may be answered in km"

tap_done
