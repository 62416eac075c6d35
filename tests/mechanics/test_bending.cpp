// The bending energy E_b = 2κ ∫ (H - H_R)² dS (mechanics/membrane.hpp, Bending): its load term is
// the exact gradient of its discrete energy at interior, edge and corner copies; the reference
// shape and its rigid motions carry no bending load; the total force and torque vanish; and on
// a uniformly inflated sphere energy and load are the analytic 8πκ(R - 1)² and a uniform
// pressure 4κ(R - 1)/R² that resists the inflation, as the elastic load does.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <initializer_list>

#include "geometry/reference_shape.hpp"
#include "geometry/surface_geometry.hpp"
#include "mechanics/membrane.hpp"
#include "shapes.hpp"
#include "tolerances.hpp"

using namespace vekta::mechanics;
using namespace vekta::geometry;
using vekta::testing::bulged;
using vekta::testing::ellipsoid;

namespace {

/// The Evans-Fung cell at rest, in the a_eq length unit.
Eigen::Matrix3Xd erythrocyte(const SurfaceMesh& mesh) {
  return place_shape(
      mesh,
      ReferenceShape::erythrocyte(ShapeKind::biconcave, vekta::units::ErythrocyteLength::a_eq),
      Eigen::Matrix3d::Identity());
}

}  // namespace

TEST(Bending, LoadTermIsTheEnergyGradient) {
  const SurfaceMesh mesh(Topology::with_elements(6), 8);
  const ReferenceGeometry ref(mesh, ellipsoid(mesh, 1.0, 1.0, 1.0));
  const Eigen::Matrix3Xd x = bulged(mesh, ellipsoid(mesh, 1.2, 0.9, 0.8), 0.05);
  const Bending b{0.01};
  const Eigen::Matrix3Xd F = bending_nodal_force(mesh, ref, x, b);
  const double scale = F.cwiseAbs().maxCoeff();
  EXPECT_GT(scale, 1e-4);
  const double h = 1e-6;
  double worst = 0.0;
  for (const int node : {mesh.node(0, 3, 3), mesh.node(0, 0, 3), mesh.node(0, 7, 7),
                         mesh.node(1, 0, 0), mesh.node(3, 2, 5), mesh.node(5, 7, 1)})
    for (int r = 0; r < 3; ++r) {
      Eigen::Matrix3Xd xp = x, xm = x;
      xp(r, node) += h;
      xm(r, node) -= h;
      const double fd =
          (bending_energy(mesh, ref, xp, b) - bending_energy(mesh, ref, xm, b)) / (2 * h);
      worst = std::max(worst, std::abs(fd - F(r, node)));
    }
  EXPECT_LT(worst / scale, vekta::tol::kBendingGradient);
}

// The erythrocyte at rest: no energy and no force, bitwise (H = H_R at every copy); after a
// rigid rotation and translation, only round-off of the rotated derivatives.
TEST(Bending, ReferenceShapeAndItsRigidMotionsAreUnloaded) {
  const SurfaceMesh mesh(Topology::with_elements(10), 8);
  const Eigen::Matrix3Xd x_ref = erythrocyte(mesh);
  const ReferenceGeometry ref(mesh, x_ref);
  const Bending b{3.8e-3};
  EXPECT_EQ(bending_energy(mesh, ref, x_ref, b), 0.0);
  EXPECT_EQ(bending_nodal_force(mesh, ref, x_ref, b).cwiseAbs().maxCoeff(), 0.0);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  const Eigen::Matrix3Xd moved = (R * x_ref).colwise() + Eigen::Vector3d(0.3, -1.0, 2.0);
  EXPECT_LT(bending_energy(mesh, ref, moved, b), vekta::tol::kRigidBendingEnergy);
  EXPECT_LT(bending_nodal_force(mesh, ref, moved, b).cwiseAbs().maxCoeff(),
            vekta::tol::kRigidBendingForce);
}

// E_b depends on x only through rigid-motion invariants, so its gradient has no net force or
// torque, on any shape.
TEST(Bending, ExertsNoNetForceOrTorque) {
  const SurfaceMesh mesh(Topology::with_elements(10), 8);
  const Eigen::Matrix3Xd x_ref = erythrocyte(mesh);
  const ReferenceGeometry ref(mesh, x_ref);
  Eigen::Matrix3Xd x = bulged(mesh, x_ref, 0.08);
  x.row(0) *= 1.3;
  const Eigen::Matrix3Xd F = bending_nodal_force(mesh, ref, x, Bending{1.0});
  Eigen::Vector3d force = F.rowwise().sum(), torque = Eigen::Vector3d::Zero();
  for (Eigen::Index c = 0; c < x.cols(); ++c)
    torque += Eigen::Vector3d(x.col(c)).cross(Eigen::Vector3d(F.col(c)));
  const double scale = F.cwiseAbs().maxCoeff();
  EXPECT_GT(scale, 1e-2);
  EXPECT_LT(force.norm() / scale, vekta::tol::kBendingBalance);
  EXPECT_LT(torque.norm() / scale, vekta::tol::kBendingBalance);
}

// A unit reference sphere inflated to radius R: H = 1/R against H_R = 1, so E_b = 8πκ(R - 1)²,
// and the load (through compute_membrane_state, the elastic part subtracted) is the uniform
// normal traction dE/dR / (4πR²) = 4κ(R - 1)/R², outward for R > 1 like the elastic load. The
// energy is integrated to the interpolation error; the nodal load, a weak-form force divided by
// the lumped area, converges with N_B, most slowly at element corners (measured on N_E = 6 at
// R = 1.1: 0.17, 1.3e-2, 3.0e-3 of the pressure for N_B = 10, 12, 14).
TEST(Bending, InflatedSphereHasTheAnalyticEnergyAndPressure) {
  const double kappa = 0.02;
  const MembraneLaw law(LawKind::skalak, 1.0);
  double previous = 1.0;
  for (const int nb : {10, 12, 14}) {
    const SurfaceMesh mesh(Topology::with_elements(6), nb);
    const Eigen::Matrix3Xd unit = ellipsoid(mesh, 1.0, 1.0, 1.0);
    const ReferenceGeometry ref(mesh, unit);
    for (const double R : {1.1, 0.9}) {
      const Eigen::Matrix3Xd x = R * unit;
      const double E = bending_energy(mesh, ref, x, Bending{kappa});
      EXPECT_NEAR(E / (8 * M_PI * kappa * (R - 1) * (R - 1)), 1.0, vekta::tol::kSphereBending);
      const MembraneState elastic = compute_membrane_state(mesh, ref, x, law, 0.0);
      const MembraneState both = compute_membrane_state(mesh, ref, x, law, 0.0, {}, Bending{kappa});
      const double p = 4 * kappa * (R - 1) / (R * R);
      double worst = 0.0;
      bool resists = true;
      for (Eigen::Index c = 0; c < x.cols(); ++c) {
        const Eigen::Vector3d n = x.col(c).normalized();
        const Eigen::Vector3d load = both.load.col(c) - elastic.load.col(c);
        worst = std::max(worst, (load - p * n).norm() / std::abs(p));
        resists = resists && elastic.load.col(c).dot(n) * load.dot(n) > 0.0;
      }
      EXPECT_TRUE(resists) << "N_B = " << nb << ", R = " << R;
      if (R > 1.0) {
        EXPECT_LT(worst, 0.8 * previous) << "N_B = " << nb;  // converges
        previous = worst;
      }
      if (nb == 14) {
        EXPECT_LT(worst, vekta::tol::kSpherePressure);
      }
    }
  }
}
