#pragma once
// What one time step leaves in the time series (lengths in the report unit, R0 or radius).
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace vekta::dynamics {

struct StepRecord {
  double t = 0, dt = 0;
  double L = 0, W = 0, S = 0, D = 0, D_xy = 0, phi_deg = 0;
  double area = 0, volume = 0;
  double area_error = 0, volume_error = 0;  // relative to the initial shape
  double tau_min = 0, tau_max = 0;          // principal tensions, units of G_s
  Eigen::Vector3d tau_min_at = Eigen::Vector3d::Zero(), tau_max_at = Eigen::Vector3d::Zero();
  double edge_curvature = 0;    // section curvature at the tip in z = 0
  double alpha = 0;             // prestress
  double gmres_iterations = 0;  // summed over the step's solves
  double evaluations = 0;       // velocity evaluations of the step, retries included
  /// The largest departure of the shape from the mirror symmetry of its start, |x_g(n) - g x_n|
  /// over nodes and reflections, in the report unit (0 when the solve imposes the symmetry).
  double asymmetry = 0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double marker_angle = 0;  // a material point's angle about the centroid in xz, from x to z
};

/// One /timeseries dataset: its name, the record's value, and whether the "initial" and "final"
/// summaries of `vekta simulate --json` carry it. The HDF5 writer and reader and the JSON are
/// all driven from kStepFields; the order is the file's.
struct StepField {
  const char* name;
  double& (*at)(StepRecord&);
  bool in_summary;
};
inline constexpr StepField kStepFields[] = {
    {"t", [](StepRecord& r) -> double& { return r.t; }, true},
    {"dt", [](StepRecord& r) -> double& { return r.dt; }, false},
    {"L", [](StepRecord& r) -> double& { return r.L; }, true},
    {"W", [](StepRecord& r) -> double& { return r.W; }, true},
    {"S", [](StepRecord& r) -> double& { return r.S; }, true},
    {"D", [](StepRecord& r) -> double& { return r.D; }, true},
    {"D_xy", [](StepRecord& r) -> double& { return r.D_xy; }, true},
    {"phi_deg", [](StepRecord& r) -> double& { return r.phi_deg; }, true},
    {"area", [](StepRecord& r) -> double& { return r.area; }, true},
    {"volume", [](StepRecord& r) -> double& { return r.volume; }, true},
    {"area_error", [](StepRecord& r) -> double& { return r.area_error; }, true},
    {"volume_error", [](StepRecord& r) -> double& { return r.volume_error; }, true},
    {"tau_min", [](StepRecord& r) -> double& { return r.tau_min; }, true},
    {"tau_max", [](StepRecord& r) -> double& { return r.tau_max; }, true},
    {"tau_min_x", [](StepRecord& r) -> double& { return r.tau_min_at.x(); }, false},
    {"tau_min_y", [](StepRecord& r) -> double& { return r.tau_min_at.y(); }, false},
    {"tau_min_z", [](StepRecord& r) -> double& { return r.tau_min_at.z(); }, false},
    {"tau_max_x", [](StepRecord& r) -> double& { return r.tau_max_at.x(); }, false},
    {"tau_max_y", [](StepRecord& r) -> double& { return r.tau_max_at.y(); }, false},
    {"tau_max_z", [](StepRecord& r) -> double& { return r.tau_max_at.z(); }, false},
    {"edge_curvature", [](StepRecord& r) -> double& { return r.edge_curvature; }, false},
    {"alpha", [](StepRecord& r) -> double& { return r.alpha; }, true},
    {"gmres_iterations", [](StepRecord& r) -> double& { return r.gmres_iterations; }, false},
    {"centroid_x", [](StepRecord& r) -> double& { return r.centroid.x(); }, false},
    {"centroid_y", [](StepRecord& r) -> double& { return r.centroid.y(); }, false},
    {"centroid_z", [](StepRecord& r) -> double& { return r.centroid.z(); }, false},
    {"marker_angle", [](StepRecord& r) -> double& { return r.marker_angle; }, false},
    {"evaluations", [](StepRecord& r) -> double& { return r.evaluations; }, false},
    {"asymmetry", [](StepRecord& r) -> double& { return r.asymmetry; }, false},
};

/// Names of the /timeseries datasets, in the order of kStepFields and `values()`.
const std::vector<std::string>& step_record_names();
/// The record's value of every field of kStepFields, in order.
std::vector<double> values(const StepRecord& r);
/// The record with the fields of kStepFields set from `v` (in order, one value per field).
StepRecord record_from_values(const std::vector<double>& v);
/// The fields of kStepFields with in_summary set, by name.
nlohmann::json summary_json(const StepRecord& r);

/// A collapsed time step: over the last kCollapseWindow steps the mean step is below
/// kCollapseRatio of the median step of the whole record (sampled, kCollapseSamples). An adaptive
/// run whose solver is in trouble (a GMRES near its limit, a shape the mesh no longer resolves) can
/// go on accepting ever smaller steps without failing any monitor, and crawl for hours.
inline constexpr int kCollapseWindow = 50;
inline constexpr double kCollapseRatio = 1e-2;
/// The median is taken over at most this many evenly spaced steps of the record.
inline constexpr size_t kCollapseSamples = 1024;

struct StepCollapse {
  double mean_dt, median_dt;
};
/// The collapse of the last steps of `records`, if they collapsed (needs 4 windows of steps).
std::optional<StepCollapse> step_collapse(const std::vector<StepRecord>& records);

}  // namespace vekta::dynamics
