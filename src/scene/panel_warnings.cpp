#include "scene/panel_warnings.hpp"

#include "scene/toml_reader.hpp"

#include <cmath>
#include <numbers>
#include <string_view>

#include <fmt/format.h>

namespace kyvadlo::scene {

namespace {

void warn_unshown_label(const toml::table& t, const std::string& file, const std::string& context, panel_spec& p) {
    for (auto&& [k, v] : t) {
        const std::string_view key = k.str();
        if (key == "x" || key == "y" || key == "annotation") continue;
        const toml::node* label = nullptr;
        if (const auto* sub = v.as_table()) label = sub->get("label");
        else if (const auto* arr = v.as_array(); arr && arr->is_array_of_tables())
            for (const auto& e : *arr)
                if ((label = e.as_table()->get("label"))) break;
        if (!label) continue;
        p.warnings.push_back(fmt::format("{}: {}: {}: the curve has a label but the panel has no legend, so the label is drawn nowhere; "
                                         "add legend = \"top-right\" (or top-left, bottom-left, bottom-right, outside-right)",
                                         location_of(file, *label).str(), context, key));
        return;  // once a panel
    }
}

void warn_radian_range(const toml::table& t, const std::string& file, const std::string& context, std::string_view key,
                       const axis_spec& a, panel_spec& p) {
    if (a.q != quantity::angle || a.ticks != render::tick_kind::degrees) return;
    const auto* axis = t.get(key) ? t.get(key)->as_table() : nullptr;
    const auto* range = axis && axis->get("range") ? axis->get("range")->as_array() : nullptr;
    if (!range) return;
    std::vector<std::string> meant;
    bool beyond = false;
    for (const auto& e : *range) {
        if (!e.is_number()) return;  // a unit was written: whatever it says is meant
        const double v = e.is_integer() ? double(e.as_integer()->get()) : e.as_floating_point()->get();
        beyond = beyond || std::fabs(v) > 2 * std::numbers::pi;
        meant.push_back(fmt::format("\"{:g}deg\"", v));
    }
    if (!beyond) return;
    p.warnings.push_back(fmt::format("{}: {}: {}.range: a bare number is radians, so the degree ticks span {:.3g} turns; "
                                     "did you mean [{}]?",
                                     location_of(file, *range).str(), context, key, (a.max - a.min) / (2 * std::numbers::pi),
                                     fmt::join(meant, ", ")));
}

}  // namespace

void warn_panel_table(const toml::table& t, const std::string& file, const std::string& context, bool has_legend_key, panel_spec& p) {
    if (has_legend_key && !t.contains("legend")) warn_unshown_label(t, file, context, p);
    warn_radian_range(t, file, context, "x", p.x, p);
    warn_radian_range(t, file, context, "y", p.y, p);
}

}  // namespace kyvadlo::scene
