#include "cli/cli_values.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <cstdlib>

#include <fmt/format.h>

namespace kyvadlo::cli {

double parse_option(const std::string& option, const std::string& text, quantity q) {
    double v = 0;
    try {
        v = parse_quantity(text, q);
    } catch (const usage_error&) {
        v = std::numeric_limits<double>::quiet_NaN();
    }
    if (!std::isfinite(v))
        throw value_error(option, fmt::format("'{}'", text),
                          q == quantity::plain
                              ? std::string("a finite plain number")
                              : fmt::format("a finite number with an optional unit: {} ({})", allowed_units(q), bare_number_meaning(q)));
    return v;
}

CLI::Validator in_range(double lo, double hi) {
    return CLI::Validator(
        [lo, hi](std::string& text) -> std::string {
            double v = 0;
            const char* b = text.data();
            const auto [end, ec] = std::from_chars(b, b + text.size(), v);
            if (ec != std::errc{} || end != b + text.size() || !(v >= lo && v <= hi))
                return fmt::format("'{}' is not a number from {:g} to {:g}", text, lo, hi);
            return {};
        },
        fmt::format("NUMBER in [{:g} - {:g}]", lo, hi));
}

CLI::Validator whole_in_range(double lo, double hi) {
    return CLI::Validator(
        [lo, hi](std::string& text) -> std::string {
            double v = 0;
            const char* b = text.data();
            const auto [end, ec] = std::from_chars(b, b + text.size(), v);
            if (ec != std::errc{} || end != b + text.size() || !(v >= lo && v <= hi) || v != std::floor(v))
                return fmt::format("'{}' is not a whole number from {:.0f} to {:.0f}", text, lo, hi);
            text = fmt::format("{:.0f}", v);  // 1e6 is a count as much as 1000000 is
            return {};
        },
        fmt::format("INTEGER in [{:.0f} - {:.0f}]", lo, hi));
}

void add_model_options(CLI::App& app, model_options& o, bool with_state) {
    app.add_option("--model", o.model, "Model: linear, linear-damped, simple, damped, double")
        ->capture_default_str();
    app.add_option("--l", o.l, "Rod length, m (cm, mm accepted); single-pendulum models")
        ->capture_default_str();
    app.add_option("--g", o.g, "Gravitational acceleration, m/s^2")->capture_default_str();
    app.add_option("--c", o.c, "Damping coefficient, 1/s (linear-damped, damped)")
        ->capture_default_str();
    app.add_option("--m1", o.m1, "Double pendulum: upper mass, kg")->capture_default_str();
    app.add_option("--m2", o.m2, "Double pendulum: lower mass, kg")->capture_default_str();
    app.add_option("--l1", o.l1, "Double pendulum: upper rod length, m")->capture_default_str();
    app.add_option("--l2", o.l2, "Double pendulum: lower rod length, m")->capture_default_str();
    if (!with_state) return;
    app.add_option("--phi0", o.phi0, "Initial angle from the downward vertical: rad (default), deg, pi/2")
        ->capture_default_str();
    app.add_option("--dphi0", o.dphi0, "Initial angular velocity: rad/s (default), deg/s")
        ->capture_default_str();
    app.add_option("--gamma0", o.gamma0, "Double pendulum: initial lower angle, rad or deg")
        ->capture_default_str();
    app.add_option("--dgamma0", o.dgamma0, "Double pendulum: initial lower angular velocity, rad/s or deg/s")
        ->capture_default_str();
}

void add_drive_options(CLI::App& app, model_options& o) {
    o.driven_allowed = true;
    app.get_option("--model")->description("Model: linear, linear-damped, simple, damped, double, driven, linear-driven");
    app.add_option("--drive", o.drive, "Driven model: the drive's amplitude A in phi'' + c phi' + (g/l) sin phi = A cos(W t + psi), 1/s^2")
        ->capture_default_str();
    app.add_option("--omega-drive", o.omega_drive, "Driven model: the drive's angular frequency W, rad/s")
        ->capture_default_str();
    app.add_option("--drive-phase", o.drive_phase, "Driven model: the drive's phase psi at t = 0: rad (default), deg, pi/2")
        ->capture_default_str();
}

sim::model to_model(const model_options& o) {
    sim::model m;
    const auto kind = sim::parse_model_kind(o.model);
    if (!kind || ((*kind == sim::model_kind::driven || *kind == sim::model_kind::linear_driven) && !o.driven_allowed))
        throw value_error("--model", fmt::format("'{}'", o.model),
                          std::string(o.driven_allowed ? sim::driven_model_kind_names : sim::model_kind_names));
    m.kind = *kind;
    if (o.driven_allowed) {
        m.drive = parse_option("--drive", o.drive, quantity::plain);
        m.omega_drive = parse_option("--omega-drive", o.omega_drive, quantity::angular_velocity);
        m.drive_phase = parse_option("--drive-phase", o.drive_phase, quantity::angle);
        // Accepted options do something: the drive's frequency and phase only drive the driven models.
        if (!m.is_driven()) {
            if (m.omega_drive != 1.0) throw value_error("--omega-drive", o.omega_drive, "only with --model driven or linear-driven");
            if (m.drive_phase != 0.0) throw value_error("--drive-phase", o.drive_phase, "only with --model driven or linear-driven");
        }
    }
    m.l = parse_option("--l", o.l, quantity::length);
    m.g = parse_option("--g", o.g, quantity::acceleration);
    m.c = parse_option("--c", o.c, quantity::rate);
    m.m1 = parse_option("--m1", o.m1, quantity::mass);
    m.m2 = parse_option("--m2", o.m2, quantity::mass);
    m.l1 = parse_option("--l1", o.l1, quantity::length);
    m.l2 = parse_option("--l2", o.l2, quantity::length);
    sim::validate(m);
    return m;
}

sim::initial_state to_state(const model_options& o) {
    sim::initial_state s;
    s.phi0 = parse_option("--phi0", o.phi0, quantity::angle);
    s.dphi0 = parse_option("--dphi0", o.dphi0, quantity::angular_velocity);
    s.gamma0 = parse_option("--gamma0", o.gamma0, quantity::angle);
    s.dgamma0 = parse_option("--dgamma0", o.dgamma0, quantity::angular_velocity);
    sim::validate(s);
    return s;
}

std::filesystem::path data_dir() {
    if (const char* d = std::getenv("KYVADLO_DATA"); d && *d) return d;
    // An installed kyvadlo (PREFIX/bin) keeps its data in PREFIX/share/kyvadlo, wherever PREFIX
    // is; /proc/self/exe names the executable whatever the working folder or PATH.
    std::error_code ec;
    const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const auto installed = self.parent_path().parent_path() / "share" / "kyvadlo";
        if (std::filesystem::is_directory(installed / "styles", ec)) return installed;
    }
    return KYVADLO_SOURCE_DIR;
}

void emit(const std::string& path, const std::string& text) {
    if (path.empty() || path == "-") {
        // A full disk or /dev/full behind standard output is a failure, not a cut file.
        if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0)
            throw error(fmt::format("cannot write to standard output: {}", std::strerror(errno)));
        return;
    }
    write_file_atomic(path, text);
}

}  // namespace kyvadlo::cli
