#include "instrument/protocol_run.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "config/scene_config.hpp"
#include "core/errors.hpp"
#include "dynamics/run_file.hpp"
#include "dynamics/simulation.hpp"
#include "geometry/refine.hpp"
#include "geometry/surface_mesh.hpp"
#include "instrument/curve_table.hpp"
#include "instrument/diffraction.hpp"
#include "instrument/mpi_context.hpp"
#include "instrument/rheoscope.hpp"
#include "instrument/silhouette.hpp"
#include "io/h5file.hpp"

namespace vekta::instrument {
namespace fs = std::filesystem;
namespace {

/// Local error per step of a case's scheme. Runge-Kutta-Chebyshev at 1e-4 and the
/// Bogacki-Shampine pair at 1e-5 give the same steady D_xy mean and range, to 1e-7 at Ca 1.5 on
/// (10,8) and to 2e-5 at Ca 1.5, 3.48 and 11 on (10,6) (docs/performance.md, "Time stepping").
constexpr double kRkcTolerance = 1e-4, kPairTolerance = 1e-5;

/// Where "auto" steps a case with the 3(2) pair: the normal cell, on N_B <= 5 from Ca 0.6 and on
/// N_B = 6 from Ca 1. Its step is held by the stability guard dt <= 0.5 Ca dx_min, so it loses at
/// small Ca and on fine meshes. Velocity evaluations, pair over RKC, lambda = 0.1, to the steady
/// state (docs/performance.md, "Time stepping"): normal cell on (10,5) 0.77 at Ca 0.6 and 0.64
/// at 1.1; on (10,6) 1.34 at Ca 0.35, 1.07 at 0.6, 0.80 at 1.1, 0.79 at 1.5, 0.75 at 3.48, 0.74
/// at 11 and 0.68 at 34.8; on (10,8) 2.05 at 0.6, 1.49 at 1.1, 1.30 at 1.5, 0.90 at 3.48 and
/// 0.86 at 11 (but CPU 0.94 and 1.02: each of the pair's evaluations needs more GMRES
/// iterations); the swollen cell on (10,6) 1.21 at Ca 1.1 and 1.10 at 3.48. N_B = 4 is not
/// measured and follows N_B = 5.
constexpr int kPairMaxPoints = 6;
constexpr double kPairMinCa = 1.0;        // on N_B = kPairMaxPoints
constexpr double kPairMinCaCoarse = 0.6;  // on N_B < kPairMaxPoints

/// The coarsest mesh of a case with images (resolution_for): N_B on N_E = 10.
constexpr int kImageMinPoints = 6;

/// Shape frames every this much time (units of 1/G): about 35 per period at Ca 1.5-3.5 serve
/// the diffraction EI and the case images. The rheoscope's distribution is its frames' own
/// silhouettes, sampled at random phases; it takes 5 times as many, so that a histogram of bins
/// 0.01 does not show the frame spacing (docs/validation.md, "Rheoscope populations").
constexpr double kFrameInterval = 0.25, kRheoscopeFrameInterval = 0.05;

/// A TOML float: `v` at full precision with a decimal point (1 -> "1.0").
std::string toml_float(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  std::string text = os.str();
  if (text.find_first_of(".en") == std::string::npos) text += ".0";
  return text;
}

/// The scene of one case: an Evans-Fung cell, Skalak with [model] C (1: the dissertation's),
/// tilted 20° in shear (§6.3), adaptive prestress of [model] prestress_form (its [prestress]
/// table is written only for the non-default "tension"), stepped as stepping_for() says (or as
/// `recorded`, a resumed case's own stepping) until its shape repeats over a period to half the
/// tolerance.
std::string case_scene(const Case& c, const ProtocolConfig& p, Resolution r, double t_max,
                       const std::string& numerics,
                       std::optional<CaseStepping> recorded = std::nullopt) {
  const double hinge = case_hinge_penalty(p, c.capillary_number);
  const CaseStepping st = recorded.value_or(
      stepping_for(p.accuracy.time_scheme, r, c.capillary_number, c.geometry, hinge));
  std::ostringstream os;
  os.precision(17);
  os << "# protocol " << p.name << ", case " << c.index << ": " << c.shear_stress_Pa
     << " Pa, G_s = " << c.G_s_uN_per_m << " uN/m\n"
     << "[cell]\nshape = \"" << geometry::to_string(shape_kind(c.geometry))
     << "\"\nlaw = \"skalak\"\nC = " << toml_float(p.model.C)
     << "\ntilt_deg = 20.0\nlength_unit = \"" << units::to_string(p.model.length_unit) << "\"\n"
     << "[flow]\ntype = \"shear\"\ncapillary_number = " << c.capillary_number
     << "\nviscosity_ratio = " << c.viscosity_ratio << "\n"
     << "[mesh]\nelements = " << r.elements << "\npoints = " << r.points << "\n"
     << "[time]\nt_end = " << t_max << "\nscheme = \"" << config::to_string(st.scheme)
     << "\"\ntolerance = " << st.tolerance << "\n"
     << "until = \"steady\"\nsteady_tolerance = " << 0.5 * p.accuracy.D_xy_abs_tol << "\n"
     << "[output]\nframe_interval = "
     << (p.instrument == InstrumentKind::rheoscope ? kRheoscopeFrameInterval : kFrameInterval)
     << "\ncheckpoint_interval = 2.0\n";
  if (p.model.prestress_form != mechanics::PrestressForm::stretch)
    os << "[prestress]\nform = \""
       << names::name_of(config::kPrestressFormNames, p.model.prestress_form) << "\"\n";
  // [numerics]: the hinge penalty where it is not the scene's erythrocyte default, and the
  // caller's lines.
  std::string table;
  if (hinge != config::kErythrocyteHingePenalty)
    table += "hinge_penalty = " + toml_float(hinge) + "\n";
  if (!numerics.empty()) table += numerics + (numerics.back() == '\n' ? "" : "\n");
  if (!table.empty()) os << "[numerics]\n" << table;
  return os.str();
}

/// The scene text's record of where a case started (the file's "start" attribute is written
/// when the case ends): `# start: ramp from case 3`.
constexpr const char* kStartComment = "# start: ";

/// The scene text's record of why a case runs on another mesh than the protocol's (the rule's, or
/// `[accuracy] points`; configured_mesh): refined, or continuing a refined ramp: `# mesh: (10,8):
/// (10,6) failed at ...`. Cases on the protocol's mesh do not carry it (their mesh follows from
/// the protocol).
constexpr const char* kMeshComment = "# mesh: ";

/// The text after the last line of `text` that starts with `comment`, or nullopt.
std::optional<std::string> recorded(const std::string& text, const char* comment) {
  const size_t at = text.rfind(std::string("\n") + comment);
  if (at == std::string::npos) return std::nullopt;
  const size_t from = at + 1 + std::string(comment).size();
  return text.substr(from, text.find('\n', from) - from);
}

/// Where the case of scene text `text` started, as recorded in it ("rest" if it is not).
std::string recorded_start(const std::string& text) {
  return recorded(text, kStartComment).value_or("rest");
}

/// How much N_B grows per refinement.
constexpr int kRefineStep = 2;

/// A refined case restarts from the last frame at least this long (units of 1/G) before the
/// step that failed: the monitors fire once the state is already broken (an element nearly
/// collapsed, a GMRES stall), and the shape a little earlier is still one the coarse mesh held.
constexpr double kRefineBacktrack = 1.0;

/// The estimated error of the resolution rule's finest mesh, |D_xy_mean - limit| (resolution_for):
/// a tolerance below it gets that mesh without a measurement that it suffices.
constexpr double kFinestEstimatedError = 3.3e-4;

std::string mesh_text(Resolution r) {
  return "(" + std::to_string(r.elements) + "," + std::to_string(r.points) + ")";
}

/// The mesh a case starts on unless refined: `[accuracy] points` on N_E = 10 when given, else the
/// resolution rule's for the protocol's tolerance and images.
Resolution configured_mesh(const ProtocolConfig& p) {
  if (p.accuracy.points > 0) return {10, p.accuracy.points};
  return resolution_for(p.accuracy.D_xy_abs_tol, p.output.images);
}

/// Why a case that was not refined runs on the protocol's mesh (configured_mesh).
std::string rule_reason(const ProtocolConfig& p, Resolution r) {
  std::ostringstream os;
  if (p.accuracy.points > 0) {
    os << mesh_text(r) << ": set by [accuracy] points (the resolution rule for D_xy within "
       << p.accuracy.D_xy_abs_tol << " gives "
       << mesh_text(resolution_for(p.accuracy.D_xy_abs_tol, p.output.images)) << ")";
    return os.str();
  }
  os << mesh_text(r) << ": the resolution rule for D_xy within " << p.accuracy.D_xy_abs_tol;
  if (p.output.images && r.points == kImageMinPoints &&
      resolution_for(p.accuracy.D_xy_abs_tol, false).points < kImageMinPoints)
    os << ", raised to " << mesh_text(r) << " for the case images";
  if (p.accuracy.D_xy_abs_tol < kFinestEstimatedError)
    os << " (below the finest mesh's estimated error, " << kFinestEstimatedError << " on "
       << mesh_text(resolution_for(0.0, false)) << ": not established)";
  return os.str();
}

/// The mesh and reason of case file `path` if an earlier invocation ran it on another mesh than
/// the protocol's.
std::optional<std::pair<Resolution, std::string>> refined_mesh(const std::string& path) {
  if (!fs::exists(path)) return std::nullopt;
  const io::H5File h5(path, io::H5File::Mode::read_only);
  if (!h5.exists("/scene/text")) return std::nullopt;
  const std::string text = h5.read_string("/scene/text");
  const std::optional<std::string> reason = recorded(text, kMeshComment);
  if (!reason) return std::nullopt;
  const config::SceneConfig was = config::parse_scene(text, path + ":/scene/text");
  return std::make_pair(Resolution{was.mesh.elements, was.mesh.points}, *reason);
}

/// The mesh a case (its file `file`) runs on, and why: a refined case keeps its refined mesh on
/// a re-run; a new case that follows a refined one on its ramp starts on that mesh (from its
/// final shape).
std::pair<Resolution, std::string> case_mesh(const ProtocolConfig& p, const std::string& file,
                                             const CaseResult* previous) {
  if (auto m = refined_mesh(file)) return *m;
  Resolution r = configured_mesh(p);
  if (!fs::exists(file) && previous && has_result(previous->status) &&
      previous->resolution.points > r.points && previous->final_x.cols() > 0)
    return {previous->resolution, mesh_text(previous->resolution) +
                                      ": continues the ramp from case " +
                                      std::to_string(previous->c.index) + ", which ran on it (" +
                                      previous->mesh_reason + ")"};
  return {r, rule_reason(p, r)};
}

/// The state a refined run restarts from: a frame of the failed run, with its time and the
/// failure's.
struct RestartFrame {
  Eigen::Matrix3Xd x;
  double alpha = 0.0, t = 0.0, t_failed = 0.0;
  size_t frame = 0;  // 0: the run's start (it failed within kRefineBacktrack of it)
};

RestartFrame restart_frame(const std::string& failed_file, int n_nodes) {
  const io::H5File h5(failed_file, io::H5File::Mode::read_only);
  const std::vector<double> t = h5.read_doubles("/frames/t"), x = h5.read_doubles("/frames/x");
  const std::vector<double> alpha = h5.read_doubles("/frames/alpha");
  const std::vector<double> ts = h5.read_doubles("/timeseries/t");
  RestartFrame f;
  f.t_failed = ts.empty() ? 0.0 : ts.back();
  size_t k = 0;  // the first frame (the case's start) when it failed within the backtrack
  for (size_t j = 0; j < t.size(); ++j)
    if (t[j] <= f.t_failed - kRefineBacktrack) k = j;
  const size_t per_frame = 3 * static_cast<size_t>(n_nodes);
  f.x = Eigen::Map<const Eigen::Matrix3Xd>(x.data() + k * per_frame, 3, n_nodes);
  f.alpha = alpha[k];
  f.t = t[k];
  f.frame = k;
  return f;
}

/// Where a failed attempt's file is kept when its case is refined: case_003.h5 on (10,6) is
/// kept as case_003.mesh_10x6.failed.h5.
std::string failed_attempt_file(const std::string& file, Resolution r) {
  const fs::path p(file);
  return (p.parent_path() / (p.stem().string() + ".mesh_" + std::to_string(r.elements) + "x" +
                             std::to_string(r.points) + ".failed.h5"))
      .string();
}

/// `v` with the stream's default 6 significant digits, for messages (0.05, not toml_float's
/// 0.050000000000000003).
std::string short_number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string case_file(const std::string& output, int index) {
  char name[32];
  std::snprintf(name, sizeof name, "case_%03d.h5", index);
  return (fs::path(output + ".cases") / name).string();
}

/// Whether two case scenes have the same cell model and mesh (Ca aside): what a seed must share
/// with a case to start it, and a case file with its case to be reused (finished() checks the Ca
/// and the hinge penalty too).
bool same_model(const config::SceneConfig& a, const config::SceneConfig& b) {
  return a.cell.shape == b.cell.shape && a.cell.C == b.cell.C &&
         a.cell.bending_modulus == b.cell.bending_modulus && a.prestress.form == b.prestress.form &&
         a.flow.viscosity_ratio == b.flow.viscosity_ratio && a.mesh.elements == b.mesh.elements &&
         a.mesh.points == b.mesh.points;
}

/// A case file that finished ("complete") and holds its steady-state analysis. A file of the
/// same name from another protocol (another Ca, model or mesh: same_model; or hinge penalty) is
/// an input error: reusing it would put a wrong case into the curve.
bool finished(const std::string& path, const config::SceneConfig& expected,
              analysis::SteadyState* st) {
  if (!fs::exists(path)) return false;
  const io::H5File h5(path, io::H5File::Mode::read_only);
  if (h5.exists("/scene/text")) {
    const config::SceneConfig was =
        config::parse_scene(h5.read_string("/scene/text"), path + ":/scene/text");
    // The hinge penalty changes the case's answer (by up to 6e-4 in D_xy at the images' k) and
    // not the shape's kind, so it is checked here and not in same_model: a seed made under
    // another penalty is a fine start.
    if (!same_model(was, expected) || was.flow.capillary_number != expected.flow.capillary_number ||
        was.numerics.hinge_penalty != expected.numerics.hinge_penalty) {
      const auto describe = [](const config::SceneConfig& sc) {
        return "Ca " + std::to_string(sc.flow.capillary_number) + ", mesh (" +
               std::to_string(sc.mesh.elements) + "," + std::to_string(sc.mesh.points) + "), C " +
               toml_float(sc.cell.C) + ", prestress form \"" +
               std::string(names::name_of(config::kPrestressFormNames, sc.prestress.form)) +
               "\", hinge penalty " + short_number(sc.numerics.hinge_penalty);
      };
      throw InputError(path, "/scene/text", describe(was),
                       "this case file belongs to another protocol (expected " +
                           describe(expected) +
                           "; a case's mesh and hinge penalty follow [accuracy] and [output] "
                           "images): remove it or choose another output");
    }
  }
  if (!h5.exists("/steady/D_xy_mean") || h5.attribute("/", "status") != "complete") return false;
  *st = dynamics::read_steady(h5);
  if (st->converged) return true;
  // Complete without a steady state: finished only if it reached this run's time cap (a larger
  // --t-max continues it).
  const std::vector<double> t = h5.read_doubles("/timeseries/t");
  const double t_end = expected.time.t_end;
  return !t.empty() && t_end - t.back() <= 1e-12 * std::max(1.0, t_end);
}

/// The silhouettes of the frames that sample the last whole period (frames are equally spaced
/// in time), or of the last frame when the run found no period: 256² pixels of 0.1 µm.
std::vector<optics::Mask> period_masks(const std::string& run_file,
                                       const analysis::SteadyState& st) {
  const io::H5File h5(run_file, io::H5File::Mode::read_only);
  const auto ne = static_cast<int>(h5.read_doubles("/mesh/n_elements")[0]);
  const auto nb = static_cast<int>(h5.read_doubles("/mesh/n_b")[0]);
  const double unit_um = h5.read_doubles("/units/solver_unit_um")[0];
  const geometry::SurfaceMesh mesh(geometry::Topology::with_elements(ne), nb);
  const std::vector<double> t = h5.read_doubles("/frames/t");
  const std::vector<double> x = h5.read_doubles("/frames/x");
  const size_t per_frame = static_cast<size_t>(3 * mesh.n_nodes());
  auto mask_of = [&](size_t f) {
    const Eigen::Matrix3Xd xf =
        unit_um * Eigen::Map<const Eigen::Matrix3Xd>(x.data() + f * per_frame, 3, mesh.n_nodes());
    return silhouette_mask(xy_silhouette(mesh, xf), 256, 0.1);
  };
  std::vector<optics::Mask> masks;
  for (size_t f = 0; f < t.size(); ++f)
    if (st.period > 0 && t[f] >= st.t_start && t[f] < st.t_start + st.period)
      masks.push_back(mask_of(f));
  if (masks.empty() && !t.empty()) masks.push_back(mask_of(t.size() - 1));
  return masks;
}

/// The instruments' readings of a finished case: the ektacytometer's EI (the incoherent sum of
/// the period frames' diffraction patterns, half-peak contour) and, per frame, the D_xy of the
/// silhouette's ellipse that a rheoscope would see.
void read_instruments(CaseResult& r) {
  const std::vector<optics::Mask> masks = period_masks(r.run_file, r.steady);
  r.EI_diffraction = diffraction_ei(masks);
  r.frame_D_xy.clear();
  for (const optics::Mask& m : masks) r.frame_D_xy.push_back(silhouette_deformation(m));
}

/// A converged case a run may start from: its shape and prestress, with what identifies it.
struct Seed {
  config::SceneConfig scene;  // its case's scene: model, mesh and Ca
  Eigen::Matrix3Xd x;
  double alpha;
  std::string label;  // file and Ca, for the case's record of where it started
};

/// The converged cases of run files `paths` (missing or unfinished ones are skipped).
std::vector<Seed> read_seeds(const std::vector<std::string>& paths) {
  std::vector<Seed> seeds;
  for (const std::string& path : paths) {
    if (!fs::exists(path)) continue;
    const io::H5File h5(path, io::H5File::Mode::read_only);
    if (!h5.exists("/steady/converged") || h5.attribute("/", "status") != "complete") continue;
    if (!dynamics::read_steady(h5).converged) continue;
    const config::SceneConfig sc =
        config::parse_scene(h5.read_string("/scene/text"), path + ":/scene/text");
    const dynamics::RunState last = dynamics::read_checkpoint(h5);
    char label[64];
    std::snprintf(label, sizeof label, " (Ca %.4g)", sc.flow.capillary_number);
    seeds.push_back({sc, last.x, last.prestress.alpha, path + label});
  }
  return seeds;
}

/// The case files of the curve files `curves` and of this run's finished cases.
std::vector<std::string> seed_files(const std::vector<std::string>& curves) {
  std::vector<std::string> files;
  for (const std::string& curve : curves) {
    const fs::path dir(curve + ".cases");
    if (!fs::is_directory(dir))
      throw InputError(curve, "--seed", curve, "no case directory " + dir.string());
    std::vector<std::string> found;
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".h5" && e.path().filename().string().rfind("case_", 0) == 0)
        found.push_back(e.path().string());
    std::sort(found.begin(), found.end());  // a fixed order: the same seed for the same files
    files.insert(files.end(), found.begin(), found.end());
  }
  return files;
}

/// The seed nearest in log Ca to the case, of the same geometry, membrane model, viscosity ratio
/// and mesh.
const Seed* nearest_seed(const std::vector<Seed>& seeds, const config::SceneConfig& scene) {
  const Seed* best = nullptr;
  double distance = 0.0;
  for (const Seed& s : seeds) {
    if (!same_model(s.scene, scene)) continue;
    const double d =
        std::abs(std::log(s.scene.flow.capillary_number / scene.flow.capillary_number));
    if (!best || d < distance) {
      best = &s;
      distance = d;
    }
  }
  return best;
}

/// Where a refined attempt starts: the failed attempt's frame, moved to the finer mesh by its
/// displacement from the rest shape (geometry::interpolate_displacement_to_mesh).
struct RefinedStart {
  Eigen::Matrix3Xd x;
  double alpha;
  std::string label;
};

/// The stepping in the scene of case file `path`, if an earlier invocation began it: a resumed
/// case goes on as it began, whatever the protocol's time_scheme is now.
std::optional<CaseStepping> recorded_stepping(const std::string& path) {
  if (!fs::exists(path)) return std::nullopt;
  const io::H5File h5(path, io::H5File::Mode::read_only);
  if (!h5.exists("/scene/text")) return std::nullopt;
  const config::SceneConfig was =
      config::parse_scene(h5.read_string("/scene/text"), path + ":/scene/text");
  return CaseStepping{was.time.scheme, was.time.tolerance};
}

/// One run of case `c` on mesh `res` (reused, resumed, or new from `refined`, the ramp, a seed
/// or rest), recorded in its case file with where it started and why it has its mesh.
/// `wall_earlier`: the wall time of the case's failed attempts, counted towards its own.
CaseResult run_attempt(const Case& c, const ProtocolConfig& p, const ProtocolRunOptions& opt,
                       Resolution res, const std::string& mesh_reason, const RefinedStart* refined,
                       double wall_earlier, const CaseResult* previous,
                       const std::vector<Seed>& seeds, std::function<int()> threads) {
  CaseResult r;
  r.c = c;
  r.resolution = res;
  r.mesh_reason = mesh_reason;
  r.run_file = case_file(opt.output_path, c.index);
  const std::string text =
      case_scene(c, p, r.resolution, opt.t_max, opt.case_numerics, recorded_stepping(r.run_file));
  const config::SceneConfig scene = config::parse_scene(text, r.run_file + ":/scene/text");
  if (finished(r.run_file, scene, &r.steady)) {
    r.status = CaseStatus::reused;
    read_instruments(r);
    const io::H5File h5(r.run_file, io::H5File::Mode::read_only);
    const dynamics::RunState last = dynamics::read_checkpoint(h5);
    r.final_x = last.x;
    r.final_alpha = last.prestress.alpha;
    if (h5.has_attribute("/", "wall_seconds"))
      r.wall_seconds = std::stod(h5.attribute("/", "wall_seconds"));
    if (h5.has_attribute("/", "start")) r.start = h5.attribute("/", "start");
    return r;
  }
  const auto t0 = std::chrono::steady_clock::now();
  dynamics::RunOptions ro;
  ro.output_path = r.run_file;
  ro.quiet = !opt.case_progress;
  ro.interrupted = opt.interrupted;
  ro.threads = std::move(threads);
  ro.resume = fs::exists(r.run_file);
  double wall_before = wall_earlier;
  std::string case_text = text;
  if (ro.resume) {
    const io::H5File h5(r.run_file, io::H5File::Mode::read_only);
    if (h5.has_attribute("/", "wall_seconds"))
      wall_before += std::stod(h5.attribute("/", "wall_seconds"));
    r.start = h5.has_attribute("/", "start") ? h5.attribute("/", "start")
                                             : recorded_start(h5.read_string("/scene/text"));
  } else {
    const Eigen::Index nodes =
        geometry::SurfaceMesh(geometry::Topology::with_elements(scene.mesh.elements),
                              scene.mesh.points)
            .n_nodes();
    if (refined) {
      ro.initial_x = &refined->x;
      ro.initial_alpha = refined->alpha;
      r.start = refined->label;
    } else if (previous && previous->final_x.cols() == nodes) {
      ro.initial_x = &previous->final_x;
      ro.initial_alpha = previous->final_alpha;
      r.start = "ramp from case " + std::to_string(previous->c.index);
    } else if (const Seed* seed = nearest_seed(seeds, scene); seed && seed->x.cols() == nodes) {
      ro.initial_x = &seed->x;
      ro.initial_alpha = seed->alpha;
      r.start = "seed " + seed->label;
    } else {
      r.start = "rest";
    }
    // In the file from its first checkpoint on: a case killed before it ends resumes knowing it.
    case_text += kStartComment + r.start + "\n";
    if (res.points != configured_mesh(p).points) case_text += kMeshComment + mesh_reason + "\n";
  }
  dynamics::Simulation sim(config::parse_scene(case_text, r.run_file + ":/scene/text"));
  const dynamics::RunOutcome out = sim.run(ro);
  r.status = out.status == dynamics::RunStatus::complete ? CaseStatus::complete
             : out.status == dynamics::RunStatus::failed ? CaseStatus::failed
                                                         : CaseStatus::interrupted;
  r.failure = out.failure;
  r.steady = out.steady;
  if (out.status == dynamics::RunStatus::complete) {
    read_instruments(r);
    r.final_x = out.final_x;
    r.final_alpha = out.final_alpha;
  }
  r.wall_seconds =
      wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  io::H5File h5(r.run_file, io::H5File::Mode::read_write);
  char wall[32];
  std::snprintf(wall, sizeof wall, "%.17g", r.wall_seconds);  // read back exactly by std::stod
  h5.set_attribute("/", "wall_seconds", wall);
  h5.set_attribute("/", "start", r.start);
  h5.set_attribute("/", "mesh_reason", r.mesh_reason);
  return r;
}

/// Case `c` on the mesh case_mesh() gives it; while it fails by a numerical failure and a finer
/// N_B is allowed, again on N_B + 2 from its frame kRefineBacktrack before the failure. Each
/// failed attempt's file is kept beside the case's (failed_attempt_file), and its wall time
/// counts towards the case's.
CaseResult run_case(const Case& c, const ProtocolConfig& p, const ProtocolRunOptions& opt,
                    const CaseResult* previous, const std::vector<Seed>& seeds,
                    std::function<int()> threads) {
  const std::string file = case_file(opt.output_path, c.index);
  auto [res, reason] = case_mesh(p, file, previous);
  CaseResult r = run_attempt(c, p, opt, res, reason, nullptr, 0.0, previous, seeds, threads);
  while (r.status == CaseStatus::failed && res.points + kRefineStep <= p.accuracy.max_points) {
    const geometry::SurfaceMesh coarse(geometry::Topology::with_elements(res.elements), res.points);
    const RestartFrame f = restart_frame(r.run_file, coarse.n_nodes());
    const std::string kept = failed_attempt_file(file, res);
    fs::rename(file, kept);
    const Resolution finer{res.elements, res.points + kRefineStep};
    // Failed within kRefineBacktrack of its start: the finer mesh starts where the case did (its
    // own rest shape, or the ramp or seed where they are on that mesh), not from the coarse
    // interpolant of that start, whose area and shape carry the coarse mesh's error.
    std::optional<RefinedStart> start;
    char restart[64] = "restarted from its start";
    if (f.frame > 0) {
      const geometry::SurfaceMesh fine(geometry::Topology::with_elements(finer.elements),
                                       finer.points);
      // By the displacement, not the shape: the shape would carry the coarse mesh's interpolant
      // of the rest shape, a strain against the finer rest shape that the coarse run never had.
      const config::CellConfig cell =
          config::parse_scene(case_scene(c, p, finer, opt.t_max, opt.case_numerics),
                              file + ":/scene/text")
              .cell;
      char at[64];
      std::snprintf(at, sizeof at, "refined from %s at t = %.4g", mesh_text(res).c_str(), f.t);
      start =
          RefinedStart{geometry::interpolate_displacement_to_mesh(
                           coarse, f.x, dynamics::rest_positions(cell, coarse), fine,
                           dynamics::rest_positions(cell, fine)),
                       f.alpha,
                       std::string(at) + " (that attempt, " + fs::path(kept).filename().string() +
                           ", started from " + r.start + ")"};
      std::snprintf(restart, sizeof restart, "restarted from its shape at t = %.4g", f.t);
    }
    char at[160];
    std::snprintf(at, sizeof at, "%s: %s failed at t = %.4g, %s: ", mesh_text(finer).c_str(),
                  mesh_text(res).c_str(), f.t_failed, restart);
    reason = std::string(at) + r.failure;
    if (!opt.quiet)
      std::fprintf(
          stderr,
          "\nvekta protocol: case %d (Ca %.3g) failed on %s at t = %.4g (%s); refined to %s, %s "
          "(the failed attempt is kept as %s)\n",
          c.index, c.capillary_number, mesh_text(res).c_str(), f.t_failed, r.failure.c_str(),
          mesh_text(finer).c_str(), restart, kept.c_str());
    res = finer;
    r = run_attempt(c, p, opt, res, reason, start ? &*start : nullptr, r.wall_seconds, previous,
                    seeds, threads);
  }
  return r;
}

void write_curve(const std::string& path, const ProtocolConfig& p,
                 const std::vector<CaseResult>& rs) {
  io::H5File h5(path, io::H5File::Mode::create);
  io::stamp_provenance(h5);
  h5.write_string("/protocol/text", p.text);
  std::vector<CurveRow> rows;
  for (const CaseResult& r : rs) rows.push_back(curve_row(r));
  write_curve_table(h5, rows);
  if (p.instrument == InstrumentKind::rheoscope) {
    const std::vector<RheoscopeReading> readings = rheoscope_readings(p, rs);
    const hsize_t m = readings.size();
    auto rcol = [&](const char* name, auto get) {
      std::vector<double> v;
      for (const RheoscopeReading& r : readings) v.push_back(get(r.distribution));
      h5.write_doubles(std::string("/rheoscope/") + name, v.data(), {m});
    };
    std::vector<double> sig;
    for (const RheoscopeReading& r : readings) sig.push_back(r.shear_stress_Pa);
    h5.write_doubles("/rheoscope/shear_stress_Pa", sig.data(), {m});
    rcol("cells", [](const RheoscopeDistribution& d) { return double(d.cells); });
    rcol("D_xy_mean", [](const RheoscopeDistribution& d) { return d.mean; });
    rcol("D_xy_sd", [](const RheoscopeDistribution& d) { return d.sd; });
    rcol("D_xy_p025", [](const RheoscopeDistribution& d) { return d.p025; });
    rcol("D_xy_p975", [](const RheoscopeDistribution& d) { return d.p975; });
    std::vector<double> converged;
    for (const RheoscopeReading& r : readings) converged.push_back(r.converged ? 1.0 : 0.0);
    h5.write_doubles("/rheoscope/converged", converged.data(), {m});
    for (size_t k = 0; k < readings.size(); ++k) {
      const RheoscopeDistribution& d = readings[k].distribution;
      char group[48];
      std::snprintf(group, sizeof group, "/rheoscope/stress_%03zu/", k);
      const std::vector<double> counts(d.counts.begin(), d.counts.end());
      h5.write_doubles(std::string(group) + "bin_edges", d.bin_edges.data(), {d.bin_edges.size()});
      h5.write_doubles(std::string(group) + "counts", counts.data(), {counts.size()});
      h5.write_doubles(std::string(group) + "samples", d.samples.data(), {d.samples.size()});
    }
  }
  bool all = true;
  for (const CaseResult& r : rs) all = all && has_result(r.status);
  h5.set_attribute("/", "status", all ? "complete" : "incomplete");
}

/// A case's result as rank 0 needs it for the curve (not its final shape, which only its
/// chain's next case uses); sent as MessagePack, which keeps every double exactly.
nlohmann::json result_json(const CaseResult& r) {
  return {{"index", r.c.index},
          {"elements", r.resolution.elements},
          {"points", r.resolution.points},
          {"status", to_string(r.status)},
          {"failure", r.failure},
          {"steady", dynamics::steady_json(r.steady)},
          {"EI_diffraction", r.EI_diffraction},
          {"frame_D_xy", r.frame_D_xy},
          {"wall_seconds", r.wall_seconds},
          {"run_file", r.run_file},
          {"start", r.start},
          {"mesh_reason", r.mesh_reason}};
}

CaseResult result_from_json(const nlohmann::json& j, const Case& c) {
  CaseResult r;
  r.c = c;
  r.resolution = {j.at("elements").get<int>(), j.at("points").get<int>()};
  r.status = names::value_of(kCaseStatusNames, j.at("status").get<std::string>(), "rank message",
                             "status");
  r.failure = j.at("failure").get<std::string>();
  const nlohmann::json& st = j.at("steady");
  for (const analysis::SteadyField& f : analysis::kSteadyFields)
    r.steady.*f.member = st.at(f.name).get<double>();
  r.steady.regime = names::value_of(analysis::kRegimeNames, st.at("regime").get<std::string>(),
                                    j.at("run_file").get<std::string>(), "regime");
  r.steady.periods = st.at("periods").get<int>();
  r.steady.converged = st.at("converged").get<bool>();
  r.EI_diffraction = j.at("EI_diffraction").get<double>();
  r.frame_D_xy = j.at("frame_D_xy").get<std::vector<double>>();
  r.wall_seconds = j.at("wall_seconds").get<double>();
  r.run_file = j.at("run_file").get<std::string>();
  r.start = j.at("start").get<std::string>();
  r.mesh_reason = j.at("mesh_reason").get<std::string>();
  return r;
}

/// Every rank's results on every rank: each rank holds those of the chains it ran (a case is
/// run by exactly one rank) and receives the others'.
void gather_results(const mpi::Session& mpi, std::vector<CaseResult>& results,
                    const std::vector<Case>& cases) {
  nlohmann::json mine = nlohmann::json::array();
  for (const CaseResult& r : results)
    if (r.status != CaseStatus::pending) mine.push_back(result_json(r));
  const std::vector<std::uint8_t> bytes = nlohmann::json::to_msgpack(mine);
  const std::vector<std::string> all = mpi.all_gather({bytes.begin(), bytes.end()});
  for (size_t rank = 0; rank < all.size(); ++rank) {
    if (static_cast<int>(rank) == mpi.rank()) continue;
    for (const nlohmann::json& j : nlohmann::json::from_msgpack(all[rank])) {
      const auto k = j.at("index").get<size_t>();
      results[k] = result_from_json(j, cases[k]);
    }
  }
}

}  // namespace

std::vector<RheoscopeReading> rheoscope_readings(const ProtocolConfig& p,
                                                 const std::vector<CaseResult>& rs) {
  std::vector<RheoscopeReading> out;
  if (!p.rheoscope) return out;
  const std::vector<double>& stresses = p.sweep.shear_stress_Pa;
  for (size_t k = 0; k < stresses.size(); ++k) {
    std::vector<RheoscopeStratum> strata;
    bool all = true, converged = true;
    for (const CaseResult& r : rs) {
      if (r.c.shear_stress_Pa != stresses[k]) continue;  // the same number from the same list
      all = all && has_result(r.status) && !r.frame_D_xy.empty();
      converged = converged && r.steady.converged;
      strata.push_back({r.c.geometry == CellGeometry::swollen, r.frame_D_xy});
    }
    if (!all || strata.empty()) continue;
    out.push_back({stresses[k],
                   sample_rheoscope(strata, p.rheoscope->cells, p.rheoscope->swollen_fraction,
                                    static_cast<std::uint64_t>(p.rheoscope->seed) + k),
                   converged});
  }
  return out;
}

Resolution resolution_for(double tol, bool images) {
  // Calibrated by scripts/resolution_study.py (docs/validation.md, "Resolution"): the normal cell
  // at lambda = 0.1 from rest to its periodic state (RKC at 1e-4, the section test at 1e-4) on
  // (10,5) to (10,14) at Ca 1.5, 3.48 and 11. The means converge geometrically from N_B = 8
  // (the difference shrinks by 0.5-0.6 per two points of N_B), so their limit is estimated by
  // Aitken's delta-squared from the three finest meshes. The largest |D_xy_mean - limit| over the
  // three Ca: (10,5) 1.6e-3, (10,6) 1.9e-3, (10,8) 1.7e-3, (10,10) 9.7e-4, (10,12) 5.4e-4,
  // (10,14) 3.3e-4; (10,4) lies 0.019 below (10,6) (section F). Each tier takes the cheapest mesh
  // whose estimated error in the mean is within the tolerance, but for 0.002: (10,5) and (10,6)
  // both meet it, and (10,6) is kept for its D_xy range, twice as close (6.0e-3 against 1.2e-2 at
  // Ca 1.5). (10,8) is no closer in the mean than (10,6) and is not a tier.
  Resolution r{10, 14};
  if (tol >= 0.04)
    r = {10, 4};
  else if (tol >= 0.005)
    r = {10, 5};
  else if (tol >= 0.002)
    r = {10, 6};
  else if (tol >= 0.001)
    r = {10, 10};
  else if (tol >= 0.0006)
    r = {10, 12};
  // Pictures show the element edges as notches where the normals jump. Under the default hinge
  // penalty the largest kink over the steady period is 43-67 deg on (10,5), 23-33 on (10,6),
  // 14-24 on (10,8), 7-9 on (10,10), 5-7 on (10,12) and 2.7-4.6 on (10,14) (the same study).
  // A case with images therefore carries the images' hinge penalty (case_hinge_penalty), under
  // which (10,6) keeps them within 3 deg; on (10,5) and (10,4) that is not measured, so such a
  // case runs on (10,6).
  if (images && r.points < kImageMinPoints) r = {10, kImageMinPoints};
  return r;
}

double case_hinge_penalty(const ProtocolConfig& p, double capillary_number) {
  if (p.accuracy.hinge_penalty) return *p.accuracy.hinge_penalty;
  if (!p.output.images) return config::kErythrocyteHingePenalty;
  return std::clamp(kImageHingePenaltyPerCa * capillary_number, kImageHingePenaltyMin,
                    config::kMaxHingePenalty);
}

CaseStepping stepping_for(CaseTimeScheme choice, Resolution r, double capillary_number,
                          CellGeometry geometry, double hinge_penalty) {
  const double min_ca = r.points < kPairMaxPoints ? kPairMinCaCoarse : kPairMinCa;
  const bool pair = choice == CaseTimeScheme::adaptive ||
                    (choice == CaseTimeScheme::automatic && geometry == CellGeometry::normal &&
                     r.points <= kPairMaxPoints && capillary_number >= min_ca &&
                     hinge_penalty <= config::kErythrocyteHingePenalty);
  return pair ? CaseStepping{config::TimeScheme::adaptive, kPairTolerance}
              : CaseStepping{config::TimeScheme::rkc, kRkcTolerance};
}

std::vector<std::vector<size_t>> chain_layout(const std::vector<Case>& cases, int chains) {
  // Ramps: the cases of one (geometry, G_s) in ascending stress, run in order; ramps in parallel.
  std::map<std::pair<int, double>, std::vector<size_t>> ramps;
  for (size_t k = 0; k < cases.size(); ++k)
    ramps[{static_cast<int>(cases[k].geometry), cases[k].G_s_uN_per_m}].push_back(k);
  std::vector<std::vector<size_t>> order;
  for (auto& [key, idx] : ramps) {
    // [sweep] chains: contiguous pieces of nearly equal length, in ascending stress.
    const size_t n = idx.size(), k = std::min<size_t>(static_cast<size_t>(chains), n);
    for (size_t c = 0, first = 0; c < k; ++c) {
      const size_t last = first + n / k + (c < n % k ? 1 : 0);
      order.emplace_back(idx.begin() + static_cast<std::ptrdiff_t>(first),
                         idx.begin() + static_cast<std::ptrdiff_t>(last));
      first = last;
    }
  }
  return order;
}

int chains_for_ranks(const ProtocolConfig& p, const std::vector<Case>& cases, int ranks) {
  int chains = p.sweep.chains;
  for (size_t have = chain_layout(cases, chains).size(); have < static_cast<size_t>(ranks);) {
    const size_t finer = chain_layout(cases, chains + 1).size();
    if (finer == have) break;  // every case is its own chain
    ++chains;
    have = finer;
  }
  return chains;
}

std::vector<CaseResult> run_protocol(const ProtocolConfig& p, const ProtocolRunOptions& opt) {
  const std::vector<Case> cases = expand_cases(p);
  const mpi::Session* mpi = opt.mpi && opt.mpi->size() > 1 ? opt.mpi : nullptr;
  const bool root = !mpi || mpi->rank() == 0;
  fs::create_directories(opt.output_path + ".cases");
  // Under mpirun the ranks take whole chains; with more ranks than chains the ramps are cut
  // finer, exactly as that [sweep] chains would cut them in a serial run.
  const int chains = mpi ? chains_for_ranks(p, cases, mpi->size()) : p.sweep.chains;
  const std::vector<std::vector<size_t>> order = chain_layout(cases, chains);
  // Where a chain's first case may start: the converged cases this output already holds (from an
  // earlier invocation) and those of the --seed curves, all read before any case runs, so that
  // the choice does not depend on which chain finishes first.
  std::vector<std::string> own;
  for (const Case& c : cases) own.push_back(case_file(opt.output_path, c.index));
  std::vector<std::string> seed_paths = seed_files(opt.seeds);
  seed_paths.insert(seed_paths.end(), own.begin(), own.end());
  const std::vector<Seed> seeds = read_seeds(seed_paths);
  if (mpi) {
    // A case file of another protocol is found before any case runs (an error on one rank ends
    // every rank); no rank opens a case file for writing before every rank has read the seeds.
    for (size_t k = static_cast<size_t>(mpi->rank()); k < cases.size();
         k += static_cast<size_t>(mpi->size())) {
      const Resolution r = case_mesh(p, own[k], nullptr).first;
      analysis::SteadyState unused;
      finished(own[k],
               config::parse_scene(case_scene(cases[k], p, r, opt.t_max, opt.case_numerics),
                                   own[k] + ":/scene/text"),
               &unused);
    }
    mpi->barrier();
  }

  std::vector<CaseResult> results(cases.size());
  // Chains run side by side, one worker thread each; every step of a case uses its share of the
  // threads (OpenMP inside the solver), and when a chain finishes, its threads go to the chains
  // still running. The solver's results do not depend on the number of threads.
  const int threads = opt.threads > 0 ? opt.threads : omp_get_max_threads();
  // Under mpirun a rank runs at most its share of the chains at once: rank 0 answers its own
  // requests first, and with a worker per thread it would take every chain before the others ask.
  const size_t ranks = mpi ? static_cast<size_t>(mpi->size()) : 1;
  const int workers =
      std::max(1, std::min(threads, static_cast<int>((order.size() + ranks - 1) / ranks)));
  std::atomic<int> running{workers};
  const auto share = [&] { return std::max(1, threads / std::max(1, running.load())); };
  if (!opt.quiet && root) {
    const Resolution r = configured_mesh(p);
    char where[96];
    if (mpi)
      std::snprintf(where, sizeof where, "%d ranks of %d threads", mpi->size(), threads);
    else
      std::snprintf(where, sizeof where, "%d threads", threads);
    std::fprintf(stderr,
                 "vekta protocol %s: %zu cases in %zu chains on %s, mesh (%d,%d); each case runs "
                 "until its shape repeats to %g over a period (at most t = %g)\n",
                 p.name.c_str(), cases.size(), order.size(), where, r.elements, r.points,
                 0.5 * p.accuracy.D_xy_abs_tol, opt.t_max);
    if (chains != p.sweep.chains)
      std::fprintf(
          stderr,
          "vekta protocol %s: more ranks than chains: each ramp is cut into up to %d chains, as "
          "[sweep] chains = %d would cut it\n",
          p.name.c_str(), chains, chains);
  }
  ProtocolRunOptions case_opt = opt;
  case_opt.case_progress =
      !opt.quiet && workers == 1 && !mpi;  // one case at a time: its own progress line
  std::string rank_prefix;
  if (mpi) rank_prefix = "rank " + std::to_string(mpi->rank()) + ":";
  const auto start = std::chrono::steady_clock::now();
  std::mutex progress;
  size_t done = 0, run_cases = 0;
  double run_seconds = 0.0;  // wall time of the cases run (not reused) so far
  // The chains are dealt in order, to this process's workers or, under mpirun, to every rank's.
  std::atomic<size_t> next{0};
  std::optional<mpi::Dealer> dealer;
  if (mpi) dealer.emplace(*mpi, order.size());
  const auto stopped = [&] { return opt.interrupted && opt.interrupted->load(); };
  const auto claim = [&]() -> size_t {
    if (!dealer) return next++;
    return stopped() ? order.size() : dealer->next();  // a stopped rank takes no new chain
  };
  std::vector<std::exception_ptr> errors(static_cast<size_t>(workers));
  const auto worker = [&](int w) {
    try {
      for (size_t g = claim(); g < order.size(); g = claim()) {
        const CaseResult* previous = nullptr;
        for (size_t k : order[g]) {
          // A stopped sweep starts no case: the interrupted one before it has no final shape, so
          // this one would begin (and, on the next run, resume) from rest instead of the ramp.
          if (stopped()) break;
          results[k] = run_case(cases[k], p, case_opt, opt.ramp ? previous : nullptr, seeds, share);
          previous = &results[k];
          if (dealer && has_result(results[k].status)) dealer->report(k);
          const std::lock_guard<std::mutex> lock(progress);
          ++done;
          if (results[k].status != CaseStatus::reused) {
            run_seconds += results[k].wall_seconds;
            ++run_cases;
          }
          if (opt.quiet) continue;
          const double elapsed =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          // ETA: the mean wall time of the cases run so far, for the cases left, over the chains
          // running at once (a ramp's later cases start from a steady state and are usually
          // shorter than its first, so this errs long). A rank does not know the others' cases.
          char eta[48] = "";
          if (!mpi)
            std::snprintf(eta, sizeof eta, ", ETA %.1f min",
                          run_cases ? run_seconds / static_cast<double>(run_cases) *
                                          static_cast<double>(cases.size() - done) / workers / 60.0
                                    : 0.0);
          char reading[48] = "not converged";
          if (results[k].steady.converged)
            std::snprintf(reading, sizeof reading, "D_xy %.4f", results[k].steady.D_xy_mean);
          std::fprintf(stderr,
                       "%s%s case %zu/%zu (%zu done%s): %.3g Pa, G_s %.3g uN/m, Ca %.3g: %s, %s "
                       "(%.0f s, from %s); "
                       "elapsed %.1f min%s\n",
                       case_opt.case_progress ? "\n" : "", mpi ? rank_prefix.c_str() : " ", k + 1,
                       cases.size(), done, mpi ? " here" : "", cases[k].shear_stress_Pa,
                       cases[k].G_s_uN_per_m, cases[k].capillary_number,
                       to_string(results[k].status).c_str(), reading, results[k].wall_seconds,
                       results[k].start.c_str(), elapsed / 60.0, eta);
        }
      }
    } catch (...) {
      errors[static_cast<size_t>(w)] = std::current_exception();
    }
    --running;  // its threads go to the chains still running
  };
  std::vector<std::thread> pool;
  // Under mpirun this thread carries the chain requests (MPI is called from it alone).
  for (int w = dealer ? 0 : 1; w < workers; ++w) pool.emplace_back(worker, w);
  if (dealer) {
    bool told = false;
    dealer->serve(
        [&] { return running.load() == 0; },
        [&] {
          if (told || !root || !stopped()) return;
          told = true;  // mpirun ends every rank when one dies or on Ctrl-C: say what is left
          std::vector<bool> finished_case(cases.size(), false);
          for (size_t k : dealer->reported()) finished_case[k] = true;
          std::string left;  // numbered as in the progress lines (case_000.h5 is case 1)
          for (size_t k = 0; k < cases.size(); ++k)
            if (!finished_case[k]) left += (left.empty() ? "" : ", ") + std::to_string(k + 1);
          std::fprintf(
              stderr,
              "vekta protocol %s: stopped by a signal; unfinished cases: %s of %zu (%s); "
              "running ones checkpoint if they have the time, and the same command (any number "
              "of ranks) resumes them\n",
              p.name.c_str(), left.empty() ? "none" : left.c_str(), cases.size(),
              (opt.output_path + ".cases").c_str());
        });
  } else {
    worker(0);
  }
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  if (mpi) gather_results(*mpi, results, cases);
  for (size_t k = 0; k < cases.size(); ++k)
    if (results[k].status ==
        CaseStatus::pending) {  // a chain not taken: the sweep was stopped first
      results[k].c = cases[k];
      results[k].resolution = configured_mesh(p);
      results[k].run_file = own[k];
      results[k].status = CaseStatus::interrupted;
    }
  if (root) write_curve(opt.output_path, p, results);
  return results;
}

}  // namespace vekta::instrument
