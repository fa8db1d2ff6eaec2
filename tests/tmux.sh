# tmux.sh -- drive the real steerlab in a terminal, for the screen tests.
#
# Source it after lib.sh.  It skips the whole test when tmux is missing,
# starts a private tmux server (its own socket, no configuration) whose
# one pane runs a plain sh with a known prompt at a fixed size, and
# offers: tui_type (type a line), tui_keys (send keys), tui_screen (the
# pane's text), tui_wait (poll the pane until a pattern shows, with a
# deadline), tui_wait_not, tui_wait_all (every pattern at once) and
# tui_until (until a check of the screen passes).  Nothing here sleeps a
# fixed time and hopes: every wait polls the screen until it shows what
# is expected or the deadline passes.
#
# A frame reaches the terminal in several writes, so a capture may show
# one half-drawn: a test that has seen one thing on the screen must not
# assume that the rest of the same frame is there too.  Whatever a test
# checks, it waits for: tui_wait_all for several things, tui_until for a
# comparison with an earlier screen, and a wait for something that only
# the new state shows (never for text that was already there).

if ! command -v tmux >/dev/null 2>&1; then
	echo "1..0 # SKIP tmux is not installed"
	exit 0
fi

TUI_SOCK="steerlab-test$$"
TUI_NSERVER=0
TUI_PROMPT='tui-test$ '
: "${TUI_DEADLINE:=20}"		# seconds any one wait may take, loaded
trap 'tmux -L "$TUI_SOCK" kill-server 2>/dev/null; rm -rf "$T"' EXIT

# tm ARGS...: tmux on the private server.
tm() {
	tmux -L "$TUI_SOCK" -f /dev/null "$@"
}

# tui_shell [COLS ROWS]: start the server with a shell at that size.  The
# shell has a clean environment: the scratch HOME and XDG directories of
# lib.sh, PATH, and the prompt; each test sets TERM and the locale on the
# line that starts steerlab.  The state directory is made, as after a
# first start, so that the screen opens without its welcome.
tui_shell() {
	mkdir -p "$XDG_STATE_HOME" && mkdir -m 700 -p "$XDG_STATE_HOME/steerlab"
	# A new server each time: a dying one must not take the new session.
	tm kill-server 2>/dev/null
	TUI_NSERVER=$((TUI_NSERVER + 1))
	TUI_SOCK="steerlab-test$$-$TUI_NSERVER"
	tm new-session -d -x "${1:-80}" -y "${2:-24}" \
	    "env -i HOME='$HOME' XDG_STATE_HOME='$XDG_STATE_HOME' \
	    XDG_CONFIG_HOME='$XDG_CONFIG_HOME' PATH='$PATH' TERM=screen \
	    PS1='$TUI_PROMPT' sh -i" || return 1
	tm set-option -g status off >/dev/null
	tui_wait 'tui-test\$'
}

# tui_screen: the pane as text, one line a row.
tui_screen() {
	tm capture-pane -p -t 0
}

# tui_type TEXT: type TEXT literally, then Enter.
tui_type() {
	tm send-keys -t 0 -l -- "$1" && tm send-keys -t 0 Enter
}

# tui_keys KEY...: send keys by tmux name (Tab, Up, C-l, q...).
tui_keys() {
	tm send-keys -t 0 "$@"
}

# tui_wait ERE [SECONDS]: poll until the pane matches the extended regular
# expression; the last screen is left in $T/screen.  Fails at the deadline.
tui_wait() {
	tui_deadline=$(($(date +%s) + ${2:-$TUI_DEADLINE}))
	while :; do
		tui_screen >"$T/screen" 2>/dev/null
		if grep -Eq -- "$1" "$T/screen"; then
			return 0
		fi
		if [ "$(date +%s)" -ge "$tui_deadline" ]; then
			diag "waited for /$1/; the screen shows:"
			diag "$(cat "$T/screen")"
			return 1
		fi
		sleep 0.05	# poll interval
	done
}

# tui_wait_not ERE [SECONDS]: poll until the pane no longer matches.
tui_wait_not() {
	tui_deadline=$(($(date +%s) + ${2:-$TUI_DEADLINE}))
	while :; do
		tui_screen >"$T/screen" 2>/dev/null
		if ! grep -Eq -- "$1" "$T/screen"; then
			return 0
		fi
		if [ "$(date +%s)" -ge "$tui_deadline" ]; then
			diag "waited for /$1/ to go; the screen shows:"
			diag "$(cat "$T/screen")"
			return 1
		fi
		sleep 0.05	# poll interval
	done
}

# tui_wait_all ERE...: poll until the pane matches every extended regular
# expression at once; at the deadline the diagnostics name those missing.
tui_wait_all() {
	tui_deadline=$(($(date +%s) + TUI_DEADLINE))
	while :; do
		tui_screen >"$T/screen" 2>/dev/null
		tui_missing=
		for tui_re in "$@"; do
			grep -Eq -- "$tui_re" "$T/screen" ||
			    tui_missing="$tui_missing /$tui_re/"
		done
		[ -z "$tui_missing" ] && return 0
		if [ "$(date +%s)" -ge "$tui_deadline" ]; then
			diag "waited for$tui_missing; the screen shows:"
			diag "$(cat "$T/screen")"
			return 1
		fi
		sleep 0.05	# poll interval
	done
}

# tui_until CMD...: poll until CMD, which reads the pane in $T/screen,
# succeeds.
tui_until() {
	tui_deadline=$(($(date +%s) + TUI_DEADLINE))
	while :; do
		tui_screen >"$T/screen" 2>/dev/null
		"$@" && return 0
		if [ "$(date +%s)" -ge "$tui_deadline" ]; then
			diag "waited for: $*; the screen shows:"
			diag "$(cat "$T/screen")"
			return 1
		fi
		sleep 0.05	# poll interval
	done
}

# tui_wait_change FILE [SECONDS]: poll until the pane differs from FILE.
tui_wait_change() {
	tui_deadline=$(($(date +%s) + ${2:-$TUI_DEADLINE}))
	while :; do
		tui_screen >"$T/screen" 2>/dev/null
		if ! cmp -s "$1" "$T/screen"; then
			return 0
		fi
		if [ "$(date +%s)" -ge "$tui_deadline" ]; then
			diag "waited for the screen to change; it shows:"
			diag "$(cat "$T/screen")"
			return 1
		fi
		sleep 0.05	# poll interval
	done
}

# tui_start TERM LOCALE ARGS...: run steerlab in the pane.
tui_start() {
	tui_term=$1
	tui_loc=$2
	shift 2
	tui_type "TERM=$tui_term LC_ALL=$tui_loc '$STEERLAB' $*"
}

# tui_rows FIRST LAST: rows FIRST..LAST (1-based) of the last screen.
tui_rows() {
	sed -n "$1,$2p" "$T/screen"
}

# tui_sane: after steerlab has gone, is the terminal back in cooked mode
# with echo and signals?  Asks stty in the pane itself.
tui_sane() {
	tui_type 'stty -a | tr " " "\n" | grep -Ex -- "-?(icanon|echo|isig)" | tr "\n" " "; echo STTY-DONE'
	tui_wait '^(-?[a-z]+ )+STTY-DONE' || return 1
	tui_stty=$(grep -E '^(-?[a-z]+ )+STTY-DONE' "$T/screen" | tail -n 1)
	case " $tui_stty" in
	*" -"*) diag "stty shows: $tui_stty"; return 1 ;;
	*icanon*) ;;
	*) diag "stty shows: $tui_stty"; return 1 ;;
	esac
	case $tui_stty in
	*echo*) ;;
	*) diag "stty shows: $tui_stty"; return 1 ;;
	esac
	return 0
}

# tui_ascii_view KEY NAME ERE...: in a new shell, steerlab in the C locale
# shows the NAME view on KEY (every ERE at once), in plain ASCII, and q
# leaves from it; three tests.
tui_ascii_view() {
	tui_key=$1
	tui_name=$2
	shift 2
	tui_shell 80 24 || { ok 1 "a shell starts in tmux"; return; }
	tui_start xterm C
	tui_wait 'K +2\.64[0-9]* deg/g'
	tui_keys "$tui_key"
	tui_wait_all "$@"
	ok $? "$tui_key shows the $tui_name view in the C locale"
	! LC_ALL=C grep -q '[^ -~]' "$T/screen"
	ok $? "and the screen is plain ASCII"
	tui_keys q
	tui_wait '^tui-test\$ *$'
	ok $? "q quits from the $tui_name view"
	tm kill-server 2>/dev/null
}

# tui_differ FILE FIRST LAST: do rows FIRST..LAST of the screen differ
# from those of the screen kept in FILE?
tui_differ() {
	sed -n "$2,$3p" "$1" >"$T/rows0"
	sed -n "$2,$3p" "$T/screen" >"$T/rows1"
	! cmp -s "$T/rows0" "$T/rows1"
}

# tui_k_differs FILE: is there a K readout, and another than in FILE?
tui_k_differs() {
	grep -E 'K +[-0-9.]+ deg/g' "$1" >"$T/k0"
	grep -E 'K +[-0-9.]+ deg/g' "$T/screen" >"$T/k1"
	[ -s "$T/k1" ] && ! cmp -s "$T/k0" "$T/k1"
}

# tui_big: does the screen fill 120x40: a long title, the status line on
# row 40 and plots down to it?
tui_big() {
	sed -n 1p "$T/screen" | awk '{ exit !(length($0) > 100) }' &&
	    sed -n 40p "$T/screen" | grep -q 'Tab pane' &&
	    [ "$(sed -n '13,39p' "$T/screen" | grep -c '[^ ]')" -ge 25 ]
}

# tui_standard_checks LOCALE: the screen tests that every locale must
# pass, at 80x24 with TERM=xterm-256color: what a first session sees,
# changing things, the ':' line, pop-ups, resizing, and leaving.
tui_standard_checks() {
	loc=$1

	tui_shell 80 24 || { ok 1 "a shell starts in tmux"; return; }
	tui_start xterm-256color "$loc"
	tui_wait 'K +2\.64[0-9]* deg/g'
	ok $? "80x24 shows K = 2.64 deg/g for table1 ($loc)"

	# The whole first frame: every readout, both plots, the parameters
	# and the status line at the bottom.
	set --
	for r in 'K ' 'u_char' 'u_crit' 'Q ' 't\* ' 'SM ' 'Law k ' 'r_ss' 'Ay_ss' \
	    '(β|beta)_ss' 'R ' 't90_r' 't90_Ay' '(ωn|wn) ' '(ζ|zeta) ' \
	    'yaw rate r' 'lateral acceleration Ay' 'Caf|Cαf' 'δf|df'; do
		set -- "$@" "(^|[ │|])$r"
	done
	tui_wait_all "$@" '^Tab pane .* \? help$'
	ok $? "every readout, both plots and the parameters are on 80x24 ($loc)"

	if [ "$loc" = C ]; then
		! LC_ALL=C grep -q '[^ -~]' "$T/screen"
		ok $? "with LC_ALL=C the screen is plain ASCII"
	else
		tui_wait '⣀|⠉|⠒|⠤|⠁|⢀'
		ok $? "in a UTF-8 locale the curves are drawn in braille"
	fi

	# The two plots keep their text apart: a gap between the yaw-rate
	# legend and the Ay label.
	grep -Eq '^r \[deg/s\] .*[^ ]  +Ay \[g\]' "$T/screen"
	ok $? "two blanks at least between the plots ($loc)"
	! tui_rows 14 23 | grep -q '4\.565'
	ok $? "no label over the curve at its steady state ($loc)"

	# A coarse step of a changes K and both plots.
	cp "$T/screen" "$T/before"
	tui_keys j '>'
	tui_wait 'a +1\.213 m'
	ok $? "j selects a and > adds a coarse step ($loc)"
	tui_until tui_k_differs "$T/before"
	ok $? "K changes with a"
	tui_until tui_differ "$T/before" 14 23
	ok $? "the plots change with a"

	# A refused value says why and changes nothing.  The prompt starts
	# from the value in force.
	tui_keys Enter
	tui_wait '^a \(.*= 1\.213'
	ok $? "Enter starts the prompt from the value in force ($loc)"
	tui_keys C-u
	tui_type '-5'
	tui_wait 'a must be'
	ok $? "a typed value out of range is refused on the status line"
	grep -Eq 'a +1\.213 m' "$T/screen"
	ok $? "and a keeps its value"

	# The ':' line: a command, history and completion.
	tui_keys :
	tui_type 'preset table1'
	tui_wait 'K +2\.64[0-9]* deg/g'
	ok $? ":preset table1 brings the paper's car back"
	tui_keys : C-u
	tm send-keys -t 0 -l 'se'
	tui_keys Tab
	tui_wait '^:set *$'
	ok $? "Tab completes a command name on the ':' line"
	tm send-keys -t 0 -l 'u 30'
	tui_keys Enter
	tui_wait 'u 30 m/s'
	ok $? ":set u 30 sets the speed"
	tui_keys : Up
	tui_wait '^:set u 30'
	ok $? "Up recalls the last command"
	tui_keys Escape
	tui_wait_not '^:set u 30'
	tui_keys : C-u
	tui_type 'show K'
	tui_wait '^K = 2\.64[0-9]* deg/g'
	ok $? "a command's one-line output shows on the status line"

	# Zero sideslip at 25 m/s gives k = 0.386.
	tui_keys : C-u
	tui_type 'set u 25'
	tui_wait 'u 25 m/s'
	tui_keys l Right Right
	tui_wait '\[zs\]'
	ok $? "Right in the law pane chooses zs"
	tui_wait '(^|[ │|])k +0\.386'
	ok $? "zero sideslip at 25 m/s shows k = 0.386"

	# A readout that does not exist says "none", and why under the
	# readouts when it is selected.
	tui_keys o j j
	tui_wait_all '(^|[ │|])u_crit +none( |$)' \
	    'u_crit none: understeer'
	ok $? "u_crit reads none, and the line under the readouts says why"
	! grep -q 'none (' "$T/screen"
	ok $? "no readout is cut short with its reason"

	# The static margin has a cell of its own; k is on the law's line,
	# and the line under the readouts speaks of it from the law pane.
	sm=$("$STEERLAB" -c 'show SM' | sed -n 's/^SM = //p')
	tui_keys j j j
	tui_wait_all "(^|[ │|])SM +$sm( |\$)" '[ │|]SM: static margin; e explains'
	ok $? "SM reads $sm on 80x24, selected, with what it is under it ($loc)"
	tui_keys l
	tui_wait '[ │|]k: steer ratio'
	ok $? "from the law pane the line under the readouts is about k"
	tui_keys o k k k
	tui_wait 'u_crit none: understeer'

	# Pin, the reference, explain, help.
	tui_keys p
	tui_wait 'pinned'
	ok $? "p pins the curves"
	tui_wait 'front only'
	ok $? "the front-steer reference is drawn under a 4WS law"
	tui_keys r
	tui_wait_not 'front only'
	ok $? "r hides the reference"
	tui_keys k k e
	tui_wait_all 'K: understeer gradient, equation \(11\) (─|-)' \
	    'Paper equation: \(11\)'
	ok $? "e explains the selected readout with its equation"
	tui_keys q
	tui_wait_not 'Paper equation: \(11\)'
	tui_keys '?'
	tui_wait_all 'steerlab keys' 'Pop-up +Up/Down'
	ok $? "? shows every key on one page at 80x24"
	! grep -q 'Space: more' "$T/screen"
	ok $? "and says no more is to come"
	tui_keys Escape
	tui_wait_not 'steerlab keys'

	# Resizing, down below the smallest size and back.
	tm resize-window -t 0 -x 120 -y 40
	tui_until tui_big
	ok $? "at 120x40 the screen uses the whole window"
	tui_wait 'K +2\.64[0-9]* deg/g +understeer gradient'
	ok $? "at 120x40 each readout says what it is"
	tm resize-window -t 0 -x 80 -y 20
	tui_keys '?'
	tui_wait 'lines 1-16 of 20, Space: more'
	ok $? "at 80x20 the help says where it is and that more follows"
	tui_keys Space
	tui_wait 'lines 5-20 of 20 '
	ok $? "Space shows the rest"
	tui_keys Escape
	tui_wait_not 'steerlab keys'
	tm resize-window -t 0 -x 40 -y 12
	tui_wait 'too small'
	ok $? "at 40x12 it says the window is too small"
	tm resize-window -t 0 -x 80 -y 24
	tui_wait 'K +2\.64[0-9]* deg/g'
	ok $? "back at 80x24 the screen comes back"

	# Leaving: unsaved work is asked about.
	tui_keys q
	tui_wait 'quit anyway'
	ok $? "q asks first when there are unsaved changes"
	tui_keys y
	tui_wait '^tui-test\$ *$'
	ok $? "y quits and the shell prompt is back"
	tui_sane
	ok $? "the terminal is sane after quitting"
	tm kill-server 2>/dev/null
}

# tui_leave_lesson: leave the lesson on the screen and quit steerlab,
# answering y if it asks about unsaved changes; back at the shell.
tui_leave_lesson() {
	tui_keys Escape Escape q
	tui_wait 'left the lesson'
	tui_keys q
	tui_wait 'quit anyway|^tui-test\$ *$'
	grep -q 'quit anyway' "$T/screen" && tui_keys y
	tui_wait '^tui-test\$ *$'
}

