#include "mechanics/membrane_law.hpp"

#include <stdexcept>
#include <string>

namespace vekta::mechanics {

namespace {

// Table 2.2 gives tau_1; tau_2 follows by exchanging l1 and l2.
double neo_hookean_t1(double l1, double l2) {
  const double js = l1 * l2;
  return (l1 * l1 - 1.0 / (js * js)) / js;
}

double skalak_t1(double l1, double l2, double C) {
  return (l1 / l2) * (l1 * l1 - 1.0 + C * l2 * l2 * (l1 * l1 * l2 * l2 - 1.0));
}

double mooney_rivlin_t1(double l1, double l2, double psi) {
  return neo_hookean_t1(l1, l2) * (psi + l2 * l2 * (1.0 - psi));
}

}  // namespace

PrincipalTensions neo_hookean_tensions(double l1, double l2) {
  return {neo_hookean_t1(l1, l2), neo_hookean_t1(l2, l1)};
}

PrincipalTensions skalak_tensions(double l1, double l2, double C) {
  return {skalak_t1(l1, l2, C), skalak_t1(l2, l1, C)};
}

PrincipalTensions mooney_rivlin_tensions(double l1, double l2, double psi) {
  return {mooney_rivlin_t1(l1, l2, psi), mooney_rivlin_t1(l2, l1, psi)};
}

MembraneLaw::MembraneLaw(LawKind kind, double parameter) : kind_(kind), parameter_(parameter) {
  if (kind == LawKind::skalak && !(parameter >= 0.0))
    throw std::invalid_argument("MembraneLaw: Skalak C must be >= 0, got " +
                                std::to_string(parameter));
  if (kind == LawKind::mooney_rivlin && !(parameter >= 0.0 && parameter <= 1.0))
    throw std::invalid_argument("MembraneLaw: Mooney-Rivlin Psi must be in [0, 1], got " +
                                std::to_string(parameter));
}

PrincipalTensions MembraneLaw::tensions(double l1, double l2) const {
  switch (kind_) {
    case LawKind::skalak:
      return skalak_tensions(l1, l2, parameter_);
    case LawKind::neo_hookean:
      return neo_hookean_tensions(l1, l2);
    case LawKind::mooney_rivlin:
      return mooney_rivlin_tensions(l1, l2, parameter_);
  }
  throw std::logic_error("MembraneLaw: unknown law kind");
}

}  // namespace vekta::mechanics
