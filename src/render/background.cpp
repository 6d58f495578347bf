#include "render/background.hpp"

#include "core/error.hpp"
#include "render/draw_parts.hpp"
#include "render/surface.hpp"
#include "render/tile_damage.hpp"

#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

namespace kyvadlo::render {

frame_canvas::frame_canvas(int width, int height) : surface(frame_surface(width, height)) {}
frame_canvas::~frame_canvas() { cairo_surface_destroy(surface); }

frame_canvas::bgra frame_canvas::pixels() const {
    return {cairo_image_surface_get_data(surface), cairo_image_surface_get_stride(surface), cairo_image_surface_get_width(surface),
            cairo_image_surface_get_height(surface)};
}

cached_background::cached_background(int width, int height, const figure& fixed, const style& st)
    : surface_(frame_surface(width, height)) {
    // Drawing throws when interrupted: the context and the surface are released on every path.
    std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> owned(surface_, cairo_surface_destroy);
    const std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface_), cairo_destroy);
    layout_ = draw_fixed(cr.get(), fixed, st);
    const cairo_status_t status = cairo_status(cr.get());
    cairo_surface_flush(surface_);
    if (status != CAIRO_STATUS_SUCCESS) throw error(fmt::format("cairo: drawing the fixed background: {}", cairo_status_to_string(status)));
    if (fixed.cover) {
        // On a clear surface, as draw_page_cover's group would draw it in every frame.
        std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> cover(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height),
                                                                                 cairo_surface_destroy);
        const std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cc(cairo_create(cover.get()), cairo_destroy);
        detail::draw_cover_contents(cc.get(), fixed, st);
        const cairo_status_t s = cairo_status(cc.get());
        cairo_surface_flush(cover.get());
        if (s != CAIRO_STATUS_SUCCESS) throw error(fmt::format("cairo: drawing the title card: {}", cairo_status_to_string(s)));
        cover_ = cover.release();
        cover_opaque_ = fixed.cover->fill.a >= 1;
    }
    owned.release();
}

cached_background::~cached_background() {
    cairo_surface_destroy(surface_);
    if (cover_) cairo_surface_destroy(cover_);
}

void cached_background::draw(frame_canvas& c, const figure& moving, const style& st, long long frame) const {
    const int w = cairo_image_surface_get_width(surface_), h = cairo_image_surface_get_height(surface_);
    const int stride = cairo_image_surface_get_stride(surface_);
    const bool covered = moving.cover && moving.cover->alpha > 0;
    if (covered && !cover_) throw std::logic_error("cached_background: a frame with a cover the background was not given");
    cairo_surface_flush(c.surface);
    if (covered && moving.cover->alpha >= 1 && cover_opaque_) {
        // Nothing under an opaque cover shows: the frame is the cover's pixels, as painting it
        // over anything would leave them (and as the canvas's last frame left them, when that
        // was under the cover too: the card's seconds cost no copy).
        if (!c.cover_only) {
            const int cover_stride = cairo_image_surface_get_stride(cover_);
            const std::uint8_t* from = cairo_image_surface_get_data(cover_);
            std::uint8_t* to = cairo_image_surface_get_data(c.surface);
            for (int j = 0; j < h; ++j)
                std::memcpy(to + std::size_t(j) * std::size_t(stride), from + std::size_t(j) * std::size_t(cover_stride), std::size_t(4 * w));
            cairo_surface_mark_dirty(c.surface);
        }
        c.fresh = false;
        c.cover_only = true;
        // Marked as draw_page_cover marks it.
        const std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(c.surface), cairo_destroy);
        tile_damage tiles(w, h);
        detail::mark_page(cr.get(), tiles, {0, 0, moving.width_pt, moving.height_pt});
        c.drawn = tiles.runs();
        return;
    }
    const std::uint8_t* from = cairo_image_surface_get_data(surface_);
    std::uint8_t* to = cairo_image_surface_get_data(c.surface);
    if (c.fresh) {
        std::memcpy(to, from, std::size_t(stride) * std::size_t(h));
        cairo_surface_mark_dirty(c.surface);
    } else {
        for (const auto& b : c.drawn) {
            for (int j = b.y0; j < b.y1; ++j)
                std::memcpy(to + std::size_t(j) * std::size_t(stride) + std::size_t(4 * b.x0),
                            from + std::size_t(j) * std::size_t(stride) + std::size_t(4 * b.x0), std::size_t(4 * (b.x1 - b.x0)));
            cairo_surface_mark_dirty_rectangle(c.surface, b.x0, b.y0, b.x1 - b.x0, b.y1 - b.y0);
        }
    }
    c.fresh = false;
    c.cover_only = false;
    const std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(c.surface), cairo_destroy);  // drawing may throw
    tile_damage tiles(w, h);
    draw_moving(cr.get(), moving, st, layout_, &tiles, cover_);
    c.drawn = tiles.runs();
    const cairo_status_t status = cairo_status(cr.get());
    if (status != CAIRO_STATUS_SUCCESS) throw error(fmt::format("cairo: drawing frame {}: {}", frame, cairo_status_to_string(status)));
    cairo_surface_flush(c.surface);
}

}  // namespace kyvadlo::render
