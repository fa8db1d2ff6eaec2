#!/bin/sh
# cli-export.sh -- export csv, gnuplot and octave: parseable files with a
# units header, user text only inside safe single-quoted strings (a
# hostile --title and file name cannot run anything in gnuplot), refusals
# (nothing computed, directories, unwritable paths, restricted mode), and
# the same bytes every time.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1

# csv_ok FILE ROWS COLS: a header and ROWS data rows of COLS fields each.
csv_ok() {
	awk -F, -v rows="$2" -v cols="$3" '
	    NR == 1 { if (NF != cols) exit 1; next }
	    NF != cols { exit 1 }
	    { for (i = 1; i <= NF; i++)
		if ($i != "" && $i !~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/) exit 1 }
	    END { if (NR - 1 != rows) exit 1 }' "$1"
}

run -c 'export csv x.csv'
check "nothing computed yet: refused" sh -c '[ "$1" -ne 0 ]' sh "$rc"
check "nothing computed yet: says what to run" has_err "run step, sweep, test, freq or drive first"
check "nothing computed yet: no file" [ ! -e x.csv ]

run -c 'step r --vs zs; export csv step.csv'
check "export csv after step: exit 0" [ "$rc" -eq 0 ]
check "export csv: says where it wrote" has "to step.csv"
check "step csv: 2501 rows of 3 numbers" csv_ok step.csv 2501 3
check "step csv: units header" \
    sh -c 'head -1 step.csv | grep -qx "t \[s\],r \[deg/s\],r.zs \[deg/s\]"'

run -c 'sweep u 10 40 7 --vs honda; export csv sweep.csv'
check "sweep csv: 7 rows of 25 columns" csv_ok sweep.csv 7 25
check "sweep csv: header names k and t*" \
    sh -c 'head -1 sweep.csv | grep -q "^u \[m/s\],k \[-\],t\* \[s\],t90_r \[s\]"'
run -c 'law const 0.95; sweep u 10 40 4 --no-plot; export csv none.csv'
check "sweep csv: a value that does not exist is an empty field" \
    sh -c 'sed -n 2p none.csv | cut -d, -f3 | grep -qx ""'

run -c 'law zs; test constant-speed 25; export csv test.csv'
check "test csv: 11 rows of 7 columns" csv_ok test.csv 11 7
run -c 'law zs; freq 0.1 10 9 --vs front; export csv freq.csv'
check "freq csv: 9 rows of 13 columns" csv_ok freq.csv 9 13

# gnuplot: a hostile title and file name.
evil='x`touch pwned1`y'"'"'z"q\`touch pwned2`@GPVAL_PWD'
gpname="a\`touch pwned3\`'b\"c.gp"
printf 'law zs\nstep all --vs front --title %s\nexport gnuplot %s\n' \
    "$(printf '%s' "$evil" | sed "s/'/'\"'\"'/g; s/^/'/; s/\$/'/")" \
    "$(printf '%s' "$gpname" | sed "s/'/'\"'\"'/g; s/^/'/; s/\$/'/")" \
    >cmds
"$STEERLAB" -f cmds >"$T/out" 2>"$T/err"
rc=$?
check "export gnuplot with a hostile title and name: exit 0" [ "$rc" -eq 0 ]
check "export gnuplot: the file has the name given" [ -f "$gpname" ]
cp "$gpname" evil.gp 2>/dev/null
# Outside double-quoted strings no quote, backquote, @ or control byte,
# and no backquote at all: gnuplot would run it even inside the quotes.
check "gnuplot script: user text only inside double quotes" awk '
    /^#/ { next }
    /^\$steerlab << EOD$/ { data = 1; next }
    data { if ($0 == "EOD") data = 0; else if ($0 !~ /^[-0-9.eNa ]+$/) exit 1; next }
    /`/ { exit 1 }
    { s = $0; gsub(/"([^"\\]|\\.)*"/, "", s)
      if (s ~ /[`"'"'"'@]/) exit 1 }' evil.gp
check "gnuplot script: the title is kept, backquotes as \\140" \
    grep -qF '"x\140touch pwned1\140y'"'"'z\"q' evil.gp
check "gnuplot script: the file name is not in it" sh -c '! grep -q pwned3 evil.gp'
check "gnuplot script: three plots" [ "$(grep -c '^plot ' evil.gp)" -eq 3 ]
if command -v gnuplot >/dev/null 2>&1; then
	gnuplot -e 'set terminal dumb' evil.gp >gp.out 2>gp.err
	check "gnuplot runs the script" [ $? -eq 0 ]
	check "gnuplot ran nothing from the title" \
	    sh -c '[ ! -e pwned1 ] && [ ! -e pwned2 ] && [ ! -e pwned3 ]'
	check "gnuplot drew the title as text" grep -qF 'touch pwned1' gp.out
else
	check "no file was created by the export" \
	    sh -c '[ ! -e pwned1 ] && [ ! -e pwned2 ] && [ ! -e pwned3 ]'
	diag "gnuplot not installed: the script was checked statically only"
fi
run -c "law speed-table 10:0.1 40:0.5; freq; export gnuplot bode.gp"
check "freq gnuplot: log x axis" grep -q '^set logscale x' bode.gp
check "freq gnuplot: the table law in a quoted title" \
    grep -qF 'title "r/df speed-table 10:0.1 40:0.5"' bode.gp

# A title that begins with a quote or holds two: gnuplot 5.4 misreads
# them doubled inside single quotes, so they go in double quotes as typed.
run -c "step --title \"'it''s' said\"; export gnuplot quote.gp"
check "gnuplot script: a title of quotes is written as typed" \
    grep -qF "set title \"'it''s' said\" noenhanced" quote.gp
if command -v gnuplot >/dev/null 2>&1; then
	gnuplot -e 'set terminal dumb' quote.gp >gp.out 2>gp.err
	check "gnuplot loads a title of quotes" [ $? -eq 0 ]
	check "gnuplot draws the quotes as typed" grep -qF "'it''s' said" gp.out
fi

# octave: the model of (7) with the current parameters and law.
run -c 'law zs; set u 30; step r; export octave zs.m'
check "export octave: exit 0" [ "$rc" -eq 0 ]
check "octave: Table 1 mass" grep -q '^M = 1360; ' zs.m
check "octave: the speed" grep -q '^u = 30; ' zs.m
check "octave: the law ratio at 30 m/s" \
    sh -c 'k=$(sed -n "s/^klaw = \[\([^]]*\)\]'"'"';.*/\1/p" zs.m)
	awk -v k="$k" "BEGIN { M = 1360; a = 1.113; b = 1.427; L = a + b; u = 30
	    z = (-b + M * a * u * u / (76470 * L)) / (a + M * b * u * u / (61170 * L))
	    exit !(k - z < 1e-9 && z - k < 1e-9) }"'
check "octave: builds ss and calls step" \
    sh -c 'grep -q "sysf = ss(A, B(:, 1), C, D(:, 1))" zs.m &&
	grep -q "step(sysf, t)" zs.m'
check "octave: the steady state by dcgain" grep -q 'dcgain(sysf)' zs.m
check "octave: compares with steerlab's r" \
    sh -c 'grep -q "^steerlab_r(:, 1) = " zs.m &&
	grep -q "abs(steerlab_r - r)" zs.m'
# Where GNU Octave and its control package are installed, run the scripts:
# step() on the model it builds must agree with steerlab's own numbers.
if command -v octave >/dev/null 2>&1 &&
    octave --no-gui -q --eval 'pkg load control' >/dev/null 2>&1; then
	octcheck() {
		run -c "law $1; set u 30; step all; export octave oct.m"
		octave --no-gui -q --eval "steerlab_noplot = 1; run('oct.m')" \
		    >oct.out 2>&1
		res=$(awk '/^largest difference in/ { n++; if (!($5 < 1e-6)) print }
		    END { if (n != 3) print "found", n + 0, "differences" }' oct.out)
		if [ -z "$res" ]; then
			ok 0 "octave step() agrees with steerlab, law $1"
		else
			ok 1 "octave step() agrees with steerlab, law $1"
			diag "$res" "$(cat oct.out)"
		fi
	}
	octcheck zs
	octcheck honda
	octcheck 'const 0.3 delay 0.0437 lag 0.1 feedback 0.02'
else
	diag "octave with the control package not installed: scripts not run"
fi

# Refusals: a directory, a missing directory, restricted mode, a bad format.
mkdir -p adir
run -c "step r; export csv adir"
check "a directory as export path: refused" sh -c '[ "$1" -ne 0 ]' sh "$rc"
check "a directory as export path: message" has_err "export: "
run -c "step r; export csv $T/no/such/dir/x.csv"
check "an unwritable path: refused with a message" \
    sh -c '[ "$1" -ne 0 ] && [ -n "$2" ]' sh "$rc" "$err"
run --restricted -c 'step r; export csv r.csv'
check "restricted mode: refused" sh -c '[ "$1" -ne 0 ]' sh "$rc"
check "restricted mode: says so" has_err "restricted mode"
check "restricted mode: no file" [ ! -e r.csv ]
STEERLAB_RESTRICTED=1 run -c 'step r; export gnuplot r.gp'
check "STEERLAB_RESTRICTED: refused" has_err "restricted mode"
unset STEERLAB_RESTRICTED
run -c 'step r; export pdf r.pdf'
check "unknown format: refused" has_err "unknown format 'pdf'"
run -c 'export csv'
check "missing file name: usage" has_err "usage"

# An existing file is replaced whole; same bytes every time.
printf 'old\n' >same.csv
"$STEERLAB" -c 'law honda; sweep df 1 20 20; export csv same.csv' >/dev/null 2>&1
cp same.csv same1.csv
"$STEERLAB" -c 'law honda; sweep df 1 20 20; export csv same.csv' >/dev/null 2>&1
check "export replaces an existing file" sh -c '! grep -q "^old" same.csv'
check "deterministic export" cmp -s same.csv same1.csv

tap_done
