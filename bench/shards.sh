#!/usr/bin/env bash
# Shards on one machine: the wall time of one `kyvadlo render` against two shards as parallel
# processes (GNU Parallel, one thread each) and the merge's own cost.
#   bash bench/shards.sh [SCENE]     (default: teaching scene 6, the phase flow, 1280x720, 8 s;
#                                     scenes/chaos/flip-map.toml for a map)
set -euo pipefail
cd "$(dirname "$0")/.."
scene=${1:-scenes/teaching/06-phase-flow.toml}
k=build/release/src/kyvadlo
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
t() { local s e; s=${EPOCHREALTIME/,/.}; "$@" >/dev/null; e=${EPOCHREALTIME/,/.}; echo "$e - $s" | bc -l | xargs printf '%.2f'; }
single=$(t "$k" render "$scene" -o "$tmp/single" --quiet)
mkdir -p "$tmp/parts"
shards=$(t bash -c "seq 1 2 | parallel --halt now,fail=1 $k render $scene -o $tmp/parts --shard {}/2 --threads 1 --quiet")
merge=$(t "$k" merge "$scene" -o "$tmp/parts" --quiet)
name=$(basename "$scene" .toml)
same="identical bytes"
for f in "$tmp/single"/*; do cmp -s "$f" "$tmp/parts/$(basename "$f")" || same="DIFFERENT: $(basename "$f")"; done
echo "| $name, this 2-core machine | s |"
echo "|---|---|"
echo "| one process | $single |"
echo "| two shards in parallel | $shards |"
echo "| merge (video: decode the lossless parts, one encode; map: assemble, draw) | $merge |"
echo "| merged output against the single render | $same |"
