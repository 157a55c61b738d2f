#pragma once
// SIGINT and SIGTERM stop rubicon cleanly: the handlers only record the signal, and long work
// (the simulation's event loop, each video frame, each replay frame read) checks for it and
// throws Interrupted, so that every staged output is removed on the way out and the previous
// outputs stay as they were. A second signal while cleaning up stops the process at once.

#include <stdexcept>

namespace rubicon::io {

// Installs the handlers (once, at the start of main); also ignores SIGPIPE, so that writing to a
// closed pipe is an error the writer sees, not a death that leaves staging behind.
void installInterruptHandlers();

// The signal received since the handlers were installed, or 0.
int interruption();

struct Interrupted : std::runtime_error {
    explicit Interrupted(int signal);
    int signal;
};

// Throws Interrupted if a signal has arrived.
void checkInterrupted();

// For tests: forget a recorded signal.
void clearInterruption();

}  // namespace rubicon::io
