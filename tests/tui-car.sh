#!/bin/sh
# tui-car.sh -- the car view of the full screen in a real terminal: c
# shows the path of a lane change and the car on it, the car runs, Space
# pauses it, Left and Right step it; the slip angles and forces shown
# are those car prints in batch mode at the same instant; :drive chooses
# the manoeuvre, which stays across edits while an edit redraws it; the
# front-steer reference runs beside another law; c goes back.

. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

# note SETUP T: the car pane's note for time T after SETUP, as the screen
# prints it from car's numbers: "af  0.57 ar  0.19 deg  F   605   251 N".
note() {
	"$STEERLAB" -c "$1; car $2 --no-plot" </dev/null | awk '
	    $1 == "alpha_f" { af = $3 } $1 == "alpha_r" { ar = $3 }
	    $1 == "Fyf" { ff = $3 } $1 == "Fyr" { fr = $3 }
	    END { printf "af %5.2f ar %5.2f deg  F %5.0f %5.0f N\n", af, ar, ff, fr }'
}

# car_t: the time the car pane shows, from the last screen.
car_t() {
	sed -n 's/.*t = *\([0-9.]*\) s, angles.*/\1/p' "$T/screen" | head -n 1
}

# t_moved T0: does the screen show a car time other than T0?
t_moved() {
	t=$(car_t)
	[ -n "$t" ] && [ "$t" != "$1" ]
}

tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
tui_start xterm-256color C.UTF-8
tui_wait 'K +2\.64[0-9]* deg/g'
ok $? "the screen starts with the step responses"

tui_keys c
tui_wait_all 'lane change of 4 s' 'x \[m\]' 'forward \[m\]' \
    'y x[0-9]+ \(--equal: 1:1\); car at t =' 'angles x[0-9]+'
ok $? "c shows the path of a 4 s lane change and the car from above"
! grep -q 'yaw rate r' "$T/screen"
ok $? "the step responses give way to it"
grep -Eq '⣀|⠉|⠒|⠤|⠁|⢀' "$T/screen"
ok $? "the path and the car are drawn in braille"

# The car runs by itself, then Space stops it.
t0=$(car_t)
tui_until t_moved "$t0"
ok $? "the car moves along the path by itself (t $t0, then $(car_t))"
tui_keys Space
tui_wait '\(paused\)'
ok $? "Space pauses it"
# Right and Left step it by 0.1 s from where it stopped.
tui_wait 't = *[0-9.]+ s, angles'
t1=$(car_t)
t2=$(awk -v t="$t1" 'BEGIN { printf "%.1f", t + 0.1 }')
tui_keys Right
tui_wait "t = *$t2 s, angles"
ok $? "Right steps the car 0.1 s on ($t1 to $t2 s)"
tui_keys Left Left
t3=$(awk -v t="$t1" 'BEGIN { printf "%.1f", t - 0.1 }')
tui_wait "t = *$t3 s, angles"
ok $? "Left twice steps it back to $t3 s"

# The numbers are the model's: car in batch mode at the same instant.
want=$(note 'drive lane-change 4 --no-plot' "$t3")
tui_wait "$want"
ok $? "the slip angles and forces are car's at $t3 s ($want)"

# A parameter change redraws the path and the car at once.
tui_keys :
tui_type 'set u 20'
want=$(note 'set u 20; drive lane-change 4 --no-plot' "$t3")
tui_wait "$want"
ok $? "set u 20 redraws the car at the same instant ($want)"

# :drive chooses the manoeuvre; an edit keeps it.
tui_keys :
tui_type 'drive sine 0.5 2'
tui_wait 'drive: sine of 0\.5 Hz, 2 periods, law front'
ok $? ":drive prints what it drove in a pop-up"
tui_keys Escape
tui_wait 'sine of 0\.5 Hz, 2 periods'
ok $? "and the car view shows that manoeuvre"
tui_keys Space
tui_wait '\(paused\)'
tui_keys :
tui_type 'set df 2 deg'
tui_wait 'δf +2 deg' && tui_wait 'sine of 0\.5 Hz, 2 periods'
ok $? "set df 2 deg keeps the manoeuvre"
tui_wait 't = *[0-9.]+ s, angles'
t4=$(car_t)
want=$(note 'set u 20; set df 2 deg; drive sine 0.5 2 --no-plot' "$t4")
tui_wait "$want"
ok $? "and draws it at the new amplitude ($want at $t4 s)"

# Another law runs beside the front-steer reference.
tui_keys :
tui_type 'law zs'
tui_wait '\* zs +# front'
ok $? "law zs: its path and the front-steer reference"

# The help lists the keys; c goes back.
tui_keys '?'
tui_wait 'steerlab keys'
tui_wait_all 'c C +the car' \
    'Car +Space Left/Right +the path and the car: pause, step 0\.1 s'
ok $? "the help lists c, Space and Left/Right"
tui_keys Escape
tui_wait_not 'steerlab keys'
tui_keys c
tui_wait_all '^r \[deg/s\] ' 'Ay \[g\] ' '^ +t \[s\]'
ok $? "c again brings the step responses back"
tui_keys q
tui_wait 'quit anyway'
tui_keys y
tui_wait '^tui-test\$ *$'
tui_sane
ok $? "the terminal is sane after quitting"

# Plain ASCII: the car view in the C locale.
tui_ascii_view c car 'lane change of 4 s' 'forward \[m\]' 'angles x[0-9]+'

tap_done
