#!/usr/bin/env bash
# Times `kyvadlo simulate` as a whole process (start-up, the integration, the error estimate's
# companion run, the CSV written and synced) on the simple pendulum from 163 deg, 30 001
# samples over 642.07 s, dopri5 at tolerance 1e-9, beside scipy's DOP853 on the same samples at
# the same tolerance with its CSV written by numpy.savetxt, in-process (bench/scipy_simulate.py,
# where Debian's python3-scipy is installed). Medians of REPEAT runs (default 9).
#   bash bench/simulate.sh [REPEAT]
set -euo pipefail
cd "$(dirname "$0")/.."
repeat=${1:-9}
k=${KYVADLO:-build/release/src/kyvadlo}
[ -x "$k" ] || { echo "build first: cmake --preset release && cmake --build --preset release" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
phi0=2.844886680750757  # 163 deg
t_end=642.068615705427 samples=30001 tol=1e-9

median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
# wall and CPU (user + system) seconds of each run, one run a line
TIMEFORMAT='%R %U %S'  # bash's own timing: milliseconds from getrusage
for _ in $(seq "$repeat"); do
    { time "$k" simulate --model simple --phi0 "$phi0" --t-end "$t_end" --samples "$samples" \
        --method dopri5 --tol "$tol" -o "$tmp/k.csv" >/dev/null; } 2>&1
done >"$tmp/runs"
kw=$(awk '{print $1}' "$tmp/runs" | median)
kc=$(awk '{print $2 + $3}' "$tmp/runs" | median)
echo "| run | seconds |"
echo "|---|---:|"
printf '| kyvadlo simulate, whole process, wall | %.4f |\n' "$kw"
printf '| kyvadlo simulate, whole process, CPU (user + system, all threads) | %.4f |\n' "$kc"
if /usr/bin/python3 -c "import scipy" 2>/dev/null; then
    mapfile -t s < <(/usr/bin/python3 bench/scipy_simulate.py "$phi0" "$t_end" "$samples" "$tol" "$tmp/s.csv" "$repeat")
    printf '| scipy DOP853, in-process: solve_ivp, wall | %.4f |\n' "${s[0]}"
    printf '| scipy: numpy.savetxt, wall | %.4f |\n' "${s[1]}"
    printf '| scipy DOP853, in-process: solve_ivp, CPU | %.4f |\n' "${s[2]}"
    printf '| scipy: numpy.savetxt, CPU | %.4f |\n' "${s[3]}"
    wall=$(echo "${s[0]} + ${s[1]}" | bc -l) cpu=$(echo "${s[2]} + ${s[3]}" | bc -l)
    printf '\nscipy (solve and CSV) / kyvadlo: %.0f× by wall, %.0f× by CPU\n' "$(echo "$wall / $kw" | bc -l)" "$(echo "$cpu / $kc" | bc -l)"
else
    echo "(no python3-scipy: apt-get install python3-scipy for the peer)"
fi
