#include "render/image.hpp"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace vekta::render {

Color mix(const Color& a, const Color& b, double t) {
  return {a.r + t * (b.r - a.r), a.g + t * (b.g - a.g), a.b + t * (b.b - a.b)};
}

Image::Image(int width, int height, const Color& fill)
    : width_(width),
      height_(height),
      px_(static_cast<size_t>(width) * static_cast<size_t>(height), fill) {
  if (width < 1 || height < 1) throw std::invalid_argument("Image: empty size");
}

void Image::blend(int x, int y, const Color& c, double alpha) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_ || alpha <= 0.0) return;
  Color& p = px_[index(x, y)];
  p = mix(p, c, std::min(alpha, 1.0));
}

void Image::fill_rect(int x0, int y0, int w, int h, const Color& c) {
  for (int y = std::max(y0, 0); y < std::min(y0 + h, height_); ++y)
    for (int x = std::max(x0, 0); x < std::min(x0 + w, width_); ++x) px_[index(x, y)] = c;
}

void Image::paste(const Image& tile, int x0, int y0) {
  for (int y = 0; y < tile.height(); ++y)
    for (int x = 0; x < tile.width(); ++x) {
      const int X = x0 + x, Y = y0 + y;
      if (X >= 0 && Y >= 0 && X < width_ && Y < height_) px_[index(X, Y)] = tile.at(x, y);
    }
}

std::vector<unsigned char> to_rgb8(const Image& image) {
  std::vector<unsigned char> out;
  out.reserve(static_cast<size_t>(image.width()) * static_cast<size_t>(image.height()) * 3);
  const auto byte = [](double v) {
    return static_cast<unsigned char>(std::lround(255.0 * std::clamp(v, 0.0, 1.0)));
  };
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const Color& c = image.at(x, y);
      out.push_back(byte(c.r));
      out.push_back(byte(c.g));
      out.push_back(byte(c.b));
    }
  return out;
}

void write_png(const Image& image, const std::string& path) {
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "wb"),
                                                             &std::fclose);
  if (!file) throw std::runtime_error("cannot open " + path + " for writing");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("libpng: cannot create a write structure");
  }
  std::vector<unsigned char> rgb = to_rgb8(image);
  std::vector<png_bytep> rows(static_cast<size_t>(image.height()));
  for (size_t y = 0; y < rows.size(); ++y)
    rows[y] = rgb.data() + y * static_cast<size_t>(image.width()) * 3;
  // libpng reports errors by longjmp; nothing with a destructor is created after this point.
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("libpng: cannot write " + path);
  }
  png_init_io(png, file.get());
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width()),
               static_cast<png_uint_32>(image.height()), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
}

namespace {

double distance_to_segment(double px, double py, const Segment2& s) {
  const double dx = s.x1 - s.x0, dy = s.y1 - s.y0, len2 = dx * dx + dy * dy;
  const double t =
      len2 > 0.0 ? std::clamp(((px - s.x0) * dx + (py - s.y0) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(px - (s.x0 + t * dx), py - (s.y0 + t * dy));
}

}  // namespace

void draw_segments(Image& image, const std::vector<Segment2>& segments, double width_px,
                   const Color& c) {
  const int w = image.width(), h = image.height();
  std::vector<double> coverage(static_cast<size_t>(w) * static_cast<size_t>(h), 0.0);
  const double reach = 0.5 * width_px + 1.0;
  for (const Segment2& s : segments) {
    const int xa = std::max(0, static_cast<int>(std::floor(std::min(s.x0, s.x1) - reach)));
    const int xb = std::min(w - 1, static_cast<int>(std::ceil(std::max(s.x0, s.x1) + reach)));
    const int ya = std::max(0, static_cast<int>(std::floor(std::min(s.y0, s.y1) - reach)));
    const int yb = std::min(h - 1, static_cast<int>(std::ceil(std::max(s.y0, s.y1) + reach)));
    for (int y = ya; y <= yb; ++y)
      for (int x = xa; x <= xb; ++x) {
        // Pixel centres at (x + ½, y + ½); one pixel of linear fall-off at the line's edge.
        const double d = distance_to_segment(x + 0.5, y + 0.5, s);
        double& cov =
            coverage[static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)];
        cov = std::max(cov, std::clamp(0.5 * width_px + 0.5 - d, 0.0, 1.0));
      }
  }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      image.blend(
          x, y, c,
          coverage[static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)]);
}

namespace {

/// x where the segment crosses the horizontal line y (half-open in y: each vertex counted once).
bool crossing(const Segment2& s, double y, double& x) {
  if ((s.y0 <= y) == (s.y1 <= y)) return false;
  x = s.x0 + (y - s.y0) * (s.x1 - s.x0) / (s.y1 - s.y0);
  return true;
}

}  // namespace

void fill_even_odd(Image& image, const std::vector<Segment2>& segments, const Color& c,
                   double opacity) {
  constexpr int kSub = 4;
  std::vector<double> row(static_cast<size_t>(image.width()));
  std::vector<double> xs;
  for (int y = 0; y < image.height(); ++y) {
    std::fill(row.begin(), row.end(), 0.0);
    for (int s = 0; s < kSub; ++s) {
      const double yc = y + (s + 0.5) / kSub;
      xs.clear();
      double x = 0.0;
      for (const Segment2& seg : segments)
        if (crossing(seg, yc, x)) xs.push_back(x);
      std::sort(xs.begin(), xs.end());
      for (size_t k = 0; k + 1 < xs.size(); k += 2)
        for (int X = std::max(0, static_cast<int>(std::ceil(xs[k] - 0.5)));
             X < std::min(image.width(), static_cast<int>(std::ceil(xs[k + 1] - 0.5))); ++X)
          row[static_cast<size_t>(X)] += 1.0 / kSub;
    }
    for (int X = 0; X < image.width(); ++X)
      image.blend(X, y, c, opacity * row[static_cast<size_t>(X)]);
  }
}

}  // namespace vekta::render
