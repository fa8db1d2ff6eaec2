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

# bold FILE NAME: NAME is a word set in bold in the man source FILE, on
# a .B, .BR, .RB, .BI or .IB line.
bold() {
	awk -v n="$2" '/^\.(B|BR|RB|BI|IB) / { sub(/^\.[A-Z]+ /, "")
		gsub(/\\-/, "-"); gsub(/\\\(en/, "-"); gsub(/"/, " ")
		k = split($0, w, / +/)
		for (i = 1; i <= k; i++) { if (length(w[i]) > 1) sub(/[,.;:]+$/, "", w[i])
			if (w[i] == n) f = 1 } }
	    END { exit !f }' "$1"
}

# Every parameter, readout and law that help lists is in the page, in
# bold, as a name the reader can look for.
run -c help
printf '%s\n' "$out" | awk '/^[A-Z][a-z]*:$/ { sect = tolower(substr($1, 1, length($1) - 2)); next }
    sect != "" && /^  / { for (i = 1; i <= NF; i++) print sect, $i }' \
    >"$T/names"
n=$(wc -l <"$T/names")
[ "$n" -ge 30 ]
ok $? "help lists the parameters, readouts and laws ($n names)"
while read -r sect name; do
	bold "$page" "$name"
	ok $? "steerlab(1) names the $sect $name"
done <"$T/names"

# The environment and the files steerlab reads or writes have entries.
for v in XDG_STATE_HOME STEERLAB_RESTRICTED STEERLAB_LESSONS NO_COLOR \
    COLUMNS TERM; do
	sed -n '/^\.SH ENVIRONMENT/,/^\.SH /p' "$page" | grep -q "^\.BR\{0,1\} $v"
	ok $? "steerlab(1) ENVIRONMENT has $v"
done
for f in history resume.state progress; do
	sed -n '/^\.SH FILES/,/^\.SH /p' "$page" | grep -qF -- "/$f"
	ok $? "steerlab(1) FILES has $f"
done
for sect in 'EXIT STATUS' LESSONS EXAMPLES 'THE FULL SCREEN'; do
	grep -q "^\.SH \"\{0,1\}$sect\"\{0,1\}\$" "$page"
	ok $? "steerlab(1) has the section $sect"
done
# Every key of the full screen's help pop-up (b for the Bode plots among
# them) has an entry in THE FULL SCREEN.
sed -n '/^\.SH "THE FULL SCREEN"/,/^\.SH /p' "$page" >"$T/screen"
for k in Tab Shift-Tab v l o Up Down k j Left Right + - '>' '<' PgUp PgDn \
    Enter : e r R p P b B d D '?' F1 Ctrl-L Ctrl-Z q Space n t; do
	bold "$T/screen" "$k"
	ok $? "steerlab(1) explains the key $k"
done

# The page formats cleanly, where groff is installed.
if command -v groff >/dev/null 2>&1; then
	sed 's/@VERSION@/test/' "$page" | groff -man -Tutf8 -ww -z 2>"$T/groff"
	[ ! -s "$T/groff" ]
	ok $? 'steerlab(1) formats without groff warnings'
	[ -s "$T/groff" ] && diag "$(cat "$T/groff")"
	# as man shows it on an 80-column terminal: no line sticks out
	sed 's/@VERSION@/test/' "$page" | groff -man -Tutf8 -rLL=78n \
	    -P-cbou 2>/dev/null | awk 'length > 80 { n++; print > "/dev/stderr" }
	    END { exit n > 0 }' 2>"$T/wide"
	ok $? 'steerlab(1) fits 80 columns'
	[ -s "$T/wide" ] && diag "$(cat "$T/wide")"
else
	echo "ok $((TAP_N + 1)) # SKIP groff is not installed"
	TAP_N=$((TAP_N + 1))
fi

tap_done
