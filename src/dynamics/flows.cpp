#include "dynamics/flows.hpp"

#include <limits>
#include <stdexcept>

namespace vekta::dynamics {

Eigen::Matrix3d flow_gradient(config::FlowKind kind) {
  Eigen::Matrix3d g = Eigen::Matrix3d::Zero();
  switch (kind) {
    case config::FlowKind::shear:
      g(0, 2) = 1.0;
      break;  // u_x = z
    case config::FlowKind::extensional:
      g(0, 0) = 1.0;   // u_x = x
      g(1, 1) = -1.0;  // u_y = -y
      break;
    case config::FlowKind::quiescent:
      break;  // u∞ = 0: relaxation under membrane forces
  }
  return g;
}

CaSchedule::CaSchedule(std::vector<std::pair<double, double>> steps) : steps_(std::move(steps)) {
  if (steps_.empty() || steps_.front().first != 0.0)
    throw std::invalid_argument("the Ca schedule must start at t = 0");
  for (size_t k = 1; k < steps_.size(); ++k)
    if (steps_[k].first <= steps_[k - 1].first)
      throw std::invalid_argument("the Ca schedule times must increase");
}

double CaSchedule::at(double t) const {
  double ca = steps_.front().second;
  for (const auto& [tk, cak] : steps_)
    if (t >= tk) ca = cak;
  return ca;
}

double CaSchedule::next_switch(double t) const {
  for (const auto& [tk, cak] : steps_)
    if (tk > t) return tk;
  return std::numeric_limits<double>::infinity();
}

}  // namespace vekta::dynamics
