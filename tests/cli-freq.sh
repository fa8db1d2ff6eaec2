#!/bin/sh
# cli-freq.sh -- the freq command: gain and phase of r/df and Ay/df
# against the transfer functions of (7) evaluated here in awk with complex
# arithmetic, the band table and Bode plots, and bad arguments.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1

# H(jw) = C (jw I - A)^-1 B for the Table 1 car at 25 m/s with ratio k:
# r/df [1/s] and Ay/df [g/deg], phases in degrees.
REF='BEGIN {
	M = 1360; a = 1.113; b = 1.427; I = 2500; Caf = 61170; Car = 76470
	g = 9.81; pi = atan2(0, -1); L = a + b; u = 25
}
function zsk(uu) {
	return (-b + M * a * uu * uu / (Car * L)) / \
	    (a + M * b * uu * uu / (Caf * L))
}
function H(f, k,    w, a11, a12, a21, a22, b1, b2, dre, dim, n2re, n2im, \
    n1re, n1im, m, are, aim) {
	w = 2 * pi * f
	a11 = -(Caf + Car) / (M * u); a12 = -1 - (a * Caf - b * Car) / (M * u * u)
	a21 = -(a * Caf - b * Car) / I; a22 = -(a * a * Caf + b * b * Car) / (I * u)
	b1 = (Caf + k * Car) / (M * u); b2 = (a * Caf - k * b * Car) / I
	dre = a11 * a22 - w * w - a12 * a21; dim = -w * (a11 + a22)
	n2re = a21 * b1 - a11 * b2; n2im = w * b2
	n1re = -a22 * b1 + a12 * b2; n1im = w * b1
	m = dre * dre + dim * dim
	rre = (n2re * dre + n2im * dim) / m; rim = (n2im * dre - n2re * dim) / m
	# Ay = u (jw beta + r): numerator u (jw n1 + n2)
	are = u * (-w * n1im + n2re); aim = u * (w * n1re + n2im)
	ayre = (are * dre + aim * dim) / m; ayim = (aim * dre - are * dim) / m
	rgain = sqrt(rre * rre + rim * rim); rph = atan2(rim, rre) * 180 / pi
	aygain = sqrt(ayre * ayre + ayim * ayim) / g * pi / 180
	ayph = atan2(ayim, ayre) * 180 / pi
}
function off(x, y, tol) { return x - y > tol || y - x > tol }'

# row LAW: the fields of one law in the single-frequency table.
row() {
	printf '%s\n' "$out" | awk -v law="$1" '$1 == law && NF == 7'
}

# one LAW KEXPR F: the model's gain and phase at F Hz against H.
one() {
	run -c "law $1; freq $3 Hz"
	res=$(row "$1" | awk "$REF"'
	    { H('"$3"', '"$2"')
		if (off($2, rgain, 1e-3 * rgain)) print "r gain", $2, "want", rgain
		if (off($3, 20 * log(rgain) / log(10), 1e-2)) print "r dB", $3
		if (off($4, rph, 0.05)) print "r phase", $4, "want", rph
		if (off($5, aygain, 1e-3 * aygain)) print "Ay gain", $5, "want", aygain
		if (off($7, ayph, 0.05)) print "Ay phase", $7, "want", ayph
		n++ }
	    END { if (n != 1) print "no row" }')
	if [ "$rc" -eq 0 ] && [ -z "$res" ]; then
		ok 0 "freq $3 Hz, law $1: gain and phase of r/df, Ay/df"
	else
		ok 1 "freq $3 Hz, law $1: gain and phase of r/df, Ay/df"
		diag "$res" "$err" "$out"
	fi
}
one front 0 1
one front 0 0.2
one zs "zsk(25)" 1
one zs "zsk(25)" 3

# At a very low frequency the gain is the steady state per degree (8).
run -c 'freq 0.0001; show r_ss'
rss=$(printf '%s\n' "$out" | awk '$1 == "r_ss" { print $3 }')
gain=$(row front | awk '{ print $2 }')
check "freq near 0 Hz: r/df gain = r_ss / df" \
    awk -v a="$gain" -v b="$rss" 'BEGIN { exit !(a - b < 2e-3 * b && b - a < 2e-3 * b) }'

# A band: log-spaced rows, Bode plots with a log axis.
run -c 'freq 0.1 10 5 --no-plot'
check "freq band: exit 0" [ "$rc" -eq 0 ]
f=$(printf '%s\n' "$out" | awk '$1 ~ /^[0-9]/ && NF == 7 { printf "%s ", $1 }')
check "freq band: 0.1 0.3162 1 3.162 10" [ "$f" = "0.1 0.3162 1 3.162 10 " ]
run -c 'freq 0.1 10 5'
check "freq band: gain plot" has "gain [dB]"
check "freq band: phase plot" has "phase [deg]"
braille=$(printf '\342\240')
check "freq band: UTF-8 braille" has "$braille"
run -c 'law zs; freq --vs front --no-plot'
check "freq default band: 41 rows per law" \
    [ "$(printf '%s\n' "$out" | awk '$1 ~ /^[0-9]/ && NF == 7' | wc -l)" -eq 82 ]
run --ascii -c 'law zs; freq --vs front'
check "freq --vs front: exit 0" [ "$rc" -eq 0 ]
check "freq --vs: legend names both laws" sh -c 'printf "%s\n" "$1" | grep -q "r/df front" && printf "%s\n" "$1" | grep -q "Ay/df zs"' sh "$out"
check "freq --ascii: only ASCII bytes" \
    sh -c '! LC_ALL=C grep -q "[^ -~]" "$1"' sh "$T/out"

bad 'freq 0' "frequencies must be above 0"
bad 'freq -1 Hz' "frequencies must be above 0"
bad 'freq 5000' "at most 1000 Hz"
bad 'freq 10 1' "FROM must be below TO"
bad 'freq 0.1 10 1' "N must be a whole number from 2 to 1000"
bad 'freq 0.1 10 5000' "from 2 to 1000"
bad 'freq 1 2 3 4' "too many arguments"
bad 'freq 1x' "F: bad number"
bad 'freq 1 --vs bogus' "unknown law"

"$STEERLAB" -c 'law zs; freq --vs front --vs honda' >"$T/a" 2>&1
"$STEERLAB" -c 'law zs; freq --vs front --vs honda' >"$T/b" 2>&1
check "deterministic output" cmp -s "$T/a" "$T/b"

tap_done
