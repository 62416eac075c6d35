#include "dynamics/integrators.hpp"

#include <algorithm>
#include <cmath>

namespace vekta::dynamics {

Eigen::Matrix3Xd rk4_step(const VelocityFn& u, double t, const Eigen::Matrix3Xd& x, double dt) {
  const Eigen::Matrix3Xd k1 = u(t, x);
  const Eigen::Matrix3Xd k2 = u(t + 0.5 * dt, x + 0.5 * dt * k1);
  const Eigen::Matrix3Xd k3 = u(t + 0.5 * dt, x + 0.5 * dt * k2);
  const Eigen::Matrix3Xd k4 = u(t + dt, x + dt * k3);
  return x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

EmbeddedStep bogacki_shampine_step(const VelocityFn& u, double t, const Eigen::Matrix3Xd& x,
                                   double dt, const Eigen::Matrix3Xd* k1_given) {
  EmbeddedStep s;
  s.k1 = k1_given ? *k1_given : u(t, x);
  const Eigen::Matrix3Xd& k1 = s.k1;
  const Eigen::Matrix3Xd k2 = u(t + 0.5 * dt, x + 0.5 * dt * k1);
  const Eigen::Matrix3Xd k3 = u(t + 0.75 * dt, x + 0.75 * dt * k2);
  s.x = x + dt * ((2.0 / 9.0) * k1 + (1.0 / 3.0) * k2 + (4.0 / 9.0) * k3);
  s.k4 = u(t + dt, s.x);
  // x3 - x2 = dt (−5/72 k1 + 1/12 k2 + 1/9 k3 − 1/8 k4)
  s.error = (dt * ((-5.0 / 72.0) * k1 + (1.0 / 12.0) * k2 + (1.0 / 9.0) * k3 - 0.125 * s.k4))
                .cwiseAbs()
                .maxCoeff();
  return s;
}

namespace {

/// Chebyshev polynomials T_j(w), T_j'(w), T_j''(w) for j = 0..s by their recurrences.
struct Chebyshev {
  Eigen::ArrayXd T, dT, ddT;
  Chebyshev(int s, double w) : T(s + 1), dT(s + 1), ddT(s + 1) {
    T(0) = 1.0, dT(0) = 0.0, ddT(0) = 0.0;
    T(1) = w, dT(1) = 1.0, ddT(1) = 0.0;
    for (int j = 2; j <= s; ++j) {
      T(j) = 2.0 * w * T(j - 1) - T(j - 2);
      dT(j) = 2.0 * T(j - 1) + 2.0 * w * dT(j - 1) - dT(j - 2);
      ddT(j) = 4.0 * dT(j - 1) + 2.0 * w * ddT(j - 1) - ddT(j - 2);
    }
  }
};

}  // namespace

int rkc_stages(double dt_rho) {
  return std::max(2, 1 + static_cast<int>(std::sqrt(1.0 + 1.54 * dt_rho)));
}

double rkc_stable_interval(int stages) {
  return 0.653 * stages * stages;
}

ChebyshevStep rkc_step(const VelocityFn& u, double t, const Eigen::Matrix3Xd& x,
                       const Eigen::Matrix3Xd& f0, double dt, int s) {
  s = std::max(s, 2);
  // Coefficients of the damped second-order RKC [SommeijerShampineVerwer1997, eqs. 2.6-2.8].
  const double eps = 2.0 / 13.0;
  const double w0 = 1.0 + eps / (s * s);
  const Chebyshev ch(s, w0);
  const double w1 = ch.dT(s) / ch.ddT(s);
  // b_j = T_j''/T_j'^2 (b_0 = b_1 = b_2);
  // stage times c_j = w1 T_j''/T_j' (c_0 = 0, c_1 = c_2/T_2').
  Eigen::ArrayXd b(s + 1), c(s + 1);
  b.tail(s - 1) = ch.ddT.tail(s - 1) / ch.dT.tail(s - 1).square();
  c.tail(s - 1) = w1 * ch.ddT.tail(s - 1) / ch.dT.tail(s - 1);
  b(0) = b(1) = b(2);
  c(0) = 0.0;
  c(1) = c(2) / ch.dT(2);
  Eigen::Matrix3Xd y_prev2 = x;                         // Y_{j-2}
  Eigen::Matrix3Xd y_prev = x + (b(1) * w1 * dt) * f0;  // Y_1
  for (int j = 2; j <= s; ++j) {
    const double mu = 2.0 * b(j) * w0 / b(j - 1);
    const double nu = -b(j) / b(j - 2);
    const double mut = 2.0 * b(j) * w1 / b(j - 1);
    const double gt = -(1.0 - b(j - 1) * ch.T(j - 1)) * mut;
    const Eigen::Matrix3Xd f = u(t + c(j - 1) * dt, y_prev);
    // Y_j overwrites Y_{j-2} in place (a coefficient-wise expression: no aliasing), then the two
    // swap.
    y_prev2 = (1.0 - mu - nu) * x + mu * y_prev + nu * y_prev2 + (mut * dt) * f + (gt * dt) * f0;
    y_prev.swap(y_prev2);
  }
  ChebyshevStep out;
  out.x = std::move(y_prev);
  out.f1 = u(t + dt, out.x);
  out.error = (0.8 * (x - out.x) + (0.4 * dt) * (f0 + out.f1)).cwiseAbs().maxCoeff();
  return out;
}

bool StepController::accept(double error, double dt, double* dt_next) {
  // The embedded error is O(dt^3): ratio = (tol/err)^{1/3}; PI control with exponents
  // 0.7/3 and 0.4/3 damps the oscillation of the step at the stability limit.
  constexpr double kSafety = 0.9, kMinShrink = 0.2, kMaxGrow = 2.0;
  const double ratio = error > 0.0 ? tol_ / error : 1e6;
  const bool ok = error <= tol_ || dt <= dt_min_;
  double factor = ok ? kSafety * std::pow(ratio, 0.7 / 3.0) * std::pow(prev_ratio_, -0.4 / 3.0)
                     : kSafety * std::pow(ratio, 1.0 / 3.0);
  factor = std::clamp(factor, kMinShrink, kMaxGrow);
  if (ok) prev_ratio_ = std::max(ratio, 1e-4);
  *dt_next = std::clamp(dt * factor, dt_min_, dt_max_);
  return ok;
}

}  // namespace vekta::dynamics
