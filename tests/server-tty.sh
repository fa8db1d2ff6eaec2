#!/bin/sh
# server-tty.sh -- the prompt on a shared server, in a real terminal:
# restricted mode reads no inputrc (whose $include would show any file),
# and the history file is checked afresh before each line is added, so
# that a link put in its place is never written through.
. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

H=$XDG_STATE_HOME/steerlab/history
printf '$include /etc/passwd\n' >"$T/evil.inputrc"

# has_line FILE LINE: poll until FILE holds LINE, 20 s at most.
has_line() {
	deadline=$(($(date +%s) + 20))
	until grep -qx -- "$2" "$1" 2>/dev/null; do
		[ "$(date +%s)" -ge "$deadline" ] && return 1
		sleep 0.1
	done
}

# repl_start ENV ARGS...: start the prompt with ENV, and wait for it.
repl_start() {
	tui_type "env $1 TERM=xterm LC_ALL=C.UTF-8 '$STEERLAB' --repl $2"
	tui_wait 'steerlab> *$'
}

tui_shell 100 30 || { ok 1 "a shell starts in tmux"; tap_done; exit; }

# Unrestricted, readline reads the inputrc, and so shows /etc/passwd.
repl_start "INPUTRC=$T/evil.inputrc" ""
tui_wait 'steerlab>'
tui_screen >"$T/screen"
check "unrestricted: readline reads the inputrc (and says so)" \
    grep -q 'readline: /etc/passwd' "$T/screen"
# Its lines rebind letters, so leave with Ctrl-D rather than quit.
tui_keys C-d
tui_wait 'tui-test\$ *$'
tui_shell 100 30		# a clean screen for the next

# Restricted, not a line of it.
repl_start "INPUTRC=$T/evil.inputrc" --restricted
tui_type 'show u'
tui_wait 'u = 25 m/s'
tui_screen >"$T/screen"
check "restricted: no inputrc is read, /etc/passwd is not shown" sh -c \
    '! grep -q "readline:\|root:" "$1"' sh "$T/screen"
tui_keys C-d
tui_wait 'tui-test\$ *$'
tui_shell 100 30

# A link put in place of the history file is not written through.
rm -rf "$XDG_STATE_HOME/steerlab"
echo precious >"$T/target"
repl_start "" ""
tui_type 'set u 26'
check "the history keeps the first line" has_line "$H" 'set u 26'

rm -f "$H"
ln -s "$T/target" "$H"
tui_type 'set u 27'
tui_type 'show u'
tui_wait 'u = 27 m/s'
tui_type quit
tui_wait 'tui-test\$ *$'
check "a link in place of the history file is not written through" \
    [ "$(cat "$T/target")" = precious ]
check "... and stays a link" [ -L "$H" ]
rm -f "$H"

# Under a directory that others may write to, no history is kept.
mkdir -p "$T/open"
chmod 777 "$T/open"
tui_type "export XDG_STATE_HOME=$T/open/state"
repl_start "" ""
tui_type 'set u 28'
tui_type 'show u'
tui_wait 'u = 28 m/s'
tui_type quit
tui_wait 'tui-test\$ *$'
check "under a world-writable directory no history is written" \
    [ ! -e "$T/open/state/steerlab/history" ]

tap_done
