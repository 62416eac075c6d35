#include "dynamics/simulation.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/errors.hpp"
#include "dynamics/integrators.hpp"
#include "dynamics/run_file.hpp"
#include "geometry/reference_shape.hpp"
#include "geometry/surface_geometry.hpp"
#include "io/h5file.hpp"

namespace vekta::dynamics {
namespace {

/// Viscosity ratios up to which the mirror-symmetric state of a cell in shear is the stable
/// one, so that [solver] symmetry = "auto" reduces the solve. Measured with full solves seeded
/// by a 5 deg roll out of the shear plane (normal cell, Ca 1.5, (10,6), t = 25;
/// docs/validation.md, "Symmetry"): the out-of-plane moment decays at lambda = 0.1, 1 and 2 and
/// grows at lambda = 5 (rate +0.13, then an element collapses at t = 14.9).
constexpr double kSymmetricViscosityRatio = 2.0;

ModelParameters model_parameters(const config::SceneConfig& s, stokes::Symmetry symmetry) {
  ModelParameters p{mechanics::MembraneLaw(s.cell.law, config::law_parameter(s.cell)),
                    s.flow.viscosity_ratio,
                    flow_gradient(s.flow.type),
                    s.flow.ca_schedule.empty() ? CaSchedule(s.flow.capillary_number)
                                               : CaSchedule(s.flow.ca_schedule),
                    s.numerics.smoothing,
                    stokes::BieOptions{},
                    mechanics::HingePenalty{},
                    false,
                    std::move(symmetry),
                    mechanics::Bending{s.cell.bending_modulus},
                    s.prestress.form};
  p.bie.gmres_tolerance = s.solver.gmres_tolerance;
  p.bie.gmres_restart = s.numerics.gmres_restart;
  p.bie.gmres_max_iterations = s.numerics.gmres_max_iterations;
  p.bie.deflate_flux = s.numerics.deflate;
  p.bie.singular_radial = s.numerics.singular_radial;
  p.bie.singular_angular = s.numerics.singular_angular;
  p.bie.preconditioner =
      s.solver.precondition ? stokes::Preconditioner::lu : stokes::Preconditioner::none;
  p.bie.preconditioner_refresh = s.numerics.preconditioner_refresh;
  p.bie.response = s.solver.response;
  p.hinge_penalty = {s.numerics.hinge_penalty, s.numerics.hinge_from_rest};
  p.volume_correction = s.numerics.volume_correction;
  p.follow_centroid = s.flow.follow_centroid && p.symmetry.trivial();
  return p;
}

/// The symmetry the scene's solve is reduced by: [solver] symmetry = "auto" uses the mirror
/// group of the placed shape and the flow where the symmetric state is the stable one
/// (kSymmetricViscosityRatio, docs/validation.md "Symmetry"); "none" never.
stokes::Symmetry scene_symmetry(const config::SceneConfig& s, const geometry::SurfaceMesh& mesh,
                                const Eigen::Matrix3Xd& x) {
  if (s.solver.symmetry == config::SymmetryMode::none ||
      s.flow.viscosity_ratio > kSymmetricViscosityRatio || s.numerics.smoothing)
    return stokes::Symmetry::none(mesh);
  return stokes::Symmetry::detect(mesh, x, flow_gradient(s.flow.type));
}

/// Smallest distance between neighbouring nodes along element lines (the Δx_min of eq. 3.6).
double min_node_spacing(const geometry::SurfaceMesh& mesh, const Eigen::Matrix3Xd& x) {
  double h = std::numeric_limits<double>::infinity();
  const int nb = mesh.n_b();
  for (int e = 0; e < mesh.n_elements(); ++e)
    for (int j = 0; j < nb; ++j)
      for (int i = 0; i + 1 < nb; ++i) {
        h = std::min(h, (x.col(mesh.node(e, i + 1, j)) - x.col(mesh.node(e, i, j))).norm());
        h = std::min(h, (x.col(mesh.node(e, j, i + 1)) - x.col(mesh.node(e, j, i))).norm());
      }
  return h;
}

/// Curvature of the section z = 0 at the node furthest along +x (the edge of a capsule in
/// planar extension): the normal curvature -b(v,v)/a(v,v) along the tangent v closest to e_y.
double edge_curvature(const geometry::SurfaceMesh& mesh, const Eigen::Matrix3Xd& x) {
  Eigen::Index tip;
  x.row(0).maxCoeff(&tip);
  const geometry::SurfaceGeometry g = geometry::compute_geometry(mesh, x);
  const Eigen::Vector3d n = g.n.col(tip);
  const Eigen::Vector3d v = (Eigen::Vector3d::UnitY() - n.y() * n).normalized();
  const double v1 = v.dot(g.tc1.col(tip)), v2 = v.dot(g.tc2.col(tip));
  const auto b = g.curv.col(tip);
  return -(b(0) * v1 * v1 + 2.0 * b(1) * v1 * v2 + b(2) * v2 * v2);
}

}  // namespace

Eigen::Matrix3Xd rest_positions(const config::CellConfig& cell, const geometry::SurfaceMesh& mesh) {
  Eigen::Matrix3Xd x = geometry::place_shape(mesh, config::reference_shape(cell),
                                             geometry::tilt_in_shear_plane(cell.tilt_deg));
  if (cell.roll_deg != 0.0) x = geometry::roll_about_flow_axis(cell.roll_deg) * x;
  return x;
}

Simulation::Simulation(config::SceneConfig scene)
    : scene_(std::move(scene)),
      mesh_(geometry::Topology::with_elements(scene_.mesh.elements), scene_.mesh.points),
      quad_(mesh_, 2 * scene_.mesh.points),
      shape_(config::reference_shape(scene_.cell)) {
  // The mirror group of the unrolled start, whether or not the solve is reduced by it: its
  // departure is recorded per step (StepRecord::asymmetry), the measure of whether the symmetric
  // state is the stable one.
  config::CellConfig unrolled = scene_.cell;
  unrolled.roll_deg = 0.0;
  x_ref_ = rest_positions(unrolled, mesh_);
  start_symmetry_ = stokes::Symmetry::detect(mesh_, x_ref_, flow_gradient(scene_.flow.type));
  if (scene_.cell.roll_deg != 0.0) x_ref_ = rest_positions(scene_.cell, mesh_);
  x_ref_.row(0).maxCoeff(&marker_);  // the tracked material point: the node furthest along x
  const analysis::ShapeDiagnostics d0 = analysis::shape_diagnostics(quad_, x_ref_);
  area0_ = d0.area;
  volume0_ = d0.volume;
  stokes::Symmetry symmetry = scene_symmetry(scene_, mesh_, x_ref_);
  if (!symmetry.trivial()) {
    // Exact images: every later velocity is expanded exactly, so x stays invariant to round-off.
    Eigen::Matrix3Xd reduced(3, symmetry.n_representatives());
    symmetry.restrict_to(x_ref_, reduced);
    symmetry.expand(reduced, x_ref_);
  }
  model_ =
      std::make_unique<CapsuleModel>(mesh_, x_ref_, model_parameters(scene_, std::move(symmetry)));
  constraint_.area0 = model_->area(x_ref_);
  const config::PrestressConfig& pc = scene_.prestress;
  pid_ = pc.mode == config::PrestressMode::adaptive && pc.controller == config::AreaControl::pid;
  constrained_ = pc.mode == config::PrestressMode::adaptive &&
                 pc.controller == config::AreaControl::constraint;
  reuse_last_stage_ = scene_.time.fsal && !pid_ && !scene_.numerics.smoothing;
  constraint_.relaxation_time = scene_.prestress.relaxation_time;
}

Simulation::~Simulation() = default;

StepRecord Simulation::record(double t, const Eigen::Matrix3Xd& x, double alpha,
                              const mechanics::MembraneState& m, const StepStats& stats) const {
  const analysis::ShapeDiagnostics raw = analysis::shape_diagnostics(quad_, x);
  const double f = report_factor();
  const analysis::ShapeDiagnostics d = raw.scaled(f);
  StepRecord r;
  r.t = t;
  r.dt = stats.dt;
  r.L = d.ellipsoid.L;
  r.W = d.ellipsoid.W;
  r.S = d.ellipsoid.S;
  r.D = d.ellipsoid.D;
  r.D_xy = d.ellipsoid.D_xy;
  r.phi_deg = d.ellipsoid.phi_deg;
  r.area = d.area;
  r.volume = d.volume;
  r.area_error = raw.area / area0_ - 1.0;
  r.volume_error = raw.volume / volume0_ - 1.0;
  Eigen::Index kmin, kmax;
  r.tau_min = m.tension_min.minCoeff(&kmin);
  r.tau_max = m.tension_max.maxCoeff(&kmax);
  r.tau_min_at = f * x.col(kmin);
  r.tau_max_at = f * x.col(kmax);
  r.edge_curvature = edge_curvature(mesh_, x) / f;
  r.alpha = alpha;
  r.gmres_iterations = stats.gmres_iterations;
  r.evaluations = stats.evaluations;
  r.centroid = d.centroid;
  const Eigen::Vector3d arm = x.col(marker_) - raw.centroid;
  r.marker_angle = std::atan2(arm.z(), arm.x());
  r.asymmetry = f * start_symmetry_.asymmetry(x);
  return r;
}

StepRecord Simulation::observe(const RunState& s, const StepStats& stats) const {
  if (!s.x.allFinite())
    throw NumericalError(s.t, "positions", "not finite (NaN or Inf)",
                         "reduce [time] dt or use scheme = \"adaptive\"");
  const mechanics::MembraneState m = model_->membrane_state(s.x, s.prestress.alpha);
  const StepRecord r = record(s.t, s.x, s.prestress.alpha, m, stats);
  if (m.stretch1.cwiseProduct(m.stretch2).minCoeff() < 1e-2)
    throw NumericalError(s.t, "element Jacobian",
                         "a surface element has collapsed (local area ratio < 0.01)",
                         "raise the resolution or reduce the time step");
  if (std::abs(r.volume_error) > scene_.numerics.volume_drift)
    throw NumericalError(
        s.t, "volume",
        "drift " + std::to_string(r.volume_error) + " exceeds [numerics] volume_drift",
        "raise the resolution ([mesh] points) or reduce the time step");
  if (scene_.prestress.mode == config::PrestressMode::adaptive &&
      std::abs(r.area_error) > scene_.numerics.area_drift)
    throw NumericalError(s.t, "area",
                         "drift " + std::to_string(r.area_error) + " exceeds [numerics] area_drift",
                         "the prestress control could not hold the area");
  return r;
}

StepStats Simulation::advance(RunState& s, double dt_limit) {
  const config::PrestressConfig& pc = scene_.prestress;
  // The prestress of the whole step: fixed, the PID's, or the area constraint's linearisation
  // point (each evaluation then sets its own α).
  const double alpha = pc.mode == config::PrestressMode::off ? 0.0 : s.prestress.alpha;
  StepStats stats;
  double stage_alpha = alpha;
  // Every stage of the step (and of its retries) integrates with the near field of the start
  // shape: the velocity is then smooth in x within the step, so the RK order and the embedded
  // error estimate hold (with each stage's own near field a target crossing the near distance
  // made the estimate O(1) and drove the adaptive step to its 1e-7 floor for 1e4 steps,
  // Skalak C = 1, extension, Ca = 3, (6,10), t = 1.8; docs/validation.md §J).
  const stokes::NearField near = model_->near_field(s.x);
  const VelocityFn u = [&](double t, const Eigen::Matrix3Xd& x) {
    CapsuleModel::Evaluation ev =
        constrained_ ? model_->evaluate_constrained(t, x, alpha, constraint_, &s.u, &s.du, &near)
                     : model_->evaluate(t, x, alpha, &s.u, &near);
    ++stats.evaluations;
    stats.gmres_iterations += ev.iterations;
    s.u = ev.u;
    if (constrained_) s.du = std::move(ev.du);
    stage_alpha = ev.alpha;
    return ev.u;
  };
  if (scene_.time.scheme == config::TimeScheme::rk4) {
    const double dt = std::min(scene_.time.dt, dt_limit);
    s.x = rk4_step(u, s.t, s.x, dt);
    s.t += dt;
    s.dt_next = scene_.time.dt;
    stats.dt = dt;
    if (constrained_) s.prestress.alpha = stage_alpha;  // the last stage's (at x + dt k3)
    first_stage_.valid = false;
    return stats;
  }
  if (scene_.time.scheme == config::TimeScheme::rkc)
    return advance_chebyshev(s, dt_limit, u, stats, stage_alpha);
  // Adaptive: dt <= stability * Ca * dx_min (eq. 3.6), and the local error <= tolerance.
  const double ca = model_->parameters().capillary_number.at(s.t);
  double dt_stable = scene_.numerics.stability * std::max(ca, 1e-3) * min_node_spacing(mesh_, s.x);
  if (pid_)
    dt_stable = std::min(dt_stable, scene_.numerics.prestress_max_dt > 0
                                        ? scene_.numerics.prestress_max_dt
                                        : scene_.numerics.prestress_max_dt_per_sqrt_ca *
                                              std::sqrt(std::max(ca, 1e-3)));
  StepController control(scene_.time.tolerance, 1e-7, dt_stable, s.step_ratio);
  double dt = std::min({s.dt_next > 0 ? s.dt_next : scene_.time.dt, dt_stable, dt_limit});
  // First same as last: the previous step's last stage is u at this x with this α. It was
  // integrated with the previous step's near field; where the classification has changed in
  // between, the two rules differ by the quadrature error (~1e-7 of u), which perturbs this
  // step by ~dt times that, far below the local error tolerance.
  Eigen::Matrix3Xd k1;
  const bool reuse = first_stage_.valid;
  if (reuse) k1 = std::move(first_stage_.u);
  first_stage_.valid = false;
  stats.reused_first_stage = reuse;
  for (int attempt = 0; attempt < 30; ++attempt) {
    EmbeddedStep step = bogacki_shampine_step(u, s.t, s.x, dt, k1.size() > 0 ? &k1 : nullptr);
    if (k1.size() == 0) k1 = step.k1;  // a retry starts from the same stage
    double dt_next;
    if (control.accept(step.error, dt, &dt_next) && step.x.allFinite()) {
      s.x = std::move(step.x);
      s.t += dt;
      s.dt_next = dt_next;
      s.step_ratio = control.memory();
      if (constrained_) s.prestress.alpha = stage_alpha;  // α at the new x (the last stage)
      if (reuse_last_stage_) {
        first_stage_.valid = true;
        first_stage_.u = std::move(step.k4);
      }
      stats.dt = dt;
      stats.rejected = attempt;
      return stats;
    }
    dt = std::min(dt_next, 0.5 * dt);
  }
  throw NumericalError(s.t, "time step", "the adaptive step was rejected 30 times",
                       "lower [time] tolerance or raise the resolution");
}

double Simulation::spectral_radius(const RunState& s, const VelocityFn& u,
                                   const Eigen::Matrix3Xd& f0, StepStats& stats) {
  // The nonlinear power method on the Jacobian of u [SommeijerShampineVerwer1997, §4]:
  // J v ≈ (u(x + δ v) - u(x)) / δ, from the last estimate's vector, or else from a fixed
  // oscillating field (invariant under the solve's symmetry) that has weight on the stiff,
  // grid-scale modes.
  constexpr int kColdIterations = 20, kWarmIterations = 6;
  Eigen::Matrix3Xd v = radius_vector_;
  const bool cold = v.cols() != s.x.cols();
  if (cold) {
    v.resize(3, s.x.cols());
    for (Eigen::Index n = 0; n < v.cols(); ++n)
      for (int k = 0; k < 3; ++k) v(k, n) = std::sin(1.0 + 7.3 * static_cast<double>(n) + 2.1 * k);
    if (!symmetry().trivial()) {
      Eigen::Matrix3Xd reduced(3, symmetry().n_representatives());
      symmetry().restrict_to(v, reduced);
      symmetry().expand(reduced, v);
    }
    mesh_.average_coincident(v);  // a displacement that keeps the copies of a node together
  }
  const double x_scale = s.x.cwiseAbs().maxCoeff();
  double rho = 0.0;
  for (int it = 0; it < (cold ? kColdIterations : kWarmIterations); ++it) {
    const double delta = 1e-4 * x_scale / std::max(v.norm(), 1e-300);
    const Eigen::Matrix3Xd jv = (u(s.t, s.x + delta * v) - f0) / delta;
    ++stats.evaluations;
    const double estimate = jv.norm() / v.norm();
    if (!(estimate > 0.0) || !std::isfinite(estimate))
      throw NumericalError(s.t, "spectral radius",
                           "the power iteration gave " + std::to_string(estimate),
                           "use [time] scheme = \"adaptive\" for this scene");
    v = jv / jv.norm();  // normalised, or the iterate overflows over a long run's many estimates
    const bool settled = it > 0 && std::abs(estimate - rho) <= 0.05 * estimate;
    rho = estimate;
    if (settled) break;
  }
  radius_vector_ = v;
  return rho;
}

StepStats Simulation::advance_chebyshev(RunState& s, double dt_limit, const VelocityFn& u,
                                        StepStats& stats, const double& stage_alpha) {
  // Runge-Kutta-Chebyshev: the step is set by the local error alone, and the number of stages
  // by the step times the spectral radius of the velocity's Jacobian (the membrane's
  // stiffness), estimated every kRadiusInterval steps, after a rejection and after a checkpoint.
  constexpr long kRadiusInterval = 25;
  constexpr int kMaxStages = 400;
  constexpr double kRadiusSafety = 1.3;
  StepController control(scene_.time.tolerance, 1e-7, std::max(scene_.time.t_end, 1.0),
                         s.step_ratio);
  double dt = std::min(s.dt_next > 0 ? s.dt_next : scene_.time.dt, dt_limit);
  Eigen::Matrix3Xd f0;
  stats.reused_first_stage = first_stage_.valid;
  if (first_stage_.valid) {
    f0 = std::move(first_stage_.u);
  } else {
    f0 = u(s.t, s.x);
  }
  first_stage_.valid = false;
  if (radius_step_ < 0 || s.step - radius_step_ >= kRadiusInterval) {
    spectral_radius_ = kRadiusSafety * spectral_radius(s, u, f0, stats);
    radius_step_ = s.step;
  }
  for (int attempt = 0; attempt < 30; ++attempt) {
    if (dt * spectral_radius_ > rkc_stable_interval(kMaxStages))
      dt = rkc_stable_interval(kMaxStages) / spectral_radius_;
    const int stages = rkc_stages(dt * spectral_radius_);
    // A step whose stages outgrow the stability interval (an underestimated spectral radius)
    // blows up inside the step, and a solve of its wild stage geometry fails: that is a rejected
    // attempt, retried with a quarter of the step and a fresh estimate of the radius.
    ChebyshevStep step;
    bool failed = false;
    try {
      step = rkc_step(u, s.t, s.x, f0, dt, stages);
    } catch (const NumericalError&) {
      failed = true;
    }
    double dt_next = 0.25 * dt;
    if (!failed && control.accept(step.error, dt, &dt_next) && step.x.allFinite()) {
      s.x = std::move(step.x);
      s.t += dt;
      s.dt_next = dt_next;
      s.step_ratio = control.memory();
      if (constrained_) s.prestress.alpha = stage_alpha;  // α at the new x (its last evaluation)
      if (reuse_last_stage_) {
        first_stage_.valid = true;
        first_stage_.u = std::move(step.f1);
      }
      stats.dt = dt;
      stats.rejected = attempt;
      return stats;
    }
    dt = failed ? 0.25 * dt : std::min(dt_next, 0.5 * dt);
    if (failed || !step.x.allFinite())
      radius_vector_.resize(3, 0);  // start the power method afresh
    spectral_radius_ =
        kRadiusSafety * spectral_radius(s, u, f0, stats);  // a rejection may be instability
    radius_step_ = s.step;
  }
  throw NumericalError(s.t, "time step", "the Chebyshev step was rejected 30 times",
                       "lower [time] tolerance or raise the resolution");
}

}  // namespace vekta::dynamics
