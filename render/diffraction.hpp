#pragma once
// Fraunhofer diffraction of a silhouette: the far-field intensity of an opaque screen is
// |F[aperture]|^2 (Babinet: the complementary aperture has the same pattern off axis), with F
// the 2-D Fourier transform (Born & Wolf, §8.3). Computed with FFTW3.
#include <vector>

#include "render/image.hpp"

namespace vekta::render {

/// Intensity |F[mask]|^2 / max on an n x n grid (n a power of two), zero frequency at
/// (n/2, n/2); `mask` is row-major coverage in [0, 1], shape [n, n].
std::vector<double> fraunhofer_intensity(const std::vector<double>& mask, int n);

/// Greyscale picture of the central `crop` x `crop` frequencies of `intensity` (n x n), log10
/// scaled over `decades` decades and resampled bilinearly to width x height.
Image log_intensity_image(const std::vector<double>& intensity, int n, int crop, int width,
                          int height, double decades);

}  // namespace vekta::render
