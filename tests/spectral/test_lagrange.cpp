#include <gtest/gtest.h>

#include <cmath>

#include "spectral/lagrange.hpp"
#include "spectral/quadrature.hpp"
#include "tolerances.hpp"

using namespace vekta;

namespace {
// p(x) = sum_k c_k x^k with c_k = 1/(k+1), degree d, and its derivative.
double poly(double x, int d) {
  double s = 0;
  for (int k = 0; k <= d; ++k) s += std::pow(x, k) / (k + 1.0);
  return s;
}
double dpoly(double x, int d) {
  double s = 0;
  for (int k = 1; k <= d; ++k) s += k * std::pow(x, k - 1) / (k + 1.0);
  return s;
}
}  // namespace

TEST(LagrangeBasis, InterpolatesPolynomialsOfDegreeBelowNExactly) {
  for (int n : {4, 8, 12, 16, 25}) {
    const spectral::LagrangeBasis basis(spectral::gauss_lobatto_legendre(n).nodes);
    const Eigen::VectorXd y = Eigen::VectorXd::LinSpaced(37, -1.0, 1.0);
    const Eigen::MatrixXd L = basis.interpolation_matrix(y);
    Eigen::VectorXd f(n);
    for (int i = 0; i < n; ++i) f(i) = poly(basis.nodes()(i), n - 1);
    const Eigen::VectorXd fy = L * f;
    for (Eigen::Index k = 0; k < y.size(); ++k)
      EXPECT_NEAR(fy(k), poly(y(k), n - 1), tol::kPolyInterpolation);
  }
}

TEST(LagrangeBasis, DifferentiatesPolynomialsExactly) {
  for (int n : {4, 8, 12, 16, 25}) {
    const spectral::LagrangeBasis basis(spectral::gauss_lobatto_legendre(n).nodes);
    const Eigen::MatrixXd D = basis.differentiation_matrix();
    Eigen::VectorXd f(n), df(n);
    for (int i = 0; i < n; ++i) {
      f(i) = poly(basis.nodes()(i), n - 1);
      df(i) = dpoly(basis.nodes()(i), n - 1);
    }
    EXPECT_LT((D * f - df).cwiseAbs().maxCoeff(), tol::kPolyDerivative) << "n = " << n;
    // Derivative at off-node points.
    const Eigen::VectorXd y = Eigen::VectorXd::LinSpaced(11, -0.95, 0.95);
    const Eigen::VectorXd dy = basis.derivative_matrix(y) * f;
    for (Eigen::Index k = 0; k < y.size(); ++k)
      EXPECT_NEAR(dy(k), dpoly(y(k), n - 1), tol::kPolyDerivative);
  }
}

TEST(LagrangeBasis, DerivativeOfAnalyticFunctionConvergesExponentially) {
  // f = exp(sin(2x)), analytic in a strip about [-1,1]: the max error of D f must fall by a
  // fixed number of decades per added node (measured: 0.41).
  std::vector<double> errs;
  const std::vector<int> ns = {6, 8, 10, 12, 14, 16};
  for (int n : ns) {
    const spectral::LagrangeBasis basis(spectral::gauss_lobatto_legendre(n).nodes);
    Eigen::VectorXd f(n), df(n);
    for (int i = 0; i < n; ++i) {
      const double x = basis.nodes()(i);
      f(i) = std::exp(std::sin(2 * x));
      df(i) = 2 * std::cos(2 * x) * f(i);
    }
    errs.push_back((basis.differentiation_matrix() * f - df).cwiseAbs().maxCoeff());
  }
  const double rate = -std::log10(errs.back() / errs.front()) / (ns.back() - ns.front());
  EXPECT_GT(rate, 0.35) << "errors " << errs.front() << " -> " << errs.back();
  EXPECT_LT(errs.back(), tol::kAnalyticDerivativeN16);
}
