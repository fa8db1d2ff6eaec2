#!/bin/sh
# tui-ascii.sh -- the full-screen simulator in a real terminal, with
# LC_ALL=C: the same checks, and nothing but ASCII on the screen.
. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

tui_standard_checks C
tap_done
