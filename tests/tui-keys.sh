#!/bin/sh
# tui-keys.sh -- keys, prompts and completion of the full screen at 80x24,
# as a student meets them: a burst of keys, homing in on a value with +
# and -, prompts and titles that fit, e on a parameter, Tab on the ':'
# line.
. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

# R as the readouts show it, from the last screen.
tui_R() {
	sed -n 's/.*│ .* R  *\([0-9.][0-9.]*\) m$/\1/p' "$T/screen" | head -n 1
}
# The status line, from the last screen.
tui_status() {
	sed -n 24p "$T/screen"
}

tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
tui_start xterm-256color C.UTF-8
tui_wait 'K +2\.64[0-9]* deg/g'

# 7. A burst of keys in one write, the very first: Tab to the laws and
# two steps right choose zs, the third law.
tui_keys Tab Right Right
tui_wait '\[zs\]'
ok $? "Tab Right Right in one write chooses zs"
tui_keys : && tui_type 'law front'
tui_wait '\[front\]'

# 8. The title keeps its key hints after a change.
sed -n 1p "$T/screen" | grep -q 'modified.*? help'
ok $? "the title bar keeps its key hints after a change"

# 11. The ':' line completes as the REPL does.
tui_keys : && tm send-keys -t 0 -l 'preset ov' && tui_keys Tab
tui_wait '^:preset oversteer *$'
ok $? ":preset ov and Tab give preset oversteer"
tui_keys C-u && tm send-keys -t 0 -l 'set C' && tui_keys Tab Tab
tui_wait 'Caf +Car +Cf +Cr'
ok $? ":set C and Tab list Caf Car Cf Cr"
tui_keys C-u && tm send-keys -t 0 -l 'pre tab' && tui_keys Tab
tui_wait '^:pre table1 *$'
ok $? "a unique prefix of a command completes its argument"
tui_keys C-u && tm send-keys -t 0 -l 'set u 30 km' && tui_keys Tab
tui_wait '^:set u 30 km/h *$'
ok $? "a unit completes after a parameter's value"
tui_keys Escape

# 10. e explains the selected parameter: what it is, its unit, its
# equations.
tui_keys v j j j j j j e
tui_wait_all 'Cf: front steer compliance, equations \(4a\) \(6a\)' \
    'rad/N' 'Paper equations: \(4a\) \(6a\)'
ok $? "e explains the selected parameter with its equations"
tui_keys Escape

# 8. The edit prompt fits whole and starts from the value in force.
tui_keys j j Enter
tui_wait '^u \(1 to 100 m/s; typing replaces, arrows edit\) = 25 *$'
ok $? "Enter shows the whole prompt and the value in force"
tui_keys Escape

# 8. A long pop-up title is cut with an ellipsis.
tui_keys : && tui_type 'show K u_char u_crit Q t* k r_ss Ay_ss beta_ss R t90_r t90_Ay wn zeta lag_r lag_Ay'
tui_wait '┌─ show K u_char .*… ─┐'
ok $? "a long pop-up title is cut with an ellipsis"
tui_keys Escape

# tui_home GET TARGET TOL SIGN MAX: press + when SIGN times (the value
# GET reads off the screen less TARGET) is above 0, else -, until the
# value is within TOL of TARGET or MAX presses are made; leaves the value
# in $V and the presses in $presses.
tui_home() {
	presses=0
	while [ "$presses" -lt "$5" ]; do
		tui_screen >"$T/screen"
		V=$($1)
		awk -v v="$V" -v t="$2" -v e="$3" \
		    'BEGIN { exit !(v != "" && v - t < e && t - v < e) }' && break
		if awk -v v="$V" -v t="$2" -v s="$4" 'BEGIN { exit !(s * (v - t) > 0) }'
		then key=+; else key=-; fi
		last=$(tui_status)
		tui_keys "$key"
		presses=$((presses + 1))
		tui_until eval '[ "$(tui_status)" != "$last" ]' || break
	done
	tui_screen >"$T/screen"
	V=$($1)
	awk -v v="$V" -v t="$2" -v e="$3" -v n="$presses" -v m="$5" \
	    'BEGIN { exit !(v != "" && v - t < e && t - v < e && n <= m) }'
}

# 2. The fine step adapts: pressing + until R = 150 m is passed, then -
# until it is passed again, and so on, reaches it within 0.3% from
# df = 1 deg in 40 presses at most.
tui_keys j
tui_wait '^ (δf|df) +1 deg'
tui_home tui_R 150 0.45 1 40
ok $? "+ and - reach R = 150 m within 0.3% in 40 presses ($presses, R = $V m)"

# The step of + and - on k of the const law adapts the same way: from
# const 0 at 25 m/s, zero steady sideslip (k = 0.386) within 0.005 deg
# in 30 presses, which steps fixed at 0.01 cannot reach at all.
tui_beta() {
	sed -n 's/.*\(β\|beta\)_ss  *\([-0-9.e]*\) deg$/\2/p' "$T/screen" |
	    head -n 1
}
tui_keys Tab Right
tui_wait '\[const\]'
tui_home tui_beta 0 0.005 -1 30
ok $? "+ and - on k of const reach beta_ss = 0 within 0.005 deg in 30 presses ($presses, beta_ss = $V deg)"

# 8. The quit question fits the status line.
tui_keys q
tui_wait 'quit anyway\? y quits, other keys stay \(:save FILE keeps them\)'
ok $? "the quit question is shown whole"
tui_keys y
tui_wait '^tui-test\$ *$'
tm kill-server 2>/dev/null
tap_done
