#!/bin/sh
# cli-drive.sh -- the drive and car commands: the metric lines, the
# exported columns checked against integrations done here in awk (the
# heading from r, the path from psi + beta), the inputs of each shape,
# the laws compared, the car's forces against the steady turn, plots,
# and bad arguments.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1

# metric NAME: the value of a NAME = VALUE UNIT line of the last output.
metric() {
	printf '%s\n' "$out" | awk -v n="$1" '$1 == n && $2 == "=" { print $3 }'
}

# near A B TOL: |A - B| <= TOL.
near() {
	awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d
	    exit !(a != "" && b != "" && d <= t) }'
}

# The metric lines: six, NAME = VALUE UNIT, for each law.
run -c 'drive lane-change 4 --no-plot'
check "drive lane-change: exit 0" [ "$rc" -eq 0 ]
check "drive lane-change: the title names the manoeuvre and span" \
    has "drive: lane change of 4 s, law front, u = 25 m/s, df = 1 deg, 0 to 6 s"
n=$(printf '%s\n' "$out" | grep -cE '^(x_end|y_end) = -?[0-9.e+-]+ m$|^psi_end = -?[0-9.e+-]+ deg$|^beta_peak = [0-9.e+-]+ deg$|^r_peak = [0-9.e+-]+ deg/s$|^Ay_peak = [0-9.e+-]+ g$')
check "drive: six NAME = VALUE UNIT lines" [ "$n" -eq 6 ]
check "drive lane-change: moved over to the left" \
    awk -v y="$(metric y_end)" 'BEGIN { exit !(y > 1 && y < 20) }'
check "drive lane-change: heading back to straight (|psi_end| < 0.01 deg)" \
    near "$(metric psi_end)" 0 0.01
check "drive lane-change: x_end a little short of u times 6 s" \
    awk -v x="$(metric x_end)" 'BEGIN { exit !(x > 149 && x <= 150) }'

# --vs: the same per law, named NAME.LAW; zero sideslip slips less.
run -c 'drive lane-change 4 --no-plot --vs zs --vs honda'
check "drive --vs: 18 metric lines" \
    [ "$(printf '%s\n' "$out" | grep -cE '^[A-Za-z_]+(\.[a-z]+)? = ')" -eq 18 ]
check "drive --vs: beta_peak.zs and y_end.honda are there" \
    sh -c '[ -n "$1" ] && [ -n "$2" ]' - "$(metric beta_peak.zs)" \
    "$(metric y_end.honda)"
check "drive --vs honda: says the Honda curve is not measured data" \
    has "note: the Honda curve is a teaching curve shaped to Figure 1, not measured data"
check "drive --vs: zero sideslip has a smaller sideslip peak than front" \
    awk -v z="$(metric beta_peak.zs)" -v f="$(metric beta_peak)" \
    'BEGIN { exit !(z < f / 2) }'

# The exported columns, and integrations of them done here.
run -c 'drive lane-change 4 --no-plot; export csv d.csv'
check "export after drive: exit 0" [ "$rc" -eq 0 ]
check "export csv: the drive's columns" [ "$(head -1 d.csv)" = \
    "t [s],df [deg],dr [deg],r [deg/s],Ay [g],beta [deg],psi [deg],x [m],y [m]" ]
check "export csv: 301 rows of 0.02 s" [ "$(wc -l <d.csv)" -eq 302 ]
# psi is the integral of r; the path that of u (cos, sin)(psi + beta).
res=$(awk -F, -v u=25 'NR == 2 { t0 = $1; r0 = $4; th0 = ($6 + $7) * atan2(0, -1) / 180; next }
    NR > 2 { h = $1 - t0; psi += h * (r0 + $4) / 2
	th = ($6 + $7) * atan2(0, -1) / 180
	x += u * h * (cos(th0) + cos(th)) / 2; y += u * h * (sin(th0) + sin(th)) / 2
	d = psi - $7; if (d < 0) d = -d; if (d > ep) ep = d
	d = x - $8; if (d < 0) d = -d; if (d > ex) ex = d
	d = y - $9; if (d < 0) d = -d; if (d > ey) ey = d
	t0 = $1; r0 = $4; th0 = th }
    END { printf "%.3g %.3g %.3g\n", ep, ex, ey }' d.csv)
# (the trapezoid here is itself good only to a few 1e-4 deg at h = 0.02 s)
check "export csv: psi is the integral of r, x and y of the direction psi + beta ($res)" \
    awk -v r="$res" 'BEGIN { split(r, e, " "); exit !(e[1] < 1e-3 && e[2] < 1e-3 && e[3] < 1e-3) }'
# the lane change's front steer: one sine period of 4 s, amplitude 1 deg
check "export csv: df at 1 s is the amplitude, at 5 s zero" \
    awk -F, '$1 == 1 { a = $2 } $1 == 5 { b = $2 } END { exit !(a > 0.99999 && a < 1.00001 && b == 0) }' d.csv

# A constant law puts dr = k df on the rear; a step turn settles to (8).
run -c 'drive sine 1 Hz 2 --no-plot --vs const:0.3; export csv s.csv'
check "export csv --vs: 17 columns with .LAW copies" \
    sh -c 'head -1 s.csv | grep -q ",df.const_0.3 \[deg\],.*,y.const_0.3 \[m\]$"'
check "drive --vs const:0.3: dr is 0.3 df throughout" \
    awk -F, 'NR > 1 { d = $11 - 0.3 * $10; if (d < 0) d = -d; if (d > m) m = d } END { exit !(NR == 202 && m < 1e-9) }' s.csv
run -c 'drive step --time 20 --no-plot; export csv st.csv; show r_ss'
rss=$(printf '%s\n' "$out" | awk '$1 == "r_ss" { print $3 }')
rend=$(tail -1 st.csv | cut -d, -f4)
check "drive step: r at 20 s is r_ss ($rend, $rss deg/s)" near "$rend" "$rss" 1e-3
check "drive step: the peak is at least r_ss" \
    awk -v p="$(metric r_peak)" -v s="$rss" 'BEGIN { exit !(p >= s * 0.9999) }'

# A ramp reaches df at df / RATE and holds it.
run -c 'set df 2 deg; drive ramp 4 deg/s --no-plot; export csv r.csv'
check "drive ramp: span is the ramp plus 2 s" has "0 to 2.5 s"
check "drive ramp 4 deg/s: df is 1.2 deg at 0.3 s, 2 deg from 0.5 s" \
    awk -F, '$1 == 0.3 { a = $2 } $1 == 0.5 { b = $2 } $1 == 2.5 { c = $2 } END { exit !(a > 1.1999 && a < 1.2001 && b == 2 && c == 2) }' r.csv

# Plots: the path with its axes, or a quantity against time; ASCII.
run -c 'drive lane-change 4'
check "drive: the path plot has x [m] and y [m]" sh -c \
    'printf "%s\n" "$1" | grep -q "x \[m\]" && printf "%s\n" "$1" | grep -q "^y \[m\]"' - "$out"
check "drive: the path plot says how much larger y is drawn" sh -c \
    'printf "%s\n" "$1" | grep -Eq "^y x[0-9]+ \(--equal for equal scales\); the car every 20 m$"' - "$out"
run -c 'drive lane-change 4 --equal'
check "drive --equal: the path plot says its scales are equal" has "equal scales; the car every 20 m"
run -c 'drive sine 0.5 --plot r,beta --vs zs'
check "drive --plot r,beta: both plots" sh -c \
    'printf "%s\n" "$1" | grep -q "^r \[deg/s\]" && printf "%s\n" "$1" | grep -q "^beta \[deg\]"' - "$out"
run --ascii -c 'drive lane-change 3 --vs zs; car 2'
check "drive and car --ascii: exit 0" [ "$rc" -eq 0 ]
check "drive and car --ascii: only ASCII bytes" \
    sh -c '! printf "%s" "$1" | LC_ALL=C grep -q "[^ -~]"' - "$out"

# The car: the steady turn's forces hold the car in its turn.
run -c 'car; show Ay_ss'
fyf=$(metric Fyf)
fyr=$(metric Fyr)
ay=$(printf '%s\n' "$out" | awk '$1 == "Ay_ss" { print $3 }')
check "car: Fyf + Fyr = M Ay_ss ($fyf + $fyr N, Ay $ay g)" \
    awk -v f="$fyf" -v r="$fyr" -v a="$ay" 'BEGIN { m = 1360 * a * 9.81; d = f + r - m; if (d < 0) d = -d; exit !(d < 2e-3 * m) }'
check "car: a Fyf = b Fyr in the steady turn" \
    awk -v f="$fyf" -v r="$fyr" 'BEGIN { d = 1.113 * f - 1.427 * r; if (d < 0) d = -d; exit !(d < 2e-3 * 1.113 * f) }'
check "car: the drawing names its forces and slip angles" has "forces Fyf"
run -c 'law zs; car --no-plot'
check "car, zero sideslip: beta = 0 deg" [ "$(metric beta)" = 0 ]
run -c 'drive lane-change 4 --no-plot; car 1 s --no-plot'
check "car 1 s of a drive: the title says when" has "car at t = 1 s of the lane change of 4 s"
check "car 1 s: df is the lane change's amplitude" [ "$(metric df)" = 1 ]

# Lesson 13 reads the drive's numbers: a wrong answer fails it, the
# perfect student passes it.
printf 'df_zs 3 deg\n' >wrong.ans
run --lesson "$LESSONDIR/13-manoeuvres.lesson" --check --answers wrong.ans
check "lesson 13 with a wrong lane-change amplitude: exit 1, naming the question" \
    sh -c '[ "$1" -ne 0 ] && printf "%s\n" "$2" | grep -q "ask df_zs"' - "$rc" "$out$err"
run --lesson "$LESSONDIR/13-manoeuvres.lesson" --check
check "lesson 13 played as a perfect student: exit 0" [ "$rc" -eq 0 ]

# Above u_crit the car spins: said, not hidden.
run -c 'preset oversteer; set u 60; drive lane-change 4 --no-plot'
check "drive above u_crit: warns, naming u_crit and the pole right of 0" \
    has "warning: law front is unstable at u = 60 m/s, above u_crit = 35.25 m/s (pole +"
run -c 'preset oversteer; set u 60; drive lane-change 4 --size 80x20'
check "drive above u_crit: the path plot says it is a spin" \
    has "unstable above u_crit = 35.25 m/s (pole +"
run -c 'law const 0.17071 feedback -0.114; set u 56.45; drive lane-change 4 --no-plot'
check "an unstable complex pair: the warning names both poles" \
    has "above u_crit = 38.95 m/s (poles 0.7714 +/- 3.398i 1/s)"
run -c 'preset oversteer; set u 30; drive lane-change 4 --no-plot'
check "drive below u_crit: no such note" sh -c '! printf "%s\n" "$1" | grep -q unstable' - "$out"

# Help knows both commands.
run -c 'help drive'
check "help drive: the usage" has "lane-change"
run -c 'help car'
check "help car: the usage" has "car [T [s]]"

# Bad input names what was wrong and changes nothing.
bad 'drive' 'which manoeuvre?'
bad 'drive warp' "unknown manoeuvre 'warp'"
bad 'drive sine' 'the frequency F is missing'
bad 'drive sine 0' 'frequency must be > 0'
bad 'drive sine 1 0' 'number of periods N must be a whole number from 1 to 100'
bad 'drive lane-change 0.01' 'the lane change must last 0.1 to 60 s'
bad 'drive ramp -5' 'steer rate must be > 0'
bad 'drive step 3' "unexpected '3' after the manoeuvre"
bad 'drive step --plot path,foo' "unknown plot 'path,foo'"
bad 'drive step --time 0' '--time must be from 0.01 to 100 s'
bad 'car 1' 'no drive yet'
bad 'drive step --no-plot; car 9' 'time 9 s is outside the last drive (0 to 4 s)'
bad 'car x' 'T'
bad 'drive step --vs warp' "unknown law"

tap_done
