#include "console.hpp"

#include <atomic>
#include <cstdio>

#include "rubicon/io/output.hpp"

namespace rubicon::cli {

namespace {
bool stdoutFailed = false;
std::atomic<bool> barLineOpen{false};
}  // namespace

void drawBar(std::string_view text) {
    std::fwrite(text.data(), 1, text.size(), stderr);
    std::fflush(stderr);
    barLineOpen = true;
}

void endBar() {
    if (barLineOpen.exchange(false)) std::fwrite("\n", 1, 1, stderr);
}

void out(std::string_view text) {
    endBar();
    if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size()) stdoutFailed = true;
}

void err(std::string_view text) {
    endBar();
    std::fwrite(text.data(), 1, text.size(), stderr);
    std::fflush(stderr);
}

bool outputFailed() {
    if (std::fflush(stdout) != 0 || std::ferror(stdout)) stdoutFailed = true;
    return stdoutFailed;
}

void requireOutputDelivered() {
    if (outputFailed()) throw io::OutputError("cannot write to standard output");
}

}  // namespace rubicon::cli
