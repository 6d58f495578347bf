# Shared by the command-line test scripts: the executable, a scratch folder removed on exit,
# and the pass/fail counters (`ok`, `bad MESSAGE`; `finish NAME` reports and sets the status).
set -u
k=${KYVADLO:?set KYVADLO to the kyvadlo executable}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
finish() {
    echo "$1: $pass passed, $fail failed"
    [ "$fail" -eq 0 ]
}
