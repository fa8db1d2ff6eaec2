#!/bin/sh
# tui-terms.sh -- the full-screen simulator on each common terminal type,
# the fall-back to the prompt where curses cannot work, and colour only
# where it is wanted.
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
tap_done
