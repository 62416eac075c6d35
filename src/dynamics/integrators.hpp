#pragma once
// Explicit Runge-Kutta steps for dx/dt = u(t, x) (dissertation eq. 1.7), on node fields [3, N].
#include <Eigen/Core>
#include <functional>

namespace vekta::dynamics {

/// The interface velocity at time t for positions x; may throw NumericalError.
using VelocityFn = std::function<Eigen::Matrix3Xd(double t, const Eigen::Matrix3Xd& x)>;

/// Classical RK4 (4 velocity solves per step).
Eigen::Matrix3Xd rk4_step(const VelocityFn& u, double t, const Eigen::Matrix3Xd& x, double dt);

/// Bogacki-Shampine 3(2) [BogackiShampine1989]: the 3rd-order solution and the max-norm of its
/// difference from the embedded 2nd-order one. The last stage k4 is the velocity at the new
/// point: passed back as k1 of the next step (first same as last, 3 solves per step) when
/// nothing changed the state in between; `k1` null evaluates it (4 solves).
struct EmbeddedStep {
  Eigen::Matrix3Xd x;
  double error;         // max |x3 - x2| over nodes and components
  Eigen::Matrix3Xd k1;  // the first stage used (reused by a retry of the same step)
  Eigen::Matrix3Xd k4;  // u at (t + dt, x)
};
EmbeddedStep bogacki_shampine_step(const VelocityFn& u, double t, const Eigen::Matrix3Xd& x,
                                   double dt, const Eigen::Matrix3Xd* k1 = nullptr);

/// Second-order Runge-Kutta-Chebyshev with s stages and damping ε = 2/13 [Sommeijer,
/// Shampine & Verwer 1997; Verwer, Hundsdorfer & Sommeijer 1990]: an explicit method whose real
/// stability interval grows like 0.65 s², for right-hand sides whose stiff eigenvalues lie near
/// the negative real axis, as those of an overdamped membrane in Stokes flow do (the mobility and
/// the elastic stiffness are both symmetric). f0 = u(t, x) is given; the step evaluates u at
/// s - 1 internal stages and at the new point (returned as f1, the next step's f0) and estimates
/// the local error as 0.8 (x - x1) + 0.4 dt (f0 + f1) (max norm).
struct ChebyshevStep {
  Eigen::Matrix3Xd x, f1;
  double error = 0.0;
};
ChebyshevStep rkc_step(const VelocityFn& u, double t, const Eigen::Matrix3Xd& x,
                       const Eigen::Matrix3Xd& f0, double dt, int stages);
/// The stages RKC needs for dt ρ (ρ: spectral radius of the Jacobian): 1 + sqrt(1 + 1.54 dt ρ).
int rkc_stages(double dt_rho);
/// The largest dt ρ that s stages keep stable: 0.653 s² (≈ the stability interval with ε = 2/13).
double rkc_stable_interval(int stages);

/// Step-size controller for the embedded 3(2) pair, whose error estimate is O(dt^3):
/// proportional-integral control [HairerWanner1996, §IV.2], with limits. `memory` is the
/// previous accepted error ratio (1 for a fresh start), kept in checkpoints.
class StepController {
 public:
  StepController(double tolerance, double dt_min, double dt_max, double memory = 1.0)
      : tol_(tolerance), dt_min_(dt_min), dt_max_(dt_max), prev_ratio_(memory) {}
  double memory() const { return prev_ratio_; }
  /// Whether a step with this error is accepted, and the next step size.
  bool accept(double error, double dt, double* dt_next);

 private:
  double tol_, dt_min_, dt_max_;
  double prev_ratio_;
};

}  // namespace vekta::dynamics
