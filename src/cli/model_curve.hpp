#pragma once
// D_xy(Ca) of a curve file written by `vekta protocol`, as a fit model.
#include <string>
#include <vector>

#include "instrument/curve_csv.hpp"
#include "instrument/fit.hpp"

namespace vekta::cli {

struct ModelFromFile {
  instrument::ModelCurve curve;
  double length_um;  // l of Ca = l σ / G_s
  std::string file;  // the curve file it was read from
};

/// The converged cases of the curve file (one geometry), interpolated as `interpolant` says;
/// InputError if fewer than two.
ModelFromFile read_model_curve(const std::string& path, instrument::ModelInterpolant interpolant =
                                                            instrument::ModelInterpolant::spline);

/// The project's data folder: $VEKTA_DATA_DIR when set, else the source tree's data/.
std::string data_dir();

/// The shipped master curve (data/model/, data/SOURCES.md) of a geometry ("normal" or
/// "swollen") at viscosity ratio `lambda`: data/model/<geometry>_lambda<lambda>.curve.h5, a curve
/// file of `vekta protocol` (protocols/master/). InputError naming `key` (the option that chose
/// it) and listing the shipped curves when there is none.
std::string master_curve_path(const std::string& geometry, double lambda, const std::string& key);

/// One simulated EI curve of a curve file: the converged cases of one (geometry, G_s), read as
/// the instrument would report them, at the protocol's stresses (CSV line = case row + 1).
struct SimulatedCurves {
  std::string geometry;
  double G_s_uN_per_m = 0.0;
  instrument::MeasuredCurve D_xy_mean;       // time-averaged D_xy
  instrument::MeasuredCurve EI_diffraction;  // the simulated diffraction EI
};

/// The simulated curves of a curve file with at least two converged cases each; empty when the
/// file has no /curve/shear_stress_Pa (a model table without stresses).
std::vector<SimulatedCurves> read_simulated_curves(const std::string& path);

/// Whether a point's stress lies in the fitting window [lo, hi] Pa.
inline bool in_window(const instrument::CurvePoint& p, double lo, double hi) {
  return p.shear_stress_Pa >= lo && p.shear_stress_Pa <= hi;
}

/// The points of `all` in the fitting window [lo, hi] Pa (`--stress-range` of `vekta fit` and
/// `vekta plot`). InputError naming `path` and --stress-range unless 0 <= lo < hi and at least
/// two points lie in it.
instrument::MeasuredCurve fitting_window(const instrument::MeasuredCurve& all, double lo, double hi,
                                         const std::string& path);

}  // namespace vekta::cli
