#pragma once
// Text overlay (titles, labels, time) through FreeType: glyph coverage bitmaps are
// alpha-blended onto an RGB Image. Each glyph is rasterized once per size and cached.
#include <memory>
#include <string>

#include "core/render/image.h"

namespace gaitapp {

/// The first existing font of: $GAITAPP_FONT, DejaVuSans (fonts-dejavu-core), Liberation
/// Sans, FreeSans. Returns "" if none exists.
std::string findDefaultFont();

class TextRenderer {
 public:
  /// Loads `fontPath` ("" = findDefaultFont()). Throws InputError naming the path if the
  /// font is missing or FreeType cannot read it.
  explicit TextRenderer(const std::string& fontPath = "");
  ~TextRenderer();
  TextRenderer(const TextRenderer&) = delete;
  TextRenderer& operator=(const TextRenderer&) = delete;

  const std::string& fontPath() const;

  /// Draws UTF-8 `text` with its baseline starting at pixel (x, y) (y down from the top),
  /// `pixelSize` pixels high, blended with `color` (its alpha scales the coverage).
  /// Glyphs outside the image are clipped. Returns the pen position after the text.
  int draw(Image& image, int x, int y, const std::string& text, int pixelSize, const Rgba& color);
  /// Advance width of `text` at `pixelSize`, pixels.
  int measure(const std::string& text, int pixelSize);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gaitapp
