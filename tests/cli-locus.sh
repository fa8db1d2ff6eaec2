#!/bin/sh
# cli-locus.sh -- the locus command: its table against the quadratic
# formula worked in awk from Table 1, the oversteering car's pole
# crossing 0 at u_crit, feed-forward moving no pole and feedback moving
# them, the lag's pole, wn and zeta of an unstable pair, the plot at
# 80x24 in UTF-8 and in the C locale, export, and bad arguments.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1

# rows: the table rows of the last output (lines starting with a speed).
rows() {
	printf '%s\n' "$out" | awk '$1 ~ /^[0-9][0-9.e+]*$/ && NF >= 5'
}

run -c 'locus --no-plot'
check "locus: exit 0" [ "$rc" -eq 0 ]
check "locus: the title names the law, the speeds and their number" \
    has "locus: law front, u from 1 to 60 m/s, 60 speeds"
n=$(rows | wc -l)
check "locus: 60 rows by default ($n)" [ "$n" -eq 60 ]
check "locus: from 1 to 60 m/s" sh -c \
    '[ "$(printf "%s\n" "$1" | head -n 1 | awk "{ print \$1 }")" = 1 ] &&
     [ "$(printf "%s\n" "$1" | tail -n 1 | awk "{ print \$1 }")" = 60 ]' \
    - "$(rows)"
check "locus: u_char of Table 1 with the poles there" \
    has "u_char = 23.25 m/s: poles -4.167 + 3.933i and conjugate there"
check "locus: no u_crit for an understeering car" \
    has "u_crit = none (understeer (K > 0): stable at every speed)"

# One row against (7) worked here: tr/2 +- sqrt((tr/2)^2 - det).
run -c 'locus 25 26 2 --no-plot'
row=$(rows | head -n 1)
want=$(awk 'BEGIN { M = 1360; a = 1.113; b = 1.427; I = 2500; cf = 61170
    cr = 76470; u = 25
    a11 = -(cf + cr) / (M * u); a12 = -1 - (a * cf - b * cr) / (M * u * u)
    a21 = -(a * cf - b * cr) / I; a22 = -(a * a * cf + b * b * cr) / (I * u)
    s = (a11 + a22) / 2; det = a11 * a22 - a12 * a21
    printf "%.4g %.4gi %.4g %.4g", s, sqrt(det - s * s), sqrt(det), -s / sqrt(det) }')
got=$(printf '%s\n' "$row" | awk '{ print $2, $4, $8, $9 }')
check "locus at 25 m/s: Re, Im, wn and zeta are (7)'s ($got; $want)" \
    [ "$got" = "$want" ]
check "locus at 25 m/s: a conjugate pair, stable" sh -c \
    'printf "%s\n" "$1" | grep -qE "^ +25 +-[0-9.]+ \+ [0-9.]+i +-[0-9.]+ - [0-9.]+i .* yes$"' \
    - "$row"

# The oversteering car: a real pole crosses 0 at u_crit (35).
run -c 'preset oversteer; locus 30 40 11 --no-plot'
check "oversteer: u_crit named, the other pole with it" \
    has "u_crit = 35.25 m/s: a real pole crosses 0 there (the other is at"
check "oversteer: stable up to 35, not from 36 m/s on" sh -c \
    'printf "%s\n" "$1" | awk "\$1 <= 35 && \$NF != \"yes\" { exit 1 }
        \$1 >= 36 && \$NF != \"no\" { exit 1 }"' - "$(rows)"
check "oversteer: the pole right of 0 is positive above u_crit" sh -c \
    'printf "%s\n" "$1" | awk "\$1 == 36 { exit !(\$2 > 0) }"' - "$(rows)"

# Feed-forward moves no pole; feedback does.
run -c 'locus 5 50 10 --no-plot'
front=$(rows)
run -c 'law zs delay 0.05; locus 5 50 10 --no-plot'
check "zero sideslip with a delay: front steer's poles" [ "$(rows)" = "$front" ]
run -c 'law const 0.3; locus 5 50 10 --no-plot'
check "a constant k: front steer's poles" [ "$(rows)" = "$front" ]
run -c 'law front feedback 0.1; locus 5 50 10 --no-plot'
check "yaw-rate feedback moves the poles" [ "$(rows)" != "$front" ]
run -c 'law const 0.2 lag 0.1; locus 5 50 10 --no-plot'
check "a lag adds its own pole, fixed" has "the lag's pole: -10 1/s at every speed"
run -c 'law zs; locus 5 50 10 --no-plot --vs front --vs "front feedback 0.1"'
check "--vs: a table for each law" sh -c \
    'printf "%s\n" "$1" | grep -c "^law " | grep -qx 3' - "$out"

# An unstable complex pair has wn and zeta < 0, in the locus and in show.
run -c 'law const 0.17071 feedback -0.114; locus 56.45 57 2 --no-plot'
check "an unstable pair: zeta < 0 in the table" sh -c \
    'printf "%s\n" "$1" | awk "NR == 1 { exit !(\$9 < 0 && \$NF == \"no\") }"' \
    - "$(rows)"
run -c 'law const 0.17071 feedback -0.114; set u 56.45; show wn zeta stable'
check "an unstable pair: show gives wn and zeta < 0" sh -c \
    'printf "%s\n" "$1" | grep -qx "wn = 3.485 rad/s" &&
     printf "%s\n" "$1" | grep -qx "zeta = -0.2214"' - "$out"

# The plot at 80x24: UTF-8 and the C locale.
run -c 'locus --size 80x24'
plot=$(printf '%s\n' "$out" | sed -n '/^Im \[1\/s\]/,$p')
n=$(printf '%s\n' "$plot" | wc -l)
check "locus plot: 24 rows ($n)" [ "$n" -eq 24 ]
w=$(printf '%s\n' "$plot" | LC_ALL=C.UTF-8 wc -L)
check "locus plot: at most 80 columns ($w)" [ "$w" -le 80 ]
check "locus plot: Re across, Im up" sh -c \
    'printf "%s\n" "$1" | grep -q "Re \[1/s\]" && printf "%s\n" "$1" | grep -q "^Im \[1/s\]"' \
    - "$plot"
check "locus plot: the marks labelled with speeds, u and u_char" sh -c \
    'printf "%s\n" "$1" | grep -q "u=25" && printf "%s\n" "$1" | grep -q "u_char" &&
     printf "%s\n" "$1" | grep -q "20" && printf "%s\n" "$1" | grep -q "40"' - "$plot"
check "locus plot: its note says what it leaves out" \
    has "every 20 m/s; @ u = 25 m/s; C u_char, X u_crit; left out: u <= 6 m/s"
LC_ALL=C.UTF-8 run -c 'locus --size 80x24'
check "locus plot in UTF-8: braille and bullets" sh -c \
    'printf "%s\n" "$1" | grep -q "•"' - "$out"
LC_ALL=C LANG=C run -c 'preset oversteer; locus 10 60 --size 80x24'
check "locus in the C locale: exit 0" [ "$rc" -eq 0 ]
check "locus in the C locale: only ASCII bytes" \
    sh -c '! printf "%s" "$1" | LC_ALL=C grep -q "[^ -~]"' - "$out"
check "locus in the C locale: u_crit marked" sh -c \
    'printf "%s\n" "$1" | grep -q "Xu_crit\|u_critX"' - "$out"
check "locus in the C locale: 80x24" sh -c \
    '[ "$(printf "%s\n" "$1" | sed -n "/^Im \[1\/s\]/,\$p" | wc -l)" -eq 24 ] &&
     [ "$(printf "%s\n" "$1" | sed -n "/^Im \[1\/s\]/,\$p" | wc -L)" -le 80 ]' - "$out"

# Export: the columns of every law.
run -c 'locus 1 60 5 --no-plot --vs "front feedback 0.1"; export csv l.csv'
check "export csv after locus: exit 0" [ "$rc" -eq 0 ]
check "export csv: u and each law's poles, wn, zeta, stable, lag_pole" sh -c \
    'head -n 1 l.csv | grep -q "^u \[m/s\],re1 \[1/s\],im1 \[1/s\],re2 \[1/s\],im2 \[1/s\],wn \[rad/s\],zeta \[-\],stable \[-\],lag_pole \[1/s\],re1.front_feedback_0.1 \[1/s\]"'
n=$(wc -l <l.csv)
check "export csv: a row per speed ($n)" [ "$n" -eq 6 ]

# The static margin: K's sign, the neutral-steer point behind the cg.
run -c 'show SM K; preset oversteer; show SM'
check "SM of Table 1: positive, (b C'ar - a C'af) / ((C'af + C'ar) L)" \
    has "SM = $(awk 'BEGIN { printf "%.4g", (1.427 * 76470 - 1.113 * 61170) / ((61170 + 76470) * 2.54) }')"
check "SM of the oversteering preset: negative" sh -c \
    'printf "%s\n" "$1" | tail -n 1 | grep -q "^SM = -0\.0"' - "$out"
run -c 'help SM'
check "help SM explains the neutral-steer point and K's sign" sh -c \
    'printf "%s\n" "$1" | grep -q "neutral-steer point" && printf "%s\n" "$1" | grep -q "sign"' - "$out"

# One rule for the phase law's u_char: none, whatever its dynamics.
for l in "phase" "phase 20 Hz" "phase 20 Hz feedback 0.1" "phase 20 Hz delay 0.05"; do
	run -c "law $l; show u_char"
	check "law $l: u_char none, the phase law's rule" \
	    has "u_char = none (the phase law's k has no limit at standstill"
done
run -c 'help u_char'
check "help u_char says the phase law's rule" has "The phase law has none,"
run -c 'help law'
check "help law says why the phase law's k is limited to [-1, 1]" \
    has "the one in [-1, 1] of"

# Gains against speed: sweep u has r_ss/df, Ay_ss/df, beta_ss/df, wn, zeta.
run -c 'sweep u 10 40 4 --no-plot'
g=$(printf '%s\n' "$out" | awk '/^gains/ { on = 1 } on && $1 == 20 && NF == 6 { print $2, $3, $5, $6 }')
want=$(awk 'BEGIN { M = 1360; a = 1.113; b = 1.427; I = 2500; cf = 61170
    cr = 76470; u = 20; L = a + b; K = M * b / (L * cf) - M * a / (L * cr)
    r = u / (L + u * u * K)
    a11 = -(cf + cr) / (M * u); a12 = -1 - (a * cf - b * cr) / (M * u * u)
    a21 = -(a * cf - b * cr) / I; a22 = -(a * a * cf + b * b * cr) / (I * u)
    det = a11 * a22 - a12 * a21
    printf "%.4g %.4g %.4g %.4g", r, u * r / 9.81 * 3.14159265358979 / 180,
        sqrt(det), -(a11 + a22) / 2 / sqrt(det) }')
check "sweep u: rgain, Aygain (8), (9), wn and zeta at 20 m/s ($g; $want)" \
    [ "$g" = "$want" ]
run -c 'sweep u 1 60 60 --plot rgain'
peak=$(printf '%s\n' "$out" | awk '/^gains/ { on = 1 } on && NF == 6 && $1 ~ /^[0-9]/ { if ($2 > m) { m = $2; u = $1 } } END { print u }')
check "sweep u --plot rgain: the yaw-rate gain peaks at u_char, 23.25 m/s ($peak)" \
    awk -v p="$peak" 'BEGIN { exit !(p >= 22.5 && p <= 24) }'
check "sweep u --plot rgain: plotted" has "rgain [1/s]"
run -c 'law zs; sweep u 1 60 60 --no-plot'
peak=$(printf '%s\n' "$out" | awk '/^gains/ { on = 1 } on && NF == 6 && $1 ~ /^[0-9]/ { if ($2 > m) { m = $2; u = $1 } } END { print u }')
check "zero sideslip: the yaw-rate gain peaks near (33), 9.44 m/s ($peak)" \
    awk -v p="$peak" 'BEGIN { exit !(p >= 9 && p <= 10) }'
bad 'sweep u 1 60 10 --plot wn,zeta' "different units"
bad 'sweep u 1 60 10 --plot gain' "allowed are k, t*, t90_r, t90_Ay, r_ss, Ay_ss, dr, rgain, Aygain, bgain, wn, zeta"
run -c 'sweep df 0 2 3 --no-plot'
check "sweep df from 0: no gain per df at 0, said" \
    has "rgain, Aygain, bgain none: no front steer: no gain per df"

# Bad arguments: named, refused, nothing changed.
bad 'locus 5' "locus: expected no speeds, or U0 U1 and an optional N"
bad 'locus 10 5' "locus: locus U1 must be above U0 (got 10 to 5 m/s)"
bad 'locus 0.5 10' "locus: locus U0 = 0.5 m/s: u (speed) must be finite and >= 1 m/s"
bad 'locus 1 60 1' "locus N"
bad 'locus 1 60 1001' "locus N"
bad 'locus 1 x' "locus U1"
bad 'locus 1 60 10 20' "locus: expected no speeds"
run -c 'locus 10 5; show u'
check "a refused locus changes nothing" has "u = 25 m/s"

# A speed range of 1e31 m/s puts u_char's mark some 1e30 cells off the
# plot, which once overflowed the conversion to a column (the command
# fuzzer found it; the sanitizer build catches it).
run -c 'locus 2 8888888888888888888888888888888'
[ "$rc" -eq 0 ] && has "Re [1/s]" && [ -z "$err" ]
ok $? "a locus to 1e31 m/s is drawn, its far marks left out"

tap_done
