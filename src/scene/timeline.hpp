// An animation's clock: which simulation time each moment of the video shows. A speed
// (simulation seconds per video second) and, for parts of the video, segments that run at their
// own speed up to a simulation time, or hold a still for a while.
#pragma once

#include <cstddef>
#include <vector>

namespace kyvadlo::scene {

struct time_segment {
    double until = 0;  // s of simulation time at which a running segment ends
    double speed = 1;  // simulation seconds per video second while it runs
    double hold = 0;   // > 0: a still of this many video seconds instead, at the segment's start
};

struct timeline {
    double speed = 1;                    // after the last segment (and without any)
    std::vector<time_segment> segments;  // in order: running segments' `until` increasing
};

// Simulation time shown at video time v (s): piecewise linear, continuous, never decreasing.
// In the first segment it is v * speed exactly, so a video slowed by a power of two shows the
// very times of one at a faster frame rate.
double sim_time(const timeline& tl, double v);
// Simulation seconds per video second at video time v: 0 in a hold.
double speed_at(const timeline& tl, double v);
// The video time at which segment i starts (i == segments.size(): where the last one ends).
double segment_start(const timeline& tl, std::size_t i);

}  // namespace kyvadlo::scene
