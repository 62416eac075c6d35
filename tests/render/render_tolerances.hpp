#pragma once
// Tolerances of the rendering tests, each named, with the reason for its value.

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
/// viridis at t = 0 and 1 against the first and last entries of its table (render/colormap.cpp):
/// interpolation weights 0 and 1, round-off (measured 0).
inline constexpr double kViridisTableEnd = 1e-12;
/// viridis at t = 2, clamped to 1, against t = 1: the same computation (measured 0).
inline constexpr double kViridisClamp = 1e-15;

}  // namespace vekta::tol::render
