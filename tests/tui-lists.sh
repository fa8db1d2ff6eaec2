#!/bin/sh
# tui-lists.sh -- the lists a student opens at 80x24 fit 80 columns, in
# a UTF-8 and in the C locale: ':lesson' alone lists each lesson on two
# rows (its name, time and progress; its title below, whole), no title
# wrapped into the name column; and Tab on ':lesson ' lists every lesson
# and word in columns over the rows above the status line, none cut at
# the right margin.
. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

run --lesson-dir "$LESSONDIR" --list-lessons
names=$(printf '%s\n' "$out" | sed -n 's/^\([0-9][0-9]-[^ ]*\) .*/\1/p')
titles=$(printf '%s\n' "$out" | sed -n 's/^[0-9][0-9]-[^ ]*  *\(.*\) ([0-9]* min)$/\1/p')
[ -n "$names" ] && [ -n "$titles" ]
ok $? "--list-lessons gives the names and titles to look for"

# The first title of --list-lessons not shown whole on a row of its own
# in FILE, or nothing.
title_missing() {
	printf '%s\n' "$titles" | while IFS= read -r t; do
		grep -qF -- "   $t" "$1" || { echo "$t"; break; }
	done
}
# Is every lesson name (and WORD) on the screen as a word?
names_shown() {
	for n in $names "$@"; do
		grep -Eq "(^| )$n( |$)" "$T/screen" || { echo "$n"; return; }
	done
}

tui_shell 80 24 || { ok 1 "a shell starts in tmux"; tap_done; exit; }
for loc in C.UTF-8 C; do
	tui_start xterm-256color $loc --lesson-dir "$LESSONDIR"
	tui_wait 'K +2\.64[0-9]* deg/g'
	tui_keys :
	tui_type 'lesson'
	tui_wait '(┌─|\+-) lesson (─|-)'
	tui_wait '^ .(│|\|) 00-lessons +[0-9]+ min'
	ok $? "$loc: :lesson lists the first lesson with its time"
	tui_wait '^ .(│|\|)   How lessons work'
	ok $? "$loc: and its title on the row below"
	# every page of the list, into one file
	cp "$T/screen" "$T/all"
	while grep -q 'Space: more' "$T/screen"; do
		cp "$T/screen" "$T/page"
		tui_keys Space
		tui_wait_change "$T/page" || break
		cat "$T/screen" >>"$T/all"
	done
	missing=$(title_missing "$T/all")
	[ -z "$missing" ]
	ok $? "$loc: every title is shown whole, on its own row ($missing)"
	! grep -Eq '^ .(│|\|) [0-9][0-9]-[a-z-]+ .*[a-z]+ \(' "$T/screen"
	ok $? "$loc: no title shares a row with a lesson's name"
	tui_keys Escape
	tui_wait_not '(┌─|\+-) lesson (─|-)'

	tui_keys :
	tm send-keys -t 0 -l 'lesson '
	tui_keys Tab Tab
	tui_wait 'again'
	m=$(names_shown again back check next solve stop)
	[ -z "$m" ]
	ok $? "$loc: Tab lists every lesson and word, none cut ($m)"
	! grep -Eq '[a-z0-9-]{81}' "$T/screen"
	ok $? "$loc: within 80 columns"
	tui_keys Escape
	tui_keys q
	tui_wait '^tui-test\$ *$'
done
tm kill-server 2>/dev/null
tap_done
