#include "dynamics/capsule_model.hpp"

#include <cstdio>
#include <string>

#include "io/errors.hpp"

namespace vekta::dynamics {

CapsuleModel::CapsuleModel(const geometry::SurfaceMesh& mesh, const Eigen::Matrix3Xd& x_ref,
                           ModelParameters params)
    : mesh_(mesh),
      params_(std::move(params)),
      ref_(mesh, x_ref),
      smoother_(mesh),
      bie_(mesh, params_.bie) {}

CapsuleModel::Evaluation CapsuleModel::evaluate(double t, const Eigen::Matrix3Xd& x, double alpha,
                                                const Eigen::Matrix3Xd* guess) const {
  Evaluation ev;
  ev.membrane = mechanics::compute_membrane_state(mesh_, ref_, x, params_.law, alpha, params_.hinge_penalty);
  if (params_.smoothing) smoother_.smooth_load(x, ev.membrane.load);
  stokes::LinearFlow flow;
  flow.grad = params_.flow_gradient;
  const double ca = params_.capillary_number.at(t);
  ev.bie = bie_.solve(x, ev.membrane.load, flow, params_.viscosity_ratio, ca, guess);
  if (!ev.bie.converged) {
    char what[96];
    std::snprintf(what, sizeof what, "no convergence in %d iterations, relative residual %.3e (tolerance %.1e)",
                  ev.bie.iterations, ev.bie.residual, params_.bie.gmres_tolerance);
    throw NumericalError(t, "GMRES", what,
                         "reduce the time step or raise [solver] gmres_tolerance");
  }
  ev.u = std::move(ev.bie.u);
  return ev;
}

void CapsuleModel::smooth_geometry(const Eigen::Matrix3Xd& x_old, Eigen::Matrix3Xd& x) const {
  if (!params_.smoothing) return;
  Eigen::Matrix3Xd dx = x - x_old;
  smoother_.smooth_geometry(ref_, dx);
  x = x_old + dx;
}

}  // namespace vekta::dynamics
