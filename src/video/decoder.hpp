// Reading a video back: every frame decoded by libavcodec, in order, as yuv420p (for joining
// shards rendered on several machines).
#pragma once

#include "video/yuv.hpp"

#include <functional>
#include <string>

namespace kyvadlo::video {

// Calls `on_frame` with each decoded frame; returns how many there were. Throws
// kyvadlo::usage_error (with av_strerror's text) for an unreadable file or a frame that is not
// yuv420p, kyvadlo::error when memory runs out.
long long read_frames(const std::string& path, const std::function<void(yuv_frame&)>& on_frame);

}  // namespace kyvadlo::video
