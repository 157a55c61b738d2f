#pragma once
// Progress of long work on standard error (never on standard output, which may carry a result
// that must be byte-identical), unless the user asked for quiet:
// - on a terminal, a bar redrawn in place, with the time taken and an estimate of what is left:
//   "[#######.......................] 120/345 tasks  process time 31.2 h  0:42, about 2:01 left";
// - otherwise (a log, a pipe, CI), one line every few seconds (RUBICON_PROGRESS_SECONDS, default 5):
//   "progress: 120/345 tasks  process time 31.2 h  0:42 elapsed, about 2:01 left",
//   and a last line when the work is done, so that a log shows a long run is alive and how far it is.

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace rubicon::cli {

class ProgressBar {
public:
    ProgressBar(std::string what, bool enabled);
    ~ProgressBar();  // ends the bar's line, or prints the last line
    ProgressBar(const ProgressBar&) = delete;
    ProgressBar& operator=(const ProgressBar&) = delete;

    // Safe from several threads. A bar is redrawn at most ten times a second (and each second,
    // for its clock), a line printed at most once an interval.
    void update(std::size_t done, std::size_t total, const std::string& note = {});
    bool enabled() const { return style_ != Style::none; }

private:
    enum class Style { none, bar, lines };
    using Clock = std::chrono::steady_clock;
    std::string text(Clock::time_point now, bool line, bool withNote) const;  // with mutex_ held
    void draw(Clock::time_point now);                                         // with mutex_ held
    void tick();

    std::string what_;
    Style style_;
    Clock::duration interval_;
    Clock::time_point start_ = Clock::now();
    Clock::time_point last_{};
    std::size_t done_ = 0;
    std::size_t total_ = 0;
    bool known_ = false;  // whether update() was called: before it, there is nothing to show
    std::string note_;
    bool drawn_ = false;
    bool finished_ = false;  // the bar was drawn at its end
    bool stopping_ = false;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::thread ticker_;  // keeps the clock going when updates are far apart
};

// Whether standard error is a terminal.
bool stderrIsTerminal();

// "0:42", "12:05", "1:02:03": a duration of whole seconds for people.
std::string durationText(double seconds);

// The interval between progress lines when standard error is not a terminal: the value of
// RUBICON_PROGRESS_SECONDS (0.1 to 3600; another value is reported and the default used), or 5 s.
std::chrono::milliseconds progressLineInterval();

}  // namespace rubicon::cli
