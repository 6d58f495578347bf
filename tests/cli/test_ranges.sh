#!/usr/bin/env bash
# Extreme parameters on the command line (g, l, c, phi0, dphi0 from 1e-300 to 1e300): every
# run of stability, simulate and period either exits 2 with a message naming one of the options
# it was given, or exits 0 printing no nan or inf and, for period, a positive period.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

# check OPTIONS-NAMED COMMAND...: the outcome of one run.
check() {
    local named=$1
    shift
    "$k" "$@" >"$tmp/out" 2>"$tmp/err"
    local rc=$?
    case $rc in
    2) grep -qE -- "^kyvadlo: error: --($named) .*allowed: .*[0-9]" "$tmp/err" && ok ||
        bad "$*: exit 2 without naming one of $named and a range: $(cat "$tmp/err")" ;;
    0) if grep -qiwE -- '-?(nan|inf)' "$tmp/out"; then bad "$*: prints nan or inf: $(head -c 400 "$tmp/out")"; else ok; fi ;;
    *) bad "$*: exit status $rc: $(cat "$tmp/err")" ;;
    esac
    [ "$rc" -eq 0 ]
}

values="1e-300 1e-200 1e-6 9.8 1e6 1e200 1e300"
# Under the sanitizers (slow to start each process) the ends and the middle of the ladder only.
[ -n "${KYVADLO_TEST_SANITIZED:-}" ] && values="1e-300 1e-6 9.8 1e200 1e300"
for g in $values; do
    for l in $values; do
        check "g|l" stability --model simple --g "$g" --l "$l"
        for c in 1e-300 1 1e155 1e300; do
            for model in damped linear-damped; do
                check "g|l|c" stability --model "$model" --c "$c" --g "$g" --l "$l" --json
            done
        done
        if check "g|l|phi0" period --g "$g" --l "$l" --phi0 1 --json; then
            T=$(sed -n 's/.*"T":\([^,]*\),.*/\1/p' "$tmp/out")
            awk -v t="$T" 'BEGIN { exit !(t > 0) }' && ok || bad "period --g $g --l $l: T = $T"
        fi
    done
done

# simulate: a short time in the motion's own scale, each model, extreme starts.
for g in 1e-300 9.8 1e200; do
    for l in 1e-200 1 1e300; do
        for dphi0 in 0 1e-300 1e150 1e200; do
            for model in simple linear linear-damped damped; do
                c=0
                case $model in *damped) c=1 ;; esac
                check "g|l|c|phi0|dphi0" simulate --model "$model" --c "$c" --g "$g" --l "$l" --phi0 1 \
                    --dphi0 "$dphi0" --t-end 1e-160 --samples 3 -o "$tmp/run.json" && {
                    grep -qiwE -- '-?(nan|inf)' "$tmp/run.json" && bad "simulate $model $g $l $dphi0: nan or inf in the JSON"
                    ok
                }
            done
        done
    done
done

# The report's cases: refused, naming g, with the g that works for l = 1e-200.
check "g" stability --model damped --c 1 --g 1e200 --l 1e-200 && bad "g/l = 1e400 accepted"
grep -q "g up to 1.11e+107" "$tmp/err" && ok || bad "no working range for g: $(cat "$tmp/err")"
check "g" simulate --g 1e200 --l 1e-200 --phi0 1 --t-end 1 --samples 2 && bad "simulate: g/l = 1e400 accepted"
check "g" period --g 1e200 --l 1e-200 --phi0 1 && bad "period: g/l = 1e400 accepted"
# c = 1e155: the discriminant formed scaled, a stable node with both roots.
check "c" stability --model damped --c 1e155 --json
grep -q '"eigenvalues":\[\[-9.8e-155,0\],\[-1e+155,0\]\],"type":"stable node"' "$tmp/out" && ok ||
    bad "c = 1e155: $(cat "$tmp/out")"
# Critical damping within rounding: one repeated root, said so.
check "c" stability --model damped --c 6.260990336999411
grep -q "eigenvalues:  -3.130495168  -3.130495168" "$tmp/out" && grep -q "critically damped within rounding" "$tmp/out" &&
    ok || bad "critical damping: $(cat "$tmp/out")"

finish ranges
