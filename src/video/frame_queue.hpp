// An ordered, bounded hand-over of frames from rendering workers to the encoder: workers may
// run ahead of the encoder by at most `capacity` frames, so memory does not grow with the
// video's length, and the encoder takes frames strictly in order.
#pragma once

#include "video/reused_frame.hpp"

#include <condition_variable>
#include <map>
#include <mutex>
#include <vector>

namespace kyvadlo::video {

class frame_queue {
public:
    explicit frame_queue(long long capacity) : capacity_(capacity) {}

    // Blocks while `index` is `capacity` or more frames ahead of the next one to be encoded.
    // Returns false when the queue was cancelled.
    bool push(long long index, reused_frame&& f) {
        std::unique_lock lock(m_);
        room_.wait(lock, [&] { return cancelled_ || index < next_ + capacity_; });
        if (cancelled_) return false;
        ready_.emplace(index, std::move(f));
        if (index == next_) have_next_.notify_one();
        return true;
    }

    // Blocks until the next frame in order is there; false when cancelled.
    bool pop(reused_frame& out) {
        std::unique_lock lock(m_);
        have_next_.wait(lock, [&] { return cancelled_ || ready_.count(next_) > 0; });
        if (cancelled_) return false;
        auto it = ready_.find(next_);
        out = std::move(it->second);
        ready_.erase(it);
        ++next_;
        room_.notify_all();
        return true;
    }

    // Workers added as the render goes may run as far ahead.
    void set_capacity(long long capacity) {
        std::lock_guard lock(m_);
        capacity_ = capacity;
        room_.notify_all();
    }

    // A frame whose buffers the encoder is done with (so workers reuse memory that is already
    // mapped instead of faulting in fresh pages every frame), or an empty one.
    reused_frame spare() {
        std::lock_guard lock(m_);
        if (spares_.empty()) return {};
        reused_frame f = std::move(spares_.back());
        spares_.pop_back();
        return f;
    }
    void recycle(reused_frame&& f) {
        std::lock_guard lock(m_);
        spares_.push_back(std::move(f));
    }

    void cancel() {
        std::lock_guard lock(m_);
        cancelled_ = true;
        room_.notify_all();
        have_next_.notify_all();
    }

private:
    std::mutex m_;
    std::condition_variable room_, have_next_;
    std::map<long long, reused_frame> ready_;
    std::vector<reused_frame> spares_;
    long long next_ = 0;
    long long capacity_;
    bool cancelled_ = false;
};

}  // namespace kyvadlo::video
