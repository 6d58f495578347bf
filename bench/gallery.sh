#!/usr/bin/env bash
# Times `kyvadlo gallery thesis` as a whole process, and each thesis figure (SVG + PDF + PNG at
# 300 dpi) as a whole process, beside the same kinds of figure made with matplotlib
# (bench/matplotlib_thesis.py, where Debian's python3-matplotlib is installed). Prints a
# Markdown table; medians of REPEAT runs (default 5).
#   bash bench/gallery.sh [REPEAT]
set -euo pipefail
cd "$(dirname "$0")/.."
repeat=${1:-5}
k=${KYVADLO:-build/release/src/kyvadlo}
[ -x "$k" ] || { echo "build first: cmake --preset release && cmake --build --preset release" >&2; exit 2; }
py=/usr/bin/python3
have_mpl=0
"$py" -c "import matplotlib" 2>/dev/null && have_mpl=1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
time_cmd() {  # seconds of one run of "$@"
    local s e
    s=${EPOCHREALTIME/,/.}; "$@" >/dev/null 2>&1; e=${EPOCHREALTIME/,/.}
    echo "$e - $s" | bc -l
}
measure() { for _ in $(seq "$repeat"); do time_cmd "$@"; done | median; }

echo "| figure | kyvadlo [s] | matplotlib [s] | speed-up |"
echo "|---|---|---|---|"
for f in fig-2-1 fig-3-1 fig-3-2 fig-4-1 fig-4-2 fig-4-3 fig-4-4 fig-4-5 fig-4-6 fig-5-1; do
    tk=$(measure "$k" render "scenes/thesis/$f.toml" -o "$tmp/k" --quiet)
    if [ "$have_mpl" = 1 ]; then
        tm=$(measure "$py" bench/matplotlib_thesis.py "$tmp/m" "$f")
        printf '| %s | %.3f | %.3f | %.0f× |\n' "$f" "$tk" "$tm" "$(echo "$tm / $tk" | bc -l)"
    else
        printf '| %s | %.3f | (no matplotlib) | |\n' "$f" "$tk"
    fi
done
tg=$(measure "$k" gallery thesis -o "$tmp/g" --quiet)
if [ "$have_mpl" = 1 ]; then
    tmg=$(measure "$py" bench/matplotlib_thesis.py "$tmp/mg")
    printf '| all ten, one process (kyvadlo: the gallery, 12 figures) | %.3f | %.3f | %.0f× |\n' "$tg" "$tmg" "$(echo "$tmg / $tg" | bc -l)"
else
    printf '| gallery, one process (12 figures) | %.3f | | |\n' "$tg"
fi
