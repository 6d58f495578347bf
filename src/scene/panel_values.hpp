// The values a panel shares with others: axes, legends, amplitude sweeps, text markup; each
// read from a [[panel]] table with its error located there.
#pragma once

#include "scene/scene.hpp"
#include "scene/toml_reader.hpp"

#include <array>
#include <string>
#include <string_view>

namespace kyvadlo::scene {

// An amplitude sweep [from, to], 0 < from < to < 180 deg.
std::array<double, 2> read_sweep(const table_reader& r);
// Checks text markup (Pango's, with bounded sizes); a bad one is an error at `key`.
void check_markup_at(const table_reader& r, std::string_view key, const std::string& markup);
// An axis table { range, ticks, label, scale } over the defaults `def`.
axis_spec read_axis(const table_reader& panel, std::string_view key, quantity q, axis_spec def);
render::panel::legend_pos read_legend(const table_reader& r);

}  // namespace kyvadlo::scene
