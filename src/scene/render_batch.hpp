// A batch of scene files as `kyvadlo render` and `kyvadlo gallery` render them: every file
// parsed before anything is written, output names checked against each other, the figures
// drawn on worker threads. Animations and shards go to the encoding stage (animate.hpp,
// shards.hpp), which this file does not link.
#pragma once

#include "render/surface.hpp"
#include "scene/render_scene.hpp"
#include "scene/scene.hpp"

#include <string>
#include <vector>

namespace kyvadlo::scene {

// "svg,pdf" into formats; a value_error naming --format otherwise.
std::vector<render::format> parse_format_list(const std::string& list);
// Whether `name` ("png", "pdf", ...) is a figure's format.
bool is_figure_format(std::string_view name);
// Whether `name` is an animation's format: mp4, webm, gif, webp, or png (numbered frames).
bool is_animation_format(std::string_view name);

struct batch {
    std::vector<scene> figures, animations;  // in the order of the files
};

// Parses every file (a bad one stops the batch before anything is written or drawn). The
// panels' warnings are appended to `warnings` as each file is read, so that a caller still
// holds those of the files before a bad one.
batch parse_batch(const std::vector<std::string>& files, const parse_options& po, std::vector<std::string>& warnings);

// Refuses two scenes of one output name in `out_dir`: one would overwrite the other, which one
// depending on timing.
void check_output_names(const batch& b, const std::string& out_dir);

// What a --format list means for a batch: the figures' formats (empty: each scene's own) and the
// animations' container ("": each scene's own). "png" is both a figure's PNG and an animation's
// numbered frames; mp4 and webm are for animations only.
struct batch_formats {
    std::vector<render::format> figures;
    std::string animations;
};
batch_formats select_formats(const batch& b, const std::string& list);

// The files of shard I of N of a batch (a gallery's shard): a contiguous share, each scene whole.
std::vector<std::string> shard_of_files(const std::vector<std::string>& files, int index, int count);

struct batch_report {
    std::vector<render_report> reports;  // one a figure, in order
    double seconds = 0;
    std::size_t threads = 1;
};

// Renders the figures: scenes on worker threads (`threads`, 0: one per core) and each scene's
// formats on the threads left; the bytes do not depend on the order or the thread anything
// runs in. Once an interrupt is requested no further scene starts; the first failure is
// rethrown after every started scene has ended.
batch_report render_figures(const std::vector<scene>& figures, render_request req, int threads);

}  // namespace kyvadlo::scene
