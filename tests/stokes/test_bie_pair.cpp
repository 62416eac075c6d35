// Two densities at once: the paired layer potentials and the fused response solve
// (stokes/layer_potentials.hpp, BoundaryIntegralSolver::solve_with_response) against one density
// at a time, and GMRES driven a request at a time (stokes/gmres.hpp).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "geometry/reference_shape.hpp"
#include "geometry/surface_geometry.hpp"
#include "stokes/symmetry.hpp"
#include "stokes_fixtures.hpp"
#include "tolerances.hpp"

using namespace vekta;

namespace {

Eigen::Matrix3Xd erythrocyte(const geometry::SurfaceMesh& mesh) {
  return geometry::place_shape(mesh,
                               geometry::ReferenceShape::erythrocyte(
                                   geometry::ShapeKind::biconcave, units::ErythrocyteLength::a_eq),
                               geometry::tilt_in_shear_plane(20.0));
}

/// A smooth field that is not invariant under the shear symmetry: the arithmetic, not the
/// symmetry, is under test.
Eigen::Matrix3Xd field(const Eigen::Matrix3Xd& x, double phase) {
  Eigen::Matrix3Xd f(3, x.cols());
  for (Eigen::Index k = 0; k < x.cols(); ++k)
    f.col(k) << std::sin(phase + x(0, k)), std::cos(phase + 2 * x(1, k)), x(2, k) * x(0, k);
  return f;
}

/// Exact equality where the kernels are the AVX-512 intrinsics (the paired sums take the single
/// sums' products in their order); a few ulps where the compiler vectorises them.
double allowed(const Eigen::Matrix3Xd& ref) {
#if defined(__AVX512F__)
  (void)ref;
  return 0.0;
#else
  return tol::kPairedRoundOff * ref.cwiseAbs().maxCoeff();
#endif
}

double diff(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

}  // namespace

TEST(PairedLayers, EqualOneDensityAtATimeBitForBit) {
  const geometry::SurfaceMesh mesh(geometry::Topology::with_elements(10), 8);
  const Eigen::Matrix3Xd x = erythrocyte(mesh);
  const stokes::Symmetry sym = stokes::Symmetry::detect(mesh, x, stokes_test::shear_flow().grad);
  ASSERT_FALSE(sym.trivial());
  const stokes::QuadratureTables tables(mesh, stokes::BieOptions{});
  const Eigen::Matrix3Xd f = field(x, 0.3), g = field(x, 1.7);
  for (const stokes::Symmetry* s : {static_cast<const stokes::Symmetry*>(nullptr), &sym})
    for (const bool stored : {true, false}) {
      SCOPED_TRACE(::testing::Message() << "symmetry " << (s != nullptr) << ", stored " << stored);
      stokes::LayerPotentials lp(tables, s);
      lp.reset(x, stored);
      const int nt = lp.n_targets();
      Eigen::Matrix3Xd sf(3, nt), sg(3, nt), pf(3, nt), pg(3, nt);
      lp.single_layer(f, sf);
      lp.single_layer(g, sg);
      lp.single_layer_pair(f, g, pf, pg);
      EXPECT_LE(diff(pf, sf), allowed(sf));
      EXPECT_LE(diff(pg, sg), allowed(sg));
      EXPECT_GT(sf.cwiseAbs().maxCoeff(), 0.1);  // a real evaluation, not two zeros
      if (!stored) continue;                     // the double layer needs the stored geometry
      lp.double_layer(f, sf);
      lp.double_layer(g, sg);
      lp.double_layer_pair(f, g, pf, pg);
      EXPECT_LE(diff(pf, sf), allowed(sf));
      EXPECT_LE(diff(pg, sg), allowed(sg));
      EXPECT_GT(diff(pf, pg), 0.1);  // the two outputs are not one density's twice
    }
}

TEST(FusedResponse, EqualsTheSequentialSolvesAndAgreesOnceTheirRefreshesDiffer) {
  const geometry::SurfaceMesh mesh(geometry::Topology::with_elements(10), 6);
  const Eigen::Matrix3Xd x = erythrocyte(mesh);
  const stokes::LinearFlow flow = stokes_test::shear_flow();
  const stokes::Symmetry sym = stokes::Symmetry::detect(mesh, x, flow.grad);
  const Eigen::Matrix3Xd n = geometry::compute_first_order_geometry(mesh, x).n;
  const Eigen::Matrix3Xd load = 0.4 * n, dload = 1.3 * n;  // invariant, as the shape is
  for (const double lambda : {0.1, 1.0, 5.0})
    for (const stokes::Preconditioner prec :
         {stokes::Preconditioner::lu, stokes::Preconditioner::none}) {
      SCOPED_TRACE(::testing::Message()
                   << "lambda " << lambda << ", lu " << (prec == stokes::Preconditioner::lu));
      stokes::BieOptions fused, sequential;
      fused.preconditioner = sequential.preconditioner = prec;
      sequential.response = stokes::ResponseSolve::sequential;
      stokes::BoundaryIntegralSolver a(mesh, fused, &sym), b(mesh, sequential, &sym);
      const stokes::BiePair pa =
          a.solve_with_response(x, load, dload, flow, lambda, 1.5, nullptr, nullptr);
      const stokes::BiePair pb =
          b.solve_with_response(x, load, dload, flow, lambda, 1.5, nullptr, nullptr);
      // One geometry: a refactorisation between the sequential solves would factor the same
      // matrix, so the two paths take the same arithmetic.
      EXPECT_LE(diff(pa.u.u, pb.u.u), allowed(pb.u.u));
      EXPECT_LE(diff(pa.du.u, pb.du.u), allowed(pb.du.u));
      EXPECT_EQ(pa.u.iterations, pb.u.iterations);
      EXPECT_EQ(pa.du.iterations, pb.du.iterations);
      EXPECT_TRUE(pa.u.converged && pa.du.converged);
      if (lambda != 1.0) {  // both ran GMRES (one iteration each under the fresh, exact LU)
        EXPECT_GE(pa.u.iterations, 1);
        EXPECT_GE(pa.du.iterations, 1);
      }
      EXPECT_EQ(a.counters().solves, 2);
      // A later geometry, reusing each solver's preconditioner and start: equal to the
      // GMRES tolerance.
      const Eigen::Matrix3Xd x2 = x + 0.05 * flow.at(x);
      const Eigen::Matrix3Xd n2 = geometry::compute_first_order_geometry(mesh, x2).n;
      const stokes::BiePair qa =
          a.solve_with_response(x2, 0.4 * n2, 1.3 * n2, flow, lambda, 1.5, &pa.u.u, &pa.du.u);
      const stokes::BiePair qb =
          b.solve_with_response(x2, 0.4 * n2, 1.3 * n2, flow, lambda, 1.5, &pb.u.u, &pb.du.u);
      EXPECT_LE(diff(qa.u.u, qb.u.u), tol::kFusedAfterRefresh * qb.u.u.cwiseAbs().maxCoeff());
      EXPECT_LE(diff(qa.du.u, qb.du.u), tol::kFusedAfterRefresh * qb.du.u.cwiseAbs().maxCoeff());
    }
}

TEST(Gmres, RequestsInStepEqualSeparateSolvesIncludingRestarts) {
  // Two systems driven a request at a time, interleaved, against gmres() on each; a restart
  // length of 3 exercises the residual request between cycles.
  const int n = 12;
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(n, n), B = A;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      A(i, j) += 0.05 * std::sin(1.0 + i + 3 * j) + (i == j ? 0.1 * i : 0.0);
      B(i, j) += 0.04 * std::cos(2.0 + 2 * i + j);
    }
  const Eigen::VectorXd b1 = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0),
                        b2 = Eigen::VectorXd::LinSpaced(n, -1.0, 0.5);
  const auto opa = [&](const Eigen::VectorXd& v, Eigen::VectorXd& y) { y = A * v; };
  const auto opb = [&](const Eigen::VectorXd& v, Eigen::VectorXd& y) { y = B * v; };
  stokes::GmresWorkspace w1, w2, w3, w4;
  Eigen::VectorXd x1 = Eigen::VectorXd::Zero(n), x2 = 0.1 * b2;  // a zero and a warm start
  const stokes::GmresReport r1 = stokes::gmres(opa, nullptr, b1, x1, 1e-12, 3, 200, w1);
  const stokes::GmresReport r2 = stokes::gmres(opb, nullptr, b2, x2, 1e-12, 3, 200, w2);
  Eigen::VectorXd y1 = Eigen::VectorXd::Zero(n), y2 = 0.1 * b2;
  stokes::GmresSolve s1(nullptr, b1, y1, 1e-12, 3, 200, w3), s2(nullptr, b2, y2, 1e-12, 3, 200, w4);
  int steps = 0;
  for (;;) {
    const Eigen::VectorXd* v1 = s1.request();
    const Eigen::VectorXd* v2 = s2.request();
    if (!v1 && !v2) break;
    if (v1) {
      opa(*v1, s1.result());
      s1.deliver();
    }
    if (v2) {
      opb(*v2, s2.result());
      s2.deliver();
    }
    ASSERT_LT(++steps, 1000);
  }
  EXPECT_GT(r1.applications, r1.iterations);  // it restarted
  EXPECT_EQ(s1.report().iterations, r1.iterations);
  EXPECT_EQ(s1.report().applications, r1.applications);
  EXPECT_EQ(s2.report().iterations, r2.iterations);
  EXPECT_EQ(s2.report().applications, r2.applications);
  EXPECT_TRUE(s1.report().converged && s2.report().converged);
  EXPECT_EQ((y1 - x1).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((y2 - x2).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_LT((A * y1 - b1).norm() / b1.norm(), tol::kGmresRestarted);
}
