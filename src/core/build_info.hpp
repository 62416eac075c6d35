#pragma once
// The build's provenance: the version of the project (CMakeLists.txt) and the git commit of the
// source it was built from (cmake/BuildInfo.cmake, at every build). Every results file carries
// both as root attributes (io::stamp_provenance), and `vekta --version` prints them.
#include <string>

namespace vekta::build_info {

/// The project version, e.g. "0.1.0".
const char* version();

/// `git describe --always --dirty` of the source tree at build time, e.g. "3742794c0d1e" or
/// "3742794c0d1e-dirty"; "unknown" when the tree was not a git checkout.
const char* commit();

/// "vekta 0.1.0 (commit 3742794c0d1e)".
std::string describe();

}  // namespace vekta::build_info
