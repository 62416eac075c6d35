#include <gtest/gtest.h>

#include "geometry/integrals.hpp"
#include "geometry/reference_shape.hpp"
#include "geometry/surface_geometry.hpp"
#include "geometry/surface_mesh.hpp"
#include "tolerances.hpp"

using namespace vekta::geometry;

TEST(Topology, ElementCounts) {
  EXPECT_EQ(Topology::with_elements(6).size(), 6);
  EXPECT_EQ(Topology::with_elements(10).size(), 10);
  EXPECT_EQ(Topology::with_elements(14).size(), 14);
  EXPECT_EQ(Topology::with_elements(18).size(), 18);
  for (int n : {6, 10, 14, 18}) EXPECT_TRUE(Topology::supported(n)) << n;
  EXPECT_EQ(Topology::element_counts(), "6, 10, 14 or 18");
  for (int n : {2, 5, 8, 12, 22}) {
    EXPECT_FALSE(Topology::supported(n)) << n;
    EXPECT_THROW(Topology::with_elements(n), std::invalid_argument) << n;
  }
}

TEST(Topology, GeneralSplitKeepsTheSurface) {
  // Splitting element 0 into 3 along eta: same area, more elements, still closed.
  Topology t = Topology::cube_sphere();
  t.split(0, 1, 3);
  ASSERT_EQ(t.size(), 8);
  const SurfaceMesh mesh(t, 12);
  const Eigen::Matrix3Xd x = mesh.unit_sphere_nodes();
  const SurfaceGeometry g = compute_first_order_geometry(mesh, x);
  EXPECT_NEAR(g.dS.sum(), 4.0 * M_PI, vekta::tol::kSplitSphereArea);
}

class TopologyByElements : public ::testing::TestWithParam<int> {};

TEST_P(TopologyByElements, EveryBoundaryNodeIsCoincidentAndGroupsAreConsistent) {
  const int ne = GetParam(), nb = 9;
  const SurfaceMesh mesh(Topology::with_elements(ne), nb);
  for (int e = 0; e < mesh.n_elements(); ++e)
    for (int j = 0; j < nb; ++j)
      for (int i = 0; i < nb; ++i) {
        const bool edge = i == 0 || j == 0 || i == nb - 1 || j == nb - 1;
        EXPECT_EQ(mesh.node_group()[static_cast<size_t>(mesh.node(e, i, j))] >= 0, edge)
            << "element " << e << " node " << i << "," << j;
      }
  // Each group holds nodes at one position, each from a distinct element.
  for (const auto& g : mesh.coincident_groups()) {
    ASSERT_GE(g.size(), 2u);
    EXPECT_LE(g.size(), 4u);
    std::set<int> elems;
    for (int k : g) {
      elems.insert(k / mesh.nodes_per_element());
      EXPECT_LT((mesh.unit_sphere_nodes().col(k) - mesh.unit_sphere_nodes().col(g[0])).norm(),
                1e-12);
    }
    EXPECT_EQ(elems.size(), g.size());
  }
}

TEST_P(TopologyByElements, NormalsPointOutwardAndSphereAreaIsExact) {
  const SurfaceMesh mesh(Topology::with_elements(GetParam()), 14);
  const Eigen::Matrix3Xd x = mesh.unit_sphere_nodes();
  const SurfaceGeometry g = compute_first_order_geometry(mesh, x);
  for (int k = 0; k < mesh.n_nodes(); ++k)
    EXPECT_NEAR(g.n.col(k).dot(x.col(k)), 1.0, vekta::tol::kSphereGeometryNB14);
  const VolumeMoments m = volume_moments(x, g);
  EXPECT_NEAR(m.area, 4.0 * M_PI, vekta::tol::kSphereGeometryNB14);
  EXPECT_NEAR(m.volume, 4.0 * M_PI / 3.0, vekta::tol::kSphereGeometryNB14);
  EXPECT_LT(m.centroid.norm(), vekta::tol::kSphereCentroid);
  EXPECT_LT((m.second_moment - Eigen::Matrix3d::Identity() / 5.0).norm(),
            vekta::tol::kSphereGeometryNB14);
}

TEST_P(TopologyByElements, AveragingCoincidentNodesRemovesSeededMismatch) {
  const SurfaceMesh mesh(Topology::with_elements(GetParam()), 8);
  Eigen::Matrix3Xd x = mesh.unit_sphere_nodes();
  EXPECT_LT(mesh.coincident_mismatch(x), 1e-14);
  for (int k = 0; k < mesh.n_nodes(); ++k) x.col(k) *= 1.0 + 1e-3 * std::sin(7.0 * k);
  EXPECT_GT(mesh.coincident_mismatch(x), 1e-4);
  mesh.average_coincident(x);
  EXPECT_LT(mesh.coincident_mismatch(x), 1e-15);
}

INSTANTIATE_TEST_SUITE_P(NE, TopologyByElements, ::testing::Values(6, 10, 14, 18));

TEST(Topology, TenElementsHaveTwoRowsOfFourAroundVorticity) {
  // N_E = 10: eight elements whose centres lie in the two half-spaces y > 0 and y < 0 at the
  // same |y|, plus the two caps on the y axis.
  const Topology t = Topology::with_elements(10);
  int caps = 0, upper = 0, lower = 0;
  for (int k = 0; k < t.size(); ++k) {
    const Eigen::Vector3d c = t.unit_sphere_point(k, 0.0, 0.0);
    if (std::abs(std::abs(c.y()) - 1.0) < 1e-12)
      ++caps;
    else if (c.y() > 0.1)
      ++upper;
    else if (c.y() < -0.1)
      ++lower;
  }
  EXPECT_EQ(caps, 2);
  EXPECT_EQ(upper, 4);
  EXPECT_EQ(lower, 4);
}
