#include "scene/shard_id.hpp"

#include "core/error.hpp"
#include "scene/limits.hpp"

#include <sstream>

#include <fmt/format.h>

namespace kyvadlo::scene {

shard_id parse_shard(const std::string& text) {
    shard_id s;
    char slash = 0;
    std::istringstream in(text);
    if (!(in >> s.index >> slash >> s.count) || slash != '/' || !in.eof() || s.index < 1 || s.count < 1 || s.index > s.count || s.count > max_shards)
        throw value_error("--shard", fmt::format("'{}'", text), fmt::format("I/N with 1 <= I <= N <= {}, e.g. 2/8", max_shards));
    return s;
}

std::pair<long long, long long> shard_frames(long long frames, shard_id s) {
    return {frames * (s.index - 1) / s.count, frames * s.index / s.count};
}

}  // namespace kyvadlo::scene
