#!/bin/sh
# tui-fold.sh -- the parameter pane at 80x24 marks the rows scrolled out
# of it: a down mark on its last row while rows below are hidden, an up
# mark on its first while rows above are, so that Up from M (which wraps
# to t_end) or Down past df does not land on a row the student cannot
# see.  In a UTF-8 locale the marks are triangles, in the C locale ^ v.
. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

# tui_moved: poll until the pane, with its attributes, differs from
# $T/attr, which it then holds: a move of the selection changes only its
# highlight, which the text alone does not show.
tui_moved() {
	tui_deadline=$(($(date +%s) + TUI_DEADLINE))
	while tm capture-pane -e -p -t 0 | cmp -s - "$T/attr"; do
		if [ "$(date +%s)" -ge "$tui_deadline" ]; then
			diag "waited for the selection to move"
			return 1
		fi
		sleep 0.05	# poll interval
	done
	tm capture-pane -e -p -t 0 >"$T/attr"
}

# Does row ROW of the last screen end in MARK before the separator?
tui_marked() {
	tui_rows "$1" "$1" | grep -Eq "$2(│|\|)"
}

tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
for loc in C.UTF-8 C; do
	if [ $loc = C ]; then up='\^'; down='v'; else up='▲'; down='▼'; fi
	tui_start xterm-256color $loc
	tui_wait 'K +2\.64[0-9]* deg/g'
	tui_wait "^ (δf|df) .*$down(│|\|)"
	ok $? "$loc: the last row shows a mark: rows below are hidden"
	! tui_marked 3 "$up"
	ok $? "$loc: and no row above is hidden at the start"

	# Down to f_lag, one of the hidden rows: the pane scrolls.
	presses=0
	tm capture-pane -e -p -t 0 >"$T/attr"
	until grep -q '^ f_lag ' "$T/screen" || [ $presses -ge 20 ]; do
		tui_keys j
		presses=$((presses + 1))
		tui_moved
		tui_screen >"$T/screen"
	done
	tui_wait "^ f_lag .*$down(│|\|)"
	ok $? "$loc: on f_lag the last row keeps the mark (t_end is below)"
	tui_marked 3 "$up"
	ok $? "$loc: and the first row shows the up mark (M is above)"

	# Up from M wraps to t_end, the last row: nothing is below it.
	tui_keys q
	tui_wait '^tui-test\$ *$'
	tui_start xterm-256color $loc
	tui_wait 'K +2\.64[0-9]* deg/g'
	tui_keys k
	tui_wait "^ t_end .* (│|\|)"
	ok $? "$loc: Up from M goes to t_end, shown without a down mark"
	tui_marked 3 "$up"
	ok $? "$loc: with the up mark on the first row"
	tui_keys q
	tui_wait '^tui-test\$ *$'
done
tm kill-server 2>/dev/null
tap_done
