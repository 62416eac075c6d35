#pragma once
// Running an instrument protocol: the sweep over shear stresses x G_s x geometry, each case an
// erythrocyte in shear run until its whole-period averages converge (docs/method.md §9).
#include <Eigen/Core>
#include <atomic>
#include <string>
#include <vector>

#include "analysis/oscillation.hpp"
#include "config/scene_config.hpp"
#include "core/names.hpp"
#include "instrument/protocol_config.hpp"
#include "instrument/rheoscope.hpp"

namespace vekta::instrument {

namespace mpi {
class Session;
}

struct ProtocolRunOptions {
  std::string output_path = "curve.h5";
  int threads = 0;  // cases run in parallel (ramps in parallel); 0: OpenMP default
  bool quiet = false;
  bool case_progress = false;  // set by run_protocol: the running case's own progress line
  double t_max = 200.0;        // upper bound on each case's time, in units of 1/G
  bool ramp = true;            // each stress starts from the previous stress's final shape
  /// Curve files whose converged cases a case with no ramp predecessor may start from (the
  /// nearest Ca of the same geometry, viscosity ratio and mesh); the run's own reused cases are
  /// always candidates.
  std::vector<std::string> seeds;
  const std::atomic<bool>* interrupted = nullptr;
  /// Lines appended to every case's scene under `[numerics]` (e.g. a failure limit): for tests
  /// and expert runs; recorded in each case file's scene text. Not hinge_penalty, which the
  /// scene already sets when it is not the default (`[accuracy] hinge_penalty`).
  std::string case_numerics;
  /// Under mpirun (more than one rank): the ranks take the chains, each on its `threads`, and
  /// every rank returns every case's result; only rank 0 writes the curve table.
  const mpi::Session* mpi = nullptr;
};

/// The mesh a case starts at, chosen from the protocol's D_xy tolerance and whether its cell is
/// drawn. A case that fails by a numerical failure (element collapse, GMRES, drift, NaN) is
/// restarted on N_B + 2 from its shape shortly before the failure, interpolated, up to
/// `[accuracy] max_points`; each case records its mesh and why.
struct Resolution {
  int elements, points;
};
Resolution resolution_for(double D_xy_abs_tol, bool images);

/// The hinge penalty of a case whose cell is drawn ([output] images), in G_s l:
/// k = max(kImageHingePenaltyMin, kImageHingePenaltyPerCa Ca), at most config::kMaxHingePenalty
/// (Ca > 333). The kinks at element edges, which pictures show as notches, fall with k at every
/// Ca measured and grow with Ca at fixed k (on (10,6) under k = 4: 0.65 deg at Ca 1.5, 3.8 at
/// Ca 25), as the membrane tension that folds the edges does; and the penalty's stiffness
/// against the membrane's grows like k/Ca, so a fixed k large enough at Ca 25 costs most at
/// small Ca (k = 8 at Ca 0.6: 7.8 times the evaluations, against 3.5 at k = 1.5). So k follows
/// Ca above a floor. Under it the largest kink over the steady period on (10,6) is 1.2-2.7 deg at
/// Ca 0.35-34.8 (18-41 under the default), and D_xy mean moves by <= 2.5e-4 at Ca 1.5-34.8 (5-6e-4
/// at Ca 0.35 and 0.6; at 0.6 towards the finer mesh's value), at 1.8-3.5 times the
/// evaluations. Calibration: docs/validation.md, "Edge kinks and the images' hinge penalty".
inline constexpr double kImageHingePenaltyMin = 1.5;
inline constexpr double kImageHingePenaltyPerCa = 0.3;
/// The hinge penalty k of the case at `capillary_number` of protocol p: `[accuracy]
/// hinge_penalty` if set, else the images' with `[output] images`, else the erythrocyte default
/// (config::kErythrocyteHingePenalty).
double case_hinge_penalty(const ProtocolConfig& p, double capillary_number);

/// How a case is stepped: its scheme and local error tolerance.
struct CaseStepping {
  config::TimeScheme scheme;
  double tolerance;
};
/// The stepping of a case of `geometry` at `capillary_number` on mesh `r` under the protocol's
/// `[accuracy] time_scheme`. Under "auto": the explicit 3(2) pair at 1e-5 for the normal cell on
/// N_B <= 5 at Ca >= 0.6 and on N_B = 6 at Ca >= 1, where its stability-bound step is large
/// enough, and Runge-Kutta-Chebyshev at 1e-4 on finer meshes, at smaller Ca and for the swollen
/// cell, where RKC needs fewer evaluations (docs/performance.md, "Time stepping"); RKC too under a
/// hinge penalty above the erythrocyte default (its stiffness holds the explicit pair's step).
CaseStepping stepping_for(CaseTimeScheme choice, Resolution r, double capillary_number,
                          CellGeometry geometry, double hinge_penalty);

/// Where a case of a sweep stands: not run (yet), run to its end (complete), taken from an
/// earlier invocation's finished case file (reused), stopped by a numerical failure, or
/// interrupted (resumable).
enum class CaseStatus { pending, complete, reused, failed, interrupted };
inline constexpr auto kCaseStatusNames =
    names::table<CaseStatus>({{CaseStatus::pending, "pending"},
                              {CaseStatus::complete, "complete"},
                              {CaseStatus::reused, "reused"},
                              {CaseStatus::failed, "failed"},
                              {CaseStatus::interrupted, "interrupted"}});
inline std::string to_string(CaseStatus s) {
  return std::string(names::name_of(kCaseStatusNames, s));
}
/// Whether the case has its answer: complete or reused.
inline bool has_result(CaseStatus s) {
  return s == CaseStatus::complete || s == CaseStatus::reused;
}

struct CaseResult {
  Case c;
  Resolution resolution{10, 12};
  CaseStatus status = CaseStatus::pending;
  std::string failure;
  analysis::SteadyState steady;
  double EI_diffraction = 0.0;     // EI of the incoherent sum of the frames' diffraction patterns
  std::vector<double> frame_D_xy;  // silhouette-ellipse D_xy of the frames of the last period
  double wall_seconds = 0.0;
  std::string run_file;      // the case's own results file
  std::string start;         // where the case started: rest, the ramp, or a seeded case
  std::string mesh_reason;   // why the case ran on its mesh: the resolution rule, or a refinement
  Eigen::Matrix3Xd final_x;  // last shape and prestress: where the next ramp step starts
  double final_alpha = 0.0;
};

/// The rheoscope's reading at one stress: the D_xy distribution of the sampled population.
struct RheoscopeReading {
  double shear_stress_Pa = 0.0;
  RheoscopeDistribution distribution;
  bool converged =
      false;  // every stratum reached its periodic state (a --t-max cap may stop one short)
};

/// The readings of a rheoscope protocol at each stress whose cases all finished: the cases of
/// the stress are the strata (geometry x G_s node), sampled with the [rheoscope] cells,
/// swollen_fraction and seed (seed + stress index, so each stress draws its own cells).
std::vector<RheoscopeReading> rheoscope_readings(const ProtocolConfig& protocol,
                                                 const std::vector<CaseResult>& results);

/// The chains of a sweep: each (geometry, G_s) ramp, in ascending stress, cut into `chains`
/// contiguous pieces of nearly equal length (fewer when the ramp is shorter); case indices.
std::vector<std::vector<size_t>> chain_layout(const std::vector<Case>& cases, int chains);

/// The `[sweep] chains` a run on `ranks` ranks uses: the protocol's, or, when that gives fewer
/// chains than ranks, the fewest that give every rank one (or every case its own chain).
int chains_for_ranks(const ProtocolConfig& protocol, const std::vector<Case>& cases, int ranks);

/// Runs (or, from an earlier partial run of the same file, reuses) every case of `protocol`,
/// and writes the curve table to opt.output_path. Cases whose run file is complete are not
/// redone; interrupted ones resume from their checkpoint. With opt.mpi, every rank calls it.
std::vector<CaseResult> run_protocol(const ProtocolConfig& protocol, const ProtocolRunOptions& opt);

}  // namespace vekta::instrument
