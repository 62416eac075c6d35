#include "stokes/gmres.hpp"

#include <algorithm>
#include <cmath>

namespace vekta::stokes {

namespace {

/// One GMRES cycle of at most m steps from x; returns the steps taken and updates x and beta.
int gmres_cycle(const LinearOperator& A, const Eigen::VectorXd& r0, double beta, double target,
                int m, Eigen::VectorXd& x, double& residual_norm) {
  const Eigen::Index n = r0.size();
  Eigen::MatrixXd V(n, m + 1);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(m + 1, m);
  Eigen::VectorXd cs(m), sn(m), g = Eigen::VectorXd::Zero(m + 1);
  V.col(0) = r0 / beta;
  g(0) = beta;
  Eigen::VectorXd w(n);
  int k = 0;
  while (k < m) {
    A(V.col(k), w);
    for (int i = 0; i <= k; ++i) {  // modified Gram-Schmidt
      H(i, k) = V.col(i).dot(w);
      w -= H(i, k) * V.col(i);
    }
    H(k + 1, k) = w.norm();
    if (H(k + 1, k) > 0) V.col(k + 1) = w / H(k + 1, k);
    for (int i = 0; i < k; ++i) {  // apply the previous rotations to the new column
      const double t = cs(i) * H(i, k) + sn(i) * H(i + 1, k);
      H(i + 1, k) = -sn(i) * H(i, k) + cs(i) * H(i + 1, k);
      H(i, k) = t;
    }
    const double d = std::hypot(H(k, k), H(k + 1, k));
    cs(k) = H(k, k) / d;
    sn(k) = H(k + 1, k) / d;
    H(k, k) = d;
    H(k + 1, k) = 0;
    g(k + 1) = -sn(k) * g(k);
    g(k) = cs(k) * g(k);
    ++k;
    if (std::abs(g(k)) <= target || H(k, k - 1) == 0) break;
  }
  const Eigen::VectorXd y =
      H.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(g.head(k));
  x += V.leftCols(k) * y;
  residual_norm = std::abs(g(k));
  return k;
}

}  // namespace

GmresReport gmres(const LinearOperator& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                  double tolerance, int restart, int max_iterations) {
  GmresReport rep;
  const double bnorm = b.norm();
  if (bnorm == 0.0) {
    x.setZero();
    rep.converged = true;
    return rep;
  }
  const double target = tolerance * bnorm;
  Eigen::VectorXd r(b.size()), ax(b.size());
  for (;;) {
    A(x, ax);
    r = b - ax;
    const double beta = r.norm();
    rep.residual = beta / bnorm;
    if (beta <= target) {
      rep.converged = true;
      return rep;
    }
    if (rep.iterations >= max_iterations) return rep;
    const int m = std::min(restart, max_iterations - rep.iterations);
    double estimate = 0;
    rep.iterations += gmres_cycle(A, r, beta, target, m, x, estimate);
  }
}

}  // namespace vekta::stokes
