#include "progress_bar.hpp"

#include <fmt/format.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "console.hpp"
#include "rubicon/engine/diagnostics.hpp"

namespace rubicon::cli {

bool stderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

std::string durationText(double seconds) {
    const auto whole = static_cast<long long>(std::llround(std::max(0.0, seconds)));
    const long long h = whole / 3600, m = whole / 60 % 60, s = whole % 60;
    if (h > 0) return fmt::format("{}:{:02}:{:02}", h, m, s);
    return fmt::format("{}:{:02}", m, s);
}

std::chrono::milliseconds progressLineInterval() {
    constexpr std::chrono::milliseconds fallback(5000);
    const char* set = std::getenv("RUBICON_PROGRESS_SECONDS");
    if (set == nullptr || *set == '\0') return fallback;
    char* end = nullptr;
    const double seconds = std::strtod(set, &end);
    if (end == set || *end != '\0' || !(seconds >= 0.1 && seconds <= 3600.0)) {
        complain("rubicon: RUBICON_PROGRESS_SECONDS is '{}', not a number of seconds from 0.1 to 3600; a progress line every {} s instead\n",
                 printable(set), fallback.count() / 1000);
        return fallback;
    }
    return std::chrono::milliseconds(std::llround(seconds * 1000.0));
}

ProgressBar::ProgressBar(std::string what, bool enabled) : what_(std::move(what)) {
    style_ = !enabled ? Style::none : stderrIsTerminal() ? Style::bar : Style::lines;
    if (style_ == Style::none) return;
    interval_ = style_ == Style::bar ? Clock::duration(std::chrono::seconds(1)) : Clock::duration(progressLineInterval());
    last_ = start_;
    ticker_ = std::thread([this] { tick(); });
}

ProgressBar::~ProgressBar() {
    if (style_ == Style::none) return;
    {
        const std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    ticker_.join();
    const std::lock_guard lock(mutex_);
    // A bar's line is ended before anything else is printed (on standard error or output: on a
    // terminal they share the screen). A log gets a last line only if it had others, and only
    // when the work was done (an error says what stopped it).
    if (style_ == Style::bar) endBar();
    if (style_ == Style::lines && drawn_ && known_ && done_ >= total_)
        err(fmt::format("progress: {}/{} {}{}{}  done in {}\n", done_, total_, what_, note_.empty() ? "" : "  ", note_,
                        durationText(std::chrono::duration<double>(Clock::now() - start_).count())));
}

std::string ProgressBar::text(Clock::time_point now, bool line, bool withNote) const {
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    std::string clock = durationText(elapsed);
    if (line) clock += " elapsed";
    if (done_ > 0 && done_ < total_)
        clock += fmt::format(", about {} left", durationText(elapsed * static_cast<double>(total_ - done_) / static_cast<double>(done_)));
    const bool note = withNote && !note_.empty();
    return fmt::format("{}/{} {}{}{}  {}", done_, total_, what_, note ? "  " : "", note ? note_ : "", clock);
}

void ProgressBar::draw(Clock::time_point now) {
    last_ = now;
    drawn_ = true;
    if (style_ == Style::lines) {
        err("progress: " + text(now, true, true) + "\n");
        return;
    }
    constexpr std::size_t width = 30;
    const std::size_t filled = total_ == 0 ? width : std::min(width, done_ * width / total_);
    const std::string graphic = fmt::format("[{}{}] ", std::string(filled, '#'), std::string(width - filled, '.'));
    // A line as wide as the terminal wraps, and "\r" would redraw only its last row: on a narrow
    // one the bar's graphic goes first, then the note, then what does not fit.
    std::string bar = graphic + text(now, false, true);
    winsize size{};
    if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 1) {
        const std::size_t columns = size.ws_col - 1u;
        if (bar.size() > columns) bar = text(now, false, true);
        if (bar.size() > columns) bar = text(now, false, false);
        if (bar.size() > columns) bar.resize(columns);
    }
    drawBar("\r" + bar + "\x1b[K");
    // Done: the line is ended at once, so that nothing printed after the work shares it.
    if (done_ >= total_) endBar();
}

void ProgressBar::update(std::size_t done, std::size_t total, const std::string& note) {
    if (style_ == Style::none) return;
    const std::lock_guard lock(mutex_);
    done_ = done;
    total_ = total;
    note_ = note;
    known_ = true;
    if (style_ == Style::lines) return;  // the ticker prints lines, at their interval
    const auto now = Clock::now();
    if (done >= total && finished_) return;  // drawn whole, and its line ended
    if (done < total && drawn_ && now - last_ < std::chrono::milliseconds(100)) return;
    finished_ = done >= total;
    draw(now);
}

void ProgressBar::tick() {
    std::unique_lock lock(mutex_);
    while (!stopping_) {
        const auto due = last_ + interval_;
        if (wake_.wait_until(lock, due, [this] { return stopping_; })) break;
        const auto now = Clock::now();
        if (now < last_ + interval_) continue;
        if (known_ && done_ < total_) draw(now);
        else last_ = now;
    }
}

}  // namespace rubicon::cli
