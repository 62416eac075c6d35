#pragma once
// Length scales of a run. The solver is dimensionless: lengths are in units of `unit_um`.
#include <string>

#include "core/names.hpp"

namespace vekta::units {

/// Which erythrocyte length serves as the solver's length unit l (docs/method.md §1).
enum class ErythrocyteLength { a_eq, R0 };
inline constexpr auto kErythrocyteLengthNames = names::table<ErythrocyteLength>(
    {{ErythrocyteLength::a_eq, "a_eq"}, {ErythrocyteLength::R0, "R0"}});
inline std::string to_string(ErythrocyteLength l) {
  return std::string(names::name_of(kErythrocyteLengthNames, l));
}

struct LengthScales {
  double a_eq_um = 1.0;  // radius of the sphere of equal volume
  double R0_um = 1.0;    // radius of the largest cross-section (erythrocytes)
  double unit_um = 1.0;  // the run's length unit l, in µm (1 for dimensionless capsules)
  /// Factor that converts a length in the run's unit into units of R0.
  double to_R0() const { return unit_um / R0_um; }
};

}  // namespace vekta::units
