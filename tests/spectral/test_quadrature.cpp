#include <gtest/gtest.h>

#include <boost/math/special_functions/legendre.hpp>
#include <cmath>

#include "spectral/quadrature.hpp"
#include "tolerances.hpp"

using namespace vekta;

namespace {
double exact_moment(int k) {
  return k % 2 == 1 ? 0.0 : 2.0 / (k + 1.0);
}
double rule_moment(const spectral::Rule1D& r, int k) {
  double s = 0.0;
  for (Eigen::Index i = 0; i < r.nodes.size(); ++i) s += r.weights(i) * std::pow(r.nodes(i), k);
  return s;
}
}  // namespace

TEST(GaussLegendre, NodesMatchBoostZerosUpTo25) {
  for (int n = 1; n <= 25; ++n) {
    const spectral::Rule1D r = spectral::gauss_legendre(n);
    // Boost returns the non-negative zeros of P_n in ascending order.
    const std::vector<double> z = boost::math::legendre_p_zeros<double>(n);
    for (size_t k = 0; k < z.size(); ++k) {
      const int i = n - static_cast<int>(z.size()) + static_cast<int>(k);
      EXPECT_NEAR(r.nodes(i), z[k], tol::kQuadrature) << "n = " << n;
      EXPECT_NEAR(r.nodes(n - 1 - i), -z[k], tol::kQuadrature) << "n = " << n;
    }
    EXPECT_NEAR(r.weights.sum(), 2.0, tol::kQuadrature);
  }
}

TEST(GaussLobattoLegendre, NodesAreZerosOfLegendreDerivative) {
  for (int n = 2; n <= 25; ++n) {
    const spectral::Rule1D r = spectral::gauss_lobatto_legendre(n);
    EXPECT_EQ(r.nodes(0), -1.0);
    EXPECT_EQ(r.nodes(n - 1), 1.0);
    const double scale = 0.5 * (n - 1) * n;  // |P'_{n-1}| at ±1 bounds it on [-1, 1]
    for (int i = 1; i < n - 1; ++i) {
      EXPECT_NEAR(boost::math::legendre_p_prime(n - 1, r.nodes(i)) / scale, 0.0, tol::kQuadrature)
          << "n = " << n << " i = " << i;
      EXPECT_NEAR(r.nodes(i), -r.nodes(n - 1 - i), tol::kQuadrature);
    }
    EXPECT_NEAR(r.weights.sum(), 2.0, tol::kQuadrature);
    // Endpoint weights are 2 / (n (n-1)).
    EXPECT_NEAR(r.weights(0), 2.0 / (n * (n - 1.0)), tol::kQuadrature);
  }
}

TEST(GaussLegendre, ExactToDegree2nMinus1AndNotBeyond) {
  for (int n = 1; n <= 25; ++n) {
    const spectral::Rule1D r = spectral::gauss_legendre(n);
    for (int k = 0; k <= 2 * n - 1; ++k)
      EXPECT_NEAR(rule_moment(r, k), exact_moment(k), tol::kExactness) << "n=" << n << " k=" << k;
    if (n <= 12) {
      EXPECT_GT(std::abs(rule_moment(r, 2 * n) - exact_moment(2 * n)), 1e-10) << "n=" << n;
    }
  }
}

TEST(GaussLobattoLegendre, ExactToDegree2nMinus3AndNotBeyond) {
  for (int n = 2; n <= 25; ++n) {
    const spectral::Rule1D r = spectral::gauss_lobatto_legendre(n);
    for (int k = 0; k <= 2 * n - 3; ++k)
      EXPECT_NEAR(rule_moment(r, k), exact_moment(k), tol::kExactness) << "n=" << n << " k=" << k;
    if (n <= 12) {
      EXPECT_GT(std::abs(rule_moment(r, 2 * n - 2) - exact_moment(2 * n - 2)), 1e-10) << "n=" << n;
    }
  }
}
