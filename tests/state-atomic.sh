#!/bin/sh
# state-atomic.sh -- a failed save never truncates the old file or leaves
# a temporary one; no symbolic link is followed; the state directory is
# private (0700) and what steerlab writes there is 0600.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1

run -c "set u 30; save good.state"
check "a first save works" [ "$rc" -eq 0 ]
cp good.state before.state

# A write that fails (the file-size limit stands in for a full disk):
# the old file is whole and nothing else is left in the directory.
ls -a | grep -v "^ls\." >"$T/ls.before"
# (stdout and stderr go to a pipe and /dev/null, which the limit spares)
err=$( (trap '' XFSZ; ulimit -f 0
    "$STEERLAB" -c "set u 12; save good.state" </dev/null 2>&1 >/dev/null
    echo "rc=$?") | cat)
rc=${err##*rc=}
err=${err%rc=*}
check "a failing save reports failure" [ "$rc" -ne 0 ]
check "it says why and that the file is unchanged" \
    has_err "the file is unchanged"
check "the old file is intact" cmp -s good.state before.state
ls -a | grep -v "^ls\." >"$T/ls.after"
check "no temporary file is left" cmp -s "$T/ls.before" "$T/ls.after"
cmp -s "$T/ls.before" "$T/ls.after" ||
    diff "$T/ls.before" "$T/ls.after" | diag

# A read-only directory (only meaningful for a user root cannot bypass).
if [ "$(id -u)" != 0 ]; then
	mkdir ro && cp good.state ro/ && chmod 555 ro
	run -c "set u 12; save ro/good.state"
	check "read-only directory: refused" has_err "Permission denied"
	check "read-only directory: old file intact" \
	    cmp -s ro/good.state before.state
	chmod 755 ro
else
	TAP_N=$((TAP_N + 1))
	echo "ok $TAP_N - read-only directory # SKIP root writes anywhere"
fi

# A directory that does not exist.
run -c "save nodir/x.state"
check "missing directory: message" has_err "No such file or directory"

# Symbolic links are not followed, whether they dangle or not.
echo secret >target
ln -s target link.state
run -c "save link.state"
check "link: refused" has_err "is a symbolic link"
check "link: its target is untouched" [ "$(cat target)" = secret ]
check "link: still a link" [ -L link.state ]
ln -s "$T/nowhere" dangling.state
run -c "save dangling.state"
check "dangling link: refused" has_err "is a symbolic link"
check "dangling link: nothing created" [ ! -e "$T/nowhere" ]

# A directory or a device where a file should be.
mkdir adir
run -c "save adir"
check "directory target: refused" has_err "is a directory"
run -c "save /dev/null"
check "device target: refused" has_err "not a regular file"
run -c "save ''"
check "empty name: refused" [ "$rc" -ne 0 ]

# Overwriting keeps the mode private even if the old file was not.
chmod 644 good.state
run -c "set u 31; save good.state"
check "overwrite: mode 0600" [ "$(stat -c %a good.state)" = 600 ]
check "overwrite: new content" grep -qx 'u = 31 m/s' good.state

# The state directory: created 0700 under XDG_STATE_HOME, and under
# ~/.local/state when XDG_STATE_HOME is unset or relative (--resume looks
# there, and fails: nothing was saved yet).
for xdg in "$T/xdg" relative/dir ""; do
	rm -rf "$HOME/.local"
	if [ -n "$xdg" ]; then
		XDG_STATE_HOME=$xdg
		export XDG_STATE_HOME
	else
		unset XDG_STATE_HOME
	fi
	case $xdg in
	/*) sd=$xdg/steerlab ;;
	*) sd=$HOME/.local/state/steerlab ;;
	esac
	run --resume -c 'show u'
	check "XDG_STATE_HOME='$xdg': nothing to resume is an error" \
	    has_err "no saved session"
	check "XDG_STATE_HOME='$xdg': state dir is $sd, mode 0700" \
	    [ "$(stat -c %a "$sd" 2>/dev/null)" = 700 ]
done
check "a relative XDG_STATE_HOME is not used" [ ! -e relative ]
XDG_STATE_HOME=$T/state
export XDG_STATE_HOME

# An existing state directory open to others is made private.
mkdir -p "$XDG_STATE_HOME/steerlab"
chmod 755 "$XDG_STATE_HOME/steerlab"
run --resume -c 'show u'
check "an open state directory is made 0700" \
    [ "$(stat -c %a "$XDG_STATE_HOME/steerlab")" = 700 ]

# A state directory that is a symbolic link is refused.
rm -rf "$XDG_STATE_HOME/steerlab"
mkdir "$T/elsewhere"
ln -s "$T/elsewhere" "$XDG_STATE_HOME/steerlab"
run --resume -c 'show u'
check "a linked state directory is refused" has_err "not a directory"
rm "$XDG_STATE_HOME/steerlab"

tap_done
