#!/bin/sh
# record.sh -- transcripts: record FILE, record off and --record write
# every command with its output as comments; steerlab -f replays a
# transcript to the same output, in batch mode, the REPL and the TUI;
# files are private, appended to, and never written through a link.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1

# comments FILE: the output recorded in a transcript ("# " lines, "#"
# alone for an empty line), as the replay should print it.
comments() {
	sed -n 's/^#$//p; s/^# //p' "$1"
}

# replays NAME FILE: replaying FILE prints exactly its comment lines.
replays() {
	"$STEERLAB" -f "$2" </dev/null >"$T/replay" 2>"$T/replay.err"
	comments "$2" >"$T/expected"
	if [ -s "$T/expected" ] && cmp -s "$T/expected" "$T/replay"; then
		ok 0 "$1"
	else
		ok 1 "$1"
		diag "$(diff "$T/expected" "$T/replay" | head -n 20)"
	fi
}

# A batch session with plots, a sweep, a virtual test, an error, a
# quoted title and commands separated by ';'.
cat >"$T/cmds" <<'EOF'
set u 30
law const 0.2
show K r_ss t*
step r --size 60x12 --title "k = 0.2; a 'quoted' title"
sweep u 10 40 7 --no-plot
set u 0.1
law zs; show law k
step all --ascii --vs front
test radius 100 --no-plot
EOF
"$STEERLAB" --record t1.txt -f "$T/cmds" </dev/null >"$T/live" 2>"$T/live.err"
rc=$?
check "--record: the session still fails where a command failed" [ "$rc" -eq 1 ]
check "--record: the transcript exists, mode 0600" \
    [ "$(stat -c %a t1.txt 2>/dev/null)" = 600 ]
comments t1.txt >"$T/expected"
check "the transcript holds exactly what the session printed" \
    cmp -s "$T/expected" "$T/live"
replays "the transcript replays (steerlab -f) to the same output" t1.txt

head -n 4 t1.txt >"$T/head"
grep -q '^## steerlab .* transcript, started [0-9]\{4\}-[0-9][0-9]-[0-9][0-9] [0-9:]\{8\}' "$T/head"
ok $? "the header names the time, as a comment"
grep -q '^## car: table1 ' "$T/head" && grep -q '^## law: front$' "$T/head"
ok $? "the header names the car and the law"
grep -qx 'set u 30' t1.txt && grep -qx 'step all --ascii --vs front' t1.txt
ok $? "each command is written as typed"
grep -qx 'law zs' t1.txt && grep -qx 'show law k' t1.txt
ok $? "commands separated by ';' are written one per line"
grep -qx '#! set: u must be between 1 and 100 m/s (got 0.1)' t1.txt
ok $? "an error is written as a #! comment"
grep -qx "step r --size 60x12 --title \"k = 0.2; a 'quoted' title\"" t1.txt
ok $? "a word with blanks, ';' and quotes is quoted so that it reads back"
grep -q '^# r \[deg/s\]' t1.txt && grep -q '^# .*\* zs  *# front' t1.txt
ok $? "the plots are in the transcript"
grep -q '^# K = 2.640 deg/g$' t1.txt
ok $? "the numbers are in the transcript"

# Replay ignores the header time: two recordings of the same commands
# differ only in their "##" lines.
"$STEERLAB" --record t1b.txt -f "$T/cmds" </dev/null >/dev/null 2>&1
grep -v '^##' t1.txt >"$T/a"
grep -v '^##' t1b.txt >"$T/b"
check "two recordings differ only in the ## header comments" \
    cmp -s "$T/a" "$T/b"

# Recording started in an edited state replays from that state: the
# header sets it up.
"$STEERLAB" -c 'preset table1; set M 1500 kg; set u 31.5; set df 2; law speed-table 5:-0.3 20:0.25; record t2.txt; show; step Ay --size 50x10; record off' \
    </dev/null >"$T/live" 2>&1
grep -qx show t2.txt
ok $? "record FILE and record off in a session"
grep -qx 'set M 1500 kg' t2.txt && grep -qx 'set u 31.5 m/s' t2.txt &&
    grep -qx 'law speed-table 5:-0.3 20:0.25' t2.txt
ok $? "the header sets up the state recording began in"
replays "a transcript begun in an edited state replays to the same output" t2.txt
grep -q '^## stopped .* after 2 commands$' t2.txt && ! grep -q '^record' t2.txt
ok $? "record off ends the transcript with a comment; record is not written"
grep -q 'M = 1500 kg' t2.txt && ! grep -q '^# M = 1360' t2.txt
ok $? "the replayed state is the recorded one"

# An existing transcript is added to, never truncated.
size=$(wc -c <t2.txt)
"$STEERLAB" -c 'record t2.txt; show K' </dev/null >/dev/null 2>&1
[ "$(wc -c <t2.txt)" -gt "$size" ] && [ "$(grep -c '^## steerlab' t2.txt)" -eq 2 ]
ok $? "recording again to a transcript appends a second part"
replays "a transcript of two parts replays to the same output" t2.txt

# What a transcript must not be written to.
echo precious >"$T/target"
ln -s "$T/target" link.txt
run -c 'record link.txt; show u'
[ "$rc" -eq 1 ] && has_err "symbolic link" && has "u = 25 m/s" &&
    [ "$(cat "$T/target")" = precious ]
ok $? "record refuses a symbolic link and leaves its target alone"
run --record link.txt -c 'show u'
[ "$rc" -eq 1 ] && has_err "--record: " && has_err "symbolic link" &&
    [ "$(cat "$T/target")" = precious ]
ok $? "--record refuses a symbolic link"
mkdir adir
run -c 'record adir'
[ "$rc" -eq 1 ] && has_err "directory"
ok $? "record refuses a directory"
mkfifo fifo
run -c 'record fifo'
[ "$rc" -eq 1 ] && has_err "not a regular file"
ok $? "record refuses a FIFO without hanging"
run -c 'record t3.txt; record t4.txt'
[ "$rc" -eq 1 ] && has_err "already recording" && [ ! -e t4.txt ]
ok $? "a second record while recording is refused"
run -c 'record off'
[ "$rc" -eq 1 ] && has_err "no transcript"
ok $? "record off without a transcript is an error"
run -c 'record; record t5.txt; record'
has "No transcript is being kept" && has "t5.txt\": 0 commands so far"
ok $? "record alone says whether a transcript is kept"
echo 'old' >t6.txt
chmod 644 t6.txt
"$STEERLAB" -c 'record t6.txt' </dev/null >/dev/null 2>&1
[ "$(stat -c %a t6.txt)" = 600 ] && [ "$(head -n 1 t6.txt)" = old ]
ok $? "an existing transcript is made private and kept"

# Restricted mode refuses both, saying so, and writes nothing.
run --restricted -c 'record r1.txt; show u'
[ "$rc" -eq 1 ] && has_err "restricted mode" && has "u = 25 m/s" &&
    [ ! -e r1.txt ]
ok $? "restricted mode refuses record"
run --restricted --record r2.txt -c 'show u'
has_err "restricted mode" && [ ! -e r2.txt ]
ok $? "restricted mode refuses --record"

# The REPL without a terminal, commands on stdin.
printf 'set u 20\nshow r_ss\nstep beta --size 40x8\n' |
    "$STEERLAB" --record t7.txt >"$T/live" 2>&1
replays "a transcript of commands piped in replays" t7.txt

# A lesson resumed from the student's progress is written as the
# command that starts it at that step, so the replay does the same.
mkdir -p "$T/lessons"
cat >"$T/lessons/tiny.lesson" <<'LESSON'
title: a tiny lesson
> set u 22
expect: u == 22 within 0.01
---
> set df 2
expect: r_ss > 0
---
expect: df == 2*deg within 1e-9
LESSON
"$STEERLAB" --lesson-dir "$T/lessons" -c 'lesson tiny; lesson next' \
    </dev/null >/dev/null 2>&1
printf 'lesson tiny\nlesson next\nshow u df\n' |
    "$STEERLAB" --repl --lesson-dir "$T/lessons" --record t10.txt \
    >/dev/null 2>&1
grep -qx 'lesson tiny 2' t10.txt && grep -q '^# Starting at step 2' t10.txt
ok $? "a resumed lesson is written as lesson NAME STEP"
"$STEERLAB" --lesson-dir "$T/lessons" -f t10.txt </dev/null \
    >"$T/replay" 2>&1
comments t10.txt | cmp -s - "$T/replay"
ok $? "a transcript of a resumed lesson replays to the same output"

# The REPL and the TUI in a terminal.
if command -v tmux >/dev/null 2>&1; then
	. "$srcdir/tests/tmux.sh"
	tui_shell 80 24
	tui_type "LC_ALL=C.UTF-8 COLUMNS=80 '$STEERLAB' --repl --record '$T/t8.txt'"
	tui_wait 'steerlab>' >/dev/null
	tui_type 'set u 27'
	tui_type 'show u r_ss'
	tui_wait 'r_ss = ' >/dev/null
	tui_type 'quit'
	tui_wait '^tui-test\$ *$'
	ok $? "quit leaves the REPL for the shell"
	grep -qx 'show u r_ss' "$T/t8.txt" && grep -qx '# u = 27 m/s' "$T/t8.txt"
	ok $? "the REPL writes its commands and output to the transcript"
	replays "a REPL transcript replays" "$T/t8.txt"

	tui_type "TERM=xterm-256color LC_ALL=C.UTF-8 '$STEERLAB' --record '$T/t9.txt'"
	tui_wait 'q quit' >/dev/null
	tui_keys v
	tui_keys +
	tui_keys +
	tui_keys :
	tui_type 'show M'
	tui_keys :
	tui_type 'law zs'
	tui_wait 'law zs' >/dev/null
	tui_keys q
	tui_keys y
	tui_wait '^tui-test\$ *$'
	ok $? "q y leaves the TUI for the shell"
	grep -q '^set M 13[0-9]* kg$' "$T/t9.txt" &&
	    grep -qx 'show M' "$T/t9.txt" && grep -qx 'law zs' "$T/t9.txt"
	ok $? "the TUI writes its keys and ':' commands as commands"
	grep -q '^## plots: 72 columns, UTF-8' "$T/t9.txt"
	ok $? "the transcript says how wide the TUI drew its plots"
	replays "a TUI transcript replays" "$T/t9.txt"
	tm kill-server 2>/dev/null
else
	for t in "REPL quit" "REPL transcript" "REPL replay" "TUI quit" \
	    "TUI commands" "TUI width" "TUI replay"; do
		TAP_N=$((TAP_N + 1))
		echo "ok $TAP_N - $t # SKIP no tmux"
	done
fi

tap_done
