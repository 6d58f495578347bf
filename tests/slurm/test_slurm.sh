#!/usr/bin/env bash
# recipes/slurm.sbatch under a real Slurm: the one-node cluster of this machine that
# recipes/slurm-one-node.sh starts (munged, slurmctld, slurmd from Debian's packages, in a
# temporary folder, stopped on exit whatever happens). Submits a small animation and a small
# flip-map figure as job arrays of shards, each with its dependent merge job, waits (bounded),
# and checks that the merged outputs have the bytes of single renders.
# Usage: KYVADLO=build/ci/src/kyvadlo bash tests/slurm/test_slurm.sh
set -u
src=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
k=$(realpath "${KYVADLO:-$src/build/ci/src/kyvadlo}")
limit=${KYVADLO_SLURM_TIMEOUT:-180}  # seconds for all jobs together
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }

# The cluster is the installed recipe's (recipes/slurm-one-node.sh), which runs this script
# again inside it.
if [ "${1:-}" != --inside ]; then
    command -v scontrol >/dev/null || { echo "FAIL: scontrol is not installed (scripts/setup.sh installs slurm-client)"; exit 1; }
    exec bash "$src/recipes/slurm-one-node.sh" bash "${BASH_SOURCE[0]}" --inside
fi
tmp=$(mktemp -d /tmp/kyvadlo-slurm-test.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/logs"
ok  # the node came up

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
# The animation through slurm-submit.sh: its jobs ask for the --plan estimate and a quarter more.
jobs_anim=$(bash "$src/recipes/slurm-submit.sh" "$work/small.toml" 3 "$work/shared") && ok || bad "slurm-submit.sh of the animation: $jobs_anim"
plan_mb=$("$k" render --plan "$work/small.toml" | sed -n 's/.*peak memory about \([0-9]*\) MB.*/\1/p')
for j in $jobs_anim; do
    scontrol show job "$j" | grep -q "MinMemoryNode=$(((plan_mb * 5 + 3) / 4))M" && ok \
        || bad "job $j does not ask for the plan's $plan_mb MB and a quarter: $(scontrol show job "$j" | grep -o 'MinMemory[A-Za-z]*=[^ ]*')"
done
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
    tail -n 20 "$KYVADLO_SLURM_LOGS/slurmctld.log" "$KYVADLO_SLURM_LOGS/slurmd.log"
fi
echo "slurm: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
