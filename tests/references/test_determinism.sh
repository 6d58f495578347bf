#!/usr/bin/env bash
# Every scene gives identical bytes in every format across two runs, on one thread and on two.
set -u
k=${KYVADLO:?}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for g in scenes/*/; do
    name=$(basename "$g")
    "$k" gallery "$name" -o "$tmp/one/$name" --threads 1 --dpi 50 --quiet || exit 1
    "$k" gallery "$name" -o "$tmp/two/$name" --threads 2 --dpi 50 --quiet || exit 1
done
pass=0 fail=0
for f in $(cd "$tmp/one" && find . -type f | sort); do
    if cmp -s "$tmp/one/$f" "$tmp/two/$f"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $f differs"; fi
done
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ] && [ "$pass" -gt 0 ]
