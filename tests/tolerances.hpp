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

// ---- mechanics (src/mechanics) ----
namespace vekta::tol {

/// Bisection for the uniaxial λ2 runs to round-off; the tensions it gives are O(1).
inline constexpr double kBisection = 1e-12;
/// validation.md §C prints 4 decimals: agreement within half a unit of the last digit.
inline constexpr double kPrintedDigits4 = 0.5e-4;

}  // namespace vekta::tol

namespace vekta::tol {

/// Laplace jump of a tensed sphere at N_B = 12 (N_E = 6, 10, 14), relative to 2T/R: limited
/// by the truncation error of the spectral sphere's second derivatives (the jump is 2HT);
/// measured 3.06e-5 (total) and 5.9e-6 (tangential part) on all three meshes.
inline constexpr double kLaplaceJumpNB12 = 1e-4;
/// Principal stretches of the spectral sphere at N_B = 12: first derivatives, measured < 1e-10.
inline constexpr double kStretchNB12 = 1e-9;
/// Exponential decay of the Laplace-jump error with N_B, decades per point, fitted above
/// kLaplaceFloor (round-off of two spectral differentiations).
/// Measured 0.49 decades per N_B over N_B = 5..17 (N_E = 6), as for the curvature.
inline constexpr double kLaplaceMinRate = 0.4;
inline constexpr double kLaplaceFloor = 1e-12;
/// Stretches of a rigidly moved reference: identical tangents up to rotation, round-off of
/// the 2x2 eigenproblem on skewed elements; measured 1.2e-13 (ellipsoid 2:1:0.5, N_E=10).
inline constexpr double kRigidStretch = 1e-12;
/// Load of a rigidly moved reference: tensions at round-off, differentiated spectrally
/// (~N_B² eps / element size); measured 4.3e-11.
inline constexpr double kRigidLoad = 2e-10;
/// Net force and torque of a deformed membrane relative to ∮|Δf| dS at N_E=10, N_B=14:
/// quadrature and truncation error of a smooth field; measured 1.1e-14 (force), 1.1e-15
/// (torque): the conservative form telescopes, up to the unsmoothed edge fluxes.
inline constexpr double kMembraneEquilibrium = 1e-8;

}  // namespace vekta::tol
