#!/bin/sh
# cli-man.sh -- steerlab(1) against the program: every command of the
# command table (as help lists it) and every option of --help has an
# entry in the manual page, every command entry in the page is a real
# command, and the page formats without warnings.

. "${srcdir:-.}/tests/lib.sh"

page=$srcdir/doc/steerlab.1.in

# The COMMANDS section of the page.
sed -n '/^\.SH COMMANDS/,/^\.SH /p' "$page" >"$T/commands"

run -c help
printf '%s\n' "$out" | sed -n 's/^  \([a-z][a-z-]*\)  .*/\1/p' >"$T/table"
n=$(wc -l <"$T/table")
[ "$n" -ge 7 ]
ok $? "help lists the command table ($n commands)"
while read -r name; do
	# An entry is a ".TP" followed by a line whose first word is the name.
	awk -v n="$name" 'prev == ".TP" { sub(/^\.[A-Z]+ /, ""); split($0, w, /[ "]/);
	    if (w[1] == n) found = 1 } { prev = $0 } END { exit !found }' \
	    "$T/commands"
	ok $? "steerlab(1) documents the command $name"
done <"$T/table"

# Every entry of the page's COMMANDS section is a command.
awk 'prev == ".TP" { sub(/^\.[A-Z]+ /, ""); split($0, w, /[ "]/); print w[1] }
    { prev = $0 }' "$T/commands" >"$T/documented"
while read -r name; do
	grep -qxF -- "$name" "$T/table"
	ok $? "the documented command $name exists"
done <"$T/documented"

# Every long option of --help is in the page.
run --help
printf '%s\n' "$out" | grep -o -- '--[a-z][a-z-]*' | sort -u >"$T/options"
[ -s "$T/options" ]
ok $? '--help lists options'
while read -r opt; do
	esc=$(printf '%s' "$opt" | sed 's/-/\\-/g')
	grep -qF -- "$esc" "$page"
	ok $? "steerlab(1) documents $opt"
done <"$T/options"

# The page formats cleanly, where groff is installed.
if command -v groff >/dev/null 2>&1; then
	sed 's/@VERSION@/test/' "$page" | groff -man -Tutf8 -ww -z 2>"$T/groff"
	[ ! -s "$T/groff" ]
	ok $? 'steerlab(1) formats without groff warnings'
	[ -s "$T/groff" ] && diag "$(cat "$T/groff")"
else
	echo "ok $((TAP_N + 1)) # SKIP groff is not installed"
	TAP_N=$((TAP_N + 1))
fi

tap_done
