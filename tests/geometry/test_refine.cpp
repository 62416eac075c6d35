#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "analysis/shape_diagnostics.hpp"
#include "geometry/reference_shape.hpp"
#include "geometry/refine.hpp"
#include "tolerances.hpp"

using namespace vekta;
using namespace vekta::geometry;

namespace {
Eigen::Matrix3Xd cell_on(const SurfaceMesh& mesh) {
  const ReferenceShape shape =
      ReferenceShape::erythrocyte(ShapeKind::biconcave, units::ErythrocyteLength::a_eq);
  return place_shape(mesh, shape, tilt_in_shear_plane(20.0));
}
}  // namespace

// The interpolant of N_B = 6 is a polynomial of degree 5 per element: on N_B = 10 it is held
// exactly, so sampling it back at the N_B = 6 nodes returns the original nodes to round-off.
TEST(InterpolateToMesh, RefiningAndCoarseningBackIsTheIdentity) {
  const SurfaceMesh coarse(Topology::with_elements(10), 6), fine(Topology::with_elements(10), 10);
  const Eigen::Matrix3Xd x = cell_on(coarse);
  const Eigen::Matrix3Xd up = interpolate_to_mesh(coarse, x, fine);
  ASSERT_EQ(up.cols(), fine.n_nodes());
  const Eigen::Matrix3Xd back = interpolate_to_mesh(fine, up, coarse);
  std::printf("round trip %.2e\n", (back - x).cwiseAbs().maxCoeff());
  EXPECT_LT((back - x).cwiseAbs().maxCoeff(), tol::kRefineRoundTrip);
}

// The refined cell keeps the coarse interpolant's area and volume (the same surface, sampled
// more finely), and lies within the coarse interpolation error of the exact cell.
TEST(InterpolateToMesh, RefinedCellIsTheCoarseSurface) {
  const SurfaceMesh coarse(Topology::with_elements(10), 8), fine(Topology::with_elements(10), 12);
  const Eigen::Matrix3Xd x = cell_on(coarse);
  const Eigen::Matrix3Xd up = interpolate_to_mesh(coarse, x, fine);
  const analysis::ShapeDiagnostics dc = analysis::shape_diagnostics(coarse, x);
  const analysis::ShapeDiagnostics df = analysis::shape_diagnostics(fine, up);
  const analysis::ShapeDiagnostics de = analysis::shape_diagnostics(fine, cell_on(fine));
  std::printf(
      "area %.2e, volume %.2e, nodes to the exact cell %.2e, volume to the exact cell's %.2e\n",
      df.area / dc.area - 1.0, df.volume / dc.volume - 1.0,
      (up - cell_on(fine)).cwiseAbs().maxCoeff(), df.volume / de.volume - 1.0);
  EXPECT_NEAR(df.area / dc.area, 1.0, tol::kRefineSameSurface);
  EXPECT_NEAR(df.volume / dc.volume, 1.0, tol::kRefineSameSurface);
  EXPECT_LT((up - cell_on(fine)).cwiseAbs().maxCoeff(), tol::kRefineInterpolation);
  EXPECT_NEAR(df.volume / de.volume, 1.0, tol::kRefineExactVolume);
}

TEST(InterpolateToMesh, MismatchedMeshesAreRejected) {
  const SurfaceMesh a(Topology::with_elements(10), 6), b(Topology::with_elements(6), 8);
  EXPECT_THROW(interpolate_to_mesh(a, cell_on(a), b), std::invalid_argument);
  EXPECT_THROW(interpolate_to_mesh(a, Eigen::Matrix3Xd::Zero(3, 7), a), std::invalid_argument);
}

TEST(InterpolateDisplacementToMesh, RestShapesOfTheWrongSizeAreRejected) {
  const SurfaceMesh a(Topology::with_elements(10), 6), b(Topology::with_elements(10), 8);
  const Eigen::Matrix3Xd xa = cell_on(a), xb = cell_on(b);
  EXPECT_NO_THROW(interpolate_displacement_to_mesh(a, xa, xa, b, xb));
  EXPECT_THROW(interpolate_displacement_to_mesh(a, xa, xb, b, xb), std::invalid_argument);
  EXPECT_THROW(interpolate_displacement_to_mesh(a, xa, xa, b, xa), std::invalid_argument);
}
