// A frame's buffers as they go round the pipeline (pipeline.hpp): a worker draws a frame into
// them, the frame queue hands them to the encoder, and they come back to a worker for a later
// frame, already mapped. The yuv_frame is only the picture; what reusing it needs is here.
#pragma once

#include "core/pixel_box.hpp"
#include "video/yuv.hpp"

#include <cstdint>
#include <vector>

namespace kyvadlo::video {

struct reused_frame {
    yuv_frame picture;
    // Where the picture may differ from a background every frame of the video shares: the next
    // frame drawn into these buffers need be converted only there and where it differs itself.
    // Meaningless when the picture is not of the frame's size (new, or its planes kept by the
    // encoder): that frame is converted whole.
    std::vector<pixel_box> painted;
    // The picture is of a frame wholly under an opaque cover (an animation's title card): a
    // later frame under it needs no conversion at all.
    bool cover_only = false;
    // For an image animation (rgba_writer.hpp) the frame as drawn instead: RGBA, tightly packed.
    std::vector<std::uint8_t> rgba;
};

}  // namespace kyvadlo::video
