#include "dynamics/prestress_controller.hpp"

namespace vekta::dynamics {

double PrestressController::update(double e, double dt) {
  const double kp = gains_.kp;
  const double ki = gains_.ki * dt / gains_.sample_time;
  const double kd = gains_.kd * gains_.sample_time / dt;
  // e_{n-1}, e_{n-2} are zero for the first two steps (no history yet).
  h_.alpha += (kp + ki + kd) * e - (kp + 2.0 * kd) * h_.e1 + kd * h_.e2;
  h_.e2 = h_.e1;
  h_.e1 = e;
  ++h_.steps;
  return h_.alpha;
}

}  // namespace vekta::dynamics
