#!/bin/sh
# tui-plots.sh -- the plots of the full screen use their rows at 80x24:
# y axes rounded to the data, the Bode plots' frequency labels, a time
# axis that can be held across speeds (T or the setting t_end), and
# output tables that fit a pop-up.
. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

# The x tick labels of the yaw-rate plot, from the last screen.
tui_r_xticks() {
	sed -En '/^ *(└┬|\+\+)/{n;p;q}' "$T/screen" | cut -c1-38 | tr -s ' '
}

tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
tui_start xterm-256color C.UTF-8
tui_wait 'K +2\.64[0-9]* deg/g'

# Zero sideslip with the front-steer reference: two curves peaking at
# 5.6 deg/s take an axis of 0 to 6, not 0 to 10.
tui_keys : && tui_type 'law zs'
tui_wait_all '^6 ┤' '^0 ┤'
ok $? "the yaw-rate axis runs 0-6 for a peak of 5.6 deg/s"
! grep -q '^10 ┤' "$T/screen"
ok $? "and not to 10"

# The Bode plots label 1, 5 and 10 Hz: with front steer, and with a 4WS
# law, whose front-steer reference adds a legend row.
bode_ticks='0\.1 +0\.2 +0\.5 +1 +2 +5 +10 +0\.1 +0\.2 +0\.5 +1 +2 +5 +10'
tui_keys : && tui_type 'law front'
tui_wait '\[front\]'
tui_keys b
tui_wait 'phase'
tui_wait_all "$bode_ticks" '^ +f \[Hz\] +f \[Hz\]$' \
    '^dB .* \* r +# Ay +phase .* \* r +# Ay$'
ok $? "law front: both Bode plots label 1, 5 and 10 Hz, f and the curves"
tui_keys : && tui_type 'law honda'
tui_wait_all "$bode_ticks" '^ +f \[Hz\] +f \[Hz\]$' \
    '^\* r +# Ay +o front r +\+ front Ay +\* r +# Ay +o front r' \
    'lag at 1 Hz: r 82\.4'
ok $? "law honda: 1, 5 and 10 Hz, f and a legend of four curves in each"
# At 80x20 the panes are seven rows: the notes give way, not the plots.
tm resize-window -t 0 -x 80 -y 20
tui_wait_all '^dB +gain of r/df' '^\* r +# Ay +o front r +\+ front Ay +\* r'
ok $? "at 80x20 the Bode plots of law honda are drawn, with their legend"
! grep -q 'plot height' "$T/screen"
ok $? "and neither is refused"
tm resize-window -t 0 -x 80 -y 24
tui_wait 'lag at 1 Hz: r 82\.4'
tui_keys : && tui_type 'law front'
tui_wait '\[front\]'
tui_keys b
tui_wait_not '^ +f \[Hz\]'	# the Bode plots' axis (the law list says phase)

# T holds the time axis, so that two speeds can be compared.
tui_wait '^ +t \[s\]'
tui_r_xticks >"$T/ticks25"
tui_keys T
tui_wait 'time axis held at'
ok $? "T holds the time axis"
tui_keys : && tui_type 'set u 19'
tui_wait 'u 19 m/s'
tui_wait '^ +t \[s\]'
tui_r_xticks >"$T/ticks19"
cmp -s "$T/ticks25" "$T/ticks19"
ok $? "held, the time axis at 19 m/s is the one at 25 m/s ($(cat "$T/ticks19"))"
tui_keys T
tui_wait 'time axis follows'
tui_until eval '! { tui_r_xticks | cmp -s "$T/ticks25" -; }'
ok $? "T again lets it follow the speed"

# The setting t_end holds the axis too: at 3 s whatever the speed, in
# both plots, until it is 0 again.  T set it above and freed it.
tui_keys : && tui_type 'show t_end'
tui_wait '^t_end = 0 s'
ok $? "T freed the time axis: t_end is 0 again"
# three_s: do both time axes of the last screen end at 3 s?
three_s() {
	[ "$(tui_r_xticks)" = " 0 1 2 3" ] &&
	    grep -Eq '[^0-9.]0 +1 +2 +3$' "$T/screen"
}
tui_keys : && tui_type 'set t_end 3'
tui_until three_s
ok $? "set t_end 3 ends both time axes at 3 s"
tui_keys : && tui_type 'set u 10'
tui_wait 'u 10 m/s'
tui_until three_s
ok $? "and at 10 m/s they still end at 3 s"
tui_keys : && tui_type 'set u 40'
tui_wait 'u 40 m/s'
tui_until three_s
ok $? "and at 40 m/s"
tui_keys : && tui_type 'set t_end 0'
tui_until eval '! three_s'
ok $? "set t_end 0 lets the axis follow the response"

# A sweep table fits its pop-up at 80 columns: one row a line.
tui_keys : && tui_type 'sweep u 10 40 4 --no-plot'
tui_wait '│ +10 +0 +0\.122 +0\.2391 +0 +3\.323 +0\.05911 +0 +│'
ok $? "a sweep table does not wrap in its pop-up at 80 columns"
tui_keys Escape q y
tui_wait '^tui-test\$ *$'

# In the C locale too, the Bode plots of law honda label 1, 5 and 10 Hz,
# and the fixed time axis holds across speeds.
tui_start xterm C
tui_wait 'K +2\.64[0-9]* deg/g'
tui_keys : && tui_type 'law honda'
tui_keys b
tui_wait_all "$bode_ticks" '^ +f \[Hz\] +f \[Hz\]$' \
    '^\* r +# Ay +o front r +\+ front Ay +\* r +# Ay +o front r'
ok $? "law honda in the C locale: 1, 5 and 10 Hz, f and the legend"
tui_keys b : && tui_type 'set t_end 3'
tui_until three_s
tui_keys : && tui_type 'set u 12'
tui_wait 'u 12 m/s'
tui_until three_s
ok $? "in the C locale, t_end 3 holds the axis at 12 m/s"
tui_keys q y
tui_wait '^tui-test\$ *$'
tm kill-server 2>/dev/null
tap_done
