#!/bin/sh
# restricted.sh -- restricted mode (--restricted, STEERLAB_RESTRICTED):
# every file write is refused, every read outside the lesson directories
# is refused, each with a message saying restricted mode refused it, but
# the user's own state files (resume, history, progress) are kept, which
# strict mode (--restricted=strict, STEERLAB_RESTRICTED=strict) refuses
# too; the files named on the command line are read; and no mode of
# steerlab runs a shell or another program.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1

lessons=$T/lessons
mkdir -p "$lessons"
"$STEERLAB" -c 'set u 33; save lessons/lab.state' </dev/null >/dev/null 2>&1
"$STEERLAB" -c 'set u 34; save outside.state' </dev/null >/dev/null 2>&1
check "setup: files to load exist" [ -f lessons/lab.state ]
check "setup: file outside exists" [ -f outside.state ]
ln -s "$T/outside.state" "$lessons/sneaky.state"
ln -s "$T" "$lessons/up"

# snapshot: every file under T except the output files of run.
snapshot() {
	find "$T" -path "$T/out" -prune -o -path "$T/err" -prune -o \
	    -path "$T/snap.*" -prune -o -print | sort
	find "$T" -type f ! -name out ! -name err ! -name 'snap.*' \
	    -exec cksum {} + | sort
}

# refused HOW CMD WHAT: CMD is refused in restricted mode (HOW: flag or
# env), the message says so, and the session goes on.
refused() {
	how=$1
	cmd=$2
	what=$3
	snapshot >"$T/snap.before"
	if [ "$how" = flag ]; then
		runin "$(printf '%s\nshow u\n' "$cmd")" --restricted \
		    --lesson-dir "$lessons"
	else
		printf '%s\nshow u\n' "$cmd" | STEERLAB_RESTRICTED=1 \
		    STEERLAB_LESSONS=$lessons "$STEERLAB" >"$T/out" 2>"$T/err"
		rc=$?
		out=$(cat "$T/out")
		err=$(cat "$T/err")
	fi
	snapshot >"$T/snap.after"
	if [ "$rc" -ne 0 ] && has_err "restricted mode" && has "u = 25 m/s" &&
	    cmp -s "$T/snap.before" "$T/snap.after"; then
		ok 0 "restricted ($how): $what refused"
	else
		ok 1 "restricted ($how): $what refused"
		diag "rc=$rc" "$err" "$out"
		diff "$T/snap.before" "$T/snap.after" | diag
	fi
}

for how in flag env; do
	refused $how "save new.state" "save to a new file"
	refused $how "save outside.state" "save over a file"
	refused $how "save $lessons/lab.state" "save into a lesson directory"
	refused $how "load outside.state" "load outside the lesson directories"
	refused $how "load $lessons/sneaky.state" "load through a link out"
	refused $how "load $lessons/up/outside.state" "load through a dir link"
	refused $how "load $lessons/../outside.state" "load with .."
	refused $how "load /etc/passwd" "load of a system file"
	refused $how "load nosuch.state" "load of a missing file"
	refused $how "step; export csv out.csv" "export csv"
	refused $how "step; export gnuplot out.gp" "export gnuplot"
	refused $how "step; export octave out.m" "export octave"
	refused $how "record transcript.txt" "record"
	refused $how "report report.md" "report"
done

# Loading from a lesson directory is allowed.
runin "$(printf 'load %s\nshow u\n' "$lessons/lab.state")" --restricted \
    --lesson-dir "$lessons"
check "restricted: load inside a lesson directory works" has "u = 33 m/s"
printf 'load %s\nshow u\n' "$lessons/lab.state" | STEERLAB_RESTRICTED=1 \
    STEERLAB_LESSONS=$lessons "$STEERLAB" >"$T/out" 2>"$T/err"
out=$(cat "$T/out")
check "restricted (env): load inside STEERLAB_LESSONS works" \
    has "u = 33 m/s"

# Every --lesson-dir counts, however many: with 33 of them, the lessons
# and files of the last are found and may be read, as those of the first.
dirs=
for i in $(seq 1 33); do
	mkdir -p "$T/many/d$i"
	dirs="$dirs --lesson-dir $T/many/d$i"
done
cp "$lessons/lab.state" "$T/many/d33/last.state"
cp "$LESSONDIR/00-lessons.lesson" "$T/many/d33/99-last.lesson"
# shellcheck disable=SC2086
runin "$(printf 'load %s\nshow u\n' "$T/many/d33/last.state")" --restricted \
    $dirs
check "restricted: load inside the 33rd --lesson-dir works" has "u = 33 m/s"
# shellcheck disable=SC2086
run --restricted $dirs --list-lessons
check "the 33rd --lesson-dir's lessons are listed" has "99-last"

# STEERLAB_RESTRICTED=0 or empty does not restrict.
for v in 0 ''; do
	rm -f free.state
	STEERLAB_RESTRICTED=$v "$STEERLAB" -c 'save free.state' \
	    </dev/null >/dev/null 2>&1
	check "STEERLAB_RESTRICTED='$v' does not restrict" [ -f free.state ]
done

# The file -f names is the command line's, read wherever it is; the
# commands in it are restricted.
printf 'show u\nsave inside.state\nload outside.state\nshow u\n' >outside.cmds
cp outside.cmds "$lessons/inside.cmds"
for lvl in "" "=strict"; do
	run --restricted$lvl --lesson-dir "$lessons" -f outside.cmds
	check "restricted$lvl: -f outside the lesson directories runs" \
	    has "u = 25 m/s"
	check "restricted$lvl: its save and load are refused" sh -c \
	    '[ "$1" -eq 1 ] && [ ! -e inside.state ] &&
	    [ "$(grep -c "restricted mode" "$2")" -eq 2 ]' sh "$rc" "$T/err"
done
run --restricted --lesson-dir "$lessons" -f "$lessons/inside.cmds"
check "restricted: -f inside a lesson directory runs" has "u = 25 m/s"
run --restricted -c 'show u; save inside.state; show u'
check "restricted: -c runs, its save refused" sh -c \
    '[ "$1" -eq 1 ] && [ ! -e inside.state ] &&
    [ "$(grep -c "u = 25" "$2")" -eq 2 ]' sh "$rc" "$T/out"
run --restricted=kiosk -c 'show u'
check "--restricted takes only strict" sh -c '[ "$1" -eq 2 ]' sh "$rc"

# A lesson reads only its own files, in every mode: a pack played from
# --lesson-dir, or a lesson played by its path, cannot include or load
# a file outside its directory, through an absolute path, "..", or a
# link; and a lesson hands nothing in.
mkdir -p "$T/pack/sub" "$T/away"
printf 'SECRET-0600-TEXT\n' >"$T/away/secret.txt"
chmod 600 "$T/away/secret.txt"
printf 'steerlab-state 3\nu = 37 m/s\n' >"$T/away/far.state"
printf 'Own include text.\n' >"$T/pack/sub/own.txt"
printf 'steerlab-state 3\nu = 36 m/s\n' >"$T/pack/sub/near.state"
ln -s "$T/away/secret.txt" "$T/pack/sub/link.txt"
mkles() {
	printf 'title: %s\n== Step 1\n%s\n' "$1" "$2" >"$T/pack/$1.lesson"
}
mkles abs "include: $T/away/secret.txt"
mkles dotdot 'include: sub/../../away/secret.txt'
mkles viaLink 'include: sub/link.txt'
mkles own 'include: sub/own.txt'
mkles loadfar "> load $T/away/far.state"
mkles loadup '> load sub/../../away/far.state'
mkles loadnear "> load $T/pack/sub/near.state
> show u"
mkles givein '> handin'
for l in abs dotdot viaLink; do
	for how in "--lesson-dir $T/pack --lesson $l" "--lesson $T/pack/$l.lesson"; do
		# shellcheck disable=SC2086
		run $how --check
		if [ "$rc" -ne 0 ] && has_err "a lesson reads only the files in its own directory" &&
		    ! printf '%s\n%s\n' "$out" "$err" | grep -q SECRET; then
			ok 0 "lesson include outside its directory refused: $l ($how)"
		else
			ok 1 "lesson include outside its directory refused: $l ($how)"
			diag "rc=$rc" "$out" "$err"
		fi
	done
done
run --lesson-dir "$T/pack" --lesson own --check
check "a lesson includes a file of its own directory" has "Own include text."
for l in loadfar loadup; do
	run --lesson-dir "$T/pack" --lesson "$l" --check
	[ "$rc" -ne 0 ] && has_err "a lesson reads only the files in its own directory" &&
	    ! has "u = 37"
	ok $? "a lesson's load outside its directory is refused: $l"
done
run --lesson "$T/pack/loadnear.lesson" --check
check "a lesson loads a file of its own directory" has "u = 36 m/s"
mkdir -m 1733 "$T/hbox"
run --lesson-dir "$T/pack" --handin-dir "$T/hbox" --lesson givein --check
[ "$rc" -ne 0 ] && has_err "a lesson hands nothing in" && [ -z "$(ls -A "$T/hbox")" ]
ok $? "a lesson's handin is refused, nothing written"

# Command-line writes: --record and --resume.
snapshot >"$T/snap.before"
run --restricted --record rec.txt -c 'show u'
snapshot >"$T/snap.after"
check "restricted: --record refused" has_err "restricted mode"
check "restricted: --record wrote nothing" \
    cmp -s "$T/snap.before" "$T/snap.after"
mkdir -p "$XDG_STATE_HOME/steerlab"
"$STEERLAB" -c "set u 29; save $XDG_STATE_HOME/steerlab/resume.state" \
    </dev/null >/dev/null 2>&1
run --restricted --resume -c 'show u'
check "restricted: --resume restores the user's own save" has "u = 29 m/s"
run --restricted=strict --resume -c 'show u'
check "restricted=strict: --resume refused" has_err "restricted mode (strict)"
STEERLAB_RESTRICTED=strict; export STEERLAB_RESTRICTED
run --resume -c 'show u'
unset STEERLAB_RESTRICTED
check "STEERLAB_RESTRICTED=strict: --resume refused" \
    has_err "restricted mode (strict)"

# hangup ENV: a hang-up of a session started with ENV after set u 31.
hangup() {
	rm -rf "$XDG_STATE_HOME/steerlab" "$T/in"
	mkfifo "$T/in"
	$HUPDFL env "$@" "$STEERLAB" <"$T/in" >"$T/out" 2>"$T/err" &
	pid=$!
	exec 3>"$T/in"
	printf 'set u 31\nshow u\n' >&3
	deadline=$(($(date +%s) + 20))
	until grep -q 'u = ' "$T/out" 2>/dev/null ||
	    [ "$(date +%s)" -ge "$deadline" ]; do
		sleep 0.05
	done
	kill -HUP "$pid"
	reap "$pid"
	exec 3>&-
	err=$(cat "$T/err")
}
# A hang-up in restricted mode saves the session in the state directory,
# and strict mode saves nothing.
hangup STEERLAB_RESTRICTED=1
check "restricted: hang-up saves the session" has_err "session saved"
run --restricted --resume -c 'show u'
check "restricted: --resume brings it back" has "u = 31 m/s"
hangup STEERLAB_RESTRICTED=strict
check "restricted=strict: hang-up says nothing is saved" has_err "not saved"
check "restricted=strict: hang-up wrote no resume file" \
    [ ! -e "$XDG_STATE_HOME/steerlab/resume.state" ]

# The REPL keeps a history file, mode 0600, except in strict restricted
# mode (checked when tmux is here to give the REPL a terminal).
# repl ENV...: type two commands into a REPL run with ENV, then quit.
repl() {
	sock=steerlab-restricted-$$
	rm -rf "$XDG_STATE_HOME/steerlab"
	tmux -L "$sock" -f /dev/null new-session -d -x 80 -y 24 \
	    "env $* $STEERLAB --repl"
	tmux -L "$sock" send-keys 'set u 26' Enter 'show u' Enter 2>/dev/null
	deadline=$(($(date +%s) + 20))
	until tmux -L "$sock" capture-pane -p 2>/dev/null |
	    grep -q 'u = 26 m/s' || [ "$(date +%s)" -ge "$deadline" ]; do
		sleep 0.1
	done
	tmux -L "$sock" send-keys 'quit' Enter 2>/dev/null
	deadline=$(($(date +%s) + 20))
	while tmux -L "$sock" has-session 2>/dev/null &&
	    [ "$(date +%s)" -lt "$deadline" ]; do
		sleep 0.1
	done
	tmux -L "$sock" kill-server 2>/dev/null
	hist=$(ls "$XDG_STATE_HOME"/steerlab/*hist* 2>/dev/null | head -n 1)
}
if command -v tmux >/dev/null 2>&1; then
	repl STEERLAB_RESTRICTED=0
	check "REPL: keeps a history file" [ -n "$hist" ]
	check "REPL: the history file is mode 0600" \
	    [ "$(stat -c %a "$hist" 2>/dev/null)" = 600 ]
	repl STEERLAB_RESTRICTED=1
	check "restricted REPL: keeps a history file" [ -n "$hist" ]
	check "restricted REPL: the history file is mode 0600" \
	    [ "$(stat -c %a "$hist" 2>/dev/null)" = 600 ]
	repl STEERLAB_RESTRICTED=strict
	check "restricted=strict REPL: no history file" [ -z "$hist" ]
else
	for t in "REPL: history" "REPL: history mode" "restricted REPL: history" \
	    "restricted REPL: history mode" "restricted=strict REPL: no history"; do
		TAP_N=$((TAP_N + 1))
		echo "ok $TAP_N - $t # SKIP no tmux"
	done
fi

# No mode runs a shell or any program but the spool box's helper: the
# source calls none of the functions that would, but for one posix_spawn
# in tui/lab/handin-spool.c of HANDIN_HELPER, the absolute path fixed at
# build time (tests/handin.sh runs it), with no environment.
src=$srcdir
# (style(9) calls have no space before the parenthesis; prose does.)
hits=$(grep -nE '\b(system|popen|execl|execlp|execle|execv|execvp|execvpe|fexecve|posix_spawnp?|fork|vfork|wordexp)\(' \
    "$src"/tui/*.c "$src"/tui/lesson/*.c "$src"/tui/lab/*.c \
    "$src"/tui/screen/*.c "$src"/model/*.c 2>/dev/null |
    grep -vE '^[^:]+:[0-9]+:[[:space:]]*(/?\*|//)')
helper=$(printf '%s\n' "$hits" | grep -E '/tui/lab/handin-spool\.c:[0-9]+:[[:space:]]*e = posix_spawn\(&pid, HANDIN_HELPER, &fa, &attr, argv, envp\);$')
other=$(printf '%s\n' "$hits" | grep -vF -- "$helper" | grep .)
[ -z "$other" ] && [ "$(printf '%s\n' "$helper" | grep -c .)" -eq 1 ] &&
    grep -q "char \*argv\[3\], \*envp\[1\] = { NULL };" "$src/tui/lab/handin-spool.c"
check "no system, popen, exec or fork; one spawn, of the hand-in helper, with no environment" [ $? -eq 0 ]
[ -n "$other" ] && diag "$other"
check "the binary imports none of them but posix_spawn" sh -c '! nm -D "$1" 2>/dev/null |
    grep -qwE "U (system|popen|execl|execlp|execle|execv|execvp|execvpe|posix_spawnp|fork|vfork|wordexp)(@.*)?"' \
    sh "$STEERLAB"

tap_done
