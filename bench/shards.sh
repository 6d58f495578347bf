#!/usr/bin/env bash
# Shards on one machine: the wall time of one `kyvadlo render` against two shards as parallel
# processes (GNU Parallel recipe, one drawing thread each) and the merge's own cost.
#   bash bench/shards.sh [SCENE]     (default: teaching scene 6, the phase flow, 1280x720, 8 s)
set -euo pipefail
cd "$(dirname "$0")/.."
scene=${1:-scenes/teaching/06-phase-flow.toml}
k=build/release/src/kyvadlo
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
t() { local s e; s=$(date +%s.%N); "$@" >/dev/null; e=$(date +%s.%N); echo "$e - $s" | bc -l | xargs printf '%.2f'; }
single=$(t "$k" render "$scene" -o "$tmp/single" --quiet)
mkdir -p "$tmp/parts"
shards=$(t bash -c "seq 1 2 | parallel --halt now,fail=1 $k render $scene -o $tmp/parts --shard {}/2 --threads 1 --quiet")
merge=$(t "$k" merge "$scene" -o "$tmp/parts" --quiet)
name=$(basename "$scene" .toml)
same=$(cmp -s "$tmp/single/$name.mp4" "$tmp/parts/$name.mp4" && echo "identical bytes" || echo "DIFFERENT")
echo "| $name, this 2-core machine | s |"
echo "|---|---|"
echo "| one process | $single |"
echo "| two shards in parallel | $shards |"
echo "| merge (decode the lossless parts, one encode) | $merge |"
echo "| merged video against the single render | $same |"
