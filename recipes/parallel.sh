#!/usr/bin/env bash
# GNU Parallel recipe: render an animation in N shards as N local processes (or, with
# --sshloginfile, on N machines sharing the output folder), then join them.
#   bash recipes/parallel.sh SCENE.toml N OUT_DIR [extra render options...]
set -euo pipefail
scene=$1 n=$2 out=$3
shift 3
k=${KYVADLO:-build/release/src/kyvadlo}
mkdir -p "$out"
# Each job is one shard; --halt now,fail=1 stops the others when one fails.
seq 1 "$n" | parallel --halt now,fail=1 "$k" render "$scene" -o "$out" --shard {}/"$n" --threads 1 --quiet "$@"
# The merge takes the render options from the shards' manifests.
"$k" merge "$scene" -o "$out" --quiet
