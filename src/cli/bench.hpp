#pragma once
#include <string>

namespace vekta::cli {

struct BenchOptions {
  std::string bench_path;  // bench file (TOML): a scene, a reference and settings
  std::string csv_path = "bench.csv";
  std::string png_path;  // optional: error against wall time (gnuplot)
  bool json = false;
  bool quiet = false;
};

/// `vekta bench`: runs one scene at several (N_E, N_B, scheme, Δt or tolerance) settings and at
/// a high-resolution reference, and reports wall time against the error of D at t_end (and, for
/// runs that reach a periodic steady state, of the time-averaged D_xy and the period Π).
/// A setting with `measure_steps > 0` (fixed-step RK4 only) is timed over that many steps and
/// its wall time extrapolated to the whole run; its error is then not measured (left empty).
int run_bench_command(const BenchOptions& opt);

}  // namespace vekta::cli
