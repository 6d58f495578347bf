#!/usr/bin/env bash
# Slurm job-array recipe: one array task a shard, then a dependent merge job.
#   sbatch --array=1-8 recipes/slurm.sbatch scenes/teaching/06-phase-flow.toml 8 /shared/out
#   sbatch --dependency=afterok:<array job id> --wrap "kyvadlo merge scenes/teaching/06-phase-flow.toml -o /shared/out"
# The output folder must be on storage every node sees. SLURM_ARRAY_TASK_ID (1..N) is the shard.
#SBATCH --job-name=kyvadlo-shard
#SBATCH --cpus-per-task=2
#SBATCH --mem=1G
set -euo pipefail
scene=$1 n=$2 out=$3
kyvadlo render "$scene" -o "$out" --shard "${SLURM_ARRAY_TASK_ID:?run as a job array}/$n" --quiet
