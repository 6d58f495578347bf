// Rendering an animation in N contiguous parts (on N machines, or N processes) and joining them
// into exactly the single-machine result. Each shard renders its frames (computing the motion
// from t = 0 itself, so no shard waits for another) and encodes them losslessly (x264, CRF 0:
// the decoded frames are the drawn frames, bit for bit); it writes NAME.shard-I-of-N.mp4 and a
// manifest NAME.shard-I-of-N.toml. The merge checks the manifests (the same scene bytes,
// options, kyvadlo version and shard count; every shard once; the frames contiguous; each part's
// checksum), decodes the parts in order and encodes them once with the scene's settings: the
// same bytes as one `kyvadlo render` of the whole scene, at the cost of one encode.
#pragma once

#include "scene/animate.hpp"
#include "scene/render_scene.hpp"
#include "scene/scene.hpp"
#include "scene/shard_id.hpp"

#include <string>
#include <utility>
#include <vector>

namespace kyvadlo::scene {

// The options a shard was rendered with, which change its output; its manifest records them
// (with the kyvadlo version) and the merge takes them from there. Empty: not given.
struct shard_options {
    std::string quality, format, style, lang;
    std::vector<std::string> sets;  // --set KEY=VALUE, in order
};

// What must agree between the shards and the merge: the scene file's bytes, the options and the
// kyvadlo version.
std::string shard_fingerprint(const scene& sc, const shard_options& o);

// The options the shards of the scene named `scene_name` in `dir` were rendered with; every
// option in `given` that is not empty must be the same (usage_error naming the option, both
// values and a manifest otherwise), as must the shards' among themselves. Reads only the
// manifests (each at most 16 KiB, checked before parsing).
shard_options shard_options_of(const std::string& dir, const std::string& scene_name, const shard_options& given);

// Renders shard `s` of the animation into `req.out_dir`; returns the part's path.
std::string render_animation_shard(const scene& sc, const animate_request& req, shard_id s, const shard_options& o);

// Joins the shards found in `dir` into dir/NAME.FORMAT; refuses (usage_error, nothing written)
// missing, repeated or mismatched shards: another scene file, another version, another count,
// a part whose bytes differ from the checksum in its manifest, a part named by a path (absolute
// or with a folder) instead of a file name beside the manifest. Returns the merged video's path.
std::string merge_animation(const scene& sc, const animate_request& req, const shard_options& o);

// A figure with panels sharded by rows (panel_unit::shards: flip maps): shard `s` computes the
// band of rows [rows (I-1)/N, rows I/N) of each and writes them as raw doubles
// (NAME.shard-I-of-N.f64) with a manifest; `merge_figure` assembles the grids and renders the
// figure: the same bytes as one render. A figure without such a panel is one piece (usage_error).
std::string render_figure_shard(const scene& sc, const std::string& out_dir, shard_id s, const shard_options& o);
render_report merge_figure(const scene& sc, const render_request& req, const shard_options& o);

}  // namespace kyvadlo::scene
