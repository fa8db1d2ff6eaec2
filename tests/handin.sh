#!/bin/sh
# handin.sh -- the hand-in box and the instructor's view: handin writes a
# new file only into a safe box and refuses everything else with the
# reason; steerlab --class reads only regular files whose record names
# their owner.  As root, two unprivileged users each finish lesson 00 and
# hand it in under --restricted, cannot read each other's file, and a
# link one plants under the other's next name is refused.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1
me=$(id -un)

# play: the input that finishes lesson 00 and hands it in, answering its
# question and giving its prediction.
play='lesson 00
lesson next
lesson next
answer 145.5
answer 150
lesson next
lesson solve
lesson next
handin 00'
# Lesson 00's steps and checks, as the lesson has them: n00 steps, c00
# expect: lines (the checks a hand-in counts), q00 = "1/1", its one
# question right at the first try.
n00=$(XDG_STATE_HOME=$T/count "$STEERLAB" --lesson-dir "$LESSONDIR" \
    --lesson 00 --check </dev/null |
    sed -n 's/^00-lessons: \([0-9][0-9]*\) steps,.*/\1/p')
c00=$(grep -c '^expect' "$LESSONDIR/00-lessons.lesson")
q00=1/$(grep -c '^ask:' "$LESSONDIR/00-lessons.lesson")
[ "${n00:-0}" -ge 2 ] && [ "$c00" -ge 1 ] && [ "$q00" = 1/1 ]
ok $? "setup: lesson 00 has $n00 steps, $c00 checks and one question"
d00=$(printf '%*s' "$n00" '' | tr ' ' d)

# stamps N: the UTC stamps of this second and the N after it.
stamps() {
	now=$(date -u +%s)
	i=0
	while [ "$i" -le "$1" ]; do
		date -u -d "@$((now + i))" +%Y%m%d-%H%M%S
		i=$((i + 1))
	done
}

# refused NAME DIR TEXT: handin into DIR fails with TEXT, writes nothing.
refused() {
	before=$(ls -A "$2" 2>/dev/null | sort)
	runin "$play" --lesson-dir "$LESSONDIR" --handin-dir "$2"
	after=$(ls -A "$2" 2>/dev/null | sort)
	if [ "$rc" -eq 1 ] && has_err "$3" && [ "$before" = "$after" ]; then
		ok 0 "$1"
	else
		ok 1 "$1"
		diag "rc=$rc" "stderr: $err" "before: $before" "after: $after"
	fi
}

# ------------------------------------------------------ refusals, any user
run -c 'handin'
[ "$rc" -eq 1 ] && has_err 'no hand-in box: the administrator names one' &&
    has_err 'STEERLAB_HANDIN=DIR or --handin-dir DIR'
ok $? 'no box: refused, saying how one is named'
refused 'a missing box is refused' "$T/nobox" 'does not exist'
: >"$T/plain"
refused 'a box that is a file is refused' "$T/plain" 'is not a directory'
mkdir -m 1733 "$T/real"
ln -s "$T/real" "$T/link"
refused 'a box that is a symbolic link is refused' "$T/link" \
    'is a symbolic link'
mkdir "$T/open"
chmod 0777 "$T/open"
refused 'a box writable by others without the sticky bit is refused' \
    "$T/open" 'writable by others without the sticky bit'
chmod 0770 "$T/open"
refused 'a box writable by its group without the sticky bit is refused' \
    "$T/open" 'writable by its group without the sticky bit'
mkdir -m 1733 "$T/mine"
refused 'a box of your own is refused, naming the fix' "$T/mine" \
    'belongs to you: its owner can read and remove every hand-in, so it must belong to the instructor or to root'

# Every box a hand-in goes into belongs to someone else: only root can
# make one here.
if [ "$(id -u)" -ne 0 ]; then
	echo "ok $((TAP_N + 1)) - hand-ins and the class view # SKIP a box of another user needs root"
	TAP_N=$((TAP_N + 1))
	tap_done
	exit
fi
# otherbox DIR MODE: DIR, a box of MODE that belongs to nobody.
otherbox() {
	mkdir "$1" && chown nobody:"$(id -g nobody)" "$1" && chmod "$2" "$1"
}
mkdir -m 1733 "$T/ours"
chown nobody:"$(id -g)" "$T/ours"
refused 'a box of one of your groups is refused, naming the fix' "$T/ours" \
    "belongs to group $(id -gn), one of yours: every member could read the hand-ins given to it; give the box a group of instructors that no student is in (chgrp staff"

box=$T/box
otherbox "$box" 1733
# One play of the lesson (the refused hand-ins above played it too, and a
# lesson played again adds its tries to the record).
rm -f "$XDG_STATE_HOME/steerlab/progress"
runin "$play" --lesson-dir "$LESSONDIR" --handin-dir "$box"
f=$(ls "$box")
[ "$rc" -eq 0 ] && has "handed in as $f" &&
    printf '%s\n' "$f" | grep -qE "^$me-00-lessons-[0-9]{8}-[0-9]{6}-[0-9a-f]{32}\.md\$"
ok $? 'handin 00 writes USER-LESSON-YYYYMMDD-HHMMSS-RANDOM.md, 128 random bits'
[ "$(stat -c %a "$box/$f")" = 600 ]
ok $? 'in a box without set-group-ID the file is mode 0600'
grep -q '^# Lab report' "$box/$f" && grep -q '^```steerlab-handin$' "$box/$f" &&
    grep -q "^user $me\$" "$box/$f" && grep -q "^step 00-lessons $n00 done" "$box/$f" &&
    grep -q '^answer 00-lessons 3 R0 ask 1 right 145.5$' "$box/$f" &&
    grep -q '^answer 00-lessons 3 R2 predict 1 given 150 ' "$box/$f" &&
    grep -q '^steerlab-progress 4$' "$box/$f" &&
    grep -qE '^content 00-lessons [0-9a-f]{16}$' "$box/$f" &&
    grep -q '^typed 00-lessons 3 R0 145.5 m$' "$box/$f" &&
    grep -qE "^lesson 00-lessons $n00 $n00 [0-9]+\$" "$box/$f" &&
    [ "$(grep -cE "^step 00-lessons [0-9]+ done [.+-]+ [0-9]+\$" "$box/$f")" -eq "$n00" ]
ok $? 'the file holds the report and the record, with the user, steps, times and answers'
tick
STEERLAB_HANDIN=$box runin "$play" --restricted --lesson-dir "$LESSONDIR"
[ "$rc" -eq 0 ] && [ "$(ls "$box" | wc -l)" -eq 2 ] && has 'handed in as'
ok $? 'STEERLAB_HANDIN names the box; restricted mode hands in'
runin "save $T/saved.state" --restricted --handin-dir "$box"
[ "$rc" -eq 1 ] && has_err 'restricted mode' && [ ! -e "$T/saved.state" ]
ok $? 'restricted mode still refuses other writes'

# Files planted under each of the next names as they were before the
# random part: the hand-in goes on under a name of its own.
for s in $(stamps 8); do
	echo planted >"$box/$me-00-lessons-$s.md"
	echo planted >"$box/$me-00-lessons-$s-00000000000000000000000000000000.md"
done
runin "$play" --lesson-dir "$LESSONDIR" --handin-dir "$box"
g=$(printf '%s\n' "$out" | sed -n 's/^handed in as \([^ ]*\) in .*/\1/p')
[ "$rc" -eq 0 ] && [ -n "$g" ] && [ "$g" != "$f" ] &&
    grep -q '^```steerlab-handin$' "$box/$g" &&
    [ "$(grep -l planted "$box"/* | wc -l)" -eq 18 ]
ok $? 'files planted under the names to come block no hand-in'
rm -f "$box/$g"
run --handin-dir "$box" -c 'handin 99'
[ "$rc" -eq 1 ] && has_err 'lesson "99" has not been played'
ok $? 'handin of a lesson not played is refused'

# --------------------------------------------------- the view, any user
for s in $(stamps 8); do
	rm -f "$box/$me-00-lessons-$s.md"
done
cls=$T/class
mkdir "$cls"
cp "$box/$f" "$cls/"
ln -s "$box/$f" "$cls/link.md"
head -c 1100000 /dev/zero | tr '\0' x >"$cls/big.md"
echo 'just some notes' >"$cls/notes.md"
sed "s/^user $me\$/user someone-else/" "$box/$f" >"$cls/forged.md"
mkfifo "$cls/fifo"
cp "$box/$f" "$cls/other.md"
ln "$cls/other.md" "$cls/hard.md"
run --class "$cls"
[ "$rc" -eq 0 ] && has '1 student, 1 file read, 7 skipped' &&
    printf '%s\n' "$out" | grep -qE "^$me +$n00/$n00 $c00/$c00 $q00 [0-9]+ (s|min) +[0-9-]+ [0-9:]+ \\(1 file\\)\$"
ok $? '--class: one row with steps done, checks passed and the time taken'
has 'link.md: a symbolic link, not followed' &&
    has 'big.md: too large' && has 'notes.md: no hand-in record' &&
    has "forged.md: the record names user someone-else, but the file belongs to $me" &&
    has 'fifo: not a regular file' &&
    has 'hard.md: has 2 names (hard links)' && has 'other.md: has 2 names'
ok $? '--class: links, large, malformed, forged and special files skipped'
run --class "$cls" --csv
[ "$rc" -eq 0 ] && printf '%s\n' "$out" | sed -n 1p |
    grep -qx 'student,last_handin,files,00-lessons steps done,00-lessons steps,00-lessons checks passed,00-lessons checks,00-lessons right at first try,00-lessons questions,00-lessons predictions,00-lessons minutes' &&
    printf '%s\n' "$out" | sed -n 2p | grep -qE "^$me,[0-9: -]+,1,$n00,$n00,$c00,$c00,1,1,1,[0-9]+\\.[0-9]\$" &&
    has_err 'skipped link.md'
ok $? '--csv: a header and a row per student; skips on stderr'
run --class "$cls" --lesson 00-lessons
[ "$rc" -eq 0 ] && has 'lesson 00-lessons: handed in by 1 student' &&
    printf '%s\n' "$out" | grep -qE "^$me +$n00 of $n00 +$c00 of $c00 +$n00 .* $d00\$" &&
    printf '%s\n' "$out" | grep -qE '^2 +1 +0 +0 +0 +[0-9]+ (s|min)  1 of 1' &&
    printf '%s\n' "$out" | grep -qE '^R0 +3 +1 +1 +0 +0 +0 +0$' &&
    printf '%s\n' "$out" | grep -qE '^R2 +3 +1 +150 m +150 m +150 m +146\.6 m +1$'
ok $? '--lesson: each student, each step, the question and the prediction (in m, as asked)'
full=$out
run --class "$cls" --lesson 0
[ "$rc" -eq 0 ] && [ "$out" = "$full" ] &&
    run --class "$cls" --lesson lessons && [ "$rc" -eq 0 ] && [ "$out" = "$full" ]
ok $? '--lesson takes a lesson by number or by part of its name, as --lesson does'
run --class "$cls" --lesson 07
[ "$rc" -eq 1 ] && has_err 'no hand-in holds lesson 07'
ok $? '--lesson of a lesson no one handed in'

# ----------------------------------------- hostile names, any user
# Files a student names to reach the instructor's terminal: OSC 52 (the
# clipboard), OSC 0 (the title), ED (clear), a C1 CSI, a bidi override
# and a newline that forges a row.  Every mode shows them escaped, one
# skipped entry a line.
hos=$T/hostile
mkdir "$hos"
cp "$box/$f" "$hos/"
for n in '\033]52;c;cHduZWQ=\007' '\033]0;TITLE\007' '\033[2J' \
    '\302\23331m' '\342\200\256dm.md' 'x\nrt-stu2  5of5 PASS\ny' '\177z'; do
	: >"$hos/$(printf "$n")"
done
# raw: does the output hold a control byte, C1 (UTF-8), RLO, or a forged row?
raw() {
	printf '%s\n' "$1" | LC_ALL=C grep -q "$(printf '[\001-\010\013-\037\177]')" ||
	    printf '%s\n' "$1" | grep -q "$(printf '\302\233\|\342\200\256')" ||
	    printf '%s\n' "$1" | grep -q '^rt-stu2'
}
# shown: the escapes of each name are in the output.
shown() {
	printf '%s\n' "$1" | grep -qF '\x1b]52;c;cHduZWQ=\x07' &&
	    printf '%s\n' "$1" | grep -qF '\x1b]0;TITLE\x07' &&
	    printf '%s\n' "$1" | grep -qF '\x1b[2J' &&
	    printf '%s\n' "$1" | grep -qF '\xc2\x9b31m' &&
	    printf '%s\n' "$1" | grep -qF '\u202edm.md' &&
	    printf '%s\n' "$1" | grep -qF 'x\nrt-stu2  5of5 PASS\ny' &&
	    printf '%s\n' "$1" | grep -qF '\x7fz'
}
LC_ALL=C.UTF-8 run --class "$hos"
! raw "$out" && shown "$out" && has '1 student, 1 file read, 7 skipped'
ok $? '--class: names of skipped files escaped, one a line'
LC_ALL=C.UTF-8 run --class "$hos" --lesson 00
! raw "$out" && shown "$out"
ok $? '--class --lesson: the same'
LC_ALL=C.UTF-8 run --class "$hos" --csv
! raw "$err" && shown "$err" && [ "$(printf '%s\n' "$err" | wc -l)" -eq 7 ]
ok $? '--csv: its stderr the same, one line a file'
LC_ALL=C run --class "$hos"
! raw "$out" && has '\xe2\x80\xaedm.md'
ok $? '--class in the C locale escapes every byte beyond ASCII'

# ------------------------------------------------ times, with a break
# A lesson of five steps: its first three were done yesterday, 2 min
# apart then 8, and the student goes on today.  The step done after the
# night counts 30 min; the last one, done at once, about none.
mkdir "$T/lessons"
{
	echo 'title: five steps to time'
	for i in 1 2 3 4 5; do
		printf '== Step %s\nStep %s of five.\n> set u %s\n---\n' \
		    "$i" "$i" "$((10 + i))"
	done
} | sed '$d' >"$T/lessons/timed.lesson"
t0=$(($(date +%s) - 86400))
XDG_STATE_HOME=$T/tstate
mkdir -p "$XDG_STATE_HOME/steerlab"
printf 'steerlab-progress 2\nlesson timed 5 3 %s\nstep timed 1 done . %s\nstep timed 2 done . %s\nstep timed 3 done . %s\n' \
    "$t0" "$t0" "$((t0 + 120))" "$((t0 + 600))" >"$XDG_STATE_HOME/steerlab/progress"
tbox=$T/tbox
otherbox "$tbox" 1733
run --lesson-dir "$T/lessons" --handin-dir "$tbox" \
    -c 'lesson timed; lesson next; lesson next; lesson next; lesson next; handin timed'
XDG_STATE_HOME=$T/state
tf=$(ls "$tbox")
[ "$rc" -eq 0 ] && grep -qx "lesson timed 5 5 $t0" "$tbox/$tf" &&
    grep -qx "step timed 3 done . $((t0 + 600))" "$tbox/$tf" &&
    [ "$(sed -n 's/^step timed 4 done \. //p' "$tbox/$tf")" -ge $((t0 + 86400)) ]
ok $? 'times: the record keeps yesterday'"'"'s start and steps, and today'"'"'s'
grep -q '^| timed | 5 of 5 | 0 | 0 | 0 | 40 min | 1 done, ' "$tbox/$tf"
ok $? 'times: the report in the hand-in gives the lesson'"'"'s 40 min'
run --lesson-dir "$T/lessons" --class "$tbox"
printf '%s\n' "$out" | grep -qE "^$me +5/5 0/0 40 min +[0-9-]+ " &&
    has '(each step counted at most 30 min)'
ok $? '--class: the lesson took 40 min, the night counted as 30 min'
run --lesson-dir "$T/lessons" --class "$tbox" --csv
printf '%s\n' "$out" | sed -n 2p | grep -qE "^$me,.*,5,5,0,0,0,0,0,40\\.0\$"
ok $? '--csv: the lesson'"'"'s minutes'
run --lesson-dir "$T/lessons" --class "$tbox" --lesson timed
has 'handed in by 1 student, median time 40 min' &&
    printf '%s\n' "$out" | grep -qE "^$me +5 of 5 +0 of 0 +5 +40 min\\* " &&
    has '* a step took 30 min or more (a break, or it held them up): counted as 30 min' &&
    printf '%s\n' "$out" | grep -qE '^1 +1 +0 +0 +0 +0 s  0 of 0$' &&
    printf '%s\n' "$out" | grep -qE '^2 +1 +0 +0 +0 +2 min  0 of 0$' &&
    printf '%s\n' "$out" | grep -qE '^3 +1 +0 +0 +0 +8 min  0 of 0$' &&
    printf '%s\n' "$out" | grep -qE '^4 +1 +0 +0 +0 +30 min  0 of 0  <- longest$' &&
    printf '%s\n' "$out" | grep -qE '^5 +1 +0 +0 +0 +[01] s  0 of 0$'
ok $? '--lesson: the student'"'"'s minutes, each step'"'"'s time, the longest marked'

# A hand-in from before times were kept (progress format 1) shows "-".
obox=$T/obox
mkdir "$obox"
sed -e 's/^steerlab-progress 2$/steerlab-progress 1/' \
    -e 's/^\(lesson timed 5 5\) [0-9]*$/\1/' \
    -e 's/^\(step timed [0-9] done \.\) [0-9]*$/\1/' "$tbox/$tf" >"$obox/$tf"
run --lesson-dir "$T/lessons" --class "$obox"
[ "$rc" -eq 0 ] && printf '%s\n' "$out" | grep -qE "^$me +5/5 0/0 - +[0-9-]+ "
ok $? '--class: an old hand-in without times shows -'
run --lesson-dir "$T/lessons" --class "$obox" --csv
printf '%s\n' "$out" | sed -n 2p | grep -qE "^$me,.*,5,5,0,0,0,0,0,\$"
ok $? '--csv: ... and no minutes'
run --lesson-dir "$T/lessons" --class "$obox" --lesson timed
has 'median time -' && printf '%s\n' "$out" | grep -qE "^$me +5 of 5 +0 of 0 +5 +- " &&
    printf '%s\n' "$out" | grep -qE '^4 +1 +0 +0 +0 +-  0 of 0$' &&
    has 'no step times: these hand-ins were made before steerlab kept them'
ok $? '--lesson: ... and no step times'

run --class "$T/nobox"
[ "$rc" -eq 1 ] && has_err "$T/nobox"
ok $? '--class of a missing directory'
run --csv
[ "$rc" -eq 2 ] && has_err '--csv, --watch and --grade need --class DIR'
ok $? '--csv without --class is a usage error'
run --class "$cls" -c 'show u'
[ "$rc" -eq 2 ]
ok $? '--class with -c is a usage error'
printf 'lesson 00\nlesson next\nhandin 00\n' >"$T/someone.rec"
before=$(ls -A "$box" | sort)
run --replay "$T/someone.rec" --lesson-dir "$LESSONDIR" --handin-dir "$box"
[ "$rc" -eq 1 ] && has_err 'handin: refused: replay writes no files' &&
    [ "$(ls -A "$box" | sort)" = "$before" ]
ok $? 'a replayed transcript hands nothing in'
STEERLAB_RESTRICTED=strict runin "$play" --lesson-dir "$LESSONDIR" \
    --handin-dir "$box"
[ "$rc" -eq 1 ] && has_err 'restricted mode (strict)' &&
    [ "$(ls -A "$box" | sort)" = "$before" ]
ok $? 'strict restricted mode hands nothing in'
run -c 'help handin'
[ "$rc" -eq 0 ] && has 'handin [LESSON]'
ok $? 'help handin'

# ------------------------------------------- two students on one server
if ! system_root || ! command -v useradd >/dev/null 2>&1 ||
    ! command -v setpriv >/dev/null 2>&1; then
	echo "ok $((TAP_N + 1)) - two students # SKIP needs root (not in a package build), useradd, setpriv"
	TAP_N=$((TAP_N + 1))
	tap_done
	exit
fi

ua=slh$$a
ub=slh$$b
staff=slh$$g
ut=slh$$t
spg=slh$$s
U=$(mktemp -d /tmp/steerlab-handin.XXXXXX)
chmod 755 "$U"
cleanup() {
	userdel "$ua" 2>/dev/null
	userdel "$ub" 2>/dev/null
	userdel "$ut" 2>/dev/null
	groupdel "$staff" 2>/dev/null
	groupdel "$spg" 2>/dev/null
	[ -n "$SPOOLTEST" ] && [ -d "$SPOOLTEST" ] && [ ! -L "$SPOOLTEST" ] &&
	    rm -rf "$SPOOLTEST"
	rm -rf "$U" "$T"
}
trap cleanup EXIT
groupadd "$staff" &&
    useradd -N -M -d "$U/$ua" -s /bin/sh "$ua" &&
    useradd -N -M -d "$U/$ub" -s /bin/sh "$ub"
check 'setup: two users and a staff group' [ $? -eq 0 ]
for u in "$ua" "$ub"; do
	mkdir -p "$U/$u"
	chown "$u" "$U/$u"
	chmod 700 "$U/$u"
done
lab=$U/box
mkdir "$lab"
chgrp "$staff" "$lab"
chmod 3733 "$lab"
# The students' own copy of steerlab and the lessons: the build tree may
# be in a directory only root can enter (.ci/run's sanitizer build is).
mkdir "$U/bin"
cp "$STEERLAB" "$U/bin/steerlab"
cp -R "$LESSONDIR" "$U/lessons-00"
chmod -R a+rX "$U/bin" "$U/lessons-00"
SL=$U/bin/steerlab
LD0=$U/lessons-00

# as USER CMD...: run CMD as USER, with a clean environment of their own.
as() {
	u=$1
	shift
	setpriv --reuid="$u" --regid="$(id -g "$u")" --init-groups \
	    env -i PATH=/usr/bin:/bin HOME="$U/$u" LC_ALL=C.UTF-8 USER=root \
	    LOGNAME=root "$@"
}

for u in "$ua" "$ub"; do
	printf '%s\n' "$play" | as "$u" "$SL" --restricted \
	    --lesson-dir "$LD0" --handin-dir "$lab" >"$T/$u.out" 2>&1
	check "$u finishes lesson 00 and hands it in under --restricted" \
	    grep -q "handed in as $u-00-lessons-" "$T/$u.out"
done
fa=$(ls "$lab" | grep "^$ua-")
fb=$(ls "$lab" | grep "^$ub-")
[ "$(stat -c '%a %U %G' "$lab/$fa")" = "640 $ua $staff" ] &&
    [ "$(stat -c '%a %U %G' "$lab/$fb")" = "640 $ub $staff" ]
ok $? 'in a set-group-ID box the files are 0640, of the box group'
grep -q "^user $ua\$" "$lab/$fa"
ok $? 'the user comes from the password database, not USER or LOGNAME'
! as "$ub" cat "$lab/$fa" >/dev/null 2>&1 &&
    ! as "$ua" cat "$lab/$fb" >/dev/null 2>&1
ok $? 'neither student can read the other one'"'"'s hand-in'
! as "$ua" ls "$lab" >/dev/null 2>&1
ok $? 'a student cannot list the box'

# The other student plants links under a's next names, as they were
# before the random part.
echo 'my own file' >"$U/$ua/notes"
chown "$ua" "$U/$ua/notes"
tick
as "$ub" sh -c 'for s in $3; do ln -s "$1" "$2-$s.md"; done' sh \
    "$U/$ua/notes" "$lab/$ua-00-lessons" "$(stamps 30)"
nlinks=$(find "$lab" -type l | wc -l)
check 'setup: the other student planted links' [ "$nlinks" -ge 30 ]
printf '%s\n' "$play" | as "$ua" "$SL" --restricted \
    --lesson-dir "$LD0" --handin-dir "$lab" >"$T/a2.out" 2>&1
rc=$?
fa2=$(sed -n 's/^handed in as \([^ ]*\) in .*/\1/p' "$T/a2.out")
[ "$rc" -eq 0 ] && [ -n "$fa2" ] && [ -f "$lab/$fa2" ] &&
    [ ! -L "$lab/$fa2" ] && [ "$(cat "$U/$ua/notes")" = 'my own file' ] &&
    [ "$(ls "$lab" | grep -c "^$ua-")" -eq $((nlinks + 2)) ]
ok $? 'links planted under the names to come neither block nor are followed'
# So that the counts below are of one hand-in each.
rm -f "$lab/$fa2"

run --class "$lab"
[ "$rc" -eq 0 ] && has "2 students, 2 files read, $nlinks skipped" &&
    printf '%s\n' "$out" | grep -qE "^$ua +$n00/$n00 $c00/$c00 $q00 [0-9]+ (s|min) " &&
    printf '%s\n' "$out" | grep -qE "^$ub +$n00/$n00 $c00/$c00 $q00 [0-9]+ (s|min) " &&
    [ "$(printf '%s\n' "$out" | grep -c 'a symbolic link, not followed')" -eq "$nlinks" ]
ok $? '--class: both students with their counts, the links skipped'
run --class "$lab" --csv
[ "$(printf '%s\n' "$out" | grep -cE "^($ua|$ub),[0-9: -]+,1,$n00,$n00,$c00,$c00,1,1,1,[0-9.]+\$")" -eq 2 ]
ok $? '--csv: both rows'

# Questions and predictions: what each answered, and the class's spread.
mkdir "$U/lessons"
cat >"$U/lessons/qa.lesson" <<'EOF'
title: a prediction and a question
== Predict
predict: guess_k: What k will the zero-sideslip law give at 25 m/s?
example: 0.3
> law zs
compare: guess_k with k
---
== Ask
ask: kk: What is k now?
answer: k within 1%
EOF
chmod -R a+rX "$U/lessons"
tick
printf 'lesson qa\nanswer 0.5\nlesson next\nanswer 0.1\nanswer 0.2\nanswer 0.3861\nhandin qa\n' |
    as "$ua" "$SL" --restricted --lesson-dir "$U/lessons" \
    --handin-dir "$lab" >"$T/qa.out" 2>&1
printf 'lesson qa\nanswer 0.4\nlesson next\nanswer 0.3861\nhandin qa\n' |
    as "$ub" "$SL" --restricted --lesson-dir "$U/lessons" \
    --handin-dir "$lab" >>"$T/qa.out" 2>&1
check 'both students answer the questions of a lesson and hand it in' \
    [ "$(grep -c 'handed in as' "$T/qa.out")" -eq 2 ]
run --lesson-dir "$U/lessons" --class "$lab"
printf '%s\n' "$out" | grep -qE "^$ua +$n00/$n00 $c00/$c00 $q00 [0-9]+ (s|min) +2/2 0/0 0/1 " &&
    printf '%s\n' "$out" | grep -qE "^$ub +$n00/$n00 $c00/$c00 $q00 [0-9]+ (s|min) +2/2 0/0 1/1 "
ok $? '--class: questions right at the first try, of those answered'
run --lesson-dir "$U/lessons" --class "$lab" --lesson qa
printf '%s\n' "$out" | grep -qE '^kk +2 +2 +1 +0 +1 +0 +0$' &&
    printf '%s\n' "$out" | grep -qE '^guess_k +1 +2 +0\.4 +0\.45 +0\.5 +0\.3861 +1$'
ok $? '--lesson: each question by try, each prediction against the simulation'
run --lesson-dir "$U/lessons" --class "$lab" --csv
printf '%s\n' "$out" | grep -qE "^$ub,.*,2,2,0,0,1,1,1,[0-9.]+\$"
ok $? '--csv: the questions and predictions of each lesson'

# A box of mode 1733 (no group): the file is 0600.
lab2=$U/box2
mkdir "$lab2"
chmod 1733 "$lab2"
printf '%s\n' "$play" | as "$ua" "$SL" --restricted \
    --lesson-dir "$LD0" --handin-dir "$lab2" >/dev/null 2>&1
[ "$(stat -c %a "$lab2"/* 2>/dev/null)" = 600 ]
ok $? 'in a 1733 box the file is 0600'

# A set-group-ID box of the students' own group (users): refused.
lab4=$U/box4
mkdir "$lab4"
chgrp "$(id -g "$ua")" "$lab4"
chmod 3733 "$lab4"
printf '%s\n' "$play" | as "$ua" "$SL" --restricted \
    --lesson-dir "$LD0" --handin-dir "$lab4" >"$T/a4.out" 2>&1
[ $? -eq 1 ] && grep -q "belongs to group $(id -gn "$ua"), one of yours" "$T/a4.out" &&
    [ -z "$(ls -A "$lab4")" ]
ok $? 'a box of the students'"'"' own group is refused, nothing written'

# Two students' times over a lesson of five steps: a took 2, 8, then 30
# (a night: counted 30) and 1 min over steps 2 to 5; b took 4, 20, 2 and
# 1 min.  Each hands in the progress below.
cp "$T/lessons/timed.lesson" "$U/lessons/"
chmod a+r "$U/lessons/timed.lesson"
t0=$(($(date +%s) - 2 * 86400))
t1=$((t0 + 3600))
printf 'steerlab-progress 2\nlesson timed 5 5 %s\n' "$t0" >"$T/pa"
for d in 0 120 600 87000 87060; do
	i=$(($(wc -l <"$T/pa") - 1))
	echo "step timed $i done . $((t0 + d))" >>"$T/pa"
done
printf 'steerlab-progress 2\nlesson timed 5 5 %s\n' "$t1" >"$T/pb"
for d in 0 240 1440 1560 1620; do
	i=$(($(wc -l <"$T/pb") - 1))
	echo "step timed $i done . $((t1 + d))" >>"$T/pb"
done
chmod a+r "$T/pa" "$T/pb"
lab3=$U/box3
mkdir "$lab3"
chgrp "$staff" "$lab3"
chmod 3733 "$lab3"
for u in "$ua" "$ub"; do
	p=$T/pa
	[ "$u" = "$ub" ] && p=$T/pb
	as "$u" sh -c 'cat >"$1"' sh "$U/$u/.local/state/steerlab/progress" <"$p"
	printf 'handin timed\n' | as "$u" "$SL" --restricted \
	    --lesson-dir "$U/lessons" --handin-dir "$lab3" >>"$T/times.out" 2>&1
done
fa3=$(ls "$lab3" | grep "^$ua-")
[ "$(grep -c 'handed in as' "$T/times.out")" -eq 2 ] &&
    grep -qx "step timed 4 done . $((t0 + 87000))" "$lab3/$fa3"
ok $? 'times: both students hand in their progress with its times'
run --lesson-dir "$U/lessons" --class "$lab3"
printf '%s\n' "$out" | grep -qE "^$ua +5/5 0/0 41 min +[0-9-]+ " &&
    printf '%s\n' "$out" | grep -qE "^$ub +5/5 0/0 27 min +[0-9-]+ "
ok $? '--class: each student'"'"'s minutes, a'"'"'s night counted 30 min'
run --lesson-dir "$U/lessons" --class "$lab3" --lesson timed
has 'lesson timed: handed in by 2 students, median time 34 min' &&
    printf '%s\n' "$out" | grep -qE "^$ua +5 of 5 +0 of 0 +5 +41 min\\* " &&
    printf '%s\n' "$out" | grep -qE "^$ub +5 of 5 +0 of 0 +5 +27 min +[0-9]" &&
    printf '%s\n' "$out" | grep -qE '^1 +2 +0 +0 +0 +0 s  0 of 0$' &&
    printf '%s\n' "$out" | grep -qE '^2 +2 +0 +0 +0 +3 min  0 of 0$' &&
    printf '%s\n' "$out" | grep -qE '^3 +2 +0 +0 +0 +14 min  0 of 0$' &&
    printf '%s\n' "$out" | grep -qE '^4 +2 +0 +0 +0 +16 min  0 of 0  <- longest$' &&
    printf '%s\n' "$out" | grep -qE '^5 +2 +0 +0 +0 +1 min  0 of 0$'
ok $? '--lesson: the median of each step, the step that held the class up marked'
run --lesson-dir "$U/lessons" --class "$lab3" --csv
printf '%s\n' "$out" | grep -qE "^$ua,.*,41\\.0\$" &&
    printf '%s\n' "$out" | grep -qE "^$ub,.*,27\\.0\$"
ok $? '--csv: each student'"'"'s minutes'

# ------------------------------------- the spool box and its helper
# The design of crontab's spool: a box of root and the helper's group,
# mode 1770, that students cannot search, and steerlab-handin, set-group-ID
# to that group, which writes the hand-in steerlab gives it on a pipe.
# steerlab runs it by the path fixed at build time: this build's test
# pair has them in $SPOOLTEST, set up here.
if [ -z "$SPOOLTEST" ] || [ ! -x "$STEERLAB_SPOOL" ] ||
    [ ! -x "$STEERLAB_SPOOL_HELPER" ]; then
	echo "ok $((TAP_N + 1)) - the spool box # SKIP no spool test build"
	TAP_N=$((TAP_N + 1))
	tap_done
	exit
fi
# An earlier run's, if it was root's and not a link.
if [ -e "$SPOOLTEST" ] && [ ! -L "$SPOOLTEST" ] &&
    [ "$(stat -c %u "$SPOOLTEST")" = 0 ]; then
	rm -rf "$SPOOLTEST"
fi
mkdir -m 755 "$SPOOLTEST" && groupadd "$spg" &&
    useradd -N -M -d "$U/$ut" -s /bin/sh -G "$spg" "$ut"
check 'setup: the spool directory, its group and an instructor in it' [ $? -eq 0 ]
spool=$SPOOLTEST/box
mkdir "$spool"
chgrp "$spg" "$spool"
chmod 1770 "$spool"
cp "$STEERLAB_SPOOL" "$U/bin/steerlab-spool"
chmod a+rx "$U/bin/steerlab-spool"
SLS=$U/bin/steerlab-spool

# Without the helper where it was built to be: refused, saying so.
printf '%s\n' "$play" | as "$ua" "$SLS" --restricted --lesson-dir "$LD0" \
    --handin-dir "$spool" >"$T/s0.out" 2>&1
[ $? -eq 1 ] && grep -qF "its helper $SPOOLTEST/steerlab-handin cannot be run" "$T/s0.out"
ok $? 'spool: a missing helper is named, with its path, and nothing handed in'

cp "$STEERLAB_SPOOL_HELPER" "$SPOOLTEST/steerlab-handin"
chgrp "$spg" "$SPOOLTEST/steerlab-handin"
chmod 2755 "$SPOOLTEST/steerlab-handin"
# A steerlab-handin early in PATH is never run.
mkdir "$U/path"
printf '#!/bin/sh\ntouch %s/ran\n' "$U/path" >"$U/path/steerlab-handin"
chmod 755 "$U/path" "$U/path/steerlab-handin"
for u in "$ua" "$ub"; do
	printf '%s\n' "$play" | as "$u" env PATH="$U/path:/usr/bin:/bin" \
	    "$SLS" --restricted --lesson-dir "$LD0" --handin-dir "$spool" \
	    >"$T/s-$u.out" 2>&1
	check "spool: $u hands lesson 00 in through the helper" \
	    grep -qE "^handed in as $u-00-lessons-[0-9]{8}-[0-9]{6}-[0-9a-f]{32}\.md" "$T/s-$u.out"
done
[ ! -e "$U/path/ran" ]
ok $? 'spool: steerlab runs the helper by its built-in path, not from PATH'
sa=$(ls "$spool" | grep "^$ua-")
sb=$(ls "$spool" | grep "^$ub-")
[ "$(stat -c '%a %U %G' "$spool/$sa")" = "640 $ua $spg" ] &&
    [ "$(stat -c '%a %U %G' "$spool/$sb")" = "640 $ub $spg" ] &&
    grep -q "^user $ua\$" "$spool/$sa" && grep -q '^# Lab report' "$spool/$sa"
ok $? 'spool: each file is the student'"'"'s, of the helper'"'"'s group, mode 0640'
sum0=$(cd "$spool" && sha256sum "$sa" "$sb")
# Each student tries everything on their own hand-in and the other's.
for f in "$sa" "$sb"; do
	for try in 'cat "$1"' 'stat "$1"' 'ls -l "$1"' 'echo x >>"$1"' \
	    ': >"$1"' 'touch -d 2000-01-01 "$1"' 'chmod 666 "$1"' \
	    'mv "$1" "$1.x"' 'ln "$1" "$HOME/x"' 'rm -f "$1" && ! [ -e "$1" ]' \
	    'ls "$(dirname "$1")"' 'cd "$(dirname "$1")"'; do
		if as "$ua" sh -c "$try" sh "$spool/$f" >/dev/null 2>&1; then
			ok 1 "spool: $ua cannot: $try on $f"
			continue 2
		fi
	done
	ok 0 "spool: a student can neither read, stat, change, rename, link, remove nor list, own hand-in or another's ($f)"
done
[ "$(cd "$spool" && sha256sum "$sa" "$sb")" = "$sum0" ] &&
    [ "$(ls "$spool" | wc -l)" -eq 2 ]
ok $? 'spool: both hand-ins are as they were handed in'
as "$ut" "$SL" --class "$spool" >"$T/sclass.out" 2>&1
grep -q '2 students, 2 files read, 0 skipped' "$T/sclass.out" &&
    grep -qE "^$ua +$n00/$n00 $c00/$c00 $q00 " "$T/sclass.out"
ok $? 'spool: the instructor, in the group, reads the box with --class'
! as "$ut" rm -f "$spool/$sa" 2>/dev/null && [ -f "$spool/$sa" ]
ok $? 'spool: the sticky bit keeps even the instructor from removing a hand-in'

# The helper's source: it drops the environment first, reads none of it
# and sets no locale.
! grep -nE '\b(getenv|secure_getenv|setlocale)\(' "$srcdir/tui/lab/steerlab-handin.c" \
    "$srcdir/tui/lab/handin-check.c" &&
    grep -q '^	environ = noenv;$' "$srcdir/tui/lab/steerlab-handin.c"
ok $? 'helper: no environment read, no locale set'

# The helper run by hand: it takes only what steerlab gives it.
H=$SPOOLTEST/steerlab-handin
hrun() {
	hu=$1
	shift
	as "$hu" "$H" "$@" >"$T/h.out" 2>&1
}
hrun "$ua" </dev/null
[ $? -eq 1 ] && grep -q 'usage: steerlab-handin LESSON' "$T/h.out"
ok $? 'helper: no argument, a usage message'
if command -v script >/dev/null 2>&1; then
	as "$ua" script -qec "$H 00-lessons" /dev/null </dev/null >"$T/h.out" 2>&1
	grep -q 'standard input is a terminal' "$T/h.out"
	ok $? 'helper: a terminal on standard input is refused'
fi
hrun "$ua" ../x <"$spool/$sa"
[ $? -eq 1 ] && grep -q 'not a plain name' "$T/h.out"
ok $? 'helper: a lesson name with a slash is refused'
hrun "$ua" 00-lessons <"$T/$ua.out"
[ $? -eq 1 ] && grep -q 'not a hand-in of this user and this lesson' "$T/h.out"
ok $? 'helper: input that is not a hand-in is refused'
cat "$spool/$sb" >"$T/other.md"
chmod a+r "$T/other.md"
hrun "$ua" 00-lessons <"$T/other.md"
[ $? -eq 1 ] && grep -q 'not a hand-in of this user and this lesson' "$T/h.out"
ok $? 'helper: a hand-in that names another user is refused'
{ cat "$spool/$sa"; head -c 1048576 /dev/zero | tr '\0' x; } >"$T/big.md"
chmod a+r "$T/big.md"
hrun "$ua" 00-lessons <"$T/big.md"
[ $? -eq 1 ] && grep -q 'the hand-in is over 1048576 bytes' "$T/h.out"
ok $? 'helper: more than the size limit is refused'
hrun "$ut" 00-lessons <"$spool/$sa"
[ $? -eq 1 ] && grep -q "you are in the spool box's group" "$T/h.out"
ok $? 'helper: a member of the box'"'"'s group hands nothing in'
[ "$(ls "$spool" | wc -l)" -eq 2 ]
ok $? 'helper: nothing written by any of these'
chmod 1777 "$spool"
printf '%s\n' "$play" | as "$ua" "$SLS" --lesson-dir "$LD0" \
    --handin-dir "$spool" >"$T/s1.out" 2>&1
[ $? -eq 1 ] && grep -q 'must belong to root and to this helper.s group, mode 1770 or 1730 (it is 1777)' "$T/s1.out"
ok $? 'helper: a spool box others can reach is refused, naming the mode'
chmod 1770 "$spool"
chmod 0755 "$SPOOLTEST/steerlab-handin"
printf '%s\n' "$play" | as "$ua" "$SLS" --lesson-dir "$LD0" \
    --handin-dir "$spool" >"$T/s2.out" 2>&1
[ $? -eq 1 ] && grep -q 'not set-group-ID' "$T/s2.out" &&
    [ "$(ls "$spool" | wc -l)" -eq 2 ]
ok $? 'helper: not set-group-ID, it says how to make it so'

tap_done
