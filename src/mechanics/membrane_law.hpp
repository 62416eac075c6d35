#pragma once
// Two-dimensional elastic laws of thin membranes: principal tensions from principal stretches
// (dissertation Table 2.2, after Barthès-Biesel, Diaz & Dhenin 2002 [BarthesBiesel2002]).
// Tensions are in units of G_s; stretches are dimensionless.
#include "config/scene_config.hpp"

namespace vekta::mechanics {

/// Principal tensions tau_1^P, tau_2^P (units of G_s), along the principal stretch directions.
struct PrincipalTensions {
  double t1, t2;
};

/// Neo-Hookean: tau_1 = (1/(l1 l2)) (l1² - 1/(l1 l2)²), dissertation Table 2.2.
PrincipalTensions neo_hookean_tensions(double l1, double l2);
/// Skalak: tau_1 = (l1/l2) (l1² - 1 + C l2² ((l1 l2)² - 1)), C = K/G_s, Table 2.2.
PrincipalTensions skalak_tensions(double l1, double l2, double C);
/// Mooney-Rivlin: tau_1 = (1/(l1 l2)) (l1² - 1/(l1 l2)²) (Psi + l2² (1 - Psi)), 0 <= Psi <= 1,
/// Table 2.2; Psi = 1 is neo-Hookean.
PrincipalTensions mooney_rivlin_tensions(double l1, double l2, double psi);

/// One membrane law: its kind and its single parameter (Skalak C, Mooney-Rivlin Psi; ignored
/// for neo-Hookean), as in `[cell] law` and `C` or `psi` of the scene file.
class MembraneLaw {
 public:
  MembraneLaw(config::LawKind kind, double parameter);  // throws std::invalid_argument
  config::LawKind kind() const { return kind_; }
  double parameter() const { return parameter_; }
  PrincipalTensions tensions(double l1, double l2) const;

 private:
  config::LawKind kind_;
  double parameter_;
};

}  // namespace vekta::mechanics
