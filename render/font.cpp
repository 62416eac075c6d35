#include "render/font.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <filesystem>
#include <vector>

#include "render/render_error.hpp"

namespace vekta::render {

namespace {

/// Code points of a UTF-8 string; malformed bytes are kept as themselves.
std::vector<char32_t> decode_utf8(const std::string& s) {
  std::vector<char32_t> out;
  for (size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    const int extra = b >= 0xF0 ? 3 : b >= 0xE0 ? 2 : b >= 0xC0 ? 1 : 0;
    char32_t cp = extra == 0 ? b : (b & (0x3F >> extra));
    for (int k = 1; k <= extra && i + static_cast<size_t>(k) < s.size(); ++k)
      cp = (cp << 6) | (static_cast<unsigned char>(s[i + static_cast<size_t>(k)]) & 0x3F);
    out.push_back(cp);
    i += static_cast<size_t>(extra) + 1;
  }
  return out;
}

}  // namespace

Font::Font(const std::string& path) {
  if (!std::filesystem::exists(path))
    throw RenderError("font file " + path +
                      " is missing (install the Debian package fonts-dejavu-core)");
  if (FT_Init_FreeType(&library_) != 0) throw RenderError("FreeType: cannot initialise");
  if (FT_New_Face(library_, path.c_str(), 0, &face_) != 0) {
    FT_Done_FreeType(library_);
    throw RenderError("FreeType: " + path + " is not a readable font");
  }
}

Font::~Font() {
  FT_Done_Face(face_);
  FT_Done_FreeType(library_);
}

double Font::width(const std::string& utf8, int px) const {
  FT_Set_Pixel_Sizes(face_, 0, static_cast<FT_UInt>(px));
  double w = 0.0;
  for (char32_t cp : decode_utf8(utf8))
    if (FT_Load_Char(face_, cp, FT_LOAD_DEFAULT) == 0)
      w += static_cast<double>(face_->glyph->advance.x) / 64.0;  // 26.6 fixed point
  return w;
}

void Font::draw(Image& image, double x, double y_baseline, const std::string& utf8, int px,
                const Color& c) const {
  FT_Set_Pixel_Sizes(face_, 0, static_cast<FT_UInt>(px));
  double pen = x;
  for (char32_t cp : decode_utf8(utf8)) {
    if (FT_Load_Char(face_, cp, FT_LOAD_RENDER) != 0) continue;
    const FT_GlyphSlot g = face_->glyph;
    const int x0 = static_cast<int>(pen) + g->bitmap_left;
    const int y0 = static_cast<int>(y_baseline) - g->bitmap_top;
    for (unsigned r = 0; r < g->bitmap.rows; ++r)
      for (unsigned q = 0; q < g->bitmap.width; ++q) {
        const unsigned char a = g->bitmap.buffer[static_cast<long>(r) * g->bitmap.pitch + q];
        image.blend(x0 + static_cast<int>(q), y0 + static_cast<int>(r), c, a / 255.0);
      }
    pen += static_cast<double>(g->advance.x) / 64.0;
  }
}

}  // namespace vekta::render
