#include "rubicon/io/hash.hpp"

#include <fmt/format.h>
#include <xxhash.h>

#include <cstdio>
#include <stdexcept>

namespace rubicon::io {

struct Hasher::State {
    XXH3_state_t* xxh = XXH3_createState();
    ~State() { XXH3_freeState(xxh); }
};

std::string Digest::hex() const {
    std::string out;
    out.reserve(32);
    for (std::uint8_t b : bytes) out += fmt::format("{:02x}", b);
    return out;
}

bool parseDigest(std::string_view text, Digest& out) {
    if (text.size() != 32) return false;
    auto nibble = [](char c) -> int {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        return -1;
    };
    for (std::size_t i = 0; i < 16; ++i) {
        const int hi = nibble(text[2 * i]), lo = nibble(text[2 * i + 1]);
        if (hi < 0 || lo < 0) return false;
        out.bytes[i] = static_cast<std::uint8_t>(hi * 16 + lo);
    }
    return true;
}

Hasher::Hasher() : state_(std::make_unique<State>()) {
    if (!state_->xxh || XXH3_128bits_reset(state_->xxh) != XXH_OK) throw std::runtime_error("xxhash: cannot start a hash");
}
Hasher::~Hasher() = default;

void Hasher::update(std::string_view bytes) { XXH3_128bits_update(state_->xxh, bytes.data(), bytes.size()); }

void Hasher::part(std::string_view label, std::string_view bytes) {
    update(fmt::format("{}:{}:", label, bytes.size()));
    update(bytes);
}

Digest Hasher::digest() const {
    XXH128_canonical_t canonical;
    XXH128_canonicalFromHash(&canonical, XXH3_128bits_digest(state_->xxh));
    Digest d;
    for (std::size_t i = 0; i < 16; ++i) d.bytes[i] = canonical.digest[i];
    return d;
}

Digest hashBytes(std::string_view bytes) {
    Hasher h;
    h.update(bytes);
    return h.digest();
}

Digest hashFile(const std::filesystem::path& path) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) throw std::runtime_error(fmt::format("cannot read '{}'", path.string()));
    Hasher h;
    char buffer[1 << 16];
    for (;;) {
        const std::size_t got = std::fread(buffer, 1, sizeof buffer, f);
        if (got > 0) h.update(std::string_view(buffer, got));
        if (got < sizeof buffer) break;
    }
    const bool failed = std::ferror(f) != 0;
    std::fclose(f);
    if (failed) throw std::runtime_error(fmt::format("cannot read '{}'", path.string()));
    return h.digest();
}

}  // namespace rubicon::io
