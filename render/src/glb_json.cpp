#include "glb_json.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <stdexcept>

namespace rubicon::render {

namespace {

constexpr std::uint32_t kMagic = 0x46546C67;      // "glTF"
constexpr std::uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
constexpr std::size_t kHeaderBytes = 12, kChunkHeaderBytes = 8;

// GLB is little-endian, whatever the machine.
std::uint32_t readWord(std::string_view bytes, std::size_t at) {
    std::uint32_t value = 0;
    for (std::size_t i = 0; i < 4; ++i) value |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + i])) << (8 * i);
    return value;
}

void writeWord(std::string& bytes, std::size_t at, std::uint32_t value) {
    for (std::size_t i = 0; i < 4; ++i) bytes[at + i] = static_cast<char>((value >> (8 * i)) & 0xFFu);
}

}  // namespace

std::string editGlbJson(std::string_view glb, const std::function<void(nlohmann::ordered_json&)>& edit) {
    if (glb.size() < kHeaderBytes + kChunkHeaderBytes || readWord(glb, 0) != kMagic || readWord(glb, 4) != 2 || readWord(glb, 8) != glb.size())
        throw std::runtime_error("not a glTF 2.0 binary (its header)");
    const std::size_t jsonBytes = readWord(glb, kHeaderBytes);
    if (readWord(glb, kHeaderBytes + 4) != kJsonChunk || jsonBytes > glb.size() - kHeaderBytes - kChunkHeaderBytes)
        throw std::runtime_error("not a glTF 2.0 binary (its first chunk is not its JSON)");
    const std::size_t jsonStart = kHeaderBytes + kChunkHeaderBytes;
    std::string_view text = glb.substr(jsonStart, jsonBytes);
    while (!text.empty() && (text.back() == ' ' || text.back() == '\0')) text.remove_suffix(1);  // its padding
    nlohmann::ordered_json document;
    try {
        document = nlohmann::ordered_json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error(fmt::format("the glTF's JSON cannot be read: {}", e.what()));
    }
    edit(document);
    std::string json = document.dump();
    json.append((4 - json.size() % 4) % 4, ' ');
    const std::string_view rest = glb.substr(jsonStart + jsonBytes);  // the binary chunk, header and all
    std::string out(jsonStart, '\0');
    writeWord(out, 0, kMagic);
    writeWord(out, 4, 2);
    writeWord(out, 8, static_cast<std::uint32_t>(jsonStart + json.size() + rest.size()));
    writeWord(out, kHeaderBytes, static_cast<std::uint32_t>(json.size()));
    writeWord(out, kHeaderBytes + 4, kJsonChunk);
    out += json;
    out += rest;
    return out;
}

}  // namespace rubicon::render
