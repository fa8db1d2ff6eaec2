#!/bin/sh
# cli-octave.sh -- export octave writes a script that recomputes what was
# computed (the step, the sweep, the test rows, the frequency band) with
# Octave's control package and prints steerlab's table again: every line
# it prints must be one steerlab printed, and its numbers must agree with
# steerlab's own.  Needs octave-cli and the control package (Debian:
# octave, octave-control); skipped with the reason when either is absent.

. "${srcdir:-.}/tests/lib.sh"

if ! command -v octave-cli >/dev/null 2>&1; then
	echo "1..0 # SKIP octave-cli is not installed (Debian: octave)"
	exit 0
fi
if ! octave-cli -q --eval 'pkg load control' >/dev/null 2>&1; then
	echo "1..0 # SKIP the Octave control package is not installed (Debian: octave-control)"
	exit 0
fi

# Every case is exported first, then all scripts run in one Octave (its
# start with the control package takes a second or two), each after a
# line "@@@ N", and the output is cut up again.
n=0
# case NAME CMDS [nocompare]: run CMDS and export octave to x$n.m.
case_() {
	n=$((n + 1))
	run -c "$2; export octave $T/x$n.m"
	printf '%s\n' "$out" | grep -v '^exported ' >"$T/steer$n"
	echo "$rc" >"$T/rc$n"
	printf '%s\n' "$1" >"$T/name$n"
	printf '%s\n' "${3:-}" >"$T/opt$n"
}

case_ "step of two laws" 'law const 0.2; step --no-plot --vs front'
case_ "step with delay, lag and zero sideslip" \
    'law front delay 0.1 lag 0.05; step all --no-plot --vs zs'
# A diverging response has no steady state: dcgain is not used, none
# is printed (not r at the end of the plot, 49.4 deg/s).
case_ "unstable step" \
    'preset oversteer; set u 40; law front delay 0.1; step --no-plot'
unstable=$n
case_ "well-damped step that overshoots" \
    'preset oversteer; set u 4; law const 0.9; step r --no-plot'
damped=$n
# The README's example: the sweep is what is exported.
case_ "sweep over u with --vs" 'sweep u 5 40 8 --vs zs --no-plot'
sweep=$n
case_ "sweep past rows with no k" 'law phase; sweep u 1 10 4 --no-plot'
case_ "sweep over df with feedback and lag" \
    'law const 0.2 feedback 0.1 lag 0.05; sweep df 1 5 3 --no-plot'
case_ "sweep into instability" \
    'preset oversteer; law front delay 0.1; sweep u 10 40 4 --no-plot'
case_ "constant-speed test" 'test constant-speed 25 --vs zs --no-plot'
case_ "constant-radius test with rows without k" \
    'law phase; test constant-radius 10 --no-plot'
case_ "frequency band" 'freq 0.1 5 6 --vs zs --no-plot'
case_ "step against a pinned car" \
    'set Cf 4e-6; law zs; pin soft; preset table1; law front; step all --no-plot --vs soft'
case_ "frequency band against a pinned car" \
    'set Cr 3e-6; pin rear; set Cr 0; freq 0.1 5 6 --vs rear --no-plot'
case_ "one frequency, delay, lag and feedback" \
    'law front delay 0.1 lag 0.05 feedback 0.1; freq 1' nocompare
# The poles again with eig(): zero sideslip's are front steer's, the lag
# adds one of its own, feedback moves them.
case_ "root locus of three laws, with a lag" \
    'locus 1 60 12 --no-plot --vs zs --vs "const 0.2 feedback 0.1 lag 0.05"'
locus=$n
# Past u_crit a real pole is right of 0: wn and zeta are none.
case_ "root locus past u_crit" 'preset oversteer; locus --no-plot'
ucrit=$n
case_ "root locus of a pair that goes unstable" \
    'law const 0.17071 feedback -0.114; locus 50 60 21 --no-plot'

i=1
: >"$T/cases.m"
while [ $i -le $n ]; do
	printf '%s\n' "fprintf('@@@ $i\\n');" "try" "  source('$T/x$i.m');" \
	    "catch e" "  fprintf('error: %s\\n', e.message);" "end" \
	    "clear -x steerlab_noplot" >>"$T/cases.m"
	i=$((i + 1))
done
(cd "$T" && octave-cli -q --eval "steerlab_noplot = 1; source('$T/cases.m')") \
    >"$T/oct" 2>"$T/octerr"
awk -v d="$T" '/^@@@ / { f = d "/oct" $2; next } f != "" { print > f }' \
    "$T/oct"

i=1
while [ $i -le $n ]; do
	st=0
	[ "$(cat "$T/rc$i")" -eq 0 ] && [ -f "$T/oct$i" ] || st=1
	touch "$T/oct$i"
	grep -v '^largest difference in ' "$T/oct$i" >"$T/octtab$i"
	[ -s "$T/octtab$i" ] || st=1
	# every table line Octave printed is a line steerlab printed
	missing=$(grep -vxF -f "$T/steer$i" "$T/octtab$i")
	[ -z "$missing" ] || st=1
	# and the numbers agree
	big=$(awk '/^largest difference in / { v = $(NF - 1) + 0;
	    if (!(v <= 1e-6)) print }' "$T/oct$i")
	[ -z "$big" ] || st=1
	grep -q '^largest difference in ' "$T/oct$i" ||
	    [ "$(cat "$T/opt$i")" = nocompare ] || st=1
	! grep -q 'none in different rows' "$T/oct$i" || st=1
	ok $st "$(cat "$T/name$i"): Octave's table is steerlab's"
	[ $st -eq 0 ] || diag "missing from steerlab: $missing" "$big" \
	    "$(cat "$T/oct$i")" "$(cat "$T/octerr")"
	i=$((i + 1))
done

grep -q '^  front delay 0.1 s  *none  *none' "$T/oct$unstable"
ok $? "unstable step: the steady state is none, not the last sample"
grep -q '19.86$' "$T/oct$damped"
ok $? "Octave finds the 19.86% overshoot at zeta = 1.013 too"
grep -q "^the lag's pole: -20 1/s at every speed$" "$T/oct$locus" &&
    [ "$(grep -c '^  *1  *-74.6  *-119.2  *94.3  *1.028  *yes$' \
    "$T/oct$locus")" -eq 2 ]
ok $? "locus: eig finds the lag's pole, and zero sideslip's poles are front's"
grep -q '^ *40  *0.2312  *-3.702  *none  *none  *no$' "$T/oct$ucrit"
ok $? "locus: a real pole right of 0 at 40 m/s, no wn or zeta"
grep -qxF "x = [5 10 15 20 25 30 35 40]';" "$T/x$sweep.m" &&
    grep -q '^by law:' "$T/oct$sweep"
ok $? "sweep: the script recomputes the sweep's rows, not a step"

# With no display and without steerlab_noplot, each kind of script still
# ends cleanly: no figure where Octave cannot draw one (octave-cli has no
# graphics toolkit), and no history saved where its folder is missing
# (HOME is new here), which Octave 7 reports on leaving as "error:
# ignoring const execution_exception& while preparing to exit".
for c in 'step --no-plot' 'sweep u 5 40 4 --no-plot' \
    'test constant-speed 25 --no-plot' 'freq 0.1 5 3 --no-plot' \
    'drive lane-change --no-plot' \
    'set tyre fiala; drive lane-change --no-plot' \
    'drive iso3888-1 --no-plot'; do
	run -c "$c; export octave $T/nd.m"
	(cd "$T" && env -u DISPLAY -u WAYLAND_DISPLAY octave-cli -q nd.m) \
	    >"$T/ndout" 2>"$T/nderr"
	st=$?
	[ $st -eq 0 ] && ! grep -q 'error:' "$T/nderr" && [ -s "$T/ndout" ]
	ok $? "$c: the script exits 0 with no display, no error"
	[ $st -eq 0 ] || diag "exit $st" "$(cat "$T/nderr")"
done

tap_done
