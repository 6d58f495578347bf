#!/usr/bin/env bash
# The installed kyvadlo, away from its source tree: `cmake --install` into a temporary prefix;
# from another folder the installed program renders the thesis gallery and a teaching video with
# its own data, matches the reference images, honours KYVADLO_DATA; the man page and the bash
# completion work; the CMake package's figure test passes on the example project and fails on a
# changed scene; `cpack -G DEB` gives a package with the right contents and dependencies.
# Usage: bash tests/install/test_install.sh [BUILD_DIR]   (default build/ci, already built)
set -u
src=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$(cd "${1:-$src/build/ci}" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
unset KYVADLO_DATA FONTCONFIG_FILE

prefix=$tmp/prefix
cmake --install "$build" --prefix "$prefix" >"$tmp/install.log" 2>&1 || { cat "$tmp/install.log"; bad "cmake --install"; }
k=$prefix/bin/kyvadlo
for f in bin/kyvadlo bin/kyvadlo-figure bin/kyvadlo-full share/kyvadlo/styles/thesis.toml share/kyvadlo/styles/test.toml \
         share/kyvadlo/scenes/thesis/fig-4-1.toml share/kyvadlo/scenes/teaching/01-large-amplitude.toml \
         share/kyvadlo/fonts.conf share/man/man1/kyvadlo.1 share/bash-completion/completions/kyvadlo \
         lib/cmake/kyvadlo/kyvadloConfig.cmake lib/cmake/kyvadlo/kyvadloConfigVersion.cmake; do
    [ -s "$prefix/$f" ] && ok || bad "not installed: $f"
done
for f in parallel.sh slurm.sbatch slurm-submit.sh slurm-one-node.sh; do
    [ -x "$prefix/share/kyvadlo/recipes/$f" ] && cmp -s "$prefix/share/kyvadlo/recipes/$f" "$src/recipes/$f" && ok || bad "recipe not installed: $f"
done

# From a folder that has nothing of the source tree: the data comes from PREFIX/share/kyvadlo
# (a gallery only the prefix has shows it), not from the source tree the build knows.
mkdir -p "$tmp/elsewhere" "$prefix/share/kyvadlo/scenes/prefix-only" && cd "$tmp/elsewhere"
"$k" list >"$tmp/list" 2>&1 && grep -q "^gallery prefix-only:" "$tmp/list" && grep -q "^gallery thesis:" "$tmp/list" \
    && grep -q "^styles: .*thesis" "$tmp/list" && ok || bad "installed list: $(cat "$tmp/list")"
rmdir "$prefix/share/kyvadlo/scenes/prefix-only"
"$k" gallery thesis -o thesis --quiet 2>"$tmp/err" && ok || bad "installed gallery thesis: $(cat "$tmp/err")"
for scene in "$prefix"/share/kyvadlo/scenes/thesis/*.toml; do
    name=$(basename "$scene" .toml)
    ls thesis/"$name".* >/dev/null 2>&1 && ok || bad "gallery thesis wrote nothing for $name"
done
for f in thesis/*.png; do
    [ "$(head -c 8 "$f" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || { bad "$f is not a PNG"; break; }
done
for f in thesis/*.pdf; do head -c 5 "$f" | grep -q '%PDF-' || { bad "$f is not a PDF"; break; }; done
# The same pixels as the source tree's references, rendered from the installed data and styles.
FONTCONFIG_FILE=$prefix/share/kyvadlo/fonts.conf "$k" compare --scenes "$prefix/share/kyvadlo/scenes/thesis" \
    --references "$src/tests/references" -o cmp --threshold 1 --max-pixels 0 >"$tmp/cmp" 2>&1 \
    && ok || bad "installed thesis scenes against the references: $(tail -5 "$tmp/cmp")"
"$k" render "$prefix/share/kyvadlo/scenes/teaching/01-large-amplitude.toml" -o video --quality draft --quiet 2>"$tmp/err" \
    && ok || bad "installed teaching video: $(cat "$tmp/err")"
if command -v ffprobe >/dev/null; then
    frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames,width,height \
             -of csv=p=0 video/01-large-amplitude.mp4 2>&1)
    [ "$frames" = "1280,720,240" ] && ok || bad "teaching video: width,height,frames = $frames, wanted 1280,720,240"
else
    bad "ffprobe is not installed (scripts/setup.sh installs ffmpeg)"
fi
# KYVADLO_DATA overrides the installed data.
mkdir -p "$tmp/data/styles" "$tmp/data/scenes/mine" && cp "$src/styles/test.toml" "$tmp/data/styles/only.toml"
KYVADLO_DATA=$tmp/data "$k" list >"$tmp/list" 2>&1
grep -q "^gallery mine:" "$tmp/list" && grep -q "^styles: only$" "$tmp/list" && ok || bad "KYVADLO_DATA ignored: $(cat "$tmp/list")"
# The installed GNU Parallel recipe runs the kyvadlo installed beside it (no KYVADLO, nothing on PATH).
printf '[scene]\nstyle = "test"\n[video]\nsize = [64, 48]\nfps = 10\nduration = "1s"\n[model]\nkind = "simple"\n[[panel]]\nkind = "pendulum"\nstarts = [["60deg", 0]]\n' >tiny.toml
"$k" render tiny.toml -o tiny-single --quiet && (unset KYVADLO; bash "$prefix/share/kyvadlo/recipes/parallel.sh" tiny.toml 2 tiny-parts >"$tmp/par" 2>&1) \
    && cmp -s tiny-single/tiny.mp4 tiny-parts/tiny.mp4 && ok || bad "the installed parallel.sh: $(cat "$tmp/par")"
# The simulation commands run in the lean executable, installed beside the full one.
"$k" period --phi0 1 >/dev/null && ok || bad "installed period"

# The man page: every command has its section; man renders it without warnings.
if command -v man >/dev/null; then
    MANWIDTH=100 man --warnings -l "$prefix/share/man/man1/kyvadlo.1" >"$tmp/man" 2>"$tmp/man.err"
    [ ! -s "$tmp/man.err" ] && ok || bad "man page warnings: $(head -5 "$tmp/man.err")"
    for c in period simulate render gallery merge compare "bench sim"; do
        grep -q "^   kyvadlo $c$" "$tmp/man" && ok || bad "man page has no section for kyvadlo $c"
    done
    grep -q -- "--max-pixels" "$tmp/man" && grep -q KYVADLO_DATA "$tmp/man" && ok || bad "man page lacks options or ENVIRONMENT"
    for f in parallel.sh slurm.sbatch slurm-submit.sh slurm-one-node.sh; do
        grep -q "PREFIX/share/kyvadlo/recipes/$f" "$tmp/man" && ok || bad "the man page does not name the installed $f"
    done
fi
# The completion: commands, a command's options, gallery names from the installed data.
complete_words() {  # WORDS... -> the completions of the last word
    PATH=$prefix/bin:$PATH bash -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _kyvadlo; printf "%s\n" "${COMPREPLY[@]}"' \
        _ "$prefix/share/bash-completion/completions/kyvadlo" "$@"
}
[ "$(complete_words kyvadlo rend)" = render ] && ok || bad "completion of 'rend': $(complete_words kyvadlo rend)"
complete_words kyvadlo render --sha | grep -qx -- --shard && ok || bad "completion of render --sha"
complete_words kyvadlo gallery th | grep -qx thesis && ok || bad "completion of gallery th: $(complete_words kyvadlo gallery th)"
complete_words kyvadlo bench sim --rep | grep -qx -- --repeat && ok || bad "completion of bench sim --rep"

# The CMake package: the example project's figure test passes against the installed prefix...
cp -r "$src/examples/figure-test" "$tmp/example"
if cmake -S "$tmp/example" -B "$tmp/example/build" -DCMAKE_PREFIX_PATH="$prefix" >"$tmp/cfg" 2>&1 \
    && cmake --build "$tmp/example/build" >>"$tmp/cfg" 2>&1; then
    ok
    ctest --test-dir "$tmp/example/build" --output-on-failure >"$tmp/ctest" 2>&1 && ok || bad "example figure test: $(cat "$tmp/ctest")"
    # ...and fails, naming the difference, once the scene changes.
    sed -i 's/levels = \[-7, -2, 4.5, 14, 20\]/levels = [-7, -2, 4.5, 14, 21]/' "$tmp/example/figures/phase-portrait.toml"
    grep -q "14, 21" "$tmp/example/figures/phase-portrait.toml" || bad "the example scene's levels were not changed"
    ctest --test-dir "$tmp/example/build" --output-on-failure >"$tmp/ctest" 2>&1
    [ $? -ne 0 ] && grep -q "phase-portrait: DIFFERENT" "$tmp/ctest" && grep -q "expected | difference | actual" "$tmp/ctest" \
        && ok || bad "the changed figure passed its test: $(cat "$tmp/ctest")"
    # The difference image is drawn at 100 dpi: the 50 dpi comparison's pixels as 2 x 2 blocks.
    png_size() { python3 -c "import struct,sys; d=open(sys.argv[1],'rb').read(24); print(*struct.unpack('>II',d[16:24]))" "$1"; }
    read -r rw rh < <(png_size "$tmp/example/references/phase-portrait.png")
    diff_png=$(find "$tmp/example/build" -name 'phase-portrait.diff.png' | head -1)
    [ -n "$diff_png" ] && [ "$(png_size "$diff_png")" = "$((2 * (3 * rw + 8))) $((2 * rh))" ] && ok \
        || bad "the difference image is $(png_size "$diff_png" 2>&1), wanted twice $((3 * rw + 8)) x $rh"
    # The update the documentation gives: through the test, by its name; then it passes.
    KYVADLO_UPDATE_REFERENCES=1 ctest --test-dir "$tmp/example/build" -R '^figure/phase-portrait$' --output-on-failure >"$tmp/ctest" 2>&1
    grep -q "phase-portrait: reference rewritten" "$tmp/ctest" && ! cmp -s "$tmp/example/references/phase-portrait.png" "$src/examples/figure-test/references/phase-portrait.png" \
        && ctest --test-dir "$tmp/example/build" >"$tmp/ctest" 2>&1 && ok \
        || bad "KYVADLO_UPDATE_REFERENCES=1 ctest -R NAME did not refresh the reference: $(cat "$tmp/ctest")"
else
    bad "example project: $(cat "$tmp/cfg")"
fi
# The reference is the file named, never another file of its folder: a test whose REFERENCE
# does not exist fails even though the folder holds the scene's own name; once it exists, it
# is the file compared.
mkdir -p "$tmp/named/figures" "$tmp/named/references"
cp "$src/examples/figure-test/figures/phase-portrait.toml" "$tmp/named/figures/"
cp "$src/examples/figure-test/references/phase-portrait.png" "$tmp/named/references/"
printf 'cmake_minimum_required(VERSION 3.25)\nproject(n NONE)\nfind_package(kyvadlo REQUIRED)\nenable_testing()\nkyvadlo_add_figure_test(portrait SCENE figures/phase-portrait.toml REFERENCE references/portrait.png)\n' >"$tmp/named/CMakeLists.txt"
if cmake -S "$tmp/named" -B "$tmp/named/build" -DCMAKE_PREFIX_PATH="$prefix" >"$tmp/cfg" 2>&1; then
    ctest --test-dir "$tmp/named/build" --output-on-failure >"$tmp/ctest" 2>&1
    [ $? -ne 0 ] && grep -q "portrait: no reference" "$tmp/ctest" && ok || bad "a test passed against another file than its REFERENCE: $(cat "$tmp/ctest")"
    cp "$tmp/named/references/phase-portrait.png" "$tmp/named/references/portrait.png"
    ctest --test-dir "$tmp/named/build" -V >"$tmp/ctest" 2>&1 && grep -q "portrait: ok" "$tmp/ctest" && ok \
        || bad "a test with its REFERENCE under another name: $(cat "$tmp/ctest")"
else
    bad "the project with a renamed reference: $(cat "$tmp/cfg")"
fi
# A misused function is a configure error that says what is allowed.
mkdir -p "$tmp/misuse" && printf 'cmake_minimum_required(VERSION 3.25)\nproject(m NONE)\nfind_package(kyvadlo REQUIRED)\nenable_testing()\nkyvadlo_add_figure_test(t SCENE missing.toml REFERENCE r.png)\n' >"$tmp/misuse/CMakeLists.txt"
cmake -S "$tmp/misuse" -B "$tmp/misuse/build" -DCMAKE_PREFIX_PATH="$prefix" >"$tmp/cfg" 2>&1
[ $? -ne 0 ] && grep -q "missing.toml" "$tmp/cfg" && grep -q "does not exist" "$tmp/cfg" && ok || bad "a missing SCENE was accepted: $(cat "$tmp/cfg")"

# The Debian package: its files and its dependencies (the libraries' packages and the fonts).
if command -v dpkg-deb >/dev/null && command -v dpkg-shlibdeps >/dev/null; then
    (cd "$tmp" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$tmp/deb" >"$tmp/cpack" 2>&1) || bad "cpack: $(cat "$tmp/cpack")"
    deb=$(ls "$tmp"/deb/kyvadlo_*.deb 2>/dev/null | head -1)
    if [ -n "$deb" ]; then
        dpkg-deb -c "$deb" | awk '{print $6}' >"$tmp/contents"
        for f in ./usr/bin/kyvadlo ./usr/bin/kyvadlo-figure ./usr/bin/kyvadlo-full ./usr/share/kyvadlo/styles/thesis.toml ./usr/share/kyvadlo/scenes/thesis/fig-4-1.toml \
                 ./usr/share/kyvadlo/fonts.conf ./usr/share/man/man1/kyvadlo.1 ./usr/share/bash-completion/completions/kyvadlo \
                 ./usr/lib/cmake/kyvadlo/kyvadloConfig.cmake ./usr/share/kyvadlo/recipes/parallel.sh ./usr/share/kyvadlo/recipes/slurm.sbatch ./usr/share/kyvadlo/recipes/slurm-submit.sh \
                 ./usr/share/kyvadlo/recipes/slurm-one-node.sh; do
            grep -qx -- "$f" "$tmp/contents" && ok || bad "the .deb lacks $f"
        done
        depends=$(dpkg-deb -f "$deb" Depends)
        for p in fonts-cmu fonts-dejavu-core libcairo2 libpango-1.0-0 libpangocairo-1.0-0 libavcodec libavformat librsvg2-2 libpoppler-glib8 libc6; do
            [[ ", $depends" == *", $p"* ]] && ok || bad "the .deb does not depend on $p: $depends"
        done
        [[ $depends != *-dev* ]] && ok || bad "the .deb depends on development packages: $depends"
        # The dependencies resolve from Debian's archive (a simulated install changes nothing).
        if [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null; then
            apt-get install -s "$deb" >"$tmp/apt" 2>&1 && grep -q "^Inst kyvadlo" "$tmp/apt" && ok || bad "apt-get install -s: $(tail -5 "$tmp/apt")"
        fi
    else
        bad "cpack made no kyvadlo_*.deb: $(cat "$tmp/cpack")"
    fi
else
    bad "dpkg-deb or dpkg-shlibdeps missing (dpkg-dev, installed by scripts/setup.sh)"
fi

echo "install: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
