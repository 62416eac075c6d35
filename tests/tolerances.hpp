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
/// (docs/validation.md §A): the target.
inline constexpr double kErythrocyteRelative = 1e-6;
/// Equivalent ellipsoid of an exact ellipsoid at N_B = 16: spectrally converged quadrature.
inline constexpr double kEllipsoidExact = 1e-10;
/// Interpolating N_B = 6 to 10 and back: the degree-5 interpolant is moved exactly, so only the
/// round-off of two interpolation matrices (entries O(1), sums of 10 terms) remains (9e-16).
inline constexpr double kRefineRoundTrip = 1e-14;
/// Area and volume of the N_B = 8 cell integrated by its own rule and, refined, by N_B = 12's:
/// one surface, two converged rules (measured 6e-10 and 7e-16).
inline constexpr double kRefineSameSurface = 1e-8;
/// Node positions of the N_B = 8 interpolant of the cell against the exact cell at the N_B = 12
/// nodes (a_eq units): N_B = 8's interpolation error on the rim (measured 5.2e-4).
inline constexpr double kRefineInterpolation = 1e-3;
/// Volume of the refined N_B = 8 cell against the exact cell's on N_B = 12 (measured 1.1e-7).
inline constexpr double kRefineExactVolume = 5e-7;

}  // namespace vekta::tol

// ---- mechanics (src/mechanics) ----
namespace vekta::tol {

/// Bisection for the uniaxial λ2 runs to round-off; the tensions it gives are O(1).
inline constexpr double kBisection = 1e-12;
/// docs/validation.md §C prints 4 decimals: agreement within half a unit of the last digit.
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

namespace vekta::tol {

/// Zeros of P_n^{(2,2)} from the Golub-Welsch eigenproblem, n <= 21: residual relative to
/// max |C_n^{(5/2)}|, a few ulps times the derivative's condition.
inline constexpr double kJacobiZeros = 1e-12;
/// The Hermite-like operator against eq. 3.10 and on polynomials of degree N_B - 1, N_B <= 25:
/// an LU solve of the N_B x N_B collocation system, round-off amplified by the GLL derivative.
inline constexpr double kHermiteOperator = 1e-11;

}  // namespace vekta::tol

namespace vekta::tol {

/// Both Hermite passes with compatible data (derivatives of one polynomial), N_B = 12.
inline constexpr double kHermitePasses = 1e-12;
/// Coincident positions after smoothing: the same operations on identical data, round-off.
inline constexpr double kSmoothedPosition = 1e-14;
/// Normals at element corners after smoothing: all corner tangents come from one averaged A;
/// measured <= 2e-13 for N_B >= 10, 1.6e-10 on the smooth shape at N_B = 8.
inline constexpr double kSmoothedCornerNormal = 1e-9;
/// Edge-normal mismatch of a smooth shape, before / after: measured 2.9x (N_E=10, N_B=16) to 30x.
inline constexpr double kSmoothNormalReduction = 2.0;
/// Second application / first application of the smoothing on a smooth shape: measured < 0.3.
inline constexpr double kSmoothSecondChangeRatio = 3.0;
/// Change of a smooth shape by smoothing at N_B = 12: the truncation level; measured 6e-9..9e-9.
inline constexpr double kSmoothChangeNB12 = 3e-8;
/// Its decay with N_B (8..16), decades per point: measured 0.70 on N_E = 6, 10, 14.
inline constexpr double kSmoothChangeRate = 0.5;
/// Relative change of a smooth membrane load by load smoothing at N_B = 12 (truncation level):
/// measured 1.3e-5..1.7e-5, the size of the unsmoothed load's own coincident mismatch.
inline constexpr double kSmoothLoadChangeNB12 = 1e-4;

}  // namespace vekta::tol

// --- Stokes boundary integral solver (tests/stokes) -------------------------------------------
namespace vekta::tol {
/// Regular GL quadrature (M = 16, N_E = 6, N_B = 12 sphere) of ∮T·n and ∮S about an interior
/// point: smooth integrands, converged to round-off times the kernel size.
inline constexpr double kStokesKernelQuadrature = 1e-9;
/// Rigid translation and rotation of a sphere (N_E = 10, N_B = 10), relative to max |u|:
/// the double-layer identity for rigid motion holds to the Duffy/near-field quadrature error.
inline constexpr double kStokesRigidMotion = 1e-5;
/// Single-layer identities on the sphere (uniform normal load, rigid-sphere traction), N_E = 10,
/// N_B = 10, relative to the velocity scale: bounded by the Duffy quadrature of the self and
/// edge-neighbour elements at the default orders (radial 10, angular 6), measured 2e-5 (normal
/// load) and 3e-5..1.6e-4 (traction; the error of the rhs is amplified by the double-layer
/// solve at λ = 0.1).
inline constexpr double kStokesSingleLayer = 3e-4;
/// Eshelby surface velocity of a spherical drop in a linear flow, N_E = 10, N_B = 10.
inline constexpr double kStokesEshelby = 1e-4;
/// Rigid motion of the (2,1,0.5) ellipsoid, N_E = 10, N_B = 12 (curvature up to 8 at the tips).
inline constexpr double kStokesEllipsoidRigid = 1e-4;
}  // namespace vekta::tol
namespace vekta::tol {
/// Fitted exponential decay (decades per unit N_B, N_B = 4..9) of the Eshelby error at λ = 5:
/// set below the measured rates (see tests/stokes/test_bie_convergence.cpp output) so that a
/// loss of spectral accuracy (e.g. algebraic singular quadrature) fails.
// Deflated vs plain BIE solution of one erythrocyte problem at (10,8): they differ by the
// discrete flux error (measured 1e-4 level at lambda = 0.1, test_bie_deflation.cpp).
inline constexpr double kStokesDeflationChange = 2e-3;
inline constexpr double kStokesDecayRate = 0.5;
/// An invariant shape restricted to its representatives and expanded again: the sign flips
/// are exact, so only the round-off of the placed shape's mirror images remains (~1e-16).
inline constexpr double kSymmetryShape = 1e-13;
/// The reduced (symmetric) solve against the full one with the same near field, both at a
/// GMRES tolerance of 1e-14: the same discrete equations summed in another order.
inline constexpr double kSymmetrySolve = 1e-12;
}  // namespace vekta::tol

// ---- singular quadrature (stokes/duffy_rule.hpp; issue 12) ----
namespace vekta::tol {

/// ∫∫ 1 and ∫∫ exp(0.7ξ) cos(0.4η) over the square by the sized Duffy rule about every node,
/// N_B = 4..16 (relative): the sinh map is not polynomial-exact in t. Measured 1.3e-9 at N_B = 4
/// (the smooth one; area 4e-14), <= 4e-14 for N_B >= 8.
inline constexpr double kDuffyArea = 1e-8;

}  // namespace vekta::tol

// ---- a refined restart (tests/dynamics/test_refined_restart.cpp) ----
namespace vekta::tol {

/// D at t = 0.4 of a capsule run refined from (6,8) to (6,10) at t = 0.2, against the run on
/// (6,10) throughout: the (6,8) discretisation error of the first half (measured 4.8e-8; the
/// run that stays on (6,8) is 3.4e-7 off).
inline constexpr double kRefinedRestartD = 2e-7;
/// The same two runs' node positions (radius units; measured 2.1e-5: mostly along the surface,
/// where the material points drift as the membrane tank-treads).
inline constexpr double kRefinedRestartNodes = 1e-4;

}  // namespace vekta::tol

// ---- dynamics validation with the sized Duffy rule (tests/dynamics/validate_capsule.cpp) ----
namespace vekta::tol {

/// SpectralConvergence: fitted decay of the error in D(0.15) with N_B, over the errors above
/// kSpectralReferenceLevel; measured 1.10 decades per N_B (N_B = 6, 8, 10: 6.8e-5, 2.7e-7,
/// 2.6e-9) with the sized Duffy rule.
inline constexpr double kSpectralConvergenceRate = 0.8;
/// The N_B = 16 reference's own level in D(0.15) (RK4 round-off over 300 steps): N_B = 12 and 14
/// measured 1.3e-12 and 1.6e-12 from it.
inline constexpr double kSpectralReferenceLevel = 1e-11;
/// |dV/dt| / V of the neo-Hookean Ca 0.2 extension at (6,10), adaptive 1e-6, slope over t = 4-8:
/// measured 1.2e-6 with the sized Duffy rule (10 x 6 rule: 5.7e-4, 20 x 12: 3.5e-5).
inline constexpr double kVolumeLeakRate = 1e-5;

}  // namespace vekta::tol

// ---- optics (src/optics) ----
namespace vekta::tol {

/// An FFT of n² terms against the direct sum, relative to the peak: round-off of O(log n)
/// butterflies against O(n²) terms, both a few ulps times n² at n = 12-16.
inline constexpr double kFourierRoundOff = 1e-12;

}  // namespace vekta::tol
