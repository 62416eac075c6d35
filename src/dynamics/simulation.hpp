#pragma once
// One cell in one flow, advanced in time: the driver of `vekta simulate`.
#include <Eigen/Core>
#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "analysis/oscillation.hpp"
#include "analysis/shape_diagnostics.hpp"
#include "config/scene_config.hpp"
#include "dynamics/capsule_model.hpp"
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
};

struct RunOutcome {
  Eigen::Matrix3Xd final_x;      // the last good shape
  double final_alpha = 0.0;      // and its prestress
  std::string status;       // "complete", "failed" or "interrupted"
  std::string failure;      // what failed and when (status "failed")
  StepRecord initial, final;
  analysis::SteadyState steady;  // whole-period analysis of the run (shear flow)
  long steps = 0;
  double wall_seconds = 0.0;
};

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
  /// Diagnostics of shape x at time t (lengths in the report unit); membrane from `ev`.
  StepRecord record(double t, double dt, const Eigen::Matrix3Xd& x, double alpha,
                    const mechanics::MembraneState& membrane, double gmres) const;

 private:
  void advance(RunState& s, double dt_limit, double* gmres);
  void check_state(const RunState& s, const StepRecord& r) const;
  analysis::SteadyState analyse(const std::vector<StepRecord>& records) const;

  config::SceneConfig scene_;
  geometry::SurfaceMesh mesh_;
  geometry::SurfaceQuadrature quad_;
  geometry::ReferenceShape shape_;
  Eigen::Matrix3Xd x_ref_;
  std::unique_ptr<CapsuleModel> model_;
  double area0_ = 0.0, volume0_ = 0.0;
  Eigen::Index marker_ = 0;  // node tracked for the tank-treading frequency
};

}  // namespace vekta::dynamics
