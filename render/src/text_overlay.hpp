#pragma once
// Lines of text drawn into a picture on the CPU, after it is read back from GL: white
// DejaVu Sans Mono on a translucent dark box at the top left.

#include <memory>
#include <string>
#include <vector>

#include "rubicon/render/image.hpp"

namespace rubicon::render {

inline constexpr const char* overlayFontFile = "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf";

class TextOverlay {
public:
    // Loads the font at a size readable in pictures `pictureHeight` pixels high (18 pixels at 720),
    // times `scale` (a title's larger letters). Throws RenderError naming the font file and its
    // package when it is missing.
    explicit TextOverlay(int pictureHeight, double scale = 1.0);
    ~TextOverlay();
    TextOverlay(const TextOverlay&) = delete;
    TextOverlay& operator=(const TextOverlay&) = delete;

    // Lines are UTF-8; what does not fit the picture is cut off at its edge.
    void draw(const std::vector<std::string>& lines, Image& image);
    // A title card: the whole picture darkened by `shade` (0 to 1) and the lines centred on it.
    void drawCentred(const std::vector<std::string>& lines, double shade, Image& image);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace rubicon::render
