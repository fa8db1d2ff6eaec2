#!/bin/sh
# ssh-lab.sh -- a lab session over a real ssh connection: OpenSSH's sshd
# on 127.0.0.1 on a free port, an unprivileged test user whose
# ForceCommand is steerlab --restricted, ssh -tt from a tmux pane, a value
# edited in the full screen, then the ssh client killed (a dropped link).
# steerlab --resume as that user must bring the value back, and the
# session must have written nothing outside the user's state directory.
# Then, over ssh without a terminal, the user hands lesson 00 in to the
# hand-in box that sshd's SetEnv names.
#
# It needs root (to start sshd and add the user); without root it skips.
# When sshd or ssh is missing it installs openssh-server and
# openssh-client with apt-get, without starting the system's ssh service.

. "${srcdir:-.}/tests/lib.sh"

if ! system_root; then
	echo "1..0 # SKIP needs root to start sshd and add a test user (and not a package build)"
	exit 0
fi
if ! command -v tmux >/dev/null 2>&1; then
	echo "1..0 # SKIP tmux is not installed"
	exit 0
fi

# Install OpenSSH when it is missing; policy-rc.d keeps the package from
# starting the system's sshd.
if [ ! -x /usr/sbin/sshd ] || ! command -v ssh >/dev/null 2>&1; then
	rcd=
	if [ ! -e /usr/sbin/policy-rc.d ]; then
		printf '#!/bin/sh\nexit 101\n' >/usr/sbin/policy-rc.d
		chmod 755 /usr/sbin/policy-rc.d
		rcd=1
	fi
	DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
	    --no-install-recommends openssh-server openssh-client \
	    >"$T/apt.log" 2>&1 ||
	    { apt-get update -qq >/dev/null 2>&1 &&
	    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
	    --no-install-recommends openssh-server openssh-client \
	    >"$T/apt.log" 2>&1; }
	[ -n "$rcd" ] && rm -f /usr/sbin/policy-rc.d
fi
check "OpenSSH is installed" [ -x /usr/sbin/sshd ]
[ -x /usr/sbin/sshd ] || { diag "$(tail -n 5 "$T/apt.log")"; tap_done; exit; }

# wait_pane TEXT: poll the pane until it shows TEXT, 20 s at most.
wait_pane() {
	deadline=$(($(date +%s) + 20))
	while [ "$(date +%s)" -lt "$deadline" ]; do
		tmux -L "$sock" capture-pane -p 2>/dev/null | grep -qF -- "$1" &&
		    return 0
		sleep 0.1
	done
	return 1
}

user=slab$$
uhome=/tmp/steerlab-ssh-home.$$
bindir=/tmp/steerlab-ssh-bin.$$
sshdir=$T/sshd
sock=steerlab-ssh-$$
box=/tmp/steerlab-ssh-box.$$
sshd_pid=
spid=
cleanup() {
	tmux -L "$sock" kill-server 2>/dev/null
	[ -n "$sshd_pid" ] && kill "$sshd_pid" 2>/dev/null
	[ -n "$spid" ] && kill -KILL "$spid" 2>/dev/null
	userdel "$user" 2>/dev/null
	rm -rf "$uhome" "$bindir" "$box" "$T"
}
trap cleanup EXIT

# The user, with a home of its own and a copy of steerlab it can run.
mkdir -p "$uhome/.ssh" "$bindir" "$sshdir" "$box"
chmod 1733 "$box"
useradd -M -d "$uhome" -s /bin/sh "$user" 2>"$T/useradd.err"
check "a test user is added" sh -c 'id -u "$1" >/dev/null' sh "$user"
usermod -p '*' "$user"		# not locked, and no password to log in with
cp "$STEERLAB" "$bindir/steerlab"
cp -R "$LESSONDIR" "$bindir/lessons"
chmod 755 "$bindir" "$bindir/steerlab"
chmod -R a+rX "$bindir/lessons"
ssh-keygen -q -t ed25519 -N '' -f "$sshdir/host" >/dev/null
ssh-keygen -q -t ed25519 -N '' -f "$sshdir/client" >/dev/null
cp "$sshdir/client.pub" "$uhome/.ssh/authorized_keys"
chown -R "$user:" "$uhome"
chmod 700 "$uhome" "$uhome/.ssh"
chmod 600 "$uhome/.ssh/authorized_keys"

# sshd on the loopback address, on the first free port from a few tried.
mkdir -p /run/sshd
port=
for p in $((20000 + $$ % 20000)) $((21000 + $$ % 20000)) \
    $((22000 + $$ % 20000)) $((23000 + $$ % 20000)); do
	cat >"$sshdir/config" <<EOF
ListenAddress 127.0.0.1
Port $p
HostKey $sshdir/host
PidFile $sshdir/pid
AuthorizedKeysFile .ssh/authorized_keys
PubkeyAuthentication yes
PasswordAuthentication no
KbdInteractiveAuthentication no
UsePAM no
AllowUsers $user
PermitRootLogin no
X11Forwarding no
AllowTcpForwarding no
PermitUserEnvironment no
SetEnv STEERLAB_HANDIN=$box STEERLAB_LESSONS=$bindir/lessons
ForceCommand env LC_ALL=C.UTF-8 $bindir/steerlab --restricted
EOF
	/usr/sbin/sshd -D -e -f "$sshdir/config" 2>"$sshdir/log" &
	sshd_pid=$!
	deadline=$(($(date +%s) + 10))
	until grep -q 'Server listening' "$sshdir/log" ||
	    ! kill -0 "$sshd_pid" 2>/dev/null ||
	    [ "$(date +%s)" -ge "$deadline" ]; do
		sleep 0.1
	done
	if grep -q 'Server listening' "$sshdir/log"; then
		port=$p
		break
	fi
	kill "$sshd_pid" 2>/dev/null
	reap "$sshd_pid"
	sshd_pid=
done
check "sshd listens on 127.0.0.1" [ -n "$port" ]
[ -n "$port" ] || { diag "$(cat "$sshdir/log")"; tap_done; exit; }

# Files of the user's anywhere it may write, changed since the log-in.
userfiles() {
	find /tmp /var/tmp /dev/shm -xdev -user "$user" -newer "$T/start" \
	    2>/dev/null | sort -u
}
: >"$T/start"

# The student logs in from a terminal: ssh -tt in a tmux pane.
tmux -L "$sock" -f /dev/null new-session -d -x 80 -y 24 \
    "exec env TERM=xterm-256color ssh -tt -p $port -i $sshdir/client \
    -o StrictHostKeyChecking=no -o UserKnownHostsFile=/dev/null \
    -o LogLevel=ERROR -o BatchMode=yes $user@127.0.0.1"
ssh_pid=$(tmux -L "$sock" display-message -p '#{pane_pid}')
check "the full screen comes up over ssh" \
    wait_pane "u 25 m/s"
tmux -L "$sock" send-keys ':' 'set u 27.5' Enter
check "the edited value shows in the title bar" \
    wait_pane "u 27.5 m/s"
spid=$(pgrep -u "$user" -x steerlab | head -n 1)
check "steerlab runs as the test user" [ -n "$spid" ]

# The link drops: the client dies without a word to the server.
kill -KILL "$ssh_pid"
deadline=$(($(date +%s) + 15))
while [ -n "$spid" ] && kill -0 "$spid" 2>/dev/null &&
    [ "$(date +%s)" -lt "$deadline" ]; do
	sleep 0.1
done
check "steerlab ends when the connection drops" sh -c \
    '[ -n "$1" ] && ! kill -0 "$1" 2>/dev/null' sh "$spid"
state=$uhome/.local/state/steerlab
check "the session was saved in the user's state directory" \
    [ -f "$state/resume.state" ]
check "the save belongs to the user, mode 0600" sh -c \
    '[ "$(stat -c %U:%a "$1" 2>/dev/null)" = "$2:600" ]' \
    sh "$state/resume.state" "$user"

# Nothing outside the state directory (its parents may be created).
userfiles >"$T/files"
check "the session wrote nothing outside the state directory" sh -c '
    while read -r f; do
	case $f in
	"$1"|"$1"/*) ;;
	"$2"|"$2"/.local|"$2"/.local/state) [ -d "$f" ] || exit 1 ;;
	*) echo "written: $f"; exit 1 ;;
	esac
    done <"$3"' sh "$state" "$uhome" "$T/files"

# The student logs in again: --resume, restricted, brings the value back.
out=$(runuser -u "$user" -- env -i HOME="$uhome" LC_ALL=C.UTF-8 \
    "$bindir/steerlab" --restricted --resume -c 'show u' 2>"$T/err")
check "--resume as the user, restricted, brings u back" has "u = 27.5 m/s"
err=$(cat "$T/err")
[ -n "$err" ] && diag "$err"

# Over ssh without a terminal, the student plays lesson 00, answering its
# question and its prediction, and hands it in to the box that sshd's
# SetEnv names.
printf 'lesson 00\nlesson next\nlesson next\nanswer 145.5\nanswer 150\nlesson next\nlesson solve\nlesson next\nhandin 00\n' |
    ssh -p "$port" -i "$sshdir/client" -o StrictHostKeyChecking=no \
    -o UserKnownHostsFile=/dev/null -o LogLevel=ERROR -o BatchMode=yes \
    "$user@127.0.0.1" >"$T/handin.out" 2>&1
check "over ssh the student hands lesson 00 in" \
    grep -q "handed in as $user-00-lessons-" "$T/handin.out"
f=$(ls "$box" 2>/dev/null | head -n 1)
check "the hand-in is the student's, mode 0600, in the box" sh -c \
    '[ "$(stat -c %U:%a "$1" 2>/dev/null)" = "$2:600" ]' sh "$box/$f" "$user"
run --class "$box"
check "--class shows the student with steps and checks" sh -c \
    'printf "%s\n" "$1" | grep -qE "^$2 +[0-9]+/[0-9]+ [0-9]+/[0-9]+"' sh "$out" "$user"

tap_done
