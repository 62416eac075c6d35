#pragma once
// The rheoscope (Dobbe et al. 2002): a microscope looking along the velocity gradient at cells
// in shear; each cell is seen once, at a random phase of its steady oscillation, and its D_xy
// is read from the ellipse of its silhouette (docs/method.md §9). A population may mix
// G_s values (lognormal) and geometries.
#include <cstdint>
#include <vector>

#include "instrument/diffraction.hpp"

namespace vekta::instrument {

/// D = (A - B)/(A + B) of the ellipse with the silhouette's second moments (the coverage-
/// weighted covariance of the pixel centres): A, B ∝ sqrt of its eigenvalues.
double silhouette_deformation(const optics::Mask& mask);

/// K equal-probability nodes of the lognormal distribution with the given mean and coefficient
/// of variation: exp(μ + s Φ⁻¹((k + 1/2)/K)), s² = ln(1 + cv²), μ = ln(mean) - s²/2. cv = 0 or
/// K = 1 gives the mean itself (the median would be exp(μ)).
std::vector<double> lognormal_nodes(double mean, double cv, int K);

/// One kind of cell at one shear stress: the silhouette D_xy of the frames that sample one whole
/// period of its steady oscillation uniformly in time.
struct RheoscopeStratum {
  bool swollen = false;
  std::vector<double> frame_D_xy;
};

struct RheoscopeDistribution {
  int cells = 0;
  double mean = 0, sd = 0;    // sample mean and SD (n - 1) of the cells' D_xy
  double p025 = 0, p975 = 0;  // sample 2.5th and 97.5th percentiles
  double min = 0, max = 0;
  std::vector<double> bin_edges;  // histogram: width 0.01, covering [min, max]
  std::vector<int> counts;
  std::vector<double> samples;  // the cells' D_xy, in drawing order
};

/// Draws `cells` cells: swollen with probability swollen_fraction, else normal; the stratum
/// uniformly among those of that geometry (the equal-probability G_s nodes); the phase
/// uniformly in time, i.e. a uniformly chosen frame of the stratum. Deterministic for a seed
/// (its own 64-bit generator, not the implementation-defined std distributions). Throws
/// std::invalid_argument when a geometry that can be drawn has no stratum or no frames.
RheoscopeDistribution sample_rheoscope(const std::vector<RheoscopeStratum>& strata, int cells,
                                       double swollen_fraction, std::uint64_t seed);

}  // namespace vekta::instrument
