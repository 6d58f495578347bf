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
FONTCONFIG_FILE="$PWD/$build/tests/fonts.conf" valgrind --quiet --error-exitcode=3 --suppressions=tests/valgrind.supp --leak-check=full --errors-for-leak-kinds=definite \
    --show-leak-kinds=definite --track-origins=yes "$build/src/kyvadlo-full" render "$tmp/short.toml" -o "$tmp" --threads 2 --quiet
test -s "$tmp/short.mp4"
echo "valgrind: a 15-frame video render ran clean (no errors, no definite leaks)"
