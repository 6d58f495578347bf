// Hostile input stopped before the libraries see it: TOML text bounded in size, dotted-key parts
// and nesting (toml++ recurses on both); only regular files read; PNG encoding past 2^31 bytes.
#include "core/error.hpp"
#include "core/input_file.hpp"
#include "render/surface.hpp"
#include "scene/limits.hpp"
#include "scene/toml_reader.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace kyvadlo;

TEST_CASE("toml bounds: a 50 000-part dotted key is refused with its place, not parsed") {
    std::string text = "x = 1\na";
    for (int i = 0; i < 50000; ++i) text += ".a";
    text += " = 1\n";
    try {
        scene::parse_toml_text(text, "k.toml");
        FAIL("accepted");
    } catch (const usage_error& e) {
        CHECK(std::string(e.what()).starts_with("k.toml:2:2: a dotted key of more than 64 parts"));
    }
    // 63 parts, floats and dates pass on to toml++.
    std::string ok = "a";
    for (int i = 0; i < 62; ++i) ok += ".a";
    ok += " = [1.5, 2.5, 1979-05-27T07:32:00.999]\ns = \"a.b.c.d.e.f.g.h.i.j.k.l.m.n.o.p.q.r.s.t.u.v.w.x.y.z.a.b.c.d.e.f.g.h.i.j.k.l.m.n.o.p.q.r.s.t.u.v.w.x.y.z.a.b.c.d.e.f\"\n";
    CHECK_NOTHROW(scene::parse_toml_text(ok, "ok.toml"));
}

TEST_CASE("toml bounds: deep nesting and oversized text are refused") {
    const std::string deep = "x = " + std::string(100000, '[') + std::string(100000, ']') + "\n";
    CHECK_THROWS_AS(scene::parse_toml_text(deep, "d.toml"), usage_error);
    const std::string inline_tables = [] {
        std::string s = "x = ";
        for (int i = 0; i < 100; ++i) s += "{a = ";
        s += "1";
        for (int i = 0; i < 100; ++i) s += "}";
        return s + "\n";
    }();
    CHECK_THROWS_AS(scene::parse_toml_text(inline_tables, "i.toml"), usage_error);
    // Brackets inside strings and comments do not count.
    CHECK_NOTHROW(scene::parse_toml_text("s = \"" + std::string(200, '[') + "\" # " + std::string(200, '{') + "\n", "s.toml"));
    CHECK_THROWS_AS(scene::parse_toml_text(std::string((1 << 20) + 1, '\n'), "big.toml"), usage_error);
}

TEST_CASE("read_input_file: a FIFO, a folder and a name too long are usage errors, not hangs or filesystem_error") {
    const std::string dir = (std::filesystem::temp_directory_path() / ("kyvadlo-bounded-" + std::to_string(::getpid()))).string();
    std::filesystem::create_directories(dir);
    const std::string fifo = dir + "/in.toml";
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    CHECK_THROWS_AS(read_input_file(fifo, 1000, "scene file"), usage_error);
    CHECK_THROWS_AS(read_input_file(dir, 1000, "scene file"), usage_error);
    CHECK_THROWS_AS(read_input_file(dir + "/" + std::string(5000, 'n') + ".toml", 1000, "scene file"), usage_error);
    std::FILE* f = std::fopen((dir + "/big").c_str(), "w");
    REQUIRE(f);
    std::fputs("0123456789", f);
    std::fclose(f);
    CHECK_THROWS_AS(read_input_file(dir + "/big", 9, "scene file"), usage_error);
    CHECK(read_input_file(dir + "/big", 10, "scene file") == "0123456789");
    std::filesystem::remove_all(dir);
}

TEST_CASE("encode_png: rows past 2^31 bytes are addressed in 64 bits") {
    // Three rows 1 GiB apart in address space reserved, not used: untouched pages cost nothing.
    const std::size_t stride = std::size_t(1) << 30, bytes = 3 * stride;
    void* p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    REQUIRE_MESSAGE(p != MAP_FAILED, "cannot reserve 3 GiB of address space");
    auto* d = static_cast<unsigned char*>(p);
    for (std::size_t y = 0; y < 3; ++y) {  // opaque pixels, so the opacity scan reaches the last row
        d[y * stride + 0] = 10;
        d[y * stride + 1] = 20;
        d[y * stride + 2] = 30;
        d[y * stride + 3] = 255;
    }
    cairo_surface_t* s = cairo_image_surface_create_for_data(d, CAIRO_FORMAT_ARGB32, 1, 3, int(stride));
    REQUIRE(cairo_surface_status(s) == CAIRO_STATUS_SUCCESS);
    const std::string png = render::encode_png(s);
    cairo_surface_destroy(s);
    ::munmap(p, bytes);
    CHECK(png.size() > 8);
    CHECK(png.substr(1, 3) == "PNG");
}

TEST_CASE("limits: a start's speed counts in the step estimate, and shard counts are bounded") {
    // omega = pi: a period of 2 s; 10 s at rest are 5 periods, at 10^9 rad/s 1.6e9 turns.
    const double rest = scene::trajectory_steps(3.14159265358979, 0, 1, 10, 1e-10);
    const double spinning = scene::trajectory_steps(3.14159265358979, 1e9, 1, 10, 1e-10);
    CHECK(rest == doctest::Approx(5 * 4 * 100).epsilon(1e-9));
    CHECK(spinning / rest == doctest::Approx(1e9 / 3.14159265358979).epsilon(1e-9));
    CHECK_THROWS_AS(scene::check_steps(spinning, 1e11, "x", "--max-steps"), usage_error);
    CHECK_NOTHROW(scene::check_steps(rest, 1e11, "x", "--max-steps"));
    CHECK_THROWS_AS(scene::check_steps(std::nan(""), 1e11, "x", ""), usage_error);
    CHECK_THROWS_AS(scene::check_shard_count(2147483647, "m.toml"), usage_error);
    CHECK_THROWS_AS(scene::check_shard_count(0, "m.toml"), usage_error);
    CHECK_NOTHROW(scene::check_shard_count(100000, "m.toml"));
}
