#pragma once
// Annotations drawn over a picture: colour bar, scale bar, text.
#include <string>

#include "render/colormap.hpp"
#include "render/font.hpp"
#include "render/image.hpp"

namespace vekta::render {

/// Pixel rectangle, top-left corner (x, y).
struct Rect {
  int x, y, w, h;
};

/// A vertical viridis bar in `where` (top = range.hi), framed, with tick labels at both ends
/// and the middle, and `title` above it.
void draw_colorbar(Image& image, const Font& font, const ValueRange& range,
                   const std::string& title, const Rect& where, const Color& ink);

/// The largest 1, 2 or 5 x 10^k not above `limit` (> 0).
double nice_length(double limit);

/// A scale bar of a round number of micrometres, at most a quarter of the width, in the
/// lower-left corner, with its length written above it.
void draw_scale_bar(Image& image, const Font& font, double pixels_per_um, const Color& ink);

/// A number with `digits` significant digits, without trailing zeros ("%.*g").
std::string format_number(double v, int digits = 3);

/// The text size used on an image of this height, in pixels.
int label_px(int image_height);

}  // namespace vekta::render
