#include "scene/timeline.hpp"

namespace kyvadlo::scene {

namespace {

// Where video time v falls: the simulation time there and the speed of the part it is in.
struct moment {
    double sim = 0, speed = 1;
};

moment locate(const timeline& tl, double v) {
    double s = 0, v0 = 0;  // where the current segment starts, in simulation and video time
    for (const auto& seg : tl.segments) {
        if (seg.hold > 0) {
            if (v < v0 + seg.hold) return {s, 0};
            v0 += seg.hold;
            continue;
        }
        const double length = (seg.until - s) / seg.speed;  // video seconds
        if (v < v0 + length) return {s + (v - v0) * seg.speed, seg.speed};
        s = seg.until;
        v0 += length;
    }
    return {s + (v - v0) * tl.speed, tl.speed};
}

}  // namespace

double sim_time(const timeline& tl, double v) { return locate(tl, v).sim; }

double speed_at(const timeline& tl, double v) { return locate(tl, v).speed; }

double segment_start(const timeline& tl, std::size_t i) {
    double s = 0, v0 = 0;
    for (std::size_t j = 0; j < i && j < tl.segments.size(); ++j) {
        const auto& seg = tl.segments[j];
        if (seg.hold > 0) {
            v0 += seg.hold;
        } else {
            v0 += (seg.until - s) / seg.speed;
            s = seg.until;
        }
    }
    return v0;
}

}  // namespace kyvadlo::scene
