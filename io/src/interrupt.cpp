#include "rubicon/io/interrupt.hpp"

#include <fmt/format.h>

#include <atomic>
#include <csignal>
#include <cstring>

namespace rubicon::io {

namespace {

std::atomic<int> received{0};

extern "C" void onSignal(int signal) {
    int expected = 0;
    if (!received.compare_exchange_strong(expected, signal)) {
        // A second signal: the user wants out now, cleaned up or not.
        std::signal(signal, SIG_DFL);
        std::raise(signal);
    }
}

}  // namespace

Interrupted::Interrupted(int s)
    : std::runtime_error(fmt::format("interrupted by {}",
                                     s == SIGINT        ? "SIGINT"
                                         : s == SIGTERM ? "SIGTERM"
                                                        : "a signal")),
      signal(s) {}

void installInterruptHandlers() {
    struct sigaction action;
    std::memset(&action, 0, sizeof action);
    action.sa_handler = onSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = 0;  // no SA_RESTART: a blocking read or wait returns, and the loop checks
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
    std::signal(SIGPIPE, SIG_IGN);
}

int interruption() { return received.load(std::memory_order_relaxed); }

void checkInterrupted() {
    if (const int s = interruption(); s != 0) throw Interrupted(s);
}

void clearInterruption() { received.store(0); }

}  // namespace rubicon::io
