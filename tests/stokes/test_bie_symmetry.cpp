// Mirror symmetry of the BIE (stokes/symmetry.hpp): detection, and the reduced solve against
// the full one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "geometry/reference_shape.hpp"
#include "geometry/surface_geometry.hpp"
#include "stokes/symmetry.hpp"
#include "stokes_fixtures.hpp"
#include "tolerances.hpp"

using namespace vekta;

namespace {

Eigen::Matrix3Xd erythrocyte(const geometry::SurfaceMesh& mesh, double tilt_deg) {
  return geometry::place_shape(mesh,
                               geometry::ReferenceShape::erythrocyte(
                                   geometry::ShapeKind::biconcave, units::ErythrocyteLength::a_eq),
                               geometry::tilt_in_shear_plane(tilt_deg));
}

/// The full near field whose pairs are the images of the representatives' pairs: the
/// classification of the symmetric solve, seen from every node.
stokes::NearField expanded_near_field(const stokes::Symmetry& sym, const stokes::NearField& reduced,
                                      int nn) {
  const int n = sym.n_nodes();
  std::vector<std::vector<stokes::NearPair>> per_node(static_cast<size_t>(n));
  for (int r = 0; r < sym.n_representatives(); ++r) {
    const int rep = sym.representatives()[static_cast<size_t>(r)];
    for (int g = 0; g < sym.order(); ++g) {
      const int node = sym.image(g, rep);
      if (!per_node[static_cast<size_t>(node)].empty()) continue;
      for (int k = reduced.pair_begin[static_cast<size_t>(r)];
           k < reduced.pair_begin[static_cast<size_t>(r) + 1]; ++k) {
        const stokes::NearPair& p = reduced.pairs[static_cast<size_t>(k)];
        const int img = sym.image(g, p.element * nn + p.centre);
        per_node[static_cast<size_t>(node)].push_back({img / nn, img % nn});
      }
      std::sort(per_node[static_cast<size_t>(node)].begin(),
                per_node[static_cast<size_t>(node)].end(),
                [](const stokes::NearPair& a, const stokes::NearPair& b) {
                  return a.element < b.element;
                });
    }
  }
  stokes::NearField out;
  out.pair_begin.assign(1, 0);
  for (const auto& p : per_node) {
    out.pairs.insert(out.pairs.end(), p.begin(), p.end());
    out.pair_begin.push_back(static_cast<int>(out.pairs.size()));
  }
  return out;
}

}  // namespace

TEST(Symmetry, ShearOfATiltedCellHasFourElementsOnEveryTopology) {
  for (const int ne : {6, 10, 14, 18}) {
    const geometry::SurfaceMesh mesh(geometry::Topology::with_elements(ne), 6);
    const stokes::Symmetry s =
        stokes::Symmetry::detect(mesh, erythrocyte(mesh, 20.0), stokes_test::shear_flow().grad);
    EXPECT_EQ(s.order(), 4) << "N_E = " << ne;
    EXPECT_EQ(s.name(), "m_y, C2y, inversion");
    // Orbits of at most four nodes: a quarter of the nodes, plus those on a mirror or axis.
    EXPECT_GE(4 * s.n_representatives(), mesh.n_nodes());
    EXPECT_LT(s.n_representatives(), mesh.n_nodes() / 3);
    // Expanding the representatives reproduces an invariant field exactly.
    const Eigen::Matrix3Xd x = erythrocyte(mesh, 20.0);
    Eigen::Matrix3Xd reduced(3, s.n_representatives()), back(3, mesh.n_nodes());
    s.restrict_to(x, reduced);
    s.expand(reduced, back);
    EXPECT_LT((back - x).cwiseAbs().maxCoeff(), tol::kSymmetryShape);
    EXPECT_LT(s.asymmetry(x), tol::kSymmetryShape);
  }
}

TEST(Symmetry, ExtensionOfACentredSphereHasEightAndABrokenShapeFewer) {
  const geometry::SurfaceMesh mesh(geometry::Topology::with_elements(10), 7);
  const Eigen::Matrix3Xd sphere = stokes_test::sphere_nodes(mesh);
  const stokes::Symmetry ext =
      stokes::Symmetry::detect(mesh, sphere, stokes_test::extension_flow().grad);
  EXPECT_EQ(ext.order(), 8);
  EXPECT_GE(8 * ext.n_representatives(), mesh.n_nodes());
  // A disc tilted about x keeps only the mirror x -> -x... and nothing that shear needs.
  const Eigen::Matrix3d tilt_x =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3Xd tilted =
      geometry::place_shape(mesh,
                            geometry::ReferenceShape::erythrocyte(geometry::ShapeKind::biconcave,
                                                                  units::ErythrocyteLength::a_eq),
                            tilt_x);
  const stokes::Symmetry shear =
      stokes::Symmetry::detect(mesh, tilted, stokes_test::shear_flow().grad);
  EXPECT_EQ(shear.order(), 2);  // the inversion only
  EXPECT_EQ(shear.name(), "inversion");
  // A shape shifted off every mirror plane has no symmetry at all.
  const Eigen::Matrix3Xd shifted = sphere.colwise() + Eigen::Vector3d(0.1, 0.1, 0.1);
  EXPECT_TRUE(stokes::Symmetry::detect(mesh, shifted, stokes_test::shear_flow().grad).trivial());
}

TEST(Symmetry, SolverRejectsAFieldThatBreaksIt) {
  const geometry::SurfaceMesh mesh(geometry::Topology::with_elements(10), 6);
  const Eigen::Matrix3Xd x = erythrocyte(mesh, 20.0);
  const stokes::Symmetry s = stokes::Symmetry::detect(mesh, x, stokes_test::shear_flow().grad);
  stokes::BoundaryIntegralSolver solver(mesh, {}, &s);
  Eigen::Matrix3Xd load = Eigen::Matrix3Xd::Zero(3, mesh.n_nodes());
  load(1, 0) = 1.0;  // a y-force at one node only: a state's failure (the run's exit 3)
  EXPECT_THROW(solver.solve(x, load, stokes_test::shear_flow(), 0.1, 1.0, nullptr),
               stokes::SymmetryBroken);
  // a flow without the symmetry is the caller's error
  stokes::LinearFlow xy_shear;  // u = (y, 0, 0): not invariant under y -> -y
  xy_shear.grad(0, 1) = 1.0;
  EXPECT_THROW(solver.solve(x, 0.0 * load, xy_shear, 0.1, 1.0, nullptr), std::invalid_argument);
}

// The area constraint's response load is a difference quotient (f(α + h) − f(α)) / h, whose
// round-off is that of the loads over h: judged against its own size it would fail the symmetry
// check at high tension (the tension-form prestress at Ca 110 did, at t = 0.0005, with the shape
// symmetric to 1e-23). At the loads' scale the same field passes; the load itself is still judged
// at its own.
TEST(Symmetry, ResponseLoadIsJudgedAtTheScaleOfTheLoadsItIsAQuotientOf) {
  const geometry::SurfaceMesh mesh(geometry::Topology::with_elements(10), 6);
  const Eigen::Matrix3Xd x = erythrocyte(mesh, 20.0);
  const stokes::Symmetry s = stokes::Symmetry::detect(mesh, x, stokes_test::shear_flow().grad);
  ASSERT_FALSE(s.trivial());
  stokes::BoundaryIntegralSolver solver(mesh, {}, &s);
  const Eigen::Matrix3Xd load = 1000.0 * x;  // invariant, as the shape is
  Eigen::Matrix3Xd dload = x;
  dload(1, 0) += 1e-4;  // round-off of 1000 |x| / 1e-6 in size, far above 1e-6 of |dload|
  const stokes::LinearFlow flow = stokes_test::shear_flow();
  constexpr double kStep = 1e-6;
  const double scale = 2.0 * load.cwiseAbs().maxCoeff() / kStep;
  EXPECT_THROW(solver.solve_with_response(x, load, dload, flow, 0.1, 1.0, nullptr, nullptr),
               stokes::SymmetryBroken);
  stokes::BiePair pair;
  EXPECT_NO_THROW(pair = solver.solve_with_response(x, load, dload, flow, 0.1, 1.0, nullptr,
                                                    nullptr, nullptr, scale));
  EXPECT_TRUE(pair.u.converged);
  EXPECT_TRUE(pair.du.converged);
  // The scale is the response's only: the same defect in the load itself still fails.
  Eigen::Matrix3Xd broken = load;
  broken(1, 0) += 1.0;
  EXPECT_THROW(
      solver.solve_with_response(x, broken, x, flow, 0.1, 1.0, nullptr, nullptr, nullptr, scale),
      stokes::SymmetryBroken);
}

namespace {

/// The symmetric and the full solve of one scene, with the same (expanded) near field and a
/// GMRES tolerance near round-off, so that both are the exact discrete solution.
double symmetric_against_full(int ne, int nb, const Eigen::Matrix3Xd& x,
                              const stokes::LinearFlow& flow, double lambda,
                              stokes::Preconditioner preconditioner) {
  const geometry::SurfaceMesh mesh(geometry::Topology::with_elements(ne), nb);
  const stokes::Symmetry s = stokes::Symmetry::detect(mesh, x, flow.grad);
  EXPECT_FALSE(s.trivial());
  stokes::BieOptions o;
  o.gmres_tolerance = 1e-14;
  o.gmres_max_iterations = 200;
  o.preconditioner = preconditioner;
  stokes::BoundaryIntegralSolver sym(mesh, o, &s), full(mesh, o);
  const Eigen::Matrix3Xd load = 0.4 * geometry::compute_first_order_geometry(mesh, x).n;
  const stokes::NearField reduced = sym.near_field(x);
  const stokes::NearField expanded = expanded_near_field(s, reduced, mesh.nodes_per_element());
  const stokes::BieResult a = sym.solve(x, load, flow, lambda, 0.7, nullptr, &reduced);
  const stokes::BieResult b = full.solve(x, load, flow, lambda, 0.7, nullptr, &expanded);
  EXPECT_TRUE(a.converged && b.converged);
  std::printf("[stokes] symmetric vs full (%d,%d) lambda %g: %d / %d iterations, difference %.2e\n",
              ne, nb, lambda, a.iterations, b.iterations,
              stokes_test::max_relative_error(a.u, b.u));
  return stokes_test::max_relative_error(a.u, b.u);
}

}  // namespace

TEST(Symmetry, ReducedSolveEqualsFullSolve) {
  const stokes::LinearFlow shear = stokes_test::shear_flow(), ext = stokes_test::extension_flow();
  for (const int ne : {6, 10, 14, 18}) {
    const geometry::SurfaceMesh mesh(geometry::Topology::with_elements(ne), 6);
    const Eigen::Matrix3Xd cell = erythrocyte(mesh, 20.0);
    const Eigen::Matrix3Xd ellipsoid = geometry::place_shape(
        mesh, geometry::ReferenceShape::ellipsoid(1.3, 1.0, 0.8), Eigen::Matrix3d::Identity());
    for (const double lambda : {1.0, 0.1}) {
      EXPECT_LT(symmetric_against_full(ne, 6, cell, shear, lambda, stokes::Preconditioner::lu),
                tol::kSymmetrySolve);
      EXPECT_LT(symmetric_against_full(ne, 6, ellipsoid, ext, lambda, stokes::Preconditioner::none),
                tol::kSymmetrySolve);
    }
  }
}
