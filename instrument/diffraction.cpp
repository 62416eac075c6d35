#include "instrument/diffraction.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vekta::instrument {
namespace {

/// Radius (in bins) along direction (c, s) where the intensity first falls to `target`:
/// march in quarter bins, then bisect on the bilinear interpolant.
double contour_radius(const optics::DiffractionPattern& p, double c, double s, double target) {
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

DiffractionEllipse fit_diffraction_ellipse(const optics::DiffractionPattern& pattern,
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

double diffraction_ei(const std::vector<optics::Mask>& masks, const DiffractionOptions& options) {
  return fit_diffraction_ellipse(optics::diffraction_pattern(masks, options.padding), options).EI;
}

}  // namespace vekta::instrument
