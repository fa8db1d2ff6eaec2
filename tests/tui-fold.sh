#!/bin/sh
# tui-fold.sh -- the parameter pane at 80x24 marks the rows scrolled out
# of it: a down mark on its last row while rows below are hidden, an up
# mark on its first while rows above are, so that Up from M (which wraps
# to t_end) or Down past df does not land on a row the student cannot
# see.  In a UTF-8 locale the marks are triangles, in the C locale ^ v.
. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

# Does the row holding parameter NAME end in MARK before the separator?
tui_marked() {
	grep -Eq "^ $1 .*$2(│|\|)" "$T/screen"
}

tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
for loc in C.UTF-8 C; do
	if [ $loc = C ]; then up='\^'; down='v'; else up='▲'; down='▼'; fi
	tui_start xterm-256color $loc
	tui_wait 'K +2\.64[0-9]* deg/g'
	tui_wait "^ (δf|df) .*$down(│|\|)"
	ok $? "$loc: the last row shows a mark: rows below are hidden"
	! grep -Eq "$up(│|\|)" "$T/screen"
	ok $? "$loc: and no row above is hidden at the start"

	# Down to f_lag, the first hidden row: the pane scrolls by one.
	tui_keys j j j j j j j j j j
	tui_wait "^ f_lag .*$down(│|\|)"
	ok $? "$loc: on f_lag the last row keeps the mark (t_end is below)"
	tui_marked a "$up"
	ok $? "$loc: and the first row, a, shows the up mark (M is above)"

	# Up from M wraps to t_end, the last row: nothing is below it.
	tui_keys k k k k k k k k k k k
	tui_wait "^ t_end .* (│|\|)"
	ok $? "$loc: Up from M goes to t_end, shown without a down mark"
	tui_marked b "$up"
	ok $? "$loc: with the up mark on the first row"
	tui_keys q
	tui_wait '^tui-test\$ *$'
done
tm kill-server 2>/dev/null
tap_done
