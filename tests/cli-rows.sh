#!/bin/sh
# cli-rows.sh -- what the rows of a comparison are: a metrics table whose
# rows include a pinned car (or a state file) is headed "law or car",
# and the lines about such a row call it a car, not a law; a table of
# laws alone keeps "law".  And 'p', which was preset before pin came,
# is refused as ambiguous with both commands named, the state unchanged.

. "${srcdir:-.}/tests/lib.sh"

cd "$T" || exit 1

# head_is TEXT: is the first column heading of the table TEXT?
head_is() {
	printf '%s\n' "$out" | grep -Eq "^  $1 +(steady|r/df) "
}

run -c 'set Cf 2e-6' -c 'pin soft' -c 'set Cf 0' -c 'step r --vs soft'
check "step --vs a pinned car: exit 0" [ "$rc" -eq 0 ]
check "step --vs a pinned car: the rows are headed law or car" \
    head_is 'law or car'
check "step --vs a pinned car: its row is there" \
    sh -c 'printf "%s\n" "$1" | grep -Eq "^  soft +[0-9]"' - "$out"
run -c 'step r --vs honda'
check "step --vs a law: the rows are headed law" head_is 'law'
! head_is 'law or car'
ok $? "step --vs a law: not law or car"

run -c 'set Cf 2e-6' -c 'pin soft' -c 'set Cf 0' -c 'freq 1 --vs soft'
check "freq F --vs a pinned car: the rows are headed law or car" \
    head_is 'law or car'
run -c 'freq 1 --vs honda'
check "freq F --vs a law: the rows are headed law" head_is 'law'
run -c 'set Cf 2e-6' -c 'pin soft' -c 'set Cf 0' -c 'freq 0.5 2 3 --vs soft'
check "freq over a band: the pinned car's table is the car's" \
    sh -c 'printf "%s\n" "$1" | grep -qx "car soft" &&
    printf "%s\n" "$1" | grep -qx "law front"' - "$out"
run -c 'set Cf 2e-6' -c 'pin soft' -c 'set Cf 0' -c 'locus 10 30 3 --vs soft'
check "locus: the pinned car's table is the car's" \
    sh -c 'printf "%s\n" "$1" | grep -qx "car soft:" &&
    printf "%s\n" "$1" | grep -qx "law front:"' - "$out"
run -c 'set Car 30000' -c 'pin over' -c 'set Car 76470' -c 'set u 60' \
    -c 'freq 1 --vs over'
check "freq: an unstable pinned car is called a car" \
    has "note: car over is unstable at u = 60 m/s"

# 'p' is pin or preset: the message names both, and nothing changes.
run -c 'set M 1500' -c 'p table1'
check "p is refused as ambiguous" [ "$rc" -ne 0 ]
check "and the message lists pin and preset" \
    has_err "ambiguous command: p, could be: pin, preset"
run -c 'set M 1500' -c 'p table1' -c 'show M'
check "and the state is unchanged" has "M = 1500 kg"
run -c 'set M 1500' -c 'pr table1' -c 'show M'
check "pr is preset" has "M = 1360 kg"
grep -q '`p` could be `pin` or `preset`' "$srcdir/README.md"
ok $? "the README says p could be pin or preset"

tap_done
