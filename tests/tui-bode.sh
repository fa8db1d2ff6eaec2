#!/bin/sh
# tui-bode.sh -- the Bode view of the full screen in a real terminal: b
# switches the plots to the gain and phase of r/df and Ay/df, the phase
# lags it shows agree with freq in batch mode, they follow the law and
# the parameters live, and b switches back.

. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

# lags LAW [CMD]: the phase lags of r and Ay at 1 Hz as freq prints them
# after CMD, to one decimal as the screen shows them: "r 49.6, Ay 64.2".
lags() {
	"$STEERLAB" -c "${2:-set u 25}; law $1; freq 1 Hz" </dev/null |
	    awk 'NR == 4 { printf "r %.1f, Ay %.1f\n", -$(NF-3), -$NF }'
}

tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
tui_start xterm-256color C.UTF-8
tui_wait 'K +2\.64[0-9]* deg/g'
ok $? "the screen starts with the step responses"

tui_keys b
tui_wait_all 'gain of r/df' 'phase of r/df' 'f \[Hz\]' 'lag at 1 Hz'
ok $? "b shows the gain and phase of r/df and Ay/df"
tui_rows 13 23 >"$T/bode0"
! grep -q 'yaw rate r' "$T/bode0" && ! grep -q 'lateral acceleration Ay' "$T/bode0"
ok $? "the step responses give way to the Bode plots"
grep -Eq '0\.1 .* 1 .* 10' "$T/bode0" && grep -q 'f \[Hz\]' "$T/bode0"
ok $? "the frequency axis runs from 0.1 to 10 Hz, labelled by decade"
grep -Eq '⣀|⠉|⠒|⠤|⠁|⢀' "$T/bode0"
ok $? "the curves are drawn in braille"

want=$(lags front)
tui_wait "lag at 1 Hz: $want deg"
ok $? "front steer: the lags shown are freq's ($want)"

# A law with a delay: the lags follow, and front steer is drawn beneath.
tui_keys :
tui_type 'law const 0.3 delay 0.1'
want=$(lags 'const 0.3 delay 0.1')
tui_wait "lag at 1 Hz: $want deg"
ok $? "law const 0.3 delay 0.1: the lags follow ($want)"
grep -q 'front r' "$T/screen" && grep -q 'front Ay' "$T/screen"
ok $? "the front-steer reference is drawn under the law"

# The phase law, chosen in the law pane: the two lags are equal.
# equal_lags: do the lags on the last screen agree?
equal_lags() {
	lr=$(sed -n 's/.*lag at 1 Hz: r \([0-9.]*\), Ay \([0-9.]*\) deg.*/\1 \2/p' "$T/screen")
	set -- $lr
	[ -n "$1" ] && [ "$1" = "$2" ]
}
tui_keys l
tui_wait '\[const\]'
tui_keys Right Right Right
tui_wait '\[phase\]' && tui_wait '(^|[ │|])k +0\.095'
ok $? "Right in the law pane chooses phase: k = 0.095 in the readouts"
want=$(lags phase)
tui_wait "lag at 1 Hz: $want deg"
equal_lags
ok $? "law phase: r and Ay lag equally at 1 Hz ($lr, freq: $want)"
# Enter edits the law on the ':' line: add a delay to the phase law.
tui_keys Enter
tui_wait '^:law phase 1 Hz'
ok $? "Enter in the law pane puts the law on the ':' line"
tui_type ' delay 0.05'
want=$(lags 'phase delay 0.05')
tui_wait "lag at 1 Hz: $want deg"
equal_lags
ok $? "law phase 1 Hz delay 0.05: the lags are freq's and still equal ($lr)"

# freq --vs front on the ':' line: the table in a pop-up.
tui_keys :
tui_type 'freq 1 Hz --vs front'
tui_wait 'phase 1 Hz delay 0.05 s +[0-9.]+' && tui_wait 'front +[0-9.]+ +[0-9.]+ +-[0-9.]+'
ok $? ":freq 1 Hz --vs front shows both laws in a pop-up"
tui_keys q
tui_wait_not 'phase below 0 is a lag'
# A band's table fits the pop-up: each row inside its border.
tui_keys :
tui_type 'freq 0.1 10 5'
tui_wait '│ +\[Hz\] +\[1/s\] +\[dB\] +\[deg\] +\[g/deg\] +\[dB\] +\[deg\] +│' &&
    tui_wait '│ +10( +-?[0-9.]+){6} +│'
ok $? ":freq over a band: its table fits the pop-up, a row a line"
tui_keys q
tui_wait_not 'Ay_phase'

# Feedback moves the poles: the readouts and the plots change together.
tui_keys :
tui_type 'law front feedback 0.1'
want=$(lags 'front feedback 0.1')
tui_wait "lag at 1 Hz: $want deg" && tui_wait '(ωn|wn) +6\.678 rad/s'
ok $? "law front feedback 0.1: the lags ($want) and the new natural frequency"
tui_keys :
tui_type 'law front feedback -0.3'
tui_wait 'UNSTABLE: no steady sinusoidal response'
ok $? "an unstable closed loop is flagged on the Bode plot"

# A parameter changed with the keys redraws the Bode plots.
tui_keys :
tui_type 'law zs'
want=$(lags zs)
tui_wait "lag at 1 Hz: $want deg"
cp "$T/screen" "$T/zs0"
tui_keys v j '>'
want=$(lags zs 'set a 1.213')
tui_wait 'a +1\.213 m' && tui_wait "lag at 1 Hz: $want deg"
ok $? "a coarse step of a: the lags follow ($want)"
tui_until tui_differ "$T/zs0" 14 19
ok $? "and the Bode curves are redrawn"

# The keys are in the help, and b goes back.
tui_keys '?'
tui_wait 'steerlab keys'
tui_wait 'b B +Bode plots'
ok $? "the help lists b and the Bode plots"
tui_keys Escape
tui_wait_not 'steerlab keys'
tui_keys b
tui_wait_all '^r \[deg/s\] ' 'Ay \[g\] ' '^ +t \[s\]'
ok $? "b again brings the step responses back"
tui_wait_not 'gain of r/df'
ok $? "and the Bode plots go"
tui_keys q
tui_wait 'quit anyway'
tui_keys y
tui_wait '^tui-test\$ *$'
tui_sane
ok $? "the terminal is sane after quitting"

# Plain ASCII: the Bode view in the C locale.
tui_ascii_view b Bode 'gain of r/df' 'phase of r/df' 'lag at 1 Hz'

tap_done
