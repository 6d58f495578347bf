#!/usr/bin/env bash
# Writes docs/scene-keys.md from the built kyvadlo's `explain --markdown`: the declarations the
# scene parser reads, so the key reference cannot drift from the parser.
#   bash scripts/scene-keys-doc.sh [KYVADLO]           write docs/scene-keys.md (default build/release/src/kyvadlo)
#   bash scripts/scene-keys-doc.sh --check [KYVADLO]   exit 1 when docs/scene-keys.md differs from what it would write
set -euo pipefail
cd "$(dirname "$0")/.."
check=0
if [ "${1:-}" = --check ]; then check=1; shift; fi
k=${1:-build/release/src/kyvadlo}
[ -x "$k" ] || { echo "scene-keys-doc: '$k' is not an executable; build first (cmake --build --preset release)" >&2; exit 2; }
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
"$k" explain --markdown >"$tmp"
if [ "$check" -eq 1 ]; then
    if ! diff -u docs/scene-keys.md "$tmp" >&2; then
        echo "scene-keys-doc: docs/scene-keys.md is out of date; regenerate it with: bash scripts/scene-keys-doc.sh $k" >&2
        exit 1
    fi
    echo "scene-keys-doc: docs/scene-keys.md is up to date"
else
    chmod 644 "$tmp"
    mv "$tmp" docs/scene-keys.md
    trap - EXIT
    echo "scene-keys-doc: wrote docs/scene-keys.md"
fi
