#include "scene/render_batch.hpp"

#include "core/error.hpp"
#include "core/interrupt.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <map>
#include <thread>

#include <fmt/format.h>

namespace kyvadlo::scene {

std::vector<render::format> parse_format_list(const std::string& list) {
    std::vector<render::format> out;
    if (list.empty()) return out;
    std::size_t start = 0;
    while (start <= list.size()) {
        const auto comma = list.find(',', start);
        const std::string item = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        const auto f = render::parse_format(item);
        if (!f) throw value_error("--format", fmt::format("'{}'", item), std::string(render::format_names) + " (comma-separated)");
        out.push_back(*f);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return out;
}

bool is_figure_format(std::string_view name) { return render::parse_format(name).has_value(); }

bool is_animation_format(std::string_view name) { return name == "mp4" || name == "webm" || name == "gif" || name == "webp" || name == "png"; }

batch parse_batch(const std::vector<std::string>& files, const parse_options& po, std::vector<std::string>& warnings) {
    batch b;
    for (const auto& f : files) {
        auto sc = parse_scene_file(f, po);
        for (const auto& p : sc.panels) warnings.insert(warnings.end(), p.warnings.begin(), p.warnings.end());
        (sc.animation ? b.animations : b.figures).push_back(std::move(sc));
    }
    return b;
}

void check_output_names(const batch& b, const std::string& out_dir) {
    std::map<std::string, std::string> owner;
    for (const auto* list : {&b.figures, &b.animations})
        for (const auto& sc : *list)
            if (const auto [it, fresh] = owner.emplace(sc.name, sc.file); !fresh)
                throw usage_error(fmt::format("{} and {} both name their output '{}' in {}: allowed: one scene of a name in one render "
                                              "(rename one with [scene] name, or render them into different folders)",
                                              it->second, sc.file, sc.name, out_dir));
}

batch_formats select_formats(const batch& b, const std::string& list) {
    const bool png = list == "png";
    const bool video_format = is_animation_format(list);
    if (!b.animations.empty() && !list.empty() && !video_format)
        throw value_error("--format", fmt::format("'{}'", list), "mp4, webm, gif, webp or png for an animation");
    if (!b.figures.empty() && video_format && !png)
        throw value_error("--format", fmt::format("'{}'", list), std::string(render::format_names) + " for a figure");
    batch_formats out;
    if (!video_format || png) out.figures = parse_format_list(list);
    if (video_format) out.animations = list;
    return out;
}

std::vector<std::string> shard_of_files(const std::vector<std::string>& files, int index, int count) {
    const std::size_t n = files.size(), i0 = n * std::size_t(index - 1) / std::size_t(count), i1 = n * std::size_t(index) / std::size_t(count);
    return {files.begin() + long(i0), files.begin() + long(i1)};
}

batch_report render_figures(const std::vector<scene>& figures, render_request req, int threads) {
    batch_report out;
    if (figures.empty()) return out;
    struct job {
        render_report report;
        std::exception_ptr failure;
    };
    std::vector<job> jobs(figures.size());
    const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
    out.threads = threads > 0 ? std::size_t(threads) : hw;
    const std::size_t scene_threads = std::min(out.threads, figures.size());
    req.threads = int(std::max<std::size_t>(1, out.threads / scene_threads));
    const auto t0 = std::chrono::steady_clock::now();
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        for (std::size_t k = next++; k < figures.size(); k = next++) {
            if (interrupt_requested()) break;  // the scenes not started yet are not started
            try {
                jobs[k].report = render_scene(figures[k], req);
            } catch (...) {
                jobs[k].failure = std::current_exception();
            }
        }
    };
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < scene_threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    for (const auto& j : jobs)
        if (j.failure) std::rethrow_exception(j.failure);
    throw_if_interrupted();
    for (auto& j : jobs) out.reports.push_back(std::move(j.report));
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

}  // namespace kyvadlo::scene
