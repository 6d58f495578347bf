#!/usr/bin/env bash
# A one-node Slurm of this machine, for trying slurm.sbatch before a real cluster: munged,
# slurmctld and slurmd (Debian: munge, slurmctld, slurmd, slurm-client) configured and run as
# this user in a temporary folder, COMMAND run with SLURM_CONF pointing at it, then everything
# stopped and removed, whatever happens. Nothing outside the folder is touched.
#   bash slurm-one-node.sh [COMMAND [ARGS...]]    (default COMMAND: an interactive shell)
# e.g. from the folder of a scene:
#   bash /usr/share/kyvadlo/recipes/slurm-one-node.sh bash -c \
#     'jid=$(sbatch --parsable --array=1-4 /usr/share/kyvadlo/recipes/slurm.sbatch scene.toml 4 out) &&
#      sbatch --wait --dependency=afterok:$jid /usr/share/kyvadlo/recipes/slurm.sbatch scene.toml 4 out'
# Exits with COMMAND's status; 1 when the cluster does not come up (saying why).
set -u
for c in munged mungekey slurmctld slurmd sbatch sinfo; do
    command -v "$c" >/dev/null || { echo "slurm-one-node: $c is not installed (Debian: munge, slurmctld, slurmd, slurm-client)" >&2; exit 1; }
done

cluster=$(mktemp -d /tmp/kyvadlo-slurm.XXXXXX)
chmod 755 "$cluster"
stop() {
    # Each daemon by the pid its own pid file names; then the folder.
    local f
    for f in "$cluster/slurmd.pid" "$cluster/slurmctld.pid" "$cluster/munge/munged.pid"; do
        [ -s "$f" ] && kill "$(cat "$f")" 2>/dev/null
    done
    sleep 1
    for f in "$cluster/slurmd.pid" "$cluster/slurmctld.pid" "$cluster/munge/munged.pid"; do
        [ -s "$f" ] && kill -9 "$(cat "$f")" 2>/dev/null
    done
    rm -rf "$cluster"
}
trap stop EXIT
trap 'exit 1' INT TERM
fail() { echo "slurm-one-node: $*" >&2; exit 1; }

# munge: a fresh key, its socket and files in the temporary folder.
mkdir -p "$cluster/munge" && chmod 700 "$cluster/munge"
mungekey --create --keyfile="$cluster/munge/munge.key" --bits=1024 >/dev/null 2>&1 || fail "mungekey failed"
chmod 400 "$cluster/munge/munge.key"
munged --force --socket="$cluster/munge/munge.socket" --key-file="$cluster/munge/munge.key" --pid-file="$cluster/munge/munged.pid" \
       --log-file="$cluster/munge/munged.log" --seed-file="$cluster/munge/munged.seed" 2>"$cluster/munged.err" \
    || fail "munged did not start: $(cat "$cluster/munged.err" "$cluster/munge/munged.log" 2>/dev/null)"

# Slurm: this machine alone (reached at 127.0.0.1, so its name need not resolve), no cgroups, no
# accounting; ports picked at random so that a second cluster on the same machine does not collide.
host=$(hostname -s)
user=$(id -un)
port=$((20000 + RANDOM % 20000))
mkdir -p "$cluster/state" "$cluster/spool"
cat >"$cluster/slurm.conf" <<EOF
ClusterName=kyvadlo-try
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
AuthInfo=socket=$cluster/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$cluster/state
SlurmdSpoolDir=$cluster/spool
SlurmctldPidFile=$cluster/slurmctld.pid
SlurmdPidFile=$cluster/slurmd.pid
SlurmctldLogFile=$cluster/slurmctld.log
SlurmdLogFile=$cluster/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
MinJobAge=600
$(slurmd -C | head -1) NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=try Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$cluster/slurm.conf
slurmctld -i 2>"$cluster/slurmctld.err" || fail "slurmctld did not start: $(cat "$cluster/slurmctld.err" "$cluster/slurmctld.log")"
slurmd 2>"$cluster/slurmd.err" || fail "slurmd did not start: $(cat "$cluster/slurmd.err" "$cluster/slurmd.log")"
deadline=$((SECONDS + 30))
until sinfo -h -N -o %t 2>/dev/null | grep -Eq '^(idle|mix|alloc)'; do
    [ $SECONDS -lt $deadline ] || fail "the node did not come up: $(sinfo -N 2>&1; tail -n 5 "$cluster/slurmctld.log" "$cluster/slurmd.log")"
    sleep 0.5
done
# The logs, for a command that wants to show them when a job fails.
export KYVADLO_SLURM_LOGS=$cluster
if [ $# -eq 0 ]; then set -- "${SHELL:-bash}"; fi
"$@"
