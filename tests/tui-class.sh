#!/bin/sh
# tui-class.sh -- steerlab --class DIR --watch in a real terminal: the
# class table in the full screen, read again as hand-ins arrive, one
# lesson in detail, at 80x24 in the C locale and in UTF-8, and q gives
# the terminal back.

. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

me=$(id -un)
# A hand-in goes only into a box of someone else's: only root makes one.
if [ "$(id -u)" -ne 0 ]; then
	echo "1..0 # SKIP a box of another user needs root"
	exit 0
fi
box=$T/box
mkdir "$box"
chown nobody:"$(id -g nobody)" "$box"
chmod 1733 "$box"
# Lesson 00's steps and checks (expect: lines), as the lesson has them.
n00=$(XDG_STATE_HOME=$T/count "$STEERLAB" --lesson-dir "$LESSONDIR" \
    --lesson 00 --check </dev/null |
    sed -n 's/^00-lessons: \([0-9][0-9]*\) steps,.*/\1/p')
c00=$(grep -c '^expect' "$LESSONDIR/00-lessons.lesson")
printf 'lesson 00\nlesson next\nhandin 00\n' |
    "$STEERLAB" --lesson-dir "$LESSONDIR" --handin-dir "$box" >/dev/null 2>&1
f=$(ls "$box")
[ -n "$f" ] && [ "${n00:-0}" -gt 2 ]
ok $? "setup: a hand-in of two steps of $n00"

tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
tui_start xterm C "--class '$box' --watch"
tui_wait_all 'steerlab class: ' "^$me +2/$n00 $c00/$c00 [0-9]+ (s|min) +[0-9-]+ [0-9:]+ \\(1 file\\)" \
    'q quit'
ok $? '--watch shows the table with the student and their counts'

# A later hand-in of the whole lesson arrives, its question answered right
# at the second try: the row follows by itself.
tick
printf 'lesson 00\nlesson next\nlesson next\nanswer 2.54\nanswer 145.5\nanswer 150\nlesson next\nlesson solve\nlesson next\nhandin 00\n' |
    "$STEERLAB" --lesson-dir "$LESSONDIR" --handin-dir "$box" >/dev/null 2>&1
tui_wait "^$me +$n00/$n00 $c00/$c00 0/1 [0-9]+ (s|min) +[0-9-]+ [0-9:]+ \\(2 files\\)"
ok $? 'a new hand-in shows without a key, with the question answered'

tui_keys Right
tui_wait '^ 00-lessons +last hand-in'
ok $? 'Right scrolls the table sideways'
tui_keys Left
tui_wait '^student  00-lessons +last hand-in'
ok $? 'Left scrolls it back'

# A file whose name holds a newline and a title sequence: one skipped
# line, escaped, and no forged row nor title.
: >"$box/$(printf 'x\033]0;PWNED\007\nrt-stu2  5of5 PASS\ny')"
tui_keys r
tui_wait 'x\\x1b\]0;PWNED\\x07\\nrt-stu2  5of5 PASS\\ny'
[ $? -eq 0 ] && ! grep -q '^rt-stu2' "$T/screen" &&
    [ "$(tm display-message -p '#{pane_title}')" != PWNED ]
ok $? '--watch shows a hostile name escaped on one line, no forged row'
rm -f "$box"/x*

tui_keys q
tui_wait '^tui-test\$ *$'
ok $? 'q leaves'
tui_sane
ok $? 'the terminal is sane again'

tui_start xterm C.UTF-8 "--class '$box' --watch --lesson 00-lessons"
tui_wait_all 'lesson 00-lessons: handed in by 1 student' \
    "^$me +$n00 of $n00 +$c00 of $c00 .* $(printf '%*s' "$n00" '' | tr ' ' d)" \
    '^step +done +ran +error +not played +median +checks passed$' \
    '^R0 +3 +1 +0 +1 +0 +0 +0'
ok $? '--watch --lesson shows the lesson in detail, each step with its median time'
tui_keys C-c
tui_wait '^tui-test\$ *$'
ok $? 'Ctrl-C leaves too'

tap_done
