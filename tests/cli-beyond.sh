#!/bin/sh
# cli-beyond.sh -- the laws beyond the paper at the prompt and in batch
# mode: the phase-lag law against a root search of its own, freq with the
# rear path against a simulated sinusoidal steady state, the delayed step
# response against the undelayed one shifted, the lagged one against an
# integration of the enlarged system, and the feedback poles against the
# closed-loop characteristic polynomial.  Everything is integrated or
# solved here in awk from (7) alone.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1

# (7) for the Table 1 car, with delta_r = k D delta_f + kr r, D the rear
# path's delay and lag.  SI units inside; helpers for the checks below.
MODEL='BEGIN {
	M = 1360; a = 1.113; b = 1.427; I = 2500; c1 = 61170; c2 = 76470
	g = 9.81; pi = atan2(0, -1); L = a + b; DEG = pi / 180
}
# the derivatives of beta, r and the lag state z for inputs df, dfd
# (front steer now, and as the rear path sees it), into db, dr, dz
function rhs(be, r, z, df, dfd,    ff, dl) {
	ff = (lag > 0) ? k * z : k * dfd
	dl = ff + kr * r
	db = (-(c1 + c2) * be - (M * u + (a * c1 - b * c2) / u) * r + \
	    c1 * df + c2 * dl) / (M * u)
	dr = (-(a * c1 - b * c2) * be - (a * a * c1 + b * b * c2) / u * r + \
	    a * c1 * df - b * c2 * dl) / I
	dz = (lag > 0) ? (dfd - z) / lag : 0
}
function off(x, y, tol) { return x - y > tol || y - x > tol }
# the difference of two angles in degrees, in (-180, 180]
function dang(x, y,    d) {
	d = x - y
	while (d > 180) d -= 360
	while (d <= -180) d += 360
	return d
}'

# One RK4 step of (7); the script that uses it defines inp(t), the front
# steer at time t.
RK4='
function step4(t, h,    k1b, k1r, k1z, k2b, k2r, k2z, k3b, k3r, k3z) {
	rhs(B, R, Z, inp(t), inp(t - delay))
	k1b = db; k1r = dr; k1z = dz
	rhs(B + h / 2 * k1b, R + h / 2 * k1r, Z + h / 2 * k1z, \
	    inp(t + h / 2), inp(t + h / 2 - delay))
	k2b = db; k2r = dr; k2z = dz
	rhs(B + h / 2 * k2b, R + h / 2 * k2r, Z + h / 2 * k2z, \
	    inp(t + h / 2), inp(t + h / 2 - delay))
	k3b = db; k3r = dr; k3z = dz
	rhs(B + h * k3b, R + h * k3r, Z + h * k3z, inp(t + h), \
	    inp(t + h - delay))
	B += h / 6 * (k1b + 2 * k2b + 2 * k3b + db)
	R += h / 6 * (k1r + 2 * k2r + 2 * k3r + dr)
	Z += h / 6 * (k1z + 2 * k2z + 2 * k3z + dz)
}'

# The sinusoidal steady state: steer df = 1 deg sin(2 pi f t) from rest,
# integrate 20 s, and take the first Fourier coefficients of r and Ay over
# the last whole periods.  Prints gain and phase of r/df [1/s, deg] and
# Ay/df [g/deg, deg].
SINE='function inp(t) { return DEG * sin(w * t) }
END {
	w = 2 * pi * f; h = 1e-3; B = R = Z = 0
	n = int(20 / h); np = int(2 / (f * h) + 0.5)
	for (i = 0; i < n; i++) {
		t = i * h
		if (i >= n - np) {
			rhs(B, R, Z, inp(t), inp(t - delay))
			ay = u * (db + R)
			rs += R * sin(w * t); rc += R * cos(w * t)
			as += ay * sin(w * t); ac += ay * cos(w * t)
		}
		step4(t, h)
	}
	rs *= 2 / np; rc *= 2 / np; as *= 2 / np; ac *= 2 / np
	printf "%.10g %.10g %.10g %.10g\n", sqrt(rs * rs + rc * rc) / DEG, \
	    atan2(rc, rs) / DEG, sqrt(as * as + ac * ac) / g, atan2(ac, as) / DEG
}'

# sine LAW U K DELAY LAG KR F: freq F Hz of steerlab against the
# simulated sinusoidal steady state of the same law.
sine() {
	run -c "set u $2; law $1; freq $7 Hz"
	model=$(printf '%s\n' "$out" | awk 'NR == 4 { print $(NF-5), $(NF-3), $(NF-2), $NF }')
	sim=$(awk -v u="$2" -v k="$3" -v delay="$4" -v lag="$5" -v kr="$6" \
	    -v f="$7" "$MODEL$RK4$SINE" </dev/null)
	res=$(echo "$model $sim" | awk "$MODEL"'
	    NF == 8 {
		if (off($1, $5, 2e-3 * $5)) print "r gain", $1, "simulated", $5
		if (off(dang($2, $6), 0, 0.06)) print "r phase", $2, "simulated", $6
		if (off($3, $7, 2e-3 * $7)) print "Ay gain", $3, "simulated", $7
		if (off(dang($4, $8), 0, 0.06)) print "Ay phase", $4, "simulated", $8
		n++ }
	    END { if (n != 1) print "no numbers" }')
	if [ "$rc" -eq 0 ] && [ -z "$res" ]; then
		ok 0 "freq $7 Hz, law $1 at $2 m/s = simulated sinusoidal steady state"
	else
		ok 1 "freq $7 Hz, law $1 at $2 m/s = simulated sinusoidal steady state"
		diag "$res" "model: $model" "simulated: $sim" "$err"
	fi
}
sine "const 0.3 delay 0.1" 25 0.3 0.1 0 0 1
sine "const 0.3 delay 0.1" 25 0.3 0.1 0 0 2.5
sine "const 0.3 lag 0.15" 25 0.3 0 0.15 0 1
sine "front feedback 0.1" 25 0 0 0 0.1 1
sine "const -0.2 delay 0.05 lag 0.05 feedback 0.05" 30 -0.2 0.05 0.05 0.05 0.7
run -c "law phase; show k"
kp=$(printf '%s\n' "$out" | awk '$1 == "k" { print $3 }')
sine "phase" 25 "$kp" 0 0 0 1

# The comparison can fail: a simulation of a slightly different law
# (k = 0.31 for 0.3) must be told apart.
run -c "law const 0.3 delay 0.1; freq 1 Hz"
model=$(printf '%s\n' "$out" | awk 'NR == 4 { print $(NF-5) }')
sim=$(awk -v u=25 -v k=0.31 -v delay=0.1 -v lag=0 -v kr=0 -v f=1 \
    "$MODEL$RK4$SINE" </dev/null | awk '{ print $1 }')
awk -v a="$model" -v b="$sim" 'BEGIN { exit !(a - b > 2e-3 * b || b - a > 2e-3 * b) }'
ok $? "the sinusoidal check tells k = 0.3 from k = 0.31 ($model against $sim)"

# The phase-lag law: at each speed, the k in [-1, 1] of smallest
# magnitude at which the phases of r and Ay = u (jw beta + r) agree at
# F Hz, found here by a scan and bisection on the closed form.
PHASEK='function d(kk,    s, a11, a12, a21, a22, b1, b2, dre, dim, bre, bim, \
    rre, rim, m, qre, qim) {
	w = 2 * pi * f
	a11 = -(c1 + c2) / (M * u); a12 = -1 - (a * c1 - b * c2) / (M * u * u)
	a21 = -(a * c1 - b * c2) / I; a22 = -(a * a * c1 + b * b * c2) / (I * u)
	b1 = (c1 + kk * c2) / (M * u); b2 = (a * c1 - kk * b * c2) / I
	# (jw - A) x = B by Cramer: det = (jw - a11)(jw - a22) - a12 a21
	dre = a11 * a22 - w * w - a12 * a21; dim = -w * (a11 + a22)
	bre = -a22 * b1 + a12 * b2; bim = w * b1
	rre = a21 * b1 - a11 * b2; rim = w * b2
	# Ay / r = u (1 + jw beta / r): its phase, beta / r = (bre + j bim) / (rre + j rim)
	m = rre * rre + rim * rim
	qre = (bre * rre + bim * rim) / m; qim = (bim * rre - bre * rim) / m
	return atan2(w * qre, 1 - w * qim) / DEG
}
END {
	best = ""
	prev = d(-1)
	for (i = 1; i <= 2000; i++) {
		kk = -1 + i / 1000; cur = d(kk)
		if ((prev <= 0) != (cur <= 0) && prev < 90 && prev > -90 && cur < 90 && cur > -90) {
			lo = kk - 1e-3; hi = kk
			for (j = 0; j < 60; j++) {
				mid = (lo + hi) / 2
				if ((d(lo) <= 0) == (d(mid) <= 0)) lo = mid; else hi = mid
			}
			if (best == "" || (lo < 0 ? -lo : lo) < (best < 0 ? -best : best))
				best = lo
		}
		prev = cur
	}
	print best == "" ? "none" : sprintf("%.10g", best)
}'
for u in 5 10 20 25 40 60; do
	run -c "set u $u; law phase; show k"
	got=$(printf '%s\n' "$out" | awk '$1 == "k" { print $3 }')
	want=$(awk -v u="$u" -v f=1 "$MODEL$PHASEK" </dev/null)
	awk -v a="$got" -v b="$want" 'BEGIN { exit !(b != "none" && a - b < 1e-3 * (b < 0 ? -b : b) + 1e-4 && b - a < 1e-3 * (b < 0 ? -b : b) + 1e-4) }'
	ok $? "law phase at $u m/s: k = $got, the root of equal phases is $want"
done
run -c "set u 25; law phase 2 Hz; show k"
got=$(printf '%s\n' "$out" | awk '$1 == "k" { print $3 }')
want=$(awk -v u=25 -v f=2 "$MODEL$PHASEK" </dev/null)
awk -v a="$got" -v b="$want" 'BEGIN { exit !(b != "none" && a - b < 1e-3 * (b < 0 ? -b : b) + 1e-4 && b - a < 1e-3 * (b < 0 ? -b : b) + 1e-4) }'
ok $? "law phase 2 Hz at 25 m/s: k = $got, the root is $want"

# Where no k exists, the law says so, and so does the search here.
run -c "set u 3; law phase; show k"
want=$(awk -v u=3 -v f=1 "$MODEL$PHASEK" </dev/null)
[ "$want" = none ] && has "k = none (phase law: no k in [-1, 1] makes the phase lags of r and Ay equal"
ok $? "law phase at 3 m/s: no k, with a message saying why (search: $want)"

# Under the phase law r and Ay have the same phase at its frequency, and
# --vs front overlays front steer as the front law itself gives it.
run -c "set u 25; law phase; freq 1 Hz --vs front"
res=$(printf '%s\n' "$out" | awk '$1 == "phase" && $3 == "Hz" && NF == 9 { if ($6 - $9 > 0.01 || $9 - $6 > 0.01) print "phase row:", $0; n++ }
    $1 == "front" && NF == 7 { fr = $0; m++ }
    END { if (n != 1 || m != 1) print "rows:", n, m; print fr > "front.row" }')
[ "$rc" -eq 0 ] && [ -z "$res" ]
ok $? "freq 1 Hz --vs front under law phase: equal phases, and a front row${res:+: $res}"
run -c "set u 25; law front; freq 1 Hz"
printf '%s\n' "$out" | awk '$1 == "front" && NF == 7' >front.alone
cmp -s front.row front.alone
ok $? "the --vs front row is the front law's own"
run -c "law zs; freq 0.1 10 5 --vs front --vs phase --no-plot"
[ "$rc" -eq 0 ] && has "law zs" && has "law front" && has "law phase"
ok $? "freq over a band with --vs front --vs phase: a table per law"

# The phase lags as readouts: show knows lag_r and lag_Ay, taken at the
# parameter f_lag, and they are minus the phases freq prints there.
# lagcheck F LAW: at f_lag = F Hz, show's lags are freq F Hz's.
lagcheck() {
	run -c "set f_lag $1 Hz; law $2; freq $1 Hz; show lag_r lag_Ay f_lag"
	res=$(printf '%s\n' "$out" | awk -v F="$1 Hz" '
	    NR == 4 { r = -$(NF-3); y = -$NF }
	    $1 == "lag_r" { lr = $3 } $1 == "lag_Ay" { ly = $3 }
	    $1 == "f_lag" { f = $3 " " $4 }
	    END { if (lr == "" || r - lr > 0.01 || lr - r > 0.01 ||
		y - ly > 0.01 || ly - y > 0.01 || f != F)
		print "freq", r, y, "show", lr, ly, f }')
	[ "$rc" -eq 0 ] && [ -z "$res" ]
	ok $? "law $2: show lag_r, lag_Ay at f_lag = $1 Hz are freq's phase lags${res:+: $res}"
}
for l in front "const 0.3 delay 0.1" "zs lag 0.05" "front feedback 0.1"; do
	lagcheck 1 "$l"
done
lagcheck 0.3 "const 0.3 delay 0.1"
lagcheck 4 "zs lag 0.05"
lagcheck 2 "phase 0.5 Hz"

# f_lag is the student's, not the phase law's: law phase 2 Hz equalises
# the lags at 2 Hz, which show reads there once f_lag is 2 Hz.
run -c "law phase 2 Hz; set f_lag 2 Hz; show f_lag lag_r lag_Ay"
res=$(printf '%s\n' "$out" | awk '$1 == "lag_r" { lr = $3 } $1 == "lag_Ay" { ly = $3 } $1 == "f_lag" { f = $3 " " $4 }
    END { if (lr == "" || lr != ly || f != "2 Hz") print lr, ly, f }')
[ "$rc" -eq 0 ] && [ -z "$res" ]
ok $? "law phase 2 Hz, f_lag = 2 Hz: lag_r = lag_Ay${res:+: $res}"
run -c "set f_lag 2 Hz; law phase 2 Hz; law phase 1 Hz; show f_lag lag_r lag_Ay"
res=$(printf '%s\n' "$out" | awk '$1 == "lag_r" { lr = $3 } $1 == "lag_Ay" { ly = $3 } $1 == "f_lag" { f = $3 " " $4 }
    END { d = lr - ly; if (d < 0) d = -d; if (lr == "" || d < 0.1 || f != "2 Hz") print lr, ly, f }')
[ "$rc" -eq 0 ] && [ -z "$res" ]
ok $? "law phase 1 Hz keeps f_lag = 2 Hz, where its lags differ${res:+: $res}"
run -c "set u 3; law phase; show lag_r"
[ "$rc" -eq 0 ] && has "lag_r = none (phase law: no k"
ok $? "lag_r says why it has no value where the phase law has no k"

# The delayed step: the front-steer response plus the undelayed law's
# rear part shifted by the delay (100 samples of 1 ms).
run -c "law const 0.3 delay 0.1; step r --no-plot --vs const:0.3 --vs front; export csv step.csv"
res=$(awk -F, 'NR > 1 { t[NR] = $1; rd[NR] = $2; rk[NR] = $3; rf[NR] = $4; n = NR }
    END {
	if (n < 2000) { print "only", n, "rows"; exit }
	for (i = 2; i <= n; i++) {
		want = rf[i] + (i - 100 >= 2 ? rk[i - 100] - rf[i - 100] : 0)
		e = rd[i] - want; if (e < 0) e = -e
		if (e > 1e-8 + 1e-8 * (want < 0 ? -want : want)) { print "t", t[i], rd[i], "want", want; exit }
		if (t[i] < 0.1 && rd[i] != rf[i]) { print "before the delay t", t[i], rd[i], rf[i]; exit }
	}
    }' step.csv)
[ "$rc" -eq 0 ] && [ -z "$res" ]
ok $? "the delayed step response is front steer plus the undelayed rear part shifted${res:+: $res}"
# ... and a wrong shift is caught.
res=$(awk -F, 'NR > 1 { rd[NR] = $2; rk[NR] = $3; rf[NR] = $4; n = NR }
    END { for (i = 200; i <= n; i++) { e = rd[i] - rf[i] - rk[i - 90] + rf[i - 90]; if (e > 1e-6 || e < -1e-6) bad++ } print bad + 0 }' step.csv)
[ "$res" -gt 100 ]
ok $? "a shift of 90 ms instead of 100 ms does not fit ($res samples off)"

# The lagged step against RK4 of (7) with the lag state, every 1 ms.
run -c "law const 0.3 lag 0.1; step all --no-plot; export csv lag.csv"
res=$(awk -F, "$MODEL$RK4"'
    function inp(t) { return t >= 0 ? DEG : 0 }
    NR == 1 { for (j = 1; j <= NF; j++) col[$j] = j; next }
    { tt[NR] = $1; rr[NR] = $(col["r [deg/s]"]); yy[NR] = $(col["Ay [g]"]); n = NR }
    END {
	u = 25; k = 0.3; lag = 0.1; delay = 0; kr = 0; h = 1e-3; B = R = Z = 0
	for (i = 2; i <= n; i++) {
		t = (i - 2) * h
		if (off(tt[i], t, 1e-9)) { print "time", tt[i], "want", t; exit }
		rhs(B, R, Z, inp(t), inp(t))
		ay = u * (db + R) / g
		if (off(rr[i], R / DEG, 1e-7 + 1e-8 * rr[i]) || off(yy[i], ay, 1e-8 + 1e-8 * ay)) {
			print "t", t, "r", rr[i], "want", R / DEG, "Ay", yy[i], "want", ay; exit
		}
		step4(t, h)
	}
	if (n < 2000) print "only", n, "rows"
    }' lag.csv)
[ "$rc" -eq 0 ] && [ -z "$res" ]
ok $? "the lagged step response of r and Ay = RK4 of the enlarged system${res:+: $res}"

# Yaw-rate feedback: wn and zeta from the roots of the closed-loop
# polynomial p2 s^2 + p1 s + p0 (see the README), at two speeds and gains.
POLY='END {
	p2 = M * u * I
	p1 = I * (c1 + c2) + M * (a * a * c1 + b * b * c2) + M * u * b * c2 * kr
	p0 = c1 * c2 * L * (L + kr * u) / u + M * u * (b * c2 - a * c1)
	printf "%.10g %.10g\n", sqrt(p0 / p2), p1 / (2 * sqrt(p0 * p2))
}'
for c in "25 0" "25 0.1" "40 0.25" "20 -0.1" "30 0.03"; do
	set -- $c
	run -c "set u $1; law front feedback $2; show wn zeta"
	got=$(printf '%s\n' "$out" | awk '$1 == "wn" { w = $3 } $1 == "zeta" { z = $3 } END { print w, z }')
	want=$(awk -v u="$1" -v kr="$2" "$MODEL$POLY" </dev/null)
	echo "$got $want" | awk '{ exit !(NF == 4 && $1 - $3 < 1e-3 * $3 && $3 - $1 < 1e-3 * $3 && $2 - $4 < 1e-3 * $4 && $4 - $2 < 1e-3 * $4) }'
	ok $? "feedback $2 at $1 m/s: wn, zeta = $got; the polynomial gives $want"
done
# A feed-forward ratio leaves them where front steer has them.
run -c "law const 0.4 delay 0.05; show wn zeta"
got=$(printf '%s\n' "$out" | awk '$1 == "wn" { w = $3 } $1 == "zeta" { z = $3 } END { print w, z }')
run -c "law front; show wn zeta"
want=$(printf '%s\n' "$out" | awk '$1 == "wn" { w = $3 } $1 == "zeta" { z = $3 } END { print w, z }')
[ -n "$got" ] && [ "$got" = "$want" ]
ok $? "a delayed feed-forward law has front steer's wn and zeta ($got)"
# The closed-loop critical speed: the lower root of L + kr u + K u^2 / g.
run -c "law front feedback -0.3; show u_crit stable"
got=$(printf '%s\n' "$out" | awk '$1 == "u_crit" { print $3 }')
want=$(awk "$MODEL"'END { K = M * g * (b * c2 - a * c1) / (L * c1 * c2); kr = -0.3
	print (-kr - sqrt(kr * kr - 4 * K * L / g)) / (2 * K / g) }' </dev/null)
awk -v a="$got" -v b="$want" 'BEGIN { exit !(a - b < 1e-3 * b && b - a < 1e-3 * b) }'
ok $? "feedback -0.3: u_crit = $got m/s, the root of the polynomial is $want"

# freq on an unstable closed loop says that no sinusoidal steady state
# exists, with eigenvalues that are the roots of the polynomial and the
# doubling time ln 2 / s of the growing one; a stable law says nothing.
run -c "law front feedback -0.3; freq 1 Hz --vs front"
got=$(printf '%s\n' "$out" | awk '/^  eigenvalues/ { print $2, $4 }
    /doubling every/ { print $(NF - 1) }' | tr '\n' ' ')
want=$(awk -v u=25 -v kr=-0.3 "$MODEL"'END {
	p2 = M * u * I
	p1 = I * (c1 + c2) + M * (a * a * c1 + b * b * c2) + M * u * b * c2 * kr
	p0 = c1 * c2 * L * (L + kr * u) / u + M * u * (b * c2 - a * c1)
	d = sqrt(p1 * p1 - 4 * p2 * p0); s1 = (-p1 + d) / (2 * p2); s2 = (-p1 - d) / (2 * p2)
	print s1, s2, log(2) / s1 }' </dev/null)
echo "$got | $want" | awk '{ for (i = 1; i <= 3; i++) { x = $i; y = $(i + 4)
	if (x - y > 1e-3 * (y < 0 ? -y : y) || y - x > 1e-3 * (y < 0 ? -y : y)) exit 1 }
	exit NF != 7 }'
r=$?
[ "$rc" -eq 0 ] && has "note: law front feedback -0.3 is unstable at u = 25 m/s" &&
    has "no sinusoidal steady state" && [ "$r" -eq 0 ]
ok $? "freq with an unstable feedback law says so, eigenvalues and doubling ($got| $want)"
n=$(printf '%s\n' "$out" | grep -c 'note: law')
[ "$n" -eq 1 ]
ok $? "freq --vs front: the stable front law gets no note ($n notes)"
run -c "preset oversteer; set u 40; freq 0.1 10 5 --no-plot"
[ "$rc" -eq 0 ] && has "note: law front is unstable at u = 40 m/s (u_crit = " &&
    has "no sinusoidal steady state"
ok $? "freq over a band above the oversteer car's u_crit says so"
run -c "preset oversteer; set u 30; freq 1 Hz; law zs; set u 25; freq 0.1 10 5 --no-plot"
[ "$rc" -eq 0 ] && ! has "note:" && ! has "steady state"
ok $? "freq below u_crit and on a stable car prints no note"

# The law command's syntax: it prints back what it was given, and refuses
# bad words with a message naming what is allowed, changing nothing.
run -c "law const 0.3 delay 50 ms lag 0.1 feedback 0.05; law"
has "law = const 0.3000 delay 0.05000 s lag 0.1000 s feedback 0.05000" ||
    has "law = const 0.3 delay 0.05 s lag 0.1 s feedback 0.05"
ok $? "law with delay, lag and feedback prints back in the same syntax${out:+: $out}"
for bad in "front delay -1|delay must be >= 0 s" "front delay|delay needs a time" \
    "front lag x|lag must be a number" "front feedback|feedback needs a gain" \
    "front delay 0.1 delay 0.2|delay given twice" "phase 0|f_eq" "phase 50 Hz|f_eq" \
    "front delay 5|delay" "front feedback 9|kr"; do
	words=${bad%%|*}
	msg=${bad#*|}
	run -c "law const 0.3; law $words; law"
	[ "$rc" -eq 1 ] && has_err "$msg" && has "law = const 0.3"
	ok $? "law $words is refused ($msg) and the law stays const 0.3"
	[ "$rc" -eq 1 ] && has_err "$msg" && has "law = const 0.3" || diag "$err" "$out"
done

tap_done
