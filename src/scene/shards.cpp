#include "scene/shards.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "video/decoder.hpp"
#include "video/encoder.hpp"
#include "sim/flip_map.hpp"

#include "scene/toml_reader.hpp"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>

namespace kyvadlo::scene {

namespace {

namespace fs = std::filesystem;

constexpr const char* version = KYVADLO_VERSION;  // the project's version, from CMake

std::string part_name(const scene& sc, shard_id s, const char* ext) { return fmt::format("{}.shard-{}-of-{}.{}", sc.name, s.index, s.count, ext); }

struct shard_part {
    fs::path manifest, data;
    toml::table t;
};

// The shards of `sc` in `dir`, checked against each other and the scene: the same version,
// fingerprint and count; every index 1..N once; `check` looks at each manifest's ranges.
std::map<int, shard_part> collect_shards(const scene& sc, const fs::path& dir, const std::string& fingerprint, const std::string& kind,
                                         const std::function<void(const shard_part&, shard_id)>& check) {
    const std::string prefix = sc.name + ".shard-";
    std::map<int, shard_part> parts;
    int count = 0;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        const std::string f = e.path().filename().string();
        if (!f.starts_with(prefix) || e.path().extension() != ".toml") continue;
        shard_part p;
        p.manifest = e.path();
        p.t = parse_toml_file(e.path().string());
        const auto fp = p.t["fingerprint"].value_or(std::string());
        const auto ver = p.t["kyvadlo"].value_or(std::string());
        const int index = int(p.t["shard"].value_or(0LL)), of = int(p.t["of"].value_or(0LL));
        if (ver != version)
            throw usage_error(fmt::format("{}: rendered by kyvadlo {}, this is {}: render the shards again", e.path().string(), ver, version));
        if (fp != fingerprint)
            throw usage_error(fmt::format("{}: rendered from another scene file or with other options (fingerprint {}, this scene {})",
                                          e.path().string(), fp, fingerprint));
        if (p.t["kind"].value_or(std::string()) != kind)
            throw usage_error(fmt::format("{}: a shard of a {}, not of a {}", e.path().string(), p.t["kind"].value_or(std::string("?")), kind));
        check_shard_count(of, e.path().string());
        if (count == 0) count = of;
        if (of != count || of < 1)
            throw usage_error(fmt::format("{}: shard {} of {}, but other shards are of {}: shards of different counts", e.path().string(), index, of, count));
        if (index < 1 || index > of) throw usage_error(fmt::format("{}: shard index {} outside 1..{}", e.path().string(), index, of));
        if (parts.count(index)) throw usage_error(fmt::format("{}: shard {} is there twice", e.path().string(), index));
        p.data = dir / p.t["part"].value_or(std::string());
        if (!fs::exists(p.data)) throw usage_error(fmt::format("{}: its part {} is missing", e.path().string(), p.data.string()));
        check(p, {index, of});
        parts[index] = std::move(p);
    }
    if (count == 0) throw usage_error(fmt::format("{}: no shards of '{}' (NAME.shard-I-of-N.toml)", dir.string(), sc.name));
    std::string missing;
    for (int i = 1; i <= count; ++i)
        if (!parts.count(i)) missing += fmt::format("{}{}", missing.empty() ? "" : ", ", i);
    if (!missing.empty()) throw usage_error(fmt::format("{}: shard(s) {} of {} of '{}' missing; nothing merged", dir.string(), missing, count, sc.name));
    return parts;
}

std::string manifest_text(const scene& sc, const std::string& fingerprint, shard_id s, const char* kind, const std::string& part,
                          const std::string& ranges) {
    return fmt::format("# kyvadlo shard manifest\nkyvadlo = \"{}\"\nkind = \"{}\"\nscene = \"{}\"\nfingerprint = \"{}\"\nshard = {}\nof = {}\n{}part = \"{}\"\n",
                       version, kind, sc.name, fingerprint, s.index, s.count, ranges, part);
}


}  // namespace

shard_id parse_shard(const std::string& text) {
    shard_id s;
    char slash = 0;
    std::istringstream in(text);
    if (!(in >> s.index >> slash >> s.count) || slash != '/' || !in.eof() || s.index < 1 || s.count < 1 || s.index > s.count || s.count > 100000)
        throw value_error("--shard", fmt::format("'{}'", text), "I/N with 1 <= I <= N <= 100000, e.g. 2/8");
    return s;
}

std::pair<long long, long long> shard_frames(long long frames, shard_id s) {
    return {frames * (s.index - 1) / s.count, frames * s.index / s.count};
}

std::string shard_fingerprint(const scene& sc, const parse_options& po, const std::string& quality, const std::string& format) {
    std::ifstream in(sc.file, std::ios::binary | std::ios::ate);
    std::string bytes(static_cast<std::size_t>(std::max<std::streamoff>(0, in.tellg())), '\0');
    in.seekg(0);
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    bytes += fmt::format("|lang={}|style={}|quality={}|format={}|version={}", po.lang, po.style_override, quality, format, version);
    std::uint64_t h = 14695981039346656037ULL;  // FNV-1a, 64 bits
    for (const unsigned char c : bytes) {
        h ^= c;
        h *= 1099511628211ULL;
    }
    return fmt::format("fnv1a64:{:016x}", h);
}

std::string render_animation_shard(const scene& sc, const animate_request& req, shard_id s, const std::string& fingerprint) {
    const auto [first, end] = shard_frames(sc.video.frames, s);
    if (first >= end)
        throw usage_error(fmt::format("{}: --shard {}/{}: the animation has only {} frames, fewer than the shards", sc.file, s.index, s.count,
                                      sc.video.frames));
    animate_request r = req;
    r.first_frame = first;
    r.end_frame = end;
    r.lossless = true;
    r.file_name = part_name(sc, s, "mp4");
    const auto rep = render_animation(sc, r);
    // The manifest last: a part without one is an unfinished shard.
    write_file_atomic((fs::path(req.out_dir) / part_name(sc, s, "toml")).string(),
                      manifest_text(sc, fingerprint, s, "animation", r.file_name,
                                    fmt::format("first_frame = {}\nend_frame = {}\nframes = {}\n", first, end, sc.video.frames)));
    return rep.path;
}


std::string merge_animation(const scene& sc, const animate_request& req, const std::string& fingerprint) {
    const fs::path dir(req.out_dir);
    const auto parts = collect_shards(sc, dir, fingerprint, "animation", [&](const shard_part& p, shard_id s) {
        const auto want = shard_frames(sc.video.frames, s);
        const long long first = p.t["first_frame"].value_or(-1LL), end = p.t["end_frame"].value_or(-1LL);
        if (p.t["frames"].value_or(-1LL) != sc.video.frames || first != want.first || end != want.second)
            throw usage_error(fmt::format("{}: frames {}..{} of {}, expected {}..{} of {}", p.manifest.string(), first, end,
                                          p.t["frames"].value_or(-1LL), want.first, want.second, sc.video.frames));
    });
    std::string format;
    animate_request final_req = req;
    final_req.lossless = false;
    const video::encoder_options eo = encoder_settings(sc, final_req, format);
    if (format == "png") throw usage_error(fmt::format("{}: PNG frames need no merge: each shard wrote its own", sc.file));
    const std::string out = (dir / fmt::format("{}.{}", sc.name, format)).string();
    video::encoder enc(out, eo);
    for (const auto& [index, p] : parts) {
        const long long got = video::read_frames(p.data.string(), [&](video::yuv_frame& f) {
            throw_if_interrupted();
            enc.write(f);
        });
        const long long want = p.t["end_frame"].value_or(0LL) - p.t["first_frame"].value_or(0LL);
        if (got != want) throw error(fmt::format("{}: {} frames decoded, its manifest says {}", p.data.string(), got, want));
    }
    enc.finish();
    return out;
}

std::string render_figure_shard(const scene& sc, const std::string& out_dir, shard_id s, const std::string& fingerprint) {
    std::string data, ranges = "rows = [";
    int panels = 0;
    for (const auto& p : sc.panels) {
        if (p.kind != panel_kind::flip_map) continue;
        const auto [r0, r1] = shard_frames(p.size, s);
        const auto fm = sim::compute_flip_map(sc.model, p.size, p.t_max, p.tol, 0, int(r0), int(r1));
        const auto* first = fm.t_flip.data() + r0 * p.size;
        data.append(reinterpret_cast<const char*>(first), std::size_t((r1 - r0) * p.size) * sizeof(double));
        ranges += fmt::format("{}[{}, {}, {}]", panels++ ? ", " : "", r0, r1, p.size);
    }
    if (panels == 0)
        throw usage_error(fmt::format("{}: --shard: a figure without a flip map is one piece (shard animations by frames, galleries by scenes)", sc.file));
    ranges += "]\n";
    fs::create_directories(out_dir);
    const std::string part = part_name(sc, s, "f64");
    write_file_atomic((fs::path(out_dir) / part).string(), data);
    write_file_atomic((fs::path(out_dir) / part_name(sc, s, "toml")).string(), manifest_text(sc, fingerprint, s, "flip-map", part, ranges));
    return (fs::path(out_dir) / part).string();
}

render_report merge_figure(const scene& sc_in, const render_request& req, const std::string& fingerprint) {
    scene sc = sc_in;
    std::vector<std::size_t> flip_panels;
    for (std::size_t i = 0; i < sc.panels.size(); ++i)
        if (sc.panels[i].kind == panel_kind::flip_map) flip_panels.push_back(i);
    if (flip_panels.empty()) throw usage_error(fmt::format("{}: no flip map: nothing to merge", sc.file));
    const auto parts = collect_shards(sc, req.out_dir, fingerprint, "flip-map", [&](const shard_part& p, shard_id s) {
        const auto* rows = p.t["rows"].as_array();
        if (!rows || rows->size() != flip_panels.size())
            throw usage_error(fmt::format("{}: row bands of {} flip maps, the scene has {}", p.manifest.string(), rows ? rows->size() : 0, flip_panels.size()));
        for (std::size_t k = 0; k < flip_panels.size(); ++k) {
            const auto* r = (*rows)[k].as_array();
            const int size = sc.panels[flip_panels[k]].size;
            const auto want = shard_frames(size, s);
            if (!r || r->size() != 3 || (*r)[0].value_or(-1LL) != want.first || (*r)[1].value_or(-1LL) != want.second || (*r)[2].value_or(-1LL) != size)
                throw usage_error(fmt::format("{}: map {}: rows other than {}..{} of {}", p.manifest.string(), k + 1, want.first, want.second, size));
        }
    });
    std::vector<std::vector<double>> maps;
    for (std::size_t k : flip_panels) maps.emplace_back(std::size_t(sc.panels[k].size) * std::size_t(sc.panels[k].size), -1.0);
    for (const auto& [index, p] : parts) {
        std::ifstream in(p.data, std::ios::binary);
        for (std::size_t k = 0; k < flip_panels.size(); ++k) {
            const int size = sc.panels[flip_panels[k]].size;
            const auto [r0, r1] = shard_frames(size, {index, int(parts.size())});
            const std::size_t n = std::size_t((r1 - r0) * size);
            in.read(reinterpret_cast<char*>(maps[k].data() + r0 * size), std::streamsize(n * sizeof(double)));
            if (in.gcount() != std::streamsize(n * sizeof(double)))
                throw usage_error(fmt::format("{}: shorter than its manifest says", p.data.string()));
        }
        if (in.peek() != std::char_traits<char>::eof()) throw usage_error(fmt::format("{}: longer than its manifest says", p.data.string()));
    }
    for (std::size_t k = 0; k < flip_panels.size(); ++k)
        sc.panels[flip_panels[k]].flip_times = std::make_shared<const std::vector<double>>(std::move(maps[k]));
    return render_scene(sc, req);
}

}  // namespace kyvadlo::scene
