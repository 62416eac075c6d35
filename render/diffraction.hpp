#pragma once
// The diffraction view's picture of a Fraunhofer pattern (optics/fraunhofer.hpp computes it,
// for this view and for the ektacytometer's reading alike).
#include <vector>

#include "render/image.hpp"

namespace vekta::render {

/// Greyscale picture of the central `crop` x `crop` frequencies of `intensity` (n x n), log10
/// scaled over `decades` decades and resampled bilinearly to width x height.
Image log_intensity_image(const std::vector<double>& intensity, int n, int crop, int width,
                          int height, double decades);

}  // namespace vekta::render
