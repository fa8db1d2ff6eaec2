#!/bin/sh
# signals.sh -- a hang-up, SIGTERM or a closed stdout saves the session
# to the state directory, and --resume restores it, in each mode.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1
resume=$XDG_STATE_HOME/steerlab/resume.state

# wait_for FILE TEXT: poll until FILE holds TEXT; 20 s deadline.
wait_for() {
	deadline=$(($(date +%s) + 20))
	until grep -qF -- "$2" "$1" 2>/dev/null; do
		[ "$(date +%s)" -ge "$deadline" ] && return 1
		sleep 0.05
	done
	return 0
}

# wait_pane SOCKET TEXT: poll a tmux pane until it shows TEXT.
wait_pane() {
	deadline=$(($(date +%s) + 20))
	until tmux -L "$1" capture-pane -p 2>/dev/null | grep -qF -- "$2"; do
		[ "$(date +%s)" -ge "$deadline" ] && return 1
		sleep 0.05
	done
	return 0
}

# wait_gone PID: poll until PID has ended; 20 s deadline.
wait_gone() {
	deadline=$(($(date +%s) + 20))
	while kill -0 "$1" 2>/dev/null; do
		[ "$(date +%s)" -ge "$deadline" ] && return 1
		sleep 0.05
	done
	return 0
}

# signum NAME: the number of signal NAME.
signum() {
	case $1 in
	HUP) echo 1 ;;
	TERM) echo 15 ;;
	esac
}

# resumed WHAT TEXT...: --resume restores a state showing each TEXT.
resumed() {
	what=$1
	shift
	run --resume -c 'show u law df'
	good=0
	for t in "$@"; do
		has "$t" || good=1
	done
	ok $good "$what: --resume restores it"
	[ $good -eq 0 ] || diag "$out" "$err"
}

# batch SIG HOW: signal a batch session that reads commands from a FIFO
# (HOW is "stdin" or "-f"), after it has run a few.
batch() {
	sig=$1
	how=$2
	rm -f "$resume" "$T/in"
	mkfifo "$T/in"
	if [ "$how" = stdin ]; then
		$HUPDFL "$STEERLAB" <"$T/in" >"$T/out" 2>"$T/err" &
	else
		$HUPDFL "$STEERLAB" -f - <"$T/in" >"$T/out" 2>"$T/err" &
	fi
	pid=$!
	exec 3>"$T/in"
	printf 'set u 31\nlaw zs\nset df 2\nshow u\n' >&3
	wait_for "$T/out" "u = 31 m/s"
	kill -"$sig" "$pid"
	reap "$pid"
	rc=$reaped
	exec 3>&-
	err=$(cat "$T/err")
	check "batch ($how), SIG$sig: dies of the signal" \
	    [ "$rc" -eq $((128 + $(signum "$sig"))) ]
	check "batch ($how), SIG$sig: says the session was saved" \
	    has_err "session saved to $resume"
	check "batch ($how), SIG$sig: resume file is mode 0600" \
	    [ "$(stat -c %a "$resume" 2>/dev/null)" = 600 ]
	resumed "batch ($how), SIG$sig" "u = 31 m/s" "law = zs" "df = 2 deg"
}

batch TERM stdin
batch HUP stdin
batch TERM -f
batch HUP -f

# --resume restores the state before -f and stdin commands too.
printf 'show u law\n' >cmds
run --resume -f cmds
check "--resume -f: restored before the file runs" has "u = 31 m/s"
runin 'show u law' --resume
check "--resume, commands on stdin: restored" has "u = 31 m/s"

# Run under nohup, a hang-up is ignored and nothing is saved.
rm -f "$resume" "$T/in"
mkfifo "$T/in"
(trap '' HUP; exec "$STEERLAB" <"$T/in" >"$T/out" 2>"$T/err") &
pid=$!
exec 3>"$T/in"
printf 'set u 31\nshow u\n' >&3
wait_for "$T/out" "u = 31 m/s"
kill -HUP "$pid"
printf 'set u 32\nshow u\n' >&3
check "nohup: still running after SIGHUP" wait_for "$T/out" "u = 32 m/s"
exec 3>&-
reap "$pid"
rc=$reaped
check "nohup: ends normally at end of input" [ "$rc" -eq 0 ]
check "nohup: no resume file" [ ! -e "$resume" ]

# A closed stdout in batch mode: the reader (head) leaves early.
rm -f "$resume"
cmds="set u 28; law honda"
i=0
while [ $i -lt 300 ]; do
	cmds="$cmds; show"
	i=$((i + 1))
done
"$STEERLAB" -c "$cmds" 2>"$T/err" | head -n 1 >"$T/out"
out=$(cat "$T/out")
err=$(cat "$T/err")
check "SIGPIPE: the first line still arrives" [ -n "$out" ]
check "SIGPIPE: says the session was saved" has_err "session saved to"
check "SIGPIPE: no crash report" sh -c '! grep -qi "sanitizer\|fatal\|core" "$1"' \
    sh "$T/err"
resumed "SIGPIPE" "u = 28 m/s" "law = honda"

# --resume with nothing saved, and with a damaged resume file.
rm -f "$resume"
run --resume -c 'show u'
check "--resume with nothing saved: an error" [ "$rc" -ne 0 ]
check "--resume with nothing saved: says so" has_err "no saved session"
mkdir -p "$(dirname "$resume")"
printf 'steerlab-state 1\nu = fast\n' >"$resume"
run --resume -c 'show u'
check "--resume of a damaged file: says which line" \
    has_err "resume.state:2:"

# The REPL and the full screen, in a real terminal.
if ! command -v tmux >/dev/null 2>&1; then
	for t in "REPL SIGTERM" "REPL hang-up" "TUI hang-up"; do
		TAP_N=$((TAP_N + 1))
		echo "ok $TAP_N - $t # SKIP no tmux"
	done
	tap_done
	exit
fi
nsock=0
sock=steerlab-signals-$$-0
trap 'tmux -L "$sock" kill-server 2>/dev/null; rm -rf "$T"' EXIT

# newsock: a new tmux server socket name, so that a server still shutting
# down is never reused.
newsock() {
	tmux -L "$sock" kill-server 2>/dev/null
	nsock=$((nsock + 1))
	sock=steerlab-signals-$$-$nsock
}

# term ARGS...: start steerlab ARGS in a tmux pane; sets $pid.
term() {
	newsock
	tmux -L "$sock" -f /dev/null new-session -d -x 80 -y 24 \
	    "exec env TERM=xterm-256color LC_ALL=C.UTF-8 HOME=$HOME XDG_STATE_HOME=$XDG_STATE_HOME $STEERLAB $* 2>$T/term.err"
	pid=$(tmux -L "$sock" display-message -p '#{pane_pid}')
}

# The REPL, SIGTERM while it waits at the prompt.
rm -f "$resume"
term --repl
tmux -L "$sock" send-keys 'set u 27' Enter 'law zs' Enter 'show u' Enter
wait_pane "$sock" "u = 27 m/s"
kill -TERM "$pid"
wait_gone "$pid"
check "REPL, SIGTERM: the process ends" sh -c '[ -n "$1" ] &&
    ! kill -0 "$1" 2>/dev/null' sh "$pid"
resumed "REPL, SIGTERM" "u = 27 m/s" "law = zs"

# The REPL run from a shell: after SIGTERM the terminal is back in the
# shell's mode, so what is typed next is echoed.
rm -f "$resume"
newsock
tmux -L "$sock" -f /dev/null new-session -d -x 80 -y 24 \
    "exec env PS1='$ ' TERM=xterm-256color LC_ALL=C.UTF-8 HOME=$HOME XDG_STATE_HOME=$XDG_STATE_HOME sh"
shpid=$(tmux -L "$sock" display-message -p '#{pane_pid}')
tmux -L "$sock" send-keys "$STEERLAB --repl" Enter
wait_pane "$sock" "steerlab>"
tmux -L "$sock" send-keys 'set u 23' Enter 'show u' Enter
wait_pane "$sock" "u = 23 m/s"
pid=$(pgrep -P "$shpid" | head -n 1)
[ -n "$pid" ] && kill -TERM "$pid"
wait_pane "$sock" "resume.state"
tmux -L "$sock" send-keys "echo typed-after" Enter
check "REPL, SIGTERM: the terminal echoes again" \
    wait_pane "$sock" '$ echo typed-after'
resumed "REPL from a shell, SIGTERM" "u = 23 m/s"

# The REPL, the terminal goes away (tmux hangs up the pane, as sshd does).
rm -f "$resume"
term --repl
tmux -L "$sock" send-keys 'set u 26' Enter 'show u' Enter
wait_pane "$sock" "u = 26 m/s"
tmux -L "$sock" kill-server
wait_gone "$pid"
resumed "REPL, hang-up" "u = 26 m/s"

# The full screen: change the speed on the ':' line, then hang up.
rm -f "$resume"
term
tmux -L "$sock" send-keys ':' 'set u 24.5' Enter
# The title bar says "u 24.5 m/s" once the command has run; the ':' line
# shows "24.5" as soon as it is typed, before the session holds it.
if wait_pane "$sock" "u 24.5 m/s"; then
	tmux -L "$sock" kill-server
	wait_gone "$pid"
	resumed "TUI, hang-up" "u = 24.5 m/s"
else
	ok 1 "TUI, hang-up: the screen shows u 24.5 m/s before the hang-up"
	diag "$(tmux -L "$sock" capture-pane -p 2>/dev/null)"
	tmux -L "$sock" kill-server
fi

tap_done
