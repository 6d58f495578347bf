// An animation's plan, before anything is drawn (`kyvadlo render --plan`): where the title
// card, each segment and each text fall in video time, against simulation time; the frame
// count; an estimate of the render's time and peak memory at the scene's size; and warnings for
// what the video will not show as the file seems to mean.
#pragma once

#include "scene/scene.hpp"

#include <string>
#include <vector>

namespace kyvadlo::scene {

// One stretch of the video: [video_from, video_to) s shows simulation times [sim_from, sim_to]
// at `speed` (0: a hold). `what` names it ("title card", "[[video.segment]] 2", "after the
// segments").
struct plan_row {
    std::string what;
    double video_from = 0, video_to = 0, sim_from = 0, sim_to = 0, speed = 1;
};

struct plan_text {
    std::size_t index = 0;  // [[text]] N
    std::string markup;
    double at = 0, until = 0, fade_in = 0, fade_out = 0;
};

// Estimates from measured renders (docs/performance.md): the time as the range the teaching
// scenes' measured rates give at this size, the peak memory on the line through their largest
// measured peaks at 1080p and 4K. Both for libx264's veryfast preset (and ultrafast in draft).
struct plan_estimate {
    double seconds_low = 0, seconds_high = 0;
    double peak_mb = 0;
    bool measured_preset = true;  // false: a preset no measurement was made with
};

struct plan {
    double duration = 0;  // s of video
    long long frames = 0;
    double title_card = 0, title_fade = 0;  // s; the card fades out over its last title_fade s
    std::vector<plan_row> rows;
    std::vector<plan_text> texts;
    plan_estimate estimate;
    std::vector<std::string> warnings;
};

// The plan of an animation (sc.animation) rendered at `quality` ("", "draft" or "final").
plan plan_of(const scene& sc, const std::string& quality);

// The plan as printed: a table of the stretches, the texts, the frames and the estimate.
std::string format_plan(const scene& sc, const plan& p);

}  // namespace kyvadlo::scene
