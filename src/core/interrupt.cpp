#include "core/interrupt.hpp"

#include <atomic>
#include <csignal>

#include <time.h>

namespace kyvadlo {

namespace {
std::atomic<bool> flag{false};
std::atomic<long long> first_ns{0};

long long now_ns() {
    timespec ts{};
    ::clock_gettime(CLOCK_MONOTONIC, &ts);  // async-signal-safe
    return ts.tv_sec * 1'000'000'000LL + ts.tv_nsec;
}

extern "C" void on_signal(int sig) {
    if (!flag.exchange(true)) {
        first_ns.store(now_ns());
        return;
    }
    // A second signal: the default action, now. Not within half a second of the first: that
    // is one request sent twice (`timeout` signals the command and then its process group),
    // which would otherwise kill the process before it removed its temporary files.
    if (now_ns() - first_ns.load() < 500'000'000LL) return;
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}
}  // namespace

void install_interrupt_handlers() {
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    // A file-size limit (ulimit -f) then makes write() fail with EFBIG, reported like a full
    // disk with the temporary file removed, instead of killing the process mid-write.
    std::signal(SIGXFSZ, SIG_IGN);
}

bool interrupt_requested() { return flag.load(std::memory_order_relaxed); }

}  // namespace kyvadlo
