// A record of the trajectories computed while a sim_log is open: what each scene computed, with
// which method and tolerance, how accurately (the error estimate is forced on) and how fast.
// For reports; one log at a time, process-wide (worker threads' trajectories count too).
#pragma once

#include "sim/integrate.hpp"

#include <cstddef>
#include <vector>

namespace kyvadlo::sim {

struct sim_record {
    method used = method::automatic;
    double tol = 0, step = 0;
    double error_estimate = 0;  // rad
    std::size_t samples = 0;
    double seconds = 0;         // including the companion run of the estimate
    // A chaotic computation (a flip map, a Lyapunov exponent, a Poincare section): past its
    // predictability horizon no error estimate means anything, so none is made; `samples`
    // counts its trajectories.
    bool chaotic = false;
};

class sim_log {
public:
    sim_log();   // opens the log (throws std::logic_error if one is open)
    ~sim_log();  // closes it
    sim_log(const sim_log&) = delete;
    sim_log& operator=(const sim_log&) = delete;
    std::vector<sim_record> records() const;
};

// Logs one chaotic computation when it ends without an exception, if a log is open: put one at
// the top of the computing function.
class chaotic_run_log {
public:
    chaotic_run_log(method used, double tol, std::size_t trajectories);
    ~chaotic_run_log();
    chaotic_run_log(const chaotic_run_log&) = delete;
    chaotic_run_log& operator=(const chaotic_run_log&) = delete;
    void set_trajectories(std::size_t n) { r_.samples = n; }

private:
    sim_record r_;
    double t0_;
    int exceptions_;
};

namespace detail {
bool sim_log_open();
void sim_log_add(const sim_record& r);
}  // namespace detail

}  // namespace kyvadlo::sim
