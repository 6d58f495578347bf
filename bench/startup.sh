#!/usr/bin/env bash
# Start-up of the listing and figure commands through `kyvadlo` (which runs list itself, prints
# the help and explain texts itself, and hands render to kyvadlo-figure) beside kyvadlo-full,
# and the floor under a figure: bench/pango_floor.c, a program that only lays out one glyph
# with Pango, and the same program returning before it, whose time is the loading of Pango,
# Cairo and their libraries alone.
# Libraries: every one initialised, across the exec (LD_DEBUG=libs); times: perf stat -r REPEAT
# (default 20), task-clock (CPU) and wall. Needs perf (Debian's linux-perf) and a C compiler.
#   bash bench/startup.sh [REPEAT]
set -euo pipefail
cd "$(dirname "$0")/.."
repeat=${1:-20}
bin=$(dirname "${KYVADLO:-build/release/src/kyvadlo}")
[ -x "$bin/kyvadlo" ] || { echo "build first: cmake --preset release && cmake --build --preset release" >&2; exit 2; }
# The test fonts' configuration of the same build, where there is one.
[ -z "${FONTCONFIG_FILE:-}" ] && [ -f "$bin/../tests/fonts.conf" ] && export FONTCONFIG_FILE=$bin/../tests/fonts.conf
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf '[scene]\nstyle = "test"\nsize = ["4cm", "3cm"]\nformats = ["svg"]\n[model]\nkind = "simple"\n[[panel]]\nkind = "phase-portrait"\n' >"$tmp/small.toml"
flags=$(pkg-config --cflags --libs pangocairo)
# shellcheck disable=SC2086
cc -O2 bench/pango_floor.c -o "$tmp/floor" $flags
# shellcheck disable=SC2086
cc -O2 -DFLOOR_LINK_ONLY bench/pango_floor.c -o "$tmp/linked" -Wl,--no-as-needed $flags

libraries() { LD_DEBUG=libs "$@" 2>&1 >/dev/null | grep -c "calling init"; }
timed() {  # "CPU ms, wall ms" of "$@": perf's task-clock and elapsed time, means over the runs
    perf stat -r "$repeat" -e task-clock "$@" 2>&1 >/dev/null |
        awk '/task-clock/ {cpu = $1} /seconds time elapsed/ {wall = 1000 * $1} END {printf "%.1f, %.1f", cpu, wall}'
}
echo "| command | libraries | CPU, wall [ms] |"
echo "|---|---:|---|"
row() { printf '| `%s` | %s | %s |\n' "$1" "$(libraries "${@:2}")" "$(timed "${@:2}")"; }
row "kyvadlo list" "$bin/kyvadlo" list
row "kyvadlo --help" "$bin/kyvadlo" --help
row "kyvadlo render --help" "$bin/kyvadlo" render --help
row "kyvadlo-full --help" "$bin/kyvadlo-full" --help
row "kyvadlo-full list" "$bin/kyvadlo-full" list
row "kyvadlo explain phase-portrait" "$bin/kyvadlo" explain phase-portrait
row "kyvadlo render small.toml (a 4 x 3 cm phase portrait, SVG)" "$bin/kyvadlo" render "$tmp/small.toml" -o "$tmp/o" --quiet
row "kyvadlo render fig-4-1.toml --format svg" "$bin/kyvadlo" render scenes/thesis/fig-4-1.toml --format svg -o "$tmp/o" --quiet
row "kyvadlo-full render fig-4-1.toml --format svg" "$bin/kyvadlo-full" render scenes/thesis/fig-4-1.toml --format svg -o "$tmp/o" --quiet
row "pango_floor.c, returning at once (the libraries' loading)" "$tmp/linked"
row "pango_floor.c (one glyph laid out)" "$tmp/floor"
