#!/bin/sh
# cli-test.sh -- the virtual test procedures: slopes and recovered K
# against (11), (17), (19)/(27) and (18) computed here in awk for the
# Table 1 car, plots in ASCII and UTF-8, and bad arguments.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1

REF='BEGIN {
	M = 1360; a = 1.113; b = 1.427; I = 2500; Caf = 61170; Car = 76470
	g = 9.81; pi = atan2(0, -1); L = a + b; d = 180 / pi
	K = (M * g * b / L / Caf - M * g * a / L / Car) * d	# (11) [deg/g]
}
function zsk(uu) {
	return (-b + M * a * uu * uu / (Car * L)) / \
	    (a + M * b * uu * uu / (Caf * L))
}
function gl(uu) { return g * L / (uu * uu) * d }		# [deg/g]
function off(x, y, tol) { return x - y > tol * y || y - x > tol * y }
function offabs(x, y, tol) { return x - y > tol || y - x > tol }'

# slope NAME: a fitted slope of the last output; kfit, k11: the two K.
slope() {
	printf '%s\n' "$out" | sed -n "s/.*slopes fitted.*$1 = \([^,]*\).*/\1/p" |
	    head -1
}
kfit() {
	printf '%s\n' "$out" | sed -n 's/.*K from this test = \([^ ]*\) deg\/g.*/\1/p' |
	    head -1
}
k11() {
	printf '%s\n' "$out" | sed -n 's/.*K from (11).* = \([^ ]*\) deg\/g.*/\1/p' |
	    head -1
}

# verify NAME AWK-CONDITION-PRINTING-PROBLEMS
verify() {
	res=$(awk -v sdf="$(slope 'd(df)')" -v snet="$(slope 'd(df-dr)')" \
	    -v slr="$(slope 'd(L\/R)')" -v kf="$(kfit)" -v k11="$(k11)" \
	    "$REF
	    BEGIN { $2 }")
	if [ "$rc" -eq 0 ] && [ -z "$res" ] && [ -n "$(kfit)" ]; then
		ok 0 "$1"
	else
		ok 1 "$1"
		diag "$res" "$err" "$out"
	fi
}

run -c 'test constant-speed 25 --no-plot'
verify "constant speed 25 m/s, front: d(df) = gL/u^2 + K (17)" '
	if (off(sdf, gl(25) + K, 1e-3)) print "d(df)", sdf, "want", gl(25) + K
	if (off(kf, K, 1e-3)) print "K fit", kf, "want", K
	if (off(k11, K, 1e-3)) print "K (11)", k11, "want", K'
check "constant speed, front: names (17)" has "by (17)"
check "constant speed: table has 11 rows" \
    [ "$(printf '%s\n' "$out" | awk '$1 ~ /^0/ && NF == 7' | wc -l)" -eq 11 ]

run -c 'law zs; test speed 90 km/h --no-plot'
verify "constant speed 25 m/s, zs: d(df) (1 - k) = gL/u^2 + K (27)" '
	k = zsk(25)
	if (off(sdf, (gl(25) + K) / (1 - k), 1e-3)) print "d(df)", sdf, "want", (gl(25) + K) / (1 - k)
	if (off(snet, gl(25) + K, 1e-3)) print "d(df-dr)", snet, "want", gl(25) + K
	if (off(kf, K, 1e-3)) print "K fit", kf, "want", K'
if has "by (19)" && has "by (27)"; then ok 0 "constant speed, zs: names (19) and (27)"
else ok 1 "constant speed, zs: names (19) and (27)"; fi

run -c 'test constant-radius 100 --no-plot'
verify "constant radius 100 m, front: d(df) = K (15)" '
	if (off(sdf, K, 1e-3)) print "d(df)", sdf, "want", K
	if (offabs(slr, 0, 1e-6)) print "d(L/R)", slr, "want 0"
	if (off(kf, K, 1e-3)) print "K fit", kf, "want", K'
check "constant radius, front: names (15)" has "by (15)"

run -c 'law honda; test constant-steer 2.5 --no-plot'
verify "constant steer 2.5 deg, honda: d(L/R) = -K (Figure 6)" '
	if (off(-slr, K, 1e-3)) print "d(L/R)", slr, "want", -K
	if (offabs(snet, 0, 1e-6)) print "d(df-dr)", snet, "want 0"
	if (off(kf, K, 1e-3)) print "K fit", kf, "want", K'

# Plots: Figure 5 (df against Ay/g, zs against front), Figure 6 (L/R).
run -c 'law zs; test constant-speed 25 --vs front'
check "Figure 5: exit 0" [ "$rc" -eq 0 ]
check "Figure 5: plots df" has "df [deg]"
check "Figure 5: the second law's table" has "the same test, law front"
braille=$(printf '\342\240')
check "Figure 5: UTF-8 braille" has "$braille"
run --ascii -c 'law honda; test constant-steer 2.5 --vs front'
check "Figure 6: plots L/R" has "L/R [deg]"
check "Figure 6 --ascii: only ASCII bytes" \
    sh -c '! LC_ALL=C grep -q "[^ -~]" "$1"' sh "$T/out"
run -c 'test constant-radius 50 --plot net --ascii'
check "--plot net: df-dr plotted" has "df-dr [deg]"

bad 'test constant-mass 3' "unknown test 'constant-mass'"
bad 'test constant-radius -5' "R must be > 0 m"
bad 'test constant-radius 0' "R must be > 0 m"
bad 'test constant-speed 25 kg' "unknown unit 'kg'"
bad 'test constant-speed abc' "U: bad number"
bad 'test constant-steer 2 --plot xyz' "unknown column 'xyz'"
bad 'test constant-steer 2 --vs nosuch' "unknown law"
bad 'test constant-speed' "usage"

"$STEERLAB" -c 'law zs; test constant-speed 25 --vs front' >"$T/a" 2>&1
"$STEERLAB" -c 'law zs; test constant-speed 25 --vs front' >"$T/b" 2>&1
check "deterministic output" cmp -s "$T/a" "$T/b"

tap_done
