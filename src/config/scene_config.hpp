#pragma once
// The typed scene: one struct read from TOML and validated in one place.
#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "analysis/oscillation.hpp"
#include "core/names.hpp"
#include "core/units.hpp"
#include "geometry/reference_shape.hpp"
#include "mechanics/membrane_law.hpp"
#include "stokes/options.hpp"

namespace vekta::config {

enum class FlowKind { shear, extensional, quiescent };

inline constexpr auto kFlowNames = names::table<FlowKind>({{FlowKind::shear, "shear"},
                                                           {FlowKind::extensional, "extensional"},
                                                           {FlowKind::quiescent, "quiescent"}});
inline std::string to_string(FlowKind k) {
  return std::string(names::name_of(kFlowNames, k));
}

struct CellConfig {
  geometry::ShapeKind shape = geometry::ShapeKind::biconcave;
  mechanics::LawKind law = mechanics::LawKind::skalak;
  double C = 1.0;          // Skalak K/G_s ([cell] C; unused by the other laws)
  double psi = 1.0;        // Mooney-Rivlin Psi in [0, 1] ([cell] psi; 1: neo-Hookean)
  double tilt_deg = 20.0;  // initial inclination in the shear plane
  /// Rotation about the flow axis x after the tilt, out of the shear plane: a seed for the
  /// symmetry-breaking motions (rolling, kayaking) that the symmetric solve excludes. It breaks
  /// the mirror y -> -y, so the solve is the full one; /timeseries/asymmetry is measured against
  /// the mirror group of the unrolled start (docs/validation.md, "Symmetry").
  double roll_deg = 0.0;
  std::array<double, 3> axes{2.0, 1.0, 0.5};  // ellipsoid semi-axes (a, b, c), in units l
  /// The solver unit l of an erythrocyte, so also the l of Ca = mu G l / G_s. a_eq by default:
  /// the convention that reproduces the dissertation's Fig. 6.8 regression (measured: D_xy within
  /// 0.001-0.004 of it at Ca = 1.25-2.25 with l = a_eq, 0.053-0.056 below it with l = R0;
  /// docs/validation.md §F). instrument/units_conversion.hpp uses the same default.
  units::ErythrocyteLength length_unit = units::ErythrocyteLength::a_eq;
  /// κ = E_B / (G_s l²) of the bending resistance measured from the reference curvature
  /// (mechanics/membrane.hpp, Bending), units of G_s l². 0 (the default): none, the
  /// dissertation's model, whose prestress stands in for bending (§6.2).
  double bending_modulus = 0.0;
};

struct FlowConfig {
  FlowKind type = FlowKind::shear;
  double capillary_number = 1.5;  // Ca = mu G l / G_s
  double viscosity_ratio = 0.1;   // lambda
  /// Optional schedule of (t, Ca) steps; empty: Ca is constant. The first step is at t = 0.
  std::vector<std::pair<double, double>> ca_schedule;
  /// Impose the flow about the cell's centroid x_c, u∞ = grad·(x − x_c): the frame follows the
  /// cell. The stagnation point of planar extension is a saddle, so a centroid off it leaves
  /// along the outflow axis as e^{Gt}, from round-off (docs/validation.md §J, "The stepping
  /// experiment"). Default: on in extension, off otherwise. A symmetric solve pins the centroid
  /// and does not use it.
  bool follow_centroid = false;
};

enum class PrestressMode { off, fixed, adaptive };
inline constexpr auto kPrestressModeNames =
    names::table<PrestressMode>({{PrestressMode::off, "off"},
                                 {PrestressMode::fixed, "fixed"},
                                 {PrestressMode::adaptive, "adaptive"}});
inline std::string to_string(PrestressMode m) {
  return std::string(names::name_of(kPrestressModeNames, m));
}

/// How adaptive prestress holds the area (dynamics/capsule_model.hpp).
enum class AreaControl {
  constraint,  // α at every evaluation so that dA/dt = -(A - A0)/τ exactly (u = u0 + δα u1)
  pid,         // the dissertation's discrete PID on the area error after each step (eq. 6.2)
};
inline constexpr auto kAreaControlNames =
    names::table<AreaControl>({{AreaControl::constraint, "constraint"}, {AreaControl::pid, "pid"}});
inline std::string to_string(AreaControl c) {
  return std::string(names::name_of(kAreaControlNames, c));
}

inline constexpr auto kPrestressFormNames =
    names::table<mechanics::PrestressForm>({{mechanics::PrestressForm::stretch, "stretch"},
                                            {mechanics::PrestressForm::tension, "tension"}});

struct PrestressConfig {
  PrestressMode mode = PrestressMode::off;  // default: adaptive for erythrocytes, off otherwise
  double alpha = 0.0;                       // the fixed value, or the controller's start
  AreaControl controller = AreaControl::constraint;
  /// [prestress] form: "stretch" scales the stretches by 1 + α (the dissertation's), "tension"
  /// adds α as an isotropic tension in units of G_s (mechanics/membrane_law.hpp, PrestressForm).
  mechanics::PrestressForm form = mechanics::PrestressForm::stretch;
  /// constraint: the time τ over which an area error (of the discretisation) is relaxed; the
  /// explicit step must stay below ~2.5 τ.
  double relaxation_time = 0.1;
  // The pid step caps are expert knobs: NumericsConfig::prestress_max_dt*.
};

struct MeshConfig {
  int elements = 10;  // N_E: 6, 10, 14 or 18
  int points = 12;    // N_B: GLL points per direction
};

/// rk4: fixed step; adaptive: Bogacki-Shampine 3(2); rkc: Runge-Kutta-Chebyshev (stabilised
/// explicit, for stiff membranes: its stages grow with the stiffness instead of its steps
/// shrinking).
enum class TimeScheme { rk4, adaptive, rkc };
enum class StopRule { t_end, steady };
inline constexpr auto kStopRuleNames =
    names::table<StopRule>({{StopRule::t_end, "t_end"}, {StopRule::steady, "steady"}});
inline constexpr auto kTimeSchemeNames = names::table<TimeScheme>(
    {{TimeScheme::rk4, "rk4"}, {TimeScheme::adaptive, "adaptive"}, {TimeScheme::rkc, "rkc"}});
inline std::string to_string(StopRule r) {
  return std::string(names::name_of(kStopRuleNames, r));
}
inline std::string to_string(TimeScheme s) {
  return std::string(names::name_of(kTimeSchemeNames, s));
}

struct TimeConfig {
  double t_end = 0.0;  // in units of 1/G
  /// adaptive: reuse the last stage of a step as the first of the next (first same as last)
  /// when nothing changed the state between them.
  bool fsal = true;
  TimeScheme scheme = TimeScheme::rk4;
  double dt = 5e-4;                  // RK4 step; the adaptive scheme's first step
  double tolerance = 1e-6;           // adaptive: local error per step, max-norm, in units of l
  StopRule until = StopRule::t_end;  // "steady": stop once the period averages converge
  /// until = "steady": absolute tolerance of the steady test (analysis/oscillation.hpp): on the
  /// shape's change over one period at the maxima of L (section) or on successive period means
  /// of D_xy (means).
  double steady_tolerance = 1e-3;
  analysis::SteadyTest steady_test = analysis::SteadyTest::section;
};

/// The erythrocyte default of [numerics] hinge_penalty. A C0 surface has no resistance to folding
/// at element edges and the model has no bending stiffness, so the compressed membrane of a cell
/// in shear (tau_min down to -0.5 G_s) kinks there without it, until GMRES stalls
/// (docs/validation.md §E). k = 0.05 bounds the kinks at a cost in D_xy below 4e-4 (§E); it does
/// not remove them (14-24° at the steady state on (10,8): docs/validation.md, "Resolution");
/// protocol cases that are drawn carry a larger one (instrument::case_hinge_penalty).
inline constexpr double kErythrocyteHingePenalty = 0.05;
/// The largest [numerics] hinge_penalty a scene accepts (G_s l).
inline constexpr double kMaxHingePenalty = 100.0;

/// Mirror symmetry of the BIE (stokes/symmetry.hpp): "auto" reduces the solve to the
/// representatives of the scene's symmetry where the symmetric state is the stable one.
enum class SymmetryMode { automatic, none };
inline constexpr auto kSymmetryNames =
    names::table<SymmetryMode>({{SymmetryMode::automatic, "auto"}, {SymmetryMode::none, "none"}});
inline std::string to_string(SymmetryMode m) {
  return std::string(names::name_of(kSymmetryNames, m));
}
/// [solver] preconditioner: "lu" (true) or "none" (false), SolverConfig::precondition.
inline constexpr auto kPreconditionerNames = names::table<bool>({{true, "lu"}, {false, "none"}});
/// [solver] response: how the area constraint's two solves run (stokes::ResponseSolve).
inline constexpr auto kResponseSolveNames = names::table<stokes::ResponseSolve>(
    {{stokes::ResponseSolve::fused, "fused"}, {stokes::ResponseSolve::sequential, "sequential"}});
/// [numerics] hinge_reference: "rest" (true) or "flat" (false), NumericsConfig::hinge_from_rest.
inline constexpr auto kHingeReferenceNames = names::table<bool>({{true, "rest"}, {false, "flat"}});

/// The [solver] defaults are the solver's own (stokes::BieOptions), written once there.
struct SolverConfig {
  double gmres_tolerance = stokes::BieOptions{}.gmres_tolerance;
  SymmetryMode symmetry = SymmetryMode::automatic;
  bool precondition =
      stokes::BieOptions{}.preconditioner == stokes::Preconditioner::lu;  // "lu" or "none"
  stokes::ResponseSolve response = stokes::BieOptions{}.response;
};

/// [numerics]: the expert knobs, in one table (docs/usage.md, "The [numerics] table"). Each
/// default is a measured choice; a scene that sets one of these keys in the table it used to
/// belong to is an input error saying where it went (kMovedToNumerics).
struct NumericsConfig {
  /// adaptive: dt <= stability * Ca * dx_min (dissertation eq. 3.6).
  double stability = 0.5;
  /// pid area control: the largest step the PID loop (gains per 5e-4 step) is sampled at; 0
  /// means prestress_max_dt_per_sqrt_ca * sqrt(Ca). Measured at Ca = 1.5, lambda = 0.1, (10,8),
  /// tolerance 1e-5 (docs/validation.md): 5e-3 and 1e-2 agree (D_xy to 6e-7 at t = 3), 2e-2 is
  /// unstable (alpha swings by +-0.3). The loop gain per step grows like dt^2 / tau_area with
  /// the area relaxation time tau_area ~ Ca (1 + lambda), so the stable step grows like
  /// sqrt(Ca).
  double prestress_max_dt = 0.0;
  double prestress_max_dt_per_sqrt_ca = 7e-3;  // 8.6e-3 at Ca = 1.5: 0.6 of the measured limit
  // GMRES and its preconditioner (stokes/options.hpp); the defaults are the solver's own.
  int gmres_restart = stokes::BieOptions{}.gmres_restart;  // Krylov vectors per GMRES cycle
  int gmres_max_iterations =
      stokes::BieOptions{}.gmres_max_iterations;  // over all cycles, per solve
  /// lu: refactor once a solve needed more than this many GMRES iterations (stokes/options.hpp).
  int preconditioner_refresh = stokes::BieOptions{}.preconditioner_refresh;
  bool deflate = stokes::BieOptions{}
                     .deflate_flux;  // Wielandt deflation of the flux mode (stokes/options.hpp)
  /// Duffy rule (stokes/options.hpp, duffy_rule.hpp): 0, 0 the default rule sized per triangle
  /// and N_B; both > 0 the fixed rule of that many radial x angular points (10 x 6 reproduces
  /// the runs of docs/ made before the sized rule).
  int singular_radial = 0, singular_angular = 0;
  /// Geometry and load smoothing (dissertation §3.3). Off by default: with the weak-form load
  /// the discrete elastic operator is stable without it, and the smoothing makes it unstable
  /// (largest Re of the RHS Jacobian at a resting sphere, (6,8), Ca = 0.01: +1 without, +88
  /// with load smoothing, +25 with geometry smoothing; docs/validation.md).
  bool smoothing = false;
  /// k of the C0 interior penalty on normal jumps across element edges, units of G_s l
  /// (mechanics/membrane.hpp): kErythrocyteHingePenalty for erythrocytes, 0 (off) for capsules.
  double hinge_penalty = 0.0;
  /// hinge_reference = "flat" (the default): the penalty is measured from a smooth surface, so
  /// it also smooths the reference interpolant's own jumps at element edges; "rest": from the
  /// reference shape's own jumps, so a resting cell carries no hinge load, but a compressed one
  /// folds at those jumps (the normal cell at Ca 0.35 from rest, (10,6), collapses at t = 5.18;
  /// docs/validation.md §E).
  bool hinge_from_rest = false;
  /// Subtract the net normal flux (Q/A) n from each solved velocity (dynamics/capsule_model.hpp):
  /// on for erythrocytes, off for capsules (whose measured results were made without it).
  bool volume_correction = false;
  // Monitor limits: a run fails as soon as one is exceeded.
  double volume_drift = 0.02;  // fail when |V/V0 - 1| exceeds this
  double area_drift = 0.10;    // with adaptive prestress: fail when |A/A0 - 1| exceeds this
};

/// A key that moved to [numerics]: a scene setting `[table] key` ends with an InputError saying
/// "moved to [numerics] numerics_key".
struct MovedKey {
  const char* table;
  const char* key;
  const char* numerics_key;
};
inline constexpr MovedKey kMovedToNumerics[] = {
    {"time", "stability", "stability"},
    {"prestress", "max_dt", "prestress_max_dt"},
    {"prestress", "max_dt_per_sqrt_ca", "prestress_max_dt_per_sqrt_ca"},
    {"solver", "gmres_restart", "gmres_restart"},
    {"solver", "gmres_max_iterations", "gmres_max_iterations"},
    {"solver", "preconditioner_refresh", "preconditioner_refresh"},
    {"solver", "deflate", "deflate"},
    {"solver", "singular_radial", "singular_radial"},
    {"solver", "singular_angular", "singular_angular"},
    {"solver", "smoothing", "smoothing"},
    {"solver", "hinge_penalty", "hinge_penalty"},
    {"solver", "hinge_reference", "hinge_reference"},
    {"solver", "volume_correction", "volume_correction"},
    {"monitor", "volume_drift", "volume_drift"},
    {"monitor", "area_drift", "area_drift"},
};

struct OutputConfig {
  double frame_interval = 0.5;       // shape frames every this much time
  double checkpoint_interval = 1.0;  // checkpoints every this much time
};

struct SceneConfig {
  std::string source_path;  // the file it came from
  std::string text;         // its verbatim text
  CellConfig cell;
  FlowConfig flow;
  MeshConfig mesh;
  TimeConfig time;
  PrestressConfig prestress;
  SolverConfig solver;
  NumericsConfig numerics;
  OutputConfig output;
};

/// The single parameter of the cell's membrane law (mechanics::MembraneLaw): psi for
/// Mooney-Rivlin, C otherwise (ignored by neo-Hookean).
double law_parameter(const CellConfig& cell);

/// Reads and validates a scene; throws InputError (file, key, value) on any fault.
SceneConfig load_scene(const std::string& path);
/// Same, from TOML text (for tests); `label` stands for the file name in messages.
SceneConfig parse_scene(const std::string& text, const std::string& label);

/// The fully resolved configuration, every default filled in.
nlohmann::json to_json(const SceneConfig& scene);

/// The reference shape the scene describes, in the run's length unit.
geometry::ReferenceShape reference_shape(const CellConfig& cell);

}  // namespace vekta::config
