// The states of an animation's motions at the frame times, computed in order a few frames at a
// time and forgotten once no frame can still need them: memory stays bounded however long the
// video (10 000 states a frame over 10 minutes at 60 fps would be 23 GB kept whole).
#pragma once

#include "sim/models.hpp"
#include "sim/params.hpp"
#include "sim/simulate.hpp"

#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <span>
#include <optional>
#include <thread>
#include <vector>

namespace kyvadlo::sim {

// One motion: integrated from `start` (by a method with dense output - dopri5, dop853 or
// rosenbrock4, as the automatic choice picks - one integration continued from chunk to chunk;
// by another method, each chunk from the previous chunk's last state: either way a motion is the
// same whatever asks for it and in whatever order; an undamped simple pendulum, whose method is
// the closed form, is evaluated from its start), or, where `at_frame` is set, a state given
// directly for each frame (a closed form).
struct motion {
    sim::model m;
    sim::state4 start{};
    std::function<sim::state4(long long frame)> at_frame;
};

class motion_states {
public:
    // `keep_back`: how many frames before the newest one asked for may still be asked for
    // (trail length plus how far rendering workers can lag); `threads` integrate a chunk's
    // motions in parallel.
    motion_states(std::vector<motion> motions, std::vector<double> times, sim::integrate_options opt, long long keep_back,
                  int threads, long long state_budget = 1LL << 17);
    ~motion_states();
    motion_states(const motion_states&) = delete;
    motion_states& operator=(const motion_states&) = delete;

    struct chunk {
        long long first = 0;         // its first frame
        std::size_t frames = 0;      // how many
        std::size_t dims = 4;        // doubles kept a state: 2 when no motion is a double pendulum
        std::vector<double> x;       // [(motion * frames + frame - first) * dims + j]: one block
        sim::state4 at(std::size_t motion, std::size_t k) const {
            const double* p = x.data() + (motion * frames + k) * dims;
            return dims == 2 ? sim::state4{p[0], p[1], 0.0, 0.0} : sim::state4{p[0], p[1], p[2], p[3]};
        }
        void put(std::size_t motion, std::size_t k, const sim::state4& s) {
            double* p = x.data() + (motion * frames + k) * dims;
            for (std::size_t j = 0; j < dims; ++j) p[j] = s[j];
        }
    };

    // Frames [first, last] of every motion; holds what it covers alive.
    class window {
    public:
        sim::state4 operator()(std::size_t motion, long long frame) const { return at(frame)(motion); }

        // Every motion's state at one frame, the chunk found once (a cloud reads 10 000).
        class frame_states {
        public:
            sim::state4 operator()(std::size_t motion) const { return c_->at(motion, k_); }

        private:
            friend class window;
            frame_states(const chunk* c, std::size_t k) : c_(c), k_(k) {}
            const chunk* c_;
            std::size_t k_;
        };
        frame_states at(long long frame) const {
            const auto i = std::size_t(frame / chunk_frames_ - first_chunk_);
            if (frame < 0 || i >= chunks_.size()) outside(frame);
            const chunk* c = chunks_[i].get();
            return {c, std::size_t(frame - c->first)};
        }

    private:
        friend class motion_states;
        [[noreturn]] void outside(long long frame) const;  // a frame the window was not asked for
        long long first_chunk_ = 0, chunk_frames_ = 1;
        std::vector<std::shared_ptr<const chunk>> chunks_;
    };

    // Thread-safe; waits for what is not computed yet and forgets what is too old. The chunks
    // are computed in order by a thread of their own, one chunk ahead of the newest frame asked
    // for, so that drawing rarely waits (the states do not depend on that timing).
    window get(long long first, long long last);
    // Every motion's start, as a window of frame 0 alone, at once: for what needs a frame's
    // layers but none of its states (the background that every frame shares). Not frame 0's
    // computed states, which may differ from the starts by rounding.
    window starts() const;

    std::size_t size() const { return motions_.size(); }
    // Frames computed at a time: about `state_budget` states (2^17: 2 MB of single-pendulum
    // states, 4 MB of double; the phase flow keeps about four such chunks), at least 8 frames. It depends only on
    // the number of motions, so the states are the same for any number of workers; a chaotic
    // motion is integrated in one piece unless it has thousands of companions.
    long long chunk_frames() const { return chunk_frames_; }
    double seconds() const;  // time spent computing states so far

private:
    std::shared_ptr<const chunk> compute(long long c);
    void prepare();
    void sample_closed_form(std::size_t i, long long first, std::span<sim::state4> piece);
    void produce();
    void in_parallel(std::size_t count, const std::function<void(std::size_t, std::size_t)>& range) const;

    std::vector<motion> motions_;
    std::size_t dims_ = 4;
    std::vector<double> times_;
    long long chunk_frames_;
    sim::integrate_options opt_;
    long long keep_back_;
    int threads_;
    mutable std::mutex m_;
    std::condition_variable wake_;       // a chunk is wanted, or one is ready, or stop
    std::map<long long, std::shared_ptr<const chunk>> chunks_;
    long long next_chunk_ = 0;           // the next chunk to compute
    long long wanted_ = 0;               // the last chunk to compute before waiting (the first at once)
    long long newest_ = 0;               // the newest frame asked for
    std::atomic<bool> stop_{false};      // the chunk being computed is abandoned
    std::exception_ptr failure_;         // what computing a chunk threw
    std::thread producer_;
    std::vector<sim::state4> last_;      // each motion's state at the last computed frame
    // The closed form of each undamped simple pendulum, built once from its start, and the
    // sampler of the run of equally spaced times being sampled, which carries on from chunk to
    // chunk (null for the others).
    struct closed_form {
        sim::simple_exact solution;
        std::optional<sim::simple_exact_samples> samples;
        std::size_t run = 0;  // the run `samples` steps through
        closed_form(const sim::model& m, const sim::state4& x0) : solution(m.g / m.l, x0[0], x0[1]) {}
        closed_form(const closed_form&) = delete;
        closed_form& operator=(const closed_form&) = delete;
    };
    std::vector<std::unique_ptr<closed_form>> exact_;
    // The frame times as the closed forms take them: a frame whose time repeats the frame
    // before's (a hold) is not sampled again but copied, and the distinct times fall into runs
    // of equal spacing (the segments of a slow-motion video), each stepped by a sampler of its
    // own spacing. `run_of_[k]` is frame k's run, or no_run where its time repeats.
    static constexpr std::size_t no_run = std::size_t(-1);
    std::vector<std::size_t> run_of_;
    std::vector<long double> run_step_;  // each run's spacing (0: a run of one time)
    // The integration of each motion that a dense-output method integrates, continued from chunk
    // to chunk (a fresh start at every chunk cost more than the steps: the phase flow's damped
    // cloud).
    std::vector<std::unique_ptr<sim::dense_motion>> runs_;
    double seconds_ = 0;
};

}  // namespace kyvadlo::sim
