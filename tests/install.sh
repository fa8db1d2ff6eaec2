#!/bin/sh
# install.sh -- make install and the spool box's helper: with DESTDIR set
# (a package build) the helper is installed without set-group-ID and the
# commands to run as root are printed; run as root without DESTDIR it is
# made set-group-ID to its group (made if missing) and the spool box is
# made root's and that group's, mode 1770.  Installs into a prefix of
# its own under the scratch directory.

. "${srcdir:-.}/tests/lib.sh"

top=$(dirname "$STEERLAB")
if [ ! -f "$top/Makefile" ] || ! command -v make >/dev/null 2>&1; then
	echo "1..0 # SKIP no build tree with a Makefile"
	exit 0
fi
# inst ARGS...: make install in the build tree with ARGS; its output in $out.
inst() {
	make -s -C "$top" install "$@" >"$T/out" 2>"$T/err"
	rc=$?
	out=$(cat "$T/out")
	err=$(cat "$T/err")
}
helper=libexec/steerlab/steerlab-handin

inst DESTDIR="$T/dest" prefix=/usr/local
h=$T/dest/usr/local/$helper
[ "$rc" -eq 0 ] && [ -x "$h" ] && [ ! -g "$h" ] &&
    has 'is installed, not set-group-ID (not root, or DESTDIR is set).  For the spool box, as root:' &&
    has '  chgrp steerlab /usr/local/libexec/steerlab/steerlab-handin' &&
    has '  chmod 2755 /usr/local/libexec/steerlab/steerlab-handin' &&
    has '  install -d -o root -g steerlab -m 1770 '
ok $? "make install with DESTDIR: the helper not set-group-ID, the commands for root printed"

if ! system_root || ! command -v groupadd >/dev/null 2>&1; then
	echo "ok $((TAP_N + 1)) - make install as root # SKIP needs root (not in a package build) and groupadd"
	TAP_N=$((TAP_N + 1))
	tap_done
	exit
fi
g=sli$$
trap 'groupdel "$g" 2>/dev/null; rm -rf "$T"' EXIT
inst prefix="$T/p" HANDIN_GROUP="$g" HANDIN_SPOOL="$T/p/spool"
h=$T/p/$helper
[ "$rc" -eq 0 ] && getent group "$g" >/dev/null &&
    [ "$(stat -c '%a %U %G' "$h")" = "2755 root $g" ] &&
    [ "$(stat -c '%a %U %G' "$T/p/spool")" = "1770 root $g" ] &&
    has "$h: set-group-ID $g; spool box $T/p/spool: root:$g, mode 1770"
ok $? "make install as root: the helper set-group-ID to its group, made; the spool box 1770"

tap_done
