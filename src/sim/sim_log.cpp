#include "sim/sim_log.hpp"

#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <stdexcept>

namespace kyvadlo::sim {

namespace {
std::atomic<bool> open_flag{false};
std::mutex m;
std::vector<sim_record> log_records;
}  // namespace

sim_log::sim_log() {
    if (open_flag.exchange(true)) throw std::logic_error("sim_log: a log is already open");
    std::lock_guard lock(m);
    log_records.clear();
}

sim_log::~sim_log() { open_flag = false; }

std::vector<sim_record> sim_log::records() const {
    std::lock_guard lock(m);
    return log_records;
}

namespace {
double now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
}  // namespace

chaotic_run_log::chaotic_run_log(method used, double tol, std::size_t trajectories)
    : t0_(now_s()), exceptions_(std::uncaught_exceptions()) {
    r_.used = used;
    r_.tol = tol;
    r_.samples = trajectories;
    r_.chaotic = true;
}

chaotic_run_log::~chaotic_run_log() {
    if (std::uncaught_exceptions() > exceptions_ || !detail::sim_log_open()) return;
    r_.seconds = now_s() - t0_;
    detail::sim_log_add(r_);
}

namespace detail {
bool sim_log_open() { return open_flag.load(std::memory_order_relaxed); }
void sim_log_add(const sim_record& r) {
    std::lock_guard lock(m);
    log_records.push_back(r);
}
}  // namespace detail

}  // namespace kyvadlo::sim
