// kyvadlo period: the exact period of the simple pendulum and every approximation.
#include "cli/cli_values.hpp"
#include "cli/commands.hpp"
#include "cli/json_writer.hpp"
#include "sim/period.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

#include <fmt/format.h>

namespace kyvadlo::cli {

namespace {

struct period_args {
    std::string phi0, l = "1", g = "9.8", out;
    bool json = false;
};

void run_period(const period_args& a) {
    const double phi0 = parse_option("--phi0", a.phi0, quantity::angle);
    sim::model m;
    m.l = parse_option("--l", a.l, quantity::length);
    m.g = parse_option("--g", a.g, quantity::acceleration);
    sim::validate(m);
    const double T = sim::period_exact(phi0, m.l, m.g);
    const double T0 = sim::period_small_angle(m.l, m.g);
    const sim::period_modulus mod = sim::period_modulus_of(phi0);
    const sim::period_error err = sim::period_error_of(phi0, m.l, m.g);

    std::string text;
    if (a.json) {
        json_writer j;
        j.begin_object().field("phi0", phi0).field("l", m.l).field("g", m.g);
        j.field("T", T).field("T0", T0);
        // The error from the inputs is null where it is unbounded (a start one bit higher is at pi).
        j.field("T_error_of_computation", err.computation);
        j.field("T_error_from_inputs", err.bounded ? err.inputs : std::numeric_limits<double>::infinity());
        // K' is infinite at phi0 = 0: written as null, as JSON has no infinity.
        j.field("k", mod.k).field("k_prime", mod.kp).field("K", mod.K).field("K_prime", mod.Kp).field("q", mod.q);
        j.key("approximations").begin_object();
        for (const auto& ap : sim::period_approximations()) {
            const double Ta = T0 * ap.ratio(phi0);
            j.key(ap.name).begin_object().field("T", Ta).field("relative_error", (Ta - T) / T);
            j.field("source", ap.source).end_object();
        }
        j.end_object().end_object();
        text = j.str() + "\n";
    } else {
        // Shortest round-trip forms: 179.9999999999 deg must not read as 180.
        text += fmt::format("phi0 = {} rad = {} deg,  l = {} m,  g = {} m/s^2\n", phi0,
                            phi0 * 180.0 / std::numbers::pi, m.l, m.g);
        text += fmt::format("T  (exact, T0/AGM(1, cos(phi0/2))) = {:.15g} s\n", T);
        text += fmt::format("   error: {:.2g} s of rounding; the inputs' last bits move T by {}\n", err.computation,
                            err.bounded ? fmt::format("{:.2g} s", err.inputs)
                                        : std::string("an unbounded amount (one bit higher is pi, where T is infinite)"));
        text += fmt::format("T0 (small angle, 2 pi sqrt(l/g))   = {:.15g} s\n", T0);
        // k' beside k: near pi, k rounds to 1 and k' carries the digits K depends on.
        text += fmt::format("k = sin(phi0/2) = {},  k' = cos(phi0/2) = {}\n", mod.k, mod.kp);
        text += fmt::format("K = K(k) = {},  K' = K(k') = {},  q = exp(-pi K'/K) = {}\n\n", mod.K,
                            std::isfinite(mod.Kp) ? fmt::format("{}", mod.Kp) : "infinite (k = 0)", mod.q);
        text += fmt::format("{:<15} {:>20} {:>15}  {}\n", "approximation", "T [s]", "rel. error",
                            "source");
        for (const auto& ap : sim::period_approximations()) {
            const double Ta = T0 * ap.ratio(phi0);
            text += fmt::format("{:<15} {:>20.15g} {:>15.3e}  {}\n", ap.name, Ta, (Ta - T) / T,
                                ap.source);
        }
    }
    emit(a.out, text);
}

}  // namespace

void add_period_command(CLI::App& app) {
    auto args = std::make_shared<period_args>();
    auto* sub = app.add_subcommand(
        "period", "Exact period of the simple pendulum released from rest, and every "
                  "approximation with its relative error");
    sub->add_option("--phi0", args->phi0, "Amplitude: rad (default), deg, or a multiple of pi; |phi0| < 180 deg")
        ->required();
    sub->add_option("--l", args->l, "Length, m")->capture_default_str();
    sub->add_option("--g", args->g, "Gravitational acceleration, m/s^2")->capture_default_str();
    sub->add_flag("--json", args->json, "JSON output: T and T0 in s, T_error_of_computation and T_error_from_inputs (s; null where unbounded); the modulus k, k_prime, K, K_prime (K' = K(k'); null at phi0 = 0) and the nome q; approximations: name -> {T, relative_error}");
    sub->add_option("-o,--output", args->out, "Write to this file instead of standard output");
    sub->callback([args] { run_period(*args); });
}

}  // namespace kyvadlo::cli
