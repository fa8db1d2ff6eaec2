#!/bin/sh
# progress.sh -- lesson progress in the state directory: which steps are
# done and which expectations passed survive a restart, the lesson list
# shows them, a lesson resumes where it was left, a damaged file is
# survived, sessions at once lose no step, crafted files are capped,
# and strict restricted mode writes nothing.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1
P=$XDG_STATE_HOME/steerlab/progress
D=$T/lessons
mkdir -p "$D"

# A scratch lesson: a step with two checks (the second wrong), a step
# with a task, and a last step.
cat >"$D/scratch.lesson" <<'LESSON'
title: a scratch lesson for progress
== One
> preset table1
expect (11): K == Wf/Caf_eff - Wr/Car_eff within 1e-6%
expect: u == 99 within 0.1%
---
== Two
> set u 20
task: set the speed to 30 m/s
until: u == 30 within 0.01
solution: set u 30
---
== Three
expect: u == 30 within 0.01
LESSON
L="--lesson-dir $D"

# Play the first step only, at the prompt's lesson command.
t0=$(date +%s)
run $L -c 'lesson scratch'
t1=$(date +%s)
check "setup: the first step plays" has "--- scratch, step 1 of 3"
check "progress: the file is written, mode 0600" \
    [ "$(stat -c %a "$P" 2>/dev/null)" = 600 ]
check "progress: the first line names the format" \
    [ "$(head -n 1 "$P")" = "steerlab-progress 4" ]
grep -qx 'lesson scratch 3 1 [0-9]*' "$P" &&
    grep -qx 'step scratch 1 done +- [0-9]*' "$P"
ok $? "progress: step 1 is done, its first check passed and its second failed"
started=$(sed -n 's/^lesson scratch 3 1 //p' "$P")
done1=$(sed -n 's/^step scratch 1 done +- //p' "$P")
[ "$started" -ge "$t0" ] && [ "$started" -le "$t1" ] &&
    [ "$done1" -ge "$started" ] && [ "$done1" -le "$t1" ]
ok $? "progress: the lesson's start and the step's done are the time of the run"

# A restart sees it.
run $L --list-lessons
has "scratch                  a scratch lesson for progress [1/3 steps done, 1/2 checks passed, at step 1]"
ok $? "--list-lessons shows the progress after a restart"
[ "$(printf '%s\n' "$out" | grep -c '\[')" -eq 1 ]
ok $? "--list-lessons shows progress only for lessons played"

# prompt LINES ARGS...: type LINES at the prompt (--repl, not batch mode).
prompt() {
	lines=$1
	shift
	printf '%s\n' "$lines" | "$STEERLAB" --repl "$@" >"$T/out" 2>"$T/err"
	rc=$?
	out=$(cat "$T/out")
	err=$(cat "$T/err")
}

# Move on to the task step, leave it undone, restart: at the prompt the
# lesson resumes there, with the state the earlier steps built.
run $L -c 'lesson scratch; lesson next; set M 1500'
grep -qx "lesson scratch 3 2 $started" "$P" && grep -qx 'step scratch 2 ran .' "$P"
ok $? "progress: the task step is played but not done, and has no time"
prompt "$(printf 'lesson scratch\nshow u M')" $L
has "Starting at step 2, the steps before it played quietly" &&
    has "--- scratch, step 2 of 3"
ok $? "at the prompt, a lesson resumes where it was left"
has "u = 20 m/s" && has "M = 1360 kg"
ok $? "a resumed lesson has the state its earlier steps built"
run $L -c 'lesson scratch'
has "--- scratch, step 1 of 3" && ! has "Starting at step"
ok $? "batch mode starts a lesson at its first step whatever the progress"
run $L -c 'lesson scratch 3; show u'
has "Starting at step 3" && has "--- scratch, step 3 of 3" && has "u = 30 m/s"
ok $? "lesson NAME STEP starts at STEP, the steps and tasks before it done"
run $L -c 'lesson scratch 4; show u'
[ "$rc" -eq 1 ] && has_err "no step \"4\" in scratch (it has 3 steps)" &&
    has "u = 25 m/s"
ok $? "lesson NAME STEP refuses a step the lesson does not have"
run $L -c 'lesson scratch 2; lesson next 2'
[ "$rc" -eq 1 ] && has_err "usage: lesson next"
ok $? "only lesson NAME takes a STEP"

# Doing the task marks the step done; the last step finishes the lesson.
run $L -c 'lesson scratch 2; set u 30; lesson check; lesson next'
grep -qx 'step scratch 2 done \. [0-9]*' "$P" &&
    grep -qx 'step scratch 3 done + [0-9]*' "$P"
ok $? "a task checked done marks its step done, with the time"
run $L --list-lessons
has "[finished: 3/3 steps done, 2/3 checks passed]"
ok $? "the list shows a finished lesson"
prompt "$(printf 'lesson scratch\nlesson next')" $L
has "--- scratch, step 1 of 3" && ! has "Starting at step"
ok $? "a finished lesson starts again from its first step"
grep -qx "lesson scratch 3 2 $started" "$P" &&
    grep -qx 'step scratch 2 done \. [0-9]*' "$P" &&
    grep -qx "step scratch 1 done +- $done1" "$P"
ok $? "a step once done stays done when played again, with its first time"

# Times are kept from the first time: a lesson started and a step done a
# day ago keep those times when they are played again the next day.
printf 'steerlab-progress 2\nlesson scratch 3 1 1797000000\nstep scratch 1 done +- 1797000060\n' >"$P"
run $L -c 'lesson scratch; lesson next; set u 30; lesson check'
grep -qx 'lesson scratch 3 2 1797000000' "$P" &&
    grep -qx 'step scratch 1 done +- 1797000060' "$P" &&
    [ "$(sed -n 's/^step scratch 2 done \. //p' "$P")" -ge "$t0" ]
ok $? "the next day, the lesson keeps its start and step 1 its done; step 2 is done now"

# A progress file of format 1 (before times were kept) still loads: its
# steps keep their state with no time, and the lesson takes its start
# from the next step played.
printf 'steerlab-progress 1\nlesson scratch 3 1\nstep scratch 1 done +-\n' >"$P"
run $L --list-lessons
has "[1/3 steps done, 1/2 checks passed, at step 1]"
ok $? "a format 1 progress file loads"
run $L -c 'lesson scratch 2; set u 30; lesson check'
[ "$(head -n 1 "$P")" = "steerlab-progress 4" ] &&
    grep -qx 'step scratch 1 done +-' "$P" &&
    grep -qx 'lesson scratch 3 2 [0-9]*' "$P" &&
    grep -qx 'step scratch 2 done \. [0-9]*' "$P"
ok $? "... and is written as format 4, the old step without a time, the new ones with"

# A later format: read when every line is one this steerlab knows;
# otherwise left as it is, with a message, and nothing saved.
printf 'steerlab-progress 5\nlesson scratch 3 1 1797000000\nstep scratch 1 done +- 1797000060\n' >"$P"
run $L --list-lessons
has "[1/3 steps done, 1/2 checks passed, at step 1]"
ok $? "a format 5 progress file of known lines loads"
printf 'steerlab-progress 5\nlesson scratch 3 1 1797000000\nstep scratch 1 done +- 1797000060 7\n' >"$P"
cp "$P" "$T/newer"
run $L -c 'lesson scratch'
has "--- scratch, step 1 of 3" &&
    has "progress: not saved: $P:3: a step line is: step NAME N STATE RESULTS [DONE]: the file is format 5, from a newer steerlab; this one reads format 4 and the lines it knows" &&
    cmp -s "$P" "$T/newer" && [ ! -e "$P.bad" ]
ok $? "a format 5 file with a line not known is not replaced nor set aside"


# The full screen resumes a lesson too.
if command -v tmux >/dev/null 2>&1; then
	. "$srcdir/tests/tmux.sh"
	rm -f "$P"
	run $L -c 'lesson scratch 2'
	tui_shell 80 24
	tui_start xterm-256color C.UTF-8 $L --lesson scratch
	tui_wait 'back at step 2, where you left the lesson'
	ok $? "the full screen resumes a lesson where it was left"
	grep -q 'set the speed to 30 m/s' "$T/screen"
	ok $? "the full screen shows the step it resumed at"
	tui_keys q q y
	tm kill-server 2>/dev/null
else
	for t in "screen resume" "screen step"; do
		TAP_N=$((TAP_N + 1))
		echo "ok $TAP_N - $t # SKIP no tmux"
	done
fi

# Headless playback (--check) records every step: + for each check passed,
# . for a step without checks (a task).
rm -f "$P"
run --lesson-dir "$LESSONDIR" --lesson 01-model --check
n=$(grep -c '^step 01-model [0-9]* done \(+*\|\.\) [0-9]*$' "$P")
m=$(grep -c '^--- step' "$T/out")
[ "$rc" -eq 0 ] && [ "$n" -gt 0 ] && [ "$n" -eq "$m" ]
ok $? "--check marks each of the lesson's $m steps done, every check passed"

# A lesson whose number of steps changed starts afresh.
printf 'steerlab-progress 2\nlesson scratch 7 5 1797000000\nstep scratch 5 done + 1797000060\n' >"$P"
run $L -c 'lesson scratch'
has "--- scratch, step 1 of 3" &&
    [ "$(sed -n 's/^lesson scratch 3 1 //p' "$P")" -ge "$t0" ]
ok $? "progress of a lesson that changed its number of steps is started afresh, its start too"

# A damaged file: the list still works, the next save says so, keeps the
# damaged file aside and starts afresh.
for bad in 'garbage' \
    'steerlab-progress 0' \
    'steerlab-progress 1\nlesson scratch 3 1 yesterday' \
    'steerlab-progress 2\nlesson scratch 3 1\nstep scratch 1 done + -5' \
    'steerlab-progress 2\nlesson scratch 3 1\nstep scratch 1 done + 1234567890123' \
    'steerlab-progress 1\nlesson scratch 3 9' \
    'steerlab-progress 1\nstep scratch 1 done +' \
    'steerlab-progress 1\nlesson scratch 3 1\nstep scratch 1 finished +' \
    'steerlab-progress 1\nlesson scratch 3 1\nstep scratch 1 done +x' \
    'steerlab-progress 1\nlesson scratch 3 1\nlesson scratch 3 1' \
    'steerlab-progress 1\nlesson ../x 3 1' \
    'steerlab-progress 1\nlesson scratch 3 1 1797000000 extra'; do
	rm -f "$P" "$P.bad"
	printf "$bad\n" >"$P"
	cp "$P" "$T/damaged"
	what=$(printf '%s' "$bad" | sed 's/\\n/ | /g')
	run $L --list-lessons
	r1=$rc
	run $L -c 'lesson scratch'
	if [ "$r1" -eq 0 ] && [ "$rc" -eq 1 ] && has "progress: $P:" &&
	    has "starting afresh" && cmp -s "$P.bad" "$T/damaged" &&
	    grep -qx 'step scratch 1 done +- [0-9]*' "$P"; then
		ok 0 "a damaged progress file is survived: $what"
	else
		ok 1 "a damaged progress file is survived: $what"
		diag "rc=$r1/$rc" "$out" "$(cat "$P")"
	fi
done

# A progress file that is a link is not written through.
rm -f "$P" "$P.bad"
echo precious >"$T/target"
ln -s "$T/target" "$P"
run $L -c 'lesson scratch'
has "--- scratch, step 1 of 3" && has "progress: not saved" &&
    [ "$(cat "$T/target")" = precious ] && [ -L "$P" ]
ok $? "a progress file that is a symbolic link is refused, the lesson goes on"
rm -f "$P"

# Restricted mode keeps the student's progress in the state directory;
# strict restricted mode keeps it in memory only.
rm -rf "$XDG_STATE_HOME/steerlab"
run --restricted $L -c 'lesson scratch; lesson next; lesson stop; lesson'
[ -f "$XDG_STATE_HOME/steerlab/progress" ] && has "[1/3 steps done"
ok $? "restricted mode writes the progress"
run --restricted $L --list-lessons
[ "$rc" -eq 0 ] && has "[1/3 steps done"
ok $? "restricted mode reads the progress"
rm -rf "$XDG_STATE_HOME/steerlab"
run --restricted=strict $L -c 'lesson scratch; lesson next; lesson stop; lesson'
[ ! -e "$XDG_STATE_HOME/steerlab" ] && has "[1/3 steps done"
ok $? "strict restricted mode writes no progress, but the session shows it"
"$STEERLAB" $L -c 'lesson scratch' </dev/null >/dev/null 2>&1
run $L --list-lessons
r1=$rc
has "steps done"
r2=$?
STEERLAB_RESTRICTED=strict; export STEERLAB_RESTRICTED
run $L --list-lessons
unset STEERLAB_RESTRICTED
[ "$r1" -eq 0 ] && [ "$r2" -eq 0 ] && [ "$rc" -eq 0 ] && ! has "steps done"
ok $? "strict restricted mode reads no progress"

# Sessions of one student at once lose no step: 13 lessons of 6 steps
# each, checked by 13 runs at the same time, are all recorded in full.
rm -rf "$XDG_STATE_HOME/steerlab"
mkdir -p "$T/many"
i=1
while [ $i -le 13 ]; do
	{
		echo "title: concurrent $i"
		for j in 1 2 3 4 5; do
			printf '== S%s\n> set u %s\nexpect: u == %s within 0.01\n---\n' \
			    "$j" "$((10 + j))" "$((10 + j))"
		done
		printf '== S6\nexpect: u == 15 within 0.01\n'
	} >"$T/many/c$i.lesson"
	i=$((i + 1))
done
pids=
i=1
while [ $i -le 13 ]; do
	"$STEERLAB" --lesson-dir "$T/many" --lesson "c$i" --check \
	    </dev/null >/dev/null 2>&1 &
	pids="$pids $!"
	i=$((i + 1))
done
for p in $pids; do wait "$p"; done
run --lesson-dir "$T/many" --list-lessons
n=$(printf '%s\n' "$out" | grep -c '^c[0-9]* .* 6/6 steps done')
check "13 concurrent --check runs: every lesson recorded in full ($n/13)" \
    [ "$n" -eq 13 ]
check "the lock file is private" \
    [ "$(stat -c %a "$XDG_STATE_HOME/steerlab/progress.lock" 2>/dev/null)" = 600 ]

# A crafted progress file of many lessons is refused quickly, in bounded
# memory, with a message, and set aside.
rm -rf "$XDG_STATE_HOME/steerlab"
mkdir -p "$XDG_STATE_HOME/steerlab"
awk 'BEGIN { print "steerlab-progress 1"
    for (i = 0; i < 13000; i++) printf "lesson l%d 1 1\n", i }' >"$P"
start=$(date +%s)
run $L -c 'lesson scratch'
took=$(($(date +%s) - start))
check "a progress file of 13000 lessons: refused with a message" \
    has "more lessons than the 200 kept"
check "... and set aside as progress.bad, the lesson going on" sh -c \
    '[ -f "$1.bad" ] && grep -q "step 1 of 3" "$2"' sh "$P" "$T/out"
check "... within a few seconds ($took s)" [ "$took" -le 5 ]
awk 'BEGIN { print "steerlab-progress 1"
    for (i = 0; i < 100; i++) printf "lesson l%d 1000 1\n", i }' >"$P"
run $L -c 'lesson scratch'
check "a progress file of 100 000 steps in all is refused" \
    has "more steps in all than the 20000 kept"

# A question solved before any answer is kept with 0 tries, and read
# back: the file is not set aside as damaged.
rm -rf "$XDG_STATE_HOME/steerlab"
cat >"$D/solved.lesson" <<'LESSON'
title: a question solved at once
== One
ask: q: What is two and two?
answer: 4 within 0.1
LESSON
run $L -c 'lesson solved; lesson solve'
grep -q '^answer solved 1 q ask 0 solved 4$' "$P"
check "a question solved before any answer is written with 0 tries" [ $? -eq 0 ]
run $L --list-lessons
check "... and read back, the file kept" sh -c \
    '[ ! -f "$1.bad" ] && printf "%s\n" "$2" | grep -q "0/1 questions right"' \
    sh "$P" "$out"

# Another session of the same user holds the progress lock: wait a few
# seconds, saying so, then go on without saving; a hang-up during the
# wait ends the program, its session saved, as between commands.
rm -rf "$XDG_STATE_HOME/steerlab"
mkdir -m 700 -p "$XDG_STATE_HOME/steerlab"
(exec 9>"$P.lock" && flock 9 && exec sleep 60) &
holder=$!
deadline=$(($(date +%s) + 10))
while flock -n "$P.lock" true && [ "$(date +%s)" -lt "$deadline" ]; do
	sleep 0.1
done
start=$(date +%s)
run --lesson-dir "$LESSONDIR" -c 'lesson 00; lesson next'
took=$(($(date +%s) - start))
[ "$rc" -eq 0 ] && has 'progress: waiting for another steerlab of yours' &&
    has 'not saved: another steerlab of yours held the progress file for 5 s' &&
    has 'step 2 of' && [ "$took" -le 15 ]
ok $? "a held progress lock: waited for with a message, then given up ($took s)"
rm -f "$T/hup.out"
$HUPDFL "$STEERLAB" --lesson-dir "$LESSONDIR" -c 'lesson 00; lesson next' \
    >"$T/hup.out" 2>"$T/hup.err" &
pid=$!
deadline=$(($(date +%s) + 10))
while ! grep -q 'waiting for another steerlab' "$T/hup.out" 2>/dev/null &&
    [ "$(date +%s)" -lt "$deadline" ]; do
	sleep 0.1
done
kill -HUP "$pid" 2>/dev/null
reap "$pid"
hrc=$reaped
[ "$hrc" -eq 129 ] && grep -q 'waiting for another steerlab' "$T/hup.out" &&
    grep -q 'hang-up: session saved' "$T/hup.err" &&
    [ -f "$XDG_STATE_HOME/steerlab/resume.state" ]
ok $? "a hang-up while waiting for the lock ends the program, the session saved (status $hrc)"
kill "$holder" 2>/dev/null
reap "$holder"

# A full disk: the progress cannot be written.  A batch run and the REPL
# both say so on stderr and exit 1 (a small file system of its own, which
# needs root).
if [ "$(id -u)" -eq 0 ] && mkdir "$T/full" &&
    mount -t tmpfs -o size=64k,nr_inodes=64 tmpfs "$T/full" 2>/dev/null; then
	trap 'umount "$T/full" 2>/dev/null; rm -rf "$T"' EXIT
	mkdir -m 700 -p "$T/full/state/steerlab"
	dd if=/dev/zero of="$T/full/fill" bs=4k 2>/dev/null
	XDG_STATE_HOME=$T/full/state run --lesson-dir "$LESSONDIR" \
	    -c 'lesson 00; lesson next'
	[ "$rc" -eq 1 ] && has_err 'progress: not saved:' &&
	    has_err 'No space left on device'
	ok $? "a full disk: a batch run says the progress was not saved, exit 1"
	printf 'lesson 00\nlesson next\nquit\n' | XDG_STATE_HOME=$T/full/state \
	    "$STEERLAB" --repl --lesson-dir "$LESSONDIR" >"$T/out" 2>"$T/err"
	rc=$?
	err=$(cat "$T/err")
	[ "$rc" -eq 1 ] && has_err 'progress: not saved:' &&
	    has_err 'No space left on device'
	ok $? "a full disk: so does the REPL"
	umount "$T/full"
else
	echo "ok $((TAP_N + 1)) - a full disk # SKIP needs root and a tmpfs"
	echo "ok $((TAP_N + 2)) - a full disk, the REPL # SKIP needs root and a tmpfs"
	TAP_N=$((TAP_N + 2))
fi

tap_done
