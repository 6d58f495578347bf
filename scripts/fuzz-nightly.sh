#!/usr/bin/env bash
# A long fuzzing run for a nightly job or an idle machine: each of the three libFuzzer targets
# (fuzz_scene, fuzz_render, fuzz_images; see scripts/fuzz.sh) for a quarter of HOURS, on JOBS
# workers, keeping its corpus in DIR/corpus-TARGET from one run to the next, so that every
# night starts where the last one stopped. Findings (crash-*, timeout-*, oom-*, each an input
# that reproduces it: build/fuzz/tests/fuzz/TARGET FILE) are kept in DIR/findings; the exit
# status is 1 when there are any.
# The last quarter renders whole scenes assembled and mutated from the example scenes
# (scripts/scene_mutator.py: panels and values of one scene in another, numbers at a double's
# extremes, hostile strings, keys dropped or moved) with the kyvadlo executable ($KYVADLO, else
# build/ci's), each under a 60 s timeout and a 2 GiB memory cap. A finding is a run that is
# killed, times out, exits other than 0, 1 or 2, reports an internal error or prints a control
# byte: DIR/findings/scene-*.toml with its messages beside it (.err).
#   bash scripts/fuzz-nightly.sh HOURS [DIR] [JOBS]    (DIR: build/fuzz-nightly; JOBS: 2)
# e.g. from cron: 0 1 * * * cd /src/kyvadlo && bash scripts/fuzz-nightly.sh 6 >fuzz.log 2>&1
set -euo pipefail
cd "$(dirname "$0")/.."
hours=${1:?usage: scripts/fuzz-nightly.sh HOURS [DIR] [JOBS]}
dir=${2:-build/fuzz-nightly}
jobs=${3:-2}
seconds=$(awk -v h="$hours" 'BEGIN { s = int(h * 3600 / 4); print (s < 1 ? 1 : s) }')
bash scripts/setup.sh
cmake --preset fuzz >/dev/null
cmake --build build/fuzz --target fuzz_scene fuzz_render fuzz_images fuzz_scene_dict
mkdir -p "$dir/findings" "$dir/seeds-toml" "$dir/seeds-images"
cp tests/fuzz/corpus/*.toml scenes/*/*.toml tests/bad-scenes/*.toml "$dir/seeds-toml/"
cp tests/fuzz/corpus-images/* "$dir/seeds-images/"
ASAN_OPTIONS=detect_leaks=0 build/fuzz/tests/fuzz/fuzz_scene_dict >"$dir/scene.dict"
for target in fuzz_scene fuzz_render fuzz_images; do
    mkdir -p "$dir/corpus-$target"
    if [ "$target" = fuzz_images ]; then
        seeds=$dir/seeds-images opts=(-max_len=65536)
    else
        seeds=$dir/seeds-toml opts=(-max_len=65536 -dict="$dir/scene.dict")
    fi
    echo "$target: $seconds s on $jobs worker(s)"
    # -fork keeps going after a finding (each is saved), so one night reports all it met.
    ASAN_OPTIONS=detect_leaks=0 "build/fuzz/tests/fuzz/$target" -fork="$jobs" -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
        -max_total_time="$seconds" -timeout=30 -rss_limit_mb=4096 -artifact_prefix="$dir/findings/$target-" "${opts[@]}" \
        "$dir/corpus-$target" "$seeds" 2>"$dir/$target.log" || true
    grep -E "^#[0-9]+: cov" "$dir/$target.log" | tail -1 || true
done
# Mutated whole scenes through the command line, a batch of 50 at a time until the time is up.
k=${KYVADLO:-}
if [ -z "$k" ]; then
    cmake --preset ci >/dev/null
    cmake --build build/ci --target kyvadlo kyvadlo-figure kyvadlo-full >/dev/null
    k=build/ci/src/kyvadlo
fi
export FONTCONFIG_FILE=${FONTCONFIG_FILE:-$PWD/build/ci/tests/fonts.conf}
end=$(($(date +%s) + seconds))
runs=0 batch=0
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
while [ "$(date +%s)" -lt "$end" ]; do
    batch=$((batch + 1))
    rm -rf "$work/scenes" "$work/out" && mkdir -p "$work/out"
    python3 scripts/scene_mutator.py "$(date +%s)$batch" 50 "$work/scenes" scenes/*/*.toml docs/examples/*.toml
    cp -r scenes/examples/data "$work/scenes/" 2>/dev/null || true
    for f in "$work"/scenes/*.toml; do
        [ "$(date +%s)" -lt "$end" ] || break
        runs=$((runs + 1))
        rc=0
        (ulimit -v 2097152; timeout -k 5 60 "$k" render "$f" -o "$work/out" --quiet --dpi 30 --max-frames 900 --max-steps 1e8 \
            >/dev/null 2>"$work/err") || rc=$?
        why=""
        case $rc in 0 | 1 | 2) ;; 124 | 137) why="timed out" ;; *) why="exit $rc" ;; esac
        grep -q "internal error" "$work/err" && why="$why internal error"
        LC_ALL=C grep -q $'[\x01-\x09\x0b-\x1f\x7f]' "$work/err" && why="$why control byte"
        if [ -n "$why" ]; then
            name=scene-$(basename "$f" .toml)
            cp "$f" "$dir/findings/$name.toml"
            { echo "# $why"; cat "$work/err"; } >"$dir/findings/$name.err"
            echo "mutation: $why: $dir/findings/$name.toml"
        fi
        rm -rf "${work:?}/out"/* "${work:?}/out"/.[!.]* 2>/dev/null || true
    done
done
echo "mutation: $runs scenes rendered"
found=$(find "$dir/findings" -type f -not -name '*.err' | wc -l)
echo "fuzz-nightly: $found finding(s) in $dir/findings"
[ "$found" -eq 0 ]
