#!/bin/sh
# cli-course.sh -- drive iso3888-1|iso3888-2: the metric lines, the
# sides touched, the exported columns (y_ref against the reference line
# written out here in awk, e_p against its definition), --fastest on a
# range where the answer follows from the runs, the margin line, the
# width W, and bad arguments.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1

metric() {
	printf '%s\n' "$out" | awk -v n="$1" '$1 == n && $2 == "=" { print $3 }'
}

run -c 'set u 16; drive iso3888-1 --no-plot'
check "a run: exit 0" [ "$rc" -eq 0 ]
check "a run: the title names the course, line and driver" \
    has "drive: iso3888-1, centre line, law front, u = 16 m/s, W = 1.7 m, driver T_p = 0.4 s, T_d = 0.1 s, G = "
n=$(printf '%s\n' "$out" | grep -cE '^gates_hit = [0-6] \(|^passed = (yes|no)|^dev_max = [0-9.e+-]+ m$|^(df|dr|beta)_peak = [0-9.e+-]+ deg$|^r_peak = [0-9.e+-]+ deg/s$|^Ay_peak = [0-9.e+-]+ g$')
check "a run: eight NAME = VALUE lines" [ "$n" -eq 8 ]
check "at 16 m/s front steer is clean on the linear tyre" \
    has "gates_hit = 0 (none)"
check "and passes" has "passed = yes"
check "front steer has no rear steer" [ "$(metric dr_peak)" = 0 ]

# --vs names each law's figures NAME.LAW.
run -c 'set u 20; drive iso3888-1 --no-plot --vs zs'
check "--vs: sixteen figure lines" \
    [ "$(printf '%s\n' "$out" | grep -cE '^[A-Za-z_]+(\.zs)? = ')" -eq 16 ]
check "at 20 m/s front steer touches lane C" \
    grep -qE '^gates_hit = [1-6] \(.*C (left|right)' "$T/out"
check "and does not pass" has "passed = no"
check "zero sideslip steers the rear wheels" \
    awk -v d="$(metric dr_peak.zs)" 'BEGIN { exit !(d > 0.1) }'

# export: y_ref is the line written out here, e_p its definition at 0.
run -c 'set u 16; drive iso3888-2 --no-plot; export csv c.csv'
check "export csv of a course" [ "$rc" -eq 0 ] && [ -f c.csv ]
check "the columns add y_ref and e_p" \
    grep -q '^t \[s\],.*,x \[m\],y \[m\],y_ref \[m\],e_p \[m\]$' c.csv
check "y_ref is the reference line of 3888-2 at every sample (1e-6 m, the printed digits)" \
    awk -F, 'NR > 1 && $0 !~ /^#/ {
	wA = 1.1 * 1.7 + 0.25; yB = wA / 2 + 1 + (1.7 + 1) / 2; yC = (3 - wA) / 2
	x = $8; pi = atan2(0, -1)
	if (x <= 12) y = 0
	else if (x < 25.5) y = yB * (1 - cos(pi * (x - 12) / 13.5)) / 2
	else if (x <= 36.5) y = yB
	else if (x < 49) y = yB + (yC - yB) * (1 - cos(pi * (x - 36.5) / 12.5)) / 2
	else y = yC
	d = $10 - y; if (d < 0) d = -d; if (d > 1e-6) bad++ }
	END { exit bad > 0 }' c.csv
check "e_p is 0 at the start, straight on the line" \
    awk -F, 'NR == 2 { exit !($11 == 0) }' c.csv
check "the run ends 20 m past the course" \
    awk -F, 'NR > 1 && $0 !~ /^#/ { x = $8 } END { d = x - 81; exit !(d < 1e-6 && d > -1e-6) }' c.csv

# --fastest: on a range clean throughout, its top; else the grid speed
# before the first touch, which a run there shows.
run -c 'drive iso3888-1 --fastest 10 12'
check "--fastest over a clean range gives its top" \
    has "u_fastest = 12 m/s (43.2 km/h)"
run -c 'drive iso3888-1 --fastest'
check "--fastest of Table 1 on the linear tyre: 19 m/s" \
    has "u_fastest = 19 m/s (68.4 km/h)"
check "and says where it failed" has "# law front: at 19.25 m/s it touches"
run -c 'set u 19; drive iso3888-1 --no-plot'
check "a run at 19 m/s is clean" has "passed = yes"
run -c 'set u 19.25; drive iso3888-1 --no-plot'
check "a run at 19.25 m/s is not" has "passed = no"
run -c 'set tyre fiala; drive iso3888-1 --fastest'
check "on Fiala tyres, mu 1: 16.5 m/s, as an independent solution finds" \
    has "u_fastest = 16.5 m/s (59.4 km/h)"
run -c 'set tyre fiala; drive iso3888-1 --fastest --line margin'
check "the margin line passes faster" \
    awk -v u="$(metric u_fastest)" 'BEGIN { exit !(u > 16.5) }'

# W sizes the lanes and the body.
run -c 'set W 2.5; set u 16; drive iso3888-1 --no-plot'
check "W 2.5 m: the title says so" has "W = 2.5 m"
run -c 'set W 0.9'
check "W below 1 m refused" has_err "W must be between 1 and 3 m (got 0.9)"

# Bad arguments.
run -c 'drive iso3888-3'
check "unknown course refused" has_err "unknown course 'iso3888-3'"
run -c 'drive iso3888-1 --driver 0.4'
check "--driver with one number refused" has_err "--driver needs TP TD [G]"
run -c 'drive iso3888-1 --driver 0.4 0'
check "--driver with T_d 0 refused" has_err "T_d must be between 0.01 and 2 s"
run -c 'drive iso3888-1 --fastest 10'
check "--fastest with one speed refused" has_err "--fastest takes no speeds or two"
run -c 'drive iso3888-1 --fastest 20 10'
check "--fastest U1 < U0 refused, with the speeds given" \
    has_err "must have 1 <= U0 <= U1 <= 100 m/s (got 20 to 10)"
check "and before any output" [ -z "$out" ]
run -c 'drive iso3888-1 --line left'
check "--line left refused" has_err "--line needs centre"
run -c 'drive iso3888-1 --plot psi'
check "--plot psi refused" has_err "unknown plot 'psi'"
run -c 'preset table1; set Car 41000; set u 40; drive iso3888-1 --no-plot'
check "above u_crit the car has no gain of its own" has_err "give G"

tap_done
