#pragma once
// The ektacytometer's reading: Fraunhofer diffraction of projected cell silhouettes. The far
// field of an opaque cell is |F[silhouette]|² (Babinet; Born & Wolf §8.3), summed incoherently
// over the cells (phases) in the beam. An ellipse fitted to an iso-intensity contour gives the
// pattern's axes, which are inverse to the cell's: EI = (A - B)/(A + B), A and B cell-space.
#include <vector>

#include "optics/fraunhofer.hpp"

namespace vekta::instrument {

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
DiffractionEllipse fit_diffraction_ellipse(const optics::DiffractionPattern& pattern,
                                           const DiffractionOptions& options = {});

/// EI the ektacytometer reads from the incoherent sum of the masks' patterns.
double diffraction_ei(const std::vector<optics::Mask>& masks,
                      const DiffractionOptions& options = {});

}  // namespace vekta::instrument
