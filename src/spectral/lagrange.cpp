#include "spectral/lagrange.hpp"

#include <cmath>
#include <stdexcept>

namespace vekta::spectral {

LagrangeBasis::LagrangeBasis(const Eigen::VectorXd& nodes) : nodes_(nodes), w_(nodes.size()) {
  const Eigen::Index n = nodes.size();
  if (n < 1) throw std::invalid_argument("LagrangeBasis: empty node set");
  for (Eigen::Index j = 0; j < n; ++j) {
    double prod = 1.0;
    for (Eigen::Index k = 0; k < n; ++k)
      if (k != j) prod *= nodes(j) - nodes(k);
    if (prod == 0.0) throw std::invalid_argument("LagrangeBasis: repeated node");
    w_(j) = 1.0 / prod;
  }
}

Eigen::MatrixXd LagrangeBasis::interpolation_matrix(const Eigen::VectorXd& y) const {
  const Eigen::Index n = nodes_.size(), m = y.size();
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(m, n);
  for (Eigen::Index k = 0; k < m; ++k) {
    Eigen::Index exact = -1;
    double denom = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) {
      const double d = y(k) - nodes_(j);
      if (d == 0.0) {
        exact = j;
        break;
      }
      L(k, j) = w_(j) / d;
      denom += L(k, j);
    }
    if (exact >= 0) {
      L.row(k).setZero();
      L(k, exact) = 1.0;
    } else {
      L.row(k) /= denom;
    }
  }
  return L;
}

Eigen::MatrixXd LagrangeBasis::differentiation_matrix() const {
  const Eigen::Index n = nodes_.size();
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    double diag = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (j == i) continue;
      D(i, j) = (w_(j) / w_(i)) / (nodes_(i) - nodes_(j));
      diag -= D(i, j);  // rows of D sum to zero: the derivative of a constant vanishes
    }
    D(i, i) = diag;
  }
  return D;
}

Eigen::MatrixXd LagrangeBasis::derivative_matrix(const Eigen::VectorXd& y) const {
  // The derivative of a degree n-1 interpolant is exactly the interpolant of its nodal derivatives.
  return interpolation_matrix(y) * differentiation_matrix();
}

}  // namespace vekta::spectral
