#!/bin/sh
# lesson-coverage.sh -- every numbered equation of the paper, (1) to (42),
# is covered by an expect: of a lesson that --check evaluates, that holds,
# and that compares a number measured on the simulation (a response, a
# test's slope, a readout of the car once the student has changed it in a
# task) with an independent expression; and Table 1 and Figures 1 and 5
# to 9 are each drawn by some lesson (a figure: or table: line followed,
# in the same step, by a command that prints or plots).

. "$srcdir/tests/lib.sh"

# equations DIR: the equations the lessons in DIR compare with the
# simulation, as --check says, one a line.
equations() {
	for f in "$1"/*.lesson; do
		"$STEERLAB" --lesson-dir "$1" --lesson "$(basename "$f" .lesson)" \
		    --check 2>/dev/null </dev/null |
		    sed -n 's/^Compared with the simulation: //p'
	done | tr -s ' ()' '\n\n\n' | sed -n '/^[0-9][0-9]*$/p' | sort -un
}

# drawn DIR: the figures and tables drawn, as "Figure 8a", "Table 1".
drawn() {
	for f in "$1"/*.lesson; do
		awk '
		/^(figure|table) [^ :]+:/ {
			split($0, w, /[ :]/)
			pending = (w[1] == "figure" ? "Figure " : "Table ") w[2]
			next
		}
		/^---/ || /^==/ { pending = "" }
		/^>/ && pending != "" {
			cmd = $0; sub(/^>[ \t]*/, "", cmd); split(cmd, c, /[ \t]/)
			if (c[1] ~ /^(step|sweep|test|show|freq)$/) {
				print pending; pending = ""
			}
		}' "$f"
	done | sort -u
}

# missing DIR: what the lessons in DIR leave uncovered, one a line.
missing() {
	eqs=$(equations "$1")
	i=1
	while [ $i -le 42 ]; do
		printf '%s\n' "$eqs" | grep -qx "$i" || echo "equation ($i)"
		i=$((i + 1))
	done
	figs=$(drawn "$1")
	for f in "Table 1" "Figure 1" "Figure 5" "Figure 6" "Figure 7" \
	    "Figure 8a" "Figure 8b" "Figure 9"; do
		printf '%s\n' "$figs" | grep -qx "$f" || echo "$f"
	done
}

m=$(missing "$LESSONDIR")
[ -z "$m" ]
ok $? "every equation (1)-(42), Table 1 and Figures 1, 5-9 are covered"
[ -z "$m" ] || diag "not covered:" "$m"

# The check can fail: drop the tags of (35) and the drawing of Figure 9.
mkdir -p "$T/less"
for f in "$LESSONDIR"/*.lesson; do
	sed -e 's/^expect (35)/expect/' -e 's/^figure 9:.*//' "$f" \
	    >"$T/less/$(basename "$f")"
done
m=$(missing "$T/less")
printf '%s\n' "$m" | grep -qx "equation (35)" &&
    printf '%s\n' "$m" | grep -qx "Figure 9" &&
    [ "$(printf '%s\n' "$m" | wc -l)" -eq 2 ]
ok $? "a lesson set without (35) and Figure 9 is reported as such"

# Only a comparison of a measurement with an independent expression
# counts: not constants, not a readout against itself, not one that fails.
mkdir -p "$T/weak"
cat >"$T/weak/w.lesson" <<'LESSON'
title: checks that cover nothing, and one that covers (8)
> preset table1
expect (1): 1 < 2
expect (2): K == K within 1%
expect (3): r_ss == u/R within 1e-6%
expect (4): r_at(60) == 2*r_ss within 1%
let: r60 = r_at(60)
expect (8): r60 == r_ss within 1e-6%
LESSON
[ "$(equations "$T/weak" | tr '\n' ' ')" = "8 " ]
ok $? "constants, a readout against itself and a failed check cover nothing"

# A readout counts as measured only once the student has changed the car
# in a task with only:, in any earlier step; before it, or after a task
# that says nothing of what the student changes, it covers nothing.
mkdir -p "$T/changed"
cat >"$T/changed/a.lesson" <<'LESSON'
title: a readout before and long after the student's change
> preset table1
expect (11): K == M*g*(b/Caf - a/Car)/(a + b) within 1e-6%
task: Make the car heavier.
until: M == 1500 within 1
only: M
solution: set M 1500
---
> show M
---
expect (12): K == M*g*(b/Caf - a/Car)/(a + b) within 1e-6%
LESSON
cat >"$T/changed/b.lesson" <<'LESSON'
title: a readout after a task without only:
> preset table1
task: Drive faster.
until: u == 30 within 0.1
solution: set u 30
---
expect (13): K == M*g*(b/Caf - a/Car)/(a + b) within 1e-6%
LESSON
[ "$(equations "$T/changed" | tr '\n' ' ')" = "12 " ]
ok $? "a readout covers only after a task with only:, in that step or any later"
[ "$(equations "$T/changed" | tr '\n' ' ')" = "12 " ] ||
    diag "covered: $(equations "$T/changed" | tr '\n' ' ')"

# A figure: line with no command that draws it does not count.
mkdir -p "$T/nodraw"
cat >"$T/nodraw/a.lesson" <<'LESSON'
title: a figure announced but not drawn
figure 7: Yaw-rate response
Some narration, but no command.
---
> step r
LESSON
drawn "$T/nodraw" | grep -q "Figure 7"
[ $? -ne 0 ]
ok $? "a figure must be drawn in the step that announces it"

tap_done
