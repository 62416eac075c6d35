#pragma once
// Undisturbed flows and Ca schedules.
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "config/scene_config.hpp"

namespace vekta::dynamics {

/// Velocity gradient of the undisturbed flow, u∞ = G x, in units of the shear/strain rate:
/// simple shear u = (z, 0, 0), planar extension u = (x, −y, 0) (dissertation §3.4).
Eigen::Matrix3d flow_gradient(config::FlowKind kind);

/// Piecewise-constant capillary number: Ca(t) = Ca_k for t_k <= t < t_{k+1}.
class CaSchedule {
 public:
  explicit CaSchedule(double ca) : steps_{{0.0, ca}} {}
  explicit CaSchedule(std::vector<std::pair<double, double>> steps);
  double at(double t) const;
  /// The next switching time after t, or +inf.
  double next_switch(double t) const;
  const std::vector<std::pair<double, double>>& steps() const { return steps_; }

 private:
  std::vector<std::pair<double, double>> steps_;  // (t_k, Ca_k), t ascending, t_0 = 0
};

}  // namespace vekta::dynamics
