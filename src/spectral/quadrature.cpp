#include "spectral/quadrature.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vekta::spectral {

LegendreValue legendre(int n, double x) {
  if (n == 0) return {1.0, 0.0};
  double p_prev = 1.0, p = x;
  for (int k = 2; k <= n; ++k) {
    const double p_next = ((2.0 * k - 1.0) * x * p - (k - 1.0) * p_prev) / k;
    p_prev = p;
    p = p_next;
  }
  // P'_n = n (x P_n - P_{n-1}) / (x^2 - 1); at x = ±1 use P'_n(±1) = (±1)^{n+1} n(n+1)/2.
  const double one_minus_x2 = 1.0 - x * x;
  double dp;
  if (one_minus_x2 < 1e-300) {
    dp = 0.5 * n * (n + 1.0) * ((x > 0 || n % 2 == 1) ? 1.0 : -1.0);
  } else {
    dp = n * (p_prev - x * p) / one_minus_x2;
  }
  return {p, dp};
}

Rule1D gauss_legendre(int n) {
  if (n < 1) throw std::invalid_argument("gauss_legendre: n must be >= 1");
  Rule1D r{Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) {
    // Newton from the asymptotic guess cos(pi (i + 3/4) / (n + 1/2)); quadratic convergence.
    double x = -std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    for (int it = 0; it < 100; ++it) {
      const LegendreValue v = legendre(n, x);
      const double dx = v.p / v.dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    const LegendreValue v = legendre(n, x);
    r.nodes(i) = x;
    r.weights(i) = 2.0 / ((1.0 - x * x) * v.dp * v.dp);
  }
  return r;
}

Rule1D gauss_lobatto_legendre(int n) {
  if (n < 2) throw std::invalid_argument("gauss_lobatto_legendre: n must be >= 2");
  const int p = n - 1;  // polynomial order
  Rule1D r{Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) {
    // Newton on (1-x^2) P'_p(x) = p (P_{p-1} - x P_p), from the Chebyshev-Gauss-Lobatto guess;
    // the update x -= (x P_p - P_{p-1}) / (n P_p) is that of von Winckel's lglnodes.
    double x = -std::cos(std::numbers::pi * i / p);
    if (i > 0 && i < p) {
      for (int it = 0; it < 100; ++it) {
        const LegendreValue vp = legendre(p, x);
        const LegendreValue vm = legendre(p - 1, x);
        const double dx = (x * vp.p - vm.p) / (n * vp.p);
        x -= dx;
        if (std::abs(dx) < 1e-16) break;
      }
    }
    const double pp = legendre(p, x).p;
    r.nodes(i) = x;
    r.weights(i) = 2.0 / (p * (p + 1.0) * pp * pp);
  }
  return r;
}

}  // namespace vekta::spectral
