#pragma once
#include <string>

namespace vekta::cli {

struct FitOptions {
  std::string csv_path;
  std::string model_path;  // a curve file (HDF5) or a protocol (TOML) whose sweep is run/reused
  bool per_point = false;
  bool json = false;
  bool quiet = false;
};

/// `vekta fit`: fits G_s to a measured EI curve; returns the exit code.
int run_fit_command(const FitOptions& opt);

}  // namespace vekta::cli
