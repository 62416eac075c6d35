#pragma once
// 1-D quadrature rules on [-1, 1].
#include <Eigen/Core>

namespace vekta::spectral {

/// Nodes and weights of a 1-D rule on [-1, 1], nodes ascending.
struct Rule1D {
  Eigen::VectorXd nodes;    // shape [n]
  Eigen::VectorXd weights;  // shape [n]
};

/// Gauss-Legendre: the n zeros of P_n; exact for polynomials of degree 2n-1.
Rule1D gauss_legendre(int n);

/// Gauss-Lobatto-Legendre: -1, the n-2 zeros of P'_{n-1}, +1; exact for degree 2n-3. n >= 2.
Rule1D gauss_lobatto_legendre(int n);

/// Legendre polynomial P_n(x) and its derivative, by the three-term recurrence.
struct LegendreValue {
  double p;
  double dp;
};
LegendreValue legendre(int n, double x);

}  // namespace vekta::spectral
