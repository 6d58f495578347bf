#include "scene/panels/period_trace.hpp"

#include "scene/panels/common.hpp"
#include "sim/period.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace kyvadlo::scene::panels {

namespace {
void parse(const table_reader& r, panel_spec& p, const sim::model& m) {
    p.x = read_axis(r, "x", quantity::angle, p.x);
    p.y = read_axis(r, "y", quantity::plain, p.y);
    if (r.has("legend")) p.legend = read_legend(r);
    p.sweep = read_sweep(r);
    std::vector<std::string> names;
    for (const auto& a : sim::period_approximations()) names.emplace_back(a.name);
    if (const auto* n = r.node("approximations"); n && n->as_array()) {
        for (const auto& e : *n->as_array()) {
            const std::string a(e.value_or(std::string_view{}));
            if (std::find(names.begin(), names.end(), a) == names.end())
                r.fail_at(e, "approximations", fmt::format("unknown approximation '{}'; allowed: {}", a, fmt::join(names, ", ")));
            p.approximations.push_back(a);
        }
    } else {
        p.approximations = {"T0", "lima-arun", "bernoulli"};
    }
    if (m.kind != sim::model_kind::simple) r.fail("kind", "the period trace needs the simple model");
}
}  // namespace

const panel_unit& period_trace_unit() {
    static const panel_unit u{panel_kind::period_trace, true,
        {"period-trace", "Animation: T/T0 and its approximations traced as the amplitude sweeps, with the pendulum at the current amplitude.",
         {axis_key("x", "amplitude", "rad", "range [-3.5, 3.5], label φ: give an amplitude range such as [\"0deg\", \"180deg\"]"),
          axis_key("y", "period ratio", "", "range [-3ω, 3ω], label v: give the ratios' range"),
          {"approximations", "array of names", "", "[\"T0\", \"lima-arun\", \"bernoulli\"]", "the names in numerics.md",
           "which approximations are traced"},
          sweep_key("required", "0 < from < to < 180°", "the amplitudes swept over the video"),
          legend_key()},
         "[video]\nsize = [320, 240]\nduration = \"1s\"\n\n[[panel]]\nkind = \"period-trace\"\nsweep = [\"1deg\", \"170deg\"]\n"
         "approximations = [\"T0\", \"bernoulli\"]\nx = { range = [\"0deg\", \"180deg\"], ticks = \"degrees\" }\ny = { range = [0.9, 3] }\n"
         "legend = \"top-left\"\n",
         "../tests/references/07-period-error.frame-000180.png"},
        parse};
    return u;
}

}  // namespace kyvadlo::scene::panels
