// Big buffers in huge pages: whole 2 MB pages (and sizes just under them) mapped so, zeroed,
// aligned to 2 MB, given back; the image surfaces made of them work like Cairo's own.
#include "core/huge_pages.hpp"
#include "render/surface.hpp"

#include <doctest/doctest.h>

#include <cairo.h>

#include <cstdint>
#include <vector>

using namespace kyvadlo;

TEST_CASE("huge pages: a 1080p frame's surface and luma plane and a 300 dpi page are mapped so, small sizes are calloc's") {
    CHECK(huge_pages_worth_it(1920 * 1080 * 4));  // 8.3 MB: 4 pages of 2 MB, 1 % rounded up
    CHECK(huge_pages_worth_it(1920 * 1080));      // 2.07 MB: one page, 1 % rounded up
    CHECK(huge_pages_worth_it(1772 * 1063 * 4));  // a 15 x 9 cm figure at 300 dpi: 3 pages and a tail
    CHECK_FALSE(huge_pages_worth_it(960 * 540));  // a chroma plane: 3/4 of a page would be waste
    CHECK_FALSE(huge_pages_worth_it(0));
    for (const std::size_t bytes : {std::size_t(1920 * 1080 * 4), std::size_t(1920 * 1080), std::size_t(1772 * 1063 * 4), std::size_t(2560001),
                                    std::size_t(100)}) {
        CAPTURE(bytes);
        auto* p = static_cast<std::uint8_t*>(huge_pages_allocate(bytes));
        REQUIRE(p != nullptr);
        if (huge_pages_worth_it(bytes)) CHECK(reinterpret_cast<std::uintptr_t>(p) % (std::uintptr_t(2) << 20) == 0);
        bool zero = true;
        for (std::size_t i = 0; i < bytes; i += 97) zero = zero && p[i] == 0 && p[bytes - 1 - i] == 0;
        CHECK(zero);
        p[0] = 1;
        p[bytes - 1] = 2;
        huge_pages_free(p, bytes);
    }
    std::vector<std::uint8_t, huge_page_allocator<std::uint8_t>> luma(1920 * 1080, 7);
    CHECK(luma.back() == 7);
    CHECK(reinterpret_cast<std::uintptr_t>(luma.data()) % (std::uintptr_t(2) << 20) == 0);
}

TEST_CASE("huge pages: frame surfaces are blank ARGB32 image surfaces that Cairo draws on") {
    for (const auto& size : {std::pair{1920, 1080}, std::pair{37, 11}}) {
        const int w = size.first, h = size.second;
        CAPTURE(w);
        cairo_surface_t* s = render::frame_surface(w, h);
        REQUIRE(cairo_surface_status(s) == CAIRO_STATUS_SUCCESS);
        CHECK(cairo_image_surface_get_width(s) == w);
        CHECK(cairo_image_surface_get_height(s) == h);
        CHECK(cairo_image_surface_get_format(s) == CAIRO_FORMAT_ARGB32);
        const int stride = cairo_image_surface_get_stride(s);
        const std::uint8_t* d = cairo_image_surface_get_data(s);
        bool blank = true;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < 4 * w; ++x) blank = blank && d[y * stride + x] == 0;
        CHECK(blank);
        cairo_t* cr = cairo_create(s);
        cairo_set_source_rgb(cr, 1, 0, 0);
        cairo_paint(cr);
        cairo_destroy(cr);
        cairo_surface_flush(s);
        CHECK(reinterpret_cast<const std::uint32_t*>(d + (h - 1) * stride)[w - 1] == 0xFFFF0000u);
        cairo_surface_destroy(s);
    }
}
