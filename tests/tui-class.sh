#!/bin/sh
# tui-class.sh -- steerlab --class DIR --watch in a real terminal: the
# class table in the full screen, read again as hand-ins arrive, one
# lesson in detail, at 80x24 in the C locale and in UTF-8, and q gives
# the terminal back.

. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

me=$(id -un)
box=$T/box
mkdir "$box"
chmod 1733 "$box"
printf 'lesson 00\nlesson next\nhandin 00\n' |
    "$STEERLAB" --lesson-dir "$LESSONDIR" --handin-dir "$box" >/dev/null 2>&1
f=$(ls "$box")
check 'setup: a hand-in of two steps' [ -n "$f" ]

tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
tui_start xterm C "--class '$box' --watch"
tui_wait_all 'steerlab class: ' "^$me +2/4 1/1 +[0-9-]+ [0-9:]+ \\(1 file\\)" \
    'q quit'
ok $? '--watch shows the table with the student and their counts'

# A later hand-in of the whole lesson arrives: the row follows by itself.
tick
printf 'lesson 00\nlesson next\nlesson next\nlesson solve\nlesson next\nhandin 00\n' |
    "$STEERLAB" --lesson-dir "$LESSONDIR" --handin-dir "$box" >/dev/null 2>&1
tui_wait "^$me +4/4 1/1 +[0-9-]+ [0-9:]+ \\(2 files\\)"
ok $? 'a new hand-in shows without a key'

tui_keys Right
tui_wait '^ 00-lessons  last hand-in'
ok $? 'Right scrolls the table sideways'
tui_keys Left
tui_wait '^student  00-lessons  last hand-in'
ok $? 'Left scrolls it back'

tui_keys q
tui_wait '^tui-test\$ *$'
ok $? 'q leaves'
tui_sane
ok $? 'the terminal is sane again'

tui_start xterm C.UTF-8 "--class '$box' --watch --lesson 00-lessons"
tui_wait_all 'lesson 00-lessons: handed in by 1 student' \
    "^$me +4 of 4 +1 of 1 .* dddd"
ok $? '--watch --lesson shows the lesson in detail'
tui_keys C-c
tui_wait '^tui-test\$ *$'
ok $? 'Ctrl-C leaves too'

tap_done
