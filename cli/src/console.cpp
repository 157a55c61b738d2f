#include "console.hpp"

#include <cstdio>

#include "rubicon/io/output.hpp"

namespace rubicon::cli {

namespace {
bool stdoutFailed = false;
}

void out(std::string_view text) {
    if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size()) stdoutFailed = true;
}

void err(std::string_view text) {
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
