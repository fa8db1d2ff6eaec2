#!/bin/sh
# tui.sh -- what the full-screen simulator costs a student on an 80x24
# terminal: the time from start to the first finished frame, the peak
# memory, and the bytes written to the terminal (and CPU spent) for one
# parameter change against a full repaint.
#
# Usage: bench/tui.sh startup|bytes|car [STEERLAB]
#	startup	the start-up time (median of TUI_RUNS, default 5) and the
#		peak resident memory (VmHWM) after start and one change
#	bytes	bytes and CPU for one parameter change ('+' on the selected
#		field), and for a full repaint (Ctrl-L), medians of
#		TUI_KEYS (default 9) changes
#	car	the car view (c) animating a lane change of the law
#		TUI_CAR_LAW (default zs, so that the front-steer reference
#		runs beside it): frames a second, bytes per frame (the mean
#		and the largest) and the CPU it takes, over TUI_CAR_S
#		seconds (default 5)
#
# steerlab runs under script(1) inside a private tmux server at 80x24,
# TERM=screen, LC_ALL=C.UTF-8.  script's timing log gives every chunk of
# output with its time since start, so the first frame is timed from
# outside the program, with no hook in it: it ends with the last chunk of
# the first burst of output (the screen then waits for a key), and the
# screen must show the readouts by then.  The bytes of a change are the
# bytes of its burst.  CPU per key is the program's own on-CPU time from
# /proc/PID/schedstat, read before the key and after its frame.  The
# start-up time is shown less the harness's own (script starting /bin/sh,
# which starts the program: about 1 ms), measured the same way with the
# shell's own printf in place of steerlab, and as CPU time to the first
# frame (which counts the /bin/sh that execs steerlab, a fraction of a
# ms), a figure that a loaded machine disturbs far less than the wall
# clock.

set -u

mode=${1:-}
steerlab=${2:-${STEERLAB:-./steerlab}}
runs=${TUI_RUNS:-5}
keys=${TUI_KEYS:-9}
mark=${TUI_MARK:-deg/g}	# text that shows the readouts are drawn
quiet_ms=50		# a gap this long ends a burst of output [ms]

case $mode in
startup|bytes|car) ;;
*)
	echo "usage: bench/tui.sh startup|bytes|car [STEERLAB]" >&2
	exit 2
	;;
esac
for p in tmux script; do
	if ! command -v "$p" >/dev/null 2>&1; then
		echo "tui.sh: skipped: $p is not installed" \
		    "(Debian: apt-get install tmux bsdutils)" >&2
		exit 0
	fi
done
if ! [ -x "$steerlab" ]; then
	echo "tui.sh: no steerlab binary at $steerlab" >&2
	exit 1
fi
case $steerlab in
/*) ;;
*) steerlab=$(pwd)/$steerlab ;;
esac

tmp=$(mktemp -d "${TMPDIR:-/tmp}/steerlab-tui.XXXXXX") || exit 1
nserver=0
sock=$tmp/tmux$nserver
pid= spid=
trap 'new_server; rm -rf "$tmp"' EXIT
trap 'exit 1' HUP INT TERM
export HOME="$tmp/home" XDG_STATE_HOME="$tmp/state" LC_ALL=C.UTF-8
mkdir -p "$HOME" "$XDG_STATE_HOME"
mkdir -m 700 "$XDG_STATE_HOME/steerlab"	# not a first start: no welcome
unset NO_COLOR COLUMNS LINES STEERLAB_RESTRICTED

# ms_now: the wall clock in milliseconds.
ms_now() {
	echo $(($(date +%s%N) / 1000000))
}

# median: the median of the numbers on stdin, one a line.
median() {
	sort -n | awk '{ v[NR] = $1 }
	    END { if (NR == 0) print "nan"; else if (NR % 2) print v[(NR + 1) / 2];
		else print (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}

# out_bytes: the bytes steerlab has written so far (the timing log's sum).
out_bytes() {
	awk '{ n += $2 } END { print n + 0 }' "$tmp/timing"
}

# settle: wait until the output has been quiet for quiet_ms (deadline 10 s).
settle() {
	last=$(out_bytes)
	since=$(ms_now)
	deadline=$((since + 10000))
	while :; do
		sleep 0.01
		now=$(ms_now)
		cur=$(out_bytes)
		if [ "$cur" != "$last" ]; then
			last=$cur
			since=$now
		elif [ $((now - since)) -ge "$quiet_ms" ]; then
			return 0
		fi
		if [ "$now" -ge "$deadline" ]; then
			echo "tui.sh: the output did not settle within 10 s" >&2
			return 1
		fi
	done
}

# new_server: end the tmux server, if any, and take a new socket for the
# next one: a server told to exit may still hold its socket for a moment,
# and a session started on it would go down with it.
new_server() {
	# script does not always end when its pane goes, and steerlab would
	# wait under it: end both.
	[ -z "$pid" ] && [ -s "$tmp/pid" ] && pid=$(cat "$tmp/pid")
	[ -n "$pid" ] && kill "$pid" 2>/dev/null
	[ -n "$spid" ] && kill "$spid" 2>/dev/null
	pid= spid=
	tmux -S "$sock" kill-server 2>/dev/null
	nserver=$((nserver + 1))
	sock=$tmp/tmux$nserver
}

# start: run steerlab at 80x24 under script in a fresh tmux server.
start() {
	new_server
	rm -f "$tmp/timing" "$tmp/typescript" "$tmp/pid"
	: >"$tmp/timing"
	tmux -S "$sock" -f /dev/null new-session -d -x 80 -y 24 \
	    "SHELL=/bin/sh TERM=screen script -f -q -T '$tmp/timing' \
	    -O '$tmp/typescript' -c 'echo \$\$ >\"$tmp/pid\"; exec \"$steerlab\"'" ||
	    return 1
	spid=$(tmux -S "$sock" display-message -p '#{pane_pid}' 2>/dev/null)
	deadline=$(($(ms_now) + 10000))
	while ! tmux -S "$sock" capture-pane -p 2>/dev/null |
	    grep -qF -- "$mark"; do
		if [ "$(ms_now)" -ge "$deadline" ]; then
			echo "tui.sh: no '$mark' on the screen within 10 s;" \
			    "the screen shows:" >&2
			tmux -S "$sock" capture-pane -p 2>/dev/null | head -n 24 >&2
			return 1
		fi
		sleep 0.01
	done
	settle || return 1
	pid=$(cat "$tmp/pid")
}

# harness_ms: the time script and /bin/sh take to print one byte, in ms.
harness_ms() {
	new_server
	: >"$tmp/timing"
	tmux -S "$sock" -f /dev/null new-session -d -x 80 -y 24 \
	    "SHELL=/bin/sh TERM=screen script -f -q -T '$tmp/timing' \
	    -O '$tmp/typescript' -c 'echo \$\$ >\"$tmp/pid\"; printf .; exec sleep 9'" ||
	    return 1
	deadline=$(($(ms_now) + 10000))
	while [ "$(out_bytes)" = 0 ]; do
		if [ "$(ms_now)" -ge "$deadline" ]; then
			echo "tui.sh: script printed nothing within 10 s" >&2
			return 1
		fi
		sleep 0.01
	done
	awk 'NR == 1 { printf "%.2f\n", $1 * 1000 }' "$tmp/timing"
	new_server
	return 0
}

# first_frame_ms: the end of the first burst of output, in ms since start.
first_frame_ms() {
	awk -v q="$quiet_ms" '{ t += $1; if (NR > 1 && $1 * 1000 >= q) exit; end = t }
	    END { printf "%.2f\n", end * 1000 }' "$tmp/timing"
}

# cpu_ns: steerlab's on-CPU time so far [ns], from the scheduler's exact
# sum (in ms with ns digits) where the kernel shows it, else schedstat.
cpu_ns() {
	awk '/^se.sum_exec_runtime/ { printf "%.0f\n", $3 * 1e6; f = 1; exit }
	    END { if (!f) exit 1 }' "/proc/$pid/sched" 2>/dev/null ||
	    cut -d ' ' -f 1 "/proc/$pid/schedstat"
}

# key KEY...: send keys, wait for the frame; sets kbytes and kcpu [ns].
key() {
	b0=$(out_bytes)
	c0=$(cpu_ns)
	tmux -S "$sock" send-keys "$@"
	settle || return 1
	kbytes=$(($(out_bytes) - b0))
	kcpu=$(($(cpu_ns) - c0))
}

# quit: leave steerlab and the tmux server.
quit() {
	tmux -S "$sock" send-keys q 2>/dev/null
	new_server
}

if [ "$mode" = startup ]; then
	: >"$tmp/starts"
	: >"$tmp/startcpu"
	i=0
	while [ "$i" -lt "$runs" ]; do
		start || exit 1
		first_frame_ms >>"$tmp/starts"
		cpu_ns >>"$tmp/startcpu"
		if [ "$i" = 0 ]; then
			frame0=$(out_bytes)
			hwm0=$(sed -n 's/^VmHWM:[[:space:]]*//p' "/proc/$pid/status")
			key + || exit 1
			hwm1=$(sed -n 's/^VmHWM:[[:space:]]*//p' "/proc/$pid/status")
		fi
		quit
		i=$((i + 1))
	done
	: >"$tmp/harness"
	i=0
	while [ "$i" -lt "$runs" ]; do
		harness_ms >>"$tmp/harness" || exit 1
		i=$((i + 1))
	done
	total=$(median <"$tmp/starts")
	harness=$(median <"$tmp/harness")
	echo "TUI at 80x24: start to first finished frame, median of $runs:" \
	    "$(echo "$total $harness" | awk '{ printf "%.2f", $1 - $2 }') ms" \
	    "($total ms less $harness ms for script and sh to start it;" \
	    "$frame0 bytes)"
	echo "TUI at 80x24: CPU from exec to first finished frame, median of" \
	    "$runs: $(median <"$tmp/startcpu" | awk '{ printf "%.2f", $1 / 1e6 }') ms"
	echo "TUI at 80x24: peak memory (VmHWM) $hwm0 after start," \
	    "$hwm1 after a change"
	exit 0
fi

if [ "$mode" = car ]; then
	secs=${TUI_CAR_S:-5}
	start || exit 1
	tmux -S "$sock" send-keys ":law ${TUI_CAR_LAW:-zs}" Enter
	settle || exit 1
	tmux -S "$sock" send-keys c
	sleep 1
	n0=$(wc -l <"$tmp/timing")
	c0=$(cpu_ns)
	t0=$(ms_now)
	sleep "$secs"
	c1=$(cpu_ns)
	t1=$(ms_now)
	n1=$(wc -l <"$tmp/timing")
	quit
	# the chunks written in between, cut into frames at gaps of 50 ms
	sed -n "$((n0 + 1)),${n1}p" "$tmp/timing" | awk -v q="$quiet_ms" \
	    -v ms=$((t1 - t0)) -v cpu=$((c1 - c0)) -v law="${TUI_CAR_LAW:-zs}" '
	    { if (NR == 1 || $1 * 1000 >= q) { if (b > 0) { f++; tot += b
		if (b > mx) mx = b }; b = 0 } b += $2 }
	    END { if (b > 0) { f++; tot += b; if (b > mx) mx = b }
		if (f == 0) { print "tui.sh: the car did not move" > "/dev/stderr"; exit 1 }
		printf "TUI at 80x24, car view, law " law ": %.1f frames a second, %.0f bytes " \
		    "a frame (largest %d), CPU %.2f%% of one core\n", \
		    f * 1000 / ms, tot / f, mx, 100 * cpu / (ms * 1e6) }'
	exit
fi

start || exit 1
screen0=$(tmux -S "$sock" capture-pane -p)
: >"$tmp/change.b"
: >"$tmp/change.c"
: >"$tmp/full.b"
: >"$tmp/full.c"
i=0
while [ "$i" -lt "$keys" ]; do
	# Alternate + and - so that the value stays near its start.
	if [ $((i % 2)) = 0 ]; then k=+; else k=-; fi
	key "$k" || exit 1
	echo "$kbytes" >>"$tmp/change.b"
	echo "$kcpu" >>"$tmp/change.c"
	if [ "$i" = 0 ] && [ "$(tmux -S "$sock" capture-pane -p)" = "$screen0" ]; then
		echo "tui.sh: '+' changed nothing on the screen" >&2
		exit 1
	fi
	key C-l || exit 1
	echo "$kbytes" >>"$tmp/full.b"
	echo "$kcpu" >>"$tmp/full.c"
	i=$((i + 1))
done
quit
change=$(median <"$tmp/change.b")
full=$(median <"$tmp/full.b")
echo "TUI at 80x24: one parameter change writes $change bytes," \
    "a full repaint (Ctrl-L) $full bytes:" \
    "$(echo "$change $full" | awk '{ printf "%.1f%%", ($2 > 0 ? 100 * $1 / $2 : 0) }')" \
    "of a repaint (median of $keys)"
echo "TUI at 80x24: CPU from key to finished frame:" \
    "$(median <"$tmp/change.c" | awk '{ printf "%.0f", $1 / 1000 }') us" \
    "for a change, $(median <"$tmp/full.c" | awk '{ printf "%.0f", $1 / 1000 }') us" \
    "for a full repaint"
