#pragma once
// Fitting a convergence rate: err ~ C 10^{-rate * N}, by least squares on log10(err).
#include <cmath>
#include <vector>

namespace vekta::testing {

/// Decades of error gained per unit of `n`, fitted over points with err > floor.
inline double fitted_decay_rate(const std::vector<double>& n, const std::vector<double>& err,
                                double floor = 0.0) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int m = 0;
  for (size_t i = 0; i < n.size(); ++i) {
    if (!(err[i] > floor)) continue;
    const double y = std::log10(err[i]);
    sx += n[i];
    sy += y;
    sxx += n[i] * n[i];
    sxy += n[i] * y;
    ++m;
  }
  if (m < 3) return NAN;
  return -(m * sxy - sx * sy) / (m * sxx - sx * sx);
}

}  // namespace vekta::testing
