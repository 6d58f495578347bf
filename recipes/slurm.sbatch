#!/usr/bin/env bash
# Slurm recipe: an animation (or a figure with flip maps) rendered as a job array of N shards,
# then joined by a merge job that starts when every shard has succeeded.
#
#   1. Put the scene and the output folder on storage every node sees (the shards write into
#      the folder, the merge reads them there), and kyvadlo on every node's PATH (or set
#      KYVADLO to its path; sbatch passes the environment on).
#   Steps 2 and 3 in one, each job asking for the memory the scene needs (render --plan's
#   estimate): bash slurm-submit.sh /shared/scene.toml 8 /shared/out [render options]
#   2. Submit the shards as an array, one task a shard (SLURM_ARRAY_TASK_ID is the shard):
#        jid=$(sbatch --parsable --array=1-8 recipes/slurm.sbatch /shared/scene.toml 8 /shared/out)
#   3. Submit the merge, the same script without --array, depending on the whole array:
#        sbatch --dependency=afterok:$jid recipes/slurm.sbatch /shared/scene.toml 8 /shared/out
#   The result is /shared/out/NAME.mp4 (a figure: its formats), the same bytes as one
#   `kyvadlo render`. Render options (--quality draft, --lang en, --style S, --format F) go after
#   the folder in step 2 only: the merge takes them from the shards' manifests.
#   A failed shard leaves the merge job pending forever (DependencyNeverSatisfied): scancel it,
#   resubmit the failed task (sbatch --array=I ...), then the merge again.
#
# Each shard renders with the CPUs Slurm gives it (--cpus-per-task); the bytes do not depend on it.
# Memory: what the scene needs at its size: `kyvadlo render --plan SCENE` estimates it, and
# slurm-submit.sh asks for that and a quarter more (sbatch --mem overrides the line below). The
# request below, for a submission without either, fits every teaching scene at 4K (a whole
# render peaks at 1016 MB, a 4K merge below that).
#SBATCH --job-name=kyvadlo
#SBATCH --cpus-per-task=2
#SBATCH --mem=1200M
set -euo pipefail
scene=$1 n=$2 out=$3
shift 3
k=${KYVADLO:-kyvadlo}
if [ -n "${SLURM_ARRAY_TASK_ID:-}" ]; then
    mkdir -p "$out"
    "$k" render "$scene" -o "$out" --shard "$SLURM_ARRAY_TASK_ID/$n" --threads "${SLURM_CPUS_PER_TASK:-1}" --quiet "$@"
else
    "$k" merge "$scene" -o "$out" --quiet
fi
