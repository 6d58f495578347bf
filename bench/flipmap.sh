#!/usr/bin/env bash
# Times the double pendulum's flip-time map (equal masses and lengths, from rest, dop853 at
# 1e-8, t_max = 100 sqrt(l/g)) at N x N starts on all cores and on one.
#   bash bench/flipmap.sh [N]     (default 1000)
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-1000}
k=build/release/src/kyvadlo
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for threads in "$(nproc)" 1; do
    "$k" flipmap --size "$n" --threads "$threads" -o "$tmp/map.csv" | head -1
done
