#pragma once
// Physical instrument inputs -> the dimensionless scene, in one place (docs/method.md §1).
// Units are in the names: stresses in Pa, viscosities in mPa·s, G_s in µN/m, lengths in µm.
#include <string>

#include "core/units.hpp"
#include "geometry/reference_shape.hpp"

namespace vekta::instrument {

/// The cell's rest shape: Evans-Fung normal (300 mOsm) or swollen (217 mOsm).
enum class CellGeometry { normal, swollen };
inline constexpr auto kCellGeometryNames = names::table<CellGeometry>(
    {{CellGeometry::normal, "normal"}, {CellGeometry::swollen, "swollen"}});
inline std::string to_string(CellGeometry g) {
  return std::string(names::name_of(kCellGeometryNames, g));
}
geometry::EvansFung evans_fung(CellGeometry g);
geometry::ShapeKind shape_kind(CellGeometry g);

/// The solver's length unit l in µm: a_eq (sphere of equal volume) or R0 of the given cell.
double length_unit_um(CellGeometry g, units::ErythrocyteLength length);

/// G = σ/μ [1/s], with σ in Pa and μ in mPa·s (1 mPa·s = 1e-3 Pa·s).
double shear_rate_per_s(double shear_stress_Pa, double medium_viscosity_mPa_s);
/// Ca = l σ / G_s (dissertation eq. 6.3); µm·Pa/(µN/m) = 1, so no factor appears. The
/// dissertation leaves l open; l = a_eq (2.8215 µm for the normal cell) is the one that
/// reproduces its Fig. 6.8 regression D_xy = 0.3663 log10 Ca + 0.1133: the simulated means lie
/// 0.001-0.004 below it at Ca = 1.25-2.25, against 0.053-0.056 below with l = R0 = 3.91 µm
/// (protocols/dodson_fig6_8.toml, docs/validation.md §F). Hence the a_eq defaults below and in
/// the scene's [cell] length_unit.
double capillary_number(double shear_stress_Pa, double G_s_uN_per_m, double length_um);
/// σ = Ca G_s / l [Pa], the inverse of capillary_number for a given G_s.
double shear_stress_Pa(double capillary_number, double G_s_uN_per_m, double length_um);
/// G_s = l σ / Ca [µN/m], the inverse of capillary_number for a given σ.
double shear_modulus_uN_per_m(double shear_stress_Pa, double capillary_number, double length_um);
/// λ = μ_cytoplasm / μ_medium.
double viscosity_ratio(double cytoplasm_viscosity_mPa_s, double medium_viscosity_mPa_s);

/// A dimensionless angular frequency ω (per unit of time 1/G) in rad/s: ω G.
double angular_frequency_rad_per_s(double omega_dimensionless, double shear_rate_per_s);
/// The same in Hz: ω G / 2π.
double frequency_Hz(double omega_dimensionless, double shear_rate_per_s);

/// One physical cell in one flow.
struct PhysicalCase {
  double shear_stress_Pa = 3.0;
  double medium_viscosity_mPa_s = 30.0;
  double viscosity_ratio = 0.1;
  double G_s_uN_per_m = 2.43;
  CellGeometry geometry = CellGeometry::normal;
  units::ErythrocyteLength length = units::ErythrocyteLength::a_eq;
};

/// What the solver needs, and the scales that convert its answers back.
struct DimensionlessCase {
  double capillary_number = 0.0;
  double viscosity_ratio = 0.0;
  double shear_rate_per_s = 0.0;  // G
  double time_unit_s = 0.0;       // 1/G
  double length_unit_um = 0.0;    // l
};

DimensionlessCase to_dimensionless(const PhysicalCase& c);

}  // namespace vekta::instrument
