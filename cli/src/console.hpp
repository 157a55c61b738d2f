#pragma once
// Printing that never fails the program: standard output or error may be a closed pipe, a full
// disk (2>/dev/full) or gone. A write that fails is remembered, not thrown: errors that cannot be
// printed still give their exit status, and output that cannot be written makes the command
// exit 2 (main checks outputFailed()).

#include <fmt/format.h>

#include <string_view>

namespace rubicon::cli {

void out(std::string_view text);
void err(std::string_view text);

template <class... Args>
void say(fmt::format_string<Args...> format, Args&&... args) {
    out(fmt::format(format, std::forward<Args>(args)...));
}
template <class... Args>
void complain(fmt::format_string<Args...> format, Args&&... args) {
    err(fmt::format(format, std::forward<Args>(args)...));
}

// A progress bar's line on standard error (a terminal), left open to be redrawn ("\r..."). What
// is printed next with out() or err() starts on a new line, so that it never shares the bar's.
void drawBar(std::string_view text);
// Ends the bar's line if it is still open.
void endBar();

// Whether a write to standard output failed (it is flushed first).
bool outputFailed();
// Throws io::OutputError if standard output could not take what was written to it: a command
// whose printed result is lost writes none of its files either.
void requireOutputDelivered();

}  // namespace rubicon::cli
