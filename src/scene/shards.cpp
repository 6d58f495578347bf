#include "scene/shards.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/quote.hpp"
#include "core/interrupt.hpp"
#include "scene/panels/panel_unit.hpp"

#include "scene/toml_reader.hpp"
#include "video/decoder.hpp"
#include "video/encoder.hpp"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <fstream>
#include <map>
#include <optional>
#include <string_view>
#include <tuple>
#include <sstream>

#include <fmt/format.h>

namespace kyvadlo::scene {

namespace {

namespace fs = std::filesystem;

constexpr const char* version = KYVADLO_VERSION;  // the project's version, from CMake

std::string part_name(const scene& sc, shard_id s, const char* ext) { return fmt::format("{}.shard-{}-of-{}.{}", sc.name, s.index, s.count, ext); }

constexpr std::uintmax_t max_manifest = 16384;  // bytes; a manifest is a few hundred

struct fnv1a64 {
    std::uint64_t h = 14695981039346656037ULL;
    void add(std::string_view bytes) {
        for (const unsigned char c : bytes) {
            h ^= c;
            h *= 1099511628211ULL;
        }
    }
    std::string text() const { return fmt::format("fnv1a64:{:016x}", h); }
};

std::string read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream out;
    out << in.rdbuf();
    if (!in && !in.eof()) throw error(fmt::format("{}: cannot read", path.string()));
    return std::move(out).str();
}

// The checksum of a part, read in blocks (a video part can be large).
std::string hash_of_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw usage_error(fmt::format("{}: cannot read", path.string()));
    fnv1a64 h;
    std::string block(1 << 16, '\0');
    while (in.read(block.data(), std::streamsize(block.size())) || in.gcount() > 0)
        h.add(std::string_view(block.data(), std::size_t(in.gcount())));
    return h.text();
}

std::string scene_hash(const scene& sc) {
    fnv1a64 h;
    h.add(read_file(sc.file));
    return h.text();
}

std::string toml_array(const std::vector<std::string>& v) {
    std::string o = "[";
    for (const auto& s : v) o += (o.size() > 1 ? ", " : "") + toml_quote(s);
    return o + "]";
}

// The manifests of the scene named `name` in `dir`, in name order.
std::vector<fs::path> manifests_of(const fs::path& dir, const std::string& name) {
    const std::string prefix = name + ".shard-";
    std::vector<fs::path> out;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        const std::string f = e.path().filename().string();
        if (f.starts_with(prefix) && e.path().extension() == ".toml") out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

// A manifest, its size checked before the parser sees it.
toml::table read_manifest(const fs::path& path) {
    std::error_code ec;
    const auto size = fs::file_size(path, ec);
    if (ec) throw usage_error(fmt::format("{}: cannot read: {}", path.string(), ec.message()));
    if (size > max_manifest)
        throw usage_error(fmt::format("{}: {} bytes, more than a shard manifest's {}: not a manifest kyvadlo wrote", path.string(), size, max_manifest));
    return parse_toml_text(read_file(path), path.string());
}

shard_options options_in(const toml::table& t) {
    shard_options o;
    o.quality = t["options"]["quality"].value_or(std::string());
    o.format = t["options"]["format"].value_or(std::string());
    o.style = t["options"]["style"].value_or(std::string());
    o.lang = t["options"]["lang"].value_or(std::string());
    if (const auto* sets = t["options"]["set"].as_array())
        for (const auto& e : *sets) o.sets.push_back(e.value_or(std::string()));
    return o;
}

std::string shown(const std::string& v) { return v.empty() ? "(not given)" : "'" + quote_input(v, 40) + "'"; }

// The --set options as one text, for messages and comparisons: "(not given)" when there are none.
std::string shown(const std::vector<std::string>& sets) {
    std::string o;
    for (const auto& s : sets) o += fmt::format("{}--set '{}'", o.empty() ? "" : " ", quote_input(s, 80));
    return o.empty() ? "(not given)" : o;
}


struct shard_part {
    fs::path manifest, data;
    toml::table t;
};

// The shards of `sc` in `dir`, checked against each other and the scene: the same version,
// scene file, options and count; every index 1..N once; each part a file beside its manifest
// with the bytes its checksum says; `check` looks at each manifest's ranges.
std::map<int, shard_part> collect_shards(const scene& sc, const fs::path& dir, const shard_options& o, const std::string& kind,
                                         const std::function<void(const shard_part&, shard_id)>& check) {
    const std::string fingerprint = shard_fingerprint(sc, o), this_scene = scene_hash(sc);
    std::map<int, shard_part> parts;
    long long count = 0;
    for (const auto& path : manifests_of(dir, sc.name)) {
        shard_part p;
        p.manifest = path;
        p.t = read_manifest(path);
        const std::string m = quote_input(path.string(), 4096);  // a file name from the folder: quoted
        const auto ver = p.t["kyvadlo"].value_or(std::string());
        if (ver.empty()) throw usage_error(fmt::format("{}: no kyvadlo version: not a shard manifest kyvadlo wrote", m));
        if (ver != version) throw usage_error(fmt::format("{}: rendered by kyvadlo {}, this is {}: render the shards again", m, quote_input(ver, 40), version));
        const auto their_scene = p.t["scene_hash"].value_or(std::string());
        if (their_scene != this_scene)
            throw usage_error(fmt::format("{}: a shard of another scene file ({}, {}; {} is {}): render the shards of this scene again", m,
                                          quote_input(p.t["scene_file"].value_or(std::string("?"))), quote_input(their_scene, 40), sc.file,
                                          this_scene));
        if (p.t["fingerprint"].value_or(std::string()) != fingerprint)
            throw usage_error(fmt::format("{}: rendered with other options than the other shards (fingerprint {}, expected {})", m,
                                          quote_input(p.t["fingerprint"].value_or(std::string()), 40), fingerprint));
        if (p.t["kind"].value_or(std::string()) != kind)
            throw usage_error(fmt::format("{}: a shard of a {}, not of a {}", m, quote_input(p.t["kind"].value_or(std::string("?")), 40), kind));
        // Bounded before anything is sized by them: a count of 2^31 must not reach the loops below.
        const long long index = p.t["shard"].value_or(0LL), of = p.t["of"].value_or(0LL);
        check_shard_count(of, m);
        if (count == 0) count = of;
        if (of != count)
            throw usage_error(fmt::format("{}: shard {} of {}, but other shards are of {}: shards of different counts", m, index, of, count));
        if (index < 1 || index > of) throw usage_error(fmt::format("{}: shard index {} outside 1..{}", m, index, of));
        if (parts.count(int(index))) throw usage_error(fmt::format("{}: shard {} is there twice", m, index));
        const std::string part = p.t["part"].value_or(std::string());
        const fs::path part_path(part);
        if (part.empty() || part_path.is_absolute() || part_path.has_parent_path() || part == "." || part == "..")
            throw usage_error(fmt::format("{}: part \"{}\" is not a file name beside the manifest (absolute paths, folders and '..' are refused)", m,
                                          quote_input(part)));
        p.data = dir / part_path;
        std::error_code ec;  // a name too long for the file system is a bad manifest, not a crash
        const auto status = fs::status(p.data, ec);
        if (status.type() != fs::file_type::regular && status.type() != fs::file_type::not_found && !ec)
            throw usage_error(fmt::format("{}: its part \"{}\" is not a regular file", m, quote_input(part)));
        if (!fs::is_regular_file(p.data, ec))
            throw usage_error(fmt::format("{}: its part \"{}\" is missing{}", m, quote_input(part), ec ? " (" + ec.message() + ")" : ""));
        const auto want = p.t["part_hash"].value_or(std::string()), got = hash_of_file(p.data);
        if (got != want)
            throw usage_error(fmt::format("{}: its bytes ({}) are not those its manifest {} records ({}): a damaged part or one of another render",
                                          quote_input(p.data.string(), 4096), got, m, quote_input(want, 40)));
        check(p, {int(index), int(of)});
        parts[int(index)] = std::move(p);
    }
    if (count == 0) throw usage_error(fmt::format("{}: no shards of '{}' (NAME.shard-I-of-N.toml)", dir.string(), sc.name));
    // A manifest may claim any count up to the limit: name the first few missing, count the rest.
    std::string missing;
    long long absent = 0;
    for (long long i = 1; i <= count; ++i)
        if (!parts.count(int(i)) && ++absent <= 10) missing += fmt::format("{}{}", missing.empty() ? "" : ", ", i);
    if (absent > 10) missing += fmt::format(" and {} more", absent - 10);
    if (absent > 0)
        throw usage_error(fmt::format("{}: shard(s) {} of {} of '{}' missing; nothing merged", dir.string(), missing, count, sc.name));
    return parts;
}

// Written after its part: the part's checksum and the options come from what was rendered.
std::string manifest_text(const scene& sc, const shard_options& o, shard_id s, const char* kind, const fs::path& part, const std::string& ranges) {
    return fmt::format("# kyvadlo shard manifest\nkyvadlo = {}\nkind = {}\nscene = {}\nscene_file = {}\nscene_hash = {}\nfingerprint = {}\n"
                       "shard = {}\nof = {}\n{}part = {}\npart_hash = {}\n\n"
                       "[options]\nquality = {}\nformat = {}\nstyle = {}\nlang = {}\nset = {}\n",
                       toml_quote(version), toml_quote(kind), toml_quote(sc.name), toml_quote(fs::path(sc.file).filename().string()),
                       toml_quote(scene_hash(sc)), toml_quote(shard_fingerprint(sc, o)), s.index, s.count, ranges,
                       toml_quote(part.filename().string()),
                       toml_quote(fs::is_regular_file(part) ? hash_of_file(part) : std::string()), toml_quote(o.quality), toml_quote(o.format),
                       toml_quote(o.style), toml_quote(o.lang), toml_array(o.sets));
}

}  // namespace

std::string shard_fingerprint(const scene& sc, const shard_options& o) {
    fnv1a64 h;
    h.add(read_file(sc.file));
    h.add(fmt::format("|lang={}|style={}|quality={}|format={}|version={}", o.lang, o.style, o.quality, o.format, version));
    // Each --set with its length first, so that no two lists read as the same text.
    for (const auto& s : o.sets) h.add(fmt::format("|set={}:{}", s.size(), s));
    return h.text();
}

shard_options shard_options_of(const std::string& dir, const std::string& scene_name, const shard_options& given) {
    std::optional<shard_options> found;
    fs::path first;
    for (const auto& path : manifests_of(dir, scene_name)) {
        const auto t = read_manifest(path);
        const auto o = options_in(t);
        if (!found) {
            found = o;
            first = path;
            continue;
        }
        for (const auto& [name, a, b] : {std::tuple{"--quality", found->quality, o.quality}, std::tuple{"--format", found->format, o.format},
                                         std::tuple{"--style", found->style, o.style}, std::tuple{"--lang", found->lang, o.lang}})
            if (a != b)
                throw usage_error(fmt::format("{}: rendered with {} {}, {} with {}: shards of different renders", path.string(), name, shown(b),
                                              first.string(), shown(a)));
        if (found->sets != o.sets)
            throw usage_error(fmt::format("{}: rendered with {}, {} with {}: shards of different renders", path.string(), shown(o.sets),
                                          first.string(), shown(found->sets)));
    }
    if (!found) return given;  // collect_shards says that there are none
    for (const auto& [name, want, have] : {std::tuple{"--quality", given.quality, found->quality}, std::tuple{"--format", given.format, found->format},
                                           std::tuple{"--style", given.style, found->style}, std::tuple{"--lang", given.lang, found->lang}})
        if (!want.empty() && want != have)
            throw usage_error(fmt::format("merge {} '{}' contradicts the shards, rendered with {} {} ({}); leave {} out: merge takes it from the shards",
                                          name, quote_input(want, 40), name, shown(have), first.string(), name));
    if (!given.sets.empty() && given.sets != found->sets)
        throw usage_error(fmt::format("merge {} contradicts the shards, rendered with {} ({}); leave --set out: merge takes it from the shards",
                                      shown(given.sets), shown(found->sets), first.string()));
    return *found;
}

std::string render_animation_shard(const scene& sc, const animate_request& req, shard_id s, const shard_options& o) {
    const auto [first, end] = shard_frames(sc.video.frames, s);
    if (first >= end)
        throw usage_error(fmt::format("{}: --shard {}/{}: the animation has only {} frames, fewer than the shards", sc.file, s.index, s.count,
                                      sc.video.frames));
    animate_request r = req;
    r.first_frame = first;
    r.end_frame = end;
    r.lossless = true;
    // GIF and WebP come from the drawn pixels: their parts are lossless WebP, exact RGBA.
    r.file_name = part_name(sc, s, is_image_animation(req.format.empty() ? sc.video.format : req.format) ? "webp" : "mp4");
    const auto rep = render_animation(sc, r);
    // The manifest last: a part without one is an unfinished shard.
    write_file_atomic((fs::path(req.out_dir) / part_name(sc, s, "toml")).string(),
                      manifest_text(sc, o, s, "animation", rep.path,
                                    fmt::format("first_frame = {}\nend_frame = {}\nframes = {}\n", first, end, sc.video.frames)));
    return rep.path;
}


namespace {

// The parts' frames, decoded exactly, into the GIF or WebP one render writes: the same bytes.
template <class Parts>
std::string merge_image_animation(const scene& sc, const animate_request& req, const std::string& format, const Parts& parts,
                                  const std::string& out) {
    const auto io = image_animation_settings(sc, req, format);
    const auto writer = io.format == video::image_animation::gif ? video::make_gif_writer(out, io) : video::make_webp_writer(out, io);
    for (const auto& [index, p] : parts) {
        const std::string part = p.data.string();
        const long long got = video::read_webp_frames(part, [&](const std::uint8_t* rgba, int w, int h) {
            if (w != io.width || h != io.height)
                throw usage_error(fmt::format("{}: its frames are {}x{}, the scene's {}x{}", quote_input(part, 4096), w, h, io.width, io.height));
            writer->write(rgba);
        });
        const long long want = p.t["end_frame"].value_or(0LL) - p.t["first_frame"].value_or(0LL);
        if (got != want) throw usage_error(fmt::format("{}: {} frames decoded, its manifest says {}", quote_input(part, 4096), got, want));
    }
    writer->finish();
    return out;
}

}  // namespace

std::string merge_animation(const scene& sc, const animate_request& req, const shard_options& o) {
    const fs::path dir(req.out_dir);
    if (o.format == "png") throw usage_error(fmt::format("{}: PNG frames need no merge: each shard wrote its own", sc.file));
    const auto parts = collect_shards(sc, dir, o, "animation", [&](const shard_part& p, shard_id s) {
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
    if (format == "png")  // the scene's own format
        throw usage_error(fmt::format("{}: PNG frames need no merge: each shard wrote its own", sc.file));
    const std::string out = (dir / fmt::format("{}.{}", sc.name, format)).string();
    if (is_image_animation(format)) return merge_image_animation(sc, final_req, format, parts, out);
    video::encoder enc(out, eo);
    for (const auto& [index, p] : parts) {
        const std::string part = p.data.string();  // a lambda cannot capture a structured binding (clang, C++20)
        const long long got = video::read_frames(part, [&](video::yuv_frame& f) {
            throw_if_interrupted();
            if (f.width != eo.width || f.height != eo.height)
                throw usage_error(fmt::format("{}: its frames are {}x{}, the scene's {}x{}", quote_input(part, 4096), f.width,
                                              f.height, eo.width, eo.height));
            enc.write(f);
        });
        const long long want = p.t["end_frame"].value_or(0LL) - p.t["first_frame"].value_or(0LL);
        if (got != want)
            throw usage_error(fmt::format("{}: {} frames decoded, its manifest says {}", quote_input(p.data.string(), 4096), got, want));
    }
    enc.finish();
    return out;
}

namespace {
// The figure's panels whose work is sharded by rows, in order.
std::vector<std::size_t> sharded_panels(const scene& sc) {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < sc.panels.size(); ++i)
        if (sc.panels[i].unit->shards) out.push_back(i);
    return out;
}
}  // namespace

std::string render_figure_shard(const scene& sc, const std::string& out_dir, shard_id s, const shard_options& o) {
    const auto panels = sharded_panels(sc);
    if (panels.empty())
        throw usage_error(fmt::format("{}: --shard: this figure is one piece: only flip maps, bifurcation diagrams and basins "
                                      "split by rows (shard animations by frames, galleries by scenes)", sc.file));
    std::string data, ranges = "rows = [";
    for (std::size_t k = 0; k < panels.size(); ++k) {
        const panel_spec& p = sc.panels[panels[k]];
        const row_shards& sh = *p.unit->shards;
        const auto [r0, r1] = shard_frames(sh.rows(p), s);
        const auto values = sh.compute(sc, p, r0, r1);
        data.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(double));
        ranges += fmt::format("{}[{}, {}, {}]", k ? ", " : "", r0, r1, sh.rows(p));
    }
    ranges += "]\n";
    create_output_folder(out_dir);
    const std::string part = part_name(sc, s, "f64");
    write_file_atomic((fs::path(out_dir) / part).string(), data);
    write_file_atomic((fs::path(out_dir) / part_name(sc, s, "toml")).string(), manifest_text(sc, o, s, "panel-rows", fs::path(out_dir) / part, ranges));
    return (fs::path(out_dir) / part).string();
}

render_report merge_figure(const scene& sc_in, const render_request& req, const shard_options& o) {
    scene sc = sc_in;
    const auto panels = sharded_panels(sc);
    if (panels.empty()) throw usage_error(fmt::format("{}: no panel of this figure is sharded (a flip map, a bifurcation diagram or basins are): nothing to merge", sc.file));
    auto rows_of = [&](std::size_t k) { return sc.panels[panels[k]].unit->shards->rows(sc.panels[panels[k]]); };
    auto columns_of = [&](std::size_t k) { return sc.panels[panels[k]].unit->shards->columns(sc.panels[panels[k]]); };
    const auto parts = collect_shards(sc, req.out_dir, o, "panel-rows", [&](const shard_part& p, shard_id s) {
        const auto* rows = p.t["rows"].as_array();
        if (!rows || rows->size() != panels.size())
            throw usage_error(fmt::format("{}: row bands of {} panels, the scene shards {}", p.manifest.string(), rows ? rows->size() : 0, panels.size()));
        for (std::size_t k = 0; k < panels.size(); ++k) {
            const auto* r = (*rows)[k].as_array();
            const long n = rows_of(k);
            const auto want = shard_frames(n, s);
            if (!r || r->size() != 3 || (*r)[0].value_or(-1LL) != want.first || (*r)[1].value_or(-1LL) != want.second || (*r)[2].value_or(-1LL) != n)
                throw usage_error(fmt::format("{}: panel {}: rows other than {}..{} of {}", p.manifest.string(), k + 1, want.first, want.second, n));
        }
    });
    std::vector<std::vector<double>> grids;
    for (std::size_t k = 0; k < panels.size(); ++k) grids.emplace_back(std::size_t(rows_of(k)) * std::size_t(columns_of(k)), -1.0);
    for (const auto& [index, p] : parts) {
        std::ifstream in(p.data, std::ios::binary);
        for (std::size_t k = 0; k < panels.size(); ++k) {
            const long cols = columns_of(k);
            const auto [r0, r1] = shard_frames(rows_of(k), {index, int(parts.size())});
            const std::size_t n = std::size_t((r1 - r0) * cols);
            in.read(reinterpret_cast<char*>(grids[k].data() + r0 * cols), std::streamsize(n * sizeof(double)));
            if (in.gcount() != std::streamsize(n * sizeof(double)))
                throw usage_error(fmt::format("{}: shorter than its manifest says", p.data.string()));
        }
        if (in.peek() != std::char_traits<char>::eof()) throw usage_error(fmt::format("{}: longer than its manifest says", p.data.string()));
    }
    for (std::size_t k = 0; k < panels.size(); ++k)
        sc.panels[panels[k]].joined_rows = std::make_shared<const std::vector<double>>(std::move(grids[k]));
    return render_scene(sc, req);
}

}  // namespace kyvadlo::scene
