#include "mechanics/hermite.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

#include "spectral/lagrange.hpp"

namespace vekta::mechanics {

Eigen::VectorXd gauss_jacobi_nodes(int n, double a) {
  if (n < 0 || !(a > -1.0)) throw std::invalid_argument("gauss_jacobi_nodes: bad n or a");
  if (n == 0) return Eigen::VectorXd(0);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n);  // diagonal is 0 for a = b
  for (int k = 1; k < n; ++k) {
    const double s = 2.0 * k + 2.0 * a;
    const double b2 = 4.0 * k * (k + a) * (k + a) * (k + 2.0 * a) / (s * s * (s + 1.0) * (s - 1.0));
    J(k - 1, k) = J(k, k - 1) = std::sqrt(b2);
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(J, Eigen::EigenvaluesOnly);
  return eig.eigenvalues();  // ascending
}

HermiteLine hermite_line(const Eigen::VectorXd& gll_nodes, double jacobi_a) {
  const int nb = static_cast<int>(gll_nodes.size());
  if (nb < 4) throw std::invalid_argument("hermite_line: N_B must be >= 4 (N_J = N_B - 4)");
  const int nj = nb - 4;
  HermiteLine h;
  h.jacobi_points = gauss_jacobi_nodes(nj, jacobi_a);
  const spectral::LagrangeBasis basis(gll_nodes);
  const Eigen::MatrixXd D = basis.differentiation_matrix();               // [N_B, N_B]
  const Eigen::MatrixXd J = basis.interpolation_matrix(h.jacobi_points);  // [N_J, N_B]
  // Conditions on the GLL values p: rows p(-1), p'(-1), p(ξ_i), p'(+1), p(+1).
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(nb, nb);
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(nb, nb + 2);  // columns: f (N_B), f'(-1), f'(+1)
  C(0, 0) = 1.0;
  R(0, 0) = 1.0;
  C.row(1) = D.row(0);
  R(1, nb) = 1.0;
  C.middleRows(2, nj) = J;
  R.block(2, 0, nj, nb) = J;
  C.row(nb - 2) = D.row(nb - 1);
  R(nb - 2, nb + 1) = 1.0;
  C(nb - 1, nb - 1) = 1.0;
  R(nb - 1, nb - 1) = 1.0;
  const Eigen::MatrixXd M = Eigen::FullPivLU<Eigen::MatrixXd>(C).solve(R);  // [N_B, N_B + 2]
  h.values = M.leftCols(nb);
  h.d_minus = M.col(nb);
  h.d_plus = M.col(nb + 1);
  return h;
}

}  // namespace vekta::mechanics
