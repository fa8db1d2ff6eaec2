#!/bin/sh
# style.sh -- one way to write a declaration everywhere: the type, one
# space, then the declarator ("struct session *s;", "double a, b;"),
# for locals, struct members, globals and prototypes alike, with any
# comment after it aligned by tabs.  style(9) and tmux align the names
# in a column by tabs instead; the tree does not, because an editor, a
# diff or clang-format keeps one space without being told.  The check
# also refuses trailing white space.  It reads every C file the suite
# builds, and is shown to fail on a file that breaks each rule.

. "${srcdir:-$(dirname "$0")/..}/tests/lib.sh"

if ! command -v perl >/dev/null 2>&1; then
	echo "1..0 # SKIP perl is not installed"
	exit 0
fi

# bad FILE...: print FILE:LINE: TEXT for every line that breaks a rule.
bad() {
	perl -ne '
	BEGIN {
		$q = qr/(?:const|static|unsigned|signed|volatile|extern|register|long|short|inline)/;
		$kw = qr/^(?:return|else|case|goto|do|if|while|for|switch|sizeof|default)\b/;
	}
	chomp;
	if (/^\t*((?:$q\s+)*(?:(?:struct|enum|union)\s+)?[A-Za-z_]\w*(?:\s+$q)?)[ \t]*\t[ \t]*\**[A-Za-z_]\w*\s*(?:[;,=\[(]|\)\s*\()/ &&
	    $1 !~ $kw) {
		print "$ARGV:$.: a tab between type and name: $_\n";
	} elsif (/[ \t]$/) {
		print "$ARGV:$.: trailing white space\n";
	}
	close ARGV if eof;
	' "$@"
}


files=$(cd "$srcdir" && find model tui tests bench fuzz -name '*.[ch]' | sort)
found=$(cd "$srcdir" && bad $files)
ok $([ -z "$found" ]; echo $?) "declarations in $(echo "$files" | wc -l) files have one space after the type"
[ -z "$found" ] || diag "$found"

cat >"$T/planted.c" <<'EOF'
static int
f(void)
{
	struct scr	*scr = NULL;
	double		 a, b;
	int x; 
	return (scr == NULL);
}
EOF
found=$(bad "$T/planted.c")
n=$(printf '%s\n' "$found" | grep -c 'a tab between')
ok $([ "$n" -eq 2 ]; echo $?) "a planted tab-aligned declaration is found ($n of 2)"
printf '%s\n' "$found" | grep -q ':6: trailing white space'
ok $? "planted trailing white space is found"

tap_done
