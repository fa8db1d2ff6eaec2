#!/bin/sh
# layers.sh -- the call graph between source files, read with nm from the
# objects, follows the layers below: a file of the table calls only files
# of its own layer or of a lower one, and lies on no loop of calls, even
# one through files the table does not name.  No source file is over 1200
# lines.  No file exports a symbol that no other file uses (it would be
# static, or gone).
#
# The table: one line per layer, lowest first; a layer's number, then the
# source files (without .c) it holds.  Every file of a folder in LAYERED
# must be given a layer, so a new file there is reported until it has
# one; in the other folders of DIRS only the files named are held to the
# rules (the commands and the lesson interpreter call each other through
# the command table, which is by design).  To check more, name the files
# here, or add their folder to DIRS and LAYERED.
#
# model: veh <- sys <- law <- resp/freq/vtest/drive/locus <- mdl.
# tui: progress.c is below everything that plays lessons, so it never
# calls back into the player (which marks progress).  The full screen
# (tui/screen) is layered from its core (marks, status, pop-ups) up
# through the ':' line, the views and lesson playback to the key table
# and the loop: a view never calls the loop, which calls it.
#
# The folders of tui are groups, in GROUPS lowest first: no file of a
# group calls a file of a higher one.  tui/lab keeps the student's
# record (progress, transcripts) and what is made of it (reports,
# hand-ins, the class view), and works without the lesson player: the
# class view reads hand-ins where no lesson is installed.  tui/lesson,
# the player, writes that record and is played by tui/screen, which
# neither of them calls.  The files directly in tui (the commands, the
# table, the helpers) call and are called by all three, through the
# command table, and belong to no group.

. "${srcdir:-$(dirname "$0")/..}/tests/lib.sh"

DIRS="model tui tui/screen tui/lesson tui/lab"
LAYERED="model tui/screen"
GROUPS='
1 tui/lab
2 tui/lesson
3 tui/screen
'
LAYERS='
0 model/veh model/num model/preset model/ode
1 model/sys
2 model/law
3 model/resp model/freq model/vtest model/drive model/locus model/course model/tyre
4 model/mdl model/nldrive model/driver model/nlstep
5 tui/lab/progress
10 tui/screen/core
11 tui/screen/cmdline
12 tui/screen/view-panel tui/screen/view-plot
13 tui/screen/view-readout tui/screen/view-bode tui/screen/view-narr
13 tui/screen/view-car tui/screen/view-locus tui/screen/view-course tui/screen/view-handling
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
# A source built into two programs (tui/plot.c is in test_plot too) is
# read once.
for d in $DIRS; do
	for o in "$d"/*.o; do
		[ -f "$o" ] || continue
		o0=${o##*/}
		o0=${o0%.o}
		b=${o0#*-}
		[ -f "$srcdir/$d/$b.c" ] || b=$o0
		echo "$d/$b $o"
	done
done | awk '!seen[$1]++' >"$T/objs"
if [ ! -s "$T/objs" ]; then
	echo "1..0 # SKIP no objects in $DIRS: build first"
	exit 0
fi

# defs: "FILE SYMBOL" for every external symbol a file defines; uses:
# "FILE SYMBOL" for every one it calls or reads from elsewhere.
while read -r name o; do
	nm -P "$o" | awk -v f="$name" '
	    $2 ~ /^[TDRBCGS]$/ { print "def", f, $1 }
	    $2 == "U" { print "use", f, $1 }'
done <"$T/objs" >"$T/syms"
awk '$1 == "def" { print $2, $3 }' "$T/syms" >"$T/defs"
awk '$1 == "use" { print $2, $3 }' "$T/syms" >"$T/uses"

# edges: "CALLER CALLEE" between two different files of the set.
awk 'NR == FNR { def[$2] = $1; next }
    ($2 in def) && def[$2] != $1 { print $1, def[$2] }' \
    "$T/defs" "$T/uses" | sort -u >"$T/edges"

# layer: "FILE LAYER" for each file of the table.
printf '%s\n' "$LAYERS" | awk 'NF { for (i = 2; i <= NF; i++) print $i, $1 }' \
    >"$T/layer"

# up EDGES: the calls of EDGES from a file of the table to one of a
# higher layer.
up() {
	awk 'NR == FNR { l[$1] = $2; next }
	    ($1 in l) && ($2 in l) && l[$2] + 0 > l[$1] + 0 {
		printf "%s (layer %s) calls %s (layer %s)\n",
		    $1, l[$1], $2, l[$2] }' "$T/layer" "$1" || echo "awk failed"
}

# loops EDGES: each file of the table that EDGES put on a loop, with the
# files of its loop (those it reaches that reach it back).
loops() {
	awk 'NR == FNR { l[$1] = 1; next }
	    { r[$1, $2] = 1; n[$1] = n[$2] = 1 }
	    END {
		for (k in n)
			for (i in n) {
				if (!((i, k) in r))
					continue
				for (j in n)
					if ((k, j) in r)
						r[i, j] = 1
			}
		for (f in l) {
			if (!((f, f) in r))
				continue
			s = f ":"
			for (g in n)
				if (g != f && (f, g) in r && (g, f) in r)
					s = s " " g
			print s
		}
	    }' "$T/layer" "$1" | sort || echo "awk failed"
}

# group: "FILE GROUP" for each file of a folder of GROUPS.
printf '%s\n' "$GROUPS" | awk 'NR == FNR { if (NF) g[$2] = $1; next }
    { d = $1; sub("/[^/]*$", "", d); if (d in g) print $1, g[d] }' \
    - "$T/objs" >"$T/group"

# across EDGES: the calls of EDGES from a file of a group to a file of a
# higher group.
across() {
	awk 'NR == FNR { g[$1] = $2; next }
	    ($1 in g) && ($2 in g) && g[$2] + 0 > g[$1] + 0 {
		d1 = $1; sub("/[^/]*$", "", d1); d2 = $2; sub("/[^/]*$", "", d2)
		printf "%s (%s) calls %s (%s)\n", $1, d1, $2, d2 }' \
	    "$T/group" "$1" || echo "awk failed"
}

# 0. The graph was read: the files do call one another.
[ -s "$T/edges" ]
ok $? "nm shows calls between the files ($(wc -l <"$T/edges") pairs)"

# 1. Every file of LAYERED has a layer, and every file of the table is
# there (a file renamed would otherwise leave its rules behind).
missing=$(for d in $LAYERED; do
	awk -v d="$d" 'NR == FNR { l[$1] = 1; next }
	    index($1, d "/") == 1 && index(substr($1, length(d) + 2), "/") == 0 &&
	    !($1 in l) { print $1 }' "$T/layer" "$T/objs"
done)
[ -z "$missing" ]
ok $? "every file of $LAYERED has a layer"
[ -z "$missing" ] || diag "no layer for:" $missing
stale=$(awk 'NR == FNR { o[$1] = 1; next } !($1 in o) { print $1 }' \
    "$T/objs" "$T/layer")
[ -z "$stale" ]
ok $? "every file of the table was built"
[ -z "$stale" ] || diag "no object for:" $stale

ungrouped=$(for d in "$srcdir"/tui/*/; do
	d=${d%/}
	d=tui/${d##*/}
	printf '%s\n' "$GROUPS" | awk -v d="$d" '$2 == d { f = 1 } END { exit !f }' &&
	    case " $DIRS " in *" $d "*) true ;; *) false ;; esac || echo "$d"
done)
[ -z "$ungrouped" ]
ok $? "every folder of tui is read and has a group"
[ -z "$ungrouped" ] || diag "not in DIRS and GROUPS:" $ungrouped

# 2. No call goes up.
bad=$(up "$T/edges")
[ -z "$bad" ]
ok $? "no file calls a file of a higher layer"
[ -z "$bad" ] || diag "$bad"

# 3. No file of the table lies on a loop.
bad=$(loops "$T/edges")
[ -z "$bad" ]
ok $? "no file of the table lies on a loop of calls"
[ -z "$bad" ] || diag "on a loop:" "$bad"

# 3a. No call goes from a group up to a higher one.
bad=$(across "$T/edges")
[ -z "$bad" ]
ok $? "no file of $(printf '%s' "$GROUPS" | awk 'NF { printf "%s%s", s, $2; s = " < " }') calls up a group"
[ -z "$bad" ] || diag "$bad"

# 4. No source file is so long that it should be split along its seams.
long=$(for d in $DIRS tests fuzz bench; do
	for f in "$srcdir/$d"/*.c "$srcdir/$d"/*.h; do
		[ -f "$f" ] && wc -l "$f"
	done
done | awk '$1 > 1200 { print $2, $1, "lines" }')
[ -z "$long" ]
ok $? "no source file of $DIRS tests fuzz bench is over 1200 lines"
[ -z "$long" ] || diag "$long"

# unused DEFS USES: each symbol of DEFS that no other file of USES uses,
# with its file, leaving out main, the hooks a runtime calls (__lsan_*,
# in a sanitizer build) and what the harnesses of fuzz/ and bench/ call
# (their programs are built only on request).
unused() {
	awk 'NR == FNR { def[$2] = $1; next }
	    ($2 in def) && def[$2] != $1 { used[$2] = 1 }
	    END { for (s in def) if (!(s in used) && s != "main" &&
		s !~ /^__/)
		print s, def[s] }' "$1" "$2" | sort | while read -r sym f; do
		cat "$srcdir"/fuzz/*.c "$srcdir"/bench/*.c 2>/dev/null |
		    grep -qw -- "$sym" || echo "$f exports $sym"
	done
}

# 5. Every exported symbol is used by another file or by a test program.
# The test programs count, so their objects must be there: run alone
# after a plain make, this builds them, and says so if it cannot.
missing=
for c in "$srcdir"/tests/*.c; do
	o=tests/${c##*/}
	o=${o%.c}.o
	[ -f "$o" ] || missing="$missing $o"
done
if [ -n "$missing" ] && [ -f Makefile ]; then
	# shellcheck disable=SC2086
	${MAKE:-make} $missing >/dev/null 2>&1
fi
unbuilt=
for o in $missing; do
	[ -f "$o" ] || unbuilt="$unbuilt $o"
done
if [ -n "$unbuilt" ]; then
	cp "$T/uses" "$T/alluses"	# for the planted check below
	TAP_N=$((TAP_N + 1))
	echo "ok $TAP_N - every exported symbol is used # SKIP not built:$unbuilt (make check builds them)"
else
	for o in tests/*.o; do
		[ -f "$o" ] && nm -P "$o" |
		    awk -v f="${o%.o}" '$2 == "U" { print f, $1 }'
	done >"$T/testuses"
	cat "$T/uses" "$T/testuses" >"$T/alluses"
	bad=$(unused "$T/defs" "$T/alluses")
	[ -z "$bad" ]
	ok $? "every symbol a file of $DIRS exports is used by another file"
	[ -z "$bad" ] || diag "$bad"
fi

# 6. The checks see a violation: progress.c calling the lesson player,
# and a view calling the screen's loop, planted in the real graph.
{
	cat "$T/edges"
	echo "tui/lab/progress tui/lesson/lesson-player"
	echo "tui/screen/view-plot tui/screen/screen"
} >"$T/planted"
bad=$(up "$T/planted")
case $bad in
*"tui/screen/view-plot (layer 12) calls tui/screen/screen (layer 16)"*) r=0 ;;
*) r=1 ;;
esac
ok $r "a view calling screen.c is a call up"
[ $r -eq 0 ] || diag "$bad"
bad=$(loops "$T/planted")
case $bad in
*"tui/lab/progress:"*"tui/lesson/lesson-player"*) r=0 ;;
*) r=1 ;;
esac
ok $r "progress.c calling the lesson player is a loop"
[ $r -eq 0 ] || diag "$bad"
{
	cat "$T/edges"
	echo "tui/lab/class tui/lesson/lesson"
	echo "tui/lesson/lesson-play tui/screen/play"
	echo "tui/lab/report tui/screen/view-narr"
} >"$T/planted"
bad=$(across "$T/planted")
n=0
for want in "tui/lab/class (tui/lab) calls tui/lesson/lesson (tui/lesson)" \
    "tui/lesson/lesson-play (tui/lesson) calls tui/screen/play (tui/screen)" \
    "tui/lab/report (tui/lab) calls tui/screen/view-narr (tui/screen)"; do
	case $bad in
	*"$want"*) n=$((n + 1)) ;;
	esac
done
[ $n -eq 3 ]
ok $? "the lab calling the player or the screen, or the player the screen, is a call up a group ($n of 3)"
[ $n -eq 3 ] || diag "$bad"
{
	cat "$T/defs"
	echo "tui/units units_planted_unused"
} >"$T/planted"
case $(unused "$T/planted" "$T/alluses") in
*"tui/units exports units_planted_unused"*) r=0 ;;
*) r=1 ;;
esac
ok $r "a symbol exported and used nowhere else is reported"

tap_done
