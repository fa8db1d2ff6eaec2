#!/bin/sh
# tui-course.sh -- the car view on an ISO 3888 course in a real terminal
# at 80x24: :drive iso3888-1 picks it, with the cones, the reference line
# and the car moving through them, and the figures batch mode prints for
# the same state; it stays live as a parameter changes; in UTF-8 and in
# the C locale, where the screen is plain ASCII.

. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

# figure SETUP NAME: a figure of a course run as batch mode prints it.
figure() {
	"$STEERLAB" -c "$1; drive iso3888-1 --no-plot" </dev/null |
	    awk -v n="$2" '$1 == n && $2 == "=" { print $3 }'
}

# car_t: the time the figures show, from the last screen.
car_t() {
	sed -n 's/.*t = *\([0-9.]*\) of .*/\1/p' "$T/screen" | head -n 1
}

for loc in C.UTF-8 C; do
	tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
	tui_start xterm-256color $loc
	tui_wait 'K +2\.64[0-9]* deg/g'
	ok $? "$loc: the screen starts"
	tui_keys :
	tui_type 'set u 16'
	tui_keys :
	tui_type 'drive iso3888-1 --no-plot'
	tui_wait 'gates_hit = 0'
	ok $? "$loc: :drive iso3888-1 prints its figures"
	tui_keys Escape
	dev=$(figure 'set u 16' dev_max)
	tui_wait_all 'iso3888-1, centre line' 'x \[m\]' 'cones' \
	    "front: passed, gates_hit 0 \\(none\\)" "dev_max $dev m"
	ok $? "$loc: the view runs the course, with batch mode's dev_max $dev m"
	ay=$(figure 'set u 16' Ay_peak)
	beta=$(figure 'set u 16' beta_peak)
	tui_wait_all "beta $beta deg" "Ay $ay g"
	ok $? "$loc: every figure is shown whole, the last ones too (beta $beta deg, Ay $ay g)"
	t0=$(car_t)
	tui_until eval '[ "$(tui_screen >/dev/null; car_t)" != "$t0" ]'
	ok $? "$loc: the car moves through the course (t was $t0 s)"
	tui_keys :
	tui_type 'set u 20'
	dev=$(figure 'set u 20' dev_max)
	tui_wait_all "front: not passed, gates_hit [1-6]" "dev_max $dev m"
	ok $? "$loc: set u 20 runs it again: cones touched, dev_max $dev m"
	if [ $loc = C ]; then
		! LC_ALL=C grep -q '[^ -~]' "$T/screen"
		ok $? "C: the screen is plain ASCII"
	fi
	tui_keys q
	tui_wait 'quit anyway'
	tui_keys y
	tui_wait '^tui-test\$ *$'
	ok $? "$loc: q quits from the course"
	tm kill-server 2>/dev/null
done

tap_done
