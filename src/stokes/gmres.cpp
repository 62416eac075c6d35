#include "stokes/gmres.hpp"

#include <algorithm>
#include <cmath>

namespace vekta::stokes {

void GmresWorkspace::reserve(Eigen::Index n, int restart) {
  if (V.rows() != n || V.cols() != restart + 1) V.resize(n, restart + 1);
  if (H.rows() != restart + 1 || H.cols() != restart) H.resize(restart + 1, restart);
  for (Eigen::VectorXd* v : {&cs, &sn}) v->resize(restart);
  g.resize(restart + 1);
  y.resize(restart);
  for (Eigen::VectorXd* v : {&w, &z, &r}) v->resize(n);
}

namespace {

/// One GMRES cycle of at most m steps from x with residual ws.r (norm beta); updates x and
/// returns the steps taken; residual_norm gets the Givens estimate.
int gmres_cycle(const VectorMap& A, const VectorMap* M, double beta, double target, int m,
                Eigen::VectorXd& x, double& residual_norm, GmresWorkspace& ws) {
  Eigen::MatrixXd& V = ws.V;
  Eigen::MatrixXd& H = ws.H;
  H.setZero();
  ws.g.setZero();
  V.col(0) = ws.r / beta;
  ws.g(0) = beta;
  int k = 0;
  while (k < m) {
    if (M) {
      ws.r = V.col(k);  // ws.r is free inside the cycle
      (*M)(ws.r, ws.z);
      A(ws.z, ws.w);
    } else {
      ws.r = V.col(k);
      A(ws.r, ws.w);
    }
    for (int i = 0; i <= k; ++i) {  // modified Gram-Schmidt
      H(i, k) = V.col(i).dot(ws.w);
      ws.w -= H(i, k) * V.col(i);
    }
    H(k + 1, k) = ws.w.norm();
    // A zero new direction: the Krylov space is invariant and the cycle's solution is exact
    // (tested here, before the rotation below zeroes H(k+1, k)).
    const bool breakdown = !(H(k + 1, k) > 0);
    if (!breakdown) V.col(k + 1) = ws.w / H(k + 1, k);
    for (int i = 0; i < k; ++i) {  // apply the previous rotations to the new column
      const double t = ws.cs(i) * H(i, k) + ws.sn(i) * H(i + 1, k);
      H(i + 1, k) = -ws.sn(i) * H(i, k) + ws.cs(i) * H(i + 1, k);
      H(i, k) = t;
    }
    const double d = std::hypot(H(k, k), H(k + 1, k));
    ws.cs(k) = H(k, k) / d;
    ws.sn(k) = H(k + 1, k) / d;
    H(k, k) = d;
    H(k + 1, k) = 0;
    ws.g(k + 1) = -ws.sn(k) * ws.g(k);
    ws.g(k) = ws.cs(k) * ws.g(k);
    ++k;
    if (std::abs(ws.g(k)) <= target || breakdown) break;
  }
  // y = H(0:k, 0:k)^{-1} g(0:k), back substitution in place.
  for (int i = k - 1; i >= 0; --i) {
    double s = ws.g(i);
    for (int j = i + 1; j < k; ++j) s -= H(i, j) * ws.y(j);
    ws.y(i) = s / H(i, i);
  }
  ws.w.noalias() = V.leftCols(k) * ws.y.head(k);
  if (M) {
    (*M)(ws.w, ws.z);
    x += ws.z;
  } else {
    x += ws.w;
  }
  residual_norm = std::abs(ws.g(k));
  return k;
}

}  // namespace

GmresReport gmres(VectorMap A, const VectorMap* M, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                  double tolerance, int restart, int max_iterations, GmresWorkspace& ws) {
  GmresReport rep;
  const double bnorm = b.norm();
  if (bnorm == 0.0) {
    x.setZero();
    rep.converged = true;
    return rep;
  }
  ws.reserve(b.size(), restart);
  const double target = tolerance * bnorm;
  for (;;) {
    if (rep.applications == 0 && x.isZero(0.0)) {
      ws.r = b;  // a zero start needs no application for its residual
    } else {
      A(x, ws.w);
      ++rep.applications;
      ws.r = b - ws.w;
    }
    const double beta = ws.r.norm();
    rep.residual = beta / bnorm;
    if (beta <= target) {
      rep.converged = true;
      return rep;
    }
    if (rep.iterations >= max_iterations) return rep;
    const int m = std::min(restart, max_iterations - rep.iterations);
    double estimate = 0;
    const int k = gmres_cycle(A, M, beta, target, m, x, estimate, ws);
    rep.iterations += k;
    rep.applications += k;
    rep.residual = estimate / bnorm;
    // The Givens estimate is the residual of the least-squares solution just added to x
    // (exact for right preconditioning up to round-off): trust it to stop, restart otherwise.
    if (estimate <= target) {
      rep.converged = true;
      return rep;
    }
  }
}

}  // namespace vekta::stokes
