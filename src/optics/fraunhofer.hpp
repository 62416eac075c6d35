#pragma once
// Fraunhofer diffraction of silhouettes, for the ektacytometer's reading (instrument/) and the
// diffraction view (render/). The far field of an opaque screen is |F[aperture]|² (Babinet:
// the complementary aperture has the same pattern off axis; Born & Wolf §8.3), with F the 2-D
// Fourier transform, computed with FFTW3; several cells in the beam add incoherently.
#include <array>
#include <vector>

namespace vekta::optics {

/// A silhouette in the xy plane (x: flow direction): coverage in [0, 1], row-major, shape
/// [n, n], index [iy * n + ix]; pixel centres at x = (ix - n/2 + 1/2) pixel_um, likewise y.
struct Mask {
  int n = 0;
  double pixel_um = 0.0;
  std::vector<double> coverage;
};

/// The ellipse (x/a)² + (y/b)² <= 1 rotated by angle_rad (counter-clockwise from x), with
/// coverage from supersample² point samples per pixel.
Mask rasterise_ellipse(int n, double pixel_um, double a_um, double b_um, double angle_rad,
                       int supersample = 4);
/// The inside (even-odd rule) of a closed polygon, vertices [x, y] in µm, same sampling.
Mask rasterise_polygon(int n, double pixel_um,
                       const std::vector<std::array<double, 2>>& vertices_um, int supersample = 4);

/// Σ_masks |FFT(mask zero-padded to N = padding n)|², the r2c half plane: shape [N, N/2 + 1],
/// index [ky * (N/2 + 1) + kx], frequency bins of 1/(N pixel_um) cycles/µm.
class DiffractionPattern {
 public:
  DiffractionPattern(int N, std::vector<double> half_plane);
  int size() const { return N_; }
  /// Intensity at integer bins (kx, ky), each in (-N/2, N/2], by I(-k) = I(k).
  double at(int kx, int ky) const;
  /// Bilinear interpolation at fractional bins.
  double interpolate(double kx, double ky) const;
  double peak() const { return at(0, 0); }

 private:
  int N_;
  std::vector<double> half_;  // shape [N, N/2 + 1]
};

/// All masks must share n and pixel size (throws std::invalid_argument otherwise).
DiffractionPattern diffraction_pattern(const std::vector<Mask>& masks, int padding);

/// The pattern on the full n x n grid of a padding-1 transform, zero frequency at (n/2, n/2),
/// row-major [ky + n/2][kx + n/2], divided by its largest value: for pictures.
std::vector<double> centred_intensity(const DiffractionPattern& pattern);

}  // namespace vekta::optics
