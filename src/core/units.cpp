#include "core/units.hpp"

#include <stdexcept>

namespace vekta::units {

ErythrocyteLength erythrocyte_length_from_name(const std::string& name) {
  if (name == "a_eq") return ErythrocyteLength::a_eq;
  if (name == "R0") return ErythrocyteLength::R0;
  throw std::invalid_argument("expected \"a_eq\" or \"R0\"");
}

std::string to_string(ErythrocyteLength l) { return l == ErythrocyteLength::a_eq ? "a_eq" : "R0"; }

}  // namespace vekta::units
