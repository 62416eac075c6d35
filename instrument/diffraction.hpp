#pragma once
// The ektacytometer's reading: Fraunhofer diffraction of projected cell silhouettes. The far
// field of an opaque cell is |F[silhouette]|² (Babinet; Born & Wolf §8.3), summed incoherently
// over the cells (phases) in the beam. An ellipse fitted to an iso-intensity contour gives the
// pattern's axes, which are inverse to the cell's: EI = (A - B)/(A + B), A and B cell-space.
#include <array>
#include <vector>

namespace vekta::instrument {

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
Mask rasterise_polygon(int n, double pixel_um, const std::vector<std::array<double, 2>>& vertices_um,
                       int supersample = 4);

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

struct DiffractionOptions {
  int padding = 4;     // zero-padding factor N/n (frequency resolution)
  double level = 0.5;  // iso-intensity contour, as a fraction of the central peak
  int rays = 360;      // contour points on rays over [0, π) (the pattern is centrosymmetric)
};

/// The ellipse fitted to the iso-intensity contour, expressed in cell space.
struct DiffractionEllipse {
  double A = 0.0;          // cell-space semi-axis nearer to x (arbitrary common scale)
  double B = 0.0;          // the other cell-space semi-axis
  double angle_rad = 0.0;  // direction of the A axis, from x, in (-π/2, π/2]
  double EI = 0.0;         // (A - B)/(A + B)
};

/// Contour points k(θ) with I(k) = level I(0) on rays, then a least-squares centred conic
/// q11 kx² + 2 q12 kx ky + q22 ky² = 1; the cell-space axes are ∝ sqrt(eig Q) (the pattern
/// semi-axes are 1/sqrt(eig Q)).
DiffractionEllipse fit_diffraction_ellipse(const DiffractionPattern& pattern,
                                           const DiffractionOptions& options = {});

/// EI the ektacytometer reads from the incoherent sum of the masks' patterns.
double diffraction_ei(const std::vector<Mask>& masks, const DiffractionOptions& options = {});

}  // namespace vekta::instrument
