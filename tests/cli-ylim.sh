#!/bin/sh
# cli-ylim.sh -- --ylim LO HI on the text plots: the y axis of each plot
# drawn spans the range given (in the plot's own unit) whatever the data,
# one --ylim a plot in the order drawn, drawings at equal scales take
# none, and bad ranges are refused with the rule.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1

# yticks: the y tick labels of the plots in the last output, in order.
yticks() {
	printf '%s\n' "$out" | sed -n 's/^ *\(-*[0-9][0-9.e+-]*\) ┤.*/\1/p'
}

# Without --ylim the step of r (steady 4.565 deg/s, peak 5.148) spans 0..6.
run -c 'step r --size 60x14'
check "step r: its own range tops at 6 (no --ylim)" \
    [ "$(yticks | head -n 1)" = 6 ]
run -c 'step r --ylim -10 20 --size 60x14'
check "step r --ylim -10 20: exit 0" [ "$rc" -eq 0 ]
check "step r --ylim -10 20: the axis tops at 20" \
    [ "$(yticks | head -n 1)" = 20 ]
check "step r --ylim -10 20: the axis ends at -10" \
    [ "$(yticks | tail -n 1)" = -10 ]
check "step r --ylim: the metrics are unchanged" \
    has "  front            4.565    0.2214     0.4758     5.148      12.77"
# A range below the curve: it leaves at the top, marked.
run -c 'step r --ylim 0 1 --size 60x14'
check "step r --ylim 0 1: the curve leaves the top, marked ^" \
    sh -c 'printf "%s\n" "$1" | grep -q "^1.0 ┤.*\^"' - "$out"

# Two plots, two units: one --ylim each, in the order drawn.
run -c 'freq --ylim -40 20 --ylim -200 50 --size 60x12'
check "freq: two --ylim, gain then phase: exit 0" [ "$rc" -eq 0 ]
t=$(yticks | tr '\n' ' ')
check "freq: gain from -40 to 20 dB, phase from -200 to 50 deg ($t)" \
    sh -c 'case "$1" in "20 0 -20 -40 "*"-200 ") exit 0;; esac; exit 1' - "$t"
run -c 'step all --ylim 0 10 --size 60x12'
t=$(yticks | tr '\n' ' ')
check "step all --ylim: only the first plot (r) is fixed ($t)" \
    sh -c 'case "$1" in "10 5 0 "*) exit 0;; esac; exit 1' - "$t"

# sweep, test, locus, handling and drive take it too.
run -c 'sweep u 10 40 7 --plot rgain --ylim -5 5 --size 60x12'
check "sweep --ylim: the axis spans -5 to 5" \
    sh -c '[ "$(printf "%s\n" "$1" | head -n 1)" = 5 ] &&
    [ "$(printf "%s\n" "$1" | tail -n 1)" = -5 ]' - "$(yticks)"
run -c 'locus --ylim -10 10 --size 60x14'
check "locus --ylim -10 10: Im spans -10 to 10" \
    sh -c '[ "$(printf "%s\n" "$1" | head -n 1)" = 10 ] &&
    [ "$(printf "%s\n" "$1" | tail -n 1)" = -10 ]' - "$(yticks)"
run -c 'handling --ylim 0 30 --size 60x12'
check "handling --ylim 0 30: the axis tops at 30" \
    [ "$(yticks | head -n 1)" = 30 ]
run -c 'drive step --plot path,r --ylim 0 30 --size 60x12'
check "drive --plot path,r --ylim: the path takes none, r tops at 30" \
    [ "$(yticks | tail -n 4 | head -n 1)" = 30 ]
run -c 'test constant-speed 25 --ylim 0 50 --size 60x12'
check "test --ylim: exit 0 ($err)" [ "$rc" -eq 0 ]

# Bad ranges: the rule, the state unchanged.
bad 'step r --ylim 5 2' "--ylim: LO must be below HI (got 5 and 2)"
bad 'step r --ylim 3 3' "--ylim: LO must be below HI (got 3 and 3)"
bad 'step r --ylim 0 nan' "--ylim HI: bad number 'nan'"
bad 'step r --ylim inf 1' "--ylim LO: bad number 'inf'"
bad 'step r --ylim 0 1x' "--ylim HI: bad number '1x'"
bad 'step r --ylim 0' "--ylim needs two numbers, LO and HI, in the unit of the plot's y axis"
bad 'step r --ylim 0 1 --ylim 0 2' \
    "--ylim: given 2 times, but step drew 1 plot that takes one"
bad 'drive step --plot path --ylim 0 1' \
    "drawings at equal scales take none"
bad 'car --ylim 0 1' "--ylim: the car is drawn at equal scales"
bad 'locus --ylim 0 1 --ylim 0 2' "--ylim: locus draws one plot; give it once"
bad 'law --ylim 0 1' "law"
run -c 'step r --ylim 5 2' -c 'show u'
check "a refused --ylim leaves the state as it was" has "u = 25 m/s"

# The kept dataset is the data, not the range: export is unchanged.
run -c 'step r --ylim 0 1 --no-plot' -c 'export csv a.csv'
run -c 'step r --no-plot' -c 'export csv b.csv'
check "--ylim does not change the exported numbers" cmp -s a.csv b.csv

tap_done
