#!/usr/bin/env bash
# The work-precision report: kyvadlo's methods on the hard cases and, where Debian's
# python3-scipy is installed, scipy's solve_ivp on the same cases and samples, joined in one
# CSV, Markdown table and diagram (output/accuracy/); then the double pendulum's chaotic case as
# whole processes (start-up included), kyvadlo dop853 against scipy DOP853 at tol 1e-8.
#   bash bench/accuracy.sh
set -euo pipefail
cd "$(dirname "$0")/.."
k=build/release/src/kyvadlo
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$k" bench accuracy --export "$tmp/cases" >/dev/null
peer=()
if /usr/bin/python3 -c "import scipy" 2>/dev/null; then
    /usr/bin/python3 bench/scipy_accuracy.py "$tmp/cases" "$tmp/scipy.csv" 3 >/dev/null
    peer=(--peer "$tmp/scipy.csv")
fi
"$k" bench accuracy -o output/accuracy "${peer[@]}"
"$k" bench scenes
[ ${#peer[@]} -gt 0 ] || exit 0
chaotic=$(grep -l chaotic "$tmp"/cases/case-*.json)
# Timed by bash's own clock: $(date +%s.%N) after a command added the start of a date process
# (about a millisecond) to every run, a large part of kyvadlo's whole process.
median_s() {  # command...: the median wall time of 5 whole-process runs, s
    for _ in 1 2 3 4 5; do
        local start end
        start=${EPOCHREALTIME/,/.}
        "$@" >/dev/null
        end=${EPOCHREALTIME/,/.}
        echo "$end - $start" | bc -l
    done | sort -g | sed -n 3p
}
kt=$(median_s "$k" simulate --model double --phi0 120deg --gamma0 -30deg --t-end 2 --samples 1000 --method dop853 --tol 1e-8 -o "$tmp/k.json")
st=$(median_s /usr/bin/python3 bench/scipy_accuracy.py --one "$chaotic" DOP853 1e-8)
echo
echo "| whole process: double 120/-30 deg to 2 s, 1000 samples, tol 1e-8 | s |"
echo "|---|---|"
echo "| kyvadlo simulate (dop853) | $(printf '%.4f' "$kt") |"
echo "| python3 + scipy solve_ivp (DOP853) | $(printf '%.4f' "$st") |"
echo "| ratio | $(echo "$st / $kt" | bc -l | xargs printf '%.0f')x |"
/usr/bin/python3 bench/scipy_accuracy.py --one "$chaotic" DOP853 1e-8
