#!/usr/bin/env bash
# Fuzzes kyvadlo with libFuzzer (clang, ASan + UBSan) for a bounded time; fails on any crash,
# sanitizer report, hang (-timeout), memory past -rss_limit_mb or unexpected exception. Three
# targets share the time: the scene parser (half), the renderer of whole scenes at a tiny size
# and compare's image readers (a quarter each). The seeds are tests/fuzz/corpus, every scene in
# scenes/ and every bad scene in tests/bad-scenes/ (images: tests/fuzz/corpus-images); the
# dictionary is written from the scene declarations (fuzz_scene_dict).
#   bash scripts/fuzz.sh [SECONDS]     (default 60, in all)
# Longer runs that keep their corpus from night to night: scripts/fuzz-nightly.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
bash scripts/setup.sh
cmake --preset fuzz >/dev/null
cmake --build build/fuzz --target fuzz_scene fuzz_render fuzz_images fuzz_scene_dict
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/seeds-toml" "$work/seeds-images"
cp tests/fuzz/corpus/*.toml scenes/*/*.toml tests/bad-scenes/*.toml "$work/seeds-toml/"
cp tests/fuzz/corpus-images/* "$work/seeds-images/"
# The dictionary of scene-file words, from the declarations the parser reads.
ASAN_OPTIONS=detect_leaks=0 build/fuzz/tests/fuzz/fuzz_scene_dict >"$work/scene.dict"

# run TARGET SECONDS SEEDS [OPTIONS...]
run() {
    local target=$1 time=$2 seeds=$3
    shift 3
    mkdir -p "$work/corpus-$target"
    # Leaks are the ASan test suite's to find (fontconfig's caches would be reported per input).
    ASAN_OPTIONS=detect_leaks=0 "build/fuzz/tests/fuzz/$target" -max_total_time="$time" -timeout=10 -rss_limit_mb=2048 \
        -print_final_stats=1 -artifact_prefix="$work/$target-" "$@" "$work/corpus-$target" "$seeds" 2>"$work/$target.log" || {
        tail -60 "$work/$target.log"
        cp "$work/$target"-crash-* "$work/$target"-timeout-* "$work/$target"-oom-* . 2>/dev/null || true
        echo "fuzz: $target FAILED"
        exit 1
    }
    echo "$target: $(grep -E "^stat::number_of_executed_units" "$work/$target.log" || echo "?") in $time s"
}
run fuzz_scene $((seconds / 2)) "$work/seeds-toml" -max_len=16384 -dict="$work/scene.dict"
run fuzz_render $((seconds / 4)) "$work/seeds-toml" -max_len=16384 -dict="$work/scene.dict"
run fuzz_images $((seconds - seconds / 2 - seconds / 4)) "$work/seeds-images" -max_len=65536
echo "fuzz: no crash in ${seconds} s"
