#include "core/interrupt.hpp"

#include <atomic>
#include <csignal>

#include <pthread.h>
#include <signal.h>
#include <time.h>

namespace kyvadlo {

namespace {
std::atomic<bool> flag{false};
std::atomic<long long> first_ns{0};  // when the first signal came; 0: none yet

long long now_ns() {
    timespec ts{};
    ::clock_gettime(CLOCK_MONOTONIC, &ts);  // async-signal-safe
    return ts.tv_sec * 1'000'000'000LL + ts.tv_nsec;
}

extern "C" void on_signal(int sig) {
    // The first signal claims first_ns in one step: two signals handled at once on two threads
    // (`timeout` sends one to the command and one to its process group) must not both take
    // themselves for the second.
    const long long now = now_ns();
    long long first = 0;
    if (first_ns.compare_exchange_strong(first, now)) {
        flag.store(true);
        return;
    }
    // A second signal: the default action, now. Not within half a second of the first: that
    // is one request sent twice, which would otherwise kill the process before it removed its
    // temporary files.
    if (now - first < 500'000'000LL) return;
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}
// SIG_BLOCK or SIG_UNBLOCK of SIGINT and SIGTERM together.
void mask_interrupts(int how) {
    sigset_t both;
    sigemptyset(&both);
    sigaddset(&both, SIGINT);
    sigaddset(&both, SIGTERM);
    ::pthread_sigmask(how, &both, nullptr);
}
}  // namespace

void install_interrupt_handlers() {
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    // A file-size limit (ulimit -f) then makes write() fail with EFBIG, reported like a full
    // disk with the temporary file removed, instead of killing the process mid-write.
    std::signal(SIGXFSZ, SIG_IGN);
    // The front executable blocks both before it hands over (block_interrupts_for_exec), so a
    // signal sent while this process loaded its libraries waits, and arrives here, now.
    mask_interrupts(SIG_UNBLOCK);
}

void block_interrupts_for_exec() {
    mask_interrupts(SIG_BLOCK);
}

void unblock_interrupts() {
    mask_interrupts(SIG_UNBLOCK);
}

bool interrupt_requested() { return flag.load(std::memory_order_relaxed); }

}  // namespace kyvadlo
