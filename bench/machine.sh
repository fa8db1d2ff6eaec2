#!/bin/sh
# machine.sh -- one line naming the machine benchmark figures came from:
# cores, CPU model, operating system and kernel.

cpu=$(sed -n 's/^model name[[:space:]]*: *//p' /proc/cpuinfo 2>/dev/null |
    head -n 1)
os=$(. /etc/os-release 2>/dev/null && echo "$PRETTY_NAME")
echo "machine: $(nproc 2>/dev/null || echo '?') cores, ${cpu:-unknown CPU}," \
    "${os:-$(uname -s)}, $(uname -s) $(uname -r)"
