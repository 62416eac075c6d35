#include "render/diffraction.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace vekta::render {

std::vector<double> fraunhofer_intensity(const std::vector<double>& mask, int n) {
  if (mask.size() != static_cast<size_t>(n) * static_cast<size_t>(n))
    throw std::invalid_argument("fraunhofer_intensity: mask is not n x n");
  const size_t N = static_cast<size_t>(n) * static_cast<size_t>(n);
  std::unique_ptr<fftw_complex[], decltype(&fftw_free)> buf(
      static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * N)), &fftw_free);
  // Multiplying by (-1)^(x+y) moves zero frequency to the centre (the usual fftshift).
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const size_t k = static_cast<size_t>(y) * static_cast<size_t>(n) + static_cast<size_t>(x);
      buf[k][0] = ((x + y) % 2 == 0 ? 1.0 : -1.0) * mask[k];
      buf[k][1] = 0.0;
    }
  // FFTW_ESTIMATE: a fixed plan, so the result does not depend on timing (deterministic).
  const fftw_plan plan = fftw_plan_dft_2d(n, n, buf.get(), buf.get(), FFTW_FORWARD, FFTW_ESTIMATE);
  fftw_execute(plan);
  fftw_destroy_plan(plan);
  std::vector<double> intensity(N);
  for (size_t k = 0; k < N; ++k) intensity[k] = buf[k][0] * buf[k][0] + buf[k][1] * buf[k][1];
  const double peak = *std::max_element(intensity.begin(), intensity.end());
  if (peak > 0.0)
    for (double& v : intensity) v /= peak;
  return intensity;
}

Image log_intensity_image(const std::vector<double>& intensity, int n, int crop, int width,
                          int height, double decades) {
  Image img(width, height, Color{});
  const auto at = [&](int x, int y) {
    x = std::clamp(x, 0, n - 1);
    y = std::clamp(y, 0, n - 1);
    const double v = intensity[static_cast<size_t>(y) * static_cast<size_t>(n) +
                               static_cast<size_t>(x)];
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
