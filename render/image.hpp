#pragma once
// A floating-point RGB raster with an "over" blend, and its 8-bit PNG encoding (libpng).
#include <string>
#include <vector>

namespace vekta::render {

/// An sRGB-encoded colour, components in [0, 1].
struct Color {
  double r = 0.0, g = 0.0, b = 0.0;
};
Color mix(const Color& a, const Color& b, double t);  // (1 - t) a + t b

/// Pixels row-major from the top-left corner, shape [height, width].
class Image {
 public:
  Image(int width, int height, const Color& fill);
  int width() const { return width_; }
  int height() const { return height_; }
  const Color& at(int x, int y) const { return px_[index(x, y)]; }
  Color& at(int x, int y) { return px_[index(x, y)]; }
  /// c over the pixel with opacity alpha in [0, 1]; pixels outside the image are ignored.
  void blend(int x, int y, const Color& c, double alpha);
  void fill_rect(int x0, int y0, int w, int h, const Color& c);
  /// Copy `tile` with its top-left corner at (x0, y0), clipped to this image.
  void paste(const Image& tile, int x0, int y0);

 private:
  size_t index(int x, int y) const {
    return static_cast<size_t>(y) * static_cast<size_t>(width_) + static_cast<size_t>(x);
  }
  int width_, height_;
  std::vector<Color> px_;
};

/// 8-bit RGB bytes, shape [height, width, 3], rounded to nearest.
std::vector<unsigned char> to_rgb8(const Image& image);
/// Write an 8-bit RGB PNG; throws std::runtime_error when the file cannot be written.
void write_png(const Image& image, const std::string& path);

/// Anti-aliased polyline segments of width `width_px` (pixel coordinates, y down): coverage is
/// the clamped distance to the nearest segment, so joints are not blended twice.
struct Segment2 {
  double x0, y0, x1, y1;
};
void draw_segments(Image& image, const std::vector<Segment2>& segments, double width_px,
                   const Color& c);

/// Fill the region enclosed by unordered closed-curve segments (even-odd rule, pixel centres
/// sampled at 4 sub-rows per pixel row for anti-aliasing in y).
void fill_even_odd(Image& image, const std::vector<Segment2>& segments, const Color& c,
                   double opacity);

}  // namespace vekta::render
