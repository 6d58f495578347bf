#!/usr/bin/env bash
# A long fuzzing run for a nightly job or an idle machine: each of the three libFuzzer targets
# (fuzz_scene, fuzz_render, fuzz_images; see scripts/fuzz.sh) for a third of HOURS, on JOBS
# workers, keeping its corpus in DIR/corpus-TARGET from one run to the next, so that every
# night starts where the last one stopped. Findings (crash-*, timeout-*, oom-*, each an input
# that reproduces it: build/fuzz/tests/fuzz/TARGET FILE) are kept in DIR/findings; the exit
# status is 1 when there are any.
#   bash scripts/fuzz-nightly.sh HOURS [DIR] [JOBS]    (DIR: build/fuzz-nightly; JOBS: 2)
# e.g. from cron: 0 1 * * * cd /src/kyvadlo && bash scripts/fuzz-nightly.sh 6 >fuzz.log 2>&1
set -euo pipefail
cd "$(dirname "$0")/.."
hours=${1:?usage: scripts/fuzz-nightly.sh HOURS [DIR] [JOBS]}
dir=${2:-build/fuzz-nightly}
jobs=${3:-2}
seconds=$(awk -v h="$hours" 'BEGIN { s = int(h * 3600 / 3); print (s < 1 ? 1 : s) }')
bash scripts/setup.sh
cmake --preset fuzz >/dev/null
cmake --build build/fuzz --target fuzz_scene fuzz_render fuzz_images
mkdir -p "$dir/findings" "$dir/seeds-toml" "$dir/seeds-images"
cp tests/fuzz/corpus/*.toml scenes/*/*.toml tests/bad-scenes/*.toml "$dir/seeds-toml/"
cp tests/fuzz/corpus-images/* "$dir/seeds-images/"
for target in fuzz_scene fuzz_render fuzz_images; do
    mkdir -p "$dir/corpus-$target"
    if [ "$target" = fuzz_images ]; then
        seeds=$dir/seeds-images opts=(-max_len=65536)
    else
        seeds=$dir/seeds-toml opts=(-max_len=65536 -dict=tests/fuzz/scene.dict)
    fi
    echo "$target: $seconds s on $jobs worker(s)"
    # -fork keeps going after a finding (each is saved), so one night reports all it met.
    ASAN_OPTIONS=detect_leaks=0 "build/fuzz/tests/fuzz/$target" -fork="$jobs" -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
        -max_total_time="$seconds" -timeout=30 -rss_limit_mb=4096 -artifact_prefix="$dir/findings/$target-" "${opts[@]}" \
        "$dir/corpus-$target" "$seeds" 2>"$dir/$target.log" || true
    grep -E "^#[0-9]+: cov" "$dir/$target.log" | tail -1 || true
done
found=$(find "$dir/findings" -type f | wc -l)
echo "fuzz-nightly: $found finding(s) in $dir/findings"
[ "$found" -eq 0 ]
