#pragma once
// One cell in one flow, advanced in time: the driver of `vekta simulate`.
#include <Eigen/Core>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "analysis/oscillation.hpp"
#include "analysis/shape_diagnostics.hpp"
#include "config/scene_config.hpp"
#include "core/names.hpp"
#include "dynamics/capsule_model.hpp"
#include "dynamics/integrators.hpp"
#include "dynamics/prestress_controller.hpp"
#include "dynamics/step_record.hpp"
#include "geometry/reference_shape.hpp"
#include "geometry/surface_mesh.hpp"

namespace vekta::io {
class H5File;
}

namespace vekta::dynamics {

/// The evolving state; everything a checkpoint must hold to continue bit-for-bit.
struct RunState {
  double t = 0.0;
  long step = 0;
  double dt_next = 0.0;
  double step_ratio = 1.0;  // the step controller's memory
  Eigen::Matrix3Xd x;       // node positions, shape [3, N]
  Eigen::Matrix3Xd u;       // last interface velocity (GMRES warm start), shape [3, N]
  Eigen::Matrix3Xd du;      // area constraint: last velocity per unit α (its warm start), [3, N]
  /// alpha: the prestress at x (area constraint: the α that held the area at the last
  /// evaluation, the next step's linearisation point); e1, e2, steps: the PID's memory.
  PrestressController::History prestress;
  double next_frame_t = 0.0, next_checkpoint_t = 0.0;
};

struct RunOptions {
  std::string output_path;
  bool resume = false;
  bool quiet = false;
  const std::atomic<bool>* interrupted = nullptr;  // set by SIGINT: checkpoint and stop
  /// Start a fresh run from this shape (node positions [3, N]) and prestress instead of the
  /// reference shape: continuation from a previous steady state (a LORCA ramp).
  const Eigen::Matrix3Xd* initial_x = nullptr;
  double initial_alpha = 0.0;
  /// Called before every step: the number of OpenMP threads the step may use (protocols
  /// hand the threads of finished chains to the running ones); null: leave it as it is.
  std::function<int()> threads;
};

/// How a run ended: at its end or with its question answered; stopped by a numerical failure
/// (the last good state kept); or interrupted by a signal (resumable).
enum class RunStatus { complete, failed, interrupted };
inline constexpr auto kRunStatusNames =
    names::table<RunStatus>({{RunStatus::complete, "complete"},
                             {RunStatus::failed, "failed"},
                             {RunStatus::interrupted, "interrupted"}});
inline std::string to_string(RunStatus s) {
  return std::string(names::name_of(kRunStatusNames, s));
}

struct RunOutcome {
  Eigen::Matrix3Xd final_x;  // the last good shape
  double final_alpha = 0.0;  // and its prestress
  RunStatus status = RunStatus::complete;
  std::string failure;  // what failed and when (status failed)
  StepRecord initial, final;
  analysis::SteadyState steady;  // whole-period analysis of the run (shear flow)
  long steps = 0;
  long evaluations = 0;        // velocity evaluations of this invocation
  stokes::BieCounters solver;  // BIE solves, GMRES iterations, factorisations of this invocation
  double wall_seconds = 0.0;
  /// A resumed run file that had already answered its question (status complete, and t_end
  /// reached or the steady state found): nothing was computed, the file is untouched, and the
  /// outcome is the file's own (final = its last record, steady = its /steady).
  bool already_complete = false;
};

/// What one accepted step cost.
struct StepStats {
  double dt = 0.0;
  int evaluations = 0;          // velocity evaluations, those of rejected attempts included
  int rejected = 0;             // rejected attempts
  double gmres_iterations = 0;  // over all solves of the step
  bool reused_first_stage = false;
};

/// The cell of `cell` at rest on `mesh`, where a run without an initial shape starts (before
/// its mirror symmetry's exact images): the reference shape at the nodes, tilted in the shear
/// plane by tilt_deg, then rolled about the flow axis by roll_deg. Refined protocol cases move
/// their shape between meshes by its displacement from this (geometry::
/// interpolate_displacement_to_mesh).
Eigen::Matrix3Xd rest_positions(const config::CellConfig& cell, const geometry::SurfaceMesh& mesh);

class Simulation {
 public:
  explicit Simulation(config::SceneConfig scene);
  ~Simulation();

  RunOutcome run(const RunOptions& opt);

  const config::SceneConfig& scene() const { return scene_; }
  const geometry::SurfaceMesh& mesh() const { return mesh_; }
  /// Factor from the solver length unit to the report unit (R0 for erythrocytes).
  double report_factor() const { return shape_.scales().to_R0(); }
  const geometry::ReferenceShape& shape() const { return shape_; }
  /// The mirror symmetry the BIE is reduced by ([solver] symmetry; none if off or absent).
  const stokes::Symmetry& symmetry() const { return model_->parameters().symmetry; }
  /// Diagnostics of shape x at time t (lengths in the report unit); membrane from `ev`.
  StepRecord record(double t, const Eigen::Matrix3Xd& x, double alpha,
                    const mechanics::MembraneState& membrane, const StepStats& stats) const;

 private:
  struct Run;  // the open results file and the loop's state (simulation_run.cpp)
  void start(Run& run, const RunOptions& opt);
  /// One accepted step from `before` (= s on entry): the dynamics, then smoothing.
  StepStats step(RunState& s, const RunState& before, double dt_limit);
  /// The record of the new state and every check of it (throws NumericalError).
  StepRecord observe(const RunState& s, const StepStats& stats) const;
  /// Time series, frames and checkpoints of the accepted step.
  void output(Run& run, const StepRecord& r);
  /// Whether the question the scene asks is answered (until = "steady").
  bool answered(Run& run) const;
  /// On resume: the outcome of a run file that has already answered (RunOutcome::already_complete).
  std::optional<RunOutcome> answered_before(const RunOptions& opt) const;
  RunOutcome finish(Run& run);

  /// The dynamics alone: dx/dt = u(x) by RK4, the embedded pair or Runge-Kutta-Chebyshev.
  StepStats advance(RunState& s, double dt_limit);
  StepStats advance_chebyshev(RunState& s, double dt_limit, const VelocityFn& u, StepStats& stats,
                              const double& stage_alpha);
  /// The spectral radius of the Jacobian of u at s.x (f0 = u(s.x)), by the nonlinear power method.
  double spectral_radius(const RunState& s, const VelocityFn& u, const Eigen::Matrix3Xd& f0,
                         StepStats& stats);
  analysis::SteadyState analyse(const std::vector<StepRecord>& records) const;

  config::SceneConfig scene_;
  geometry::SurfaceMesh mesh_;
  geometry::SurfaceQuadrature quad_;
  geometry::ReferenceShape shape_;
  Eigen::Matrix3Xd x_ref_;
  std::unique_ptr<CapsuleModel> model_;
  stokes::Symmetry start_symmetry_;  // the mirror group of the start shape and the flow
  AreaConstraint constraint_;
  double area0_ = 0.0, volume0_ = 0.0;
  Eigen::Index marker_ = 0;  // node tracked for the tank-treading frequency
  /// The area control of every step, from [prestress] (fixed for the run): the dissertation's PID
  /// (its α changes between steps) or the exact constraint (α set at every evaluation).
  bool pid_ = false, constrained_ = false;
  /// Whether an accepted step's last stage is the next step's first ([time] fsal): not under the
  /// PID or smoothing, which change the state between steps.
  bool reuse_last_stage_ = false;
  /// The last stage of the previous step, for reuse as the first of the next (fsal).
  struct FirstStage {
    bool valid = false;
    Eigen::Matrix3Xd u;
  } first_stage_;
  /// rkc: the estimated spectral radius (with its safety factor), the step it was made at
  /// (-1: none; reset at checkpoints) and its power-method vector.
  double spectral_radius_ = 0.0;
  long radius_step_ = -1;
  Eigen::Matrix3Xd radius_vector_;
};

}  // namespace vekta::dynamics
