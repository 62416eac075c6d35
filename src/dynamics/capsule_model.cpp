#include "dynamics/capsule_model.hpp"

#include <cstdio>
#include <string>

#include "geometry/surface_geometry.hpp"
#include "io/errors.hpp"

namespace vekta::dynamics {

CapsuleModel::CapsuleModel(const geometry::SurfaceMesh& mesh, const Eigen::Matrix3Xd& x_ref,
                           ModelParameters params)
    : mesh_(mesh),
      params_(std::move(params)),
      ref_(mesh, x_ref),
      smoother_(mesh),
      quad_(mesh, 2 * mesh.n_b()),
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
  if (params_.volume_correction) {
    // dV/dt = ∮ u·n dS on the interpolated surface, with the quadrature the volume is measured
    // with (Gauss-Legendre, M = 2 N_B): remove c n with c chosen so that this flux is zero.
    Eigen::MatrixXd n = geometry::compute_first_order_geometry(mesh_, x).n;
    mesh_.average_coincident(n);  // one correction velocity per coincident node
    const double q_u = normal_flux(x, ev.u), q_n = normal_flux(x, n);
    ev.u -= (q_u / q_n) * n;
  }
  return ev;
}

double CapsuleModel::normal_flux(const Eigen::Matrix3Xd& x, const Eigen::MatrixXd& v) const {
  const Eigen::MatrixXd xa = quad_.d_xi(x), xb = quad_.d_eta(x), vq = quad_.values(v);
  const Eigen::VectorXd& w = quad_.parametric_weights();
  double flux = 0.0;
  for (Eigen::Index q = 0; q < vq.cols(); ++q) {  // v · (x_ξ × x_η) w, written out
    const double n0 = xa(1, q) * xb(2, q) - xa(2, q) * xb(1, q);
    const double n1 = xa(2, q) * xb(0, q) - xa(0, q) * xb(2, q);
    const double n2 = xa(0, q) * xb(1, q) - xa(1, q) * xb(0, q);
    flux += w(q) * (vq(0, q) * n0 + vq(1, q) * n1 + vq(2, q) * n2);
  }
  return flux;
}

void CapsuleModel::smooth_geometry(const Eigen::Matrix3Xd& x_old, Eigen::Matrix3Xd& x) const {
  if (!params_.smoothing) return;
  Eigen::Matrix3Xd dx = x - x_old;
  smoother_.smooth_geometry(ref_, dx);
  x = x_old + dx;
}

}  // namespace vekta::dynamics
