// Spectral convergence of the BIE solution with N_B (docs/method.md §5): Eshelby surface velocity
// of a spherical drop in planar extension at λ = 5 (exercises the single solve of the double
// layer), for N_E = 6 and 10. The fitted decay rate (decades per unit N_B) is asserted.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "convergence.hpp"
#include "stokes_fixtures.hpp"
#include "tolerances.hpp"

using namespace vekta;

namespace {

double eshelby_error(int n_elements, int n_b) {
  const geometry::SurfaceMesh mesh(geometry::Topology::with_elements(n_elements), n_b);
  stokes::BieOptions o;
  o.singular_radial = 14;  // above the default so that quadrature stays below discretization error
  o.singular_angular = 8;
  stokes::BoundaryIntegralSolver solver(mesh, o);
  const Eigen::Matrix3Xd x = stokes_test::sphere_nodes(mesh);
  const stokes::LinearFlow flow = stokes_test::extension_flow();
  const double lambda = 5.0;
  const Eigen::Matrix3Xd exact =
      (5.0 / (2.0 * lambda + 3.0)) * flow.grad * x;  // [BilbyEshelbyKundu1975]
  const Eigen::Matrix3Xd zero = Eigen::Matrix3Xd::Zero(3, x.cols());
  const stokes::BieResult r = solver.solve(x, zero, flow, lambda, 1.0, nullptr);
  return stokes_test::max_relative_error(r.u, exact);
}

void check_rate(int n_elements) {
  std::vector<double> nb, err;
  for (int n = 4; n <= 9; ++n) {
    nb.push_back(n);
    err.push_back(eshelby_error(n_elements, n));
    std::printf("[stokes] N_E %d N_B %d Eshelby extension error %.3e\n", n_elements, n, err.back());
  }
  const double rate = vekta::testing::fitted_decay_rate(nb, err);
  std::printf("[stokes] N_E %d fitted decay rate %.3f decades per N_B\n", n_elements, rate);
  EXPECT_GT(rate, tol::kStokesDecayRate);
}

}  // namespace

TEST(BieConvergence, EshelbyErrorDecaysExponentiallyWithNB_NE6) {
  check_rate(6);
}
TEST(BieConvergence, EshelbyErrorDecaysExponentiallyWithNB_NE10) {
  check_rate(10);
}
