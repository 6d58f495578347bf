// kyvadlo stability: equilibria, Jacobians, eigenvalues, classification; normal modes of the
// double pendulum.
#include "cli/cli_values.hpp"
#include "cli/commands.hpp"
#include "cli/json_writer.hpp"
#include "sim/normal_modes.hpp"
#include "sim/stability.hpp"

#include <memory>

#include <fmt/format.h>

namespace kyvadlo::cli {

namespace {

struct stability_args {
    model_options model;
    std::string out;
    bool json = false;
};

std::string complex_str(std::complex<double> z) {
    if (z.imag() == 0.0) return fmt::format("{:.10g}", z.real());
    return fmt::format("{:.10g} {} {:.10g}i", z.real(), z.imag() < 0 ? '-' : '+', std::abs(z.imag()));
}

void run_stability(const stability_args& a) {
    const sim::model m = to_model(a.model);
    const auto eqs = sim::equilibria(m);
    std::string text;
    if (a.json) {
        json_writer j;
        j.begin_object().field("model", sim::to_string(m.kind)).key("equilibria").begin_array();
        for (const auto& e : eqs) {
            j.begin_object().field("name", e.name).key("state").begin_array();
            for (double v : e.state) j.value(v);
            j.end_array().key("jacobian").begin_array();
            for (const auto& row : e.jacobian) {
                j.begin_array();
                for (double v : row) j.value(v);
                j.end_array();
            }
            j.end_array().key("eigenvalues").begin_array();
            for (const auto& z : e.eigenvalues) j.begin_array().value(z.real()).value(z.imag()).end_array();
            j.end_array().field("type", e.type).field("stable", e.stable).field("note", e.note).end_object();
        }
        j.end_array();
        if (m.is_double()) {
            const auto md = sim::normal_modes(m);
            j.key("normal_modes").begin_object();
            for (auto [name, mode] : {std::pair{"in_phase", md.in_phase}, std::pair{"anti_phase", md.anti_phase}})
                j.key(name).begin_object().field("omega", mode.omega).field("period", mode.period)
                    .field("shape", mode.shape).end_object();
            j.field("T1_pook", md.t1_pook).field("T2_pook", md.t2_pook).end_object();
        }
        j.end_object();
        text = j.str() + "\n";
    } else {
        text += fmt::format("model: {}\n", sim::to_string(m.kind));
        for (const auto& e : eqs) {
            text += fmt::format("\nequilibrium {}: {}{}\n", e.name, e.type, e.stable ? " (stable)" : " (unstable)");
            text += "  jacobian:";
            for (const auto& row : e.jacobian) {
                text += "\n   ";
                for (double v : row) text += fmt::format(" {:>14.8g}", v);
            }
            text += "\n  eigenvalues:";
            for (const auto& z : e.eigenvalues) text += "  " + complex_str(z);
            text += fmt::format("\n  {}\n", e.note);
        }
        if (m.is_double()) {
            const auto md = sim::normal_modes(m);
            text += "\nsmall-amplitude normal modes (exact, linearised):\n";
            text += fmt::format("  in phase:   omega = {:.12g} 1/s, period = {:.12g} s, gamma/phi = {:.8g}\n",
                                md.in_phase.omega, md.in_phase.period, md.in_phase.shape);
            text += fmt::format("  anti-phase: omega = {:.12g} 1/s, period = {:.12g} s, gamma/phi = {:.8g}\n",
                                md.anti_phase.omega, md.anti_phase.period, md.anti_phase.shape);
            text += fmt::format("  thesis (Pook): T1 = 2 pi sqrt((l1+l2)/g) = {:.12g} s, "
                                "T2 = pi sqrt(m1 (l1+l2)/(m2 g)) = {:.12g} s\n",
                                md.t1_pook, md.t2_pook);
        }
    }
    emit(a.out, text);
}

}  // namespace

void add_stability_command(CLI::App& app) {
    auto a = std::make_shared<stability_args>();
    auto* sub = app.add_subcommand("stability",
                                   "Equilibria of a model, the Jacobian at each, its eigenvalues and "
                                   "the classification; the double pendulum's normal modes");
    add_model_options(*sub, a->model, false);
    sub->add_flag("--json", a->json, "JSON output");
    sub->add_option("-o,--output", a->out, "Write to this file instead of standard output");
    sub->callback([a] { run_stability(*a); });
}

}  // namespace kyvadlo::cli
