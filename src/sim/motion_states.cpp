#include "sim/motion_states.hpp"

#include <algorithm>
#include <cmath>
#include <chrono>
#include <exception>
#include <numbers>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

namespace kyvadlo::sim {

motion_states::motion_states(std::vector<motion> motions, std::vector<double> times, sim::integrate_options opt,
                             long long keep_back, int threads, long long state_budget)
    : motions_(std::move(motions)),
      times_(std::move(times)),
      chunk_frames_(std::max<long long>(8, state_budget / std::max<long long>(1, static_cast<long long>(motions_.size())))),
      opt_(opt), keep_back_(keep_back), threads_(std::max(1, threads)) {
    dims_ = std::any_of(motions_.begin(), motions_.end(), [](const motion& mo) { return mo.m.is_double(); }) ? 4 : 2;
    for (const auto& mo : motions_) last_.push_back(mo.start);
    producer_ = std::thread([this] { produce(); });
}

// Each motion's closed form or continued integration, by the producer before its first chunk
// (a cloud's 10 000 are a tenth of a second's work: shared among the threads, while the caller
// goes on with what does not need them).
void motion_states::prepare() {
    // The distinct times in runs of equal spacing (to 1e-12 relative, as simple_exact::fill
    // takes them: the times' own rounding is far below that); a video at one speed is one run.
    std::vector<std::size_t> fresh;  // the frames whose time is new
    for (std::size_t k = 0; k < times_.size(); ++k)
        if (k == 0 || times_[k] != times_[k - 1]) fresh.push_back(k);
    run_of_.assign(times_.size(), no_run);
    for (std::size_t s = 0; s < fresh.size();) {
        const double t0 = times_[fresh[s]];
        const long double h = s + 1 < fresh.size() ? static_cast<long double>(times_[fresh[s + 1]]) - t0 : 0.0L;
        std::size_t j = s + 1;
        while (j < fresh.size() && std::fabs(times_[fresh[j]] - t0 - double(h) * double(j - s)) <= 1e-12 * (1.0 + std::fabs(times_[fresh[j]])))
            ++j;
        for (std::size_t i = s; i < j; ++i) run_of_[fresh[i]] = run_step_.size();
        run_step_.push_back(h);
        s = j;
    }
    const std::size_t count = motions_.size();
    exact_.resize(count);
    runs_.resize(count);
    in_parallel(count, [&](std::size_t i0, std::size_t i1) {
        for (std::size_t i = i0; i < i1 && !stop_.load(std::memory_order_relaxed); ++i) {
            const motion& mo = motions_[i];
            const sim::method how = sim::resolved_method(mo.m, opt_.how, opt_.tol);
            if (!mo.at_frame && mo.m.kind == sim::model_kind::simple && how == sim::method::exact)
                exact_[i] = std::make_unique<closed_form>(mo.m, mo.start);
            if (!mo.at_frame && sim::has_dense_output(how))
                runs_[i] = std::make_unique<sim::dense_motion>(mo.m, sim::initial_state{mo.start[0], mo.start[1], mo.start[2], mo.start[3]}, opt_);
        }
    });
}

// f(i0, i1) over [0, count) in one range a thread, where there are enough motions (64) to be
// worth sharing: the calling thread takes the first range itself, new threads the others; the
// first failure is rethrown once all have finished.
void motion_states::in_parallel(std::size_t count, const std::function<void(std::size_t, std::size_t)>& range) const {
    const int threads = count >= 64 ? threads_ : 1;
    if (threads == 1) return range(0, count);
    std::vector<std::exception_ptr> failures(static_cast<std::size_t>(threads));
    auto part = [&](int w) {
        try {
            range(count * std::size_t(w) / std::size_t(threads), count * std::size_t(w + 1) / std::size_t(threads));
        } catch (...) {
            failures[std::size_t(w)] = std::current_exception();
        }
    };
    std::vector<std::thread> pool;
    for (int w = 1; w < threads; ++w) pool.emplace_back(part, w);
    part(0);
    for (auto& t : pool) t.join();
    for (const auto& e : failures)
        if (e) std::rethrow_exception(e);
}

motion_states::~motion_states() {
    {
        std::lock_guard lock(m_);
        stop_ = true;
    }
    wake_.notify_all();
    producer_.join();
}

// Chunks in order, each as soon as it is wanted; `last_` and the samplers are this thread's alone.
void motion_states::produce() {
    const auto t_prepare = std::chrono::steady_clock::now();
    try {
        prepare();
    } catch (...) {
        std::lock_guard lock(m_);
        failure_ = std::current_exception();
        wake_.notify_all();
        return;
    }
    {
        std::lock_guard lock(m_);
        seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t_prepare).count();
    }
    const long long total = (static_cast<long long>(times_.size()) + chunk_frames_ - 1) / chunk_frames_;
    for (long long c = 0; c < total; ++c) {
        {
            std::unique_lock lock(m_);
            wake_.wait(lock, [&] { return stop_ || c <= wanted_; });
            if (stop_) return;
        }
        const auto t0 = std::chrono::steady_clock::now();
        std::shared_ptr<const chunk> out;
        try {
            out = compute(c);
        } catch (...) {
            std::lock_guard lock(m_);
            failure_ = std::current_exception();
            wake_.notify_all();
            return;
        }
        if (stop_) return;  // abandoned part way
        {
            std::lock_guard lock(m_);
            chunks_[c] = std::move(out);
            next_chunk_ = c + 1;
            seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        }
        wake_.notify_all();
    }
}

double motion_states::seconds() const {
    std::lock_guard lock(m_);
    return seconds_;
}

// Motion i's closed form at the frames from `first` on, as many as `piece` holds: each run of
// distinct times stepped by its own sampler, a repeated time copied from the frame before.
void motion_states::sample_closed_form(std::size_t i, long long first, std::span<sim::state4> piece) {
    closed_form& cf = *exact_[i];
    const motion& mo = motions_[i];
    const std::size_t k0 = std::size_t(first), n = piece.size();
    for (std::size_t k = 0; k < n;) {
        const std::size_t run = run_of_[k0 + k];
        if (run == no_run) {
            piece[k] = k == 0 ? last_[i] : piece[k - 1];
            ++k;
            continue;
        }
        std::size_t end = k + 1;  // the frames of this run in a row
        while (end < n && run_of_[k0 + end] == run) ++end;
        if (!cf.samples || cf.run != run) {
            // The harmonics needn't be more accurate than the integrations: those left out add
            // up to a hundredth of their tolerance at most (half the harmonics of the phase
            // flow's cloud, 10 000 samplers).
            cf.samples.emplace(cf.solution, run_step_[run], 0.01 * opt_.tol);
            cf.run = run;
        }
        sim::sample_exact(mo.m, *cf.samples, std::span(times_).subspan(k0 + k, end - k), piece.subspan(k, end - k));
        k = end;
    }
}

std::shared_ptr<const motion_states::chunk> motion_states::compute(long long c) {
    const long long n = static_cast<long long>(times_.size());
    auto out = std::make_shared<chunk>();
    out->first = c * chunk_frames_;
    const long long end = std::min(n, out->first + chunk_frames_);
    // The chunk's times from the previous chunk's last frame.
    const double t_prev = c == 0 ? 0.0 : times_[std::size_t(out->first - 1)];
    std::vector<double> local;
    for (long long k = out->first; k < end; ++k) local.push_back(times_[std::size_t(k)] - t_prev);
    out->frames = std::size_t(end - out->first);
    out->dims = dims_;
    out->x.resize(motions_.size() * out->frames * dims_);
    const auto chunk_times = std::span(times_).subspan(std::size_t(out->first), out->frames);
    auto run = [&](std::size_t i0, std::size_t i1) {
        std::vector<sim::state4> piece(out->frames);
        for (std::size_t i = i0; i < i1 && !stop_.load(std::memory_order_relaxed); ++i) {
            const motion& mo = motions_[i];
            if (runs_[i]) {
                runs_[i]->sample(chunk_times, piece);
            } else if (exact_[i]) {
                sample_closed_form(i, out->first, piece);
            } else if (mo.at_frame) {
                for (long long k = out->first; k < end; ++k) piece[std::size_t(k - out->first)] = mo.at_frame(k);
            } else {
                // The chunk's clock starts at t_prev: a driven model's drive goes on from its phase there.
                sim::model m = mo.m;
                if (m.is_driven()) m.drive_phase = std::remainder(m.drive_phase + m.omega_drive * t_prev, 2.0 * std::numbers::pi);
                const auto tr = sim::simulate(m, {last_[i][0], last_[i][1], last_[i][2], last_[i][3]}, local, opt_);
                std::copy(tr.x.begin(), tr.x.end(), piece.begin());
            }
            for (std::size_t k = 0; k < out->frames; ++k) out->put(i, k, piece[k]);
        }
    };
    const std::size_t count = motions_.size();
    in_parallel(count, run);
    if (stop_) return out;  // incomplete: thrown away
    for (std::size_t i = 0; i < count; ++i) last_[i] = out->at(i, out->frames - 1);
    return out;
}

motion_states::window motion_states::starts() const {
    auto c = std::make_shared<chunk>();
    c->frames = 1;
    c->dims = dims_;
    c->x.resize(motions_.size() * dims_);
    for (std::size_t i = 0; i < motions_.size(); ++i) c->put(i, 0, motions_[i].start);
    window w;
    w.chunk_frames_ = chunk_frames_;
    w.chunks_.push_back(std::move(c));
    return w;
}

void motion_states::window::outside(long long frame) const {
    throw std::logic_error(fmt::format("motion_states: frame {} is outside the window of chunks {}..{}", frame, first_chunk_,
                                       first_chunk_ + static_cast<long long>(chunks_.size()) - 1));
}

motion_states::window motion_states::get(long long first, long long last) {
    const long long n = static_cast<long long>(times_.size());
    if (first < 0 || last < first || last >= n) throw std::logic_error(fmt::format("motion_states: frames {}..{} of {}", first, last, n));
    std::unique_lock lock(m_);
    const long long c0 = first / chunk_frames_, c1 = last / chunk_frames_;
    newest_ = std::max(newest_, last);
    if (wanted_ < c1 + 1) {
        wanted_ = c1 + 1;  // and one ahead
        wake_.notify_all();
    }
    wake_.wait(lock, [&] { return next_chunk_ > c1 || failure_; });
    if (next_chunk_ <= c1) std::rethrow_exception(failure_);
    window w;
    w.first_chunk_ = c0;
    w.chunk_frames_ = chunk_frames_;
    for (long long c = c0; c <= c1; ++c) {
        const auto it = chunks_.find(c);
        if (it == chunks_.end())
            throw std::logic_error(fmt::format("motion_states: frame {} was forgotten (keep_back {} too short)", c * chunk_frames_, keep_back_));
        w.chunks_.push_back(it->second);
    }
    // Forget chunks that end before any frame that can still be asked for (a chunk to spare).
    const long long oldest = newest_ - chunk_frames_ - keep_back_;
    while (!chunks_.empty() && (chunks_.begin()->first + 1) * chunk_frames_ - 1 < oldest) chunks_.erase(chunks_.begin());
    return w;
}

}  // namespace kyvadlo::sim
