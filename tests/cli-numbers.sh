#!/bin/sh
# cli-numbers.sh -- the readouts of the Table 1 car at 25 m/s and 1 deg,
# for front steer, zero sideslip and the Honda law, checked against the
# paper's closed forms computed here in awk, independently of the model:
# (1) k, (8) r_ss, (9) Ay_ss, (11) K, (28) R, (29)/(33) u_char, (41) t*,
# (42) Q.

. "${srcdir:-.}/tests/lib.sh"

# ref LAW_K: print "NAME VALUE" reference lines for ratio k (or "zs").
ref() {
	awk -v law="$1" 'BEGIN {
		M = 1360; a = 1.113; b = 1.427; I = 2500
		Caf = 61170; Car = 76470; g = 9.81; u = 25
		pi = atan2(0, -1); df = pi / 180; L = a + b
		Wf = M * g * b / L; Wr = M * g * a / L
		K = Wf / Caf - Wr / Car				# (11) [rad/g]
		Q = b * Car / (a * Caf)				# (42)
		if (law == "zs")				# (1)
			k = (-b + M * a * u * u / (Car * L)) / \
			    (a + M * b * u * u / (Caf * L))
		else
			k = law + 0
		r = u * df * (1 - k) / (L + K * u * u / g)	# (8) [rad/s]
		rf = u * df / (L + K * u * u / g)		# front steer only
		tf = rf * I / (a * Caf * df)			# (36)-(38), k = 0
		ts = tf * (1 - k) / (1 - Q * k)			# (41)
		if (law == "zs")
			uc = sqrt(g * a / (Wf / Caf))		# (33)
		else
			uc = sqrt(g * L / K)			# (29)
		printf "k %.10g\n", k
		printf "K %.10g\n", K * 180 / pi
		printf "Q %.10g\n", Q
		printf "r_ss %.10g\n", r * 180 / pi
		printf "Ay_ss %.10g\n", u * r / g		# (9) [g]
		printf "R %.10g\n", u / r			# (28)
		printf "t* %.10g\n", ts
		printf "u_char %.10g\n", uc
	}'
}

# check LAW REFLAW NAMES...: expect each NAME within 0.05% of the reference.
check_law() {
	law=$1
	reflaw=$2
	shift 2
	cmds="law $law"
	for name in "$@"; do
		v=$(ref "$reflaw" | awk -v n="$name" '$1 == n { print $2 }')
		cmds="$cmds; expect $name $v 0.05%"
	done
	run -c "$cmds"
	if [ "$rc" -eq 0 ]; then
		ok 0 "law $law: $* match the closed forms"
	else
		ok 1 "law $law: $* match the closed forms"
		diag "$cmds" "$out" "$err"
	fi
}

check_law front 0 k K Q r_ss Ay_ss R t\* u_char
check_law zs zs k K Q r_ss Ay_ss R t\* u_char

# The figures the paper and the task quote, as show prints them.
run -c 'law zs; show k K u_crit beta_ss'
has 'k = 0.3861' && has 'K = 2.640 deg/g' && has 'u_crit = none (' && \
    printf '%s\n' "$out" | grep -q '^beta_ss = -\{0,1\}[0-9.e+-]* deg$'
ok $? 'zero sideslip at 25 m/s: k = 0.3861, K = 2.64 deg/g, no u_crit'
run -c 'law zs; expect beta_ss 0 1e-9'
[ "$rc" -eq 0 ]
ok $? 'zero sideslip: beta_ss = 0'
run -c 'show K Q'
has 'K = 2.640 deg/g' && has 'Q = 1.603'
ok $? 'Table 1: K = 2.640 deg/g (the paper: 2.64), Q = 1.603'

# Honda: an amplitude law, so k comes from the model's curve; the rest
# must follow from that k by (8), (9), (28) and (41).
run -c 'law honda; show k'
k=$(printf '%s\n' "$out" | sed -n 's/^k = //p')
[ -n "$k" ] && awk -v k="$k" 'BEGIN { exit !(k > 0.3 && k < 0.7) }'
ok $? "honda at 1 deg: k = $k, in phase (the paper: about 0.55)"
run -c 'law honda; expect k 0 1e9; show k' 
kfull=$(printf '%s\n' "$out" | sed -n 's/^pass: k = \([^ ]*\) .*/\1/p')
check_law honda "$kfull" r_ss Ay_ss R t\*

# Front steer: the speeds of Table 1.
run -c 'show u_char u_crit stable'
has 'u_crit = none (' && has 'stable = yes'
ok $? 'front steer: understeer, so no critical speed, and stable'

tap_done
