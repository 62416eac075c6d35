#pragma once
#include <nlohmann/json.hpp>
#include <string>

namespace vekta::cli {

struct FitOptions {
  std::string csv_path;
  std::string model_path;  // a curve file (HDF5) or a protocol (TOML) whose sweep is run/reused
  /// Without model_path: the shipped master curve of this geometry and viscosity ratio
  /// (data/model/, cli/model_curve.hpp).
  std::string geometry = "normal";
  double viscosity_ratio = 0.1;
  /// Fit only the points with stress in [stress_min, stress_max] (Pa); the others are listed
  /// as excluded. 0 and +inf: every point.
  double stress_min_Pa = 0.0, stress_max_Pa = 1e300;
  /// The model curve's interpolant in log Ca: "spline" (not-a-knot, Hyman-filtered) or "pchip".
  std::string interpolant = "spline";
  bool per_point = false;
  bool lb = false;  // EI_max and SS½ (Lineweaver-Burk) in the text output
  bool json = false;
  bool quiet = false;
};

/// The JSON summary of `vekta fit` (docs/results-format.md, "vekta fit"): with a model, the G_s
/// fit, its residuals and fitted curve (and `per_point` when asked); always `lorca_parameters`, the
/// Lineweaver-Burk EI_max and SS½ of the measured curve (every point) and of the model's simulated
/// curves.
nlohmann::json fit_summary(const FitOptions& opt);

/// The Lineweaver-Burk EI_max and SS½ of a curve file's simulated curves (D_xy_mean and
/// EI_diffraction of each geometry and G_s, at the protocol's stresses): the `model` array of
/// `lorca_parameters`.
nlohmann::json model_lorca_parameters(const std::string& curve_path);

/// `vekta fit`: fits G_s to a measured EI curve; returns the exit code.
int run_fit_command(const FitOptions& opt);

}  // namespace vekta::cli
