#pragma once
#include <stdexcept>

namespace vekta::render {

/// The picture cannot be made on this machine: no OSMesa context, a shader that does not
/// compile, a missing font file. The message says which; `vekta render` exits with code 1.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace vekta::render
