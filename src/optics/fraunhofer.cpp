#include "optics/fraunhofer.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vekta::optics {
namespace {

/// Coverage of each pixel by `inside(x, y)`, from supersample² samples.
template <class Inside>
Mask rasterise(int n, double pixel_um, int supersample, Inside inside) {
  if (n < 2 || pixel_um <= 0.0 || supersample < 1)
    throw std::invalid_argument("rasterise: need n >= 2, pixel > 0, supersample >= 1");
  Mask m{n, pixel_um, std::vector<double>(static_cast<std::size_t>(n) * n, 0.0)};
  const double w = 1.0 / (supersample * supersample);
  for (int iy = 0; iy < n; ++iy) {
    for (int ix = 0; ix < n; ++ix) {
      double c = 0.0;
      for (int sy = 0; sy < supersample; ++sy) {
        for (int sx = 0; sx < supersample; ++sx) {
          const double x = (ix - n / 2 + (sx + 0.5) / supersample) * pixel_um;
          const double y = (iy - n / 2 + (sy + 0.5) / supersample) * pixel_um;
          c += inside(x, y) ? w : 0.0;
        }
      }
      m.coverage[static_cast<std::size_t>(iy) * n + ix] = c;
    }
  }
  return m;
}

/// RAII for FFTW buffers and plans. Planning is not thread-safe (FFTW manual §5.4), so plans
/// are made and destroyed in one named critical section; execution is.
struct R2CTransform {
  int N;
  double* in;
  fftw_complex* out;
  fftw_plan plan;
  explicit R2CTransform(int size) : N(size) {
#pragma omp critical(vekta_fftw_planner)
    {
      in = fftw_alloc_real(static_cast<std::size_t>(N) * N);
      out = fftw_alloc_complex(static_cast<std::size_t>(N) * (N / 2 + 1));
      plan = fftw_plan_dft_r2c_2d(N, N, in, out, FFTW_ESTIMATE);
    }
  }
  ~R2CTransform() {
#pragma omp critical(vekta_fftw_planner)
    {
      fftw_destroy_plan(plan);
      fftw_free(out);
      fftw_free(in);
    }
  }
  R2CTransform(const R2CTransform&) = delete;
  R2CTransform& operator=(const R2CTransform&) = delete;
};

}  // namespace

Mask rasterise_ellipse(int n, double pixel_um, double a_um, double b_um, double angle_rad,
                       int supersample) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return rasterise(n, pixel_um, supersample, [&](double x, double y) {
    const double u = c * x + s * y, v = -s * x + c * y;  // body frame
    return (u * u) / (a_um * a_um) + (v * v) / (b_um * b_um) <= 1.0;
  });
}

Mask rasterise_polygon(int n, double pixel_um, const std::vector<std::array<double, 2>>& v,
                       int supersample) {
  if (v.size() < 3) throw std::invalid_argument("rasterise_polygon: need >= 3 vertices");
  std::array<double, 4> box{v[0][0], v[0][0], v[0][1], v[0][1]};  // x_min, x_max, y_min, y_max
  for (const auto& p : v) {
    box = {std::min(box[0], p[0]), std::max(box[1], p[0]), std::min(box[2], p[1]),
           std::max(box[3], p[1])};
  }
  return rasterise(n, pixel_um, supersample, [&](double x, double y) {
    if (x < box[0] || x > box[1] || y < box[2] || y > box[3]) return false;
    bool inside = false;  // even-odd rule: crossings of a ray towards +x
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
      if ((v[i][1] > y) != (v[j][1] > y) &&
          x < v[j][0] + (y - v[j][1]) * (v[i][0] - v[j][0]) / (v[i][1] - v[j][1]))
        inside = !inside;
    }
    return inside;
  });
}

DiffractionPattern::DiffractionPattern(int N, std::vector<double> half_plane)
    : N_(N), half_(std::move(half_plane)) {}

double DiffractionPattern::at(int kx, int ky) const {
  if (kx < 0) kx = -kx, ky = -ky;  // I(-k) = I(k) for a real silhouette
  ky = ((ky % N_) + N_) % N_;
  return half_[static_cast<std::size_t>(ky) * (N_ / 2 + 1) + kx];
}

double DiffractionPattern::interpolate(double kx, double ky) const {
  const double fx = std::floor(kx), fy = std::floor(ky);
  const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
  const double tx = kx - fx, ty = ky - fy;
  return (1 - tx) * (1 - ty) * at(ix, iy) + tx * (1 - ty) * at(ix + 1, iy) +
         (1 - tx) * ty * at(ix, iy + 1) + tx * ty * at(ix + 1, iy + 1);
}

DiffractionPattern diffraction_pattern(const std::vector<Mask>& masks, int padding) {
  if (masks.empty() || padding < 1)
    throw std::invalid_argument("diffraction_pattern: need >= 1 mask and padding >= 1");
  const int n = masks.front().n;
  const int N = padding * n;
  R2CTransform fft(N);
  std::vector<double> sum(static_cast<std::size_t>(N) * (N / 2 + 1), 0.0);
  for (const Mask& m : masks) {
    if (m.n != n || m.pixel_um != masks.front().pixel_um ||
        m.coverage.size() != static_cast<std::size_t>(n) * n)
      throw std::invalid_argument("diffraction_pattern: masks must share n and pixel size");
    std::fill(fft.in, fft.in + static_cast<std::size_t>(N) * N, 0.0);
    for (int iy = 0; iy < n; ++iy)
      for (int ix = 0; ix < n; ++ix)
        fft.in[static_cast<std::size_t>(iy) * N + ix] =
            m.coverage[static_cast<std::size_t>(iy) * n + ix];
    fftw_execute(fft.plan);
    for (std::size_t k = 0; k < sum.size(); ++k)
      sum[k] += fft.out[k][0] * fft.out[k][0] + fft.out[k][1] * fft.out[k][1];
  }
  return DiffractionPattern(N, std::move(sum));
}

std::vector<double> centred_intensity(const DiffractionPattern& pattern) {
  const int n = pattern.size();
  std::vector<double> intensity(static_cast<std::size_t>(n) * n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      intensity[static_cast<std::size_t>(y) * n + x] = pattern.at(x - n / 2, y - n / 2);
  const double peak = *std::max_element(intensity.begin(), intensity.end());
  if (peak > 0.0)
    for (double& v : intensity) v /= peak;
  return intensity;
}

}  // namespace vekta::optics
