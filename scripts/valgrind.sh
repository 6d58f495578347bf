#!/usr/bin/env bash
# A short video render under valgrind memcheck (kyvadlo-full of the given build: `kyvadlo`
# hands rendering to it through exec, which valgrind would not follow): fails on any invalid
# read or write, use of uninitialised memory, or definitely lost block.
#   bash scripts/valgrind.sh [BUILD_DIR]     (default build/ci)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/ci}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf '[scene]\nstyle = "test"\n[video]\nsize = [96, 64]\nfps = 30\nduration = "0.5s"\n[[panel]]\nkind = "pendulum"\nposition = [0, 0, 0.5, 1]\nstarts = [["120deg", 0]]\n[[panel]]\nkind = "phase-point"\nposition = [0.5, 0, 0.5, 1]\nx = { range = ["-pi", "pi"] }\ny = { range = [-7, 7] }\nstarts = [["120deg", 0]]\nseparatrix = true\n' >"$tmp/short.toml"
# Valgrind 3.19 executes RDTSCP only where the CPU says it has it; some virtual machines run it
# but do not say so, and libhwy (loaded with libavcodec, through libjxl) executes it while it is
# being loaded, in its timer's start-up (hwy::platform::TimerResolution), which then kills every
# run with SIGILL before main. Where a probe shows this, that one function is replaced for the
# run (its result only serves libhwy's own benchmarks) so that memcheck can check kyvadlo.
preload=()
printf '#include <x86intrin.h>\nint main() { unsigned a; return __rdtscp(&a) == 0; }\n' >"$tmp/rdtscp.cpp"
g++ -O1 "$tmp/rdtscp.cpp" -o "$tmp/rdtscp"
if ! bash -c 'valgrind --quiet "$0" 2>/dev/null' "$tmp/rdtscp" 2>/dev/null; then
    printf '#include <cstdint>\nnamespace hwy { namespace platform { std::uint64_t TimerResolution() { return 1; } } }\n' >"$tmp/hwy_timer.cpp"
    g++ -O1 -shared -fPIC "$tmp/hwy_timer.cpp" -o "$tmp/hwy_timer.so"
    preload=(env LD_PRELOAD="$tmp/hwy_timer.so")
    echo "valgrind: this CPU hides RDTSCP from valgrind; libhwy's timer start-up replaced for the run"
fi
FONTCONFIG_FILE="$PWD/$build/tests/fonts.conf" "${preload[@]}" valgrind --quiet --error-exitcode=3 --suppressions=tests/valgrind.supp --leak-check=full --errors-for-leak-kinds=definite \
    --show-leak-kinds=definite --track-origins=yes "$build/src/kyvadlo-full" render "$tmp/short.toml" -o "$tmp" --threads 2 --quiet
test -s "$tmp/short.mp4"
echo "valgrind: a 15-frame video render ran clean (no errors, no definite leaks)"
