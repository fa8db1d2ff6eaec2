#!/bin/sh
# compare-octave.sh -- the Figure 8 sweep of SAE 880643 in steerlab and in
# GNU Octave with its control package, each as a whole process: check that
# both give the same 90% response times of r and Ay to 1 ms on every row,
# and print the ratio of the median whole-process times, wall clock and
# CPU (user + system; the steadier figure on a loaded machine).
#
# The sweep: Table 1 at 25 m/s, three laws (front, zero sideslip, honda)
# x 400 front steer amplitudes from 0.1 to 4 deg.  Octave runs
# bench/fig8_sweep.m (ss, step, dcgain) on a 1 ms grid, the same 2501
# samples over 2.5 s that steerlab draws, and again on a 10 ms grid, the
# coarsest on which its interpolated crossings still agree to well under
# 1 ms, so that the ratio is shown against the cheaper Octave run too.
#
# Usage: bench/compare-octave.sh [STEERLAB]
#	STEERLAB	the steerlab binary (default $STEERLAB, else ./steerlab)
# Environment: SL_RUNS (default 5) and OCT_RUNS (default 3) runs of each,
# OCT_DTS (default "0.001 0.01") the Octave grid steps [s].
#
# Octave is needed only here.  Run as root with apt-get, the script
# installs the Debian packages octave and octave-control itself; otherwise
# it names them and skips the comparison (exit 0).  Exit 1 when a response
# time differs by 1 ms or more, or either side fails.

set -u

here=$(cd "$(dirname "$0")" && pwd)
steerlab=${1:-${STEERLAB:-./steerlab}}
sl_runs=${SL_RUNS:-5}
oct_runs=${OCT_RUNS:-3}
oct_dts=${OCT_DTS:-0.001 0.01}
one='sweep df 0.1 4 400 --no-plot'
sweep="law front; $one; law zs; $one; law honda; $one"
octave="octave-cli --no-init-file --no-history --quiet"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/steerlab-cmp.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' HUP INT TERM

# say MESSAGE: a line on stderr, prefixed with the script's name.
say() {
	echo "compare-octave: $*" >&2
}

# have_octave: is octave-cli there with the control package?
have_octave() {
	command -v octave-cli >/dev/null 2>&1 &&
	    $octave --eval 'pkg load control' >/dev/null 2>&1
}

# timed OUT ERR CMD...: run CMD with stdout to OUT and stderr to ERR and
# print its wall-clock and CPU (user + system) time in ms, through bash's
# time keyword (getrusage of the child); CMD's exit status is returned.
timed() {
	t_out=$1
	t_err=$2
	shift 2
	OUT=$t_out ERR=$t_err bash -c 'TIMEFORMAT="%3R %3U %3S"
	    { time "$@" >"$OUT" 2>"$ERR"; } 2>"$OUT.time"; rc=$?
	    awk "{ print \$1 * 1000, (\$2 + \$3) * 1000 }" "$OUT.time"
	    exit $rc' timed "$@"
}

# median: the median of the numbers on stdin, one a line.
median() {
	sort -n | awk '{ v[NR] = $1 }
	    END { if (NR % 2) print v[(NR + 1) / 2];
		else print (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}

if ! [ -x "$steerlab" ]; then
	say "no steerlab binary at $steerlab (build it, or give its path)"
	exit 1
fi

if ! have_octave; then
	if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
		say "installing octave and octave-control (for the benchmark only)"
		export DEBIAN_FRONTEND=noninteractive
		if ! { apt-get update -qq &&
		    apt-get install -y -qq --no-install-recommends \
		    octave octave-control; } >"$tmp/apt.log" 2>&1; then
			tail -n 5 "$tmp/apt.log" >&2
			say "skipped: installing octave octave-control failed"
			exit 0
		fi
	fi
	if ! have_octave; then
		say "skipped: GNU Octave with its control package is not installed."
		say "to compare, install as root:" \
		    "apt-get install --no-install-recommends octave octave-control"
		exit 0
	fi
fi

# steerlab_table FILE: steerlab's sweep output as rows of
#	law df k t90_r t90_Ay
# reading each table's columns by the names in its header line.
steerlab_table() {
	awk '
	BEGIN { nlaw = split("front zs honda", law, " "); t = 0 }
	{
		for (i = 1; i <= NF; i++) {
			h = $i
			sub(/\[.*$/, "", h)
			if (h == "t90_r") {
				t++
				delete c
				nf = NF
				for (j = 1; j <= NF; j++) {
					h = $j
					sub(/\[.*$/, "", h)
					c[h] = j
				}
				next
			}
		}
	}
	t > 0 && NF == nf && $1 ~ /^-?[0-9.]+$/ && ("t90_Ay" in c) && ("k" in c) &&
	    ("df" in c) {
		print (t <= nlaw ? law[t] : "law" t), $c["df"], $c["k"],
		    $c["t90_r"], $c["t90_Ay"]
	}' "$1"
}

# sl_time: run steerlab's sweep sl_runs times, keeping the first table,
# and set sl_wall and sl_cpu to the medians [ms].  It runs again after
# each set of Octave runs, so that each ratio compares times taken close
# together on a machine whose load may change.
sl_time() {
	: >"$tmp/sl.ms"
	i=0
	while [ "$i" -lt "$sl_runs" ]; do
		if ! timed "$tmp/sl.out" "$tmp/sl.err" "$steerlab" -c "$sweep" \
		    >>"$tmp/sl.ms"; then
			cat "$tmp/sl.err" >&2
			say "steerlab failed on: $sweep"
			exit 1
		fi
		[ "$i" = 0 ] && cp "$tmp/sl.out" "$tmp/sl.first"
		i=$((i + 1))
	done
	sl_wall=$(cut -d ' ' -f 1 "$tmp/sl.ms" | median)
	sl_cpu=$(cut -d ' ' -f 2 "$tmp/sl.ms" | median)
}

sl_time
steerlab_table "$tmp/sl.first" >"$tmp/sl.rows"
nrows=$(wc -l <"$tmp/sl.rows")
if [ "$nrows" != 1200 ]; then
	say "steerlab's sweep gave $nrows rows, not 1200; its output began:"
	head -n 20 "$tmp/sl.first" >&2
	exit 1
fi

status=0
sh "$here/machine.sh"
echo "octave: $($octave --eval 'disp(version)' 2>/dev/null)," \
    "control $($octave --eval 'pkg load control; v = pkg("list", "control"); disp(v{1}.version)' 2>/dev/null)"
printf 'steerlab: whole process, median of %d: %.1f ms wall, %.1f ms CPU (%s)\n' \
    "$sl_runs" "$sl_wall" "$sl_cpu" "$steerlab"

for dt in $oct_dts; do
	: >"$tmp/oct.ms"
	i=0
	while [ "$i" -lt "$oct_runs" ]; do
		if ! timed "$tmp/oct.out" "$tmp/oct.err" $octave \
		    "$here/fig8_sweep.m" "$dt" >>"$tmp/oct.ms"; then
			cat "$tmp/oct.err" >&2
			say "octave failed on bench/fig8_sweep.m $dt"
			exit 1
		fi
		i=$((i + 1))
	done
	sl_time
	printf 'steerlab: again, median of %d: %.1f ms wall, %.1f ms CPU\n' \
	    "$sl_runs" "$sl_wall" "$sl_cpu"
	oct_wall=$(cut -d ' ' -f 1 "$tmp/oct.ms" | median)
	oct_cpu=$(cut -d ' ' -f 2 "$tmp/oct.ms" | median)
	grep -v '^#' "$tmp/oct.out" >"$tmp/oct.rows"

	# Row by row: same law and amplitude, t90 of r and Ay within 1 ms.
	paste -d ' ' "$tmp/sl.rows" "$tmp/oct.rows" | awk -v dt="$dt" '
	function abs(x) { return x < 0 ? -x : x }
	{
		n++
		if ($1 != $6 || abs($2 - $7) > 1e-3) {
			printf "row %d: steerlab %s %s deg, octave %s %s deg\n",
			    n, $1, $2, $6, $7
			bad++
			next
		}
		dk = abs($3 - $8)
		if (dk > mk) mk = dk
		for (j = 0; j < 2; j++) {
			s = $(4 + j); o = $(9 + j)
			if (s == "none" || o == "NaN") {
				if (!(s == "none" && o == "NaN")) {
					printf "row %d (%s %s deg): t90_%s steerlab %s, octave %s\n",
					    n, $1, $2, j ? "Ay" : "r", s, o
					bad++
				}
				continue
			}
			d = abs(s - o)
			if (d > md[j]) md[j] = d
			if (d >= 1e-3) {
				printf "row %d (%s %s deg): t90_%s steerlab %s s, octave %s s\n",
				    n, $1, $2, j ? "Ay" : "r", s, o
				bad++
			}
		}
	}
	END {
		printf "check at the %g ms grid: %d rows, t90 within 1 ms: %s " \
		    "(largest differences: t90_r %.3f ms, t90_Ay %.3f ms, k %.1e)\n",
		    dt * 1e3, n, bad ? "NO, " bad " differ" : "yes",
		    md[0] * 1e3, md[1] * 1e3, mk
		exit bad ? 1 : 0
	}' || status=1
	printf 'octave, %g ms grid: whole process, median of %d: %.2f s wall, %.2f s CPU\n' \
	    "$(echo "$dt" | awk '{ print $1 * 1e3 }')" "$oct_runs" \
	    "$(echo "$oct_wall" | awk '{ print $1 / 1e3 }')" \
	    "$(echo "$oct_cpu" | awk '{ print $1 / 1e3 }')"
	echo "$oct_wall $sl_wall $oct_cpu $sl_cpu" | awk -v dt="$dt" '{
	    printf "ratio, %g ms grid: steerlab is %.0f times faster than Octave" \
		" (wall), %.0f times (CPU)\n", dt * 1e3, $1 / $2, $3 / $4 }'
done
exit "$status"
