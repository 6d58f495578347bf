#include "sim/flip_map.hpp"

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "sim/models.hpp"

#include "sim/free_steps.hpp"
#include "sim/sim_log.hpp"

#include <boost/math/tools/roots.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <mutex>
#include <thread>

#include <fmt/format.h>

namespace kyvadlo::sim {

bool flip_impossible(const model& m, double phi0, double gamma0) {
    const double e0 = -(m.m1 + m.m2) * m.g * m.l1 * std::cos(phi0) - m.m2 * m.g * m.l2 * std::cos(gamma0);
    const double lower_over = -(m.m1 + m.m2) * m.g * m.l1 + m.m2 * m.g * m.l2;  // V(0, pi)
    const double upper_over = (m.m1 + m.m2) * m.g * m.l1 - m.m2 * m.g * m.l2;   // V(pi, 0)
    return e0 < std::min(lower_over, upper_over);
}

double flip_time(const model& m, double phi0, double gamma0, double t_max, double tol) {
    constexpr double pi = std::numbers::pi;
    if (flip_impossible(m, phi0, gamma0)) return -1;
    auto excess = [](const state4& x) { return std::max(std::fabs(x[0]), std::fabs(x[2])) - pi; };
    return with_free_steps<4>(search_method(m, tol), make_double_rhs(m), tol, integrate_options{}.max_steps, [&](auto& run) {
        run.start(state4{phi0, 0, gamma0, 0}, 0.0);
        while (run.time() < t_max) {
            run.step();
            if (excess(run.current()) < 0) continue;
            const double t0 = run.previous_time(), t1 = run.time();
            auto f = [&](double t) { return excess(run.at(t)); };
            const double f0 = f(t0);
            if (f0 >= 0) return t0 <= t_max ? t0 : -1.0;
            std::uintmax_t iters = 60;
            const auto r = boost::math::tools::toms748_solve(f, t0, t1, f0, excess(run.current()),
                                                             boost::math::tools::eps_tolerance<double>(40), iters);
            const double t = 0.5 * (r.first + r.second);
            return t <= t_max ? t : -1.0;
        }
        return -1.0;
    });
}

double default_flip_t_max(const model& m) { return 100 * std::sqrt(m.l1 / m.g); }

double flip_map_angle(int size, int index) {
    // (2 index + 1 - size) is an exact integer, so the cell across the centre has exactly the
    // opposite angle: the map's symmetry holds bit for bit.
    return double(2 * index + 1 - size) * (std::numbers::pi / size);
}

flip_map compute_flip_map(const model& m, int size, double t_max, double tol, int threads, int row0, int row1) {
    validate(m);
    if (!m.is_double()) throw usage_error("the flip map is computed for the double pendulum");
    if (size < 2 || size > 20000) throw value_error("size", fmt::format("{}", size), "an integer from 2 to 20000");
    if (!(t_max > 0 && std::isfinite(t_max))) throw value_error("t-max", fmt::format("{}", t_max), "a time > 0 s");
    chaotic_run_log log(search_method(m, tol), tol, 0);
    flip_map fm;
    fm.size = size;
    fm.t_flip.assign(std::size_t(size) * std::size_t(size), -1.0);
    const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
    fm.threads = threads > 0 ? threads : int(hw);
    const auto t0 = std::chrono::steady_clock::now();
    const int end_row = row1 < 0 ? size : std::min(row1, size);
    std::atomic<int> next_row{std::max(0, row0)};
    std::atomic<std::size_t> integrated{0};
    std::exception_ptr failure;
    std::mutex failure_m;
    std::atomic<bool> failed{false};
    // The equations are odd under (phi, gamma) -> (-phi, -gamma) and the grid is symmetric about
    // 0 (flip_map_angle), so the start across the centre runs the negated trajectory, rounding
    // included (sine is odd in IEEE arithmetic), and flips at the same time to the bit. A row
    // whose mirror row lies in [row0, row1) is taken from it; the middle row of an odd size
    // computes its first half.
    auto mirror_in_band = [&](int j) { return size - 1 - j >= std::max(0, row0) && size - 1 - j < end_row; };
    auto worker = [&] {
        try {
            for (int j = next_row++; j < end_row && !failed; j = next_row++) {
                throw_if_interrupted();
                const int jm = size - 1 - j;
                if (jm < j && mirror_in_band(j)) continue;
                const double g0 = flip_map_angle(size, j);
                for (int i = 0; i < size; ++i) {
                    if (jm == j && size - 1 - i < i) break;
                    const double p0 = flip_map_angle(size, i);
                    if (flip_impossible(m, p0, g0)) continue;
                    ++integrated;
                    fm.t_flip[std::size_t(j) * size + i] = flip_time(m, p0, g0, t_max, tol);
                }
            }
        } catch (...) {
            // Several workers fail at once on a signal: the first failure is kept, under a lock.
            std::lock_guard lock(failure_m);
            if (!failure) failure = std::current_exception();
            failed = true;
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < fm.threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
    auto cell = [&](int j, int i) -> double& { return fm.t_flip[std::size_t(j) * size + i]; };
    for (int j = std::max(0, row0); j < end_row; ++j) {
        const int jm = size - 1 - j;
        if (jm > j || !mirror_in_band(j)) continue;
        for (int i = jm == j ? (size + 1) / 2 : 0; i < size; ++i) {
            if (flip_impossible(m, flip_map_angle(size, i), flip_map_angle(size, j))) continue;
            cell(j, i) = cell(jm, size - 1 - i);
            ++fm.mirrored;
        }
    }
    fm.integrated = integrated;
    log.set_trajectories(fm.integrated);
    fm.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return fm;
}

}  // namespace kyvadlo::sim
