// An animation's clock and title card as [video] writes them: `speed`, [[video.segment]],
// `show_speed`, `title_card`, `subtitle`.
#pragma once

#include "scene/scene.hpp"
#include "scene/toml_reader.hpp"

namespace kyvadlo::scene {

// Reads those keys of [video] into sc.video; sc.video.frames and sc.title are already known.
void read_video_timing(const table_reader& v, scene& sc);

// The video's length, s (its frames at its frame rate).
double video_seconds(const video_spec& vs);

}  // namespace kyvadlo::scene
