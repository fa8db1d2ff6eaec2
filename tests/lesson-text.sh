#!/bin/sh
# lesson-text.sh -- the lessons say what the simulator shows, and a
# vehicle-dynamics professor's corrections hold.  Each lesson is played
# headless (--check) and its text read as a student would see it, with
# every number from the model:
#
#  - in lessons 01-08 every step asks something (a prediction, a
#    question or a task): none where the student only presses n;
#  - 04 asks what the linear model tends to at fixed steer, not for "the
#    largest lateral acceleration the car can reach", gives its limit
#    (0.5037 g) and the linear range of real tyres, and calls the 0.5 g
#    target just below that limit; 01 and 08 say where the linear model
#    stops holding where they reach past it;
#  - 10 gives Takiguchi's criterion as the paper does, and 1 Hz is not
#    a lane change's frequency; 12 does not let the car with feedback
#    -0.3 become stable again above the upper root; 08 says why Ay
#    jumps at t = 0 and how far below 90% front steer starts;
#  - 01 quotes the Honda curve's in-phase and counter-phase extremes;
#  - 07 asks for a prediction of t90_Ay with zero sideslip and says why
#    it is zero;
#  - the smaller corrections: 04 on what the net steer fixes, 07 on whose
#    finding "objectionably low" is, 13 on proportionality, 01 on |k| > 1,
#    02 on the bushes;
#  - the checks that compare the simulator with the formula it implements
#    carry no equation tag, so that they do not count as coverage.
. "${srcdir:-.}/tests/lib.sh"

# play NAME: the lesson's --check output, one line a paragraph's line.
play() {
	"$STEERLAB" --lesson-dir "$LESSONDIR" --lesson "$1" --check \
	    </dev/null 2>&1 | tr '\n' ' ' | tr -s ' '
}
# says NAME TEXT...: does lesson NAME, played, say each TEXT?
says() {
	says_out=$(play "$1")
	shift
	for says_t in "$@"; do
		printf '%s\n' "$says_out" | grep -qF -- "$says_t" ||
		    { diag "missing: $says_t"; return 1; }
	done
}
# never NAME TEXT: does lesson NAME, played, never say TEXT?
never() {
	! play "$1" | grep -qiF -- "$2"
}

# Item 9: a question in every step of the paper's lessons.
bare=
for f in "$LESSONDIR"/0[1-8]-*.lesson; do
	bare=$bare$(awk -v f="$(basename "$f" .lesson)" '
	    /^(==|---)/ { if (open && !q) printf " %s step %d", f, n
		n++; open = 1; q = 0; next }
	    /^(predict|ask|task):/ { q = 1 }
	    END { if (open && !q) printf " %s step %d", f, n }' "$f")
done
[ -z "$bare" ]
ok $? "every step of lessons 01-08 asks something ($bare)"

# Item 13: the linear tyre's limit, said as such.
never 04 'largest lateral acceleration the Honda car can reach'
ok $? "04 does not ask for the largest lateral acceleration the car can reach"
says 04 'towards what lateral acceleration does the linear model' \
    'That limit, 0.5037 g, is the linear tyre' \
    'real tyres leave the linear range at about 0.3-0.4 g' \
    'The test aims at 0.5 g, just below that limit' 'only at 270 m/s'
ok $? "04 gives the limit, 0.5037 g, the tyre's linear range and 270 m/s"
never 04 'just above the limit'
ok $? "04 no longer calls 0.5 g just above the limit"
says 01 'reach 7.2 g at 30 deg: the linear tyre model holds only to about 0.3-0.4 g'
ok $? "01 says its sweep runs past the linear range"
says 08 'At 4 deg front steer' 'past the 0.3-0.4 g'
ok $? "08 says its sweep runs past the linear range"

# Items 14 to 16.
says 10 "Takiguchi et al.'s criterion, equal phase lags of yaw rate and lateral acceleration" \
    'what the paper leaves out is the frequency and the method'
ok $? "10 gives Takiguchi's criterion as the paper does"
never 10 'quick lane change'
ok $? "10 no longer calls 1 Hz a quick lane change's frequency"
says 10 'a lane change is slower, about 0.3-0.5 Hz'
ok $? "10 says how slow a lane change is"
says 12 'above the upper root, 53.81 m/s, p0 is positive again, but the car does not become stable there' \
    'negative already above 14.8 m/s'
ok $? "12: the car with feedback -0.3 is not stable above 53.8 m/s"
says 08 'at 25 m/s it starts at 39% of its steady value, well below 90%' \
    'a real tyre builds its force over about a relaxation length'
ok $? "08: front steer's Ay starts at 39% at 25 m/s; the jump is a tyre without lag"

# Item 17: Honda's curve as the simulator draws it.
says 01 'by at most 1.5 deg (at 6 deg of front steer); at 30 deg they steer 5.3 deg the other way'
ok $? "01 quotes the Honda curve's 1.5 deg in phase and 5.3 deg counter-phase"
never 01 'about 6 deg'
ok $? "01 no longer says about 6 deg"

# Item 18: the lateral acceleration's head start.
says 07 'What will the lateral-acceleration response time t90_Ay of the zero-sideslip car be' \
    'the simulation gives 0 s' 'above 90% already: t90_Ay is zero'
ok $? "07 asks for t90_Ay of zero sideslip and says why it is zero"

# Item 20: the smaller ones.
says 04 'The steady yaw rate, lateral acceleration and radius depend on the net steer angle' \
    'the sideslip does not'
ok $? "04: the net steer fixes r, Ay and R, not beta"
says 07 'Shibahata et al. found objectionably low, as the paper reports'
ok $? "07 attributes objectionably low to Shibahata et al."
grep -q 'proportional to df, to small-angle accuracy' "$LESSONDIR/13-manoeuvres.lesson"
ok $? "13: proportional to df only to small-angle accuracy"
says 01 "|k| > 1 is the formula's limit: real rear steer is a few degrees"
ok $? "01 remarks on |k| > 1"
says 02 'Bushes are one of the tools'
ok $? "02 no longer tunes the handling with the bushes alone"

# Item 5: a student sees what a check found, not its source; an author
# asks for the source with --verbose.
run -c 'lesson 01 2' -c 'answer 0.2' -c 'lesson next' -c 'lesson check'
! has 'let beta_k0' && ! has 'expect (1)' && ! has 'until:' &&
    ! has 'FAILED at' && has '  ok: simulated -0.8645; (1) gives -0.8645 (the same)' &&
    has '  not yet: |k| = 0.3861; wanted below 0.005' && ! has '0.3861 <'
ok $? "at the prompt a lesson's checks say what they found, without their source"
run --verbose -c 'lesson 01 2' -c 'answer 0.2' -c 'lesson next' -c 'lesson check'
has 'let beta_k0 = ' && has 'expect (1): beta_k0' && has 'until: abs(k) < 0.005' &&
    printf '%s\n' "$out" | grep -q 'FAILED at .*01-model\.lesson:[0-9]*: 0\.3861 < 0\.005'
ok $? "with --verbose they show as written, with the file and line of a failure"

# Self-referential checks carry no tag.
tagged=$(grep -hE '^expect \([0-9]+\).*(u == sqrt\(b\*Car_eff\*L/\(M\*a\)\)|radiustest_LR\(100\) == 0|k_at\(10000\) == 1/Q|k == 1/\(2\*Q - 1\)|k_at\(5\) == \(-b)' \
    "$LESSONDIR"/*.lesson)
[ -z "$tagged" ]
ok $? "checks of the simulator against its own formula cover nothing ($tagged)"
tap_done
