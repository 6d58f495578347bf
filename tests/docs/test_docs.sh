#!/usr/bin/env bash
# The documentation tells the truth about the repository: every relative link and image in
# README.md and docs/*.md names a file that exists (anchors are not checked), the README's
# quick-start test command is the one .ci/run runs, and the scene file the README shows is
# docs/examples/first-figure.toml, which renders, as does every scene file shown in docs/*.md.
# Run from the repository root; KYVADLO is the built kyvadlo (optional: without it nothing is
# rendered).
#   bash tests/docs/test_docs.sh [ROOT]
set -u
root=${1:-.}
cd "$root" || exit 2
fail=0 pass=0
ok() { pass=$((pass + 1)); }
bad() { echo "FAIL: $*"; fail=$((fail + 1)); }

# --- relative links and images resolve
links=$(python3 - README.md docs/*.md <<'PY'
import re, sys, os
for path in sys.argv[1:]:
    text = open(path, encoding="utf-8").read()
    text = re.sub(r"^```.*?^```", "", text, flags=re.S | re.M)   # fenced code
    text = re.sub(r"^(    |\t).*$", "", text, flags=re.M)          # indented code
    text = re.sub(r"`[^`\n]*`", "", text)                           # inline code
    for m in re.finditer(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)", text):
        target = m.group(1)
        if re.match(r"^[a-z][a-z0-9+.-]*:", target) or target.startswith("#"):
            continue  # a URL or an anchor in the same file
        file = target.split("#", 1)[0]
        print(f"{path}\t{target}\t{os.path.normpath(os.path.join(os.path.dirname(path), file))}")
PY
) || { bad "could not read the Markdown files"; links=""; }
n=0
while IFS=$'\t' read -r from target resolved; do
    [ -n "$from" ] || continue
    n=$((n + 1))
    if [ -e "$resolved" ]; then ok; else bad "$from: link '$target' names '$resolved', which does not exist"; fi
done <<<"$links"
[ "$n" -gt 0 ] || bad "no relative links found in README.md and docs/*.md"

# --- the README's quick-start test command is what CI runs first
ci_first=$(grep -Ev '^\s*(#|$|set |cd )' .ci/run | head -1)
[ -n "$ci_first" ] || bad ".ci/run runs no command"
quick=$(awk '/^## Quick start/ {on = 1; next} on && /^## / {on = 0} on' README.md)
if printf '%s\n' "$quick" | grep -qxF "    $ci_first"; then ok; else
    bad "README.md's quick start does not show .ci/run's command '$ci_first' as a command line"; fi

# --- the README's scene file is the example file
shown=$(awk '/^```toml$/ {on = 1; next} on && /^```$/ {exit} on' README.md)
if [ "$shown" = "$(cat docs/examples/first-figure.toml)" ]; then ok; else
    bad "the scene file in README.md differs from docs/examples/first-figure.toml"; fi
if [ -n "${KYVADLO:-}" ]; then
    tmp=$(mktemp -d)
    if "$KYVADLO" render docs/examples/first-figure.toml --lang en --format png --dpi 30 -o "$tmp" --quiet && [ -s "$tmp/first-figure.png" ]; then
        ok; else bad "docs/examples/first-figure.toml does not render"; fi
    # Every scene file shown in docs/*.md renders: the batch comparison renders a figure (or an
    # animation's key frames) as PNG; writing them as new references into an empty folder exits
    # 1 by design, an error in the scene exits 2.
    python3 - "$tmp/blocks" docs/*.md <<'PY'
import os, re, sys
out = sys.argv[1]
os.makedirs(out)
for path in sys.argv[2:]:
    blocks = re.findall(r"^```toml\n(.*?)^```", open(path, encoding="utf-8").read(), flags=re.S | re.M)
    for i, b in enumerate(blocks, 1):
        name = f"{os.path.splitext(os.path.basename(path))[0]}-{i}"
        open(os.path.join(out, name + ".toml"), "w", encoding="utf-8").write(b)
PY
    # Blocks that show a data panel read their CSV files beside them, as scenes/examples/ does.
    cp -r scenes/examples/data "$tmp/blocks/data"
    for f in "$tmp"/blocks/*.toml; do
        [ -e "$f" ] || break
        name=$(basename "$f" .toml)
        rc=0
        "$KYVADLO" compare --scenes "$f" --references "$tmp/ref" -o "$tmp/work" --dpi 20 --update-references >"$tmp/log" 2>&1 || rc=$?
        if [ "$rc" -eq 1 ] && ls "$tmp/ref/$name".* >/dev/null 2>&1; then ok; else
            bad "the scene file shown as docs/${name%-*}.md's block ${name##*-} does not render: $(tail -1 "$tmp/log")"; fi
    done
    rm -rf "$tmp"
fi

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
