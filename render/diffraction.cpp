#include "render/diffraction.hpp"

#include <algorithm>
#include <cmath>

namespace vekta::render {

Image log_intensity_image(const std::vector<double>& intensity, int n, int crop, int width,
                          int height, double decades) {
  Image img(width, height, Color{});
  const auto at = [&](int x, int y) {
    x = std::clamp(x, 0, n - 1);
    y = std::clamp(y, 0, n - 1);
    const double v =
        intensity[static_cast<size_t>(y) * static_cast<size_t>(n) + static_cast<size_t>(x)];
    return std::clamp(1.0 + std::log10(std::max(v, 1e-300)) / decades, 0.0, 1.0);
  };
  const double scale = crop / static_cast<double>(std::max(width, height));
  for (int Y = 0; Y < height; ++Y)
    for (int X = 0; X < width; ++X) {
      const double fx = 0.5 * n + (X + 0.5 - 0.5 * width) * scale - 0.5;
      const double fy = 0.5 * n + (Y + 0.5 - 0.5 * height) * scale - 0.5;
      const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
      const double ax = fx - x0, ay = fy - y0;
      const double v = (1 - ay) * ((1 - ax) * at(x0, y0) + ax * at(x0 + 1, y0)) +
                       ay * ((1 - ax) * at(x0, y0 + 1) + ax * at(x0 + 1, y0 + 1));
      img.at(X, Y) = {v, v, v};
    }
  return img;
}

}  // namespace vekta::render
