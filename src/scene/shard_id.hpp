// Which part of a render a shard is ("I/N"): read by the figure commands (a gallery's share of
// its scenes) as well as by the shards themselves, so it needs no encoding stage.
#pragma once

#include <string>
#include <utility>

namespace kyvadlo::scene {

struct shard_id {
    int index = 1, count = 1;  // 1-based: shard `index` of `count`
};

// "I/N" with 1 <= I <= N <= 100000; usage_error otherwise.
shard_id parse_shard(const std::string& text);

// The frames [first, end) of shard `s` of an animation of `frames` frames.
std::pair<long long, long long> shard_frames(long long frames, shard_id s);

}  // namespace kyvadlo::scene
