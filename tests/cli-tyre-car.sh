#!/bin/sh
# cli-tyre-car.sh -- the car from above on the saturating tyre: at an
# instant of a drive an axle at its limit (its slip angle at or beyond
# alpha_sl) is said to slide, carries mu W (Table 1's static loads
# worked out here), has its wheels in a pen of their own and its force
# marked; the other axle and the linear tyre are not; and the steady
# turn drawn is the saturating car's, each axle carrying W Ay/g.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1

# value NAME: the value of a NAME = VALUE [UNIT] line of the last output.
value() {
	printf '%s\n' "$out" | awk -v n="$1" '$1 == n && $2 == "=" { print $3 }'
}
# near A B REL: |A - B| <= REL |B|.
near() {
	awk -v a="$1" -v b="$2" -v r="$3" 'BEGIN { d = a - b; if (d < 0) d = -d
	    if (b < 0) b = -b; exit !(a != "" && d <= r * b) }'
}
# Table 1's static axle loads, Wf = M g b/L, Wr = M g a/L [N].
Wf=$(awk 'BEGIN { print 1360 * 9.81 * 1.427 / 2.54 }')
Wr=$(awk 'BEGIN { print 1360 * 9.81 * 1.113 / 2.54 }')

# 20 deg on a front of mu 0.7: the front slides, the car ploughs.
run -c 'set tyre fiala; set mu_f 0.7; set df 20; drive step --no-plot; car 2'
check "fiala, 20 deg, mu_f 0.7: car at 2 s runs" [ "$rc" -eq 0 ]
check "the front axle is said to be at its limit" \
    has "front axle at its limit: |alpha_f| >= alpha_sl, it slides"
check "and carries mu_f Wf" near "$(value Fyf)" \
    "$(awk -v w="$Wf" 'BEGIN { print 0.7 * w }')" 2e-4
check "the rear is not at its limit" sh -c '! printf "%s\n" "$1" |
    grep -q "rear axle at its limit"' sh "$out"
check "the rear carries less than mu_r Wr" awk -v f="$(value Fyr)" \
    -v w="$Wr" 'BEGIN { exit !(f > 0 && f < 0.99 * w) }'
check "the legend names the axle at its limit" \
    has "at the limit, sliding: front axle"
check "its force is marked" has "!limit"

# 10 deg on mu 1: both axles slide, the car spins.
run -c 'set tyre fiala; set df 10; drive step --no-plot; car 2 --ascii'
check "10 deg: both axles at their limit" \
    has "at the limit, sliding: both axles"
check "the front carries Wf, the rear Wr" sh -c '
    [ "$(printf "%s\n" "$1" | grep -c "axle at its limit")" -eq 2 ]' sh "$out"
check "... Fyf = Wf" near "$(value Fyf)" "$Wf" 2e-4
check "... Fyr = Wr" near "$(value Fyr)" "$Wr" 2e-4
check "in ASCII too" sh -c 'printf "%s\n" "$1" | LC_ALL=C grep -q "[^ -~]"
    [ $? -ne 0 ]' sh "$out"

# The linear tyre: nothing has a limit.
run -c 'set df 20; drive step --no-plot; car 2'
check "linear tyre, 20 deg: no axle at a limit" sh -c '! printf "%s\n" "$1" |
    grep -q "at its limit\|at the limit\|!limit"' sh "$out"

# The steady turn on the saturating tyre: each axle carries W Ay/g.
run -c 'set tyre fiala; set df 4; show Ay_ss; car --no-plot'
ay=$(printf '%s\n' "$out" | sed -n 's/^Ay_ss = \([^ ]*\) g$/\1/p')
check "steady turn at 4 deg: Fyf = Wf Ay_ss/g" near "$(value Fyf)" \
    "$(awk -v w="$Wf" -v a="$ay" 'BEGIN { print w * a }')" 1e-3
check "... and Fyr = Wr Ay_ss/g" near "$(value Fyr)" \
    "$(awk -v w="$Wr" -v a="$ay" 'BEGIN { print w * a }')" 1e-3
run -c 'set df 4; show Ay_ss; car --no-plot'
lin=$(printf '%s\n' "$out" | sed -n 's/^Ay_ss = \([^ ]*\) g$/\1/p')
check "... which is not the linear tyre's turn ($ay g against $lin g)" \
    awk -v a="$ay" -v b="$lin" 'BEGIN { exit !(a < 0.95 * b) }'

tap_done
