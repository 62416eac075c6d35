#include <gtest/gtest.h>

#include <cmath>

#include "convergence.hpp"
#include "geometry/reference_shape.hpp"
#include "geometry/surface_geometry.hpp"
#include "tolerances.hpp"

using namespace vekta::geometry;

namespace {

struct CurvatureError {
  double mean, gauss;
};

/// Max abs error of H and K on the ellipsoid (a,b,c) at N_E = 6, against the analytic
/// H = (a²+b²+c² - |x|²) / (2 a²b²c² h³), K = 1 / (a²b²c² h⁴), h² = Σ x_i²/a_i⁴.
CurvatureError curvature_error(const Eigen::Vector3d& axes, int nb) {
  const SurfaceMesh mesh(Topology::with_elements(6), nb);
  const Eigen::Matrix3Xd x = place_shape(mesh, ReferenceShape::ellipsoid(axes(0), axes(1), axes(2)),
                                         Eigen::Matrix3d::Identity());
  const SurfaceGeometry g = compute_geometry(mesh, x);
  const double abc2 = std::pow(axes.prod(), 2);
  CurvatureError err{0, 0};
  for (int k = 0; k < mesh.n_nodes(); ++k) {
    const Eigen::Vector3d p = x.col(k);
    const double h = std::sqrt((p.array().square() / axes.array().pow(4)).sum());
    const double H = (axes.squaredNorm() - p.squaredNorm()) / (2.0 * abc2 * h * h * h);
    const double K = 1.0 / (abc2 * std::pow(h, 4));
    err.mean = std::max(err.mean, std::abs(g.H(k) - H));
    err.gauss = std::max(err.gauss, std::abs(g.K(k) - K));
  }
  return err;
}

struct Case {
  Eigen::Vector3d axes;
  double min_rate;  // decades per added N_B, asserted
};

}  // namespace

// Dissertation Fig. 3.6: N_E = 6, N_B = 5..25, the curvature error decays exponentially.
TEST(Curvature, ExponentialDecayWithNB) {
  const std::vector<Case> cases = {{{1, 1, 1}, 0.5}, {{2, 1, 0.5}, 0.3}, {{4, 1, 0.25}, 0.15}};
  for (const Case& c : cases) {
    std::vector<double> n, e_mean, e_gauss;
    for (int nb = 5; nb <= 25; ++nb) {
      const CurvatureError e = curvature_error(c.axes, nb);
      n.push_back(nb);
      e_mean.push_back(e.mean);
      e_gauss.push_back(e.gauss);
    }
    // Fit above the round-off floor of second derivatives (~N_B^4 eps times the curvature).
    const double floor = 1e-9 * std::pow(c.axes.maxCoeff() / c.axes.minCoeff(), 2);
    const double rate_mean = vekta::testing::fitted_decay_rate(n, e_mean, floor);
    const double rate_gauss = vekta::testing::fitted_decay_rate(n, e_gauss, floor);
    RecordProperty("axes", std::to_string(c.axes(0)) + "," + std::to_string(c.axes(2)));
    std::printf(
        "ellipsoid (%g,%g,%g): H error %.2e (N_B=5) -> %.2e (N_B=25), rate %.3f "
        "decades/N_B; K rate %.3f\n",
        c.axes(0), c.axes(1), c.axes(2), e_mean.front(), e_mean.back(), rate_mean, rate_gauss);
    EXPECT_GT(rate_mean, c.min_rate);
    EXPECT_GT(rate_gauss, c.min_rate);
    EXPECT_LT(e_mean.back(), floor * 10);
  }
}

TEST(Curvature, SphereHasUnitMeanAndGaussianCurvature) {
  const SurfaceMesh mesh(Topology::with_elements(10), 16);
  const SurfaceGeometry g = compute_geometry(mesh, mesh.unit_sphere_nodes() * 2.0);
  // Sign convention: outward normal, H = +1/R. At N_B = 16 the error is ~1e-7 (Fig. 3.6 rate).
  EXPECT_LT((g.H.array() - 0.5).abs().maxCoeff(), vekta::tol::kSphereCurvatureNB16);
  EXPECT_LT((g.K.array() - 0.25).abs().maxCoeff(), vekta::tol::kSphereCurvatureNB16);
}
