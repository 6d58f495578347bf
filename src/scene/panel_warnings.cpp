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

void warn_curve_loss(const file_loc& where, const std::string& name, const render::polyline& raw, const render::panel& out,
                     std::vector<std::string>& warnings) {
    const bool log_x = out.x.scale == render::axis_scale::log, log_y = out.y.scale == render::axis_scale::log;
    // A sample on the range's end to a rounding error is inside.
    const auto beyond = [](double v, const render::axis& a) {
        const double slack = 1e-9 * (a.max - a.min);
        return v < a.min - slack || v > a.max + slack;
    };
    std::size_t total = 0, unshowable = 0, outside = 0;
    for (const auto& pt : raw) {
        if (!std::isfinite(pt.x) || !std::isfinite(pt.y)) continue;
        ++total;
        if ((log_x && !(pt.x > 0)) || (log_y && !(pt.y > 0))) ++unshowable;
        else if (beyond(pt.x, out.x)) --total;  // the x range is the window the scene shows: not a loss
        else if (beyond(pt.y, out.y)) ++outside;
    }
    if (total == 0) return;
    const auto percent = [&](std::size_t n) { return 100.0 * double(n) / double(total); };
    if (unshowable > 0)
        warnings.push_back(fmt::format("{}: {}: {} of its {} samples ({:.3g} %) are 0 or below, which the log {} axis cannot show, so the "
                                       "curve has gaps there; draw a positive quantity (such as quantity = \"energy-above-minimum\") or a "
                                       "linear axis",
                                       where.str(), name, unshowable, total, percent(unshowable), log_y ? "y" : "x"));
    if (double(outside) > curve_outside_share * double(total))
        warnings.push_back(fmt::format("{}: {}: {} of its {} samples ({:.3g} %) within the x range lie beyond the y range ({:g} to {:g}) and "
                                       "are cut off; widen the range, or leave it out to fit it to the curves",
                                       where.str(), name, outside, total, percent(outside), out.y.min, out.y.max));
}

}  // namespace kyvadlo::scene
