// Text on the page outside the panels: [[text]] tables, the scene's title (show_title) and an
// animation's title card, read from the scene file and described for the render stage.
#pragma once

#include "render/figure.hpp"
#include "scene/scene.hpp"
#include "scene/toml_reader.hpp"

namespace kyvadlo::scene {

// Reads the [[text]] tables of the scene file's top (`top`) into sc.texts; the style, the page
// and (in an animation) the video's length are already known.
void read_texts(const table_reader& top, scene& sc);

// The title (with show_title) and the texts shown on every frame, drawn with the background.
void add_fixed_page(const scene& sc, render::figure& fig);
// What an animation's frame shows at video time v (s) over the rest: the timed texts then
// visible, faded, and the title card.
void add_timed_page(const scene& sc, double v, render::figure& fig);

// A timed text's opacity at video time v: 0 outside [at, until), ramping over its fades.
double text_alpha(const text_spec& t, double v);

}  // namespace kyvadlo::scene
