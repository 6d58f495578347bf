#!/usr/bin/env bash
# Submits slurm.sbatch for an animation: the array of N shards, then the merge depending on it,
# each job asking for the memory `kyvadlo render --plan` estimates for the scene at its size
# (with the render options given, --set included), and a quarter more.
#   bash slurm-submit.sh SCENE.toml N OUT_DIR [render options...]
# Prints the two job ids (array, merge). A figure with flip maps has no estimate: submit it
# with slurm.sbatch directly (its header asks for 1200 MB).
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: slurm-submit.sh SCENE.toml N OUT_DIR [render options...]" >&2; exit 2; }
scene=$1 n=$2 out=$3
shift 3
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# The executable: KYVADLO, else the one installed beside this recipe (PREFIX/share/kyvadlo/recipes
# and PREFIX/bin), else kyvadlo from PATH; the jobs get the same (sbatch passes the environment).
if [ -z "${KYVADLO:-}" ]; then
    if [ -x "$here/../../../bin/kyvadlo" ]; then KYVADLO=$(cd "$here/../../../bin" && pwd)/kyvadlo; else KYVADLO=kyvadlo; fi
fi
export KYVADLO
plan=$("$KYVADLO" render --plan "$scene" "$@")
mb=$(printf '%s\n' "$plan" | sed -n 's/.*peak memory about \([0-9][0-9]*\) MB.*/\1/p' | head -1)
if [ -z "$mb" ]; then
    echo "slurm-submit: kyvadlo render --plan gave no memory estimate for $scene (a figure? submit slurm.sbatch directly):" >&2
    printf '%s\n' "$plan" >&2
    exit 2
fi
mem=$(((mb * 5 + 3) / 4))M
array=$(sbatch --parsable --mem="$mem" --array=1-"$n" "$here/slurm.sbatch" "$scene" "$n" "$out" "$@")
merge=$(sbatch --parsable --mem="$mem" --dependency=afterok:"$array" "$here/slurm.sbatch" "$scene" "$n" "$out")
echo "$array $merge"
