#!/bin/sh
# cli-sweep.sh -- the sweep command: rows against equations (1), (8), (9)
# and (41) computed here in awk, the rear angle dr = k df of Figure 1,
# units on input, the plotted column, overlays, plots in ASCII and UTF-8,
# and bad arguments.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1

REF=$(cat <<'EOF'
# Table 1 and the closed forms: k of the zero-sideslip law (1), r_ss (8)
# [deg/s], Ay_ss (9) [g] and t* (41) [s] for ratio k at speed uu, df [deg].
BEGIN {
	M = 1360; a = 1.113; b = 1.427; I = 2500; Caf = 61170; Car = 76470
	g = 9.81; pi = atan2(0, -1); L = a + b
	K = M * g * b / L / Caf - M * g * a / L / Car
	Q = b * Car / (a * Caf)
}
function zsk(uu) {
	return (-b + M * a * uu * uu / (Car * L)) / \
	    (a + M * b * uu * uu / (Caf * L))
}
function rss(uu, k, d) { return uu * d * (1 - k) / (L + K * uu * uu / g) }
function ayss(uu, k, d) { return uu * rss(uu, k, d) * pi / 180 / g }
function tstar(uu, k, d,    r0) {
	r0 = uu * d * pi / 180 / (L + K * uu * uu / g)
	return r0 / (a * Caf * d * pi / 180 / I) * (1 - k) / (1 - Q * k)
}
function rel(x, y) { return (x - y) / (y == 0 ? 1 : y) }
function bad(x, y, tol) { return rel(x, y) > tol || rel(x, y) < -tol }
EOF
)

# rows: the numeric rows of the last table (first field a number).
rows() {
	printf '%s\n' "$out" | awk '$1 ~ /^-?[0-9]/ && NF == 8'
}

# zero sideslip against speed: k, t*, r_ss, Ay_ss on every row.
run -c 'law zs; sweep u 10 40 7 --no-plot'
check "sweep u: exit 0" [ "$rc" -eq 0 ]
check "sweep u: header" has "t90_Ay"
check "sweep u: 7 rows" [ "$(rows | wc -l)" -eq 7 ]
res=$(rows | awk "$REF"'
    { u = $1; k = zsk(u)
	if (bad($2, k, 2e-3)) print "k at", u, $2, "want", k
	if (bad($3, tstar(u, k, 1), 2e-3)) print "t* at", u, $3, "want", tstar(u, k, 1)
	if (bad($6, rss(u, k, 1), 2e-3)) print "r_ss at", u, $6, "want", rss(u, k, 1)
	if (bad($7, ayss(u, k, 1), 2e-3)) print "Ay_ss at", u, $7, "want", ayss(u, k, 1) }')
if [ -z "$res" ] && [ "$(rows | wc -l)" -eq 7 ]; then
	ok 0 "sweep u, law zs: k (1), t* (41), r_ss (8), Ay_ss (9)"
else
	ok 1 "sweep u, law zs: k (1), t* (41), r_ss (8), Ay_ss (9)"
	diag "$res"
fi
check "sweep u: speeds 10, 15, ..., 40" \
    sh -c '[ "$(printf "%s\n" "$1" | awk "{ print \$1 }" | tr "\n" " ")" = "10 15 20 25 30 35 40 " ]' \
    sh "$(rows)"

# Units on input: km/h gives the same rows as m/s.
run -c 'law zs; sweep u 10 40 4 --no-plot'
ms=$(rows)
run -c 'law zs; sweep u 36 144 4 km/h --no-plot'
check "sweep u in km/h: same rows as in m/s" [ "$ms" = "$(rows)" ]

# df against front steer: r_ss proportional to df, k = 0, t* constant.
run -c 'sweep df 0.5 5 10 --no-plot'
res=$(rows | awk "$REF"'
    { d = $1
	if ($2 != 0) print "k at", d, $2
	if (bad($3, tstar(25, 0, d), 2e-3)) print "t* at", d, $3
	if (bad($6, rss(25, 0, d), 2e-3)) print "r_ss at", d, $6, "want", rss(25, 0, d) }')
if [ "$rc" -eq 0 ] && [ -z "$res" ] && [ "$(rows | wc -l)" -eq 10 ]; then
	ok 0 "sweep df, front steer: k, t*, r_ss"
else
	ok 1 "sweep df, front steer: k, t*, r_ss"
	diag "$res" "$err"
fi
run -c 'sweep df 0.01 0.1 2 rad --no-plot'
check "sweep df in rad: 0.573 deg first" sh -c 'printf "%s\n" "$1" | head -1 | grep -q "^ *0.573 "' sh "$(rows)"

# honda: k depends on df, so t90_r does too (Figure 8a).
run -c 'law honda; sweep df 1 20 5 --no-plot'
check "sweep df, honda: k changes with df" \
    sh -c '[ "$(printf "%s\n" "$1" | awk "{ print \$2 }" | sort -u | wc -l)" -gt 1 ]' \
    sh "$(rows)"

# dr is the rear steer angle k df in deg on every row, here along the
# Honda curve of Figure 1: in phase at small steer, counter phase at full
# lock, from about +1.5 to -5.3 deg.
run -c 'law honda; sweep df 0.5 30 60 --plot dr'
res=$(rows | awk "$REF"'
    { if (bad($8, $1 * $2, 2e-3)) print "dr at", $1, $8, "want", $1 * $2
	if ($8 > hi) hi = $8
	if ($8 < lo) lo = $8 }
    END { if (hi < 1 || hi > 2 || lo > -5 || lo < -6) print "range", lo, hi }')
if [ "$rc" -eq 0 ] && [ -z "$res" ] && [ "$(rows | wc -l)" -eq 60 ] &&
    has "dr [deg]"; then
	ok 0 "sweep df, honda: dr = k df, +1.5 to -5.3 deg (Figure 1)"
else
	ok 1 "sweep df, honda: dr = k df, +1.5 to -5.3 deg (Figure 1)"
	diag "$res" "$err"
fi
run -c 'set df 2; law zs; sweep u 10 40 4 --no-plot'
res=$(rows | awk "$REF"'{ if (bad($8, 2 * zsk($1), 2e-3)) print "dr at", $1, $8 }')
[ "$rc" -eq 0 ] && [ -z "$res" ] && [ "$(rows | wc -l)" -eq 4 ]
ok $? "sweep u, law zs at 2 deg: dr = 2 k(u) deg, (1)"
[ -z "$res" ] || diag "$res"

# Plots: default column, chosen columns, overlays, ASCII and UTF-8.
run -c 'law zs; sweep u 5 40 36'
check "sweep u: plots k by default" has "k [-]"
braille=$(printf '\342\240')
check "sweep u: UTF-8 braille" has "$braille"
run --ascii -c 'sweep df 0.5 5 10 --plot t90_r,t90_Ay'
check "sweep --plot two columns: exit 0" [ "$rc" -eq 0 ]
check "sweep --ascii: only ASCII bytes" \
    sh -c '! LC_ALL=C grep -q "[^ -~]" "$1"' sh "$T/out"
check "sweep --plot two columns: both in legend" has "t90_Ay, front"
run -c 'sweep df 0.5 5 10 --vs zs --vs honda'
check "sweep --vs: by-law table" has "by law:"
check "sweep --vs: plots t90_r by default" has "t90_r [s]"
check "sweep --vs: legend names honda" has "honda"

# Missing values: t* where 1 - Qk <= 0 is none, with the reason.
run -c 'law const 0.95; sweep u 10 40 4 --no-plot'
check "sweep: exit 0 with a large k" [ "$rc" -eq 0 ]
check "sweep: none shown with its reason" has "t* none:"

bad 'sweep x 1 2 3' "cannot sweep 'x'"
bad 'sweep u 10 40 1' "sweep N must be a whole number from 2 to 500"
bad 'sweep u 10 40 501' "from 2 to 500"
bad 'sweep u 10 40 2.5' "whole number"
bad 'sweep u 40 10 5' "FROM must be below TO"
bad 'sweep u 0.5 10 5' "sweep u from 0.5 m/s"
bad 'sweep u 10 40 5 kg' "unknown unit 'kg'"
bad 'sweep u 10 4x0 5' "sweep TO"
bad 'sweep u 1e999 40 5' "sweep FROM"
bad 'sweep df 1 2 3 --plot bogus' "unknown column 'bogus'"
bad 'sweep df 1 2 3 --plot k,t90_r' "different units"
bad 'sweep df 1 2 3 --vs nolaw' "unknown law"
bad 'sweep u 10 20' "usage"
bad 'sweep df 1 2 3 deg extra' "expected df or u"

"$STEERLAB" -c 'law honda; sweep df 0.5 20 40 --vs front' >"$T/a" 2>&1
"$STEERLAB" -c 'law honda; sweep df 0.5 20 40 --vs front' >"$T/b" 2>&1
check "deterministic output" cmp -s "$T/a" "$T/b"

tap_done
