// The overlay's text, rasterised by FreeType and blended into the picture.
#include "text_overlay.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <unordered_map>

#include "rubicon/render/render_error.hpp"

namespace rubicon::render {

namespace {

struct Glyph {
    int left = 0, top = 0;  // from the pen position on the baseline to the bitmap's top-left
    int width = 0, rows = 0;
    int advance = 0;
    std::vector<std::uint8_t> coverage;  // width * rows, 0..255
};

// The next code point of UTF-8 text; a malformed byte reads as U+FFFD and is stepped over.
char32_t nextCodePoint(const std::string& text, std::size_t& at) {
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
    const unsigned char lead = byte(at);
    std::size_t length = 1;
    char32_t code = lead;
    if ((lead & 0xE0) == 0xC0) {
        length = 2;
        code = lead & 0x1Fu;
    } else if ((lead & 0xF0) == 0xE0) {
        length = 3;
        code = lead & 0x0Fu;
    } else if ((lead & 0xF8) == 0xF0) {
        length = 4;
        code = lead & 0x07u;
    } else if (lead >= 0x80) {
        ++at;
        return U'\uFFFD';
    }
    if (at + length > text.size()) {
        ++at;
        return U'\uFFFD';
    }
    for (std::size_t i = 1; i < length; ++i) {
        if ((byte(at + i) & 0xC0) != 0x80) {
            ++at;
            return U'\uFFFD';
        }
        code = (code << 6) | (byte(at + i) & 0x3Fu);
    }
    at += length;
    return code;
}

// Mixes `colour` over `pixel` by weight/255, rounding to the nearest: integers keep it exact.
void blend(std::uint8_t* pixel, const std::uint8_t (&colour)[3], unsigned weight) {
    for (int c = 0; c < 3; ++c) pixel[c] = static_cast<std::uint8_t>((pixel[c] * (255u - weight) + colour[c] * weight + 127u) / 255u);
}

constexpr std::uint8_t dark[3] = {14, 18, 26}, white[3] = {255, 255, 255};

}  // namespace

struct TextOverlay::Impl {
    FT_Library library = nullptr;
    FT_Face face = nullptr;
    int pixelSize = 0;
    std::unordered_map<char32_t, Glyph> glyphs;

    ~Impl() {
        if (face != nullptr) FT_Done_Face(face);
        if (library != nullptr) FT_Done_FreeType(library);
    }

    const Glyph& glyph(char32_t code) {
        if (auto found = glyphs.find(code); found != glyphs.end()) return found->second;
        Glyph g;
        if (FT_Load_Char(face, code, FT_LOAD_RENDER) == 0) {
            const FT_GlyphSlot slot = face->glyph;
            const FT_Bitmap& bitmap = slot->bitmap;
            g.left = slot->bitmap_left;
            g.top = slot->bitmap_top;
            g.width = static_cast<int>(bitmap.width);
            g.rows = static_cast<int>(bitmap.rows);
            g.advance = static_cast<int>(slot->advance.x >> 6);
            g.coverage.resize(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.rows));
            for (int y = 0; y < g.rows; ++y)
                for (int x = 0; x < g.width; ++x) g.coverage[static_cast<std::size_t>(y * g.width + x)] = bitmap.buffer[y * bitmap.pitch + x];
        }
        return glyphs.emplace(code, std::move(g)).first->second;
    }

    int width(const std::string& line) {
        int pixels = 0;
        for (std::size_t at = 0; at < line.size();) pixels += glyph(nextCodePoint(line, at)).advance;
        return pixels;
    }

    // One line in white with its top at `top`, cut off at `right` and `bottom`.
    void write(const std::string& line, int left, int top, int right, int bottom, Image& image) {
        const int baseline = top + static_cast<int>(face->size->metrics.ascender >> 6);
        int pen = left;
        for (std::size_t at = 0; at < line.size();) {
            const Glyph& g = glyph(nextCodePoint(line, at));
            for (int row = 0; row < g.rows; ++row) {
                const int y = baseline - g.top + row;
                if (y < 0 || y >= bottom) continue;
                for (int column = 0; column < g.width; ++column) {
                    const int x = pen + g.left + column;
                    if (x < 0 || x >= right) continue;
                    if (const unsigned c = g.coverage[static_cast<std::size_t>(row * g.width + column)]; c != 0) blend(image.pixel(x, y), white, c);
                }
            }
            pen += g.advance;
        }
    }
};

TextOverlay::TextOverlay(int pictureHeight, double scale) : impl_(std::make_unique<Impl>()) {
    Impl& t = *impl_;
    if (FT_Init_FreeType(&t.library) != 0) throw RenderError("FreeType could not start, so the overlay's text cannot be drawn");
    if (!std::filesystem::exists(overlayFontFile) || FT_New_Face(t.library, overlayFontFile, 0, &t.face) != 0)
        throw RenderError(
            fmt::format("the overlay's font {} is missing or unreadable: install the package fonts-dejavu-core "
                        "(or draw without the overlay)",
                        overlayFontFile));
    t.pixelSize = std::max(11, static_cast<int>(std::lround(scale * ((pictureHeight + 20) / 40))));
    if (FT_Set_Pixel_Sizes(t.face, 0, static_cast<FT_UInt>(t.pixelSize)) != 0)
        throw RenderError(fmt::format("the overlay's font {} has no size of {} pixels", overlayFontFile, t.pixelSize));
}

TextOverlay::~TextOverlay() = default;

void TextOverlay::draw(const std::vector<std::string>& lines, Image& image) {
    if (lines.empty()) return;
    Impl& t = *impl_;
    const int lineHeight = static_cast<int>(t.face->size->metrics.height >> 6);
    const int padding = t.pixelSize / 2, margin = t.pixelSize / 2;
    int widest = 0;
    for (const std::string& line : lines) widest = std::max(widest, t.width(line));
    const int boxRight = std::min(image.width, margin + widest + 2 * padding);
    const int boxBottom = std::min(image.height, margin + static_cast<int>(lines.size()) * lineHeight + 2 * padding);
    // 60% dark: the scene shows through, and white text reads on sky or ground alike.
    for (int y = margin; y < boxBottom; ++y)
        for (int x = margin; x < boxRight; ++x) blend(image.pixel(x, y), dark, 153);
    int top = margin + padding;
    for (const std::string& line : lines) {
        t.write(line, margin + padding, top, boxRight, boxBottom, image);
        top += lineHeight;
    }
}

void TextOverlay::drawCentred(const std::vector<std::string>& lines, double shade, Image& image) {
    Impl& t = *impl_;
    const auto weight = static_cast<unsigned>(std::lround(255.0 * std::clamp(shade, 0.0, 1.0)));
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) blend(image.pixel(x, y), dark, weight);
    const int lineHeight = static_cast<int>(t.face->size->metrics.height >> 6);
    int top = (image.height - static_cast<int>(lines.size()) * lineHeight) / 2;
    for (const std::string& line : lines) {
        t.write(line, (image.width - t.width(line)) / 2, top, image.width, image.height, image);
        top += lineHeight;
    }
}

}  // namespace rubicon::render
