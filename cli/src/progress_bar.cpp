#include "progress_bar.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

#include "console.hpp"

namespace rubicon::cli {

bool stderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

ProgressBar::ProgressBar(std::string what, bool enabled) : what_(std::move(what)), enabled_(enabled && stderrIsTerminal()) {}

ProgressBar::~ProgressBar() {
    if (drawn_) err("\n");
}

void ProgressBar::update(std::size_t done, std::size_t total, const std::string& note) {
    if (!enabled_) return;
    const std::lock_guard lock(mutex_);
    const auto now = std::chrono::steady_clock::now();
    if (done < total && drawn_ && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    constexpr std::size_t width = 30;
    const std::size_t filled = total == 0 ? width : std::min(width, done * width / total);
    err(fmt::format("\r[{}{}] {}/{} {}{}{}\x1b[K", std::string(filled, '#'), std::string(width - filled, '.'), done, total, what_,
                    note.empty() ? "" : "  ", note));
    drawn_ = true;
}

}  // namespace rubicon::cli
