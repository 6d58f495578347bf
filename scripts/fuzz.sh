#!/usr/bin/env bash
# Fuzzes the scene parser with libFuzzer (clang, ASan + UBSan) for a bounded time; fails on any
# crash, sanitizer report, leak-free hang (-timeout) or unexpected exception. The seed corpus is
# tests/fuzz/corpus plus every scene in scenes/ and every bad scene in tests/bad-scenes/.
#   bash scripts/fuzz.sh [SECONDS]     (default 60)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
bash scripts/setup.sh
cmake --preset fuzz >/dev/null
cmake --build build/fuzz --target fuzz_scene
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/corpus" "$work/seeds"
cp tests/fuzz/corpus/*.toml scenes/*/*.toml tests/bad-scenes/*.toml "$work/seeds/"
# Leaks are the ASan test suite's to find (fontconfig's caches would be reported per input).
ASAN_OPTIONS=detect_leaks=0 build/fuzz/tests/fuzz/fuzz_scene -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len=16384 -dict=tests/fuzz/scene.dict -print_final_stats=1 -artifact_prefix="$work/" "$work/corpus" "$work/seeds" \
    2>"$work/log" || { tail -60 "$work/log"; cp "$work"/crash-* "$work"/timeout-* . 2>/dev/null || true; echo "fuzz: FAILED"; exit 1; }
grep -E "^stat::number_of_executed_units|^Done" "$work/log" || true
echo "fuzz: no crash in ${seconds} s"
