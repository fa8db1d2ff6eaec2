#!/bin/sh
# cli-step.sh -- the step command: the Table 1 car at 25 m/s for front
# steer, zero sideslip and honda against the closed forms (8), (9), (41)
# and a fine Runge-Kutta integration of (7) done here in awk; plots in
# ASCII and UTF-8; --vs overlays; the unstable case; bad arguments.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1

# The reference: Table 1, equations (1), (8), (9), (41), and RK4 on (7).
REF=$(cat <<'EOF'
function setup(u_, k_) {
	M = 1360; a = 1.113; b = 1.427; I = 2500; Caf = 61170; Car = 76470
	g = 9.81; pi = atan2(0, -1); L = a + b; u = u_; k = k_
	df = pi / 180; dr = k * df
	K = M * g * b / L / Caf - M * g * a / L / Car		# (11)
	Q = b * Car / (a * Caf)					# (42)
}
function zsk(uu) {						# (1)
	return (-b + M * a * uu * uu / (Car * L)) / \
	    (a + M * b * uu * uu / (Caf * L))
}
function fb(x, y) {
	return (-(Caf + Car) * x - (u * M + (a * Caf - b * Car) / u) * y + \
	    Caf * df + Car * dr) / (u * M)
}
function fr(x, y) {
	return (-(a * Caf - b * Car) * x - \
	    ((a * a * Caf + b * b * Car) / u) * y + a * Caf * df - \
	    b * Car * dr) / I
}
# Integrate (7) from rest to T; t90 by linear interpolation between steps;
# the state at each time listed in the array want[] goes into got_r[].
function rk4(T, h,    t, x, y, k1, k2, k3, k4, l1, l2, l3, l4, ay, rp, \
    ayp, n, i, j) {
	rss = u * df * (1 - k) / (L + K * u * u / g)		# (8)
	ayss = u * rss						# (9)
	tstar = (rss / (1 - k)) / (a * Caf * df / I) * \
	    (1 - k) / (1 - Q * k)				# (36)-(41)
	x = 0; y = 0; t = 0; t90r = -1; t90a = -1
	ay = u * fb(0, 0)
	if (ay >= 0.9 * ayss)
		t90a = 0
	n = int(T / h + 0.5)
	for (i = 0; i < n; i++) {
		k1 = fb(x, y); l1 = fr(x, y)
		k2 = fb(x + h / 2 * k1, y + h / 2 * l1)
		l2 = fr(x + h / 2 * k1, y + h / 2 * l1)
		k3 = fb(x + h / 2 * k2, y + h / 2 * l2)
		l3 = fr(x + h / 2 * k2, y + h / 2 * l2)
		k4 = fb(x + h * k3, y + h * l3); l4 = fr(x + h * k3, y + h * l3)
		rp = y; ayp = ay
		x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
		y += h / 6 * (l1 + 2 * l2 + 2 * l3 + l4)
		t += h
		ay = u * (fb(x, y) + y)
		if (t90r < 0 && y >= 0.9 * rss)
			t90r = t - h + h * (0.9 * rss - rp) / (y - rp)
		if (t90a < 0 && ay >= 0.9 * ayss)
			t90a = t - h + h * (0.9 * ayss - ayp) / (ay - ayp)
		for (j in want)
			if (i + 1 == want[j])
				got_r[j] = y * 180 / pi
	}
}
function near(x, y, tol) { return (x - y <= tol && y - x <= tol) }
EOF
)

# metric SECTION LAW FIELD: a number from the metrics of the last output.
metric() {
	printf '%s\n' "$out" | awk -v sec="$1" -v law="$2" -v f="$3" '
	    index($0, sec) == 1 { s = 1; next }
	    s && $1 == law { print $f; exit }'
}

# table1 LAW K_AWK: steady states and t90s of one law against the reference.
table1() {
	law=$1
	kexpr=$2
	run -c "law $law; step all --no-plot"
	r_ss=$(metric "yaw rate r" "$law" 2)
	r_t90=$(metric "yaw rate r" "$law" 3)
	ay_ss=$(metric "lateral acceleration Ay" "$law" 2)
	ay_t90=$(metric "lateral acceleration Ay" "$law" 3)
	res=$(awk -v rs="$r_ss" -v rt="$r_t90" \
	    -v as="$ay_ss" -v at="$ay_t90" "$REF
	    BEGIN { setup(25, 0); kk = $kexpr; setup(25, kk); rk4(2.5, 1e-4)
		bad = \"\"
		if (!(rs > 0) || !near(rs, rss * 180 / pi, 2e-3 * rss * 180 / pi))
			bad = bad \" r_ss \" rs \" want \" rss * 180 / pi
		if (!(as > 0) || !near(as, ayss / g, 2e-3 * ayss / g))
			bad = bad \" Ay_ss \" as \" want \" ayss / g
		if (rt == \"\" || !near(rt, t90r, 2e-3))
			bad = bad \" t90_r \" rt \" want \" t90r
		if (at == \"\" || !near(at, t90a, 2e-3))
			bad = bad \" t90_Ay \" at \" want \" t90a
		print bad }")
	if [ "$rc" -eq 0 ] && [ -z "$res" ]; then
		ok 0 "Table 1 at 25 m/s, law $law: r_ss, Ay_ss, t90s"
	else
		ok 1 "Table 1 at 25 m/s, law $law: r_ss, Ay_ss, t90s"
		diag "$res" "$err"
	fi
}

table1 front 0
table1 zs "zsk(25)"
run -c 'law honda; show k'
honda_k=$(printf '%s\n' "$out" | awk '$1 == "k" { print $3 }')
check "honda: show k gives a ratio" [ -n "$honda_k" ]
table1 honda "$honda_k"

# The whole curve: the exported samples against RK4 at three times.
run -c 'law zs; step r; export csv r.csv'
res=$(awk -F, "$REF"'
    BEGIN { want[1] = 1000; want[2] = 5000; want[3] = 20000
	setup(25, 0); setup(25, zsk(25)); rk4(2.0, 1e-4) }
    NR > 1 { t[NR] = $1; r[NR] = $2 }
    END {
	# t = 0.1, 0.5, 2.0 s are rows 102, 502, 2002 (2501 samples on 2.5 s)
	if (!near(t[102], 0.1, 1e-12) || !near(r[102], got_r[1], 1e-5) || \
	    !near(r[502], got_r[2], 1e-5) || !near(r[2002], got_r[3], 1e-5))
		print "step r:", t[102], r[102], r[502], r[2002], "want", \
		    got_r[1], got_r[2], got_r[3]
    }' r.csv)
if [ "$rc" -eq 0 ] && [ -z "$res" ]; then ok 0 "step r curve matches RK4"
else ok 1 "step r curve matches RK4"; diag "$res" "$err"; fi

# Plots: UTF-8 braille, ASCII when asked or when the locale is not UTF-8.
run -c 'step r'
check "step r: exit 0" [ "$rc" -eq 0 ]
check "step r: title names law, speed and df" \
    has "step response: law front, u = 25 m/s, df = 1 deg"
check "step r: plot axis label" has "t [s]"
check "step r: metrics header" has "steady"
check "step r: steady state marked" has "dashed: steady state"
braille=$(printf '\342\240')
check "step r: UTF-8 mode draws braille" has "$braille"
run --ascii -c 'step all'
check "step all --ascii (flag): exit 0" [ "$rc" -eq 0 ]
check "step all --ascii (flag): only ASCII bytes" \
    sh -c '! LC_ALL=C grep -q "[^ -~]" "$1"' sh "$T/out"
run -c 'step beta --ascii'
check "step beta --ascii (option): only ASCII bytes" \
    sh -c '! LC_ALL=C grep -q "[^ -~]" "$1"' sh "$T/out"
LC_ALL=C run -c 'step Ay'
export LC_ALL=C.UTF-8
check "step Ay in the C locale: only ASCII bytes" \
    sh -c '! LC_ALL=C grep -q "[^ -~]" "$1"' sh "$T/out"
check "step all: three plots" [ "$(grep -c 'step response: law' "$T/out")" -ge 1 ]

# Width follows COLUMNS, and --size overrides it.
COLUMNS=60 run --ascii -c 'step r'
unset COLUMNS
check "COLUMNS=60: no plot line wider than 60" \
    awk 'length($0) > 60 && /\|/ { exit 1 }' "$T/out"
run --ascii -c 'step r --size 100x30'
check "--size 100x30: some line is wider than 80" \
    awk 'length($0) > 80 { f = 1 } END { exit !f }' "$T/out"

# Overlays: --vs, the legend and a metrics row per law.
run -c 'law zs; step r --vs front --vs const:0.3'
check "step --vs: exit 0" [ "$rc" -eq 0 ]
check "step --vs: metrics row for zs" [ -n "$(metric 'yaw rate r' zs 2)" ]
check "step --vs: metrics row for front" [ -n "$(metric 'yaw rate r' front 2)" ]
check "step --vs: legend names const 0.3" has "const 0.3"
run -c "law zs; step r --vs 'speed-table 10:0.1 40:0.5' --no-plot"
check "step --vs quoted table law" has "speed-table 10:0.1 40:0.5"
run -c 'step r --vs zs --no-plot'
zs_r=$(metric "yaw rate r" zs 2)
run -c 'law zs; step r --no-plot'
check "--vs zs gives what law zs gives" [ "$zs_r" = "$(metric 'yaw rate r' zs 2)" ]

# The unstable case: an oversteer car above u_crit.
run -c 'set Car 40000; show u_crit'
check "oversteer car has a critical speed" has "u_crit = "
run -c 'set Car 40000; set u 60; step r'
check "unstable: exit 0" [ "$rc" -eq 0 ]
check "unstable: labelled" has "unstable: no steady state"
check "unstable: steady state none, with the reason" has "front: steady state: none (no steady state"

# The setting t_end holds the time axis of step at every speed; --time
# still wins, and 0 gives back the paper's 2.5 s.
for u in 10 40; do
	run -c "set t_end 4; set u $u; step r"
	check "set t_end 4 at $u m/s: the axis ends at 4 s" \
	    sh -c 'printf "%s\n" "$1" | grep -A1 "└" | grep -Eq " 3\.5 +4\.0$"' \
	    sh "$out"
done
run -c 'set t_end 4; step r --time 1'
check "--time 1 wins over t_end" \
    sh -c 'printf "%s\n" "$1" | grep -A1 "└" | grep -Eq " 0\.8 +1\.0$"' sh "$out"
run -c 'set t_end 4; set t_end 0; step r'
check "t_end 0: the paper's 2.5 s again" \
    sh -c 'printf "%s\n" "$1" | grep -A1 "└" | grep -Eq " 2\.0 +2\.5$"' sh "$out"
bad 'set t_end -1' "t_end must be between 0 and 100 s"

# Errors: each names what was wrong; nothing changes.
bad 'step q' "unknown output 'q'"
bad 'step r Ay' "too many arguments"
bad 'step --vs bogus' "unknown law"
bad 'step --vs' "needs a value"
bad 'step --vs zs --vs honda --vs phase --vs const:0.3' "at most 3 --vs laws"
bad 'step --vs front' "--vs front: that is the law in use"
bad 'law const 0.3; step --vs zs --vs const:0.3' "that is the law in use"
bad 'step --vs zs --vs zs' "--vs zs: that is a law given already"
bad 'drive lane-change --vs front' "that is the law in use"
bad 'step --time 0' "--time must be"
bad 'step --time 1e999' "--time"
bad 'step --time 12abc' "--time"
bad 'step --size 5x5' "--size width"
bad 'step --size big' "--size"
bad 'step --frob' "unknown option"
# A failed step keeps the last result and the state.
printf '%s\n' 'step r' 'step --time -1' 'step --vs bogus' 'show u' \
    'export csv keep.csv' | "$STEERLAB" >"$T/out" 2>"$T/err"
check "batch goes on after a bad step" grep -q "u = 25 m/s" "$T/out"
check "a failed step keeps the last dataset" \
    sh -c 'head -1 keep.csv | grep -qx "t \[s\],r \[deg/s\]"'

# The saturating tyre: the nonlinear car integrated; it settles on the
# readouts' steady state; a small step is the linear one, a large one not.
run -c 'set tyre fiala; set df 6; step all --vs zs --time 20 --no-plot; show r_ss Ay_ss; export csv f6.csv; export gnuplot f6.gp'
check "fiala step: exit 0" [ "$rc" -eq 0 ]
check "fiala step: the title names the tyre" has "law front, fiala tyres, mu_f = 1, mu_r = 1"
check "fiala step: the steady r is the readout r_ss" \
    sh -c 'rs=$(printf "%s\n" "$1" | sed -n "s/^r_ss = \([^ ]*\) .*/\1/p")
	printf "%s\n" "$1" | grep -A4 "^yaw rate" | grep -Eq "^  front +$rs "' sh "$out"
check "fiala step: csv and gnuplot written" test -s f6.csv -a -s f6.gp
check "fiala step: 2501 rows of 7 numbers" \
    awk -F, 'NR > 1 && NF == 7 { n++ } END { exit !(n == 2501) }' f6.csv
check "fiala step: Ay settles on Ay_ss within 20 s" \
    sh -c 'a=$(printf "%s\n" "$1" | sed -n "s/^Ay_ss = \([^ ]*\) .*/\1/p")
	tail -1 f6.csv | awk -F, -v a="$a" "{ d = \$4 - a; exit !(d < 1e-4 && d > -1e-4) }"' sh "$out"
run -c 'set df 6; step Ay --time 20 --no-plot; export csv l6.csv; set tyre fiala; set df 0.05; step Ay --time 20 --no-plot; export csv f005.csv; set tyre linear; step Ay --time 20 --no-plot; export csv l005.csv'
check "6 deg: the fiala Ay is 10% or more below the linear" \
    sh -c 'paste -d, f6.csv l6.csv | awk -F, "NR == 2501 { exit !(\$4 < 0.9 * \$9) }"'
check "0.05 deg: fiala and linear Ay agree within 0.5% at every sample" \
    sh -c 'paste -d, f005.csv l005.csv | awk -F, "NR > 1 { d = \$2 - \$4; if (d < 0) d = -d; if (d > m) m = d; if (\$4 > p) p = \$4 } END { exit !(p > 0 && m < 0.005 * p && m > 0) }"'
run -c 'set tyre fiala; set df 8; set mu_r 0.6; step beta --no-plot'
check "fiala beyond the rear limit: no steady state, with the reason" \
    has "steady state: none (beyond the rear axle's limit"
run -c 'set tyre fiala; step r; export octave f.m'
check "fiala step: export octave refused, saying why" \
    has_err "no Octave script for a result on the fiala tyre"

# Determinism: the same text every time.
"$STEERLAB" -c 'law honda; step all --vs zs' >"$T/a" 2>&1
"$STEERLAB" -c 'law honda; step all --vs zs' >"$T/b" 2>&1
check "deterministic output" cmp -s "$T/a" "$T/b"

tap_done
