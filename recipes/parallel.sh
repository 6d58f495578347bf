#!/usr/bin/env bash
# GNU Parallel recipe: render an animation in N shards as N local processes (or, with
# --sshloginfile, on N machines sharing the output folder), then join them.
#   bash recipes/parallel.sh SCENE.toml N OUT_DIR [extra render options...]
#   (installed: bash PREFIX/share/kyvadlo/recipes/parallel.sh ...)
set -euo pipefail
scene=$1 n=$2 out=$3
shift 3
# The executable: KYVADLO, else the one installed beside this recipe (PREFIX/share/kyvadlo/recipes
# and PREFIX/bin), else a source tree's release build, else kyvadlo from PATH.
here=$(dirname "${BASH_SOURCE[0]}")
if [ -n "${KYVADLO:-}" ]; then k=$KYVADLO
elif [ -x "$here/../../../bin/kyvadlo" ]; then k=$here/../../../bin/kyvadlo
elif [ -x build/release/src/kyvadlo ]; then k=build/release/src/kyvadlo
else k=kyvadlo; fi
mkdir -p "$out"
# Each job is one shard; --halt now,fail=1 stops the others when one fails.
seq 1 "$n" | parallel --halt now,fail=1 "$k" render "$scene" -o "$out" --shard {}/"$n" --threads 1 --quiet "$@"
# The merge takes the render options from the shards' manifests.
"$k" merge "$scene" -o "$out" --quiet
