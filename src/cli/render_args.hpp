// What `render` and `gallery` share between the figure commands (cmd_render.cpp, linked by
// kyvadlo-figure and kyvadlo-full) and their part that needs the encoding stage
// (cmd_render_video.cpp: animations, shards and merge, linked only by kyvadlo-full).
#pragma once

#include "scene/limits.hpp"
#include "scene/scene.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace kyvadlo::cli {

struct render_args {
    std::vector<std::string> scenes;
    std::string out = "output", formats, style, lang = "cs", gallery, quality;
    bool quiet = false;
    bool plan = false;  // --plan: print each animation's timeline and estimate, draw nothing
    bool strict = false;  // warnings end the run with exit status 1
    int threads = 0;  // 0: one per core
    double dpi = 0;   // 0: the scene's
    scene::limits limits;
    std::string shard;  // I/N: animations by frames, galleries by scenes
    std::string data_root;  // data panels' files may lie below this folder
    std::vector<std::string> sets;  // --set KEY=VALUE, in order
};

// Adds --set KEY=VALUE (any number of times) to a command that reads scenes; `help` is its
// help text (the default: what render says).
void add_set_option(CLI::App& sub, std::vector<std::string>& sets, const std::string& help = "");

// How the figure commands reach the encoding stage, which kyvadlo-figure does not link: a
// render whose scenes include an animation, or any --shard of render (both written by
// shards.cpp), reaches it after every scene is parsed and before anything is written or printed.
struct video_part {
    // kyvadlo-figure: runs the whole command line again in kyvadlo-full; does not return.
    void (*hand_over)() = nullptr;
    // kyvadlo-full: renders the animations and the figures' shards (emptying `figures` when it
    // sharded them).
    void (*render)(std::vector<scene::scene>& figures, const std::vector<scene::scene>& animations, const render_args& a,
                   const std::string& out_dir) = nullptr;
    // kyvadlo-full: adds `merge` (registered after gallery, the order --help shows).
    void (*add_merge)(CLI::App& app) = nullptr;
};

void add_render_commands(CLI::App& app, const video_part& video);

// kyvadlo-full's video_part (cmd_render_video.cpp).
video_part full_video_part();

}  // namespace kyvadlo::cli
