#!/bin/sh
# lessons.sh -- play every lesson headless: each must pass every check.
# A scratch lesson with a wrong expectation must fail, so that this test
# can fail.

. "$srcdir/tests/lib.sh"

n=0
for f in "$LESSONDIR"/*.lesson; do
	[ -f "$f" ] || continue
	n=$((n + 1))
	name=$(basename "$f" .lesson)
	run --lesson-dir "$LESSONDIR" --lesson "$name" --check
	if [ "$rc" -eq 0 ] && has "0 failed, 0 errors" && ! has "FAILED"; then
		ok 0 "lesson $name plays and every check holds"
	else
		ok 1 "lesson $name plays and every check holds"
		diag "$(printf '%s\n' "$out" | grep -B4 FAILED)"
		diag "$err"
	fi
done
[ "$n" -ge 10 ]
ok $? "there are at least ten lessons ($n)"

# The checker itself: a wrong closed form must fail, with its location.
mkdir -p "$T/scratch"
cat >"$T/scratch/wrong.lesson" <<'LESSON'
title: a deliberately wrong expectation
> preset table1
> law front
# (8) with the sign of K flipped: wrong.
expect (8): r_at(60)/u == df / (L - K*u^2/g) within 0.1%
LESSON
run --lesson-dir "$T/scratch" --lesson wrong --check
[ "$rc" -eq 1 ] && has "FAILED at $T/scratch/wrong.lesson:5:"
ok $? "a wrong expectation fails the lesson, naming FILE:LINE"
has_err "1 of 1 checks failed"
ok $? "the failure is summarised on stderr"

# A failing expect command of the interpreter counts as a failed check.
cat >"$T/scratch/wrongcmd.lesson" <<'LESSON'
title: a wrong expect command
> preset table1
> expect M 1000 1
LESSON
run --lesson-dir "$T/scratch" --lesson wrongcmd --check
[ "$rc" -eq 1 ] && has "FAILED at $T/scratch/wrongcmd.lesson:3:"
ok $? "a failing expect command fails the lesson"

# Expressions know every parameter and readout that help lists (but t*,
# which is tstar there), f_lag and the phase lags among them.
run -c help
names=$(printf '%s\n' "$out" | sed -n '/^Parameters:$/,/^Laws:$/p' |
    grep '^  ' | tr ' ' '\n' | grep -x '[A-Za-z_][A-Za-z0-9_]*')
{
	echo "title: every name in an expression"
	for name in $names; do
		echo "expect: exists($name) >= 0"
	done
} >"$T/scratch/names.lesson"
run --lesson-dir "$T/scratch" --lesson names --check
case " $(echo $names) " in
*" f_lag "*" lag_r lag_Ay "*) known=0 ;;
*) known=1 ;;
esac
[ "$known" -eq 0 ] && [ "$rc" -eq 0 ] && has "0 failed, 0 errors"
ok $? "expressions know every parameter and readout, f_lag and the lags too"
[ "$rc" -eq 0 ] || diag "$err"

# The phase lags, read at f_lag, in SI (rad) as every readout is.
cat >"$T/scratch/lags.lesson" <<'LESSON'
title: the phase-lag readouts
> preset table1
> law front
> set f_lag 2
expect: f_lag == 2 within 0
expect: lag_r == -rphase(2) within 1e-9
expect: lag_Ay == -ayphase(2) within 1e-9
> set f_lag 0.5
expect: lag_r == -rphase(0.5) within 1e-9
LESSON
run --lesson-dir "$T/scratch" --lesson lags --check
[ "$rc" -eq 0 ] && has "0 failed, 0 errors"
ok $? "lag_r and lag_Ay in an expression are the lags at f_lag"
[ "$rc" -eq 0 ] || diag "$out" "$err"

tap_done
