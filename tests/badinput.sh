#!/bin/sh
# badinput.sh -- every kind of bad input gets an error message naming
# what was wrong, changes nothing, and the session goes on; physically
# degenerate states are explained, never shown as NaN or Inf.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1

# probe: the commands that show the session is alive and unchanged.
probe='show u M law df'
alive() {
	has "u = 25 m/s" && has "M = 1360 kg" && has "law = front" &&
	    has "df = 1 deg"
}

# badline NAME LINE TEXT...: LINE (given to printf %b) fails with a
# message holding every TEXT, the session goes on unchanged, and the run
# exits 1.
badline() {
	name=$1
	line=$2
	shift 2
	printf '%b\n%s\n' "$line" "$probe" | "$STEERLAB" >"$T/out" 2>"$T/err"
	rc=$?
	out=$(cat "$T/out")
	err=$(cat "$T/err")
	good=0
	[ "$rc" -eq 1 ] || good=1
	[ -n "$err" ] || good=1
	for t in "$@"; do
		has_err "$t" || good=1
	done
	alive || good=1
	ok $good "bad input: $name"
	[ $good -eq 0 ] || diag "rc=$rc" "stderr: $err" "stdout: $out"
	cat "$T/out" >>"$T/all.out"
}

# Numbers.
badline "empty value" 'set u ""' "set" "u"
badline "no value" 'set u' "usage: set"
badline "trailing junk" 'set u 12abc' "u" "12abc"
badline "nan" 'set u nan' "u" "nan"
badline "NaN" 'set M NaN' "M" "NaN"
badline "inf" 'set u inf' "u" "inf"
badline "-infinity" 'set M -infinity' "M"
badline "hex float" 'set u 0x1p4' "u" "0x1p4"
badline "hex integer" 'set M 0x550' "M" "0x550"
badline "overflow" 'set u 1e999' "u" "1e999"
badline "underflow" 'set M 1e-400' "M" "1e-400"
badline "denormal" 'set Cf 4e-320' "Cf"
badline "comma decimal point" 'set u 2,5' "u" "2,5"
badline "two points" 'set u 2.5.1' "u"
badline "lone sign" 'set u -' "u"
badline "negative mass" 'set M -1360' "M" "between"
badline "zero mass" 'set M 0' "M" "between"
badline "negative inertia" 'set I -1' "I" "between"
badline "negative stiffness" 'set Caf -5' "Caf" "between"
badline "negative compliance" 'set Cf -1e-6' "Cf" "between"
badline "zero speed" 'set u 0' "u" "between"
badline "tiny speed" 'set u 1e-9' "u" "between"
badline "negative speed" 'set u -25' "u" "between"
badline "unknown unit" 'set u 25 furlongs' "furlongs"
badline "unit of another quantity" 'set u 3 kg' "kg"
badline "unknown parameter" 'set wheels 4' "wheels"
badline "unknown law" 'law warp' "warp"
badline "const law without k" 'law const' "law"
badline "const law junk k" 'law const 0.5x' "0.5x"
badline "malformed speed table" 'law speed-table 10:0.1 20' "20"
badline "table not increasing" 'law speed-table 20:0.1 10:0.2' "law"
badline "table nan" 'law steer-table 1:nan' "nan"
badline "unknown preset" 'preset bathtub' "bathtub"

# The same strictness whatever the locale says about the decimal point.
printf 'set u 30.5\nshow u\n' | LC_ALL=de_DE.UTF-8 LC_NUMERIC=de_DE.UTF-8 \
    "$STEERLAB" >"$T/out" 2>&1
check "a German locale still reads and writes '.'" grep -q 'u = 30.5 m/s' "$T/out"

# Commands and lines.
badline "unknown command" 'frobnicate' "unknown command"
badline "ambiguous prefix" 's' "ambiguous"
badline "unbalanced quote" 'set u "25' "missing closing"
badline "control characters" 'show u\033[2J' "control character"
check "control characters are not echoed raw" \
    sh -c '! grep -q "$(printf "\033")" "$1"' sh "$T/err"
badline "invalid UTF-8" 'set u 25\377' ""
badline "NUL byte" 'set u 3\0000' ""
badline "a bell" 'show u\a' ""
check "the bell is not echoed raw" \
    sh -c '! grep -q "$(printf "\a")" "$1"' sh "$T/err"

# A line of a megabyte.
{ printf 'set u '; head -c 1048576 /dev/zero | tr '\0' 9; printf '\n%s\n' \
    "$probe"; } | "$STEERLAB" >"$T/out" 2>"$T/err"
rc=$?
out=$(cat "$T/out")
err=$(cat "$T/err")
check "megabyte line: refused" has_err "too long"
check "megabyte line: session goes on" alive
check "megabyte line: exit status 1" [ "$rc" -eq 1 ]
check "megabyte line: the message is short" [ "$(wc -c <"$T/err")" -lt 1000 ]

# A megabyte of input with no newline at all.
{ head -c 1048576 /dev/zero | tr '\0' x; } | "$STEERLAB" >"$T/out" 2>"$T/err"
rc=$?
check "megabyte without newline: exit 1, no crash" [ "$rc" -eq 1 ]

# Binary junk on stdin does not crash, and every error is one line.
head -c 65536 /dev/urandom >"$T/junk"
"$STEERLAB" <"$T/junk" >"$T/out" 2>"$T/err"
rc=$?
check "random bytes: exit status 1 (not a crash)" [ "$rc" -eq 1 ]

# -c and -f.
run -c 'set u 12abc'
check "-c: bad number exits 1" [ "$rc" -eq 1 ]
check "-c: message names the place" has_err ":1:"
run -f nosuch.cmds
check "-f missing file: message" has_err "nosuch.cmds"
check "-f missing file: usage error status" [ "$rc" -ne 0 ]
mkdir adir
run -f adir
check "-f directory: message" has_err '"adir" is a directory, not a file'
check "-f directory: fails" [ "$rc" -ne 0 ]
mkfifo afifo
timeout 10 "$STEERLAB" -f afifo </dev/null >"$T/out" 2>"$T/err"
rc=$?
err=$(cat "$T/err")
check "-f FIFO: refused at once, no wait for a writer" [ "$rc" -eq 1 ]
check "-f FIFO: message" has_err '"afifo" is not a regular file'
printf 'show u\nset u 12abc\nset u 30\nshow u\n' >cmds
run -f cmds
check "-f: message names the file and line" has_err "cmds:2:"
check "-f: carries on after an error" has "u = 30 m/s"
check "-f: exit status 1 after an error" [ "$rc" -eq 1 ]
run -e -f cmds
check "-e: stops at the first error" sh -c '! grep -q "u = 30" "$1"' \
    sh "$T/out"

# Degenerate states: explained, never printed as nan or inf.
# degenerate NAME SETUP TEXT: after SETUP, show and step print TEXT and
# no nan or inf anywhere.
degenerate() {
	name=$1
	printf '%s\nshow\nstep all\nsweep u 5 60 12\ntest constant-speed 25\n' \
	    "$2" | "$STEERLAB" >"$T/out" 2>"$T/err"
	rc=$?
	out=$(cat "$T/out")
	err=$(cat "$T/err")
	if grep -qiwE 'nan|-?inf|infinity' "$T/out" "$T/err"; then
		ok 1 "$name: no nan or inf printed"
		diag "$(grep -niwE 'nan|-?inf|infinity' "$T/out" "$T/err" |
		    head -n 5)"
	else
		ok 0 "$name: no nan or inf printed"
	fi
	check "$name: explained" sh -c 'grep -qiE "$1" "$2" "$3"' sh "$3" \
	    "$T/out" "$T/err"
}

degenerate "lowest speed" 'set u 1' 'u = 1 m/s'
degenerate "k = 1" 'law const 1' 'none'
degenerate "1 - Qk <= 0" 'law const 0.8' 't\* = none'
degenerate "neutral steer" 'set a 1.27; set b 1.27; set Car 61170' \
    'u_char = none'
degenerate "neutral steer u_crit" 'set a 1.27; set b 1.27; set Car 61170' \
    'u_crit = none'
degenerate "oversteer above u_crit" 'set Car 30000; set u 30' \
    'stable = no'
degenerate "oversteer at u_crit" 'set Car 30000' 'u_crit = '
degenerate "understeer u_crit" 'preset table1' 'u_crit = none'

# Lessons: syntax errors, includes too deep or circular, missing,
# directories, all errors with FILE:LINE, none a crash or a hang.
les=$T/les
mkdir -p "$les"
printf 'title: Syntax\n\nlet: = 3\n' >"$les/syntax.lesson"
printf 'title: Circle\n\ninclude: loop.inc\n' >"$les/circle.lesson"
printf 'include: loop2.inc\n' >"$les/loop.inc"
printf 'include: loop.inc\n' >"$les/loop2.inc"
printf 'title: Self\n\ninclude: self.lesson\n' >"$les/self.lesson"
printf 'title: Deep\n\ninclude: d1.inc\n' >"$les/deep.lesson"
i=1
while [ $i -lt 20 ]; do
	printf 'include: d%d.inc\n' $((i + 1)) >"$les/d$i.inc"
	i=$((i + 1))
done
printf '> show u\n' >"$les/d20.inc"
printf 'title: Missing\n\ninclude: nowhere.inc\n' >"$les/missing.lesson"
mkdir "$les/adir.inc"
printf 'title: Dir\n\ninclude: adir.inc\n' >"$les/dir.lesson"
printf 'title: Badcmd\n\n> frobnicate\n' >"$les/badcmd.lesson"
printf 'title: Bad bytes\n\nnarration \377\n' >"$les/bytes.lesson"

# badlesson NAME TEXT: playing NAME fails with TEXT, within the deadline.
badlesson() {
	timeout 20 "$STEERLAB" --lesson-dir "$les" --lesson "$1" --check \
	    </dev/null >"$T/out" 2>"$T/err"
	rc=$?
	if [ "$rc" -ne 0 ] && [ "$rc" -lt 124 ] &&
	    cat "$T/out" "$T/err" | grep -qF -- "$2"; then
		ok 0 "bad lesson: $1"
	else
		ok 1 "bad lesson: $1"
		diag "rc=$rc" "$(cat "$T/out" "$T/err" | head -n 5)"
	fi
}
badlesson syntax "syntax.lesson:3:"
badlesson circle "includes itself"
badlesson self "includes itself"
badlesson deep "nested more than"
badlesson missing "missing.lesson:3:"
badlesson dir "dir.lesson:3:"
badlesson badcmd "unknown command"
badlesson bytes "bytes.lesson:3:"
badlesson nosuchlesson "nosuchlesson"

tap_done
