#!/bin/sh
# tui-curves.sh -- two curves told apart without colour, and a lane
# change's path that fills its plot.  At 80x24 with --mono, zero
# sideslip against the front-steer reference: in a UTF-8 locale the
# reference is drawn dotted (its level stretch one braille dot a cell)
# against the law's solid line, each with its marker; in the
# C locale every cell of each curve carries its pen.  The path of the c
# view and of the drive command is drawn with y larger than x, by the
# factor its note states ("y x6"), so that it spans the plot's rows;
# --equal asks for equal scales.
. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

# The rows of the last screen between FIRST and LAST with a curve cell
# of the path (braille or a pen) in the left half.
path_rows() {
	sed -n "$1,$2p" "$T/screen" |
	    LC_ALL=C.UTF-8 sed -E 's/^(.{40}).*/\1/; s/^ *-?[0-9]* *(┤|│|\||\+)//' |
	    grep -c '[^ ]'
}
# The left plot's curve area, rows 14 to 22 of the last screen.
left_plot() {
	tui_rows 14 22 | LC_ALL=C.UTF-8 sed -E 's/^(.{40}).*/\1/'
}

tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
for loc in C.UTF-8 C; do
	tui_start xterm "$loc" --mono
	tui_wait 'K +2\.64[0-9]* deg/g'
	tui_keys :
	tui_type 'law zs'
	if [ $loc = C ]; then
		tui_wait_all '\* 4WS +# front only'
		ok $? "$loc: the legend names each curve by its pen"
		[ "$(left_plot | tr -cd '#' | wc -c)" -ge 20 ] &&
		    [ "$(left_plot | tr -cd '*' | wc -c)" -ge 20 ]
		ok $? "$loc: every cell of both curves carries its pen"
	else
		tui_wait_all '\* 4WS +# front only'
		ok $? "$loc: the legend names each curve by its marker"
		left_plot | LC_ALL=C.UTF-8 grep -Eq '[⠁⠂⠄⡀⠃⠆⡄#]{10}'
		ok $? "$loc: the reference's level stretch is dotted"
		left_plot | LC_ALL=C.UTF-8 grep -Eq '[⠉⠒⠤⣀]{6}'
		ok $? "$loc: and the law's curve solid"
	fi

	# The c view: the path fills the plot, the stretch is stated.
	tui_keys c Space
	tui_wait 'y x[0-9]+ \(--equal: 1:1\); car at t ='
	ok $? "$loc: the c view states how much larger y is drawn"
	[ "$(path_rows 14 20)" -ge 5 ]
	ok $? "$loc: and the path spans the plot's rows ($(path_rows 14 20) of 7)"
	tui_keys :
	tui_type 'drive lane-change --equal'
	tui_keys Escape
	tui_wait 'equal scales; the car at t ='
	ok $? "$loc: after :drive --equal the c view keeps equal scales"
	[ "$(path_rows 14 20)" -le 3 ]
	ok $? "$loc: where the path is flat ($(path_rows 14 20) rows)"
	tui_keys q
	tui_wait 'quit anyway'
	tui_keys y
	tui_wait '^tui-test\$ *$'
done
tm kill-server 2>/dev/null

# The drive command: the same stretch, and --equal.
run -c 'law zs' -c 'drive lane-change --vs front --size 76x20'
printf '%s\n' "$out" | grep -Eq '^y x[0-9]+ \(--equal for equal scales\); the car every 20 m$'
ok $? "drive states the stretch of its path plot"
k=$(printf '%s\n' "$out" | sed -n 's/^y x\([0-9]*\) .*/\1/p')
[ -n "$k" ] && [ "$k" -ge 2 ]
ok $? "and draws y larger than x (x$k)"
run -c 'law zs' -c 'drive lane-change --vs front --equal --size 76x20'
has 'equal scales; the car every 20 m'
ok $? "drive --equal draws the path at equal scales"
run -c 'drive lane-change --equl'
[ "$rc" -eq 1 ] && printf '%s\n' "$err" |
    grep -q "unknown option '--equl'; drive takes .*--equal"
ok $? "a misspelt --equal is refused, naming the options"
tap_done
