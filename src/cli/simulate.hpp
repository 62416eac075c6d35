#pragma once
#include <string>

namespace vekta::cli {

struct SimulateOptions {
  std::string scene_path;
  std::string output_path = "run.h5";
  bool json = false;
  bool quiet = false;
};

/// `vekta simulate`: returns the process exit code; throws InputError / NumericalError.
int run_simulate(const SimulateOptions& opt);

}  // namespace vekta::cli
