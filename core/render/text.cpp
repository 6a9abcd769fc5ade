#include "core/render/text.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <unordered_map>
#include <vector>

#include "core/common/error.h"

namespace gaitapp {

namespace {
// Decodes the next UTF-8 code point at text[i] and advances i (invalid bytes -> U+FFFD).
char32_t nextCodePoint(const std::string& text, size_t& i) {
  const unsigned char c = static_cast<unsigned char>(text[i++]);
  if (c < 0x80) return c;
  int extra = c >= 0xF0 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : -1;
  if (extra < 0) return 0xFFFD;
  char32_t cp = c & (0x3F >> extra);
  for (int k = 0; k < extra; ++k) {
    if (i >= text.size() || (static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) return 0xFFFD;
    cp = (cp << 6) | (static_cast<unsigned char>(text[i++]) & 0x3F);
  }
  return cp;
}
}  // namespace

std::string findDefaultFont() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("GAITAPP_FONT"); env && *env && fs::exists(env)) return env;
  for (const char* p : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/fonts/TTF/DejaVuSans.ttf",
                        "/usr/share/fonts/dejavu/DejaVuSans.ttf",
                        "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
                        "/usr/share/fonts/truetype/freefont/FreeSans.ttf"})
    if (fs::exists(p)) return p;
  return "";
}

// A rendered glyph: 8-bit coverage, rows x width, placed at (pen + left, baseline - top).
struct Glyph {
  bool ok = false;  // FreeType could load it
  int left = 0, top = 0, advance = 0, width = 0, rows = 0;  // pixels
  std::vector<uint8_t> coverage;
};

struct TextRenderer::Impl {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  std::string path;
  int size = 0;
  std::unordered_map<uint64_t, Glyph> glyphs;  // key: pixel size << 32 | code point

  void setSize(int px) {
    if (px == size) return;
    FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(std::max(1, px)));
    size = px;
  }

  // Rasterizes a glyph once per size; video frames redraw the same few characters.
  const Glyph& glyph(char32_t cp, int px) {
    const uint64_t key = static_cast<uint64_t>(px) << 32 | cp;
    auto it = glyphs.find(key);
    if (it != glyphs.end()) return it->second;
    Glyph& g = glyphs[key];
    setSize(px);
    if (FT_Load_Char(face, cp, FT_LOAD_RENDER)) return g;
    const FT_GlyphSlot slot = face->glyph;
    const FT_Bitmap& bm = slot->bitmap;
    g.ok = true;
    g.left = slot->bitmap_left;
    g.top = slot->bitmap_top;
    g.advance = static_cast<int>(slot->advance.x >> 6);
    g.width = static_cast<int>(bm.width);
    g.rows = static_cast<int>(bm.rows);
    g.coverage.resize(static_cast<size_t>(g.width) * g.rows);
    for (int r = 0; r < g.rows; ++r)
      std::copy(bm.buffer + r * bm.pitch, bm.buffer + r * bm.pitch + g.width, &g.coverage[static_cast<size_t>(r) * g.width]);
    return g;
  }
};

TextRenderer::TextRenderer(const std::string& fontPath) : impl_(std::make_unique<Impl>()) {
  impl_->path = fontPath.empty() ? findDefaultFont() : fontPath;
  if (impl_->path.empty())
    throw InputError("text: no font found (install fonts-dejavu-core or set GAITAPP_FONT to a .ttf file)");
  if (FT_Init_FreeType(&impl_->library)) throw InputError("text: FreeType initialisation failed");
  if (FT_New_Face(impl_->library, impl_->path.c_str(), 0, &impl_->face)) {
    FT_Done_FreeType(impl_->library);
    throw InputError(impl_->path + ": cannot load font");
  }
}

TextRenderer::~TextRenderer() {
  FT_Done_Face(impl_->face);
  FT_Done_FreeType(impl_->library);
}

const std::string& TextRenderer::fontPath() const { return impl_->path; }

int TextRenderer::draw(Image& image, int x, int y, const std::string& text, int pixelSize, const Rgba& color) {
  const float cr = color.r * 255, cg = color.g * 255, cb = color.b * 255;
  int pen = x;
  for (size_t i = 0; i < text.size();) {
    const Glyph& g = impl_->glyph(nextCodePoint(text, i), pixelSize);
    if (!g.ok) continue;
    // Blend the coverage bitmap at (pen + left, baseline - top).
    const int x0 = pen + g.left, y0 = y - g.top;
    for (int r = 0; r < g.rows; ++r) {
      const int py = y0 + r;
      if (py < 0 || py >= image.height) continue;
      for (int c = 0; c < g.width; ++c) {
        const int px = x0 + c;
        if (px < 0 || px >= image.width) continue;
        const float a = g.coverage[static_cast<size_t>(r) * g.width + c] / 255.0f * color.a;
        if (a <= 0) continue;
        uint8_t* d = image.pixel(px, py);
        d[0] = static_cast<uint8_t>(d[0] + a * (cr - d[0]) + 0.5f);
        d[1] = static_cast<uint8_t>(d[1] + a * (cg - d[1]) + 0.5f);
        d[2] = static_cast<uint8_t>(d[2] + a * (cb - d[2]) + 0.5f);
      }
    }
    pen += g.advance;
  }
  return pen;
}

int TextRenderer::measure(const std::string& text, int pixelSize) {
  int w = 0;
  for (size_t i = 0; i < text.size();) {
    const Glyph& g = impl_->glyph(nextCodePoint(text, i), pixelSize);
    if (g.ok) w += g.advance;
  }
  return w;
}

}  // namespace gaitapp
