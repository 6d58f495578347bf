// kyvadlo spectrum: the harmonics of phi(t), the numbers the spectrum panel draws.
#include "cli/cli_values.hpp"
#include "cli/commands.hpp"
#include "cli/json_writer.hpp"
#include "core/error.hpp"
#include "sim/spectrum.hpp"
#include "sim/spectrum_peaks.hpp"

#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace kyvadlo::cli {

namespace {

struct spectrum_args {
    model_options model;
    int harmonics = 10;
    std::string duration, tol = "1e-10", out;
    bool json = false;
};

// What was computed: exact lines (nome series, or the linear model's one line), or FFT peaks.
struct spectrum_result {
    std::string method, motion;
    std::optional<sim::simple_nome> nome;
    std::vector<sim::spectral_line> lines;  // exact
    std::optional<sim::fft_spectrum> fft;
};

spectrum_result compute(const spectrum_args& a, const sim::model& m, const sim::initial_state& s) {
    if (s.phi0 == 0 && s.dphi0 == 0 && s.gamma0 == 0 && s.dgamma0 == 0)
        throw value_error("--phi0", "0", "a start not at rest (--phi0, --dphi0, for the double model --gamma0, --dgamma0): rest has no spectrum");
    spectrum_result r;
    const bool exact = m.kind == sim::model_kind::simple || m.kind == sim::model_kind::linear;
    if (exact && !a.duration.empty())
        throw value_error("--duration", a.duration, "no --duration for the simple and linear models, whose harmonics are exact (it is for the FFT of the others)");
    const double w2 = m.g / m.l;
    if (m.kind == sim::model_kind::linear) {
        // One sine at w / 2 pi, of amplitude sqrt(phi0^2 + (v0/w)^2), as the panel draws it.
        r.method = "closed form (linear model)";
        const double w = std::sqrt(w2);
        r.lines.push_back({1, w / (2 * std::numbers::pi), std::hypot(s.phi0, s.dphi0 / w)});
        return r;
    }
    if (m.kind == sim::model_kind::simple) {
        r.nome = sim::simple_nome_of(w2, s.phi0, s.dphi0);
        if (!r.nome)
            throw value_error("--dphi0", fmt::format("{} (with --phi0 {})", s.dphi0, s.phi0),
                              "a start off the separatrix (dphi0^2 != 4 (g/l) cos^2(phi0/2)): on it the motion has no period and no harmonics");
        r.method = "nome series";
        r.motion = r.nome->rotation ? "rotation" : "libration";
        // N lines: the odd harmonics 1, 3, .., 2N-1 of a libration, 1 .. N of a rotation.
        r.lines = sim::simple_harmonics(w2, s.phi0, s.dphi0, r.nome->rotation ? a.harmonics : 2 * a.harmonics - 1);
        return r;
    }
    const double duration = a.duration.empty() ? sim::spectrum_default_duration(m) : parse_option("--duration", a.duration, quantity::time);
    if (!(duration >= 1e-3 && duration <= 1e6)) throw value_error("--duration", a.duration, "a duration from 1e-3 to 1e6 s");
    const double tol = parse_option("--tol", a.tol, quantity::plain);
    if (!(tol >= 1e-14 && tol <= 1e-3)) throw value_error("--tol", a.tol, "a tolerance in [1e-14, 1e-3]");
    if (a.harmonics > 100) throw value_error("--harmonics", fmt::format("{}", a.harmonics), "at most 100 peaks for the FFT models");
    r.method = "fft";
    r.fft = sim::fft_spectrum_of(m, s, duration, sim::fft_sample_count(duration, sim::spectrum_default_top_hz(m)), tol,
                                 std::size_t(a.harmonics));
    return r;
}

std::string fft_basis(const sim::fft_spectrum& f) {
    return fmt::format("Hann-windowed FFT of {} samples over {} s (bins {} Hz apart), phi integrated at tol {} (its error {:.3g} rad); "
                       "each peak refined from its three bins by the window's response, its error the largest change over "
                       "the bins' uncertainty (the integration error, the other peaks' leakage, the misfit to a steady sine)",
                       f.samples, f.duration, 1 / f.duration, f.tol, f.integration_error);
}

std::string to_json(const spectrum_result& r, const sim::model& m, const sim::initial_state& s) {
    json_writer j;
    j.begin_object().field("model", sim::to_string(m.kind));
    j.key("start").begin_object().field("phi0", s.phi0).field("dphi0", s.dphi0);
    if (m.is_double()) j.field("gamma0", s.gamma0).field("dgamma0", s.dgamma0);
    j.end_object().field("method", r.method);
    if (r.nome) {
        j.field("motion", r.motion).field("period", r.nome->period).field("k", r.nome->k);
        j.field("K", r.nome->K).field("K_prime", r.nome->Kp).field("q", r.nome->q);
    }
    if (r.fft) {
        j.field("duration", r.fft->duration).field("samples", r.fft->samples).field("resolution_hz", 1 / r.fft->duration);
        j.field("tol", r.fft->tol).field("integration_error", r.fft->integration_error).field("error_basis", fft_basis(*r.fft));
    }
    j.key("lines").begin_array();
    for (const auto& l : r.lines)
        j.begin_object().field("harmonic", std::size_t(l.harmonic)).field("hz", l.hz).field("amplitude", l.amplitude).end_object();
    if (r.fft)
        for (const auto& p : r.fft->peaks) {
            j.begin_object().field("hz", p.hz).field("hz_error", p.hz_error).field("amplitude", p.amplitude);
            j.field("amplitude_error", p.amplitude_error).field("bin_hz", p.bin_hz).field("bin_amplitude", p.bin_amplitude).end_object();
        }
    j.end_array().end_object();
    return j.str() + "\n";
}

std::string to_csv(const spectrum_result& r) {
    std::string t;
    if (!r.fft) {
        t = "harmonic,hz,amplitude\n";
        for (const auto& l : r.lines) t += fmt::format("{},{},{}\n", l.harmonic, l.hz, l.amplitude);
        return t;
    }
    t = "hz,hz_error,amplitude,amplitude_error,bin_hz,bin_amplitude\n";
    for (const auto& p : r.fft->peaks)
        t += fmt::format("{},{},{},{},{},{}\n", p.hz, p.hz_error, p.amplitude, p.amplitude_error, p.bin_hz, p.bin_amplitude);
    return t;
}

std::string to_table(const spectrum_result& r, const sim::model& m, const sim::initial_state& s) {
    std::string t = fmt::format("spectrum of phi(t): model {}, phi0 = {} rad, dphi0 = {} rad/s", sim::to_string(m.kind), s.phi0, s.dphi0);
    if (m.is_double()) t += fmt::format(", gamma0 = {} rad, dgamma0 = {} rad/s", s.gamma0, s.dgamma0);
    t += fmt::format("\nmethod: {}", r.method);
    if (r.nome) {
        t += fmt::format(" ({}), period T = {} s\n", r.motion, r.nome->period);
        t += fmt::format("k = {},  K = {},  K' = {},  q = exp(-pi K'/K) = {}\n", r.nome->k, r.nome->K, r.nome->Kp, r.nome->q);
    } else if (r.fft) {
        t += fmt::format("\n{}\nK, K', q: none (no closed-form period for this model)\n", fft_basis(*r.fft));
    } else {
        t += "\n";
    }
    if (!r.fft) {
        t += fmt::format("\n{:>8} {:>24} {:>24}\n", "harmonic", "frequency [Hz]", "amplitude [rad]");
        for (const auto& l : r.lines) t += fmt::format("{:>8} {:>24} {:>24}\n", l.harmonic, l.hz, l.amplitude);
        return t;
    }
    t += fmt::format("\n{:>22} {:>9} {:>22} {:>9} {:>14} {:>14}\n", "frequency [Hz]", "+-", "amplitude [rad]", "+-", "bin [Hz]", "bin [rad]");
    for (const auto& p : r.fft->peaks)
        t += fmt::format("{:>22} {:>9.2g} {:>22} {:>9.2g} {:>14.8g} {:>14.8g}\n", p.hz, p.hz_error, p.amplitude, p.amplitude_error, p.bin_hz,
                         p.bin_amplitude);
    if (r.fft->peaks.empty()) t += "(no peak above the integration error and the window's leakage)\n";
    return t;
}

void run_spectrum(const spectrum_args& a) {
    const sim::model m = to_model(a.model);
    const sim::initial_state s = to_state(a.model);
    if (a.harmonics < 1 || a.harmonics > 10000)
        throw value_error("--harmonics", fmt::format("{}", a.harmonics), "an integer from 1 to 10000");
    if (!a.out.empty() && a.out != "-" && a.json && !a.out.ends_with(".json"))
        throw value_error("-o", a.out, "a file name ending in .json with --json");
    const spectrum_result r = compute(a, m, s);
    if (a.json || a.out.ends_with(".json")) emit(a.out, to_json(r, m, s));
    else if (a.out.ends_with(".csv")) emit(a.out, to_csv(r));
    else emit(a.out, to_table(r, m, s));
}

}  // namespace

void add_spectrum_command(CLI::App& app) {
    auto a = std::make_shared<spectrum_args>();
    auto* sub = app.add_subcommand(
        "spectrum", "Harmonics of phi(t) of a motion: frequencies (Hz) and amplitudes (rad), as the spectrum panel draws them; "
                    "exact from the nome series for the simple pendulum, a Hann-windowed FFT of the integrated motion with "
                    "error estimates for the damped and double models");
    add_model_options(*sub, a->model, true);
    sub->add_option("--harmonics", a->harmonics,
                    "Lines listed: the first N odd harmonics of a libration, harmonics 1..N of a rotation, the N largest FFT peaks (N <= 100)")
        ->capture_default_str();
    sub->add_option("--duration", a->duration, "FFT models: the span of phi(t) analysed, s (default 40 2pi sqrt(l/g), the panel's)");
    sub->add_option("--tol", a->tol, "FFT models: local error tolerance of the integration, absolute (rad, rad/s)")->capture_default_str();
    sub->add_flag("--json", a->json, "JSON output (also for -o FILE.json): method, k, K, K_prime, q, period or the FFT's parameters, lines");
    sub->add_option("-o,--output", a->out, "Output file: .json for JSON, .csv for CSV, else the table; standard output if absent");
    sub->callback([a] { run_spectrum(*a); });
}

}  // namespace kyvadlo::cli
