#!/usr/bin/env bash
# SIGINT and SIGTERM end every command within about a second (docs/threat-model.md, "Files and
# signals"): exit status 130, nothing written, no temporary file left, an earlier output intact.
# Each command below runs for many seconds (minutes, some) when left alone.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
here=$(cd "$(dirname "$0")/../.." && pwd)
cd "$here" || exit 1

# stopped NAME SIGNAL CMD...: CMD gets SIGNAL 2.5 s after its start (well into its work even
# under AddressSanitizer on a loaded machine, where loading kyvadlo-full's libraries alone can
# take a second) and must be gone 2 s after that, with status 130 and nothing on standard
# output. (timeout --foreground: the signal goes to CMD alone, once; -k 20: what ignores it is
# killed, status 137.)
stopped() {
    local name=$1 sig=$2
    shift 2
    local t0 t1
    t0=$(date +%s%N)
    timeout --foreground --preserve-status -s "$sig" -k 20 2.5 "$@" >"$tmp/sig.out" 2>"$tmp/sig.err"
    rc=$?
    t1=$(date +%s%N)
    late=$(((t1 - t0) / 1000000 - 2500))
    if [ "$rc" -eq 130 ] && [ "$late" -le 2000 ] && [ ! -s "$tmp/sig.out" ] && grep -q "interrupted" "$tmp/sig.err"; then
        return 0
    fi
    bad "$name, $sig: exit $rc, ended $late ms after the signal: $(head -c 300 "$tmp/sig.err")"
    return 1
}
empty() { [ -z "$(ls -A "$1" 2>/dev/null)" ]; }

stopped "lyapunov" INT "$k" lyapunov --phi0 2 --gamma0 2 --t-end 100000 --renormalise 10 && ok
stopped "lyapunov, two trajectories" TERM "$k" lyapunov --phi0 2 --gamma0 2 --t-end 100000 --renormalise 10 --method two-trajectories && ok
rm -rf "$tmp/out" && mkdir -p "$tmp/out"
stopped "flipmap" TERM "$k" flipmap --size 1500 --t-max 200 -o "$tmp/out/map.png" && { empty "$tmp/out" && ok || bad "flipmap left $(ls -A "$tmp/out")"; }
stopped "simulate" INT "$k" simulate --model double --phi0 2 --gamma0 2 --t-end 1e6 --samples 10 -o "$tmp/out/sim.csv" &&
    { empty "$tmp/out" && ok || bad "simulate left $(ls -A "$tmp/out")"; }
# A FIFO nobody reads: the wait for a reader ends too.
mkfifo "$tmp/fifo"
stopped "period into a FIFO without a reader" INT "$k" period --phi0 1 -o "$tmp/fifo" && ok

# Figures: Poincare sections (the crossing search), and pages whose drawing takes seconds.
sed 's/duration = "300s"/duration = "20000s"/; s/count = 10/count = 20/' scenes/chaos/poincare.toml >"$tmp/poincare.toml"
stopped "render, Poincare sections" INT "$k" render "$tmp/poincare.toml" -o "$tmp/out" --quiet --threads 2 &&
    { empty "$tmp/out" && ok || bad "poincare left $(ls -A "$tmp/out")"; }
rm -rf "$tmp/out" && mkdir -p "$tmp/out"
stopped "render, big pages" INT "$k" render scenes/thesis/*.toml -o "$tmp/out" --quiet --threads 1 --dpi 1200 --format png --max-pixels 1e9 &&
    { [ -z "$(ls -A "$tmp/out" | grep '^\.')" ] && ok || bad "big pages left $(ls -A "$tmp/out")"; }

# Animations: a PNG sequence over an earlier one (which stays as it was), and a video under
# plain `timeout`, which signals the command and then its whole process group: the signal
# arrives twice and must still end the render cleanly.
printf '[video]\nsize = [640, 480]\nfps = 30\nduration = "600s"\n[[panel]]\nkind = "pendulum"\nstarts = [["30deg", 0]]\n' >"$tmp/long.toml"
printf '[scene]\nname = "long"\n[video]\nsize = [64, 48]\nfps = 30\nduration = "1s"\n[[panel]]\nkind = "pendulum"\nstarts = [["30deg", 0]]\n' >"$tmp/earlier.toml"
rm -rf "$tmp/out" && mkdir -p "$tmp/out"
"$k" render "$tmp/earlier.toml" -o "$tmp/out" --format png --quiet
cp -r "$tmp/out/long" "$tmp/earlier-frames"
stopped "render, PNG sequence" INT "$k" render "$tmp/long.toml" -o "$tmp/out" --format png --quiet &&
    { [ "$(ls -A "$tmp/out")" = long ] && diff -r -q "$tmp/out/long" "$tmp/earlier-frames" >/dev/null && ok ||
        bad "PNG sequence: left $(ls -A "$tmp/out"), $(ls "$tmp/out/long" | wc -l) frames"; }
rm -rf "$tmp/out" && mkdir -p "$tmp/out"
t0=$(date +%s%N)
timeout --preserve-status -s INT -k 20 2.5 "$k" render "$tmp/long.toml" -o "$tmp/out" --quiet 2>"$tmp/sig.err"
rc=$?
late=$((($(date +%s%N) - t0) / 1000000 - 2500))
[ "$rc" -eq 130 ] && [ "$late" -le 2000 ] && empty "$tmp/out" && ok ||
    bad "video under timeout: exit $rc, $late ms after the signal, left: $(ls -A "$tmp/out"): $(cat "$tmp/sig.err")"

# Early signals: sent while the program starts (kyvadlo-full still loading its libraries, from
# 200 ms on: before that the front itself may not have started, under AddressSanitizer on a
# loaded machine) and while a data panel reads a CSV of two million rows; each ends with 130
# like any other, not with the signal's own status.
awk 'BEGIN { print "t,y"; for (i = 0; i < 2000000; i++) printf "%d.125,%d.5\n", i, i % 1000 }' >"$tmp/rows.csv"
printf '[scene]\nsize = ["8cm", "6cm"]\nformats = ["svg"]\n[[panel]]\nkind = "data"\n[[panel.curve]]\nfile = "rows.csv"\nx = "t"\ny = "y"\n' >"$tmp/rows.toml"
for case in "TERM 0.2 $tmp/long.toml" "INT 0.3 $tmp/long.toml" "TERM 0.5 $tmp/long.toml" "TERM 0.4 $tmp/rows.toml" "INT 0.8 $tmp/rows.toml"; do
    read -r sig delay scene <<<"$case"
    rm -rf "$tmp/out" && mkdir -p "$tmp/out"
    timeout --foreground --preserve-status -s "$sig" -k 20 "$delay" "$k" render "$scene" -o "$tmp/out" --quiet 2>"$tmp/sig.err"
    rc=$?
    [ "$rc" -eq 130 ] && grep -q "interrupted" "$tmp/sig.err" && empty "$tmp/out" && ok ||
        bad "$sig after $delay s of $(basename "$scene"): exit $rc: $(head -c 300 "$tmp/sig.err")"
done

finish "signals"
