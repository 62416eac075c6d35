#include "instrument/units_conversion.hpp"

#include <numbers>
#include <stdexcept>

namespace vekta::instrument {

geometry::EvansFung evans_fung(CellGeometry g) {
  return g == CellGeometry::normal ? geometry::EvansFung::normal() : geometry::EvansFung::swollen();
}

geometry::ShapeKind shape_kind(CellGeometry g) {
  return g == CellGeometry::normal ? geometry::ShapeKind::biconcave
                                   : geometry::ShapeKind::biconcave_swollen;
}

double length_unit_um(CellGeometry g, units::ErythrocyteLength length) {
  const geometry::EvansFung disc = evans_fung(g);
  return length == units::ErythrocyteLength::a_eq ? disc.a_eq_um() : disc.R0_um;
}

double shear_rate_per_s(double shear_stress_Pa, double medium_viscosity_mPa_s) {
  return shear_stress_Pa / (medium_viscosity_mPa_s * 1e-3);
}

double capillary_number(double shear_stress_Pa, double G_s_uN_per_m, double length_um) {
  return length_um * shear_stress_Pa / G_s_uN_per_m;
}

double shear_stress_Pa(double capillary_number, double G_s_uN_per_m, double length_um) {
  return capillary_number * G_s_uN_per_m / length_um;
}

double shear_modulus_uN_per_m(double shear_stress_Pa, double capillary_number, double length_um) {
  return length_um * shear_stress_Pa / capillary_number;
}

double viscosity_ratio(double cytoplasm_viscosity_mPa_s, double medium_viscosity_mPa_s) {
  return cytoplasm_viscosity_mPa_s / medium_viscosity_mPa_s;
}

double angular_frequency_rad_per_s(double omega_dimensionless, double shear_rate_per_s) {
  return omega_dimensionless * shear_rate_per_s;
}

double frequency_Hz(double omega_dimensionless, double shear_rate_per_s) {
  return omega_dimensionless * shear_rate_per_s / (2.0 * std::numbers::pi);
}

DimensionlessCase to_dimensionless(const PhysicalCase& c) {
  DimensionlessCase d;
  d.length_unit_um = length_unit_um(c.geometry, c.length);
  d.capillary_number = capillary_number(c.shear_stress_Pa, c.G_s_uN_per_m, d.length_unit_um);
  d.viscosity_ratio = c.viscosity_ratio;
  d.shear_rate_per_s = shear_rate_per_s(c.shear_stress_Pa, c.medium_viscosity_mPa_s);
  d.time_unit_s = 1.0 / d.shear_rate_per_s;
  return d;
}

}  // namespace vekta::instrument
