#!/usr/bin/env bash
#------------------------------------------------------------------------------
# localSlurm.sh: a single-node Slurm cluster on localhost for the test of
# `demCore calibrate --emit slurm` (testSlurmCampaign, label long).
#   localSlurm.sh start STATE   install slurmctld, slurmd, slurm-client and
#                               munge from Debian 12 if missing (apt-get, as
#                               root), write STATE/slurm.conf and a munge key,
#                               start munged, slurmctld and slurmd with every
#                               file in STATE, wait until the node is idle;
#                               prints the line SLURM_CONF=STATE/slurm.conf
#   localSlurm.sh stop STATE    stop the daemons started by `start` (their
#                               pid files in STATE), and only those
# CHOICE: nothing of the system's Slurm or munge set-up is used or changed
# (/etc/slurm, /etc/munge, /run/munge): the daemons read STATE/slurm.conf
# (SLURM_CONF), the key STATE/munge.key and the socket STATE/munge.socket
# (AuthInfo/CredType socket=), so the test runs beside a site's own cluster.
# No cgroups (containers lack them): proctrack/linuxproc, task/none, no
# accounting (squeue and scontrol only, no sacct). Traffic only on localhost.
#------------------------------------------------------------------------------
set -euo pipefail

say() { printf 'localSlurm: %s\n' "$*" >&2; }
die() { printf 'localSlurm: ERROR: %s\n' "$*" >&2; exit 1; }

[ $# -eq 2 ] || die "usage: $0 start|stop STATE_DIR"
action=$1
state=$(mkdir -p "$2" && cd "$2" && pwd)

asRoot() {
    if [ "$(id -u)" -eq 0 ]; then "$@"
    elif command -v sudo >/dev/null; then sudo "$@"
    else die "need root (or sudo) to run: $*"
    fi
}

stopPid() {
    local f=$1 pid
    [ -f "$f" ] || return 0
    pid=$(cat "$f")
    if [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null; then
        kill "$pid" 2>/dev/null || true
        for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
        kill -0 "$pid" 2>/dev/null && kill -9 "$pid" 2>/dev/null || true
    fi
    rm -f "$f"
}

if [ "$action" = stop ]; then
    stopPid "$state/slurmd.pid"
    stopPid "$state/slurmctld.pid"
    stopPid "$state/munged.pid"
    say "stopped the daemons of $state"
    exit 0
fi
[ "$action" = start ] || die "unknown action '$action' (allowed: start, stop)"

# 1. packages (Debian 12: slurm-wlm 22.05, munge 0.5.15)
packages=(slurmctld slurmd slurm-client munge)
missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" \
        || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    say "installing: ${missing[*]}"
    asRoot apt-get update -qq || die "apt-get update failed"
    asRoot env DEBIAN_FRONTEND=noninteractive \
        apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null \
        || die "apt-get install failed for: ${missing[*]}"
fi
for b in munged slurmctld slurmd sbatch squeue scontrol sinfo; do
    command -v "$b" >/dev/null || [ -x "/usr/sbin/$b" ] || die "'$b' not found after installing ${packages[*]}"
done
PATH=$PATH:/usr/sbin

# 2. munge: a key of our own, a socket of our own
mkdir -p "$state/spool/ctld" "$state/spool/d" "$state/munge"
chmod 700 "$state/munge"
if [ ! -f "$state/munge.key" ]; then
    dd if=/dev/urandom of="$state/munge.key" bs=1024 count=1 status=none
fi
chmod 400 "$state/munge.key"
stopPid "$state/munged.pid"
# --force: as root, and in a state folder that need not be root-only up to /
munged --force --key-file="$state/munge.key" --socket="$state/munge.socket" \
    --pid-file="$state/munged.pid" --log-file="$state/munged.log" \
    --seed-file="$state/munge/seed" \
    || die "munged did not start: $(tail -5 "$state/munged.log" 2>/dev/null)"

# 3. slurm.conf for localhost
user=$(id -un)
cat > "$state/slurm.conf" <<CONF
# written by localSlurm.sh (test of demCore calibrate --emit slurm)
ClusterName=demcoretest
SlurmctldHost=localhost
SlurmUser=$user
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$state/munge.socket
CredType=cred/munge
StateSaveLocation=$state/spool/ctld
SlurmdSpoolDir=$state/spool/d
SlurmctldPidFile=$state/slurmctld.pid
SlurmdPidFile=$state/slurmd.pid
SlurmctldLogFile=$state/slurmctld.log
SlurmdLogFile=$state/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
ReturnToService=2
MinJobAge=600
MpiDefault=none
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$state/slurm.conf"

# 4. the daemons (each backgrounds itself and writes its pid file)
stopPid "$state/slurmd.pid"
stopPid "$state/slurmctld.pid"
slurmctld -c -f "$SLURM_CONF" \
    || die "slurmctld did not start: $(tail -20 "$state/slurmctld.log" 2>/dev/null)"
slurmd -N localhost -f "$SLURM_CONF" \
    || die "slurmd did not start: $(tail -20 "$state/slurmd.log" 2>/dev/null)"
for _ in $(seq 60); do
    s=$(sinfo -h -N -o '%T' 2>/dev/null | head -1)
    [ "$s" = idle ] && break
    sleep 1
done
[ "$s" = idle ] || die "node localhost not idle after 60 s (state '$s'); logs:
$(tail -20 "$state/slurmctld.log" 2>/dev/null)
$(tail -20 "$state/slurmd.log" 2>/dev/null)"
say "single-node cluster up ($(nproc) CPUs), state in $state"
echo "SLURM_CONF=$SLURM_CONF"
