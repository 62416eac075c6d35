#pragma once
// The 1-D Hermite-like interpolation of the smoothing algorithm (dissertation eqs. 3.10-3.11,
// after Wang & Dimitrakopoulos 2006).
#include <Eigen/Core>

namespace vekta::mechanics {

/// The N zeros of the Jacobi polynomial P_N^{(a,a)} on (-1, 1), ascending: eigenvalues of the
/// symmetric Jacobi matrix (Golub & Welsch 1969), off-diagonal
/// b_k² = 4k(k+a)²(k+2a) / ((2k+2a)² (2k+2a+1)(2k+2a-1)), k = 1..N-1. N may be 0.
Eigen::VectorXd gauss_jacobi_nodes(int n, double a);

/// On one line of N_B GLL nodes, the polynomial p of degree N_B - 1 that takes the values of the
/// line's interpolant at N_J = N_B - 4 interior Jacobi points, keeps the two endpoint values and
/// has prescribed endpoint derivatives: eq. 3.10. Its GLL values are
///   p = values · f + d_minus f'(-1) + d_plus f'(+1),   f = the line's GLL values.
/// Built by solving the N_B x N_B collocation system for the GLL values of p, which gives the
/// same (unique) polynomial as the closed form of eq. 3.10 with b_(±) of eq. 3.11.
struct HermiteLine {
  Eigen::VectorXd jacobi_points;  // ξ_i, shape [N_B - 4]
  Eigen::MatrixXd values;         // shape [N_B, N_B]
  Eigen::VectorXd d_minus;        // weight of f'(-1), shape [N_B]
  Eigen::VectorXd d_plus;         // weight of f'(+1), shape [N_B]
};

/// `gll_nodes`: shape [N_B], N_B >= 4. `jacobi_a`: the Jacobi points are the zeros of
/// P_{N_B-4}^{(a,a)}; the smoother uses a = 2, the weight (1-ξ²)² of the interior term of
/// eq. 3.10 (the dissertation does not name its points).
HermiteLine hermite_line(const Eigen::VectorXd& gll_nodes, double jacobi_a = 2.0);

}  // namespace vekta::mechanics
