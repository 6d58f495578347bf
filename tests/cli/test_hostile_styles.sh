#!/usr/bin/env bash
# A scene's `[scene] style` path is confined like a data panel's file: below the scene's folder
# (no absolute path, no `..`, no link out) or below --data-root, never opened otherwise, so no
# message can quote a file outside. A named style comes from the installed styles; the command
# line's --style FILE.toml is the user's own choice and is read wherever it is.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here/.." || exit 1

mkdir -p "$tmp/sc/sub" "$tmp/elsewhere" "$tmp/work"
printf 'font_size = "hunter2"\n' >"$tmp/elsewhere/secret.toml"
printf 'font_size = "hunter3"\n' >"$tmp/sc/sub/bad.toml"
printf 'font_size = 11\n' >"$tmp/sc/sub/good.toml"
printf 'font_size = 12\n' >"$tmp/work/good.toml"
ln -s ../elsewhere/secret.toml "$tmp/sc/link.toml"
ln -s ../elsewhere "$tmp/sc/dirlink"

# scene_with STYLE: a one-panel figure scene in $tmp/sc/s.toml naming STYLE.
scene_with() { printf '[scene]\nstyle = "%s"\nformats = ["svg"]\n[[panel]]\nkind = "phase-portrait"\n' "$1" >"$tmp/sc/s.toml"; }

# refused STYLE TEXT [OPTIONS...]: exit 2, TEXT and the style key's place in stderr, nothing of
# the secret file's values. Run from $tmp/work, where a relative path used to resolve.
refused() {
    local style=$1 want=$2
    shift 2
    scene_with "$style"
    (cd "$tmp/work" && "$k" render "$tmp/sc/s.toml" -o "$tmp/out" --quiet "$@") >"$tmp/stdout" 2>"$tmp/err"
    local rc=$?
    if [ "$rc" -eq 2 ] && grep -qF -- "$want" "$tmp/err" && grep -qF "s.toml:2:9:" "$tmp/err" && ! grep -q "hunter2" "$tmp/err"; then ok; else
        bad "style = '$style': exit $rc, wanted 2 and '$want': $(head -c 400 "$tmp/err")"
    fi
}
refused "$tmp/elsewhere/secret.toml" "is an absolute path; a style file must lie in the scene file's folder or below (or allow another folder with --data-root)"
refused "../elsewhere/secret.toml" "has a '..' component"
refused "sub/../../elsewhere/secret.toml" "has a '..' component"
refused "link.toml" "outside the scene file's folder"
refused "dirlink/secret.toml" "outside the scene file's folder"
# Relative to the scene's folder, not the working folder (which has a good.toml).
refused "good.toml" "good.toml: cannot find the style file"
refused "$tmp/elsewhere/secret.toml" "outside the --data-root folder" --data-root "$tmp/sc"
refused "nope" "style 'nope' not found; known styles:"

# Below the scene's folder a style file is read (its errors located in it), and so is one below
# --data-root.
scene_with "sub/bad.toml"
(cd "$tmp/work" && "$k" render "$tmp/sc/s.toml" -o "$tmp/out" --quiet) 2>"$tmp/err"
rc=$?
[ "$rc" -eq 2 ] && grep -qF "sub/bad.toml:1:13: style: font_size: 'hunter3' is not a number" "$tmp/err" && ok ||
    bad "a bad style below the scene: exit $rc: $(cat "$tmp/err")"
scene_with "sub/good.toml"
(cd "$tmp/work" && "$k" render "$tmp/sc/s.toml" -o "$tmp/out" --quiet) 2>"$tmp/err" && [ -s "$tmp/out/s.svg" ] && ok ||
    bad "a style below the scene's folder: $(cat "$tmp/err")"
rm -rf "$tmp/out"
printf 'font_size = 11\n' >"$tmp/elsewhere/fine.toml"
scene_with "../elsewhere/fine.toml"
"$k" render "$tmp/sc/s.toml" -o "$tmp/out" --quiet --data-root "$tmp" 2>"$tmp/err" && [ -s "$tmp/out/s.svg" ] && ok ||
    bad "a style below --data-root: $(cat "$tmp/err")"

# The command line's --style FILE.toml is the user's own: read wherever it is.
scene_with "test"
"$k" render "$tmp/sc/s.toml" -o "$tmp/out" --quiet --style "$tmp/elsewhere/secret.toml" 2>"$tmp/err"
rc=$?
[ "$rc" -eq 2 ] && grep -qF "<command line>: $tmp/elsewhere/secret.toml:1:13: style: font_size: 'hunter2'" "$tmp/err" && ok ||
    bad "--style FILE.toml: exit $rc: $(cat "$tmp/err")"

# A shard manifest's [options] style is input too: a style file it names is read only when
# merge's command line names the same one.
printf '[video]\nsize = [64, 36]\nduration = "0.2s"\n[[panel]]\nkind = "pendulum"\nstarts = [["30deg", 0]]\n' >"$tmp/small.toml"
"$k" render "$tmp/small.toml" --shard 1/1 -o "$tmp/shards" --quiet 2>"$tmp/err" || bad "shard render: $(cat "$tmp/err")"
sed -i "s|^style = .*|style = \"$tmp/elsewhere/secret.toml\"|" "$tmp/shards/small.shard-1-of-1.toml"
"$k" merge "$tmp/small.toml" -o "$tmp/shards" >/dev/null 2>"$tmp/err"
rc=$?
[ "$rc" -eq 2 ] && grep -qF "were rendered with --style '$tmp/elsewhere/secret.toml', a style file; merge reads a style file only when its command line names it" "$tmp/err" &&
    ! grep -q hunter2 "$tmp/err" && ok || bad "a manifest naming a style file: exit $rc: $(cat "$tmp/err")"
rm -rf "$tmp/shards"
"$k" render "$tmp/small.toml" --shard 1/1 -o "$tmp/shards" --quiet --style "$tmp/sc/sub/good.toml" 2>"$tmp/err" || bad "shard render with a style file: $(cat "$tmp/err")"
"$k" merge "$tmp/small.toml" -o "$tmp/shards" --quiet --style "$tmp/sc/sub/good.toml" 2>"$tmp/err" && [ -s "$tmp/shards/small.mp4" ] && ok ||
    bad "merge --style FILE.toml of shards rendered so: $(cat "$tmp/err")"

finish hostile-styles
