// A figure's style: one struct, every field with its unit and default. Style files
// (styles/*.toml) override fields; scenes override fields of the style they name.
#pragma once

#include "render/color.hpp"

#include <string>
#include <vector>

namespace kyvadlo::render {

// How default axis labels write their unit: "t [s]" (ISO 80000-1) or "t (s)".
enum class unit_brackets { square, round };

struct style {
    std::string name = "default";
    // Text
    std::string font_family = "CMU Serif";  // Pango family; must have Greek (docs/scenes.md)
    double font_size_pt = 10.0;             // axis labels and legend, pt
    double tick_font_size_pt = 9.0;         // tick labels, pt
    double title_font_size_pt = 11.0;       // panel titles, pt
    // The decimal separator of the numbers a figure writes, '.' or ','; 0 in a style that leaves
    // it to the scene's language (a scene always resolves it: Czech writes 1,5).
    char decimal = 0;
    // Decimals of every number tick label; -1: as few as each label needs (10, 12.5, 15).
    int tick_decimals = -1;
    unit_brackets brackets = unit_brackets::square;  // of the units in default axis labels
    // Animations: the smallest text (the font size of tick labels, overlays, the time) as a
    // fraction of the frame's height; all text sizes are scaled up together to reach it, so a
    // frame stays readable when projected.
    double video_text_height = 0.025;
    // Animations: the height of the overlays' digits (time, speed, parameters, energy) as a
    // fraction of the frame's height, apart from captions and labels, so that they can be read
    // on a projector from the back of a room; and the font size that gives it on a frame (set
    // when the frames are laid out).
    double overlay_text_height = 0.025;
    double overlay_font_size_pt = 9.0;
    // Colours
    color background{1, 1, 1, 1};           // page background
    color foreground{0, 0, 0, 1};           // axes, ticks, text
    color grid_color{0.82, 0.82, 0.82, 1};  // grid lines
    std::vector<color> palette{{0, 0, 0, 1}, {0.0, 0.27, 0.68, 1}, {0.75, 0.1, 0.1, 1},
                               {0.0, 0.5, 0.2, 1}, {0.55, 0.3, 0.0, 1}, {0.45, 0.1, 0.55, 1}};
    // Dash pattern per series, pt ({} = solid); cycled with the palette (series_cycle.hpp), so
    // curves stay apart in black and white.
    std::vector<std::vector<double>> dashes{{}, {5, 2.5}, {1.2, 1.8}, {6, 2, 1.2, 2}, {3, 1.5}, {8, 3}};
    color highlight{0.75, 0.0, 0.0, 1};     // a highlighted curve (the separatrix)
    colormap map = colormap::viridis;       // heat maps and surfaces
    // Lines
    double line_width_pt = 1.0;             // data curves, pt
    double highlight_width_pt = 1.6;        // the highlighted curve, pt
    double axis_width_pt = 0.6;             // axis frame, pt
    double grid_width_pt = 0.35;            // grid lines, pt
    double tick_length_pt = 3.5;            // major ticks, pt (inward)
    double arrow_size_pt = 5.0;             // arrow heads along curves, pt
    bool grid = true;                       // draw grid lines at major ticks
    // Layout
    double margin_pt = 4.0;                 // space around the whole figure, pt
    double panel_gap_pt = 14.0;             // space between panels, pt
};

// The colour and the dash pattern (pt; {} solid) of a curve of series index `series` that sets
// none itself (render/series_cycle.hpp).
color series_color(const style& st, int series);
std::vector<double> series_dash(const style& st, int series);

// The decimal separator that style `st` writes: its own, '.' where none is resolved.
inline char decimal_of(const style& st) { return st.decimal ? st.decimal : '.'; }

}  // namespace kyvadlo::render
