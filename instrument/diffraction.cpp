#include "instrument/diffraction.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <fftw3.h>
#include <numbers>
#include <stdexcept>

namespace vekta::instrument {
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
        fft.in[static_cast<std::size_t>(iy) * N + ix] = m.coverage[static_cast<std::size_t>(iy) * n + ix];
    fftw_execute(fft.plan);
    for (std::size_t k = 0; k < sum.size(); ++k)
      sum[k] += fft.out[k][0] * fft.out[k][0] + fft.out[k][1] * fft.out[k][1];
  }
  return DiffractionPattern(N, std::move(sum));
}

namespace {

/// Radius (in bins) along direction (c, s) where the intensity first falls to `target`:
/// march in quarter bins, then bisect on the bilinear interpolant.
double contour_radius(const DiffractionPattern& p, double c, double s, double target) {
  constexpr double kStep = 0.25;
  const double r_max = 0.5 * p.size() - 2.0;
  double r0 = 0.0;
  double r1 = kStep;
  while (p.interpolate(r1 * c, r1 * s) > target) {
    r0 = r1;
    r1 += kStep;
    if (r1 > r_max) throw std::runtime_error("diffraction: contour leaves the pattern");
  }
  for (int it = 0; it < 50; ++it) {
    const double rm = 0.5 * (r0 + r1);
    (p.interpolate(rm * c, rm * s) > target ? r0 : r1) = rm;
  }
  return 0.5 * (r0 + r1);
}

/// Least-squares centred conic through the points: [kx², 2 kx ky, ky²] q = 1.
Eigen::Matrix2d fit_centred_conic(const std::vector<Eigen::Vector2d>& k) {
  Eigen::MatrixXd M(k.size(), 3);
  for (std::size_t i = 0; i < k.size(); ++i) {
    const Eigen::Index r = static_cast<Eigen::Index>(i);
    M(r, 0) = k[i].x() * k[i].x();
    M(r, 1) = 2.0 * k[i].x() * k[i].y();
    M(r, 2) = k[i].y() * k[i].y();
  }
  const Eigen::Vector3d q =
      M.colPivHouseholderQr().solve(Eigen::VectorXd::Ones(static_cast<Eigen::Index>(k.size())));
  Eigen::Matrix2d Q;
  Q << q(0), q(1), q(1), q(2);
  return Q;
}

}  // namespace

DiffractionEllipse fit_diffraction_ellipse(const DiffractionPattern& pattern,
                                           const DiffractionOptions& options) {
  const double target = options.level * pattern.peak();
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < options.rays; ++i) {
    const double theta = std::numbers::pi * i / options.rays;
    const double c = std::cos(theta), s = std::sin(theta);
    const double r = contour_radius(pattern, c, s, target);
    points.emplace_back(r * c, r * s);
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(fit_centred_conic(points));
  if (eig.eigenvalues().minCoeff() <= 0.0)
    throw std::runtime_error("diffraction: the iso-intensity contour is not an ellipse");
  // Cell-space semi-axis along eigenvector e_i ∝ sqrt(λ_i) (pattern semi-axis 1/sqrt(λ_i)).
  const int ia = std::abs(eig.eigenvectors()(0, 0)) >= std::abs(eig.eigenvectors()(0, 1)) ? 0 : 1;
  DiffractionEllipse e;
  e.A = std::sqrt(eig.eigenvalues()(ia));
  e.B = std::sqrt(eig.eigenvalues()(1 - ia));
  double angle = std::atan2(eig.eigenvectors()(1, ia), eig.eigenvectors()(0, ia));
  if (angle > std::numbers::pi / 2) angle -= std::numbers::pi;
  if (angle <= -std::numbers::pi / 2) angle += std::numbers::pi;
  e.angle_rad = angle;
  e.EI = (e.A - e.B) / (e.A + e.B);
  return e;
}

double diffraction_ei(const std::vector<Mask>& masks, const DiffractionOptions& options) {
  return fit_diffraction_ellipse(diffraction_pattern(masks, options.padding), options).EI;
}

}  // namespace vekta::instrument
