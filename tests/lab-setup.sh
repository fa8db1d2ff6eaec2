#!/bin/sh
# lab-setup.sh -- steerlab-lab-setup against a scratch root (--root): an
# instructor's box's owner, group and mode (and, as root, the spool box's
# and the helper's), the sshd block, a second run that changes
# nothing, --dry-run, --check and the drift it reports, and its refusals
# (a file it did not write, a box in use with other modes, bad names).
#
# As root (and not in a package build) it adds real groups and users: an
# instructor who is added to the box's group, and a student who, put in
# that group, is reported by --check and stops the set-up.  Otherwise the
# instructor is the user running the test and the box's group that user's
# own, and the tests of group membership skip.

. "${srcdir:-.}/tests/lib.sh"

: "${LAB_SETUP:=$(pwd)/admin/steerlab-lab-setup}"
R=$T/root
mkdir -p "$R"

# setup ARGS...: run the tool; leaves $out (stdout and stderr) and $rc.
setup() {
	"$LAB_SETUP" --root "$R" "$@" >"$T/out" 2>&1
	rc=$?
	out=$(cat "$T/out")
}

# state PATH: owner:group and octal mode.
state() {
	stat -c '%U:%G %a' "$1" 2>/dev/null
}

made_users=
made_groups=
cleanup() {
	for u in $made_users; do userdel "$u" 2>/dev/null; done
	for g in $made_groups; do groupdel "$g" 2>/dev/null; done
	rm -rf "$T"
}
trap cleanup EXIT

if system_root && command -v useradd >/dev/null 2>&1; then
	real=1
	students=slabs$$
	group=slabg$$
	instructor=slabi$$
	student=slabt$$
	groupadd "$students" && made_groups="$students"
	groupadd "$group" && made_groups="$made_groups $group"
	useradd -M -N -g "$students" -s /bin/sh "$student" &&
	    made_users="$student"
	useradd -M -N -g users -s /bin/sh "$instructor" &&
	    made_users="$made_users $instructor"
	check "real groups and users are added" sh -c \
	    'id "$1" >/dev/null && id "$2" >/dev/null' sh "$student" "$instructor"
else
	real=
	instructor=$(id -un)
	group=$(id -gn)
	# A group the user is not in, for the students.
	students=
	for g in nogroup nobody users; do
		if getent group "$g" >/dev/null &&
		    ! id -Gn | tr ' ' '\n' | grep -qx "$g"; then
			students=$g
			break
		fi
	done
	if [ -z "$students" ]; then
		echo "1..0 # SKIP no group found that the user is not in"
		exit 0
	fi
fi
box=/srv/steerlab/handin
dropin=$R/etc/ssh/sshd_config.d/steerlab.conf
args="--box $box --group $group $students $instructor"

# ------------------------------------------------------------ --dry-run
setup --dry-run $args
check "--dry-run succeeds" [ "$rc" -eq 0 ]
check "--dry-run says it would create the box" has "would create $box ($instructor:$group, mode 3733)"
check "--dry-run shows the sshd block" has "Match Group $students"
check "--dry-run changes nothing" [ -z "$(ls -A "$R")" ]
if [ -n "$real" ]; then
	check "--dry-run says it would add the instructor to the group" \
	    has "would add $instructor to group $group"
	check "--dry-run adds no one to the group" sh -c \
	    '! id -Gn "$1" | tr " " "\n" | grep -qx "$2"' sh "$instructor" "$group"
fi

# --------------------------------------------------------------- set-up
setup $args
check "the set-up succeeds" [ "$rc" -eq 0 ]
[ "$rc" -eq 0 ] || diag "$out"
check "it says it created the box" has "$box: created ($instructor:$group, mode 3733)"
check "the box is the instructor's and the group's, mode 3733" \
    [ "$(state "$R$box")" = "$instructor:$group 3733" ]
check "it says it wrote the sshd block" has "/etc/ssh/sshd_config.d/steerlab.conf: written"
check "the block matches the students' group" \
    grep -qx "Match Group $students" "$dropin"
check "the block forces steerlab in restricted mode" \
    grep -Eqx "	ForceCommand /.*/steerlab --restricted" "$dropin"
check "the block names the box for hand-ins" \
    grep -qx "	SetEnv STEERLAB_HANDIN=$box" "$dropin"
for o in "DisableForwarding yes" "AllowTcpForwarding no" "X11Forwarding no" \
    "AllowAgentForwarding no" "PermitTunnel no" "MaxSessions 1"; do
	check "the block sets $o" grep -qx "	$o" "$dropin"
done
check "the block is mode 0644" [ "$(stat -c %a "$dropin")" = 644 ]
made=$(find "$R" -path '*/lib/steerlab/made' | head -n 1)
check "the directories made are noted for the purge, parents first" sh -c \
    '[ "$(cat "$1")" = "$(printf "/srv\n/srv/steerlab\n/srv/steerlab/handin")" ]' \
    sh "${made:-/nonexistent}"
if [ -n "$real" ]; then
	check "the instructor is added to the box's group" \
	    has "added $instructor to group $group"
	check "the instructor is in the group" sh -c \
	    'id -Gn "$1" | tr " " "\n" | grep -qx "$2"' sh "$instructor" "$group"
fi

# sshd takes the block (where sshd is installed).
if [ -x /usr/sbin/sshd ] && command -v ssh-keygen >/dev/null 2>&1 &&
    [ "$(id -u)" = 0 ]; then
	ssh-keygen -q -t ed25519 -N '' -f "$T/hostkey" >/dev/null
	printf 'HostKey %s\nInclude %s\n' "$T/hostkey" "$dropin" >"$T/sshd_config"
	mkdir -p /run/sshd
	check "sshd -t accepts the block" /usr/sbin/sshd -t -f "$T/sshd_config"
else
	echo "ok $((TAP_N + 1)) - sshd -t accepts the block # SKIP needs sshd and root"
	TAP_N=$((TAP_N + 1))
fi

# ------------------------------------------------------------ idempotent
sum1=$(cd "$R" && find . -exec stat -c '%n %U:%G %a %Y' {} + | sort; cat "$dropin")
setup $args
check "a second run succeeds" [ "$rc" -eq 0 ]
check "a second run finds the box unchanged" has "$box: unchanged"
check "a second run finds the sshd block unchanged" has "steerlab.conf: unchanged"
check "a second run says of nothing that it was made or written" sh -c \
    '! printf "%s\n" "$1" | grep -Eq "created|written|added|rewritten"' sh "$out"
sum2=$(cd "$R" && find . -exec stat -c '%n %U:%G %a %Y' {} + | sort; cat "$dropin")
check "a second run changes no file" [ "$sum1" = "$sum2" ]

# ---------------------------------------------------------------- --check
setup --check $args
check "--check finds no difference after the set-up" [ "$rc" -eq 0 ]
check "--check says so" has "no difference"

chmod 00777 "$R$box"
setup --check $args
check "--check fails on a box whose mode drifted" [ "$rc" -eq 1 ]
check "--check names the mode and the fix" \
    has "$box is $instructor:$group, mode 777, not $instructor:$group, mode 3733: chown $instructor:$group $box && chmod 3733 $box"
check "--check changes nothing" [ "$(state "$R$box")" = "$instructor:$group 777" ]

# An empty box is put right; one holding hand-ins is refused.
setup $args
check "the set-up puts an empty drifted box right" sh -c \
    '[ "$1" -eq 0 ] && [ "$(stat -c %a "$2")" = 3733 ]' sh "$rc" "$R$box"
check "it says what it changed" has "changed from $instructor:$group, mode 777 to"
chmod 00777 "$R$box"
: >"$R$box/alice-00-lessons.md"
setup $args
check "a drifted box holding hand-ins is refused" [ "$rc" -eq 2 ]
check "the refusal names the fix" has "holds files and is $instructor:$group, mode 777"
check "the refused box is left as it was" [ "$(state "$R$box")" = "$instructor:$group 777" ]
rm -f "$R$box/alice-00-lessons.md"
chmod 3733 "$R$box"

# ------------------------------------------------------------- the block
cp "$dropin" "$T/ours"
printf '\tPermitTTY no\n' >>"$dropin"
setup --check $args
check "--check finds an edited block" sh -c \
    '[ "$1" -eq 1 ] && printf "%s\n" "$2" | grep -q "is not what"' sh "$rc" "$out"
setup $args
check "the set-up rewrites its own edited block" sh -c \
    '[ "$1" -eq 0 ] && cmp -s "$2" "$3"' sh "$rc" "$dropin" "$T/ours"
check "it says it rewrote it" has "steerlab.conf: rewritten"

printf 'Match User bob\n\tForceCommand /bin/true\n' >"$dropin"
cp "$dropin" "$T/theirs"
setup $args
check "a block it did not write is refused" [ "$rc" -eq 2 ]
check "the refusal says why" has "was not written by steerlab-lab-setup: refusing to touch it"
check "the block it did not write is left as it was" cmp -s "$dropin" "$T/theirs"
setup --check $args
check "--check names the block it did not write" sh -c \
    '[ "$1" -eq 1 ] && printf "%s\n" "$2" | grep -q "was not written by"' sh "$rc" "$out"
cp "$T/ours" "$dropin"

# A block that Include does not reach.
mkdir -p "$R/etc/ssh"
printf 'PasswordAuthentication no\n' >"$R/etc/ssh/sshd_config"
setup --check $args
check "--check names an sshd_config without the Include" sh -c \
    '[ "$1" -eq 1 ] && printf "%s\n" "$2" | grep -q "does not include"' sh "$rc" "$out"
printf 'Include /etc/ssh/sshd_config.d/*.conf\nPasswordAuthentication no\n' \
    >"$R/etc/ssh/sshd_config"
setup --check $args
check "--check accepts an sshd_config with the Include" [ "$rc" -eq 0 ]

# ------------------------------------------------------ a course's lessons
course=/srv/steerlab/course
setup --lessons $course/ $args
check "--lessons makes the course's directory, the instructor's, 2775" sh -c \
    '[ "$1" -eq 0 ] && [ "$(stat -c "%U:%G %a" "$2")" = "$3:$4 2775" ]' \
    sh "$rc" "$R$course" "$instructor" "$group"
check "it says it created it" has "$course: created ($instructor:$group, mode 2775)"
check "the block gives the students' sessions the lessons too" \
    grep -qx "	SetEnv STEERLAB_HANDIN=$box STEERLAB_LESSONS=$course" "$dropin"
check "the course's directory is noted for the purge" \
    grep -qxF "$course" "${made:-/nonexistent}"
setup --check --lessons $course $args
check "--check finds the course's directory as set up" [ "$rc" -eq 0 ]
chmod 00700 "$R$course"
setup --check --lessons $course $args
check "--check names a course directory the students cannot read" sh -c \
    '[ "$1" -eq 1 ] && printf "%s\n" "$2" | grep -q "mode 700, not $3:$4, mode 2775: chown"' \
    sh "$rc" "$out" "$instructor" "$group"
chmod 2775 "$R$course"
setup --lessons course $args
check "a relative --lessons is refused" sh -c \
    '[ "$1" -eq 2 ] && printf "%s\n" "$2" | grep -q -- "--lessons: \"course\" is not an absolute path"' sh "$rc" "$out"
setup --lessons $box $args
check "lessons in the hand-in box are refused" sh -c \
    '[ "$1" -eq 2 ] && printf "%s\n" "$2" | grep -q "cannot be in the hand-in box"' sh "$rc" "$out"
setup $args
check "without --lessons the block names the box alone again" \
    grep -qx "	SetEnv STEERLAB_HANDIN=$box" "$dropin"

# ------------------------------------------------------------- refusals
setup --box $box "bad name" "$instructor"
check "a bad group name is refused" sh -c \
    '[ "$1" -eq 2 ] && printf "%s\n" "$2" | grep -q "is not a group name"' sh "$rc" "$out"
setup --box srv/box --group "$group" "$students" "$instructor"
check "a relative box is refused" sh -c \
    '[ "$1" -eq 2 ] && printf "%s\n" "$2" | grep -q "is not an absolute path"' sh "$rc" "$out"
setup --box '/srv/a box' --group "$group" "$students" "$instructor"
check "a box with a space is refused" [ "$rc" -eq 2 ]
setup --box $box "nosuchgroup$$" "$instructor"
check "a missing students' group is refused" sh -c \
    '[ "$1" -eq 2 ] && printf "%s\n" "$2" | grep -q "no group"' sh "$rc" "$out"
setup --box $box --group "$group" "$students" "nosuchuser$$"
check "a missing instructor is refused" sh -c \
    '[ "$1" -eq 2 ] && printf "%s\n" "$2" | grep -q "no user"' sh "$rc" "$out"
mkdir -p "$R/srv/real"
ln -s real "$R/srv/link"
setup --box /srv/link --group "$group" "$students" "$instructor"
check "a box that is a symbolic link is refused" sh -c \
    '[ "$1" -eq 2 ] && [ -z "$(ls -A "$2")" ]' sh "$rc" "$R/srv/real"
setup --bogus $args
check "an unknown option is refused" sh -c \
    '[ "$1" -eq 2 ] && printf "%s\n" "$2" | grep -q "unknown option: --bogus"' sh "$rc" "$out"

# ---------------------------------------------------- students and group
if [ -n "$real" ]; then
	usermod -a -G "$group" "$student"
	setup --check $args
	check "--check names a student in the box's group" sh -c \
	    '[ "$1" -eq 1 ] && printf "%s\n" "$2" |
	    grep -q "student $3 is in group $4, which reads every hand-in: gpasswd -d $3 $4"' \
	    sh "$rc" "$out" "$student" "$group"
	rm -rf "$R/srv" "$R/etc"
	setup $args
	check "the set-up stops while a student is in the box's group" sh -c \
	    '[ "$1" -eq 2 ] && [ ! -e "$2/srv" ] && [ ! -e "$2/etc" ]' sh "$rc" "$R"
	gpasswd -d "$student" "$group" >/dev/null 2>&1
	setup --box $box --group "$group" "$students" "$student"
	check "a student as the instructor is refused" sh -c \
	    '[ "$1" -eq 2 ] && printf "%s\n" "$2" | grep -q "is in group"' sh "$rc" "$out"
	# The spool box: root's and the group's, 1770, written only by the
	# helper, whose mode --check looks at too.
	rm -rf "$R/srv" "$R/etc" "$R/usr"
	setup --group "$group" "$students" "$instructor"
	spool=$(printf '%s\n' "$out" | sed -n 's/.*: \(\/.*\): created (root:.*/\1/p')
	check "the spool box is the default, root's and the group's, 1770" sh -c \
	    '[ "$1" -eq 0 ] && [ -n "$2" ] && [ "$(stat -c "%U:%G %a" "$3$2")" = "root:$4 1770" ]' \
	    sh "$rc" "$spool" "$R" "$group"
	check "the set-up warns of a helper that is not set-group-ID" \
	    has "not root:$group, mode 2755: hand-ins to"
	check "the block names the spool box for hand-ins" \
	    grep -qx "	SetEnv STEERLAB_HANDIN=$spool" "$dropin"
	setup --check --group "$group" "$students" "$instructor"
	check "--check names the helper's mode and the fix" sh -c \
	    '[ "$1" -eq 1 ] && printf "%s\n" "$2" | grep -q "dpkg-statoverride --update --add root $3 2755"' \
	    sh "$rc" "$out" "$group"
	helper=$(printf '%s\n' "$out" | sed -n 's/.*differs: \(\/[^ ]*\) is .*2755.*/\1/p')
	mkdir -p "$R${helper%/*}" && : >"$R$helper" &&
	    chown "root:$group" "$R$helper" && chmod 2755 "$R$helper"
	setup --check --group "$group" "$students" "$instructor"
	check "--check accepts a set-group-ID helper" [ "$rc" -eq 0 ]
	chmod 00775 "$R$spool"
	setup --check --group "$group" "$students" "$instructor"
	check "--check names a spool box whose mode drifted" sh -c \
	    '[ "$1" -eq 1 ] && printf "%s\n" "$2" | grep -q "mode 775, not root:$3, mode 1770"' \
	    sh "$rc" "$out" "$group"
else
	for t in "--check names a student in the box's group" \
	    "the set-up stops while a student is in the box's group" \
	    "a student as the instructor is refused" \
	    "the spool box is the default, root's and the group's, 1770" \
	    "the set-up warns of a helper that is not set-group-ID" \
	    "the block names the spool box for hand-ins" \
	    "--check names the helper's mode and the fix" \
	    "--check accepts a set-group-ID helper" \
	    "--check names a spool box whose mode drifted"; do
		TAP_N=$((TAP_N + 1))
		echo "ok $TAP_N - $t # SKIP needs root to add groups and users (and not a package build)"
	done
fi

tap_done
