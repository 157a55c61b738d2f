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

// Whether a write to standard output failed (it is flushed first).
bool outputFailed();
// Throws io::OutputError if standard output could not take what was written to it: a command
// whose printed result is lost writes none of its files either.
void requireOutputDelivered();

}  // namespace rubicon::cli
