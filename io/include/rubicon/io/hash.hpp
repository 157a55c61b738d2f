#pragma once
// Content hashes: XXH3, 128 bits (Debian's libxxhash). They name a run (its run id) and check that
// the files of a run folder are the ones its manifest lists. Not a cryptographic hash: they tell
// runs apart and find a file that was changed or swapped, not a forgery.

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace rubicon::io {

struct Digest {
    std::array<std::uint8_t, 16> bytes{};
    std::string hex() const;  // 32 lowercase hex digits
    friend bool operator==(const Digest&, const Digest&) = default;
};

// Parses 32 hex digits; false if `text` is not that.
bool parseDigest(std::string_view text, Digest& out);

class Hasher {
public:
    Hasher();
    ~Hasher();
    Hasher(const Hasher&) = delete;
    Hasher& operator=(const Hasher&) = delete;
    void update(std::string_view bytes);
    // A labelled part, so that ("ab","c") and ("a","bc") hash differently.
    void part(std::string_view label, std::string_view bytes);
    Digest digest() const;

private:
    struct State;
    std::unique_ptr<State> state_;
};

Digest hashBytes(std::string_view bytes);
// The hash of a file's bytes, read in pieces; throws std::runtime_error when it cannot be read.
Digest hashFile(const std::filesystem::path& path);

}  // namespace rubicon::io
