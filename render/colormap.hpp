#pragma once
// Perceptually uniform colour map for scalar surface fields.
#include <vector>

#include "render/image.hpp"

namespace vekta::render {

/// viridis(t), t in [0, 1] (clamped): the perceptually uniform map of van der Walt & Smith
/// (matplotlib 2.0 default, CC0), as linear interpolation between 33 equally spaced samples of
/// its 256-entry table; the largest deviation from the table is 1.6/255.
Color viridis(double t);

/// `n` samples of viridis at t_k = k / (n - 1), for a texture lookup table.
std::vector<Color> viridis_table(int n);

/// Linear map of a field range onto [0, 1]; a degenerate range maps everything to ½.
struct ValueRange {
  double lo = 0.0, hi = 1.0;
  double normalise(double v) const;
};

}  // namespace vekta::render
