#!/bin/sh
# tui-screen.sh -- the full-screen simulator in a real terminal, UTF-8.
. "${srcdir:-.}/tests/lib.sh"
. "$srcdir/tests/tmux.sh"

tui_standard_checks C.UTF-8
tap_done
