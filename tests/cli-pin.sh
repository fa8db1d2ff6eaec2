#!/bin/sh
# cli-pin.sh -- pinned cars: pin, unpin and show pins; --vs LABEL and
# --vs FILE.state in step, freq, locus and drive, each pinned curve the
# same numbers as that car alone at the same speed and step; the
# commands that compare laws only refuse a car; pins outlive preset and
# load and stay out of state files; the restricted mode's file rules for
# --vs FILE.state; a course lesson comparing the car with and without
# compliance; and bad input.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1

# row NAME: the step metrics row of NAME in the last output, its numbers.
row() {
	printf '%s\n' "$out" | awk -v n="$1" '$1 == n && NF == 6 {
	    print $2, $3, $4, $5, $6; exit }'
}

# --- the commands
run -c 'show pins'
check "show pins: none at first" has "no pins (pin LABEL keeps the car"
run -c 'set Cf 2e-6' -c 'pin soft' -c 'pin' -c 'pin' -c 'show pins'
check "pin LABEL: exit 0" [ "$rc" -eq 0 ]
check "pin soft says what it kept" \
    has "pinned soft: edited car, law front (step r --vs soft draws it)"
check "pin without a label: pin1, then pin2" \
    sh -c 'printf "%s\n" "$1" | grep -q "^pinned pin1:" &&
    printf "%s\n" "$1" | grep -q "^pinned pin2:"' - "$out"
check "show pins: lists each, the same as the car now" \
    has "  soft            edited car, law front: the same as the car now"
run -c 'set Cf 2e-6' -c 'pin soft' -c 'set Cf 0' -c 'law const 0.2' \
    -c 'show pins'
check "show pins: what differs from the car now, with both values" \
    has "  soft            edited car, law front: differs in Cf = 2e-06 rad/N (now 0 rad/N), law front (now const 0.2)"
run -c 'pin a' -c 'pin a' -c 'unpin a' -c 'show pins'
check "pin of a label in use replaces it" has "pinned a again"
check "unpin LABEL removes it" has "no pins"
run -c 'pin a' -c 'pin b' -c 'unpin' -c 'show pins'
check "unpin alone removes every pin" has "unpinned 2 pins"
check "... and none is left" has "no pins"

bad 'pin front' "pin: bad label 'front': that is a steer law's name"
bad 'pin all' "pin: bad label 'all'"
bad 'pin 2x' "pin: bad label '2x': a label is a letter and up to 14 more"
bad 'pin a.b' "pin: bad label 'a.b'"
bad 'pin abcdefghijklmnop' "pin: bad label 'abcdefghijklmnop'"
bad 'pin a b' "pin"
bad 'unpin nosuch' "unpin: no pin 'nosuch': there are no pins"
bad 'pin x; unpin nosuch' "unpin: no pin 'nosuch' (show pins lists them)"
bad 'pin; pin; pin; pin; pin; pin; pin; pin; pin' \
    "pin: at most 8 pins; unpin one first"

# --- step: the pinned curve is that car's own response, at the
# experiment's speed and step (u and df are set after pinning).
run -c 'set u 30' -c 'set df 2' -c 'step r --no-plot'
want=$(row front)
run -c 'set Cf 4e-6' -c 'law const 0.1' -c 'pin soft' -c 'preset table1' \
    -c 'law front' -c 'set u 30' -c 'set df 2' -c 'step r --vs soft --no-plot'
check "step --vs soft: exit 0 ($err)" [ "$rc" -eq 0 ]
check "step --vs soft: the car in use as before ($want)" \
    [ "$(row front)" = "$want" ]
got=$(row soft)
run -c 'set Cf 4e-6' -c 'law const 0.1' -c 'set u 30' -c 'set df 2' \
    -c 'step r --no-plot'
alone=$(printf '%s\n' "$out" | awk '$1 == "const" && NF == 7 {
    print $3, $4, $5, $6, $7; exit }')
check "step --vs soft: the pinned row is that car alone at u, df ($got)" \
    [ -n "$got" ] && [ "$got" = "$alone" ]
run -c 'set Cf 4e-6' -c 'pin soft' -c 'set Cf 0' -c 'step r --vs soft --size 70x16'
check "step --vs soft: the legend names the pin" \
    sh -c 'printf "%s\n" "$1" | head -n 3 | grep -q "# soft"' - "$out"
check "step --vs soft: its column in the kept dataset" sh -c \
    "printf 'set Cf 4e-6\npin soft\nset Cf 0\nstep r --vs soft --no-plot\nexport csv s.csv\n' |
    \"\$STEERLAB\" >/dev/null && head -n 20 s.csv | grep -q 'r.soft'"

# --- freq, locus, drive: the same numbers as the pinned car alone.
run -c 'set Cf 4e-6' -c 'freq 1 --no-plot'
want=$(printf '%s\n' "$out" | awk '$1 == "front" { $1 = ""; print; exit }')
run -c 'set Cf 4e-6' -c 'pin soft' -c 'preset table1' -c 'freq 1 --vs soft'
got=$(printf '%s\n' "$out" | awk '$1 == "soft" { $1 = ""; print; exit }')
check "freq --vs soft: the pinned car's gains and phases ($got)" \
    [ -n "$got" ] && [ "$got" = "$want" ]
run -c 'set Cf 4e-6' -c 'locus --no-plot'
want=$(printf '%s\n' "$out" | grep '^u_char')
run -c 'set Cf 4e-6' -c 'pin soft' -c 'preset table1' \
    -c 'locus --vs soft --no-plot'
check "locus --vs soft: the pinned car's u_char ($want)" \
    [ "$(printf '%s\n' "$out" | grep '^u_char' | sed -n 2p)" = "$want" ]
check "locus --vs soft: the car in use keeps its own" \
    has "u_char = 23.25 m/s"
run -c 'set Cf 4e-6' -c 'drive step --no-plot'
want=$(printf '%s\n' "$out" | sed -n 's/^y_end = //p')
run -c 'set Cf 4e-6' -c 'pin soft' -c 'preset table1' \
    -c 'drive step --vs soft --no-plot'
check "drive --vs soft: y_end.soft is the pinned car's ($want)" \
    has "y_end.soft = $want"

# --- a saved state file as the car to compare
run -c 'set Cf 4e-6' -c 'law zs' -c 'save soft.state'
run -c 'set Cf 4e-6' -c 'law zs' -c 'step r --no-plot'
want=$(printf '%s\n' "$out" | awk '$1 == "zs" && NF == 6 { print; exit }' |
    awk '{ print $2, $3, $4, $5, $6 }')
run -c 'step r --vs soft.state --no-plot'
check "step --vs FILE.state: a series named by the file" [ -n "$(row soft)" ]
check "step --vs FILE.state: the file's car and law ($want)" \
    [ "$(row soft)" = "$want" ]
run -c 'step r --vs soft.state --no-plot' -c 'show Cf law'
check "step --vs FILE.state does not load the file" has "Cf = 0 rad/N"
bad 'step r --vs nosuch.state' "nosuch.state"
printf 'not a state file\n' >junk.state
bad 'step r --vs junk.state' "junk.state:1"

# --- pins outlive preset and load, and stay out of state files
run -c 'set Cf 4e-6' -c 'pin soft' -c 'save s2.state' -c 'preset table1' \
    -c 'load s2.state' -c 'show pins'
check "pins outlive preset and load" has "  soft "
check "a state file holds no pin" sh -c '! grep -q soft s2.state'

# --- the commands that compare laws only say so
for c in 'sweep u 10 30 3' 'test constant-speed 25' 'handling --front' \
    'drive iso3888-1'; do
	bad "pin soft; $c --vs soft" \
	    "compares laws on the car in use; a pinned car or a state file is drawn by step, freq, drive and locus"
done
bad 'step r --vs nosuch' "unknown law: nosuch"
bad 'step r --vs nosuch' "or a pin's label (show pins) or a FILE.state"
bad 'pin soft; step r --vs soft --vs soft' "that is a car given already"

# --- restricted mode: --vs FILE.state reads only a lesson directory's
mkdir -p les
cp soft.state les/lab.state
runin 'step r --vs soft.state --no-plot' --restricted --lesson-dir les
check "restricted: --vs FILE.state outside the lesson directories refused" \
    [ "$rc" -ne 0 ]
check "... with the restricted mode's reason ($err)" has_err "restricted"
runin "step r --vs $T/les/lab.state --no-plot" --restricted --lesson-dir les
check "restricted: --vs FILE.state in a lesson directory works ($err)" \
    [ "$rc" -eq 0 ]

# --- export: the pinned car's parameters go with its curves
run -c 'set Cf 4e-6' -c 'set W 1.9' -c 'pin soft' -c 'preset table1' \
    -c 'step r --vs soft --no-plot' -c 'export csv p.csv' \
    -c 'export gnuplot p.gp' -c 'export octave p.m'
check "export of a pinned car's dataset: exit 0 ($err)" [ "$rc" -eq 0 ]
head -n 1 p.csv | tr ',' '\n' >p.head
check "csv: the pinned car's columns, each with its unit" sh -c \
    'grep -qx "M.soft \[kg\]" p.head && grep -qx "Cf.soft \[rad/N\]" p.head &&
    grep -qx "W.soft \[m\]" p.head && grep -qx "mu_r.soft \[-\]" p.head'
cf=$(awk -F, -v c="$(grep -nx 'Cf.soft \[rad/N\]' p.head | cut -d: -f1)" \
    'NR == 2 { print $c }' p.csv)
w=$(awk -F, -v c="$(grep -nx 'W.soft \[m\]' p.head | cut -d: -f1)" \
    'NR == 2 { print $c }' p.csv)
check "csv: Cf.soft is the pinned 4e-06 rad/N, W.soft 1.9 m ($cf, $w)" \
    [ "$cf" = 4e-06 ] && [ "$w" = 1.9 ]
check "csv: the car in use has no such columns" sh -c '! grep -q "^Cf " p.head'
check "gnuplot: the script names the pinned car's columns" \
    grep -q 'Cf.soft \[rad/N\]' p.gp
check "octave: the vehicle of each series" \
    grep -qxF "carCf = [0 4e-06]';" p.m
run -c 'step r --vs zs --no-plot' -c 'export octave q.m'
check "octave: no car columns without a pinned car" sh -c '! grep -q carCf q.m'

run -c 'set Cf 4e-6' -c 'pin soft' -c 'preset table1' \
    -c 'drive step --vs soft --no-plot' -c 'export octave d.m'
check "octave: a drive against a pinned car is its samples, not driven again" \
    sh -c 'head -n 1 d.m | grep -q "a drive against a pinned car, the samples"'
check "octave: ... with the pinned car's columns" grep -q 'Cf_soft' d.m

# --- a lecturer's lesson: the car with and without compliance
mkdir -p course
cat >course/50-compliance.lesson <<'LESSON'
# 50-compliance.lesson -- the yaw-rate step with and without compliance.

title: Steering compliance against the rigid car
time: 5 min

== With and without compliance

> preset table1
> set Cf 0
> pin rigid
> set Cf 3e-6
> step r --vs rigid --ylim 0 6 --size 60x12

expect: K/deg > 2.64
> show pins
> unpin rigid
LESSON
run --lesson-dir course --lesson 50 --check
check "a lesson pins, compares and unpins ($err)" [ "$rc" -eq 0 ]

tap_done
