# lib.sh -- shared helpers for the shell tests, which speak TAP.
#
# Source it from a test script: it sets STEERLAB (the binary under test),
# a private scratch directory with its own HOME and XDG directories, and
# counts results; call tap_done at the end.

: "${STEERLAB:=$(pwd)/steerlab}"
: "${srcdir:=$(cd "$(dirname "$0")/.." && pwd)}"
: "${LESSONDIR:=$srcdir/lessons}"
export STEERLAB srcdir LESSONDIR

TAP_N=0
TAP_FAILED=0

T=$(mktemp -d "${TMPDIR:-/tmp}/steerlab-test.XXXXXX")
trap 'rm -rf "$T"' EXIT
export HOME="$T/home" XDG_STATE_HOME="$T/state" XDG_CONFIG_HOME="$T/config"
# tmux leaves its socket behind when its server ends: keep them in $T.
export TMUX_TMPDIR="$T"
mkdir -p "$HOME" "$XDG_STATE_HOME" "$XDG_CONFIG_HOME"
export LC_ALL=C.UTF-8
unset STEERLAB_RESTRICTED NO_COLOR COLUMNS LINES STEERLAB_LESSONS

# A suite run under nohup starts with SIGHUP ignored, which every child
# inherits and no shell can undo: a program a test hangs up is started
# through $HUPDFL, which puts SIGHUP back to its default first.
HUPDFL=
env --default-signal=HUP true 2>/dev/null && HUPDFL='env --default-signal=HUP'

# reap PID [SECONDS]: wait for PID to end, at most SECONDS (10), then
# KILL it; its exit status in $reaped.  A bare wait after a signal could
# wait for ever if the signal is ignored.
reap() {
	reap_deadline=$(($(date +%s) + ${2:-10}))
	while kill -0 "$1" 2>/dev/null &&
	    [ "$(date +%s)" -lt "$reap_deadline" ]; do
		sleep 0.05
	done
	kill -KILL "$1" 2>/dev/null
	wait "$1" 2>/dev/null
	reaped=$?
}

# ok COND-STATUS NAME: report the result of the last command.
ok() {
	TAP_N=$((TAP_N + 1))
	if [ "$1" -eq 0 ]; then
		echo "ok $TAP_N - $2"
	else
		echo "not ok $TAP_N - $2"
		TAP_FAILED=$((TAP_FAILED + 1))
	fi
}

# check NAME CMD...: run CMD and report whether it succeeded.
check() {
	name=$1
	shift
	if "$@"; then ok 0 "$name"; else ok 1 "$name"; fi
}

# run ARGS...: run steerlab with stdin from nowhere; leaves $out, $err, $rc.
run() {
	"$STEERLAB" "$@" </dev/null >"$T/out" 2>"$T/err"
	rc=$?
	out=$(cat "$T/out")
	err=$(cat "$T/err")
}

# runin INPUT ARGS...: the same with INPUT on stdin.
runin() {
	input=$1
	shift
	printf '%s\n' "$input" | "$STEERLAB" "$@" >"$T/out" 2>"$T/err"
	rc=$?
	out=$(cat "$T/out")
	err=$(cat "$T/err")
}

# has TEXT: does the last stdout contain TEXT (a fixed string)?
has() { printf '%s\n' "$out" | grep -qF -- "$1"; }
# has_err TEXT: does the last stderr contain TEXT?
has_err() { printf '%s\n' "$err" | grep -qF -- "$1"; }

# bad CMDS MESSAGE: steerlab -c CMDS fails, and stderr holds MESSAGE.
bad() {
	run -c "$1"
	if [ "$rc" -ne 0 ] && has_err "$2"; then
		ok 0 "error: $1"
	else
		ok 1 "error: $1"
		diag "rc=$rc" "$err"
	fi
}

# diag TEXT...: a TAP comment, shown by the driver on failure.
diag() { printf '%s\n' "$@" | sed 's/^/# /'; }

# tick: wait until the clock shows the next second (a hand-in's name has
# the time to the second).
tick() {
	tick0=$(date +%s)
	while [ "$(date +%s)" = "$tick0" ]; do
		sleep 0.1
	done
}

# system_root: may this test change the system as root (add users, start
# sshd, install packages)?  Only as root, and never in a package build,
# which sets STEERLAB_TEST_NO_SYSTEM to keep the suite off the builder.
system_root() {
	[ "$(id -u)" = 0 ] && [ -z "${STEERLAB_TEST_NO_SYSTEM:-}" ]
}

tap_done() {
	echo "1..$TAP_N"
	[ "$TAP_FAILED" -eq 0 ]
}
