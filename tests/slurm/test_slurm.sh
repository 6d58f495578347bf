#!/usr/bin/env bash
# recipes/slurm.sbatch under a real Slurm: a one-node cluster of this machine (munged,
# slurmctld, slurmd from Debian's packages) configured and run in a temporary folder, stopped on
# exit whatever happens. Submits a small animation and a small flip-map figure as job arrays of
# shards, each with its dependent merge job, waits (bounded), and checks that the merged outputs
# have the bytes of single renders.
# Usage: KYVADLO=build/ci/src/kyvadlo bash tests/slurm/test_slurm.sh
set -u
src=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
k=$(realpath "${KYVADLO:-$src/build/ci/src/kyvadlo}")
limit=${KYVADLO_SLURM_TIMEOUT:-180}  # seconds for all jobs together
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }

for c in munged mungekey slurmctld slurmd sbatch scontrol; do
    command -v "$c" >/dev/null || { echo "FAIL: $c is not installed (scripts/setup.sh installs munge, slurmctld, slurmd, slurm-client)"; exit 1; }
done

tmp=$(mktemp -d /tmp/kyvadlo-slurm.XXXXXX)
chmod 755 "$tmp"
stop() {
    # Each daemon by the pid its own pid file names; then the folder.
    local f
    for f in "$tmp/slurmd.pid" "$tmp/slurmctld.pid" "$tmp/munge/munged.pid"; do
        [ -s "$f" ] && kill "$(cat "$f")" 2>/dev/null
    done
    sleep 1
    for f in "$tmp/slurmd.pid" "$tmp/slurmctld.pid" "$tmp/munge/munged.pid"; do
        [ -s "$f" ] && kill -9 "$(cat "$f")" 2>/dev/null
    done
    rm -rf "$tmp"
}
trap stop EXIT
trap 'exit 1' INT TERM

# munge: a fresh key, its socket and files in the temporary folder.
mkdir -p "$tmp/munge" && chmod 700 "$tmp/munge"
mungekey --create --keyfile="$tmp/munge/munge.key" --bits=1024 >/dev/null 2>&1 || { echo "FAIL: mungekey"; exit 1; }
chmod 400 "$tmp/munge/munge.key"
munged --force --socket="$tmp/munge/munge.socket" --key-file="$tmp/munge/munge.key" --pid-file="$tmp/munge/munged.pid" \
       --log-file="$tmp/munge/munged.log" --seed-file="$tmp/munge/munged.seed" 2>"$tmp/munged.err" \
    || { echo "FAIL: munged did not start: $(cat "$tmp/munged.err" "$tmp/munge/munged.log" 2>/dev/null)"; exit 1; }

# Slurm: this machine alone (reached at 127.0.0.1, so its name need not resolve), no cgroups, no
# accounting; ports picked at random so that a second run on the same machine does not collide.
host=$(hostname -s)
user=$(id -un)
port=$((20000 + RANDOM % 20000))
mkdir -p "$tmp/state" "$tmp/spool" "$tmp/logs"
cat >"$tmp/slurm.conf" <<EOF
ClusterName=kyvadlo-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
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
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$tmp/slurm.conf
slurmctld -i 2>"$tmp/slurmctld.err" || { echo "FAIL: slurmctld did not start: $(cat "$tmp/slurmctld.err" "$tmp/slurmctld.log")"; exit 1; }
slurmd 2>"$tmp/slurmd.err" || { echo "FAIL: slurmd did not start: $(cat "$tmp/slurmd.err" "$tmp/slurmd.log")"; exit 1; }
deadline=$((SECONDS + 30))
until sinfo -h -N -o %t 2>/dev/null | grep -Eq '^(idle|mix|alloc)'; do
    if [ $SECONDS -ge $deadline ]; then
        echo "FAIL: the node did not come up: $(sinfo -N 2>&1; tail -n 5 "$tmp/slurmctld.log" "$tmp/slurmd.log")"
        exit 1
    fi
    sleep 0.5
done
ok

# The scenes, and their single renders to compare with.
work=$tmp/work
mkdir -p "$work/single" "$work/shared"
printf '[scene]\nstyle = "test"\n[video]\nsize = [160, 96]\nfps = 30\nduration = "2s"\n[model]\nkind = "double"\n[[panel]]\nkind = "double-pendulum"\nstarts = [["120deg", 0, "-30deg", 0]]\ntrail = "0.5s"\n' >"$work/small.toml"
printf '[scene]\nstyle = "test"\nsize = ["6cm", "5cm"]\ndpi = 60\n[model]\nkind = "double"\n[[panel]]\nkind = "flip-map"\nx = { range = ["-pi", "pi"] }\ny = { range = ["-pi", "pi"] }\nsize = 24\nt_max = "5s"\n' >"$work/map.toml"
"$k" render "$work/small.toml" "$work/map.toml" -o "$work/single" --quiet || bad "single renders"

# As the recipe says: the array of shards, then the merge depending on it; the executable from
# PATH, the environment exported to the jobs (sbatch's default).
export PATH=$(dirname "$k"):$PATH
export KYVADLO=$k
cd "$work"
submit() {  # SCENE N -> the two job ids
    local a m
    a=$(sbatch --parsable --array=1-"$2" --cpus-per-task=1 --mem=100M -o "$tmp/logs/%x-%A_%a.out" "$src/recipes/slurm.sbatch" "$1" "$2" "$work/shared") || return 1
    m=$(sbatch --parsable --dependency=afterok:"$a" --cpus-per-task=1 --mem=100M -o "$tmp/logs/%x-%j.out" "$src/recipes/slurm.sbatch" "$1" "$2" "$work/shared") || return 1
    echo "$a $m"
}
jobs_anim=$(submit "$work/small.toml" 3) && ok || bad "sbatch of the animation: $jobs_anim"
jobs_map=$(submit "$work/map.toml" 2) && ok || bad "sbatch of the flip map: $jobs_map"

# Wait until every job has ended, at most $limit seconds.
state_of() { scontrol show job "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2 | sort -u | tr '\n' ' '; }
deadline=$((SECONDS + limit))
while :; do
    pending=0
    for j in $jobs_anim $jobs_map; do
        # A merge whose shards failed waits forever: that is an end too.
        scontrol show job "$j" 2>/dev/null | grep -q 'Reason=DependencyNeverSatisfied' && continue
        case $(state_of "$j") in
            *PENDING* | *RUNNING* | *CONFIGURING* | *COMPLETING* | "") pending=1 ;;
        esac
    done
    [ $pending -eq 0 ] && break
    if [ $SECONDS -ge $deadline ]; then
        bad "jobs not finished after ${limit} s: $(squeue 2>&1)"
        break
    fi
    sleep 1
done
for j in $jobs_anim $jobs_map; do
    [ "$(state_of "$j")" = "COMPLETED " ] && ok || bad "job $j: $(state_of "$j") $(scontrol show job "$j" 2>&1 | grep -o 'Reason=[^ ]*')"
done
cmp -s "$work/single/small.mp4" "$work/shared/small.mp4" && ok || bad "the animation merged under Slurm differs from the single render"
for f in map.svg map.pdf map.png; do
    cmp -s "$work/single/$f" "$work/shared/$f" && ok || bad "the flip map merged under Slurm: $f differs from the single render"
done
[ "$(ls "$work/shared"/small.shard-*-of-3.toml 2>/dev/null | wc -l)" -eq 3 ] && ok || bad "not 3 animation shards: $(ls "$work/shared")"
if [ $fail -ne 0 ]; then
    for f in "$tmp"/logs/*; do echo "--- $f"; cat "$f"; done
    tail -n 20 "$tmp/slurmctld.log" "$tmp/slurmd.log"
fi
echo "slurm: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
