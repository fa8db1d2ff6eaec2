#!/bin/sh
# report.sh -- report FILE: a self-contained Markdown lab report whose
# parameters and readouts read exactly as show prints them for the same
# state (K = 2.64 deg/g for Table 1), each readout with its equation in
# the paper, the step-response plots as ASCII in fenced blocks, the law
# and its table, and the lesson progress; written atomically, privately,
# never through a link, and refused in restricted mode.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1

# cell FILE NAME: the Value cell of the table row for `NAME`.
cell() {
	awk -F ' [|] ' -v n="\`$2\`" '$2 == n { sub(/ [|]$/, "", $3);
	    print $3; exit }' "$1"
}

# agrees FILE: every "NAME = VALUE" line of $out (a show) is the Value of
# the row for NAME in FILE; the number of rows compared in $nrows.
agrees() {
	nrows=0
	printf '%s\n' "$out" >"$T/show"
	while IFS= read -r line; do
		name=${line%% = *}
		value=${line#* = }
		case $name in law|preset) continue ;; esac
		got=$(cell "$1" "$name")
		if [ "$got" != "$value" ]; then
			diag "$name: show says '$value', the report '$got'"
			return 1
		fi
		nrows=$((nrows + 1))
	done <"$T/show"
	[ "$nrows" -gt 0 ]
}

# Table 1, the paper's state.
run -c 'preset table1; report table1.md'
check "report: written, and says so" has 'report written to "table1.md"'
check "report: the file is mode 0600" \
    [ "$(stat -c %a table1.md 2>/dev/null)" = 600 ]
run -c 'preset table1; show'
agrees table1.md
ok $? "table1: every parameter and readout reads as show prints it ($nrows rows)"
nshow=$(printf '%s\n' "$out" | grep -cv '^\(law\|preset\) = ')
nrep=$(grep -c '^| .* | `[^`]*` | ' table1.md)
[ "$nshow" -eq "$nrep" ]
ok $? "table1: the report has a row for each of the $nshow names show prints"
[ "$(cell table1.md K)" = "2.640 deg/g" ]
ok $? "table1: K = 2.64 deg/g, as in the paper"

# K from (11) with the numbers of Table 1, computed here.
K=$(awk 'BEGIN { M = 1360; a = 1.113; b = 1.427; Caf = 61170; Car = 76470;
    g = 9.81; L = a + b; Wf = M * g * b / L; Wr = M * g * a / L;
    printf "%.3f", (Wf / Caf - Wr / Car) * 180 / atan2(0, -1) }')
[ "$(cell table1.md K)" = "$K deg/g" ]
ok $? "table1: K agrees with (11) computed from Table 1 ($K deg/g)"

# Every readout carries its equation: the ones the readout table names.
for pair in 'K|(11)' 'Q|(42)' 't\*|(36)-(41)' 'u_char|(29), (33)' \
    'u_crit|(35)' 'r_ss|(8)' 'Ay_ss|(9)' 'R|(28)' 'k_L|(24)' \
    'Caf_eff|(6a)'; do
	name=${pair%%|*}
	eq=${pair#*|}
	grep -q "^| [^|]* | \`$name\` | [^|]* | $eq |\$" table1.md ||
	    { diag "no equation $eq for $name"; false; } || break
done
ok $? "each readout row names its equation in the paper"
n=$(grep -A 100 '^## Readouts' table1.md | grep -c '^| .* | `[^`]*` | [^|]* | [^|]* |$')
[ "$n" -ge 20 ]
ok $? "the readout table has an equation column in every row ($n rows)"

# The step-response plots: fenced, ASCII, with the three outputs.
awk '/^```text$/ { f = 1; n++; next } /^```$/ { f = 0; next } f' \
    table1.md >"$T/plots"
grep -q '^r \[deg/s\]' "$T/plots" && grep -q '^Ay \[g\]' "$T/plots" &&
    grep -q '^beta \[deg\]' "$T/plots" && grep -q '4.565' "$T/plots"
ok $? "the report holds the step-response plots of r, Ay and beta"
[ "$(grep -c '^```' table1.md)" -eq 2 ]
ok $? "the plots are in one closed fenced block"
! LC_ALL=C grep -q '[^ -~]' "$T/plots"
ok $? "the plots are plain ASCII"
"$STEERLAB" -c 'step all --ascii --size 72x14' </dev/null >"$T/step"
cmp -s "$T/step" "$T/plots"
ok $? "the plots are those of the step command for the same state"
[ "$(awk 'length > 80' "$T/plots" | wc -l)" -eq 0 ]
ok $? "the plots fit in 80 columns"
grep -q '^# Lab report' table1.md && grep -q '^## Parameters' table1.md &&
    grep -q '^## Steer law' table1.md && grep -q '^## Lesson progress' table1.md
ok $? "the report has its sections"
grep -q 'No lesson has been played yet' table1.md
ok $? "the report says when no lesson was played"

# An edited state, a law with a table: the report follows the state.
S='set M 1500 kg; set u 32; law speed-table 5:-0.3 20:0.1 40:0.3'
run -c "$S; report edited.md"
run -c "$S; show"
agrees edited.md
ok $? "an edited state: every readout reads as show prints it"
grep -q '^`law speed-table 5:-0.3 20:0.1 40:0.3`' edited.md &&
    grep -q '^| 20 | 0.1 |$' edited.md && grep -q '^| u \[m/s\] | k | k_L |$' edited.md
ok $? "the law and its table are in the report"
grep -q 'Vehicle: edited by hand' edited.md
ok $? "an edited vehicle is named as such"
run -c 'law honda; report honda.md'
grep -q '^| 12 | 0 | 0 |$' honda.md
ok $? "the Honda law's table is in the report"

# The report changes nothing: the last result stays the one to export.
run -c 'sweep u 10 40 4 --no-plot; report r.md; export csv a.csv'
run -c 'sweep u 10 40 4 --no-plot; export csv b.csv'
cmp -s a.csv b.csv
ok $? "report leaves the last result and the state as they were"

# Lesson progress is in the report.
mkdir -p "$T/lessons"
cat >"$T/lessons/tiny.lesson" <<'LESSON'
title: a tiny lesson
> preset table1
expect: K == Wf/Caf_eff - Wr/Car_eff within 1e-6%
---
expect: u == 25 within 0.01
LESSON
run --lesson-dir "$T/lessons" -c 'lesson tiny; report progress.md'
grep -qE '^\| tiny \| 1 of 2 \| 1 \| 0 \| 0 \| [01] s \| 1 done \(\+\) \|$' progress.md
ok $? "the report shows the lesson progress and its time"

# Atomic, private, not through links; refused in restricted mode.
echo precious >"$T/target"
ln -s "$T/target" link.md
run -c 'report link.md; show u'
[ "$rc" -eq 1 ] && has_err "symbolic link" && has "u = 25 m/s" &&
    [ "$(cat "$T/target")" = precious ] && [ -L link.md ]
ok $? "report refuses a symbolic link"
echo old >old.md
chmod 644 old.md
run -c 'report old.md'
[ "$(stat -c %a old.md)" = 600 ] && grep -q '^# Lab report' old.md
ok $? "report replaces a file atomically, mode 0600"
mkdir adir
run -c 'report adir'
[ "$rc" -eq 1 ] && has_err "directory"
ok $? "report refuses a directory"
run --restricted -c 'report rr.md; show u'
[ "$rc" -eq 1 ] && has_err "restricted mode" && has "u = 25 m/s" &&
    [ ! -e rr.md ]
ok $? "restricted mode refuses report"
run -c 'report'
[ "$rc" -eq 1 ] && has_err "usage: report FILE"
ok $? "report without a file says how to use it"

tap_done
