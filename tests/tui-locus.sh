#!/bin/sh
# tui-locus.sh -- the poles view of the full screen at 80x24, in UTF-8
# and in the C locale: x switches the plots to the root locus and the
# yaw-rate gain against speed, the poles at u move as u changes, u_char
# is marked where locus and show put it, ? lists the key, and x switches
# back.

. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

for loc in C.UTF-8 C; do
	tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
	tui_start xterm-256color $loc
	tui_wait 'K +2\.64[0-9]* deg/g'
	ok $? "$loc: the screen starts with the step responses"

	tui_keys x
	tui_wait_all 'poles against speed' 'Re \[1/s\]' 'yaw-rate gain' \
	    'u \[m/s\]'
	ok $? "$loc: x shows the poles and the yaw-rate gain against speed"
	tui_rows 13 24 >"$T/locus0"
	! grep -q 'yaw rate r' "$T/locus0"
	ok $? "$loc: the step responses give way"
	grep -q 'u=25' "$T/locus0" && grep -q 'C u_char = 23.25 m/s' "$T/locus0"
	ok $? "$loc: the poles at u = 25 m/s are marked, u_char is (29)'s"
	if [ "$loc" = C ]; then
		! LC_ALL=C grep -q '[^ -~]' "$T/screen"
		ok $? "$loc: only ASCII on the screen"
	else
		grep -Eq '⣀|⠉|⠒|⠤|⠁|⢀' "$T/locus0" && grep -q '•' "$T/locus0"
		ok $? "$loc: the branches in braille, the speed marks as bullets"
	fi

	# u moves the marked poles
	tui_keys :
	tui_type 'set u 40'
	tui_wait 'u=40'
	ok $? "$loc: set u 40 moves the marked poles to 40 m/s"
	tui_rows 13 24 >"$T/locus1"
	! cmp -s "$T/locus0" "$T/locus1"
	ok $? "$loc: the plots change with u"

	# feedback moves the poles off front steer's locus, drawn beneath
	tui_keys :
	tui_type 'law front feedback 0.1'
	tui_wait 'front'
	grep -Eq '\* 4WS +# front' "$T/screen" && ! grep -q '\* law' "$T/screen"
	ok $? "$loc: with feedback the 4WS locus and front steer's are drawn, named"

	tui_keys '?'
	tui_wait 'steerlab keys'
	tui_wait 'x X +the poles'
	ok $? "$loc: ? lists the key of the poles"
	tui_keys Escape
	tui_wait_not 'steerlab keys'
	tui_keys x
	tui_wait_not 'Re \[1/s\]'
	ok $? "$loc: x switches back to the step responses"
	tui_keys q
	tui_wait 'quit anyway'
	tui_keys y
	tui_wait '^tui-test\$ *$'
	tui_sane
	ok $? "$loc: the terminal is sane after quitting"
done

tap_done
