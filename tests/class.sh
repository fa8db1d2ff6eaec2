#!/bin/sh
# class.sh -- the class view against a hostile box: a hand-in whose inode
# changed after its record was written is flagged, and so is one whose
# SHA-256 is not the one the instructor's ledger holds from its first
# sight, or one removed since; records written in the future, lessons
# named with a leading '-' and lessons not in the lesson directories are
# refused or set aside; and what is read is bounded: 200 forged records of
# 0.8 MB stay under 32 MB, and --watch re-reads only what changed, at
# under 0.2 s of CPU a refresh.  Hand-ins go only into a box of someone
# else's, which only root can make here.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1
me=$(id -un)
if [ "$(id -u)" -ne 0 ]; then
	echo "1..0 # SKIP a box of another user needs root"
	exit 0
fi
L="--lesson-dir $LESSONDIR"
box=$T/box
mkdir "$box"
chown nobody:"$(id -g nobody)" "$box"
chmod 1733 "$box"
printf 'lesson 00\nlesson next\nlesson next\nanswer 145.5\nanswer 150\nhandin 00\n' |
    "$STEERLAB" $L --handin-dir "$box" >/dev/null 2>&1
f=$(ls "$box")
check "setup: a hand-in of lesson 00" [ -n "$f" ]
ledger=$XDG_STATE_HOME/steerlab/class-ledger

# record FILE SED...: a copy of the hand-in, its record changed by sed.
record() {
	out=$1
	shift
	sed "$@" "$box/$f" >"$out"
}

# ------------------------------------------------------ the ledger
c1=$T/c1
mkdir "$c1"
cp "$box/$f" "$c1/$f"
run $L --class "$c1"
sum=$(sha256sum "$c1/$f" | cut -d' ' -f1)
[ "$rc" -eq 0 ] && ! has 'flagged' && [ -f "$ledger" ] &&
    [ "$(stat -c %a "$ledger")" = 600 ] && grep -q " $sum [0-9]* " "$ledger"
ok $? "first sight: no flag, the ledger (0600) holds the hand-in's SHA-256, as sha256sum gives it"
printf 'x' >>"$c1/$f"
run $L --class "$c1"
[ "$rc" -eq 0 ] && has 'flagged:' &&
    has "$f: changed after hand-in: its SHA-256 is another than the one first seen at"
ok $? "a hand-in appended to later is flagged: changed after hand-in"
run $L --class "$c1" --csv
has_err "steerlab: --class: flagged $f: changed after hand-in"
ok $? "--csv says so on stderr"
mv "$c1/$f" "$c1/renamed.md"
run $L --class "$c1"
has "$f: removed (first seen at"
ok $? "a hand-in renamed or removed is flagged: removed"
rm -f "$c1/renamed.md"
cp "$box/$f" "$c1/again.md"
run $L --class "$c1" --lesson 00
has "$f: removed (first seen at"
ok $? "--lesson says so too"

# An inode changed long after the record was written: flagged by ctime.
c2=$T/c2
mkdir "$c2"
old=$(($(date +%s) - 7200))
record "$c2/late.md" -e "s/^written .*/written $old/" -e "s/^started .*/started $old/"
run $L --class "$c2"
[ "$rc" -eq 0 ] && has "late.md: changed after hand-in: its inode changed at" &&
    has "1 student, 1 file read"
ok $? "a file whose inode changed after its record was written is flagged (ctime)"

# ------------------------------------------------------ forged records
c3=$T/c3
mkdir "$c3"
cp "$box/$f" "$c3/good.md"
record "$c3/future.md" -e "s/^written .*/written $(($(date +%s) + 3600))/"
record "$c3/dash.md" -e 's/00-lessons/-rf/g'
record "$c3/other.md" -e 's/00-lessons/99-not-a-lesson/g'
run $L --class "$c3"
[ "$rc" -eq 0 ] && has "future.md: its record says it was written at" &&
    has "in the future" && has "dash.md: line" &&
    printf '%s\n' "$out" | grep -qE '^student +00-lessons +last hand-in$' &&
    ! has '99-not-a-lesson  ' &&
    has "set aside: 1 lesson in 1 hand-in, not in the lesson directories (--lesson-dir DIR adds one): $me (1)"
ok $? "records written in the future and lessons named -x are refused, unknown lessons set aside"
mkdir "$T/more"
printf 'title: one more\n== One\nText.\n' >"$T/more/99-not-a-lesson.lesson"
run $L --lesson-dir "$T/more" --class "$c3"
printf '%s\n' "$out" | grep -qE '^student +00-lessons +99-not-a-lesson +last hand-in$' &&
    ! has "set aside"
ok $? "... and shown once --lesson-dir names their directory"

# ------------------------------------------------------ the bounds
# 200 forged records of 0.8 MB, 20 lessons of 1000 steps each, 14 of them
# the lesson directories' (kept: 100000 steps at most), 6 not.
big=$T/big
mkdir "$big"
now=$(date +%s)
names=$(ls "$LESSONDIR"/*.lesson | sed 's|.*/||; s|\.lesson$||' | head -n 14)
{
	printf '# forged\n\n```steerlab-handin\nsteerlab-handin 1\nuser %s\n' "$me"
	printf 'handed-in all\nwritten %s\nstarted %s\nsteerlab-progress 2\n' "$now" "$now"
	{ printf '%s\n' $names; i=0; while [ $i -lt 6 ]; do echo "zz-$i"; i=$((i + 1)); done; } |
	    awk -v t="$now" '{ printf "lesson %s 1000 999 %s\n", $1, t
		for (s = 1; s <= 1000; s++) printf "step %s %d done + %s\n", $1, s, t }'
	printf '```\n'
} >"$T/forged.md"
size=$(stat -c %s "$T/forged.md")
i=0
while [ $i -lt 200 ]; do
	cp "$T/forged.md" "$big/f$i.md"
	i=$((i + 1))
done
check "setup: 200 forged records of $size bytes" [ "$size" -gt 700000 ] &&
    [ "$size" -lt 1048576 ]
/usr/bin/time -f '%M %e' -o "$T/time" "$STEERLAB" $L --class "$big" \
    >"$T/out" 2>"$T/err"
rc=$?
out=$(cat "$T/out")
read -r kb secs <"$T/time"
# A sanitizer build's allocator keeps freed memory in quarantine: there
# only the bounds' messages are checked, not the peak.
[ "$rc" -eq 0 ] && { [ "$kb" -lt 32768 ] || [ -n "${ASAN_OPTIONS:-}" ]; } &&
    has "not kept: the class view keeps at most 100000 steps" &&
    has "not read: the class view reads at most 64 MB of hand-ins in all"
ok $? "200 forged records: read within the bounds, $kb kB peak, $secs s"
if [ -n "${ASAN_OPTIONS:-}" ]; then
	echo "ok $((TAP_N + 1)) - --watch of them # SKIP sanitizer build"
	TAP_N=$((TAP_N + 1))
	tap_done
	exit
fi
. "$srcdir/tests/tmux.sh"
if ! tui_shell 100 30; then
	ok 1 "a shell starts in tmux"
	tap_done
	exit
fi
rm -f "$T/pid"
tui_type "sh -c 'echo \$\$ >\"$T/pid\"; TERM=xterm LC_ALL=C.UTF-8 exec \"$STEERLAB\" $L --class \"$big\" --watch'"
tui_wait 'hand-ins in .*: 1 student, ' 60
pid=$(cat "$T/pid")
# cpu: the CPU time the watch has used [clock ticks].
cpu() { awk '{ print $14 + $15 }' "/proc/$pid/stat"; }
title() { tui_screen | sed -n 1p; }
t0=$(cpu)
# Five refreshes: the time in the title changes at each.
n=0
last=$(title)
deadline=$(($(date +%s) + 30))
while [ "$n" -lt 5 ] && [ "$(date +%s)" -lt "$deadline" ]; do
	now=$(title)
	if [ "$now" != "$last" ]; then
		n=$((n + 1))
		last=$now
	fi
	sleep 0.1
done
t1=$(cpu)
hwm=$(awk '/^VmHWM/ { print $2 }' "/proc/$pid/status")
hz=$(getconf CLK_TCK)
ms=$(( (t1 - t0) * 1000 / hz / (n > 0 ? n : 1) ))
[ "$n" -eq 5 ] && [ "$ms" -lt 200 ] && [ "$hwm" -lt 32768 ]
ok $? "--watch of them: $ms ms of CPU a refresh over $n, $hwm kB peak"
tui_keys q
tui_wait '^tui-test\$ *$'

tap_done
