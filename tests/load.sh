#!/bin/sh
# load.sh -- many students at once: 50 concurrent headless sessions
# playing every lesson, and 50 concurrent -c sessions, all finish with
# the same output as one session alone, and that output is correct
# (every lesson passes its own checks; the -c numbers are Table 1's).

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1
N=50

# The lessons there are, by name.
"$STEERLAB" --list-lessons --lesson-dir "$LESSONDIR" </dev/null \
    >"$T/list" 2>"$T/list.err"
# The list gives each directory's lessons under "In DIR (ORIGIN):" and
# ends with the lessons' total time.
names=$(awk '/^In .*:$/ { lessons = 1; next } NF == 0 { lessons = 0 }
    lessons { print $1 }' "$T/list")

# One session alone, the reference: each lesson passes.
nlessons=0
for name in $names; do
	"$STEERLAB" --lesson-dir "$LESSONDIR" --lesson "$name" --check \
	    </dev/null >"$T/ref.$name" 2>&1
	ok $? "lesson $name passes alone"
	nlessons=$((nlessons + 1))
done
[ "$nlessons" -gt 0 ] || diag "no lessons listed:" "$(cat "$T/list.err")"

# session I: play every lesson in turn, into out.I.
session() {
	# Each a student of its own, as on a lab server: one student's
	# sessions wait for each other's progress lock (progress.sh).
	mkdir -p "$T/st.$1"
	for name in $names; do
		XDG_STATE_HOME=$T/st.$1 "$STEERLAB" --lesson-dir "$LESSONDIR" \
		    --lesson "$name" --check </dev/null >"$T/out.$1.$name" 2>&1 ||
		    echo "FAILED $name" >>"$T/fail.$1"
	done
}

i=1
pids=
while [ $i -le $N ]; do
	session $i &
	pids="$pids $!"
	i=$((i + 1))
done
wait $pids

bad=0
i=1
while [ $i -le $N ]; do
	[ -e "$T/fail.$i" ] && bad=$((bad + 1))
	for name in $names; do
		cmp -s "$T/ref.$name" "$T/out.$i.$name" || bad=$((bad + 1))
	done
	i=$((i + 1))
done
check "$N concurrent sessions played every lesson identically" \
    [ "$bad" -eq 0 ]
[ "$bad" -eq 0 ] || diag "$bad differences or failures" \
    "$(cat "$T"/fail.* 2>/dev/null | sort | uniq -c)"

# 50 concurrent -c sessions: the paper's Table 1 car at 25 m/s, front
# steer and zero sideslip, each the same.
cmds='preset table1; set u 25; show K u_char k; law zs; show k beta_ss;
 step r --no-plot; sweep u 10 40 7 --no-plot'
cmds=$(printf '%s' "$cmds" | tr '\n' ' ')
"$STEERLAB" -c "$cmds" </dev/null >"$T/c.ref" 2>&1
check "-c reference run succeeds" [ $? -eq 0 ]
check "-c reference: K of Table 1 (2.64 deg/g)" grep -q 'K = 2\.6[34]' "$T/c.ref"
check "-c reference: u_char = sqrt(L g / K) = 23.25 m/s" \
    grep -q 'u_char = 23\.25 m/s' "$T/c.ref"
check "-c reference: k of (1) at 25 m/s is 0.3861" \
    grep -q 'k = 0\.3861' "$T/c.ref"
check "-c reference: zero sideslip" grep -qE 'beta_ss = -?0(\.0+)? deg' "$T/c.ref"
i=1
pids=
while [ $i -le $N ]; do
	"$STEERLAB" -c "$cmds" </dev/null >"$T/c.$i" 2>&1 &
	pids="$pids $!"
	i=$((i + 1))
done
wait $pids
bad=0
i=1
while [ $i -le $N ]; do
	cmp -s "$T/c.ref" "$T/c.$i" || bad=$((bad + 1))
	i=$((i + 1))
done
check "$N concurrent -c sessions gave identical output" [ "$bad" -eq 0 ]

tap_done
