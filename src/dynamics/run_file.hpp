#pragma once
// The HDF5 layout of a run (documented in docs/results-format.md, "Run file").
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>

#include "config/scene_config.hpp"
#include "dynamics/simulation.hpp"
#include "io/h5file.hpp"

namespace vekta::dynamics {

/// Scene, resolved configuration, mesh, reference nodes (shape [3, N], solver unit) and units:
/// the part of the layout shared by static and dynamic runs.
/// With a symmetry (the BIE's reduction), the root attribute "symmetry" names it.
void write_run_header(io::H5File& h5, const config::SceneConfig& scene,
                      const geometry::SurfaceMesh& mesh, const units::LengthScales& scales,
                      const Eigen::Matrix3Xd& x_ref, const stokes::Symmetry* symmetry = nullptr);
/// One row of every /timeseries dataset.
void append_timeseries(io::H5File& h5, const StepRecord& r);
/// One shape frame: positions and per-node membrane fields.
void append_frame(io::H5File& h5, const Simulation& sim, double t, double alpha,
                  const Eigen::Matrix3Xd& x, const mechanics::MembraneState& m);
/// The state needed to continue the run, overwritten in place each time.
void write_checkpoint(io::H5File& h5, const RunState& s);
RunState read_checkpoint(const io::H5File& h5, int n_nodes);
/// The same, for a file whose mesh the caller does not hold: the node count is the checkpoint's.
/// Both throw InputError naming the file and dataset when a dataset has the wrong size.
RunState read_checkpoint(const io::H5File& h5);
/// The steady-state analysis in /steady (every field of analysis::kSteadyFields, periods,
/// converged, and the attribute regime), and back.
void write_steady(io::H5File& h5, const analysis::SteadyState& st);
analysis::SteadyState read_steady(const io::H5File& h5);
/// The same as a JSON object (the `steady` of the simulate summary).
nlohmann::json steady_json(const analysis::SteadyState& st);
/// Drop time-series rows and frames written after the checkpoint (used on resume).
void truncate_to_checkpoint(io::H5File& h5);

}  // namespace vekta::dynamics
