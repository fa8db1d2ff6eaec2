#!/bin/sh
# lesson-goal.sh -- a task's goal reads as physics: lesson 01's last
# task names the rear steer angle dr = k df with its unit ("dr = 0.55
# deg; wanted -1 deg"), not a bare formula's value; dr is k df in any
# lesson; and a name a lesson cannot know is refused.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1

runin 'lesson 01 5
lesson check
' --lesson-dir "$LESSONDIR"
check "lesson 01 step 5's goal names dr with its unit" \
    has "not yet: dr = 0.55 deg; wanted -1 deg (within 0.02 deg)"
! has "k*df"
ok $? "and shows no formula"

mkdir -p les
cat >les/dr.lesson <<'LESSON'
title: The rear angle
== One
> preset table1
> law const 0.3
> set df 2
expect: dr == 0.6*deg within 1e-9
expect: dr == k*df within 1e-12
> law honda
> set df 15
expect: dr == k*df within 1e-12
LESSON
run --lesson-dir les --lesson dr --check
check "dr is k df under const and honda" [ "$rc" -eq 0 ]
check "with its checks passed" has "0 failed, 0 errors"
cat >les/drlet.lesson <<'LESSON'
title: A let named dr
== One
let: dr = 1
LESSON
run --lesson-dir les --lesson drlet --check
check "dr cannot be a let: name" [ "$rc" -ne 0 ]
check "and the loader says so" has_err "dr"
tap_done
