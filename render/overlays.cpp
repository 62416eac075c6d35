#include "render/overlays.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vekta::render {

std::string format_number(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

int label_px(int image_height) {
  return std::max(11, image_height / 42);
}

void draw_colorbar(Image& image, const Font& font, const ValueRange& range,
                   const std::string& title, const Rect& where, const Color& ink) {
  const int px = label_px(image.height());
  for (int y = 0; y < where.h; ++y) {
    const double t = 1.0 - y / static_cast<double>(std::max(where.h - 1, 1));
    image.fill_rect(where.x, where.y + y, where.w, 1, viridis(t));
  }
  const int b = std::max(1, image.height() / 512);  // frame line width
  image.fill_rect(where.x - b, where.y - b, where.w + 2 * b, b, ink);
  image.fill_rect(where.x - b, where.y + where.h, where.w + 2 * b, b, ink);
  image.fill_rect(where.x - b, where.y, b, where.h, ink);
  image.fill_rect(where.x + where.w, where.y, b, where.h, ink);
  const double mid = 0.5 * (range.lo + range.hi);
  const double values[3] = {range.hi, mid, range.lo};
  for (int k = 0; k < 3; ++k) {
    const int y = where.y + k * (where.h - 1) / 2;
    image.fill_rect(where.x + where.w, y, where.w / 4, b, ink);
    font.draw(image, where.x + 1.4 * where.w, y + 0.35 * px, format_number(values[k]), px, ink);
  }
  // Title left-aligned with the bar, shifted left only as far as the image edge requires.
  const double tw = font.width(title, px);
  const double tx = std::min<double>(where.x - 0.5 * where.w, image.width() - tw - 4.0);
  font.draw(image, std::max(2.0, tx), where.y - 0.9 * px, title, px, ink);
}

double nice_length(double limit) {
  const double p = std::pow(10.0, std::floor(std::log10(limit)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= limit) return m * p;
  return p;
}

void draw_scale_bar(Image& image, const Font& font, double pixels_per_um, const Color& ink) {
  const int px = label_px(image.height());
  const double um = nice_length(0.25 * image.width() / pixels_per_um);
  const int len = static_cast<int>(std::lround(um * pixels_per_um));
  const int thick = std::max(3, image.height() / 150);
  const int x0 = image.width() / 20, y0 = image.height() - image.height() / 20 - thick;
  image.fill_rect(x0, y0, len, thick, ink);
  const std::string text = format_number(um) + " µm";
  font.draw(image, x0 + 0.5 * (len - font.width(text, px)), y0 - 0.5 * px, text, px, ink);
}

}  // namespace vekta::render
