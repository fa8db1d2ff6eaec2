#!/bin/sh
# cli-octave-drive.sh -- export octave of a drive drives it again in
# Octave: lsim() of (7) on the linear tyre, ode45() of the nonlinear
# equations on the Fiala tyre (every shape, --vs laws, delay, lag,
# feedback, compliance, a steer law's table, a sliding rear axle), and a
# course run with the driver's steer integrated beside the car.  Every
# line the script prints of its own is one steerlab printed, and each
# peak agrees with steerlab's to 1e-6 of it, a drive's end point to 1e-6
# m and 1e-6 deg, a course run's end to 1e-6 s.  Needs octave-cli, and
# the control package for the linear tyre (Debian: octave,
# octave-control); skipped with the reason where they are absent.

. "${srcdir:-.}/tests/lib.sh"

if ! command -v octave-cli >/dev/null 2>&1; then
	echo "1..0 # SKIP octave-cli is not installed (Debian: octave)"
	exit 0
fi
control=1
octave-cli -q -H --eval 'pkg load control' >/dev/null 2>&1 || control=0

n=0
# case NAME CMDS: drive with CMDS and export octave to x$n.m.
case_() {
	case "$2" in
	*fiala*) ;;
	*) [ $control -eq 1 ] || return 0 ;;
	esac
	n=$((n + 1))
	run -c "$2; export octave $T/x$n.m"
	printf '%s\n' "$out" | grep -v '^exported ' >"$T/steer$n"
	echo "$rc" >"$T/rc$n"
	printf '%s\n' "$1" >"$T/name$n"
}

F='set tyre fiala'
case_ "linear tyre, lane change" 'drive lane-change --no-plot'
case_ "linear tyre, step beside zero sideslip" \
    'preset table1-comp; drive step --no-plot --vs zs'
case_ "linear tyre, sine with delay, lag and feedback" \
    'law const 0.2 delay 0.1 lag 0.05 feedback 0.1; drive sine 1 2 --no-plot'
case_ "linear tyre, ramp beside a delayed law" \
    "drive ramp 20 --no-plot --vs 'const 0.3 delay 0.05'"
case_ "linear tyre, Honda's table on a lane change" \
    'law honda; drive lane-change 3 --no-plot'
case_ "linear tyre, a steer table beside Honda's on a sine" \
    'law steer-table 0:0 5:1 10:1.5; drive sine 0.5 2 --no-plot --vs honda'
case_ "fiala tyre, lane change at 0.66 g" \
    "$F; set df 4 deg; drive lane-change --no-plot"
case_ "fiala tyre, compliance, step beside zero sideslip" \
    "preset table1-comp; $F; set df 2 deg; drive step --no-plot --vs zs"
case_ "fiala tyre, sine with delay, lag and feedback" \
    "$F; set df 3 deg; law const 0.2 delay 0.05 lag 0.1 feedback 0.05; drive sine 0.5 2 --no-plot"
case_ "fiala tyre, Honda's table on a ramp" \
    "$F; set df 5 deg; drive ramp 10 --no-plot --vs honda"
case_ "fiala tyre, the rear axle slides" \
    "$F; set mu_r 0.8; set df 3 deg; drive lane-change 2 --time 4 --no-plot"
case_ "course: ISO 3888-1, linear tyre, the driver in the loop" \
    'drive iso3888-1 --no-plot'
case_ "course: ISO 3888-1, fiala tyre beside zero sideslip" \
    "$F; set u 16; drive iso3888-1 --no-plot --vs zs"
case_ "course: ISO 3888-1, a law with a rear delay: a delay equation" \
    'set u 16; law const 0.2 delay 0.1; drive iso3888-1 --no-plot'
case_ "course: ISO 3888-2, margin line, lag and feedback, Honda's spins" \
    "$F; set u 18; law const 0.2 lag 0.05 feedback 0.05; drive iso3888-2 --line margin --no-plot --vs honda"
if [ $n -eq 0 ]; then
	echo "1..0 # SKIP no case to run"
	exit 0
fi
[ $control -eq 1 ] || diag "the Octave control package is not installed" \
    "(Debian: octave-control): the linear tyre's cases are skipped"

i=1
: >"$T/cases.m"
while [ $i -le $n ]; do
	printf '%s\n' "fprintf('@@@ $i\\n');" "try" "  source('$T/x$i.m');" \
	    "catch e" "  fprintf('error: %s\\n', e.message);" "end" \
	    "clear -x steerlab_noplot" >>"$T/cases.m"
	i=$((i + 1))
done
(cd "$T" && env -u DISPLAY octave-cli -q -H --eval \
    "steerlab_noplot = 1; source('$T/cases.m')") >"$T/oct" 2>"$T/octerr"
awk -v d="$T" '/^@@@ / { f = d "/oct" $2; next } f != "" { print > f }' \
    "$T/oct"

i=1
while [ $i -le $n ]; do
	st=0
	[ "$(cat "$T/rc$i")" -eq 0 ] && [ -f "$T/oct$i" ] || st=1
	touch "$T/oct$i"
	grep -v '^largest difference in \|^steerlab ' "$T/oct$i" \
	    >"$T/octtab$i"
	[ -s "$T/octtab$i" ] || st=1
	# every line of its own is a line steerlab printed
	missing=$(grep -vxF -f "$T/steer$i" "$T/octtab$i")
	[ -z "$missing" ] || st=1
	# and the numbers agree
	# (a drive: the peaks, the end point and heading; a course run: the
	# peaks and when it ended)
	big=$(awk '/^largest difference in / { n++; if (!($(NF - 1) <= 1e-6)) print }
	    /^largest difference in the peaks/ { p++ }
	    END { if (n < 2 || p != 1) print "found", n + 0, "differences" }' \
	    "$T/oct$i")
	[ -z "$big" ] || st=1
	ok $st "$(cat "$T/name$i"): Octave drives it again and agrees"
	[ $st -eq 0 ] || diag "missing from steerlab: $missing" "$big" \
	    "$(cat "$T/oct$i")" "$(cat "$T/octerr")"
	i=$((i + 1))
done

tap_done
