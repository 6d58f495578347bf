#!/usr/bin/env bash
# render --plan: the video-time map of an animation and its estimate, printed without drawing or
# writing anything (from the figure executable: no encoding stage loaded); --set applies; the
# warnings reach the output; a figure has no timeline; --shard is refused.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
printf '[scene]\nstyle = "test"\ntitle = "T"\n[video]\nsize = [640, 360]\nfps = 30\nduration = "5s"\ntitle_card = "1.5s"\n[[video.segment]]\nhold = "1.5s"\n[[video.segment]]\nuntil = "9s"\n[model]\nkind = "simple"\n[[panel]]\nkind = "pendulum"\nstarts = [["170deg", 0]]\n[[text]]\ntext = "look"\nposition = [0.5, 0.1]\nat = "1s"\nuntil = "4s"\nfade = "0.5s"\n' >"$tmp/a.toml"

"$k" render "$tmp/a.toml" --plan -o "$tmp/out" >"$tmp/plan" 2>"$tmp/err" || bad "render --plan: $(cat "$tmp/err")"
[ ! -e "$tmp/out" ] && ok || bad "render --plan wrote $(ls "$tmp/out")"
grep -q "640 x 360 px, 30 frames/s, 5.000 s of video, 150 frames" "$tmp/plan" && ok || bad "the plan's header: $(cat "$tmp/plan")"
grep -Eq "^ +0.000 - 1.500 +\(over the motion\) +title card \(fades out from 1.125 s\)" "$tmp/plan" && ok || bad "title card line: $(cat "$tmp/plan")"
grep -Eq "^ +0.000 - 1.500 +0.000 - 0.000 +hold +\[\[video.segment\]\] 1" "$tmp/plan" && ok || bad "hold line: $(cat "$tmp/plan")"
grep -Eq "^ +1.500 - 5.000 +0.000 - 3.500 +1x +\[\[video.segment\]\] 2" "$tmp/plan" && ok || bad "segment line: $(cat "$tmp/plan")"
grep -Eq "^ +1.000 - 4.000 .*\[\[text\]\] 1 \(fades 0.5 s in, 0.5 s out\): look" "$tmp/plan" && ok || bad "text line: $(cat "$tmp/plan")"
grep -q "^warning: \[\[video.segment\]\] 2: until = 9 s is never reached: the video ends at 5 s, at 3.5 s of simulation" "$tmp/plan" && ok \
    || bad "no warning for the unreached until: $(cat "$tmp/plan")"
grep -q "^warning: \[\[text\]\] 1: at = 1 s starts in the hold of \[\[video.segment\]\] 1" "$tmp/plan" && grep -q "^warning: \[\[text\]\] 1: at = 1 s starts under the title card" "$tmp/plan" \
    && ok || bad "no warnings for the text: $(cat "$tmp/plan")"
grep -Eq "^estimate: [0-9.]+ to [0-9.]+ s to render on a 2-core machine \(docs/performance.md\), peak memory about [0-9]+ MB$" "$tmp/plan" && ok \
    || bad "the estimate: $(cat "$tmp/plan")"
# --set changes the plan as it changes the render: a longer video reaches until = 9 s (at 10.5 s).
"$k" render "$tmp/a.toml" --plan --set video.duration='"12s"' >"$tmp/plan" 2>&1
grep -Eq "^ +1.500 - 10.500 +0.000 - 9.000 +1x +\[\[video.segment\]\] 2" "$tmp/plan" && grep -Eq "^ +10.500 - 12.000 +9.000 - 10.500 +1x +after the segments" "$tmp/plan" \
    && ! grep -q "never reached" "$tmp/plan" && ok || bad "--plan with --set video.duration: $(cat "$tmp/plan")"
# Four times the pixels: four times the time, and more memory.
est() { sed -n 's/^estimate: \([0-9.]*\) to \([0-9]*\) s .* about \([0-9]*\) MB$/\2 \3/p' "$1"; }
"$k" render "$tmp/a.toml" --plan --set video.size=[1920,1080] --set video.duration='"60s"' >"$tmp/p1" 2>&1
"$k" render "$tmp/a.toml" --plan --set video.size=[3840,2160] --set video.duration='"60s"' >"$tmp/p4" 2>&1
read -r t1 m1 < <(est "$tmp/p1"); read -r t4 m4 < <(est "$tmp/p4")
[ "$m1" = 337 ] && [ "$m4" = 1016 ] && [ "$t4" -ge $((4 * t1 - 4)) ] && [ "$t4" -le $((4 * t1)) ] && ok || bad "estimates at 1080p ($t1 s, $m1 MB) and 4K ($t4 s, $m4 MB)"
# The figure executable answers: no libav is loaded for a plan.
if LD_DEBUG=libs "$k" render "$tmp/a.toml" --plan 2>&1 >/dev/null | grep -q "libavcodec"; then bad "render --plan loaded libavcodec"; else ok; fi
# A figure has no timeline; --shard is refused.
printf '[scene]\nstyle = "test"\n[model]\nkind = "simple"\n[[panel]]\nkind = "phase-portrait"\n' >"$tmp/fig.toml"
"$k" render "$tmp/fig.toml" --plan >"$tmp/plan" 2>&1 && grep -q "fig.toml: a figure (.*): no timeline to plan" "$tmp/plan" && ok || bad "figure --plan: $(cat "$tmp/plan")"
"$k" render "$tmp/a.toml" --plan --shard 1/2 >/dev/null 2>"$tmp/err"
[ $? -eq 2 ] && grep -q "\-\-plan prints the whole video's plan: give it without --shard" "$tmp/err" && ok || bad "--plan --shard: $(cat "$tmp/err")"
finish plan
