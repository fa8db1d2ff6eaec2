#!/bin/sh
# layers.sh -- the call graph between source files, read with nm from the
# objects, follows the layers below: a file calls only files of its own
# layer or of a lower one, and no files call each other in a loop.
#
# The table: one line per layer, lowest first; a layer's number, then the
# source files (without .c) it holds.  A file not named here is reported,
# so a new file must be given a layer.  To check another folder, add its
# layers and its folder to DIRS.  The full screen (tui/screen) is layered
# from its core (marks, status, pop-ups) up through the ':' line, the
# views and lesson playback to the key table and the loop: a view never
# calls the loop, which calls it.

. "${srcdir:-$(dirname "$0")/..}/tests/lib.sh"

DIRS="model tui/screen"
LAYERS='
0 model/veh model/num model/preset
1 model/sys
2 model/law
3 model/resp model/freq model/vtest model/drive
4 model/mdl
10 tui/screen/core
11 tui/screen/cmdline
12 tui/screen/view-panel tui/screen/view-plot
13 tui/screen/view-readout tui/screen/view-bode tui/screen/view-narr tui/screen/view-car
14 tui/screen/play
15 tui/screen/keys
16 tui/screen/screen
'

if ! command -v nm >/dev/null 2>&1; then
	echo "1..0 # SKIP nm is not installed"
	exit 0
fi

# The objects, named by their source file: automake names an object of a
# program with per-program flags PROG-NAME.o, so the prefix is dropped.
objs="$T/objs"
: >"$objs"
for d in $DIRS; do
	for o in "$d"/*.o; do
		[ -f "$o" ] || continue
		b=$(basename "$o" .o)
		b=${b#*-}
		[ -f "$srcdir/$d/$b.c" ] || b=$(basename "$o" .o)
		echo "$d/$b $o" >>"$objs"
	done
done
if [ ! -s "$objs" ]; then
	echo "1..0 # SKIP no objects in $DIRS: build first"
	exit 0
fi

# defs: "FILE SYMBOL" for every external symbol a file defines; uses:
# "FILE SYMBOL" for every one it calls or reads from elsewhere.
while read -r name o; do
	nm -P "$o" | awk -v f="$name" '
	    $2 ~ /^[TDRBCGS]$/ { print "def", f, $1 }
	    $2 == "U" { print "use", f, $1 }'
done <"$objs" >"$T/syms"
awk '$1 == "def" { print $2, $3 }' "$T/syms" >"$T/defs"
awk '$1 == "use" { print $2, $3 }' "$T/syms" >"$T/uses"

# edges: "CALLER CALLEE" between two different files of the set.
awk 'NR == FNR { def[$2] = $1; next }
    ($2 in def) && def[$2] != $1 { print $1, def[$2] }' \
    "$T/defs" "$T/uses" | sort -u >"$T/edges"

# 0. The graph was read: the files do call one another.
[ -s "$T/edges" ]
ok $? "nm shows calls between the files ($(wc -l <"$T/edges") pairs)"

# 1. Every file has a layer.
printf '%s\n' "$LAYERS" | awk 'NF { for (i = 2; i <= NF; i++) print $i, $1 }' \
    >"$T/layer"
missing=$(awk 'NR == FNR { l[$1] = 1; next } !($1 in l) { print $1 }' \
    "$T/layer" "$objs")
[ -z "$missing" ]
ok $? "every file has a layer"
[ -z "$missing" ] || diag "no layer for:" $missing

# 2. No call goes up.
up=$(awk 'NR == FNR { l[$1] = $2; next }
    ($1 in l) && ($2 in l) && l[$2] + 0 > l[$1] + 0 {
	printf "%s (layer %s) calls %s (layer %s)\n", $1, l[$1], $2, l[$2] }' \
    "$T/layer" "$T/edges") || up="awk failed"
[ -z "$up" ]
ok $? "no file calls a file of a higher layer"
[ -n "$up" ] && diag "$up"

# 3. No loop: take away every file that calls no file left, or that no
# file left calls, until none goes; what remains lies on a loop.
loop=$(awk '{ from[NR] = $1; to[NR] = $2; out[$1]++; inc[$2]++ }
    END {
	do {
		gone = 0
		for (i = 1; i <= NR; i++) {
			if (from[i] == "" || (out[to[i]] && inc[from[i]]))
				continue
			out[from[i]]--
			inc[to[i]]--
			from[i] = ""
			gone = 1
		}
	} while (gone)
	for (i = 1; i <= NR; i++)
		if (from[i] != "")
			print from[i], "->", to[i]
    }' "$T/edges") || loop="awk failed"
[ -z "$loop" ]
ok $? "no files call each other in a loop"
[ -n "$loop" ] && diag "calls on a loop:" "$loop"

tap_done
