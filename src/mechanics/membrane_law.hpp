#pragma once
// Two-dimensional elastic laws of thin membranes: principal tensions from principal stretches
// (dissertation Table 2.2, after Barthès-Biesel, Diaz & Dhenin 2002 [BarthesBiesel2002]).
// Tensions are in units of G_s; stretches are dimensionless.
#include <string>

#include "core/names.hpp"

namespace vekta::mechanics {

/// The membrane laws of `[cell] law`.
enum class LawKind { skalak, neo_hookean, mooney_rivlin };
inline constexpr auto kLawNames =
    names::table<LawKind>({{LawKind::skalak, "skalak"},
                           {LawKind::neo_hookean, "neo_hookean"},
                           {LawKind::mooney_rivlin, "mooney_rivlin"}});
inline std::string to_string(LawKind k) {
  return std::string(names::name_of(kLawNames, k));
}

/// Principal tensions tau_1^P, tau_2^P (units of G_s), along the principal stretch directions.
/// How the prestress α of the area control enters the tensions.
///   stretch: both principal stretches are multiplied by (1 + α) before the law (dissertation
///            §6.2, after Lac et al.): the network is pre-stretched by α, where a strain-hardening
///            law is stiffer in shear (α ≈ 0.1 at Ca 1.5 with Skalak C = 1 lowers D_xy mean from
///            the incompressible membrane's 0.231 to 0.175; docs/validation.md, "Area
///            incompressibility");
///   tension: α is an isotropic tension in units of G_s added to the law's, τ = τ(λ) + α P: the
///            Lagrange multiplier of a global area constraint, which leaves the law's shear
///            response as it is.
enum class PrestressForm { stretch, tension };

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
  MembraneLaw(LawKind kind, double parameter);  // throws std::invalid_argument
  LawKind kind() const { return kind_; }
  double parameter() const { return parameter_; }
  PrincipalTensions tensions(double l1, double l2) const;

 private:
  LawKind kind_;
  double parameter_;
};

}  // namespace vekta::mechanics
