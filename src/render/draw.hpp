// Drawing a described figure onto any cairo_t* (one code path for every format).
#pragma once

#include "render/figure.hpp"
#include "render/style.hpp"

#include <cairo.h>

namespace kyvadlo::render {

void draw_figure(cairo_t* cr, const figure& fig, const style& st);

}  // namespace kyvadlo::render
