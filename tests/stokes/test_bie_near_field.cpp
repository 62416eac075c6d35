// The BIE near field as an input (stokes/layer_potentials.hpp, NearField): a velocity computed
// with its own geometry's near field jumps where a target crosses the near distance; with a
// fixed near field it is continuous, which is what a time step's stages need.
#include <gtest/gtest.h>

#include <cstdio>

#include "stokes_fixtures.hpp"

using namespace vekta;

namespace {

// The unit sphere stretched to semi-axes (1 + s, 1, 1/(1 + s)).
Eigen::Matrix3Xd stretched(const Eigen::Matrix3Xd& sphere, double s) {
  const Eigen::Vector3d a(1.0 + s, 1.0, 1.0 / (1.0 + s));
  return a.asDiagonal() * sphere;
}

}  // namespace

TEST(NearField, PassingAGeometrysOwnNearFieldChangesNothing) {
  const geometry::SurfaceMesh mesh(geometry::Topology::with_elements(6), 8);
  stokes::BoundaryIntegralSolver solver(mesh);
  const Eigen::Matrix3Xd x = stretched(stokes_test::sphere_nodes(mesh), 0.7);
  const stokes::NearField near = solver.near_field(x);
  for (const double lambda : {1.0, 0.2}) {
    const stokes::BieResult a = solver.solve(x, x, stokes_test::shear_flow(), lambda, 0.5, nullptr);
    const stokes::BieResult b =
        solver.solve(x, x, stokes_test::shear_flow(), lambda, 0.5, nullptr, &near);
    EXPECT_EQ((a.u - b.u).cwiseAbs().maxCoeff(), 0.0) << "lambda " << lambda;
  }
}

TEST(NearField, AFixedNearFieldMakesTheVelocityContinuousWhereTheClassificationSwitches) {
  const geometry::SurfaceMesh mesh(geometry::Topology::with_elements(6), 8);
  // The fixed 10 x 6 Duffy rule of before issue 12: its jump at the switch (1.6e-7) stands well
  // above the fixed near field's; with the default sized rule the Duffy and regular rules agree
  // so closely there that both jumps are at the solver's tolerance (measured 1.7e-11 and 3.7e-11).
  stokes::BieOptions fixed_rule;
  fixed_rule.singular_radial = 10;
  fixed_rule.singular_angular = 6;
  stokes::BoundaryIntegralSolver solver(mesh, fixed_rule);
  const Eigen::Matrix3Xd sphere = stokes_test::sphere_nodes(mesh);
  // Stretching changes element sizes and node distances: find an s where the near field
  // switches, then close in on it by bisection.
  double lo = 0.0, hi = -1.0;
  const stokes::NearField at_zero = solver.near_field(stretched(sphere, lo));
  for (double s = 0.05; s <= 3.0; s += 0.05)
    if (!(solver.near_field(stretched(sphere, s)) == at_zero)) {
      hi = s;
      break;
    }
  ASSERT_GT(hi, 0.0) << "no switch of the near field found for s in (0, 3]";
  while (hi - lo > 1e-12) {
    const double mid = 0.5 * (lo + hi);
    (solver.near_field(stretched(sphere, mid)) == at_zero ? lo : hi) = mid;
  }
  const Eigen::Matrix3Xd x_lo = stretched(sphere, lo), x_hi = stretched(sphere, hi);
  const stokes::NearField near_lo = solver.near_field(x_lo);
  ASSERT_FALSE(near_lo == solver.near_field(x_hi));
  // The load is the position itself (smooth, not a pure normal load); λ = 1 is a direct
  // evaluation, so the jump is the single layer's alone.
  const auto u = [&](const Eigen::Matrix3Xd& x, const stokes::NearField* near) {
    return solver.solve(x, x, stokes_test::extension_flow(), 1.0, 0.5, nullptr, near).u;
  };
  const double own_jump = (u(x_hi, nullptr) - u(x_lo, nullptr)).cwiseAbs().maxCoeff();
  const double fixed_jump = (u(x_hi, &near_lo) - u(x_lo, &near_lo)).cwiseAbs().maxCoeff();
  std::printf(
      "[stokes] near field switches at s = %.12f: velocity jump %.3e with each geometry's own, "
      "%.3e "
      "with a fixed near field (ds = %.1e)\n",
      lo, own_jump, fixed_jump, hi - lo);
  EXPECT_LT(fixed_jump, 1e-9);              // continuous: the change is O(ds)
  EXPECT_GT(own_jump, 100.0 * fixed_jump);  // and there was a jump to remove
}

TEST(NearField, ANearFieldOfAnotherMeshIsRejected) {
  const geometry::SurfaceMesh mesh(geometry::Topology::with_elements(6), 8),
      other(geometry::Topology::with_elements(6), 6);
  stokes::BoundaryIntegralSolver solver(mesh), other_solver(other);
  const Eigen::Matrix3Xd x = stokes_test::sphere_nodes(mesh);
  const stokes::NearField wrong = other_solver.near_field(stokes_test::sphere_nodes(other));
  EXPECT_THROW(solver.solve(x, x, stokes_test::shear_flow(), 1.0, 0.5, nullptr, &wrong),
               std::invalid_argument);
}
