#include "core/build_info.hpp"

namespace vekta::build_info {

std::string describe() {
  return std::string("vekta ") + version() + " (commit " + commit() + ")";
}

}  // namespace vekta::build_info
