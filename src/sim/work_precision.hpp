// Speed against error: every method over a ladder of tolerances (or steps per period) on the
// hard cases, each point's error measured against the exact solution or a long-double
// reference, its time the median of repeats, its right-hand-side evaluations counted.
#pragma once

#include "sim/params.hpp"
#include "sim/simulate.hpp"

#include <string>
#include <vector>

namespace kyvadlo::sim {

struct accuracy_case {
    std::string name;          // no commas (it is a CSV field)
    model m;
    initial_state s;
    double t_end = 0;          // s
    bool energy = false;       // error = largest relative energy error (long runs), not angle
};

// The simple pendulum at 10, 90, 170, 179.99 deg and rotating over the top; the damped one at
// c = 0.5, 2 and 20 w; the double pendulum regular (5 deg) and chaotic (120, -30 deg, to a
// 2 s horizon); energy over `long_periods` periods at 170 deg.
std::vector<accuracy_case> accuracy_cases(double long_periods);

struct accuracy_point {
    std::string case_name;
    method how = method::automatic;   // as asked for
    method used = method::automatic;  // as run (what automatic chose)
    double tol = 0;              // adaptive methods
    double steps_per_period = 0; // fixed-step methods
    double error = 0;            // rad, or relative energy error
    double ms = 0;               // median time of one trajectory
    std::size_t rhs_evals = 0;
    std::size_t samples = 0;
};

struct accuracy_reference {
    std::vector<state4> x;
    std::string basis;       // "closed form" or "rkf78 in long double"
    double own_error = 0;    // the reference's own error, bounded by a second, tighter run
};

accuracy_reference reference_for(const accuracy_case& c, const std::vector<double>& times);

// All points of one case: exact where there is a closed form, dopri5, dop853, rkf78 and
// bulirsch-stoer at tol 1e-4 .. 1e-12, rk4 and (undamped simple) symplectic at 25 .. 800 steps
// a period, and the automatic choice at its default tolerance.
struct accuracy_result {
    std::vector<accuracy_point> points;
    std::string reference_basis;   // what the errors were measured against
    double reference_error = 0;    // its own error (0 for the closed form)
};
accuracy_result work_precision(const accuracy_case& c, std::size_t samples, int repeat);

}  // namespace kyvadlo::sim
