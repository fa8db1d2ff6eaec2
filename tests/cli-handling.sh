#!/bin/sh
# cli-handling.sh -- the handling diagram and sweep Ay: its rows against
# the closed form of the research (equal mu, no compliance), the limit
# behaviour and where K holds, --front, the table of sweep Ay, sweep df
# on the saturating tyre, refusals, and the output at 80 columns in
# UTF-8 and in LANG=C.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1

# row Y COL: column COL (1-based) of the table row whose Ay/g is Y.
row() {
	printf '%s\n' "$out" | awk -v y="$1" -v c="$2" '$1 == y { print $c; exit }'
}

# near A B TOL: |A - B| <= TOL.
near() {
	awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d
	    exit !(a != "" && b != "" && d <= t) }'
}

run -c 'set tyre fiala; handling --no-plot'
check "handling: exit 0" [ "$rc" -eq 0 ]
check "handling: the title names the tyres" \
    has "handling: (df - dr) - L/R, fiala tyres, mu_f = 1, mu_r = 1"
# H = 3 mu K (1 - (1 - (Ay/g)/mu)^(1/3)), K = 2.640 deg/g
want=$(awk 'BEGIN { K = 1360 * 9.81 * (1.427 / 2.54 / 61170 - 1.113 / 2.54 / 76470)
    printf "%.6f", 3 * K * (1 - (1 - 0.5) ^ (1 / 3)) * 45 / atan2(1, 1) }')
check "handling: H at 0.5 g is 3 mu K (1 - 0.5^(1/3)) = $want deg" \
    near "$(row 0.5 2)" "$want" 0.001
check "handling: K_local at 0 is K" [ "$(row 0 3)" = "2.64" ]
check "handling: limit understeer for Table 1" \
    has "limit understeer: the front axle saturates first, at Ay/g = mu_f = 1"
check "handling: K within 10% of K_local up to 0.1332 g" \
    has "the linear K = 2.64 deg/g is within 10% of K_local up to Ay/g = 0.1332"
check "handling: the turn now at 1 deg" has "now (df = 1 deg, u = 25 m/s): Ay/g = "

run -c 'set tyre fiala; set mu_r 0.8; handling --no-plot'
check "handling: mu_r 0.8 is limit oversteer" \
    has "limit oversteer: the rear axle saturates first, by Ay/g = mu_r = 0.8"
check "handling: with Ay_max at 25 m/s" has "largest steady Ay at u = 25 m/s: Ay_max = "
run -c 'handling --no-plot'
check "handling: the linear tyre has no limit" \
    has "linear tyre: H = K Ay/g at every Ay, no limit"

# --front: df - L/R, where the laws differ
run -c 'set tyre fiala; handling --front --vs zs --no-plot'
check "handling --front: a column per law" has "df-L/R.zs"
check "handling --front: at Ay = 0 both 0" [ "$(row 0 5) $(row 0 6)" = "0 0" ]
a=$(row 0.5 5)
b=$(row 0.5 6)
check "handling --front: zero sideslip needs more front steer ($a, $b deg)" \
    awk -v a="$a" -v b="$b" 'BEGIN { exit !(b > a && a > 0) }'

# sweep Ay: the same as a table
run -c 'set tyre fiala; sweep Ay 0 0.5 6 --no-plot'
check "sweep Ay: exit 0" [ "$rc" -eq 0 ]
check "sweep Ay: six levels, the last 0.5" near "$(row 0.5 2)" "$want" 0.001
bad 'set tyre fiala; sweep Ay 0 1.2 5' 'sweep Ay: FROM and TO must be numbers with 0 <= FROM < TO < 1 g'
bad 'sweep Ay 0 0.5 x' 'sweep Ay: N must be a whole number from 2 to 500'
bad 'handling extra' 'too many arguments; usage: handling'

# sweep df on the saturating tyre: none beyond the front's limit
run -c 'set tyre fiala; sweep df 1 30 3 --no-plot'
check "sweep df on fiala: a row beyond the limit is none, with the reason" \
    has "beyond the front axle's limit"

# 80 columns, UTF-8 and LANG=C
run -c 'set tyre fiala; handling --front'
w=$(printf '%s\n' "$out" | wc -L)
check "handling in UTF-8: the plot is drawn" has "Ay/g"
check "handling in UTF-8: no line wider than 80 columns ($w)" [ "$w" -le 80 ]
export LC_ALL=C
run -c 'set tyre fiala; handling'
check "handling in LANG=C: exit 0" [ "$rc" -eq 0 ]
check "handling in LANG=C: only ASCII" \
    sh -c '! LC_ALL=C grep -q "[^ -~]" "$1"' sh "$T/out"
w=$(printf '%s\n' "$out" | wc -L)
check "handling in LANG=C: no line wider than 80 columns ($w)" [ "$w" -le 80 ]

tap_done
