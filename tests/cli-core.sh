#!/bin/sh
# cli-core.sh -- transcript tests of the interpreter in batch mode: every
# command of the core set, every error path, the exit status and the
# location prefix of messages.

. "${srcdir:-.}/tests/lib.sh"

# expect_err INPUT TEXT NAME: INPUT fails (status 1) and says TEXT on stderr.
expect_err() {
	runin "$1"
	if [ "$rc" -eq 1 ] && has_err "$2"; then
		ok 0 "$3"
	else
		ok 1 "$3"
		diag "input: $1" "rc=$rc" "stderr: $err"
	fi
}

# expect_out INPUT TEXT NAME: INPUT succeeds and prints TEXT on stdout.
expect_out() {
	runin "$1"
	if [ "$rc" -eq 0 ] && has "$2" && [ -z "$err" ]; then
		ok 0 "$3"
	else
		ok 1 "$3"
		diag "input: $1" "rc=$rc" "stdout: $out" "stderr: $err"
	fi
}

# The starting state is the paper's.
expect_out 'show M' 'M = 1360 kg' 'start: M = 1360 kg'
expect_out 'show Caf' 'Caf = 61170 N/rad' 'start: Caf = 61170 N/rad'
expect_out 'show u' 'u = 25 m/s' 'start: u = 25 m/s'
expect_out 'show df' 'df = 1 deg' 'start: df = 1 deg'
expect_out 'show law' 'law = front' 'start: front steer'
expect_out 'show preset' 'preset = table1' 'start: preset table1'

# set, with units, and what it refuses (nothing changes on error).
expect_out 'set M 1500; show M' 'M = 1500 kg' 'set M'
expect_out 'set u 90 km/h; show u' 'u = 25 m/s' 'set u in km/h'
expect_out 'set u 50 mph; show u' 'u = 22.35 m/s' 'set u in mph'
expect_out 'set df 0.05 rad; show df' 'df = 2.865 deg' 'set df in rad'
expect_out 'set Caf 1000 N/deg; show Caf' 'Caf = 57296 N/rad' 'set Caf in N/deg'
expect_out 'set Cf 1 deg/kN; show Cf' 'Cf = 1.745e-05 rad/N' 'set Cf in deg/kN'
expect_out 'set I 3000 kg m^2; show I' 'I = 3000 kg m^2' 'set I in kg m^2'
expect_out 'set a 1.2 m; show a' 'a = 1.2 m' 'set a in m'
expect_out 'set M 1500; show preset' 'preset = none (vehicle edited)' \
    'editing the vehicle clears the preset name'
expect_out 'show f_lag' 'f_lag = 1 Hz' 'start: the phase lags are read at 1 Hz'
expect_out 'set f_lag 2.5 Hz; law zs; law phase 3 Hz; show f_lag' \
    'f_lag = 2.5 Hz' 'set f_lag; a law command leaves it alone'
expect_out 'set f_lag 2.5 Hz; preset table1; show f_lag' 'f_lag = 2.5 Hz' \
    'a preset leaves f_lag alone'
expect_err 'set f_lag 0' 'f_lag must be between 0.01 and 20 Hz (got 0)' \
    'f_lag = 0 refused with the range'
expect_err 'set f_lag 30 Hz' 'f_lag must be between 0.01 and 20 Hz (got 30)' \
    'f_lag above 20 Hz refused'
expect_err 'set f_lag 1 rad' 'unknown unit for f_lag: rad (use Hz)' \
    'f_lag in a unit that is not a frequency refused'

expect_err 'set M -5' 'set: M must be between 100 and 100000 kg (got -5)' \
    'negative mass refused with the range'
expect_err 'set M 1e999' '"1e999": too large' '1e999 refused'
expect_err 'set u 1e-400' '"1e-400": too small' '1e-400 refused'
expect_err 'set M nan' '"nan": not a finite number' 'nan refused'
expect_err 'set M inf' '"inf": not a finite number' 'inf refused'
expect_err 'set M 12abc' '"12abc": junk after the number' '12abc refused'
expect_err 'set M 0x10' 'hexadecimal' 'hex refused'
expect_err "set M ''" '(got "": empty)' 'empty value refused'
expect_err 'set u 0' 'u must be between 1 and 100 m/s (got 0)' 'u = 0 refused'
expect_err 'set u 3 kg' 'unknown unit for u: kg (use m/s, km/h, kph, mph)' \
    'unknown unit refused, with the valid ones'
expect_err 'set df 2 rad' 'df must be between -45 and 45 deg (got 2 rad)' \
    'range given in the unit typed'
expect_err 'set X 1' 'unknown parameter: X (parameters: M, a, b, I, Caf' \
    'unknown parameter'
expect_err 'set M' 'usage: set NAME VALUE [UNIT]' 'usage message'
runin 'set M -5
show M'
[ "$rc" -eq 1 ] && has 'M = 1360 kg'
ok $? 'a refused value leaves the state unchanged'

# law.
expect_out 'law zs; law' 'law = zs' 'law zs'
expect_out 'law const 0.3 delay 0.05; law' 'law = const 0.3 delay 0.05 s' \
    'law const with a delay'
expect_out 'law front feedback 0.1; law' 'law = front feedback 0.1' \
    'law with feedback'
expect_out 'law const 0.2 lag 50 ms; law' 'law = const 0.2 lag 0.05 s' \
    'law with a lag in ms'
expect_out 'law speed-table 10:-0.2 30:0.3; law' \
    'law = speed-table 10:-0.2 30:0.3' 'speed table'
expect_out 'law steer-table 0:0 10:2 20:-1; law' \
    'law = steer-table 0:0 10:2 20:-1' 'steer table'
expect_out 'law phase 2 Hz; law' 'law = phase 2 Hz' 'phase law'
expect_out 'law honda; law' 'law = honda' 'honda law'
expect_err 'law foo' 'law: unknown law: foo (laws: front, const, zs, honda' \
    'unknown law'
expect_err 'law const' 'const needs a ratio' 'const without K'
expect_err 'law const x' 'K must be a number (got "x"' 'const with junk'
expect_err 'law speed-table 10' 'bad table point "10"' 'table point without :'
expect_err 'law speed-table 10:1:2' 'bad table point' 'table point with two :'
expect_err 'law speed-table 20:0.1 10:0.2' 'law: ' \
    'table with decreasing speeds'
expect_err 'law speed-table' 'speed-table needs points' 'empty table'
expect_err 'law const 0.3 foo' 'unexpected "foo"' 'junk after a law'
expect_err 'law const 0.3 delay' 'delay needs a time' 'delay without time'
expect_err 'law const 0.3 delay -1' 'delay must be >= 0' 'negative delay'
expect_err 'law front delay 0.1 delay 0.2' 'delay given twice' 'repeated option'
runin 'law zs
law foo
law'
[ "$rc" -eq 1 ] && has 'law = zs'
ok $? 'a refused law leaves the law unchanged'

# preset.
expect_out 'preset' 'table1' 'preset lists the presets'
runin 'preset'
printf '%s\n' "$out" | grep -q '^\* table1 '
ok $? 'preset marks the current one'
expect_err 'preset nosuch' 'preset: unknown preset: nosuch (presets: table1' \
    'unknown preset'
expect_out 'set M 2000; preset table1; show M preset' 'M = 1360 kg' \
    'preset table1 restores the vehicle'

# show.
runin 'show'
n=$(printf '%s\n' "$out" | grep -c ' = ')
[ "$rc" -eq 0 ] && [ "$n" -ge 28 ]
ok $? "show alone lists every parameter and readout ($n lines)"
for name in M a b I Caf Car Cf Cr u df f_lag law k k_L K Q 't*' u_char \
    u_crit r_ss Ay_ss beta_ss R t90_r t90_Ay wn zeta stable lag_r lag_Ay; do
	printf '%s\n' "$out" | sed 's/ = .*//' | grep -qxF -- "$name"
	ok $? "show lists $name"
done
expect_out 'show u_crit' 'u_crit = none (' 'u_crit of an understeer car is none'
expect_out 'show stable' 'stable = yes' 'stable is yes or no'
expect_err 'show K nosuch' 'show: unknown name: nosuch' 'show of an unknown name'
runin 'show K nosuch'
[ -z "$out" ]
ok $? 'show prints nothing when a name is unknown'

# expect.
expect_out 'expect M 1360 0' 'pass: M = 1360 kg (expected 1360 +- 0 kg)' \
    'expect passes'
expect_err 'expect M 1000 1' 'expect: FAIL: M = 1360 kg (expected 1000 +- 1 kg)' \
    'expect fails with both numbers'
expect_out 'expect u_crit none 0' 'pass: u_crit = none' 'expect none'
expect_out 'expect stable yes 0' 'pass: stable = yes' 'expect yes'
expect_out 'expect u 25 1%' 'pass: u = 25 m/s (expected 25 +- 1%)' \
    'expect with a relative tolerance'
expect_err 'expect u 25 -1' 'TOL must be a number >= 0' 'negative tolerance'
expect_err 'expect nosuch 1 1' 'expect: unknown name: nosuch' 'expect unknown'
expect_err 'expect M abc 1' 'VALUE must be a number' 'expect bad value'

# help and quit.
expect_out 'help' 'set       set a parameter' 'help lists the commands'
expect_out 'help set' 'usage: set NAME VALUE [UNIT]' 'help COMMAND'
# help set names every parameter that help lists, f_lag among them.
run -c help
params=$(printf '%s\n' "$out" | sed -n '/^Parameters:$/,/^Readouts:$/p' |
    grep '^  ')
run -c 'help set'
case " $params " in
*" f_lag "*) ;;
*) params= ;;
esac
missing=
for name in $params; do
	printf '%s\n' "$out" | tr ' ' '\n' | grep -qxF -- "$name" ||
	    missing="$missing $name"
done
[ -n "$params" ] && [ -z "$missing" ]
ok $? "help set names every parameter, f_lag too"
[ -z "$missing" ] || diag "help set lacks:$missing" "$out"
# help law gives every law that help lists with its usage; help save
# every parameter it lists, then the law's settings.
run -c help
laws=$(printf '%s\n' "$out" | sed -n '/^Laws:$/,$p' | grep '^  ')
run -c 'help law'
missing=
for name in $laws; do
	printf '%s\n' "$out" | grep -q "^  law $name\( \|\$\)" ||
	    missing="$missing $name"
done
[ -n "$laws" ] && [ -z "$missing" ] && has '  law const K' &&
    has '  law steer-table DF1:DR1'
ok $? "help law gives each law with its arguments"
[ -z "$missing" ] || diag "help law lacks:$missing" "$out"
run -c 'help save'
missing=
for name in $params law law.k law.x law.y; do
	printf '%s\n' "$out" | sed -n '/^Saved/,$p' | tr ' ' '\n' |
	    grep -qxF -- "$name" || missing="$missing $name"
done
[ -n "$params" ] && [ -z "$missing" ] && has 'Saved (format '
ok $? "help save lists every parameter and the law's fields"
[ -z "$missing" ] || diag "help save lacks:$missing" "$out"
# No command's usage repeats its own name ("usage: save save FILE").
run -c help
cmds=$(printf '%s\n' "$out" | sed -n '/^Commands/,/^Parameters:$/p' |
    awk '/^  / { print $1 }')
twice=
for c in $cmds; do
	run -c "help $c"
	printf '%s\n' "$out" | head -n 1 |
	    awk -v c="$c" '$1 == "usage:" && $2 == c && $3 != c { f = 1 }
	    END { exit !f }' || twice="$twice $c"
done
[ -n "$cmds" ] && [ -z "$twice" ]
ok $? "no command's usage repeats its name"
[ -z "$twice" ] || diag "usage repeats the name of:$twice"
expect_err 'save' 'usage: save FILE' 'save without a file says its usage once'
expect_out 'help K' 'K [deg/g]: understeer gradient, equation (11)' \
    'help on a readout'
expect_out 'help M' 'between 100 and 100000 kg' 'help on a parameter'
expect_out 'help f_lag' 'f_lag [Hz]: phase-lag frequency' \
    'help on the phase-lag frequency'
expect_out 'help zs' 'law zs:' 'help on a law'
runin 'show M
quit
show u'
[ "$rc" -eq 0 ] && has 'M = 1360 kg' && ! has 'u = ' && [ -z "$err" ]
ok $? 'quit ends the session after the commands before it'
runin 'quit
show M'
[ "$rc" -eq 0 ] && [ -z "$out" ]
ok $? 'nothing runs after quit'
runin 'exit
show M'
[ "$rc" -eq 0 ] && [ -z "$out" ]
ok $? 'exit is an alias of quit'

# Lookup: unique prefix, ambiguity, unknown commands.
expect_out 'sh M' 'M = 1360 kg' 'unique prefix'
expect_err 's' 'ambiguous command: s, could be: ' 'ambiguous prefix'
runin 's'
printf '%s\n' "$err" | grep -q 'could be: .*set, show'
ok $? 'ambiguous prefix lists the candidates in order'
expect_err 'foo' 'unknown command: foo' 'unknown command'

# The tokeniser: quotes, comments, separators, bad bytes.
expect_out "show 'M'   # a comment" 'M = 1360 kg' 'quotes and comments'
expect_out '# only a comment' '' 'a comment line'
expect_out 'set M 1400; show M' 'M = 1400 kg' 'semicolons'
expect_out 'show "u"' 'u = 25 m/s' 'double quotes'
expect_err "show 'M" 'missing closing' 'unbalanced quote'
expect_err "$(printf 'show \033[2J')" 'control character \x1b' \
    'control characters refused and escaped'
expect_err "$(printf 'show \377')" 'invalid UTF-8 (byte \xff' 'invalid UTF-8'
printf 'show M\000\nshow u\n' | "$STEERLAB" >"$T/out" 2>"$T/err"
rc=$?
grep -q '<stdin>:1: NUL byte' "$T/err" && grep -q 'u = 25 m/s' "$T/out" && \
    [ "$rc" -eq 1 ]
ok $? 'NUL byte: an error, and the session goes on'
{ printf 'show '; head -c 1048576 /dev/zero | tr '\0' x; printf '\nshow M\n'; } |
    "$STEERLAB" >"$T/out" 2>"$T/err"
rc=$?
grep -q '<stdin>:1: line too long (1048581 bytes' "$T/err" && \
    grep -q 'M = 1360 kg' "$T/out" && [ "$rc" -eq 1 ]
ok $? 'a megabyte line: an error, and the session goes on'

# Locations, exit status, -e, -c and -f.
runin 'show M
set M -5
show u'
[ "$rc" -eq 1 ] && has_err '<stdin>:2: set: M must be' && has 'u = 25 m/s'
ok $? 'stdin errors carry <stdin>:LINE and the run carries on'
runin 'show M
set M -5
show u' -e
[ "$rc" -eq 1 ] && ! has 'u = 25 m/s'
ok $? '-e stops at the first failure'
run -c 'set M -5; show M'
[ "$rc" -eq 1 ] && has_err '-c:1: set: M must be' && has 'M = 1360 kg'
ok $? '-c: errors as -c:N, later commands still run'
run -c 'show M' -c 'nosuch'
[ "$rc" -eq 1 ] && has 'M = 1360 kg' && has_err '-c:2: unknown command: nosuch'
ok $? 'several -c run in order and are numbered'
printf 'show M\nset u 0\n' >"$T/cmds"
run -f "$T/cmds"
[ "$rc" -eq 1 ] && has 'M = 1360 kg' && has_err "$T/cmds:2: set: u must be"
ok $? '-f FILE: errors as FILE:LINE'
run -f "$T/nosuch"
[ "$rc" -eq 1 ] && has_err "cannot open \"$T/nosuch\": No such file"
ok $? '-f of a missing file'
run -f "$T"
[ "$rc" -eq 1 ] && has_err 'is a directory, not a file'
ok $? '-f of a directory'
run -c 'show M'
[ "$rc" -eq 0 ] && [ -z "$err" ]
ok $? 'exit status 0 when everything succeeds'
run --nosuch
[ "$rc" -eq 2 ] && has_err "Try 'steerlab --help'"
ok $? 'unknown option: status 2'
run extra
[ "$rc" -eq 2 ]
ok $? 'stray argument: status 2'
run --check
[ "$rc" -eq 2 ] && has_err '--check needs --lesson'
ok $? '--check without --lesson: status 2'
run --help
[ "$rc" -eq 0 ] && has 'Usage: steerlab [OPTION]...' && has '--repl'
ok $? '--help'
run --version
[ "$rc" -eq 0 ] && printf '%s\n' "$out" | grep -q '^steerlab [0-9]'
ok $? '--version'
run </dev/null
[ "$rc" -eq 0 ] && [ -z "$out" ] && [ -z "$err" ]
ok $? 'empty stdin: nothing printed, status 0'

# The constant-steer test at the paper's 2.5 deg with the Honda law: an
# understeering car at fixed steer reaches Ay/g = (df - dr)/K only at
# unbounded speed, here just above 0.5, so the test stops at the highest
# level it reaches, says why with the numbers of (18), and still finds
# the slope -K.  Checked against (8) for the Table 1 car, with k as show
# gives it.
run -c 'law honda; set df 2.5; show k K'
k=$(printf '%s\n' "$out" | awk '$1 == "k" { print $3 }')
run -c 'law honda; test constant-steer 2.5 --no-plot'
res=$(printf '%s\n' "$out" | awk -v k="$k" '
    BEGIN { M = 1360; a = 1.113; b = 1.427; c1 = 61170; c2 = 76470
	g = 9.81; L = a + b; d = atan2(0, -1) / 180; df = 2.5 * d
	K = M * g * (b * c2 - a * c1) / (L * c1 * c2)
	u = 150; r = u * df * (1 - k) / (L + K * u * u / g) }
    NR == 1 { top = $NF }
    /approaches \(df - dr\)\/K =/ { lim = $NF + 0 }
    /^  = \(/ { at150 = $NF + 0 }
    /slope -K =/ { slope = $(NF - 3) }
    $1 + 0 > 0 && NF == 7 { last = $1; n++ }
    END {
	if (top != "0.49") print "top", top
	if (last != "0.49" || n != 11) print "rows", n, "last", last
	w = df * (1 - k) / K
	if (lim - w > 1e-3 * w || w - lim > 1e-3 * w || !(w > 0.5)) print "limit", lim, "want", w
	w = u * r / g
	if (at150 - w > 1e-3 || w - at150 > 1e-3 || !(w < 0.5)) print "Ay/g at 150 m/s", at150, "want", w
	w = -K / d
	if (slope - w > 1e-3 || w - slope > 1e-3) print "slope", slope, "want", w }')
[ "$rc" -eq 0 ] && [ -n "$k" ] && [ -z "$res" ] &&
    has "law honda does not reach Ay/g = 0.5 at this steer." &&
    has "The test runs to Ay/g = 0.49, the highest level it reaches at 2.5 deg."
ok $? "test constant-steer 2.5 with honda stops at 0.49 and says why${res:+: $res}"
run -c 'law honda; test constant-steer 2.5 --no-plot --vs front'
[ "$rc" -eq 0 ] && has "Ay/g from 0 to 0.49" && has "the same test, law front" &&
    has "the highest level all laws reach" &&
    [ "$(printf '%s\n' "$out" | grep -c 'does not reach')" -eq 1 ]
ok $? "with --vs front both laws run to 0.49 and only honda is explained"
run -c 'test constant-steer 2.5 --no-plot'
[ "$rc" -eq 0 ] && has "Ay/g from 0 to 0.5" && ! has "does not reach" &&
    has "net steer fixed: L/R falls with the slope -K = -2.64 deg/g"
ok $? "front steer at 2.5 deg reaches 0.5 and shows the slope -K"
run -c 'law zs; test constant-steer 2.5 --no-plot'
[ "$rc" -eq 0 ] && has "law zs does not reach" && ! has "approaches" &&
    has "the rear steer changes along the test"
ok $? "zero sideslip at 2.5 deg: stops short; its L/R slope is not -K"
run -c 'test constant-steer 0.001 --no-plot'
[ "$rc" -eq 1 ] && has_err "constant-steer test with law front:"
ok $? "a steer too small to reach any level is refused with the reason"

# Batch output is plain and the same every time.
run -c 'law zs; show; help'
first=$out
printf '%s' "$first" | LC_ALL=C grep -q "$(printf '[\001-\010\013-\037\177]')"
ok $((1 - $?)) 'batch output holds no control bytes'
run -c 'law zs; show; help'
[ "$out" = "$first" ]
ok $? '-c gives the same text every time'

# The plain prompt (--repl without a terminal) prints its prompt.
runin 'show M' --repl
[ "$rc" -eq 0 ] && has 'steerlab> M = 1360 kg'
ok $? '--repl without a terminal: a plain prompt'

tap_done
