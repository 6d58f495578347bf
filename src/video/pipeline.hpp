// The frames of a video drawn by several workers and handed, in order, through a bounded queue
// (frame_queue) to one consumer, the encoder: the output does not depend on how many workers
// there are. Workers start at `first_workers` and are added, up to `max_workers`, while the
// consumer waits on them.
#pragma once

#include "video/reused_frame.hpp"

#include <functional>

namespace kyvadlo::video {

// Draws frame k into `f` (buffers an earlier frame may have left, with where that frame
// differs from the background), or writes the frame elsewhere and leaves `f` as it is.
using draw_frame = std::function<void(long long k, reused_frame& f)>;

struct pipeline_options {
    long long first = 0, end = 0;  // frames [first, end)
    int max_workers = 1;
    int first_workers = 1;
    // Called on the consumer's thread after each frame (done so far, of how many).
    std::function<void(long long done, long long total)> progress;
};

// Runs the pipeline: `make_worker` is called on each worker's thread for its own drawing
// function (its canvas), `consume` gets frame first + i's picture as i = 0, 1, ... on the
// calling thread (it may take the picture's planes, or read its rgba).
// SIGINT and SIGTERM end it (core/interrupt.hpp); the first exception of a worker or of the
// consumer cancels the rest and is rethrown. Returns how many workers ran.
int run_pipeline(const pipeline_options& opt, const std::function<draw_frame()>& make_worker,
                 const std::function<void(reused_frame& f)>& consume);

}  // namespace kyvadlo::video
