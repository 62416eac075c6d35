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

GmresSolve::GmresSolve(const VectorMap* M, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                       double tolerance, int restart, int max_iterations, GmresWorkspace& ws)
    : M_(M), b_(&b), x_(&x), restart_(restart), max_iterations_(max_iterations), ws_(&ws) {
  bnorm_ = b.norm();
  if (bnorm_ == 0.0) {
    x.setZero();
    report_.converged = true;
    state_ = State::done;
    return;
  }
  ws.reserve(b.size(), restart);
  target_ = tolerance * bnorm_;
  if (x.isZero(0.0)) {
    ws.r = b;  // a zero start needs no application for its residual
    start_cycle();
  } else {
    state_ = State::residual;  // A x first
  }
}

const Eigen::VectorXd* GmresSolve::request() const {
  switch (state_) {
    case State::residual:
      return x_;
    case State::cycle:
      return M_ ? &ws_->z : &ws_->r;
    default:
      return nullptr;
  }
}

void GmresSolve::deliver() {
  GmresWorkspace& ws = *ws_;
  if (state_ == State::residual) {
    ++report_.applications;
    ws.r = *b_ - ws.w;
    start_cycle();
    return;
  }
  // state_ == cycle: ws.w = A z_k (or A v_k); one Arnoldi step.
  Eigen::MatrixXd& V = ws.V;
  Eigen::MatrixXd& H = ws.H;
  const int k = k_;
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
  ++k_;
  if (std::abs(ws.g(k_)) <= target_ || breakdown || k_ >= cycle_length_) {
    finish_cycle();
  } else {
    load_direction();
  }
}

void GmresSolve::start_cycle() {
  GmresWorkspace& ws = *ws_;
  const double beta = ws.r.norm();
  report_.residual = beta / bnorm_;
  if (beta <= target_) {
    report_.converged = true;
    state_ = State::done;
    return;
  }
  if (report_.iterations >= max_iterations_) {
    state_ = State::done;
    return;
  }
  cycle_length_ = std::min(restart_, max_iterations_ - report_.iterations);
  ws.H.setZero();
  ws.g.setZero();
  ws.V.col(0) = ws.r / beta;
  ws.g(0) = beta;
  k_ = 0;
  state_ = State::cycle;
  load_direction();
}

void GmresSolve::load_direction() {
  GmresWorkspace& ws = *ws_;
  ws.r = ws.V.col(k_);  // ws.r is free inside the cycle
  if (M_) (*M_)(ws.r, ws.z);
}

void GmresSolve::finish_cycle() {
  GmresWorkspace& ws = *ws_;
  Eigen::MatrixXd& H = ws.H;
  const int k = k_;
  // y = H(0:k, 0:k)^{-1} g(0:k), back substitution in place.
  for (int i = k - 1; i >= 0; --i) {
    double s = ws.g(i);
    for (int j = i + 1; j < k; ++j) s -= H(i, j) * ws.y(j);
    ws.y(i) = s / H(i, i);
  }
  ws.w.noalias() = ws.V.leftCols(k) * ws.y.head(k);
  if (M_) {
    (*M_)(ws.w, ws.z);
    *x_ += ws.z;
  } else {
    *x_ += ws.w;
  }
  const double estimate = std::abs(ws.g(k));
  report_.iterations += k;
  report_.applications += k;
  report_.residual = estimate / bnorm_;
  // The Givens estimate is the residual of the least-squares solution just added to x
  // (exact for right preconditioning up to round-off): trust it to stop, restart otherwise.
  if (estimate <= target_) {
    report_.converged = true;
    state_ = State::done;
  } else {
    state_ = State::residual;
  }
}

GmresReport gmres(VectorMap A, const VectorMap* M, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                  double tolerance, int restart, int max_iterations, GmresWorkspace& ws) {
  GmresSolve s(M, b, x, tolerance, restart, max_iterations, ws);
  while (const Eigen::VectorXd* v = s.request()) {
    A(*v, s.result());
    s.deliver();
  }
  return s.report();
}

}  // namespace vekta::stokes
