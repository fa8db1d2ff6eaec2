#!/bin/sh
# run.sh -- every benchmark, in order: the model (ns per sample of the
# exact step response, us per full update, the Figure 8 sweep), the TUI's
# start-up time and peak memory, the bytes written for one parameter change
# against a full repaint, and the comparison with GNU Octave where it is
# installed (or can be).  `make bench` runs it; it is never part of
# `make check`.
#
# Usage: bench/run.sh [BUILDDIR]
#	BUILDDIR	where steerlab and bench/bench_model were built
#			(default: the current directory)
# Environment: STEERLAB and BENCH_MODEL override the two binaries; the
# scripts it runs take their own (see each one).  Exits 1 if any
# benchmark failed, after running the rest.

set -u

here=$(cd "$(dirname "$0")" && pwd)
build=${1:-.}
steerlab=${STEERLAB:-$build/steerlab}
bench_model=${BENCH_MODEL:-$build/bench/bench_model}
status=0

# section TITLE: a heading between benchmarks.
section() {
	printf '\n== %s\n' "$1"
}

# run NAME CMD...: run one benchmark; a failure is counted, not fatal.
run() {
	name=$1
	shift
	if ! "$@"; then
		echo "run.sh: $name failed" >&2
		status=1
	fi
}

echo "steerlab benchmarks"
sh "$here/machine.sh"

section "model: exact step response, full update, Figure 8 sweep"
if [ -x "$bench_model" ]; then
	run bench_model "$bench_model"
else
	echo "run.sh: no $bench_model (build it with make bench)" >&2
	status=1
fi

section "TUI: start-up and memory"
run "tui.sh startup" sh "$here/tui.sh" startup "$steerlab"

section "TUI: bytes for one change against a full repaint"
if [ -f "$here/tui_bytes.sh" ]; then
	run tui_bytes.sh env STEERLAB="$steerlab" sh "$here/tui_bytes.sh"
else
	run "tui.sh bytes" sh "$here/tui.sh" bytes "$steerlab"
fi

section "TUI: the car view animating a lane change"
run "tui.sh car" sh "$here/tui.sh" car "$steerlab"

section "GNU Octave comparison: Figure 8 sweep, whole process"
run compare-octave.sh sh "$here/compare-octave.sh" "$steerlab"

exit "$status"
