#pragma once
// Every test tolerance in one place, with the reason for it (style.md §7).

namespace vekta::tol {

/// Quadrature nodes and weights against their defining identities: a few ulps times N.
inline constexpr double kQuadrature = 1e-14;
/// Exactness of a rule on a monomial of allowed degree, relative to the exact moment.
inline constexpr double kExactness = 1e-13;
/// Spectral differentiation of a polynomial of degree < N: round-off grows like N^2 eps.
inline constexpr double kPolyDerivative = 1e-11;
/// Evans-Fung area and volume at N_E = 10, N_B = 12 against independent 1-D quadrature
/// (validation.md §A): the target.
inline constexpr double kErythrocyteRelative = 1e-6;
/// Equivalent ellipsoid of an exact ellipsoid at N_B = 16: spectrally converged quadrature.
inline constexpr double kEllipsoidExact = 1e-10;

}  // namespace vekta::tol
