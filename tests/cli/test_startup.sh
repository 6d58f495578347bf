#!/usr/bin/env bash
# Start-up: a figure command loads no library it does not use; text alone (help, the version,
# explain) is printed by `kyvadlo` itself, as the executable that runs the command prints it.
# `kyvadlo` runs list itself and hands render, gallery and explain to kyvadlo-figure, which
# links no libav*, librsvg or poppler; an animation (or merge) is handed on to kyvadlo-full,
# which loads them. The loaded libraries are read from the
# dynamic loader's own log (LD_DEBUG=libs, across every exec), so a link that pulls libav back
# into the figure path fails here; the animation shows that the log does see libav when it loads.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
here=$(cd "$(dirname "$0")/../.." && pwd)
cd "$here" || exit 1
unused='libavcodec|libavformat|libavutil|librsvg|libpoppler'

# loaded CMD...: the shared libraries CMD and the executables it execs initialised.
loaded() { LD_DEBUG=libs "$@" 2>&1 >/dev/null | sed -n 's/.*calling init: //p' | sort -u; }

figure=$(dirname "$k")/kyvadlo-figure
[ -x "$figure" ] && ok || bad "no kyvadlo-figure beside $k"
libs=$(ldd "$figure")
grep -Eq "$unused" <<<"$libs" && bad "kyvadlo-figure links: $(grep -E "$unused" <<<"$libs" | tr '\n' ' ')" || ok

printf '[scene]\nstyle = "test"\nsize = ["4cm", "3cm"]\nformats = ["svg"]\n[model]\nkind = "simple"\n[[panel]]\nkind = "phase-portrait"\n' >"$tmp/fig.toml"
printf '[scene]\nstyle = "test"\n[video]\nsize = [64, 48]\nfps = 10\nduration = "0.5s"\n[model]\nkind = "simple"\n[[panel]]\nkind = "pendulum"\nstarts = [["60deg", 0]]\n' >"$tmp/anim.toml"
for cmd in "list" "explain phase-portrait" "render $tmp/fig.toml -o $tmp/a --quiet" "render scenes/thesis/fig-4-1.toml --format svg -o $tmp/b --quiet"; do
    read -ra argv <<<"$cmd"
    libs=$(loaded "$k" "${argv[@]}")
    grep -q 'libcairo' <<<"$libs" || [ "${argv[0]}" = explain ] || [ "${argv[0]}" = list ] || bad "kyvadlo $cmd: no libcairo in the loader's log (is LD_DEBUG read?)"
    grep -Eq "$unused" <<<"$libs" && bad "kyvadlo $cmd loads: $(grep -E "$unused" <<<"$libs" | tr '\n' ' ')" || ok
done
# The figure is the one kyvadlo-full draws.
"$(dirname "$k")/kyvadlo-full" render "$tmp/fig.toml" -o "$tmp/full" --quiet && cmp -s "$tmp/a/fig.svg" "$tmp/full/fig.svg" && ok ||
    bad "kyvadlo-figure's SVG differs from kyvadlo-full's"

# What needs the encoding stage reaches kyvadlo-full: a figure and an animation in one render
# (both written), and merge.
libs=$(loaded "$k" render "$tmp/fig.toml" "$tmp/anim.toml" -o "$tmp/c" --quiet)
grep -q 'libavcodec' <<<"$libs" && [ -s "$tmp/c/anim.mp4" ] && [ -s "$tmp/c/fig.svg" ] && ok ||
    bad "a render with an animation: $(ls -A "$tmp/c" 2>&1 | tr '\n' ' '), libavcodec $(grep -c libavcodec <<<"$libs") times in the log"
"$k" merge "$tmp/anim.toml" -o "$tmp/none" >/dev/null 2>"$tmp/err"
[ $? -eq 2 ] && grep -q "no shards of 'anim'" "$tmp/err" && ok || bad "merge through the front: $(cat "$tmp/err")"

# Every command reaches an executable that knows it (cli/command_table.hpp sends each to one).
commands=$("$(dirname "$k")/kyvadlo-full" --help | sed -n '/^Subcommands:/,$s/^  \([a-z]\+\) .*/\1/p')
[ "$(wc -w <<<"$commands")" -ge 14 ] && ok || bad "kyvadlo-full --help lists: $commands"
for cmd in $commands; do
    "$k" "$cmd" --help >/dev/null 2>"$tmp/err" && ok || bad "kyvadlo $cmd --help: $(cat "$tmp/err")"
done

# Help, the version and explain: `kyvadlo` prints the texts it captured from the executables
# that run those commands, the same bytes (standard output, error and status) as they print
# with the same argv[0], and loads no drawing library for them.
home() { case "$1" in render | gallery | explain) echo "$(dirname "$k")/kyvadlo-figure" ;; *) echo "$(dirname "$k")/kyvadlo-full" ;; esac; }
topics=$("$k" explain --help | sed -n 's/^ *NAME TEXT *A table or a panel kind: //p' | tr -d ',')
[ "$(wc -w <<<"$topics")" -ge 25 ] && ok || bad "explain --help lists: $topics"
lines=("" "--help" "-h" "--version" "explain" "explain --markdown")
for cmd in $commands; do lines+=("$cmd --help" "$cmd -h"); done
for t in $topics; do lines+=("explain $t"); done
for line in "${lines[@]}"; do
    read -ra argv <<<"$line"
    "$k" "${argv[@]}" >"$tmp/front.out" 2>"$tmp/front.err"
    rf=$?
    (exec -a "$k" "$(home "${argv[0]:-}")" "${argv[@]}") >"$tmp/home.out" 2>"$tmp/home.err"
    rh=$?
    [ "$rf" = "$rh" ] && cmp -s "$tmp/front.out" "$tmp/home.out" && cmp -s "$tmp/front.err" "$tmp/home.err" && ok ||
        bad "kyvadlo $line: status $rf against $rh; $(diff "$tmp/front.out" "$tmp/home.out" | head -3) $(diff "$tmp/front.err" "$tmp/home.err" | head -3)"
done
"$k" --version | grep -Eq '^kyvadlo [0-9]+[.][0-9]+[.][0-9]+$' && ok || bad "kyvadlo --version: $("$k" --version 2>&1)"
for cmd in "--help" "explain phase-portrait" "explain --markdown" "render --help"; do
    read -ra argv <<<"$cmd"
    libs=$(loaded "$k" "${argv[@]}")
    grep -Eq 'libcairo|libpango|libav' <<<"$libs" && bad "kyvadlo $cmd loads: $(grep -E 'libcairo|libpango|libav' <<<"$libs" | tr '\n' ' ')" || ok
done
# What was not captured still reaches its executable: a topic that is not one.
"$k" explain no-such-kind >/dev/null 2>"$tmp/err"
[ $? -eq 2 ] && grep -q "neither a table nor a panel kind" "$tmp/err" && ok || bad "explain no-such-kind: $(cat "$tmp/err")"
# A first word that is no command says so, and lists the commands.
"$k" bogus >/dev/null 2>"$tmp/err"
[ $? -eq 2 ] && grep -q "'bogus' is not a command; the commands: period, simulate" "$tmp/err" && ok || bad "kyvadlo bogus: $(cat "$tmp/err")"

finish "startup"
