#include "core/interrupt.hpp"

#include <atomic>
#include <csignal>

namespace kyvadlo {

namespace {
std::atomic<bool> flag{false};

extern "C" void on_signal(int sig) {
    if (flag.exchange(true)) {  // the second signal: the default action, now
        std::signal(sig, SIG_DFL);
        std::raise(sig);
    }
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
