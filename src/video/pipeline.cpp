#include "video/pipeline.hpp"

#include "core/interrupt.hpp"
#include "video/frame_queue.hpp"

#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace kyvadlo::video {

int run_pipeline(const pipeline_options& opt, const std::function<draw_frame()>& make_worker,
                 const std::function<void(reused_frame& f)>& consume) {
    using clock_type = std::chrono::steady_clock;
    const long long first = opt.first, end = opt.end, n = end - first;
    frame_queue queue(opt.first_workers);
    std::atomic<long long> next{first};
    std::exception_ptr failure;
    std::mutex failure_m;
    auto fail = [&](std::exception_ptr e) {
        std::lock_guard lock(failure_m);
        if (!failure) failure = e;
        queue.cancel();
    };
    auto worker = [&] {
        try {
            const draw_frame draw = make_worker();
            for (long long k = next++; k < end; k = next++) {
                throw_if_interrupted();
                reused_frame f = queue.spare();
                draw(k, f);
                if (!queue.push(k - first, std::move(f))) break;
            }
        } catch (...) {
            fail(std::current_exception());
        }
    };
    // A frame often costs less to draw than to encode: add a worker whenever the consumer spent
    // more than a fifth of the last 30 frames waiting.
    std::vector<std::thread> pool;
    for (int w = 0; w < opt.first_workers; ++w) pool.emplace_back(worker);
    try {
        reused_frame f;
        double waited = 0;
        auto interval = clock_type::now();
        for (long long k = 0; k < n; ++k) {
            throw_if_interrupted();
            const auto before = clock_type::now();
            if (!queue.pop(f)) break;
            waited += std::chrono::duration<double>(clock_type::now() - before).count();
            if (k == 0) {
                // The wait for the first frame is the start of the states and of the worker, not a
                // worker too slow to keep up: counting it would add a worker (and its 8 MB
                // canvas at 1080p) to a render that one keeps up with.
                waited = 0;
                interval = clock_type::now();
            }
            if (k % 30 == 29) {
                const double span = std::chrono::duration<double>(clock_type::now() - interval).count();
                if (waited > 0.2 * span && int(pool.size()) < opt.max_workers) {
                    pool.emplace_back(worker);
                    queue.set_capacity(static_cast<long long>(pool.size()));
                }
                waited = 0;
                interval = clock_type::now();
            }
            consume(f);
            queue.recycle(std::move(f));
            if (opt.progress) opt.progress(k + 1, n);
        }
    } catch (...) {
        fail(std::current_exception());
    }
    for (auto& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
    return int(pool.size());
}

}  // namespace kyvadlo::video
