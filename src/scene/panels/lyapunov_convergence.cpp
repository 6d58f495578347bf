#include "scene/panels/panel_unit.hpp"

#include "scene/limits.hpp"
#include "scene/localized.hpp"
#include "scene/panels/common.hpp"
#include "scene/panels/curve_panel.hpp"
#include "scene/panels/curve_style.hpp"
#include "sim/lyapunov.hpp"

#include <fmt/format.h>

namespace kyvadlo::scene::panels {

namespace {
struct lyapunov_convergence_options : panel_options {
    double tol = 0;                // the integration's tolerance
    double duration = 0;           // s
    double phi = 0, gamma = 0;     // the start from rest, rad
    bool y_auto = false;           // the exponents' range from the curves (none given)
};

const key_decl phi_key = number_key("phi", "angle", quantity::angle, 2.0, -10, 10, "the upper arm's start, from rest");
const key_decl gamma_key = number_key("gamma", "angle", quantity::angle, 2.0, -10, 10, "the lower arm's start, from rest");
const key_decl duration_key = number_key("duration", "time", quantity::time, 60.0, 1e-3, 1e6, "the horizon");

void parse(const table_reader& r, panel_spec& p, lyapunov_convergence_options& own, const sim::model& m) {
    own.tol = read_chaos_tol(r, m);
    own.duration = r.quantity(duration_key);
    p.x = read_axis(r, "x", quantity::time, {0, own.duration, render::axis_scale::linear, render::tick_kind::automatic, "<i>t</i>", "s"});
    own.y_auto = !axis_has_range(r, "y");
    p.y = read_axis(r, "y", quantity::plain, {0, 1, render::axis_scale::linear, render::tick_kind::automatic, "<i>λ</i>", "1/s"});
    own.phi = r.quantity(phi_key);
    own.gamma = r.quantity(gamma_key);
    p.curve_styles = {read_curve_table(r, "variational"), read_curve_table(r, "two_trajectories")};
}

double steps(const scene& sc, const panel_spec&, const lyapunov_convergence_options& own) {
    return 6 * integration_work(sc, 0, 1, own.duration, own.tol);
}
// Both methods' running exponents, and a note with the exponent and the predictability horizon.
void build(const scene& sc, const panel_spec& p, const lyapunov_convergence_options& own, render::panel& out, render::figure& fig) {
    const sim::model& m = sc.model;
    const sim::initial_state s{own.phi, 0, own.gamma, 0};
    int series = 0;
    double lambda = 0;
    for (auto how : {sim::lyapunov_method::variational, sim::lyapunov_method::two_trajectories}) {
        sim::lyapunov_options lo;
        lo.how = how;
        lo.t_end = own.duration;
        lo.tol = own.tol;
        const auto r = sim::largest_lyapunov(m, s, lo);
        const curve_style& cs = p.curve_styles[std::size_t(series)];
        render::line_layer l;
        l.s = stroke_of(cs, series++);
        l.legend = !cs.label.empty() ? cs.label
                 : how == sim::lyapunov_method::variational ? localized{"variační rovnice", "variational equations"}(sc.lang)
                                                            : localized{"dvě blízké trajektorie", "two nearby trajectories"}(sc.lang);
        render::polyline pl;
        for (std::size_t i = 0; i < r.t.size(); ++i) pl.push_back({r.t[i], r.running[i]});
        l.lines.push_back(std::move(pl));
        out.layers.emplace_back(std::move(l));
        if (how == sim::lyapunov_method::variational) lambda = r.lambda_max;
    }
    fit_ranges(false, own.y_auto, out);
    fig.notes.push_back(fmt::format("{}: lambda_max = {:.4g} 1/s; predictability horizon {:.3g} s at tolerance {:g} for a 0.01 rad display limit",
                                    sc.name, lambda, sim::predictability_horizon(lambda, own.tol, 0.01), own.tol));
}

}  // namespace

const panel_unit& lyapunov_convergence_unit() {
    static const panel_unit u = make_unit(kind<lyapunov_convergence_options>{
        .axes = true,
        .decl = {"lyapunov-convergence",
         "The running Lyapunov exponent of both methods (variational equations, two nearby trajectories) against time, for one "
         "start of the double pendulum from rest.",
         {axis_key("x", "time", "s", "range [0, duration], label t [s]"),
          axis_key("y", "exponent", "1/s", "range fitted to the curves, label λ [1/s]"),
          phi_key, gamma_key, duration_key, tol_key(), curve_table_key("variational", "the variational equations' curve: its label (default \"variational equations\"), colour, dash, width"),
          curve_table_key("two_trajectories", "the two nearby trajectories' curve: its label, colour, dash, width")},
         "[model]\nkind = \"double\"\n\n[[panel]]\nkind = \"lyapunov-convergence\"\nphi = 2\ngamma = 2\nduration = \"10s\"\ntol = 1e-8\n"
         "x = { range = [0, 10], label = \"<i>t</i> (s)\" }\ny = { range = [0, 4], label = \"<i>λ</i> (1/s)\" }\nlegend = \"top-right\"\n"
         "variational = { label = \"variational\", color = \"blue\", width = \"1.2pt\" }\ntwo_trajectories = { color = \"#cc0000\", dash = \"dashed\" }\n",
         "../tests/references/lyapunov-convergence.png"},
        .parse = parse, .build = build, .steps = steps});
    return u;
}

}  // namespace kyvadlo::scene::panels
