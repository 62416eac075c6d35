#pragma once
// Restarted GMRES(m) with modified Gram-Schmidt and Givens rotations [Saad & Schultz 1986],
// matrix-free: the operator is any callable y = A x. Written here rather than taken from
// Eigen's unsupported IterativeSolvers so that the warm start, the restart length, the
// iteration count and the true final residual are explicit and the arithmetic is serial and
// deterministic (the operator owns the OpenMP parallelism).
#include <Eigen/Core>
#include <functional>

namespace vekta::stokes {

using LinearOperator = std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd& y)>;

struct GmresReport {
  int iterations = 0;     // operator applications inside the Krylov cycles
  double residual = 0.0;  // ||b - A x|| / ||b|| at return, recomputed from x
  bool converged = false;
};

/// Solve A x = b to relative residual `tolerance`, starting from the x passed in.
GmresReport gmres(const LinearOperator& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                  double tolerance, int restart, int max_iterations);

}  // namespace vekta::stokes
