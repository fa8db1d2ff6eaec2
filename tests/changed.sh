#!/bin/sh
# changed.sh -- progress tied to a lesson's content: the record of a
# lesson keeps the SHA-256 of its text; once the lesson is edited, the
# lesson list, the hand-in and the class view say it changed since it
# was played, its old counts are never shown against the new lesson,
# and the record of the version played is kept beside the new one.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1
P=$XDG_STATE_HOME/steerlab/progress
mkdir L
cat >L/ch.lesson <<'EOF'
title: A lesson that will change
== One
> preset table1
expect: K > 0
---
== Two
ask: Kq deg/g: What is K?
answer: K within 1%
EOF
L="--lesson-dir L"
runin 'lesson ch
lesson next
answer 2.64' $L
sha1=$(sha256sum L/ch.lesson | cut -c1-16)
grep -qx "content ch $sha1" "$P" && [ "$(head -n 1 "$P")" = "steerlab-progress 4" ]
ok $? "the record holds the first 16 hex digits of the lesson's SHA-256, as sha256sum gives it"
run $L --list-lessons
has "[finished: 2/2 steps done, 1/1 checks passed, 1/1 questions right]"
ok $? "setup: the lesson is finished, 1/1 checks and 1/1 questions"

# The lecturer adds a check and a question, the steps staying two.
cat >L/ch.lesson <<'EOF'
title: A lesson that will change
== One
> preset table1
expect: K > 0
expect: L > 0
---
== Two
ask: Kq deg/g: What is K?
answer: K within 1%
ask: Lq m: What is L?
answer: L within 1%
EOF
sha2=$(sha256sum L/ch.lesson | cut -c1-16)
run $L --list-lessons
has "ch                       A lesson that will change [changed since you played it" &&
    ! has "1/1 checks" && ! has "1/1 questions"
ok $? "--list-lessons: changed since you played it, the old counts not shown against the new lesson"
cp "$P" before
runin 'lesson' $L
has "changed since you played it"
ok $? "the lesson command's list says so too"

# Handing in: the record is of the version played, and says so.
if [ "$(id -u)" -eq 0 ]; then
	mkdir box
	chown nobody:"$(id -g nobody)" box
	chmod 1733 box
	run $L --handin-dir box -c 'handin ch'
	[ "$rc" -eq 0 ] && has "handed in as" &&
	    has "ch changed since you played it: the hand-in holds the record of the version you played" &&
	    grep -qx "content ch $sha1" box/*.md
	ok $? "handin: says the lesson changed since it was played; the record is of that version"
	run $L --class box
	printf '%s\n' "$out" | grep -qE '^[^ ]+ +2/2 1/1 1/1 [0-9]+ (s|min) \(changed\) ' &&
	    has "(changed): the lesson changed since the student played it"
	ok $? "--class: the cell of a record of the version before says (changed)"
	run $L --class box --lesson ch
	has "lesson ch: handed in by 0 students" &&
	    has "changed since they played it, so counted here in nothing: $(id -un)" &&
	    ! printf '%s\n' "$out" | grep -qE '^Kq +2 +1 '
	ok $? "--class --lesson: a record of the version before is named and counted in nothing"
	run $L --class box --lesson ch --grade
	has "changed since they played it, so counted here in nothing" &&
	    has "0 right, 0 wrong, 0 shown the answer, 0 not answered"
	ok $? "--grade: nor graded against the new lesson's answers"
else
	echo "ok $((TAP_N + 1)) - handing in and the class view # SKIP a box of another user needs root"
	TAP_N=$((TAP_N + 1))
fi
cmp -s "$P" before
ok $? "listing and handing in change nothing in the progress"

# Played again: a new record, the old one kept.
runin 'lesson ch' $L
[ "$(grep -c '^lesson ch ' "$P")" -eq 2 ] &&
    [ "$(sed -n 's/^content ch //p' "$P" | tr '\n' ' ')" = "$sha1 $sha2 " ] &&
    grep -q '^answer ch 2 Kq ask 1 right ' "$P" &&
    grep -qx 'step ch 1 done ++ [0-9]*' "$P"
ok $? "played again: a record of the new version, the record of the one played before kept"
run $L --list-lessons
has "[1/2 steps done, 2/2 checks passed, at step 1]"
ok $? "--list-lessons counts the new version's record alone"
runin 'report r.md' $L
grep -q '^| ch (earlier version) | 2 of 2 | 1 | 0 |' r.md &&
    grep -q '^| ch | 1 of 2 | 2 | 0 |' r.md
ok $? "the report shows both, the old one as the earlier version"

# A third version: one earlier record is kept, the latest before it.
printf '\n' >>L/ch.lesson
sha3=$(sha256sum L/ch.lesson | cut -c1-16)
runin 'lesson ch' $L
[ "$(grep -c '^lesson ch ' "$P")" -eq 2 ] &&
    [ "$(sed -n 's/^content ch //p' "$P" | tr '\n' ' ')" = "$sha2 $sha3 " ]
ok $? "a third version keeps one earlier record, the second version's"

# The format is strict about content lines.
for bad in \
    'lesson ch 2 1|content ch xyz' \
    'lesson ch 2 1|content ch 0123456789abcdef|content ch 0123456789abcdef' \
    'content ch 0123456789abcdef' \
    'lesson ch 2 1|lesson ch 2 1' \
    'lesson ch 2 1|content ch -|lesson ch 2 1|content ch -|lesson ch 2 1'; do
	printf 'steerlab-progress 4\n%s\n' "$bad" | tr '|' '\n' >"$P"
	rm -f "$P.bad"
	run $L -c 'lesson ch'
	[ -f "$P.bad" ] && has "--- ch, step 1 of 2"
	ok $? "a damaged content record is set aside: $bad"
done
tap_done
