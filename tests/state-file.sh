#!/bin/sh
# state-file.sh -- save and load: the format, round trips, and a strict
# loader that refuses every malformed file by line and changes nothing.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1

# A state unlike the starting one in every field.
setup='set M 1500; set a 1.2; set b 1.5; set I 2500; set Caf 70000;
 set Car 60000; set Cf 1e-6; set Cr 2e-6; set u 30; set df 2;
 set f_lag 2.5; set t_end 3; law speed-table 10:0.1 20:-0.05 30:-0.2'
setup=$(printf '%s' "$setup" | tr '\n' ' ')

run -c "$setup; save s1.state"
check "save succeeds" [ "$rc" -eq 0 ]
check "save says where" has "s1.state"
check "the file exists" [ -f s1.state ]
check "the file is mode 0600" [ "$(stat -c %a s1.state)" = 600 ]
check "first line is the version" \
    [ "$(head -n 1 s1.state)" = "steerlab-state 5" ]
for f in M a b I Caf Car Cf Cr W u df f_lag t_end tyre mu_f mu_r law law.x law.y; do
	grep -q "^$f = " s1.state
	ok $? "the file holds $f"
done
check "units are written" grep -qx 'u = 30 m/s' s1.state
check "the law is written by name" grep -qx 'law = speed-table' s1.state
check "f_lag is written in Hz" grep -qx 'f_lag = 2.5 Hz' s1.state
check "t_end is written in s" grep -qx 't_end = 3 s' s1.state

# The same state, loaded in a new process, shows the same numbers.
run -c "$setup; show"
want=$out
run -c "load s1.state; show"
check "load succeeds" [ "$rc" -eq 0 ]
printf '%s\n' "$out" | grep -v '^loaded' >"$T/got"
printf '%s\n' "$want" >"$T/want"
check "load restores every parameter and readout" cmp -s "$T/got" "$T/want"
cmp -s "$T/got" "$T/want" || diff "$T/want" "$T/got" | diag

# Saving what was loaded gives the same file: nothing is lost.
run -c "load s1.state; save s2.state"
check "save after load is identical" cmp -s s1.state s2.state

# load replaces the whole state, whatever was set before.
run -c "set u 12; law zs; load s1.state; show u law"
check "load overrides earlier changes" has "u = 30 m/s"
run -c "load s1.state; show f_lag"
check "load restores f_lag" has "f_lag = 2.5 Hz"

# --resume restores f_lag with the rest.
mkdir -p "$XDG_STATE_HOME/steerlab"
chmod 700 "$XDG_STATE_HOME/steerlab"
cp s1.state "$XDG_STATE_HOME/steerlab/resume.state"
run --resume -c "show f_lag u"
check "--resume restores f_lag" has "f_lag = 2.5 Hz"
rm -f "$XDG_STATE_HOME/steerlab/resume.state"

# A hand-written file: comments, blank lines, degrees, defaults.
cat >hand.state <<'EOF'
# written by hand
steerlab-state 1

u = 20 m/s
df = 2 deg
law = const
law.k = 0.25 -
EOF
run -c "load hand.state; show u df k law M"
check "hand-written file loads" [ "$rc" -eq 0 ]
check "degrees convert" has "df = 2 deg"
check "the const law and its k" has "k = 0.25"
check "unset fields keep the starting car" has "M = 1360 kg"

# A format 1 file, from before f_lag was saved, loads with f_lag at 1 Hz,
# whatever it was set to before.
run -c "set f_lag 4; set t_end 2; load hand.state; show f_lag t_end"
check "a file without f_lag loads it as 1 Hz" has "f_lag = 1 Hz"
check "a file without t_end loads it as 0" has "t_end = 0 s"

# A file from a newer version with only known fields still loads.
sed 's/^steerlab-state [0-9]*$/steerlab-state 7/' s1.state >newer-ok.state
check "the newer file is another version" \
    [ "$(head -n 1 newer-ok.state)" = "steerlab-state 7" ]
run -c "load newer-ok.state; show u"
check "newer version with known fields loads" has "u = 30 m/s"

# bad NAME CONTENT WANT: loading CONTENT fails naming WANT, state kept.
bad() {
	name=$1
	printf '%b' "$2" >bad.state
	runin "$(printf 'set u 17\nload bad.state\nshow u law')"
	if [ "$rc" -ne 0 ] && has_err "$3" && has "u = 17 m/s" &&
	    has "law = front"; then
		ok 0 "refused: $name"
	else
		ok 1 "refused: $name"
		diag "rc=$rc" "$err" "$out"
	fi
}

v='steerlab-state 1\n'
bad "empty file" '' "empty file"
bad "no version line" 'u = 20 m/s\n' "bad.state:1: not a steerlab save file"
bad "version 0" 'steerlab-state 0\n' "bad.state:1: bad format version"
bad "junk version" 'steerlab-state 1x\n' "bad.state:1:"
bad "newer version, unknown field" \
    'steerlab-state 9\nu = 20 m/s\nwheel.count = 6 -\n' \
    "bad.state:3: unknown field \"wheel.count\": the file is format 9"
bad "unknown field" "${v}u = 20 m/s\nspeed = 3 m/s\n" \
    'bad.state:3: unknown field "speed"'
bad "no equals sign" "${v}u 20 m/s\n" "bad.state:2: expected NAME = VALUE"
bad "missing value" "${v}u =\n" "bad.state:2: u: expected a number"
bad "trailing junk" "${v}u = 12abc m/s\n" "bad.state:2:"
bad "nan" "${v}u = nan m/s\n" "bad.state:2:"
bad "inf" "${v}u = inf m/s\n" "bad.state:2:"
bad "hex float" "${v}u = 0x1p4 m/s\n" "bad.state:2: u: \"0x1p4\" is not"
bad "overflow" "${v}u = 1e999 m/s\n" "bad.state:2: u: \"1e999\" is not"
bad "underflow" "${v}Cf = 1e-400 rad/N\n" "bad.state:2: Cf: \"1e-400\" is not"
bad "comma as decimal point" "${v}u = 2,5 m/s\n" "bad.state:2:"
bad "two values" "${v}u = 20 30 m/s\n" "bad.state:2: u: expected one value"
bad "wrong unit" "${v}u = 20 km/h\n" "bad.state:2: u: unit must be m/s"
bad "missing unit" "${v}M = 1500\n" "bad.state:2: M: unit must be kg"
bad "given twice" "${v}u = 20 m/s\nu = 21 m/s\n" \
    "bad.state:3: u given twice (first on line 2)"
bad "out of range" "${v}M = 5 kg\n" "M must be between"
bad "negative speed" "${v}u = -3 m/s\n" "u must be"
bad "f_lag out of range" "${v}f_lag = 50 Hz\n" \
    "f_lag must be between 0.01 and 20 Hz"
bad "f_lag without its unit" "${v}f_lag = 2\n" \
    "bad.state:2: f_lag: unit must be Hz"
bad "unknown law" "${v}law = warp\n" 'bad.state:2: law: unknown law "warp"'
bad "table without its law" "${v}law.x = 1 2 m/s\nlaw.y = 1 2\n" \
    "bad.state:2:"
bad "table lengths differ" \
    "${v}law = speed-table\nlaw.x = 10 20 m/s\nlaw.y = 0.1\n" \
    "law.x has 2 values but law.y has 1"
bad "table law without table" "${v}law = steer-table\n" \
    "law steer-table needs law.x and law.y"
bad "table not increasing" \
    "${v}law = speed-table\nlaw.x = 20 10 m/s\nlaw.y = 0.1 0.2\n" "law:"
bad "law setting before the law" "${v}law.k = 0.2\nlaw = const\n" \
    "bad.state:2: law.k must come after the law line"
bad "NUL byte" "${v}u = 2\0000 m/s\n" "bad.state:2: NUL byte"
bad "control character" "${v}u = 20 m/s\033[2J\n" \
    "bad.state:2: control character 0x1b"
bad "invalid UTF-8" "${v}u = 20 m/s \377\n" "bad.state:2:"

# A line of a megabyte, and a file over the size limit.
{ printf 'steerlab-state 1\n# '; head -c 1048576 /dev/zero | tr '\0' x;
    echo; } >long.state
runin "$(printf 'set u 17\nload long.state\nshow u')"
check "megabyte file refused" has_err "too large"
check "state kept after megabyte file" has "u = 17 m/s"
{ printf 'steerlab-state 1\n# '; head -c 5000 /dev/zero | tr '\0' x;
    echo; } >longline.state
runin "$(printf 'set u 17\nload longline.state\nshow u')"
check "long line refused by number" has_err "longline.state:2: line longer"
check "state kept after long line" has "u = 17 m/s"

# Missing, unreadable and wrong kinds of file.
runin "$(printf 'load nosuch.state\nshow u')"
check "missing file: message" has_err "cannot open \"nosuch.state\""
check "missing file: session goes on" has "u = 25 m/s"
mkdir adir
runin "$(printf 'load adir\nshow u')"
check "directory: message" has_err "is a directory"
check "directory: session goes on" has "u = 25 m/s"
run -c "load /dev/null"
check "device: refused" has_err "not a regular file"
mkfifo fifo
run -c "load fifo"
check "FIFO: refused without waiting for a writer" has_err "not a regular file"
if [ "$(id -u)" != 0 ]; then
	cp s1.state unreadable.state
	chmod 000 unreadable.state
	runin "$(printf 'load unreadable.state\nshow u')"
	check "unreadable file: message" has_err "Permission denied"
else
	echo "ok $((TAP_N + 1)) - unreadable file # SKIP root reads anything"
	TAP_N=$((TAP_N + 1))
fi

tap_done
