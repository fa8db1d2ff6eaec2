#!/bin/sh
# tui-tyre.sh -- the saturating tyre on the full screen at 80x24, in
# UTF-8 and in the C locale: with tyre fiala the step plots are the
# nonlinear car's (a large df settles lower than on the linear tyre); d
# switches the plots to the handling diagram and df - L/R at u, with the
# turn now marked and the notes the handling command gives (the limit
# behaviour, where K holds, Ay_max); they follow mu_r; ? lists the key on
# one page; d switches back; and the car view shows an axle at its limit
# (its wheels in another pen, its force marked), which the car command
# says slides at that instant, and none on the linear tyre.

. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

# What the handling command says for a state: the 10% range, Ay_max.
range() {
	"$STEERLAB" -c "set tyre fiala; $1; handling --no-plot" |
	    sed -n 's/.*within 10% of K_local up to Ay\/g = \([^ ]*\)$/\1/p'
}
aymax() {
	"$STEERLAB" -c "set tyre fiala; $1; handling --no-plot" |
	    sed -n 's/^largest steady Ay at .*: Ay_max = \([^ ]*\) g$/\1/p'
}
r1=$(range 'set mu_r 1')
a1=$(aymax 'set mu_r 1')
r8=$(range 'set mu_r 0.8')
a8=$(aymax 'set mu_r 0.8')
[ -n "$r1" ] && [ -n "$a1" ] && [ -n "$r8" ] && [ -n "$a8" ]
ok $? "handling gives the 10% range and Ay_max ($r1 $a1, $r8 $a8)"

for loc in C.UTF-8 C; do
	tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
	tui_start xterm-256color $loc
	tui_wait 'K +2\.64[0-9]* deg/g'
	ok $? "$loc: the screen starts with the step responses"

	# 6 deg: a yaw-rate peak of 34 deg/s on the linear tyre (axis to
	# 40), 26 on the saturating one (axis to 30); see step r.
	tui_keys :
	tui_type 'set df 6'
	tui_wait '^40 (┤|\+)'
	ok $? "$loc: the linear tyre at 6 deg: a yaw-rate axis to 40 deg/s"
	tui_keys :
	tui_type 'set tyre fiala'
	tui_wait '^30 (┤|\+)'
	ok $? "$loc: the fiala tyre at 6 deg: the nonlinear car, to 30 deg/s"
	tui_keys :
	tui_type 'set df 1'
	tui_wait 'Ay_ss +0\.1954 g'

	tui_keys d
	tui_wait_all 'Ay/g' '\(df - dr\) - L/R \[deg\]' 'df - L/R \[deg\]' \
	    'limit understeer: front first' \
	    "K within 10% to $r1 g; Ay_max $a1 g" '@now'
	ok $? "$loc: d shows the diagram, df - L/R, the turn now and the notes"
	tui_rows 13 24 >"$T/h0"
	! grep -q 'yaw rate r' "$T/h0"
	ok $? "$loc: the step responses give way"
	grep -q 'K Ay/g' "$T/h0"
	ok $? "$loc: the linear line K Ay/g is drawn beside the car's"
	if [ "$loc" = C ]; then
		! LC_ALL=C grep -q '[^ -~]' "$T/screen"
		ok $? "$loc: only ASCII on the screen"
	else
		grep -Eq '⣀|⠉|⠒|⠤|⠁|⢀' "$T/h0"
		ok $? "$loc: the curves in braille"
	fi

	# less grip at the rear: limit oversteer, the notes follow
	tui_keys :
	tui_type 'set mu_r 0.8'
	tui_wait_all 'limit oversteer: rear first, spins' \
	    "K within 10% to $r8 g; Ay_max $a8 g"
	ok $? "$loc: mu_r 0.8: limit oversteer, the range and Ay_max follow"
	tui_keys :
	tui_type 'set tyre linear'
	tui_wait_all 'linear tyre: H = K Ay/g, no limit' \
	    'linear tyre: K at every Ay'
	ok $? "$loc: the linear tyre: a straight line, no limit"

	tui_keys '?'
	tui_wait_all 'steerlab keys' 'Pop-up +Up/Down'
	grep -Eq 'd D +handling' "$T/screen" && ! grep -q 'Space: more' \
	    "$T/screen"
	ok $? "$loc: ? lists the key, still on one page"
	tui_keys Escape
	tui_wait_not 'steerlab keys'
	tui_keys d
	tui_wait_all 'yaw rate r' 't \[s\]'
	ok $? "$loc: d switches back to the step responses"

	# the car view: 20 deg on a front of mu 0.7 ploughs, the front
	# sliding from early on (the car command says so at 2 s)
	tui_keys :
	tui_type 'set tyre fiala'
	tui_keys :
	tui_type 'set mu_f 0.7'
	tui_keys :
	tui_type 'set df 20'
	tui_keys :
	tui_type 'drive step'
	tui_wait 'drive: step, law front, fiala tyres'
	tui_keys Escape
	tui_wait_all 't = +[0-9.]+ s, angles x[0-9]+, front slides' '!'
	ok $? "$loc: the car view says the front slides and marks its force"
	tui_keys ' '
	tui_wait 'paused'
	# in ASCII each series has its own mark: the sliding wheels' is @
	if [ "$loc" = C ]; then
		grep -q '@' "$T/screen"
		ok $? "$loc: the sliding wheels in a pen of their own (@)"
	fi
	tui_keys :
	tui_type 'set tyre linear'
	tui_wait_not 'slides'
	ok $? "$loc: on the linear tyre no axle has a limit"
	tui_keys q
	tui_wait 'quit anyway'
	tui_keys y
	tui_wait '^tui-test\$ *$'
	tui_sane
	ok $? "$loc: the terminal is sane after quitting"
done

tap_done
