#!/bin/sh
# lesson-format.sh -- the lesson file format: parse errors as FILE:LINE:
# message, includes (relative, depth cap, cycles), tasks with until: and
# solution:, the search path and names, and the lesson command at the
# prompt.

. "$srcdir/tests/lib.sh"

D="$T/lessons"
mkdir -p "$D"

# lesson NAME: write stdin to $D/NAME.lesson.
lesson() { cat >"$D/$1.lesson"; }
# play NAME: --check the lesson NAME from $D.
play() { run --lesson-dir "$D" --lesson "$1" --check; }

lesson good <<'L'
# a comment
title: a small good lesson
== First
Narration can run over
several lines. let us say so: a keyword not followed by its colon is narration.

> preset table1
> law front
let: r1 = r_at(60)
expect (8): r1/u == df/(L + K*u^2/g) within 1e-6%
expect: r1 > 0 and K > 0 or K < -1
---
> set u {2*10}
expect: u == 20 within 1e-12
task: Set the speed to 30 m/s.
hint: set u 30
until: u == 30 within 1e-9
solution: set u 30
== Second
figure 7: a yaw-rate response
> step r --no-plot
L
play good
[ "$rc" -eq 0 ] && has "3 steps, 4 checks, 0 failed, 0 errors" &&
    has "> set u 20" && has "Task done." && has "Figure 7: a yaw-rate response"
ok $? "a good lesson plays: steps, let:, expect:, {EXPR}, task:, figure:"

# Narration indented by four spaces is a display line: an equation keeps
# its own line and its indent, even in a run of several.
lesson display <<'L'
title: display lines
== Equations
The polynomial has
    p2 = M u I
    p0 = {L:3} m
and the text goes on.
L
run --lesson-dir "$D" -c 'lesson display'
printf '%s\n' "$out" | grep -qx 'The polynomial has' &&
    printf '%s\n' "$out" | grep -qx '    p2 = M u I' &&
    printf '%s\n' "$out" | grep -qx '    p0 = 2.54 m' &&
    printf '%s\n' "$out" | grep -qx 'and the text goes on.'
ok $? "display lines keep their own lines and indent, values filled in"

# Parse errors: one line each, FILE:LINE: message, and exit 1.
# err_case NAME LINE TEXT: the lesson NAME must fail to load with TEXT.
err_case() {
	play "$1"
	[ "$rc" -eq 1 ] && has_err "$D/$1.lesson:$2: $3"
	ok $? "$1: $D/$1.lesson:$2: $3"
	[ "$rc" -eq 1 ] && has_err "$D/$1.lesson:$2: $3" || diag "$err"
}

printf 'title: t\n> preset table1\nexpect: rss > 0\n' | lesson unknown
err_case unknown 3 "expect: unknown name rss"
printf 'title: t\nexpect: K == 2\n' | lesson notol
err_case notol 2 "expect: == and != need a tolerance"
printf 'title: t\nexpect: sqrt(1, 2) > 0\n' | lesson arity
err_case arity 2 "expect: wrong number of arguments: sqrt(x)"
printf 'title: t\nexpect (43): K > 0\n' | lesson badtag
err_case badtag 2 "expect: the paper's equations are (1) to (42)"
printf 'title: t\nlet: K = 3\n' | lesson letbuiltin
err_case letbuiltin 2 "let: K is a built-in name"
printf 'title: t\nlet: x 3\n' | lesson letsyntax
err_case letsyntax 2 "let: write let: NAME = EXPRESSION"
printf '# no title here\n> show K\n' | lesson notitle
err_case notitle 1 "no title: line"
printf 'title: t\ntitle: u\n' | lesson twotitles
err_case twotitles 2 "title: given twice"
printf 'title: t\ntask: do it\nuntil: u > 1\n' | lesson nosolution
err_case nosolution 2 "task: needs an until: line"
printf 'title: t\ntask: do it\n> show K\n' | lesson aftertask
err_case aftertask 3 "after task: only hint:, until:, only:, ran: and solution: lines"
printf 'title: t\nuntil: u > 1\n' | lesson untilalone
err_case untilalone 2 "until: only after a task: line"
printf 'title: t\n>\n' | lesson emptycmd
err_case emptycmd 2 "'>' without a command"
printf 'title: t\n> set u {1 +}\n' | lesson badinterp
err_case badinterp 2 "in {1 +}: the expression ends too soon"
# {EXPR} in what the student reads is parsed as the lesson loads.
printf 'title: t\n> preset table1\nThe gradient\nis {K/dg} deg/g.\n' | lesson textexpr
err_case textexpr 4 "in {K/dg}: unknown name dg"
printf 'title: t\nA brace { alone.\n' | lesson textopen
err_case textopen 2 "'{' without '}' on the line (write {{ for a brace)"
printf 'title: t\nA brace } alone.\n' | lesson textclose
err_case textclose 2 "'}' without '{' (write }} for a brace)"
printf 'title: t\nK is {K/deg:0} deg/g.\n' | lesson textdigits
err_case textdigits 2 "in {K/deg:0}: the digits after ':' are 1 to 17"
printf 'title: t\n> set u {20:3}\n' | lesson cmddigits
err_case cmddigits 2 "in {20:3}: a command takes the value in full: no :N"
printf 'title: t\ntask: set u to {u+}\nuntil: u > 1\nsolution: set u 2\n' | lesson tasktext
err_case tasktext 2 "in {u+}: the expression ends too soon"
printf 'title: t\ntask: set u\nto {2*}\nuntil: u > 1\nsolution: set u 2\n' | lesson taskmore
err_case taskmore 3 "in {2*}: the expression ends too soon"
printf 'title: t\ntask: set u\nhint: {nothing} m/s\nuntil: u > 1\nsolution: set u 2\n' | lesson hinttext
err_case hinttext 3 "in {nothing}: unknown name nothing"
printf 'title: t\nask: x: Is {K+}?\nanswer: K within 1%%\n' | lesson asktext
err_case asktext 2 "in {K+}: the expression ends too soon"
printf 'title: t\npredict: x m: How far at {u m/s?\n' | lesson predicttext
err_case predicttext 2 "'{' without '}' on the line"
printf 'title: t\nask: x: What?\nanswer: K within 1%%\nhint: {x/} it is\n' | lesson askhint
err_case askhint 4 "in {x/}: the expression ends too soon"
printf 'title: t\nask: x: What?\nanswer: K within 1%%\nsolution: K = {K/deg:99}\n' | lesson asksolution
err_case asksolution 4 "in {K/deg:99}: the digits after ':' are 1 to 17"
printf 'title: t\nfigure: no id\n' | lesson figid
err_case figid 2 "figure: write figure ID: CAPTION"
printf 'title: t\n\342\200\224 fine\n\001bad\n' | lesson ctrl
err_case ctrl 3 ""

# Includes: relative to the including file; errors point into the file.
mkdir -p "$D/parts"
printf '> preset table1\nexpect: K > 0\ninclude: deeper.inc\n' >"$D/parts/setup.inc"
printf 'expect: K > bogus\n' >"$D/parts/deeper.inc"
printf 'title: t\ninclude: parts/setup.inc\n' | lesson inc
play inc
[ "$rc" -eq 1 ] && has_err "$D/parts/deeper.inc:1: expect: unknown name bogus"
ok $? "an error in an included file names that file and line"
printf 'expect: K > 0\n' >"$D/parts/deeper.inc"
play inc
[ "$rc" -eq 0 ] && has "2 checks, 0 failed"
ok $? "an included file is read in place"
printf 'title: t\ninclude: parts/none.inc\n' | lesson incmissing
err_case incmissing 2 "include: cannot open \"$D/parts/none.inc\": No such file"
printf 'include: loop.inc\n' >"$D/parts/loop.inc"
printf 'title: t\ninclude: parts/loop.inc\n' | lesson loop
play loop
[ "$rc" -eq 1 ] && has_err "$D/parts/loop.inc:1: include: $D/parts/loop.inc includes itself"
ok $? "an include cycle is refused where it closes"
printf 'title: t\ninclude: parts/title.inc\n' | lesson inctitle
printf 'title: x\n' >"$D/parts/title.inc"
play inctitle
has_err "$D/parts/title.inc:1: title: belongs in the lesson itself"
ok $? "title: is refused in an included file"
i=1
while [ $i -le 9 ]; do
	printf 'include: d%d.inc\n' $((i + 1)) >"$D/parts/d$i.inc"
	i=$((i + 1))
done
printf '> show K\n' >"$D/parts/d10.inc"
printf 'title: t\ninclude: parts/d1.inc\n' | lesson deep
play deep
[ "$rc" -eq 1 ] && has_err "include: nested more than 8 deep"
ok $? "includes nest at most 8 deep"

# Run-time failures.
printf 'title: t\n> set u -5\n> show u\n' | lesson badcmd
play badcmd
[ "$rc" -eq 1 ] && has_err "$D/badcmd.lesson:2: set:" && ! has "> show u"
ok $? "a failing command stops its step, FILE:LINE: command: message"
printf 'title: t\nlet: x = r_at(-1)\n' | lesson badeval
play badeval
[ "$rc" -eq 1 ] && has_err "$D/badeval.lesson:2: r_at: the time must be >= 0 s"
ok $? "an expression that cannot be evaluated is an error with its line"
printf 'title: t\nlet: x = solve(v, 2, 3, v - 10)\n' | lesson nosign
play nosign
[ "$rc" -eq 1 ] && has_err "solve: no sign change"
ok $? "solve() without a sign change says so"
printf 'title: t\ntask: make u 30\nuntil: u == 30 within 1e-9\nsolution: set u 29\n' | lesson wrongsolution
play wrongsolution
[ "$rc" -eq 1 ] && has "FAILED: the solution does not do the task"
ok $? "a task whose solution does not meet until: fails --check"
printf 'title: t\n> quit\n' | lesson quits
play quits
[ "$rc" -eq 1 ] && has_err "quit has no place in a lesson"
ok $? "quit is refused inside a lesson"

# Names and the search path.
run --lesson-dir "$D" --lesson nosuch --check
[ "$rc" -eq 1 ] && has_err "no lesson named nosuch"
ok $? "an unknown lesson name is refused"
run --lesson-dir "$D" --lesson bad --check
[ "$rc" -eq 1 ] && has_err "ambiguous lesson name bad: could be badcmd, badeval, badinterp, badtag"
ok $? "an ambiguous prefix lists the candidates"
run --lesson-dir "$LESSONDIR" --lesson understeer --check
[ "$rc" -eq 0 ] && has "Lesson 03-understeer:"
ok $? "a lesson can be named without its number"
STEERLAB_LESSONS="/nonexistent:$D" run --lesson goo --check
[ "$rc" -eq 0 ] && has "Lesson good:"
ok $? "STEERLAB_LESSONS is searched, colon-separated"
run --lesson-dir "$LESSONDIR" --list-lessons
[ "$rc" -eq 0 ] && has "00-lessons" && has "How lessons work" &&
    has "09-feedforward"
ok $? "--list-lessons lists names and titles"
run --lesson "$D/good.lesson" --check
[ "$rc" -eq 0 ]
ok $? "a lesson can be played by path"
run --restricted --lesson "$D/good.lesson" --check
[ "$rc" -eq 1 ] && has_err "restricted mode"
ok $? "restricted mode refuses a lesson by path outside the lesson directories"
run --restricted --lesson-dir "$D" --lesson good --check
[ "$rc" -eq 0 ]
ok $? "restricted mode plays a lesson from a lesson directory"

# The lesson command at the prompt.
runin 'lesson good
lesson next
lesson next
lesson check
lesson solve
lesson next
lesson back
lesson stop' --lesson-dir "$D"
has "Lesson good: a small good lesson (3 steps)" &&
    has "--- good, step 2 of 3" && has "Not yet: the task is not done." &&
    has "Task done." && has "--- good, step 3 of 3: Second" &&
    has "Left lesson good." && [ "$rc" -eq 1 ] &&
    has_err "not done yet"
ok $? "lesson NAME, next, check, solve, back and stop at the prompt"
runin 'lesson next' --lesson-dir "$D"
[ "$rc" -eq 1 ] && has_err "no lesson is playing"
ok $? "lesson next without a lesson is refused"
runin 'lesson' --lesson-dir "$D"
printf '%s\n' "$out" | grep -A1 '^good ' | grep -qx '  a small good lesson'
ok $? "lesson alone lists the lessons"

tap_done
