#!/bin/sh
# cli-tyre.sh -- the saturating tyre from the command line: its
# parameters and their refusals, the readouts that follow it and their
# none cases, the save file, and drive on it against the linear tyre.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1

# value NAME: the value of a NAME = VALUE [UNIT] line of the last output.
value() {
	printf '%s\n' "$out" | awk -v n="$1" '$1 == n && $2 == "=" { print $3 }'
}

run -c 'show tyre mu_f mu_r K_local Ay_max'
check "the paper's linear tyre at the start" has "tyre = linear"
check "mu_f 1 at the start" has "mu_f = 1"
check "K_local is K for the linear tyre" has "K_local = 2.640 deg/g"
check "Ay_max none for the linear tyre, with the reason" \
    has "Ay_max = none (linear tyre: no limit)"

run -c 'set tyre fiala; show Ay_max K_local r_ss'
check "Table 1 on mu 1: Ay_max 1 g (the front saturates first)" \
    has "Ay_max = 1.000 g"
check "at 1 deg (0.2 g) K_local is above K, by (1 - 0.2)^(-2/3)" \
    awk -v k="$(value K_local)" 'BEGIN { exit !(k > 3.0 && k < 3.1) }'

run -c 'set tyre fiala; set df 20; show r_ss Ay_ss beta_ss R K_local'
for r in r_ss Ay_ss beta_ss R K_local; do
	check "20 deg beyond the front's limit: $r none" \
	    has "$r = none (beyond the front axle's limit"
done
run -c 'set tyre fiala; set mu_r 0.8; set df 6; show r_ss'
check "mu_r 0.8, 6 deg: beyond the rear's limit, a spin" \
    has "r_ss = none (beyond the rear axle's limit: no steady turn, the car spins)"
run -c 'set tyre fiala; set mu_r 0.8; show Ay_max'
check "mu_r 0.8 at 25 m/s: Ay_max below 0.8 g" \
    awk -v a="$(value Ay_max)" 'BEGIN { exit !(a > 0.6 && a < 0.8) }'

bad 'set tyre bogus' 'tyre must be linear or fiala (got "bogus")'
bad 'set mu_f 2.5' 'mu_f must be between 0.1 and 2 (got 2.5)'
bad 'set mu_r 0.05' 'mu_r must be between 0.1 and 2 (got 0.05)'
run -c 'set tyre fiala; set tyre 2; show tyre'
check "a refused tyre keeps the one in force" has "tyre = fiala"

# the save file holds the tyre as a word, and brings it back
run -c 'set tyre fiala; set mu_f 0.9; set mu_r 0.7; save t.state'
check "the save file holds tyre = fiala" grep -qx 'tyre = fiala' t.state
check "the save file is format 5" [ "$(head -n 1 t.state)" = "steerlab-state 5" ]
run -c 'load t.state; show tyre mu_f mu_r'
check "load brings the tyre back" has "tyre = fiala"
check "load brings mu_r back" has "mu_r = 0.7"
printf 'steerlab-state 5\ntyre = sticky\n' >bad.state
run -c 'load bad.state'
check "a save file with an unknown tyre is refused" \
    has_err 'tyre: unknown word "sticky" (linear or fiala)'

# drive on fiala tyres: at 3 deg the peaks part from the linear ones
run -c 'set df 3; drive lane-change 3 --no-plot'
lin=$(value beta_peak)
run -c 'set df 3; set tyre fiala; set mu_r 0.8; drive lane-change 3 --no-plot'
check "drive names the tyre in its title" \
    has "law front, fiala tyres, mu_f = 1, mu_r = 0.8, u = 25 m/s"
check "the rear saturating, beta peaks well above the linear car's ($lin deg)" \
    awk -v a="$(value beta_peak)" -v b="$lin" 'BEGIN { exit !(a > 1.3 * b) }'
run -c 'set df 0.01; drive lane-change 3 --no-plot'
lin=$(value Ay_peak)
run -c 'set df 0.01; set tyre fiala; drive lane-change 3 --no-plot'
check "at 0.01 deg (0.002 g) fiala and linear agree to 1e-3" \
    awk -v a="$(value Ay_peak)" -v b="$lin" 'BEGIN { d = a / b - 1
	exit !(d < 1e-3 && d > -1e-3) }'

tap_done
