// The C0 interior ("hinge") penalty E_h = (k/2) ∫_edges (|[[n]]| - |[[N]]|)² dS_ref (or, from a
// flat edge, (k/2) ∫ |[[n]]|²): its load term is the exact gradient of its energy in both forms,
// it vanishes where the normal is continuous, and on the reference shape when measured from it,
// it is unchanged by a rigid rotation, and it pushes a seeded kink back (the energy falls along
// the force).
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

/// The largest difference between the penalty's nodal force and central differences (h = 1e-6)
/// of its energy, over the three coordinates of `nodes`.
double gradient_error(const SurfaceMesh& mesh, const ReferenceGeometry& ref,
                      const Eigen::Matrix3Xd& x, const HingePenalty& k,
                      std::initializer_list<int> nodes) {
  const Eigen::Matrix3Xd F = hinge_nodal_force(mesh, ref, x, k);
  const double h = 1e-6;
  double worst = 0.0;
  for (int node : nodes)
    for (int r = 0; r < 3; ++r) {
      Eigen::Matrix3Xd xp = x, xm = x;
      xp(r, node) += h;
      xm(r, node) -= h;
      const double fd = (hinge_energy(mesh, ref, xp, k) - hinge_energy(mesh, ref, xm, k)) / (2 * h);
      worst = std::max(worst, std::abs(fd - F(r, node)));
    }
  return worst;
}

}  // namespace

TEST(HingePenalty, LoadTermIsTheEnergyGradient) {
  const SurfaceMesh mesh(Topology::with_elements(6), 8);
  const ReferenceGeometry ref(mesh, ellipsoid(mesh, 1.0, 1.0, 1.0));
  const Eigen::Matrix3Xd x = bulged(mesh, ellipsoid(mesh, 1.2, 0.9, 0.8), 0.05);
  for (const bool from_rest : {true, false}) {
    const HingePenalty k{0.3, from_rest};
    const double scale = hinge_nodal_force(mesh, ref, x, k).cwiseAbs().maxCoeff();
    const double worst = gradient_error(mesh, ref, x, k,
                                        {mesh.node(0, 0, 3), mesh.node(0, 2, 0), mesh.node(1, 0, 0),
                                         mesh.node(3, 7, 4), mesh.node(0, 3, 3)});
    EXPECT_GT(scale, 1e-3);  // the kink is felt
    EXPECT_LT(worst / scale, vekta::tol::kHingeGradient);
  }
}

TEST(HingePenalty, VanishesOnASmoothSurfaceAndResistsAKink) {
  const SurfaceMesh mesh(Topology::with_elements(6), 12);
  const ReferenceGeometry ref(mesh, ellipsoid(mesh, 1.0, 1.0, 1.0));
  const Eigen::Matrix3Xd smooth = ellipsoid(mesh, 1.2, 0.9, 0.8);
  // The normals of the exact shape's interpolant agree across edges to its truncation error
  // (~1e-6 at N_B = 12, so E_h ~ 1e-12; measured 1.8e-12), against 1e-4 for the seeded kink.
  for (const bool from_rest : {true, false}) {
    const HingePenalty k{1.0, from_rest};
    EXPECT_LT(hinge_energy(mesh, ref, smooth, k), 1e-10);
    const Eigen::Matrix3Xd x = bulged(mesh, smooth, 0.05);
    const double e0 = hinge_energy(mesh, ref, x, k);
    EXPECT_GT(e0, 1e-4);
    // A small step against the summed gradient (along the force the penalty exerts) lowers it.
    Eigen::Matrix3Xd F = hinge_nodal_force(mesh, ref, x, k);
    mesh.average_coincident(F);  // mean of the copies: the same move for every copy
    const double step = 1e-4 * e0 / F.squaredNorm();
    EXPECT_LT(hinge_energy(mesh, ref, x - step * F, k), e0);
  }
}

// A reference shape with kinks of its own (element 0 bulged, jumps of order 0.1 at its edges):
// measured from the reference, the penalty has no energy and exerts no force there, bitwise, and
// none after a rigid rotation; measured from a flat edge it loads the reference's own kinks.
TEST(HingePenalty, MeasuredFromTheReferenceLeavesItAndItsRotationsUnloaded) {
  const SurfaceMesh mesh(Topology::with_elements(6), 8);
  const Eigen::Matrix3Xd x_ref = bulged(mesh, ellipsoid(mesh, 1.2, 0.9, 0.8), 0.1);
  const ReferenceGeometry ref(mesh, x_ref);
  const HingePenalty rest{1.0, true}, flat{1.0, false};
  EXPECT_EQ(hinge_energy(mesh, ref, x_ref, rest), 0.0);
  EXPECT_EQ(hinge_nodal_force(mesh, ref, x_ref, rest).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT(hinge_energy(mesh, ref, x_ref, flat), 1e-4);
  EXPECT_GT(hinge_nodal_force(mesh, ref, x_ref, flat).cwiseAbs().maxCoeff(), 1e-3);
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()) *
                             Eigen::AngleAxisd(-1.1, Eigen::Vector3d::UnitZ()))
                                .toRotationMatrix();
  const Eigen::Matrix3Xd turned = R * x_ref;
  EXPECT_LT(hinge_energy(mesh, ref, turned, rest), vekta::tol::kRotatedHingeEnergy);
  EXPECT_LT(hinge_nodal_force(mesh, ref, turned, rest).cwiseAbs().maxCoeff(),
            vekta::tol::kRotatedHingeForce);
  // A further kink costs energy from there, and the force is its gradient where the reference's
  // own signed folds are far from 0.
  const Eigen::Matrix3Xd x = bulged(mesh, x_ref, 0.05);
  EXPECT_GT(hinge_energy(mesh, ref, x, rest), 1e-5);
  const double worst = gradient_error(
      mesh, ref, x, rest,
      {mesh.node(0, 0, 3), mesh.node(0, 7, 7), mesh.node(1, 0, 0), mesh.node(0, 3, 3)});
  EXPECT_LT(worst / hinge_nodal_force(mesh, ref, x, rest).cwiseAbs().maxCoeff(),
            vekta::tol::kHingeGradient);
}
