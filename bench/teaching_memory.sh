#!/usr/bin/env bash
# Peak memory (maximum resident set size, MB = 2^20 bytes) of whole `kyvadlo render` processes
# for every teaching scene at 1080p and 4K (its own frame rate and length, final quality), and,
# for a Slurm job's request, of one of two shards and of the merge of the phase flow at 4K.
#   bash bench/teaching_memory.sh      (KYVADLO=path/to/kyvadlo for another build)
set -euo pipefail
cd "$(dirname "$0")/.."
k=${KYVADLO:-build/release/src/kyvadlo}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
peak() {  # peak RSS in MB of the command's process
    /usr/bin/time -f "%M" -o "$tmp/time" "$@" >/dev/null
    echo "$(($(cat "$tmp/time") / 1024))"
}
at_size() { sed -e "s/^size = .*/size = [$2, $3]/" "$1" >"$tmp/$(basename "$1")"; }
echo "| scene | 1080p peak RSS (MB) | 4K peak RSS (MB) |"
echo "|---|---|---|"
for scene in scenes/teaching/*.toml; do
    row="| $(basename "$scene" .toml)"
    for size in "1920 1080" "3840 2160"; do
        # shellcheck disable=SC2086
        at_size "$scene" $size
        row="$row | $(peak "$k" render "$tmp/$(basename "$scene")" -o "$tmp/out" --quiet)"
    done
    echo "$row |"
done
at_size scenes/teaching/06-phase-flow.toml 3840 2160
s=$tmp/06-phase-flow.toml
one=$(peak "$k" render "$s" -o "$tmp/shards" --shard 1/2 --quiet)
"$k" render "$s" -o "$tmp/shards" --shard 2/2 --quiet
echo
echo "06-phase-flow at 4K: a shard of two $one MB, the merge $(peak "$k" merge "$s" -o "$tmp/shards" --quiet) MB"
