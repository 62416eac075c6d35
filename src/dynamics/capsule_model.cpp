#include "dynamics/capsule_model.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/errors.hpp"
#include "geometry/integrals.hpp"
#include "geometry/surface_geometry.hpp"

namespace vekta::dynamics {

CapsuleModel::CapsuleModel(const geometry::SurfaceMesh& mesh, const Eigen::Matrix3Xd& x_ref,
                           ModelParameters params)
    : mesh_(mesh),
      params_(std::move(params)),
      ref_(mesh, x_ref),
      smoother_(mesh),
      quad_(mesh, 2 * mesh.n_b()),
      bie_(mesh, params_.bie, params_.symmetry.order() > 0 ? &params_.symmetry : nullptr) {}

void CapsuleModel::throw_if_unconverged(double t, const stokes::BieResult& r) const {
  if (r.converged) return;
  char what[96];
  std::snprintf(what, sizeof what,
                "no convergence in %d iterations, relative residual %.3e (tolerance %.1e)",
                r.iterations, r.residual, params_.bie.gmres_tolerance);
  throw NumericalError(t, "GMRES", what, "reduce the time step or raise [solver] gmres_tolerance");
}

void CapsuleModel::throw_symmetry_broken(double t, const stokes::SymmetryBroken& e) const {
  throw NumericalError(
      t, "symmetry", e.what(),
      "a symmetry-breaking mode has grown, or the state is near-singular; [solver] symmetry = "
      "\"none\" solves without the reduction");
}

void CapsuleModel::remove_normal_flux(const Eigen::Matrix3Xd& x, const mechanics::MembraneState& m,
                                      Eigen::Matrix3Xd& u) const {
  // dV/dt = ∮ u·n dS on the interpolated surface, with the quadrature the volume is measured
  // with (Gauss-Legendre, M = 2 N_B): remove c n with c chosen so that this flux is zero. The
  // node normals are those the membrane state already computed.
  Eigen::MatrixXd n = m.normal;
  mesh_.average_coincident(n);  // one correction velocity per coincident node
  const Eigen::Matrix3Xd area_normal = quadrature_area_normal(x);
  u -= (normal_flux(area_normal, u) / normal_flux(area_normal, n)) * n;
}

mechanics::MembraneState CapsuleModel::membrane_state(const Eigen::Matrix3Xd& x,
                                                      double alpha) const {
  return mechanics::compute_membrane_state(mesh_, ref_, x, params_.law, alpha,
                                           params_.hinge_penalty, params_.bending,
                                           params_.prestress_form);
}

CapsuleModel::Evaluation CapsuleModel::evaluate(double t, const Eigen::Matrix3Xd& x, double alpha,
                                                const Eigen::Matrix3Xd* guess,
                                                const stokes::NearField* near) {
  Evaluation ev;
  ev.alpha = alpha;
  ev.membrane = membrane_state(x, alpha);
  if (params_.smoothing) smoother_.smooth_load(x, ev.membrane.load);
  const stokes::LinearFlow flow = imposed_flow(x);
  const double ca = params_.capillary_number.at(t);
  try {
    ev.bie = bie_.solve(x, ev.membrane.load, flow, params_.viscosity_ratio, ca, guess, near);
  } catch (const stokes::SymmetryBroken& e) {
    throw_symmetry_broken(t, e);
  }
  throw_if_unconverged(t, ev.bie);
  ev.iterations = ev.bie.iterations;
  ev.u = std::move(ev.bie.u);
  if (params_.volume_correction) remove_normal_flux(x, ev.membrane, ev.u);
  return ev;
}

CapsuleModel::Evaluation CapsuleModel::evaluate_constrained(
    double t, const Eigen::Matrix3Xd& x, double alpha_guess, const AreaConstraint& constraint,
    const Eigen::Matrix3Xd* guess, const Eigen::Matrix3Xd* dguess, const stokes::NearField* near) {
  // ∂f/∂α by a forward difference: the load is smooth in α (the stretches scale by 1 + α), so
  // the difference is accurate to ~ε relative, and only its product with the small correction
  // α - α_g enters u.
  constexpr double kAlphaStep = 1e-6;
  Evaluation ev;
  ev.membrane = membrane_state(x, alpha_guess);
  const mechanics::MembraneState shifted = membrane_state(x, alpha_guess + kAlphaStep);
  Eigen::Matrix3Xd dload = (shifted.load - ev.membrane.load) / kAlphaStep;
  // The quotient's round-off is that of the two loads over the step: at high tension (|f| ~ 10³
  // G_s/l) it exceeds 1e-6 of |dload| though the shape is symmetric to round-off, so its
  // symmetry is judged at the loads' scale.
  const double dload_scale =
      2.0 * std::max(ev.membrane.load.cwiseAbs().maxCoeff(), shifted.load.cwiseAbs().maxCoeff()) /
      kAlphaStep;
  if (params_.smoothing) {
    smoother_.smooth_load(x, ev.membrane.load);
    smoother_.smooth_load(x, dload);
  }
  const stokes::LinearFlow flow = imposed_flow(x);
  const double ca = params_.capillary_number.at(t);
  stokes::BiePair pair;
  try {
    pair = bie_.solve_with_response(x, ev.membrane.load, dload, flow, params_.viscosity_ratio, ca,
                                    guess, dguess, near, dload_scale);
  } catch (const stokes::SymmetryBroken& e) {
    throw_symmetry_broken(t, e);
  }
  throw_if_unconverged(t, pair.u);
  throw_if_unconverged(t, pair.du);
  ev.iterations = pair.u.iterations + pair.du.iterations;
  ev.u = std::move(pair.u.u);
  ev.du = std::move(pair.du.u);
  ev.bie = std::move(pair.u);
  if (params_.volume_correction) {
    remove_normal_flux(x, ev.membrane, ev.u);
    remove_normal_flux(x, ev.membrane, ev.du);
  }
  const double target = -(area(x) - constraint.area0) / constraint.relaxation_time;
  const double rate0 = area_rate(x, ev.u), rate1 = area_rate(x, ev.du);
  if (!(std::abs(rate1) > 0.0) || !std::isfinite(rate0))
    throw NumericalError(t, "prestress",
                         "the area does not respond to the prestress (dA/dt per unit alpha = 0)",
                         "use [prestress] controller = \"pid\"");
  const double d_alpha = (target - rate0) / rate1;
  ev.u += d_alpha * ev.du;
  ev.alpha = alpha_guess + d_alpha;
  return ev;
}

double CapsuleModel::area(const Eigen::Matrix3Xd& x) const {
  const Eigen::MatrixXd xa = quad_.d_xi(x), xb = quad_.d_eta(x);
  double a = 0.0;
  for (Eigen::Index q = 0; q < xa.cols(); ++q)
    a += quad_.parametric_weights()(q) *
         Eigen::Vector3d(xa.col(q)).cross(Eigen::Vector3d(xb.col(q))).norm();
  return a;
}

double CapsuleModel::area_rate(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v) const {
  // d/dt |x_ξ × x_η| = n · (v_ξ × x_η + x_ξ × v_η)
  const Eigen::MatrixXd xa = quad_.d_xi(x), xb = quad_.d_eta(x), va = quad_.d_xi(v),
                        vb = quad_.d_eta(v);
  double r = 0.0;
  for (Eigen::Index q = 0; q < xa.cols(); ++q) {
    const Eigen::Vector3d a = xa.col(q), b = xb.col(q);
    const Eigen::Vector3d c = a.cross(b);
    r += quad_.parametric_weights()(q) *
         c.dot(Eigen::Vector3d(va.col(q)).cross(b) + a.cross(Eigen::Vector3d(vb.col(q)))) /
         c.norm();
  }
  return r;
}

stokes::LinearFlow CapsuleModel::imposed_flow(const Eigen::Matrix3Xd& x) const {
  stokes::LinearFlow flow;
  flow.grad = params_.flow_gradient;
  if (params_.follow_centroid) {
    const Eigen::Vector3d centroid =
        geometry::volume_moments(quad_.values(x), geometry::compute_quadrature_geometry(quad_, x))
            .centroid;
    flow.U = -(flow.grad * centroid);
  }
  return flow;
}

Eigen::Matrix3Xd CapsuleModel::quadrature_area_normal(const Eigen::Matrix3Xd& x) const {
  const Eigen::MatrixXd xa = quad_.d_xi(x), xb = quad_.d_eta(x);
  Eigen::Matrix3Xd an(3, xa.cols());
  for (Eigen::Index q = 0; q < xa.cols(); ++q) {  // (x_ξ × x_η) w_q, written out
    const double w = quad_.parametric_weights()(q);
    an(0, q) = w * (xa(1, q) * xb(2, q) - xa(2, q) * xb(1, q));
    an(1, q) = w * (xa(2, q) * xb(0, q) - xa(0, q) * xb(2, q));
    an(2, q) = w * (xa(0, q) * xb(1, q) - xa(1, q) * xb(0, q));
  }
  return an;
}

double CapsuleModel::normal_flux(const Eigen::Matrix3Xd& area_normal,
                                 const Eigen::MatrixXd& v) const {
  return (quad_.values(v).array() * area_normal.array()).sum();
}

void CapsuleModel::smooth_geometry(const Eigen::Matrix3Xd& x_old, Eigen::Matrix3Xd& x) const {
  if (!params_.smoothing) return;
  Eigen::Matrix3Xd dx = x - x_old;
  smoother_.smooth_geometry(ref_, dx);
  x = x_old + dx;
}

}  // namespace vekta::dynamics
