#!/bin/sh
# tui-terms.sh -- the full-screen simulator on each common terminal type,
# the fall-back to the prompt where curses cannot work, and colour only
# where it is wanted; and the start-up benchmark, which starts it under
# tmux again and again.
. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

for term in xterm xterm-256color screen tmux-256color linux vt100; do
	tui_shell 80 24 || { ok 1 "a shell starts in tmux"; continue; }
	tui_start "$term" C.UTF-8
	tui_wait 'K +2\.64[0-9]* deg/g'
	ok $? "TERM=$term shows the screen"
	tui_keys q
	tui_wait '^tui-test\$ *$'
	ok $? "TERM=$term: q quits to the shell"
	tui_sane
	ok $? "TERM=$term: the terminal is sane afterwards"
done

# Where curses cannot drive the terminal, the prompt takes over.
for term in dumb no-such-terminal; do
	tui_shell 80 24 || { ok 1 "a shell starts in tmux"; continue; }
	tui_start "$term" C.UTF-8
	tui_wait 'using the line-mode prompt'
	ok $? "TERM=$term falls back to the prompt with a message"
	grep -q "$([ $term = dumb ] && echo 'TERM=dumb' || echo unknown)" "$T/screen"
	ok $? "TERM=$term: the message says why"
	tui_type 'show K'
	tui_wait '^K = 2\.64'
	ok $? "TERM=$term: the prompt runs commands"
	tui_type 'quit'
	tui_wait '^tui-test\$ *$'
	ok $? "TERM=$term: quit leaves"
done

# Colour: on for a colour terminal, off with NO_COLOR or --mono.
colour='\[(3[0-7]|4[0-7]|38;|48;)'
for how in plain NO_COLOR=1 --mono NO_COLOR=; do
	tui_shell 80 24 || { ok 1 "a shell starts in tmux"; continue; }
	case $how in
	plain) tui_start xterm-256color C.UTF-8 ;;
	--mono) tui_start xterm-256color C.UTF-8 --mono ;;
	*) tui_type "export $how"; tui_start xterm-256color C.UTF-8 ;;
	esac
	tui_wait 'K +2\.64[0-9]* deg/g'
	tm capture-pane -p -e -t 0 >"$T/esc"
	case $how in
	plain|NO_COLOR=)
		grep -Eq "$colour" "$T/esc"
		ok $? "colour with $how" ;;
	*)
		! grep -Eq "$colour" "$T/esc"
		ok $? "no colour with $how" ;;
	esac
	tui_keys q
	tui_wait '^tui-test\$ *$'
done
tm kill-server 2>/dev/null

# The start-up benchmark starts steerlab in a terminal again and again:
# each run must have a new tmux server, as a server told to exit may
# still hold its socket and take the next session down with it.  Here a
# tmux that refuses a session on any socket it was told to end shows
# whether the benchmark ever does that.
if command -v script >/dev/null 2>&1; then
	mkdir -p "$T/fakebin"
	cat >"$T/fakebin/tmux" <<EOF
#!/bin/sh
sock=
prev=
for a in "\$@"; do
	case \$prev in -S|-L) sock=\$a ;; esac
	prev=\$a
done
case " \$* " in
*" new-session "*)
	if grep -qxF -- "\$sock" "$T/killed"; then
		echo "server exited unexpectedly" >&2
		exit 1
	fi ;;
*" kill-server "*)
	echo "\$sock" >>"$T/killed" ;;
esac
exec "$(command -v tmux)" "\$@"
EOF
	chmod +x "$T/fakebin/tmux"
	: >"$T/killed"
	TUI_RUNS=2 PATH="$T/fakebin:$PATH" \
	    sh "$srcdir/bench/tui.sh" startup "$STEERLAB" >"$T/out" 2>"$T/err"
	rc=$?
	[ "$rc" -eq 0 ] && grep -q 'start to first finished frame' "$T/out"
	ok $? "the start-up benchmark starts each run on a new tmux server"
	[ "$rc" -eq 0 ] || diag "$(cat "$T/err")"
else
	TAP_N=$((TAP_N + 1))
	echo "ok $TAP_N - start-up benchmark # SKIP script is not installed"
fi
tap_done
