#!/bin/sh
# lesson-coverage.sh -- every numbered equation of the paper, (1) to (42),
# is checked by some expect: line of a lesson, and Table 1 and Figures 1
# and 5 to 9 are each drawn by some lesson (a figure: or table: line
# followed, in the same step, by a command that prints or plots).
# lessons.sh proves that those expectations hold.

. "$srcdir/tests/lib.sh"

# equations DIR: the equation numbers tagged on expect: lines, one a line.
equations() {
	cat "$1"/*.lesson |
	    sed -n 's/^expect[[:space:]]*\(([^:]*\)[[:space:]]*:.*/\1/p' |
	    tr -s ' ()' '\n\n\n' | sed -n 's/^\([0-9][0-9]*\)[ab]\{0,1\}$/\1/p' |
	    sort -un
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
