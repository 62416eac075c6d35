#pragma once
// Adaptive prestress for area incompressibility: a discrete PID controller (dissertation §6.2).

namespace vekta::dynamics {

/// α_n = α_{n-1} + (K_p + K_i + K_d) e_n − (K_p + 2K_d) e_{n-1} + K_d e_{n-2}   (eq. 6.2),
/// e_n = (A_n − A_0)/A_0. The dissertation's gains (1, 1, 1) are per step of Δt_0 = 5e-4; for
/// another step Δt the integral and derivative gains are rescaled by Δt/Δt_0 and Δt_0/Δt, the
/// standard change of sample time, so that the controller acts on the same time scales
/// whatever the step (at Δt = Δt_0 this is eq. 6.2 exactly).
class PrestressController {
 public:
  struct Gains {
    double kp = 1.0, ki = 1.0, kd = 1.0;
    double sample_time = 5e-4;  // Δt_0 of the gains
  };
  struct History {
    double alpha = 0.0, e1 = 0.0, e2 = 0.0;  // α_{n-1}, e_{n-1}, e_{n-2}
    int steps = 0;
  };

  PrestressController() = default;
  PrestressController(Gains gains, History start) : gains_(gains), h_(start) {}

  /// Update with the relative area error after a step of size dt; returns the new α.
  double update(double area_error, double dt);
  double alpha() const { return h_.alpha; }
  const History& history() const { return h_; }

 private:
  Gains gains_{};
  History h_{};
};

}  // namespace vekta::dynamics
