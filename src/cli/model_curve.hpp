#pragma once
// D_xy(Ca) of a curve file written by `vekta protocol`, as a fit model.
#include <string>

#include "instrument/fit.hpp"

namespace vekta::cli {

struct ModelFromFile {
  instrument::ModelCurve curve;
  double length_um;   // l of Ca = l σ / G_s
  std::string file;   // the curve file it was read from
};

/// The converged cases of the curve file (one geometry); InputError if fewer than two.
ModelFromFile read_model_curve(const std::string& path);

}  // namespace vekta::cli
