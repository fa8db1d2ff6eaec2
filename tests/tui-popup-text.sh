#!/bin/sh
# tui-popup-text.sh -- text in a pop-up at 80x24 is laid out for the
# pop-up: a lesson's narration shown after an answer is wrapped at the
# pop-up's width, not wrapped again line by line, and the columns of a
# sweep table never run together, and a wrong answer says why on the
# screen, with the hint from the first wrong answer, while the prompt
# waits.
. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

mkdir -p "$T/les"
# Words of four columns: wrapped at 76, a line would hold 19 of them,
# more than the pop-up's width.
para=$(awk 'BEGIN { for (i = 1; i <= 40; i++) printf "w%02d ", i; print "" }')
cat >"$T/les/wrap.lesson" <<EOF
title: Text in a pop-up
== Predict
> preset table1
predict: p: Any number will do.
$para
== Ask
ask: q: What is two and two?
answer: 4 within 0.1
hint: HINT-ADD-THEM.
EOF

tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
tui_start xterm-256color C.UTF-8 --lesson-dir "$T/les" --lesson wrap
tui_wait 'prediction:'
tui_type 3
tui_wait 'w40'
ok $? "the answer's pop-up shows the narration after it"
grep -q 'w19 w20' "$T/screen"
ok $? "the narration is wrapped at the pop-up's width, not twice"

# Columns of numbers as long as -0.03411 or 0.006119 stay apart.
tui_keys Escape : && tui_type 'law zs'
tui_keys : && tui_type 'sweep u 2 16 15'
tui_wait '0\.006119'
grep -Eq '1\.72 +0\.006119' "$T/screen"
ok $? "two numbers of a sweep row never run together"
! grep -Eq '[0-9]-0\.0' "$T/screen"
ok $? "nor does a negative number with the one before it"

# A wrong answer: "Not yet" stays on the screen under the prompt.
tui_keys Escape : && tui_type 'lesson next'
tui_wait '^answer:'
tui_type 5
tui_wait 'Not yet: 5 is not the answer'
ok $? "a wrong answer shows Not yet while the prompt waits for the next"
grep -q 'HINT-ADD' "$T/screen"
ok $? "with the hint from the first wrong answer"
tui_type 6
tui_wait 'HINT-ADD-THEM'
ok $? "and with it the second time"
! grep -Eq '(^| )4( |$)' "$T/screen"
ok $? "but never the answer"
tap_done
