#pragma once
// Text labels drawn with FreeType from a TrueType file (DejaVu Sans by default).
#include <string>

#include "render/image.hpp"

struct FT_LibraryRec_;
struct FT_FaceRec_;

namespace vekta::render {

/// The Debian fonts-dejavu-core path of DejaVu Sans.
inline constexpr const char* kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

class Font {
 public:
  /// Throws RenderError naming the file when it is missing or not a font.
  explicit Font(const std::string& path = kDefaultFontPath);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  /// Advance width of a UTF-8 string at pixel size `px`.
  double width(const std::string& utf8, int px) const;
  /// Draw a UTF-8 string with its baseline starting at (x, y_baseline), y down.
  void draw(Image& image, double x, double y_baseline, const std::string& utf8, int px,
            const Color& c) const;

 private:
  FT_LibraryRec_* library_ = nullptr;
  FT_FaceRec_* face_ = nullptr;
};

}  // namespace vekta::render
