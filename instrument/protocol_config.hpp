#pragma once
// The typed instrument protocol (docs/usage.md, "Protocol files"; docs/method.md §9): physical
// inputs, read from TOML and validated in one place; expand_cases() turns it into the dimensionless
// cases.
#include <optional>
#include <string>
#include <vector>

#include "core/units.hpp"
#include "instrument/units_conversion.hpp"
#include "mechanics/membrane_law.hpp"

namespace vekta::instrument {

enum class InstrumentKind { ektacytometer, rheoscope };
inline constexpr auto kInstrumentNames = names::table<InstrumentKind>(
    {{InstrumentKind::ektacytometer, "ektacytometer"}, {InstrumentKind::rheoscope, "rheoscope"}});
inline std::string to_string(InstrumentKind k) {
  return std::string(names::name_of(kInstrumentNames, k));
}

struct MediumConfig {
  double viscosity_mPa_s = 30.0;  // PVP medium at 37 °C, about 30 mPa·s (an assumption)
};

struct ProtocolCellConfig {
  std::vector<CellGeometry> geometries{CellGeometry::normal};
  /// Given by the file, or std::nullopt when the file gives viscosity_ratio (or neither).
  std::optional<double> cytoplasm_viscosity_mPa_s;
  /// λ; the dissertation's 0.1 by default (cytoplasm ~6 mPa·s would give ~0.2).
  /// When cytoplasm_viscosity_mPa_s is given, this is that over the medium viscosity.
  double viscosity_ratio = 0.1;
  std::vector<double> G_s_uN_per_m{2.43};  // dissertation Fig. 6.8
};

struct SweepConfig {
  /// Wall shear stresses, strictly ascending (the order of a ramp); the LORCA 9-point grid.
  std::vector<double> shear_stress_Pa{0.3, 0.53, 0.95, 1.69, 3.0, 5.33, 9.49, 16.87, 30.0};
  /// Each (geometry, G_s) ramp is cut into this many contiguous chains, each starting from
  /// rest and run in parallel with the others: more parallelism, one more start from rest each.
  int chains = 1;
};

/// How the cases are stepped ([accuracy] time_scheme): "auto" by each case's mesh and Ca (the
/// explicit 3(2) pair for the normal cell on N_B <= 5 at Ca >= 0.6 and on N_B = 6 at Ca >= 1,
/// Runge-Kutta-Chebyshev otherwise: stepping_for,
/// docs/performance.md, "Time stepping"), or one scheme for every case.
enum class CaseTimeScheme { automatic, adaptive, rkc };
inline constexpr auto kCaseTimeSchemeNames =
    names::table<CaseTimeScheme>({{CaseTimeScheme::automatic, "auto"},
                                  {CaseTimeScheme::adaptive, "adaptive"},
                                  {CaseTimeScheme::rkc, "rkc"}});

struct AccuracyConfig {
  double D_xy_abs_tol = 0.005;  // absolute tolerance of the time-averaged D_xy
  /// The finest N_B a case that fails by a numerical failure is refined to, two points at a
  /// time (no refinement when it is at most the starting mesh's N_B).
  int max_points = 12;
  /// N_B of every case's starting mesh (N_E = 10), overriding the resolution rule; 0: the rule's
  /// mesh for D_xy_abs_tol (protocol_run.hpp, resolution_for).
  int points = 0;
  CaseTimeScheme time_scheme = CaseTimeScheme::automatic;
  /// k of every case's hinge penalty (scene [numerics] hinge_penalty, units of G_s l); unset: the
  /// erythrocyte default, or the images' larger one with [output] images (protocol_run.hpp,
  /// case_hinge_penalty).
  std::optional<double> hinge_penalty;
};

struct RheoscopeConfig {
  int cells = 200;                // cells sampled at random phases (per G_s value)
  int seed = 1;                   // random seed of the sampling
  double G_s_cv = 0.0;            // coefficient of variation of a lognormal G_s (0: none)
  int G_s_nodes = 5;              // equal-probability G_s values simulated when G_s_cv > 0
  double swollen_fraction = 0.0;  // fraction of swollen cells in the population
};

struct ModelConfig {
  units::ErythrocyteLength length_unit = units::ErythrocyteLength::a_eq;  // l in Ca = l σ/G_s
  /// Skalak C = K/G_s of every case, and how the area control's prestress enters the tensions
  /// ([model] C, prestress_form; scene [cell] C and [prestress] form). The defaults, 1 and
  /// "stretch", are the dissertation's model (§6.2); docs/validation.md, "Area incompressibility".
  double C = 1.0;
  mechanics::PrestressForm prestress_form = mechanics::PrestressForm::stretch;
};

struct ProtocolOutputConfig {
  bool images = false;
};

struct ProtocolConfig {
  std::string source_path;  // the file it came from
  std::string text;         // its verbatim text
  std::string name;         // [protocol] name; default: the file's stem
  InstrumentKind instrument = InstrumentKind::ektacytometer;
  MediumConfig medium;
  ProtocolCellConfig cell;
  SweepConfig sweep;
  AccuracyConfig accuracy;
  std::optional<RheoscopeConfig> rheoscope;  // present iff instrument is the rheoscope
  ModelConfig model;
  ProtocolOutputConfig output;
};

/// Reads and validates a protocol; throws InputError (file, key, value) on any fault.
ProtocolConfig load_protocol(const std::string& path);
/// Same, from TOML text; `label` stands for the file name in messages.
ProtocolConfig parse_protocol(const std::string& text, const std::string& label);

/// One simulation of the sweep, physical and dimensionless.
struct Case {
  int index = 0;  // position in expand_cases()
  double shear_stress_Pa = 0.0;
  double G_s_uN_per_m = 0.0;
  CellGeometry geometry = CellGeometry::normal;
  double capillary_number = 0.0;
  double viscosity_ratio = 0.0;
  double shear_rate_per_s = 0.0;
  double time_unit_s = 0.0;     // 1/G
  double length_unit_um = 0.0;  // l
};

/// The G_s values simulated: [cell] G_s_uN_per_m, or, for a rheoscope population with
/// G_s_cv > 0, the equal-probability lognormal nodes about its single mean value.
std::vector<double> simulated_G_s(const ProtocolConfig& protocol);

/// The cases geometry × G_s × shear stress, with the stress innermost and ascending (so a ramp
/// can continue each case from the previous one's steady state).
std::vector<Case> expand_cases(const ProtocolConfig& protocol);

}  // namespace vekta::instrument
