#include "analysis/equivalent_ellipsoid.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

namespace vekta::analysis {

EquivalentEllipsoid equivalent_ellipsoid(const Eigen::Matrix3d& second_moment) {
  EquivalentEllipsoid e;
  const Eigen::Matrix3d Q = 5.0 * second_moment;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(Q);  // ascending eigenvalues
  const Eigen::Vector3d ev = eig.eigenvalues().cwiseMax(0.0);
  e.S = std::sqrt(ev(0));
  e.W = std::sqrt(ev(1));
  e.L = std::sqrt(ev(2));
  e.axes.col(0) = eig.eigenvectors().col(2);
  e.axes.col(1) = eig.eigenvectors().col(1);
  e.axes.col(2) = eig.eigenvectors().col(0);
  e.D = (e.L - e.S) / (e.L + e.S);

  // Inclination in the shear plane: the major axis of the xz block of Q, i.e. of the ellipse
  // the equivalent ellipsoid projects onto the xz plane, folded into (-90°, 90°]. It equals
  // the inclination of the L axis whenever one axis lies along y (tank-treading in shear), and
  // stays defined for the oblate rest disc, whose L axis is degenerate (L = W).
  Eigen::Matrix2d Qxz;
  Qxz << Q(0, 0), Q(0, 2), Q(2, 0), Q(2, 2);
  e.phi_deg = 0.5 * std::atan2(2.0 * Qxz(0, 1), Qxz(0, 0) - Qxz(1, 1)) * 180.0 / std::numbers::pi;

  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig2(Q.topLeftCorner<2, 2>());
  e.B_xy = std::sqrt(std::max(0.0, eig2.eigenvalues()(0)));
  e.L_xy = std::sqrt(std::max(0.0, eig2.eigenvalues()(1)));
  e.D_xy = (e.L_xy - e.B_xy) / (e.L_xy + e.B_xy);
  return e;
}

}  // namespace vekta::analysis
