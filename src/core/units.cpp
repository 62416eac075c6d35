#include "core/units.hpp"

#include <stdexcept>

namespace vekta::units {}  // namespace vekta::units
