#include "stokes/bie_solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "geometry/surface_geometry.hpp"

namespace vekta::stokes {

int BieCounters::iteration_quantile(double q) const {
  long total = 0;
  for (long c : histogram) total += c;
  if (total == 0) return 0;
  long seen = 0;
  for (size_t k = 0; k < histogram.size(); ++k) {
    seen += histogram[k];
    if (static_cast<double>(seen) >= q * static_cast<double>(total)) return static_cast<int>(k);
  }
  return static_cast<int>(histogram.size()) - 1;
}

BieCounters BieCounters::since(const BieCounters& start) const {
  BieCounters d;
  d.solves = solves - start.solves;
  d.iterations = iterations - start.iterations;
  d.applications = applications - start.applications;
  d.factorisations = factorisations - start.factorisations;
  for (size_t k = 0; k < histogram.size(); ++k) d.histogram[k] = histogram[k] - start.histogram[k];
  return d;
}

BoundaryIntegralSolver::BoundaryIntegralSolver(const geometry::SurfaceMesh& mesh,
                                               BieOptions options, const Symmetry* symmetry)
    : mesh_(&mesh),
      tables_(mesh, options),
      symmetry_(symmetry ? *symmetry : Symmetry::none(mesh)),
      layers_(tables_, &symmetry_) {
  if (symmetry_.n_nodes() != mesh.n_nodes())
    throw std::invalid_argument("BoundaryIntegralSolver: the symmetry is of another mesh");
}

NearField BoundaryIntegralSolver::near_field(const Eigen::Matrix3Xd& x) {
  if (x.cols() != mesh_->n_nodes())
    throw std::invalid_argument("BoundaryIntegralSolver: fields must have one column per node");
  layers_.reset(x, false);
  return layers_.near_field();
}

void BoundaryIntegralSolver::factor(double lambda, const Eigen::Matrix3Xd& v_targets,
                                    double v_flux) {
  const Eigen::Index n = 3 * Eigen::Index{layers_.n_targets()};
  if (dense_.rows() != n) dense_.resize(n, n);
  // dense_ holds the operator's transpose: assembly writes it column by column.
  layers_.assemble_double_layer_transposed(dense_);
  const double a = 1.0 + lambda, b = (1.0 - lambda) / (4.0 * std::numbers::pi);
  dense_ *= -b;
  dense_.diagonal().array() += a;
  if (v_flux != 0.0) {
    flux_w_.resize(3, layers_.n_targets());
    layers_.flux_weights(flux_w_);
    const Eigen::Map<const Eigen::VectorXd> v(v_targets.data(), n), w(flux_w_.data(), n);
    dense_.noalias() += ((1.0 - lambda) / v_flux) * w * v.transpose();
  }
  lu_.compute(dense_.transpose());
  factored_ = true;
  factored_lambda_ = lambda;
  ++counters_.factorisations;
}

void BoundaryIntegralSolver::check(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& load,
                                   const LinearFlow& flow, double lambda, double capillary_number,
                                   const Eigen::Matrix3Xd* guess, double load_scale) const {
  if (!(lambda > 0)) throw std::invalid_argument("BoundaryIntegralSolver: lambda must be > 0");
  if (!(capillary_number > 0))
    throw std::invalid_argument("BoundaryIntegralSolver: Ca must be > 0");
  const Eigen::Index n = mesh_->n_nodes();
  if (x.cols() != n || load.cols() != n || (guess && guess->cols() != n))
    throw std::invalid_argument("BoundaryIntegralSolver: fields must have one column per node");
  if (!symmetry_.trivial()) {
    constexpr double kInvariant = 1e-8;  // relative: round-off of an invariant computation
    if (!symmetry_.admits_flow(flow.U, flow.grad))
      throw std::invalid_argument("BoundaryIntegralSolver: the flow breaks the solver's symmetry");
    // Loads relative to at least a unit traction (G_s/l): a load that is round-off everywhere
    // (a resting, unstressed capsule) has no meaningful symmetry of its own. A load is allowed
    // 1e-6 of its size, or of load_scale where the caller formed it as a difference quotient
    // (the area constraint's ∂f/∂α, whose round-off is that of the loads it differences over
    // the step, solve_with_response): the solve then uses its invariant part (symmetric_load).
    constexpr double kInvariantLoad = 1e-6;
    const double xs = x.cwiseAbs().maxCoeff(),
                 fs = std::max(load.cwiseAbs().maxCoeff(), load_scale);
    const double ax = symmetry_.asymmetry(x) / xs,
                 af = symmetry_.asymmetry(load) / std::max(fs, 1.0);
    if (ax > kInvariant || af > kInvariantLoad) {
      char what[160];
      std::snprintf(what, sizeof what,
                    "BoundaryIntegralSolver: the shape or load breaks the solver's symmetry "
                    "(relative asymmetry "
                    "%.2e of the shape, %.2e of the load)",
                    ax, af);
      throw SymmetryBroken(what);
    }
  }
}

void BoundaryIntegralSolver::prepare(const Eigen::Matrix3Xd& x, double lambda,
                                     const NearField* near) {
  layers_.reset(x, lambda != 1.0, near);
  const int nt = layers_.n_targets();
  v_targets_.resize(3, nt);
  v_flux_ = 0.0;
  if (lambda != 1.0 && tables_.options().deflate_flux) {
    const Eigen::Matrix3Xd v = geometry::compute_first_order_geometry(*mesh_, x).n;
    v_flux_ = layers_.normal_flux(v);
    const std::vector<int>& targets = layers_.targets();
    for (int t = 0; t < nt; ++t) v_targets_.col(t) = v.col(targets[static_cast<size_t>(t)]);
  }
}

void BoundaryIntegralSolver::flow_term(const Eigen::Matrix3Xd& x, const LinearFlow* flow,
                                       Eigen::Matrix3Xd& rhs) const {
  const int nt = layers_.n_targets();
  const std::vector<int>& targets = layers_.targets();
  rhs.resize(3, nt);
  if (flow) {
    for (int t = 0; t < nt; ++t)
      rhs.col(t) = 2.0 * (flow->grad * x.col(targets[static_cast<size_t>(t)]) + flow->U);
  } else {
    rhs.setZero();
  }
}

const Eigen::Matrix3Xd& BoundaryIntegralSolver::invariant_load(const Eigen::Matrix3Xd& load,
                                                               Eigen::Matrix3Xd& full) {
  if (symmetry_.trivial()) return load;
  // The invariant part of the load: the representatives' values and their exact images.
  load_t_.resize(3, layers_.n_targets());
  full.resize(3, load.cols());
  symmetry_.restrict_to(load, load_t_);
  symmetry_.expand(load_t_, full);
  return full;
}

void BoundaryIntegralSolver::right_hand_side(const Eigen::Matrix3Xd& x,
                                             const Eigen::Matrix3Xd& load, const LinearFlow* flow,
                                             double capillary_number) {
  // rhs = 2 u∞ - (1/(4π Ca)) ∮ S·Δf dS at the targets
  flow_term(x, flow, rhs_);
  if (!load.isZero(0.0)) {
    out_t_.resize(3, layers_.n_targets());
    layers_.single_layer(invariant_load(load, load_full_), out_t_);
    rhs_ -= out_t_ / (4.0 * std::numbers::pi * capillary_number);
  }
}

void BoundaryIntegralSolver::right_hand_side_pair(const Eigen::Matrix3Xd& x,
                                                  const Eigen::Matrix3Xd& load,
                                                  const Eigen::Matrix3Xd& dload,
                                                  const LinearFlow& flow, double capillary_number) {
  // right_hand_side(load, flow) into rhs_ and right_hand_side(dload, no flow) into rhs2_, with
  // the two single layers evaluated as one pair.
  if (load.isZero(0.0) || dload.isZero(0.0)) {
    right_hand_side(x, dload, nullptr, capillary_number);
    rhs2_ = rhs_;
    right_hand_side(x, load, &flow, capillary_number);
    return;
  }
  flow_term(x, &flow, rhs_);
  flow_term(x, nullptr, rhs2_);
  out_t_.resize(3, layers_.n_targets());
  out_t2_.resize(3, layers_.n_targets());
  layers_.single_layer_pair(invariant_load(load, load_full_), invariant_load(dload, load_full2_),
                            out_t_, out_t2_);
  rhs_ -= out_t_ / (4.0 * std::numbers::pi * capillary_number);
  rhs2_ -= out_t2_ / (4.0 * std::numbers::pi * capillary_number);
}

void BoundaryIntegralSolver::expand_reduced(const Eigen::VectorXd& w,
                                            Eigen::Matrix3Xd& full) const {
  const Eigen::Map<const Eigen::Matrix3Xd> v(w.data(), 3, layers_.n_targets());
  if (symmetry_.trivial()) {
    full = v;
  } else {
    symmetry_.expand(v, full);
  }
}

void BoundaryIntegralSolver::operator_values(const Eigen::VectorXd& w,
                                             const Eigen::Matrix3Xd& layer, double flux,
                                             double lambda, Eigen::VectorXd& y) const {
  // (1+λ) u - ((1-λ)/(4π)) PV∮ u·T·n dS = rhs
  // Wielandt deflation [Pozrikidis1992 §4.7]: with K = (1/4π) PV∮ ·T·n dS, the flux
  // functional ⟨n, u⟩ = ∮ u·n dS is a left eigenvector of K with eigenvalue 1, so the
  // operator has the eigenvalue 2λ (singular as λ → 0), which slows GMRES at λ < 1. With
  // K' = K − v ⟨n, ·⟩ / ⟨n, v⟩ (v the node normals) that eigenvalue becomes 1 + λ and the rest
  // of the spectrum is unchanged. The exact solution has zero flux (incompressible interior),
  // so it solves both forms; the discrete flux error is divided by 1 + λ instead of 2λ.
  const double a = 1.0 + lambda, b = (1.0 - lambda) / (4.0 * std::numbers::pi);
  const Eigen::Index nt = layers_.n_targets();
  const Eigen::Map<const Eigen::Matrix3Xd> v(w.data(), 3, nt);
  Eigen::Map<Eigen::Matrix3Xd> out(y.data(), 3, nt);
  out = a * v - b * layer;
  if (v_flux_ != 0.0) out += ((1.0 - lambda) * flux / v_flux_) * v_targets_;
}

void BoundaryIntegralSolver::refresh_preconditioner(double lambda, BieResult& result) {
  if (tables_.options().preconditioner == Preconditioner::lu &&
      (!factored_ || factored_lambda_ != lambda ||
       last_iterations_ > tables_.options().preconditioner_refresh)) {
    factor(lambda, v_targets_, v_flux_);
    result.refactored = true;
  }
}

void BoundaryIntegralSolver::start_value(const Eigen::Matrix3Xd& x, const LinearFlow* flow,
                                         double lambda, const Eigen::Matrix3Xd* guess,
                                         const Eigen::Matrix3Xd& rhs, Eigen::VectorXd& start) {
  const int nt = layers_.n_targets();
  const std::vector<int>& targets = layers_.targets();
  sol_.resize(3, nt);
  // With the LU preconditioner GMRES starts from zero: its first iterate is already the
  // preconditioned solution, and a warm start's residual would cost one more application
  // than it saves (measured: 3.25 against 3.19 iterations per solve, Ca = 1.5, (10,8)).
  if (tables_.options().preconditioner == Preconditioner::lu) {
    sol_.setZero();
  } else if (guess) {
    symmetry_.restrict_to(*guess, sol_);
  } else if (flow) {
    for (int t = 0; t < nt; ++t)
      sol_.col(t) = flow->grad * x.col(targets[static_cast<size_t>(t)]) + flow->U;
  } else {
    sol_ = rhs / (1.0 + lambda);
  }
  start = Eigen::Map<const Eigen::VectorXd>(sol_.data(), 3 * nt);
}

void BoundaryIntegralSolver::record(const GmresReport& rep, BieResult& result) {
  result.iterations = rep.iterations;
  result.applications = rep.applications;
  result.residual = rep.residual;
  result.converged = rep.converged;
  ++counters_.histogram[static_cast<size_t>(
      std::min<int>(rep.iterations, static_cast<int>(counters_.histogram.size()) - 1))];
}

void BoundaryIntegralSolver::finish(const Eigen::Matrix3Xd& sol, BieResult& result) {
  result.u.resize(3, mesh_->n_nodes());
  if (symmetry_.trivial()) {
    result.u = sol;
  } else {
    symmetry_.expand(sol, result.u);
  }
  mesh_->average_coincident(result.u);
  ++counters_.solves;
  counters_.iterations += result.iterations;
  counters_.applications += result.applications;
}

BieResult BoundaryIntegralSolver::solve_prepared(const Eigen::Matrix3Xd& x, const LinearFlow* flow,
                                                 double lambda, const Eigen::Matrix3Xd* guess) {
  const int nt = layers_.n_targets();
  BieResult result;
  if (lambda == 1.0) {
    sol_ = 0.5 * rhs_;
    finish(sol_, result);
    return result;
  }
  u_full_.resize(3, mesh_->n_nodes());
  out_t_.resize(3, nt);
  const auto op = [&](const Eigen::VectorXd& w, Eigen::VectorXd& y) {
    expand_reduced(w, u_full_);
    layers_.double_layer(u_full_, out_t_);
    operator_values(w, out_t_, layers_.density_flux(0), lambda, y);
  };
  refresh_preconditioner(lambda, result);
  const BieOptions& o = tables_.options();
  start_value(x, flow, lambda, guess, rhs_, gmres_x_);
  rhs_vector_ = Eigen::Map<const Eigen::VectorXd>(rhs_.data(), 3 * nt);
  const GmresReport rep = gmres(op, preconditioner(), rhs_vector_, gmres_x_, o.gmres_tolerance,
                                o.gmres_restart, o.gmres_max_iterations, gmres_);
  sol_ = Eigen::Map<const Eigen::Matrix3Xd>(gmres_x_.data(), 3, nt);
  record(rep, result);
  last_iterations_ = rep.iterations;
  finish(sol_, result);
  return result;
}

BiePair BoundaryIntegralSolver::solve_prepared_pair(const Eigen::Matrix3Xd& x,
                                                    const LinearFlow* flow, double lambda,
                                                    const Eigen::Matrix3Xd* guess,
                                                    const Eigen::Matrix3Xd* dguess) {
  // Two solves of one operator, by two GMRES runs in step: while both need the operator, it is
  // applied to both directions at once (double_layer_pair), which reads the stored Duffy
  // geometry once and shares the kernel's r-dependent part. Each run's arithmetic is that of
  // solve_prepared; only the preconditioner's refresh is decided once for the pair, before it,
  // from the larger iteration count of the pair before.
  const int nt = layers_.n_targets();
  BiePair out;
  if (lambda == 1.0) {
    sol_ = 0.5 * rhs_;
    finish(sol_, out.u);
    sol_ = 0.5 * rhs2_;
    finish(sol_, out.du);
    return out;
  }
  u_full_.resize(3, mesh_->n_nodes());
  u_full2_.resize(3, mesh_->n_nodes());
  out_t_.resize(3, nt);
  out_t2_.resize(3, nt);
  refresh_preconditioner(lambda, out.u);
  const BieOptions& o = tables_.options();
  start_value(x, flow, lambda, guess, rhs_, gmres_x_);
  start_value(x, nullptr, lambda, dguess, rhs2_, gmres_x2_);
  rhs_vector_ = Eigen::Map<const Eigen::VectorXd>(rhs_.data(), 3 * nt);
  rhs_vector2_ = Eigen::Map<const Eigen::VectorXd>(rhs2_.data(), 3 * nt);
  GmresSolve s1(preconditioner(), rhs_vector_, gmres_x_, o.gmres_tolerance, o.gmres_restart,
                o.gmres_max_iterations, gmres_);
  GmresSolve s2(preconditioner(), rhs_vector2_, gmres_x2_, o.gmres_tolerance, o.gmres_restart,
                o.gmres_max_iterations, gmres2_);
  for (;;) {
    const Eigen::VectorXd* v1 = s1.request();
    const Eigen::VectorXd* v2 = s2.request();
    if (!v1 && !v2) break;
    if (v1 && v2) {
      expand_reduced(*v1, u_full_);
      expand_reduced(*v2, u_full2_);
      layers_.double_layer_pair(u_full_, u_full2_, out_t_, out_t2_);
      operator_values(*v1, out_t_, layers_.density_flux(0), lambda, s1.result());
      operator_values(*v2, out_t2_, layers_.density_flux(1), lambda, s2.result());
      s1.deliver();
      s2.deliver();
    } else {
      GmresSolve& s = v1 ? s1 : s2;
      expand_reduced(v1 ? *v1 : *v2, u_full_);
      layers_.double_layer(u_full_, out_t_);
      operator_values(v1 ? *v1 : *v2, out_t_, layers_.density_flux(0), lambda, s.result());
      s.deliver();
    }
  }
  record(s1.report(), out.u);
  record(s2.report(), out.du);
  last_iterations_ = std::max(s1.report().iterations, s2.report().iterations);
  sol_ = Eigen::Map<const Eigen::Matrix3Xd>(gmres_x_.data(), 3, nt);
  finish(sol_, out.u);
  sol_ = Eigen::Map<const Eigen::Matrix3Xd>(gmres_x2_.data(), 3, nt);
  finish(sol_, out.du);
  return out;
}

BieResult BoundaryIntegralSolver::solve(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& load,
                                        const LinearFlow& flow, double lambda,
                                        double capillary_number, const Eigen::Matrix3Xd* guess,
                                        const NearField* near) {
  check(x, load, flow, lambda, capillary_number, guess);
  prepare(x, lambda, near);
  right_hand_side(x, load, &flow, capillary_number);
  return solve_prepared(x, &flow, lambda, guess);
}

BiePair BoundaryIntegralSolver::solve_with_response(
    const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& load, const Eigen::Matrix3Xd& dload,
    const LinearFlow& flow, double lambda, double capillary_number, const Eigen::Matrix3Xd* guess,
    const Eigen::Matrix3Xd* dguess, const NearField* near, double dload_scale) {
  check(x, load, flow, lambda, capillary_number, guess);
  check(x, dload, flow, lambda, capillary_number, dguess, dload_scale);
  prepare(x, lambda, near);
  if (tables_.options().response == ResponseSolve::fused) {
    right_hand_side_pair(x, load, dload, flow, capillary_number);
    return solve_prepared_pair(x, &flow, lambda, guess, dguess);
  }
  BiePair out;
  right_hand_side(x, load, &flow, capillary_number);
  out.u = solve_prepared(x, &flow, lambda, guess);
  right_hand_side(x, dload, nullptr, capillary_number);
  out.du = solve_prepared(x, nullptr, lambda, dguess);
  return out;
}

}  // namespace vekta::stokes
