#pragma once
// The curve file of `vekta protocol` (docs/results-format.md: /protocol/text, /curve/*) read back
// per case, with the path of each case's own results file.
#include <string>
#include <vector>

#include "instrument/curve_table.hpp"
#include "instrument/protocol_config.hpp"

namespace vekta::cli {

struct CurveCase {
  instrument::Case c;        // the protocol's case (physical and dimensionless)
  instrument::CurveRow row;  // its row of the curve table
  std::string run_file;      // CURVE.h5.cases/case_NNN.h5
  bool converged() const { return row.converged != 0.0; }
};

struct CurveFile {
  std::string path;
  instrument::ProtocolConfig protocol;
  std::vector<CurveCase> cases;  // in the protocol's case order
};

/// Reads a curve file; throws InputError naming the file and dataset when it is not one, or
/// when its table does not match the protocol it stores.
CurveFile read_curve_file(const std::string& path);

/// The results file of case `index` of the curve file `curve_path` (the naming of
/// instrument::run_protocol: CURVE.h5.cases/case_NNN.h5).
std::string case_run_file(const std::string& curve_path, int index);

}  // namespace vekta::cli
