#!/usr/bin/env bash
# Times `kyvadlo gallery thesis` as a whole process, and each thesis figure (SVG + PDF + PNG at
# 300 dpi) as a whole process, beside the same kinds of figure made with matplotlib
# (bench/matplotlib_thesis.py, where Debian's python3-matplotlib is installed). Prints a
# Markdown table of wall and CPU (user + system) times, medians of REPEAT runs (default 5);
# KYVADLO=PATH times another build.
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
# "WALL CPU": the medians over REPEAT runs of "$@" of its wall time and of its CPU time (user +
# system, all threads: the steadier figure on a shared machine), in seconds.
measure() {
    local TIMEFORMAT='%R %U %S'
    for _ in $(seq "$repeat"); do { time "$@" >/dev/null 2>&1; } 2>&1; done >"$tmp/runs"
    echo "$(awk '{print $1}' "$tmp/runs" | median) $(awk '{print $2 + $3}' "$tmp/runs" | median)"
}
ratio() { printf '%.0f×' "$(echo "$1 / $2" | bc -l)"; }

echo "| figure | kyvadlo: wall, CPU [s] | matplotlib: wall, CPU [s] | speed-up: wall, CPU |"
echo "|---|---|---|---|"
row() {  # NAME, then the kyvadlo command; matplotlib's arguments in $mpl
    local name=$1 tk tm
    shift
    read -ra tk <<<"$(measure "$@")"
    if [ "$have_mpl" = 1 ]; then
        read -ra tm <<<"$(measure "$py" bench/matplotlib_thesis.py "${mpl[@]}")"
        printf '| %s | %.3f, %.3f | %.3f, %.3f | %s, %s |\n' "$name" "${tk[0]}" "${tk[1]}" "${tm[0]}" "${tm[1]}" \
            "$(ratio "${tm[0]}" "${tk[0]}")" "$(ratio "${tm[1]}" "${tk[1]}")"
    else
        printf '| %s | %.3f, %.3f | (no matplotlib) | |\n' "$name" "${tk[0]}" "${tk[1]}"
    fi
}
for f in fig-2-1 fig-3-1 fig-3-2 fig-4-1 fig-4-2 fig-4-3 fig-4-4 fig-4-5 fig-4-6 fig-5-1; do
    mpl=("$tmp/m" "$f")
    row "$f" "$k" render "scenes/thesis/$f.toml" -o "$tmp/k" --quiet
done
mpl=("$tmp/mg")
row "all ten, one process (kyvadlo: the gallery, 12 figures)" "$k" gallery thesis -o "$tmp/g" --quiet
