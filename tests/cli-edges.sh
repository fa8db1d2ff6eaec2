#!/bin/sh
# cli-edges.sh -- the edges of the physics as show prints them: the sign
# rule of t*, the phase law where it has no k, the search for u_char
# (tables, poles, u_crit), an exactly neutral car, and sweeps that go on
# past a speed without k.  The values come from an independent check of
# the model; the physics of each is in model/mdl.c and tests/test_model.c.

. "${srcdir:-.}/tests/lib.sh"

# shows CMDS TEXT...: every TEXT is a line of the output of steerlab -c CMDS.
shows() {
	cmds=$1
	shift
	run -c "$cmds"
	st=0
	for want in "$@"; do
		printf '%s\n' "$out" | grep -qxF -- "$want" || st=1
	done
	ok $st "$cmds: $*"
	[ $st -eq 0 ] || diag "rc=$rc" "$out" "$err"
}

# t*: the first yaw motion heads for the steady state when
# (1 - k)(1 - Qk) > 0.  With k = 1.1 on the oversteering preset 1 - Qk > 0
# but 1 - k < 0, so the yaw rate starts the wrong way: no t*.
shows 'preset oversteer; law const 1.1; show t*' \
    't* = none ((1 - k)(1 - Qk) < 0: the first yaw motion is away from the steady turn)'
# Past k = 1 on Table 1 both factors are negative: r_ss and dr/dt(0+) are
# both negative and t* = r_ss / dr/dt(0+) exists, close to t90_r.
shows 'law const 1.2; show t* t90_r' 't* = 0.03631 s' 't90_r = 0.03706 s'

# The phase law has no k at 2 m/s; K, Q, L, Wf, stability and wn belong to
# the car and to A and are still shown.  Only what needs k is none.
shows 'law phase; set u 2; show K Q L Wf stable wn' \
    'K = 2.640 deg/g' 'Q = 1.603' 'L = 2.540 m' 'Wf = 7495 N' \
    'stable = yes' 'wn = 47.28 rad/s'
run -c 'law phase; set u 2; show k k_L r_ss t* lag_r'
n=$(printf '%s\n' "$out" | grep -c '= none (phase law: no k')
[ "$rc" -eq 0 ] && [ "$n" -eq 5 ]
ok $? "law phase at 2 m/s: k, k_L, r_ss, t*, lag_r are none, with the reason"

# u_char is the first speed where the radius doubles: with k = 0.6 only
# between 3 and 5 m/s that is at 3.568 m/s.
shows 'law speed-table 3:0 4:0.6 5:0; show u_char' 'u_char = 3.568 m/s'
# The phase law's k has no limit at standstill: no low-speed radius, so
# no u_char, with a delay and feedback as without.
shows 'law phase 2.6 delay 0.2 feedback -0.05; show u_char' \
    "u_char = none (the phase law's k has no limit at standstill, so there is no low-speed radius to double (sweep u --plot rgain shows where r/df peaks))"
# Zero sideslip with feedback -5 on the oversteering preset: where
# 1 - k_zs = 0 the radius jumps from +inf to -inf (a pole, not a root), and
# the closed loop is unstable at every speed: no u_char; u_crit and R agree.
shows 'preset oversteer; law zs feedback -5; show u_char u_crit R' \
    'u_char = none (unstable at every speed up to 150 m/s: no steady turn)' \
    'u_crit = none (the closed loop is unstable already at 1 m/s)' \
    'R = none (the closed loop is unstable at this speed: no steady turn)'
# (33) gives 23.72 m/s for this oversteering car, above u_crit, where there
# is no steady turn to have twice the radius.
shows 'set M 1000; set a 1.5; set b 1; set I 1500; set Caf 150000; set Car 30000; law zs; show u_crit u_char' \
    'u_crit = 12.01 m/s' \
    'u_char = none ((33) lies above u_crit, where there is no steady turn: the radius never doubles)'

# a C'af = b C'ar: exactly neutral.  K is zero, not a rounding residue.
shows 'set M 1400; set a 1; set b 1.5; set I 2200; set Caf 60000; set Car 40000; show K u_crit' \
    'K = 0 deg/g' 'u_crit = none (neutral steer: stable at every speed)'

# The virtual tests with yaw-rate feedback: the rear steers (kr r) even
# with law front, so K comes from the net steer, (18) and (19), and (27),
# which takes dr = k_L df, does not hold.  Every stated K adds up.
run -c 'law front feedback 0.1; test constant-radius 50 --no-plot'
has 'by (18), K = d(df-dr) - d(L/R) = 2.64 - 0 = 2.64' && ! has '- -' &&
    ! has 'by (15)'
ok $? "constant radius with feedback: K by (18) from the net steer"
run -c 'law front feedback 0.1; test constant-speed 25 --no-plot'
has 'by (19), K = d(df-dr) - gL/u^2 = 4.925 - 2.284 = 2.64' &&
    ! has 'by (17)'
ok $? "constant speed with feedback: K by (19), not (17) 7.173 - 2.284"
run -c 'law const 0.3 feedback 0.1; test constant-speed 25 --no-plot'
has '(27) does not apply' && ! has '4.889'
ok $? "constant speed, k = 0.3 and feedback: no K = 4.889 by (27)"
run -c 'law const 0.3; test constant-speed 25 --no-plot'
has 'by (27), with k_L = 0.3: K = d(df) (1 - k_L) - gL/u^2 = 7.035 x 0.7 - 2.284 = 2.64'
ok $? "constant speed, k = 0.3 alone: (27) gives K = 2.64"
run -c 'preset oversteer; law front; test constant-steer 1 --no-plot'
has 'K = d(df-dr) - d(L/R) = 0 - 1.149 = -1.149' &&
    has 'L/R rises with the slope -K = 1.149 deg/g'
ok $? "constant steer, oversteer: L/R rises with slope -K when K < 0"

# Sweeps go on past a row where the law has no k: the phase law has none
# at 1 m/s; that row is none, the others are computed, and why is said.
run -c 'law phase; sweep u 1 10 4 --no-plot'
[ "$rc" -eq 0 ] && printf '%s\n' "$out" | grep -q '^ *1 *none *none' &&
    printf '%s\n' "$out" | grep -q '^ *4 *-0\.978 ' &&
    has 'k, t*, t90_r, t90_Ay, r_ss, Ay_ss, dr none: phase law: no k'
ok $? "law phase; sweep u 1 10 4: the 1 m/s row is none, the sweep goes on"
# The constant-radius test runs at 2.1 to 7 m/s: its slowest rows have no
# k; they are none and left out of the fit, which still gives K.
run -c 'law phase; test constant-radius 10 --no-plot'
[ "$rc" -eq 0 ] && printf '%s\n' "$out" | grep -q '^ *0\.04545 *2\.112 *none' &&
    has 'rows with none are left out of the fits' &&
    has 'K from this test = 2.64 deg/g'
ok $? "law phase; test constant-radius 10: rows without k are none"
# freq with a second law that has no k at this speed: its columns are
# none, the first law's are computed.
run -c 'set u 2; freq 1 --vs phase'
[ "$rc" -eq 0 ] && printf '%s\n' "$out" | grep -q '^  front  *0\.7704' &&
    printf '%s\n' "$out" | grep -q '^  phase 1 Hz  *none' &&
    has 'law phase 1 Hz: none: phase law: no k'
ok $? "set u 2; freq 1 --vs phase: the phase law is none, front is computed"

# Help that states these rules says the corrected one.  A damping ratio
# above 1 does not rule out overshoot: the numerator zero of r makes this
# well-damped car overshoot by 19.9%.
shows 'preset oversteer; set u 4; law const 0.9; show zeta' 'zeta = 1.013'
run -c 'preset oversteer; set u 4; law const 0.9; step r --no-plot'
printf '%s\n' "$out" | grep -q '^  const 0\.9 .* 19\.86$'
ok $? "zeta = 1.013 and still 19.86% overshoot of r"
run -c 'help zeta'
has 'numerator zero' && ! has 'at or above 1 it does not'
ok $? "help zeta: overshoot is possible at zeta >= 1"
run -c 'help lag_Ay'
has '12.8, 19.2 and 24.8 deg at 3, 5 and 10 m/s' && ! has 'makes Ay lead.'
ok $? "help lag_Ay: zero sideslip lags at low speed"
run -c 'help t*'
has '(1 - k)(1 - Q k) > 0'
ok $? "help t*: the sign rule (1 - k)(1 - Q k) > 0"

tap_done
