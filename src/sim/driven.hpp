// The driven damped pendulum's long-time behaviour: its stroboscopic (Poincare) section at the
// drive's period, the period of that orbit, its largest Lyapunov exponent, and one column of a
// bifurcation diagram. The equation is driven_rhs (models.hpp).
#pragma once

#include "sim/integrate.hpp"
#include "sim/params.hpp"

#include <functional>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace kyvadlo::sim {

// An angle wrapped to [-pi, pi).
double wrap_angle(double phi);

struct stroboscope_options {
    int transient = 300;            // drive periods left out before the first point
    int points = 64;                // points kept, one a drive period
    method how = method::dop853;    // any method that takes a non-autonomous equation
    double tol = 1e-10;             // absolute, per step (rad, rad/s)
    double step = 0.0;              // rk4's fixed step, s; 0: the drive's period / 256
    std::size_t max_steps = 100'000'000;
};

// The states at t_n = 2 pi n / W for n = transient, ..., transient + points - 1, phi wrapped to
// [-pi, pi). The model must be driven; value_error for a bad model, start or option.
std::vector<state2> stroboscope(const model& m, const initial_state& s, const stroboscope_options& o);

// The motion's drift on its attractor: phi's mean advance per drive period over the kept points
// (unwrapped), in turns, (phi_last - phi_first) / (2 pi (points - 1)). A rotating attractor
// locked to the drive turns a whole number of times a period, either way; an oscillating one
// 0; so it tells attractors apart that differ in rotation (not those that differ otherwise).
// Needs points >= 2.
double drift(const model& m, const initial_state& s, const stroboscope_options& o);

// f(i) for i in [0, n) on `threads` workers (the calling thread among them), each index once;
// the first exception is rethrown once all have stopped.
void for_each_index(std::size_t n, int threads, const std::function<void(std::size_t)>& f);

// The smallest q in 1..max_period with every point within `tol` of the point q later (phi's
// difference wrapped, rad; dphi's, rad/s), over all the pairs the points hold; 0 when there is
// none (chaotic, quasi-periodic, or of a longer period). Needs at least 2 max_period points.
int stroboscopic_period(std::span<const state2> points, int max_period, double tol);
// The largest distance (the larger of phi's wrapped and dphi's difference) between a point and
// the point q later, over all such pairs: what stroboscopic_period compares with its tolerance.
double return_distance(std::span<const state2> points, int q);

// The largest Lyapunov exponent of the driven motion from `s`, 1/s: the variational equation
// (tangent carried exactly by dual numbers) integrated by rkf78 at `tol`, renormalised once a
// drive period, averaged over `periods` drive periods after `transient` of them. Negative on a
// periodic attractor, positive on a strange one.
struct driven_lyapunov_result {
    double lambda = 0.0;            // 1/s, over all the periods
    double first_half = 0.0;        // 1/s, over the first half of them: their difference says
    double second_half = 0.0;       // how far the average has settled
};
driven_lyapunov_result driven_lyapunov(const model& m, const initial_state& s, int transient, int periods,
                                       double tol);

// The parameters a bifurcation diagram can sweep.
enum class drive_parameter { drive, omega_drive, c };
std::string_view to_string(drive_parameter p);
// "drive", "omega-drive", "c"; nullopt for another name.
std::optional<drive_parameter> parse_drive_parameter(std::string_view name);
// The model with the parameter set to `value` (validated).
model with_parameter(const model& m, drive_parameter p, double value);

// `n` >= 2 values equally spaced over [from, to], both ends included, each formed from its
// index (no accumulated rounding).
std::vector<double> parameter_values(double from, double to, std::size_t n);
// A bifurcation diagram's columns: the stroboscope of the model with the parameter at each of
// `values`, from the start `s`; on `threads` workers, each column in its place, so the result
// is the same for any count. The first failure is rethrown.
std::vector<std::vector<state2>> bifurcation_columns(const model& m, drive_parameter p, std::span<const double> values,
                                                     const initial_state& s, const stroboscope_options& o, int threads);

}  // namespace kyvadlo::sim
