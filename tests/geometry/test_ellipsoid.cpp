#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>

#include "analysis/shape_diagnostics.hpp"
#include "geometry/reference_shape.hpp"
#include "tolerances.hpp"

using namespace vekta;
using namespace vekta::geometry;

namespace {

/// Analytic xy-projection semi-axes of the solid ellipsoid R diag(a²) R^T.
std::pair<double, double> projected_axes(const Eigen::Vector3d& axes, const Eigen::Matrix3d& R) {
  const Eigen::Matrix3d Q = R * axes.array().square().matrix().asDiagonal() * R.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(Q.topLeftCorner<2, 2>());
  return {std::sqrt(eig.eigenvalues()(1)), std::sqrt(eig.eigenvalues()(0))};
}

}  // namespace

TEST(EquivalentEllipsoid, TiltedEllipsoidInShearPlane) {
  const Eigen::Vector3d axes(2.0, 1.0, 0.5);
  const SurfaceMesh mesh(Topology::with_elements(10), 18);
  const Eigen::Matrix3d R = tilt_in_shear_plane(20.0);
  const Eigen::Matrix3Xd x = place_shape(mesh, ReferenceShape::ellipsoid(2.0, 1.0, 0.5), R);
  const analysis::ShapeDiagnostics d = analysis::shape_diagnostics(mesh, x);
  const auto& e = d.ellipsoid;
  EXPECT_NEAR(e.L, 2.0, tol::kEllipsoidExact);
  EXPECT_NEAR(e.W, 1.0, tol::kEllipsoidExact);
  EXPECT_NEAR(e.S, 0.5, tol::kEllipsoidExact);
  EXPECT_NEAR(e.D, 1.5 / 2.5, tol::kEllipsoidExact);
  EXPECT_NEAR(e.phi_deg, 20.0, tol::kEllipsoidAngleDeg);
  // Projection of a y-axis rotation: semi-axes b and sqrt(a² cos² + c² sin²).
  const double phi = 20.0 * M_PI / 180.0;
  const double lx =
      std::sqrt(4.0 * std::cos(phi) * std::cos(phi) + 0.25 * std::sin(phi) * std::sin(phi));
  EXPECT_NEAR(e.L_xy, lx, tol::kEllipsoidExact);
  EXPECT_NEAR(e.B_xy, 1.0, tol::kEllipsoidExact);
  EXPECT_NEAR(e.D_xy, (lx - 1.0) / (lx + 1.0), tol::kEllipsoidExact);
}

TEST(EquivalentEllipsoid, GenerallyRotatedEllipsoidProjection) {
  const Eigen::Vector3d axes(1.7, 1.2, 0.6);
  const SurfaceMesh mesh(Topology::with_elements(6), 18);
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-0.7, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  const Eigen::Matrix3Xd x =
      place_shape(mesh, ReferenceShape::ellipsoid(axes(0), axes(1), axes(2)), R);
  const Eigen::Matrix3Xd shifted = x.colwise() + Eigen::Vector3d(0.3, -0.2, 0.1);
  const analysis::ShapeDiagnostics d = analysis::shape_diagnostics(mesh, shifted);
  const auto [lxy, bxy] = projected_axes(axes, R);
  EXPECT_NEAR(d.ellipsoid.L, 1.7, tol::kEllipsoidExact);
  EXPECT_NEAR(d.ellipsoid.W, 1.2, tol::kEllipsoidExact);
  EXPECT_NEAR(d.ellipsoid.S, 0.6, tol::kEllipsoidExact);
  EXPECT_NEAR(d.ellipsoid.L_xy, lxy, tol::kEllipsoidExact);
  EXPECT_NEAR(d.ellipsoid.B_xy, bxy, tol::kEllipsoidExact);
  EXPECT_NEAR(d.ellipsoid.D_xy, (lxy - bxy) / (lxy + bxy), tol::kEllipsoidExact);
  EXPECT_NEAR((d.centroid - Eigen::Vector3d(0.3, -0.2, 0.1)).norm(), 0.0, tol::kEllipsoidExact);
  EXPECT_NEAR(d.volume, 4.0 / 3.0 * M_PI * axes.prod(), tol::kEllipsoidExact);
}
