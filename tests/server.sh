#!/bin/sh
# server.sh -- steerlab on a shared lab server: a hand-in replayed with
# --replay writes and reads nothing; every write error is an error; a
# hang-up's save survives unrelated batch runs; the state directory's
# chain is checked; missing standard descriptors, stale temporary files,
# a byte order mark and a hang-up during a read are handled.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1
S=$XDG_STATE_HOME/steerlab

# files: every file under T but the output of run, with its checksum.
files() {
	find "$T" -path "$T/out" -prune -o -path "$T/err" -prune -o \
	    -path "$T/files.*" -prune -o -type f -print |
	    sort | xargs cksum 2>/dev/null
}

# --- A hand-in replayed with --replay ------------------------------------

mkdir -p "$HOME/.ssh"
echo 'ssh-ed25519 AAAA teacher' >"$HOME/.ssh/authorized_keys"
echo '# the teacher' >"$HOME/.bashrc"
cat >handin.rec <<EOF
set u 30
record $HOME/.bashrc
show \$(touch pwned; echo K)
save $HOME/.ssh/authorized_keys
step r
export csv $HOME/.ssh/authorized_keys
report $HOME/.ssh/authorized_keys
load $HOME/.bashrc
show u
EOF
files >files.before
run --replay handin.rec
files >files.after
check "replay: the file is played (show u after the refusals)" \
    has "u = 30 m/s"
check "replay: it fails, since commands were refused" [ "$rc" -eq 1 ]
check "replay: save refused, saying replay writes no files" \
    has_err 'save: writing "'"$HOME"'/.ssh/authorized_keys" refused: replay writes no files'
check "replay: record refused" has_err "record: writing"
check "replay: export and report refused" sh -c \
    '[ "$(grep -c "export: writing.*replay writes no files" "$1")" -eq 1 ] &&
    [ "$(grep -c "report: writing.*replay writes no files" "$1")" -eq 1 ]' \
    sh "$T/err"
check "replay: load refused" has_err "replay reads only lessons"
check "replay: no file written or changed anywhere" \
    cmp -s files.before files.after
check "replay: no shell ran" [ ! -e pwned ]
check "replay: no state file either" [ ! -e "$S/resume.state" ]
run --replay missing.rec
check "replay: a missing file is an error" sh -c \
    '[ "$1" -eq 1 ] && grep -q "missing.rec" "$2"' sh "$rc" "$T/err"
# A transcript of steerlab's own replays under --replay as under -f.
"$STEERLAB" --record own.rec -c 'set u 27; step r; show u' >/dev/null 2>&1
run --replay own.rec
check "replay: a real transcript plays again" sh -c \
    '[ "$1" -eq 0 ] && grep -q "u = 27 m/s" "$2"' sh "$rc" "$T/out"

# --- Write errors ----------------------------------------------------------

# werr NAME ARGS...: steerlab ARGS with stdout on /dev/full fails with
# the message.
werr() {
	name=$1
	shift
	"$STEERLAB" "$@" </dev/null >/dev/full 2>"$T/err"
	rc=$?
	err=$(cat "$T/err")
	check "$name to a full disk: exit 1, write error" sh -c \
	    '[ "$1" -eq 1 ] && grep -q "^steerlab: write error: No space left on device$" "$2"' \
	    sh "$rc" "$T/err"
}
werr "-c show" -c show
werr "a long sweep" -c 'sweep u 5 50 400'
werr "--help" --help
werr "--version" --version
werr "--list-lessons" --list-lessons --lesson-dir "$LESSONDIR"
werr "--lesson --check" --lesson-dir "$LESSONDIR" --lesson 00-lessons --check
printf 'show u\n' | "$STEERLAB" --repl >/dev/full 2>"$T/err"
rc=$?
check "--repl to a full disk: exit 1, write error" sh -c \
    '[ "$1" -eq 1 ] && grep -q "write error" "$2"' sh "$rc" "$T/err"
"$STEERLAB" -c show </dev/null >&- 2>"$T/err"
rc=$?
check "closed stdout: exit 1, write error" sh -c \
    '[ "$1" -eq 1 ] && grep -q "^steerlab: write error: Bad file descriptor$" "$2"' \
    sh "$rc" "$T/err"
run -c 'show u'
check "a good run still exits 0 without a message" sh -c \
    '[ "$1" -eq 0 ] && [ ! -s "$2" ]' sh "$rc" "$T/err"

# A transcript on a full disk: said on stderr, exit 1, cut at the last
# whole entry.  A tiny tmpfs is the full disk; mounting one needs root.
mkdir -p small
if [ "$(id -u)" = 0 ] && mount -t tmpfs -o size=12k tmpfs small 2>/dev/null
then
	cmds='record small/t.rec'
	i=0
	while [ $i -lt 14 ]; do cmds="$cmds; step"; i=$((i + 1)); done
	run -c "$cmds; show u"
	check "transcript on a full disk: exit 1" [ "$rc" -eq 1 ]
	check "transcript on a full disk: said on stderr" \
	    has_err "steerlab: record: writing the transcript \"small/t.rec\" failed: No space left on device"
	check "transcript on a full disk: the session goes on" has "u = 25 m/s"
	# Whole entries only: every step's output ends with its table row.
	n=$(grep -c '^step$' small/t.rec)
	rows=$(grep -c '^#   front ' small/t.rec)
	check "transcript on a full disk: ends at a whole entry ($n steps)" \
	    sh -c '[ "$1" -ge 1 ] && [ "$1" -lt 14 ] && [ "$1" -eq "$2" ] &&
	    tail -n 1 "$3" | grep -q "^#   front "' sh "$n" "$rows" small/t.rec
	umount small
else
	for t in exit said "goes on" "whole entry"; do
		TAP_N=$((TAP_N + 1))
		echo "ok $TAP_N - transcript on a full disk: $t # SKIP not root"
	done
fi

# --- Missing standard descriptors ------------------------------------------

"$STEERLAB" --record fd.rec -c 'show u' </dev/null >&- 2>/dev/null
check "stdout closed: the transcript does not take its output" sh -c \
    '[ -f fd.rec ] && ! grep -q "^u = 25 m/s" fd.rec &&
    grep -q "^# u = 25 m/s" fd.rec' sh
"$STEERLAB" --record fd2.rec -c 'show u; show nosuch' </dev/null 2>&- >out2
check "stderr closed: the transcript does not take the errors" sh -c \
    '! grep -q "^-c:1" fd2.rec && grep -q "^#! " fd2.rec' sh
"$STEERLAB" --repl <&- >"$T/out" 2>"$T/err"
rc=$?
check "--repl with stdin closed: exit 1 with a message" sh -c \
    '[ "$1" -eq 1 ] && grep -q "read error: Bad file descriptor" "$2"' \
    sh "$rc" "$T/err"

# --- A hang-up's save and batch runs ---------------------------------------

mkdir -p "$S"
"$STEERLAB" -c "set M 1390; save $S/resume.state" </dev/null >/dev/null 2>&1
# many.cmds prints far more than a pipe holds: head -n 1 cuts it off.
yes show | head -n 3000 >many.cmds
"$STEERLAB" -f many.cmds 2>"$T/err" | head -n 1 >/dev/null
err=$(cat "$T/err")
check "a batch run cut off keeps the earlier save, and says so" \
    has_err "an earlier session's save is kept"
run --resume -c 'show M'
check "--resume brings back the interactive session's M" has "M = 1390 kg"
"$STEERLAB" --resume -c 'set M 1400' -f many.cmds 2>/dev/null |
    head -n 1 >/dev/null
run --resume -c 'show M'
check "a batch run started with --resume saves over it" has "M = 1400 kg"
rm -f "$S/resume.state"
"$STEERLAB" -c 'set M 1410' -f many.cmds 2>/dev/null | head -n 1 >/dev/null
run --resume -c 'show M'
check "with no earlier save a batch run cut off saves" has "M = 1410 kg"

# --- The state directory's chain --------------------------------------------

mkdir -p chain/open
chmod 777 chain/open
mkdir -p "$T/chain/open/state/steerlab"
XDG_STATE_HOME=$T/chain/open/state "$STEERLAB" -c 'set u 33' -f many.cmds \
    2>"$T/err" | head -n 1 >/dev/null
err=$(cat "$T/err")
check "a world-writable directory above the state directory is refused" \
    has_err "others may write to it"
check "... and nothing is saved below it" \
    [ ! -e "$T/chain/open/state/steerlab/resume.state" ]
# A refused XDG_STATE_HOME gets nothing created in it.
mkdir -p chain/bare
chmod 777 chain/bare
XDG_STATE_HOME=$T/chain/bare "$STEERLAB" -c 'set u 33' -f many.cmds \
    2>"$T/err" | head -n 1 >/dev/null
XDG_STATE_HOME=$T/chain/bare run --lesson-dir "$LESSONDIR" -c 'lesson 00'
[ -z "$(ls -A "$T/chain/bare")" ] && has_err "others may write to it"
ok $? "a refused XDG_STATE_HOME gets no directory made in it"
chmod 1777 chain/open
XDG_STATE_HOME=$T/chain/open/state "$STEERLAB" -c 'set u 33' -f many.cmds \
    2>/dev/null | head -n 1 >/dev/null
check "a sticky one (as /tmp) is not" \
    [ -f "$T/chain/open/state/steerlab/resume.state" ]

# --- Stale temporary files ---------------------------------------------------

sh -c 'exit 0' &
dead=$!
wait "$dead"
: >".s.state.$dead.0123abcd"
: >".s.state.$$.89abcdef"
: >".other.state.$dead.0123abcd"
run -c 'save s.state'
check "a save removes the temporary file a dead save left" \
    [ ! -e ".s.state.$dead.0123abcd" ]
check "... but not one of a live process, nor another file's" sh -c \
    '[ -e ".s.state.$1.89abcdef" ] && [ -e ".other.state.$2.0123abcd" ]' \
    sh "$$" "$dead"

# --- Input -------------------------------------------------------------------

printf '\357\273\277show u\nshow M\n' >bom.cmds
run -f bom.cmds
check "a byte order mark before the first command is skipped" sh -c \
    '[ "$1" -eq 0 ] && grep -q "u = 25 m/s" "$2"' sh "$rc" "$T/out"
printf 'show u\n\357\273\277show M\n' >bom2.cmds
run -f bom2.cmds
check "... only there: elsewhere it is refused as invisible" \
    has_err "bom2.cmds:2: invisible or bidi character U+FEFF at column 1"

# A hang-up while batch mode waits on a pipe: saved, no read error.
rm -f "$S/resume.state" in
mkfifo in
$HUPDFL "$STEERLAB" <in >"$T/out" 2>"$T/err" &
pid=$!
exec 3>in
echo 'set u 28' >&3
echo 'show u' >&3
deadline=$(($(date +%s) + 20))
until grep -q 'u = ' "$T/out" 2>/dev/null || [ "$(date +%s)" -ge "$deadline" ]
do
	sleep 0.05
done
kill -HUP "$pid"
reap "$pid"
rc=$reaped
exec 3>&-
err=$(cat "$T/err")
check "hang-up during a read: the session is saved" has_err "session saved"
check "hang-up during a read: no read error" sh -c \
    '! grep -q "read error" "$1"' sh "$T/err"
check "hang-up during a read: it ends with SIGHUP" [ "$rc" -eq 129 ]

# --- Lessons by name in restricted mode --------------------------------------

mkdir -p ldir
printf 'title: outside\n== One\n> show u\n' >outside.lesson
ln -s "$T/outside.lesson" ldir/evil.lesson
cp outside.lesson ldir/good.lesson
run --restricted --lesson-dir "$T/ldir" -c 'lesson evil'
check "restricted: a lesson by name that links out of its directory is refused" \
    sh -c '[ "$1" -eq 1 ] && grep -q "link out of them" "$2" &&
    ! grep -q "u = 25" "$3"' sh "$rc" "$T/err" "$T/out"
run --restricted --lesson-dir "$T/ldir" -c 'lesson good'
check "restricted: one inside plays" has "u = 25 m/s"
run --lesson-dir "$T/ldir" -c 'lesson evil'
check "unrestricted: the link is followed" has "u = 25 m/s"

# A lesson pack's commands write no files, unless the lesson is played
# by its path.
printf 'title: writer\n== One\n> save %s/pack.state\n> show u\n' "$T" \
    >ldir/writer.lesson
run --lesson-dir "$T/ldir" -c 'lesson writer'
check "a lesson from a lesson directory cannot write a file" sh -c \
    '[ ! -e pack.state ] && grep -q "a lesson from the lesson directories writes no files" "$1"' \
    sh "$T/out"
run -c "lesson $T/ldir/writer.lesson; save after.state"
check "played by its path, it writes with the user's rights" \
    [ -f pack.state ]
check "and the session's own commands are not held back" [ -f after.state ]

# --- Memory at any terminal size ---------------------------------------------

# The full screen in a 3000x3000 terminal: curses is held to a capped
# size, so the peak stays under 16 MB, and a hang-up saves at once.
if command -v script >/dev/null 2>&1; then
	rm -f "$S/resume.state" "$T/quiet"
	mkfifo "$T/quiet"
	$HUPDFL script -q -c "stty rows 3000 cols 3000; echo \$\$ >$T/big.pid; exec $HUPDFL env TERM=xterm-256color LC_ALL=C.UTF-8 $STEERLAB" /dev/null \
	    <"$T/quiet" >/dev/null 2>&1 &
	spid=$!
	exec 4>"$T/quiet"	# script's input: open, and silent
	deadline=$(($(date +%s) + 20))
	until [ -s "$T/big.pid" ] || [ "$(date +%s)" -ge "$deadline" ]; do
		sleep 0.1
	done
	big=$(cat "$T/big.pid" 2>/dev/null)
	# Started when its screen has been sized: wait for the first frame.
	hwm=
	until [ "$(date +%s)" -ge "$deadline" ]; do
		hwm=$(awk '/^VmHWM/ { print $2 }' "/proc/$big/status" 2>/dev/null)
		[ -n "$hwm" ] && [ "$hwm" -gt 3000 ] && break
		sleep 0.1
	done
	# The first frames are drawn when the peak holds still for 0.5 s.
	still=0
	until [ "$still" -ge 5 ] || [ "$(date +%s)" -ge "$deadline" ]; do
		sleep 0.1
		was=$hwm
		hwm=$(awk '/^VmHWM/ { print $2 }' "/proc/$big/status" 2>/dev/null)
		if [ "$hwm" = "$was" ]; then still=$((still + 1)); else still=0; fi
	done
	if [ -n "${ASAN_OPTIONS:-}" ]; then
		# AddressSanitizer's shadow memory and quarantine are not ours.
		TAP_N=$((TAP_N + 1))
		echo "ok $TAP_N - a 3000x3000 terminal: peak memory under 16 MB # SKIP sanitizer build (${hwm:-?} kB)"
	else
		check "a 3000x3000 terminal: peak memory under 16 MB (${hwm:-?} kB)" \
		    sh -c '[ -n "$1" ] && [ "$1" -lt 16384 ]' sh "$hwm"
	fi
	kill -HUP "$big" 2>/dev/null
	t0=$(date +%s%N)
	while kill -0 "$big" 2>/dev/null && [ $(( $(date +%s%N) - t0 )) -lt 5000000000 ]; do
		sleep 0.02
	done
	ms=$(( ($(date +%s%N) - t0) / 1000000 ))
	check "... a hang-up saves and leaves within a second ($ms ms)" sh -c \
	    '[ -f "$1" ] && [ "$2" -lt 1000 ]' sh "$S/resume.state" "$ms"
	exec 4>&-
	kill "$spid" 2>/dev/null
	reap "$spid"
fi

# --- A lesson expression's work is bounded ---------------------------------------

t='solve(zz, 0, 1, solve(yy, 0, 1, yy - zz + 0.1*sin(yy*zz)) - 0.5)'
e=$t
i=1
while [ $i -lt 1000 ]; do e="$e + $t"; i=$((i + 1)); done
printf 'title: heavy\n== One\nlet: x = %s\nexpect: x == 500 within 100\n' \
    "$e" >ldir/heavy.lesson
run --lesson-dir "$T/ldir" --lesson heavy --check
check "a crafted let: of 1000 nested solves stops at the work bound" sh -c \
    '[ "$1" -eq 1 ] && grep -q "too much work" "$2"' sh "$rc" "$T/out"

tap_done
