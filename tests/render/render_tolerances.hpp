#pragma once
// Tolerances of the rendering tests, with the reason for each (style.md §7).

namespace vekta::tol::render {

/// Silhouette area against pi r^2: the target. The inscribed polygon of 24 cells per
/// element edge loses ~theta^2/6 ~ 1e-3 of the area, pixel coverage is 2x2 supersampled.
inline constexpr double kSilhouetteArea = 0.01;
/// Semi-axes from second moments of the coverage mask, relative: same budget.
inline constexpr double kSilhouetteAxes = 0.01;
/// An 8-bit colour channel after GL texture filtering and box downsampling: 2 levels.
inline constexpr double kColorChannel = 2.0 / 255.0;
/// Samples of a shared element edge seen from its two elements: round-off of the barycentric
/// interpolant at xi = +-1 on averaged nodes.
inline constexpr double kEdgeMismatch = 1e-12;

}  // namespace vekta::tol::render
