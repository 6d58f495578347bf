// An animation's cached background: what does not move, drawn once, and each frame's moving
// layers drawn over a copy of it, with the changed pixels bookkept in tiles so that a canvas is
// restored, and its frame converted, only where frames differ from the background.
#pragma once

#include "core/pixel_box.hpp"
#include "render/draw.hpp"
#include "render/figure.hpp"
#include "render/style.hpp"

#include <cairo.h>

#include <cstdint>
#include <vector>

namespace kyvadlo::render {

// A worker's frame surface and what its last frame drew over the background.
struct frame_canvas {
    cairo_surface_t* surface;
    std::vector<pixel_box> drawn;  // where it differs from the background
    bool fresh = true;             // never drawn: nothing of the background in it yet
    // Its pixels are the opaque cover's (an animation's title card), as the frame before
    // left them: the next frame under the card is already drawn.
    bool cover_only = false;

    frame_canvas(int width, int height);
    ~frame_canvas();
    // The canvas's BGRA pixels (premultiplied, as Cairo keeps them), for the conversion to yuv.
    struct bgra {
        const std::uint8_t* data;
        int stride, width, height;
    };
    bgra pixels() const;
    frame_canvas(const frame_canvas&) = delete;
    frame_canvas& operator=(const frame_canvas&) = delete;
};

// The background of every frame and the layout the moving parts are drawn in. A frame is the
// background with its moving layers drawn over it: the same bytes as drawing the whole frame
// (tested), for much less work.
class cached_background {
public:
    // `fixed`: a frame whose still layers (layer::moving false) are the background's, and whose
    // cover, if it has one, is every frame's cover but for its alpha (an animation's title
    // card): drawn once too.
    cached_background(int width, int height, const figure& fixed, const style& st);
    ~cached_background();
    cached_background(const cached_background&) = delete;
    cached_background& operator=(const cached_background&) = delete;

    // A frame's moving layers onto the canvas (of the background's size), after restoring the
    // tiles its previous frame drew on; its `drawn` boxes become this frame's. `frame` numbers
    // the frame in messages.
    void draw(frame_canvas& c, const figure& moving, const style& st, long long frame) const;

private:
    cairo_surface_t* surface_;
    figure_layout layout_;
    cairo_surface_t* cover_ = nullptr;  // the cover's contents (null: none)
    bool cover_opaque_ = false;         // they hide everything under them at alpha 1
};

}  // namespace kyvadlo::render
