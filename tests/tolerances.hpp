#pragma once
// Every test tolerance in one place, each named, with the reason for its value.

namespace vekta::tol {

/// Quadrature nodes and weights against their defining identities: a few ulps times N.
inline constexpr double kQuadrature = 1e-14;
/// Exactness of a rule on a monomial of allowed degree, relative to the exact moment.
inline constexpr double kExactness = 1e-13;
/// Spectral differentiation of a polynomial of degree < N: round-off grows like N^2 eps.
inline constexpr double kPolyDerivative = 1e-11;
/// Lagrange interpolation of a polynomial of degree < N at 37 points, N <= 25: round-off of
/// N-term sums (measured 1.8e-15).
inline constexpr double kPolyInterpolation = 1e-13;
/// GLL differentiation of the analytic exp(sin 2x) at N = 16: its truncation error after the
/// exponential decay from N = 6 (measured 7.7e-5).
inline constexpr double kAnalyticDerivativeN16 = 2e-4;
/// Evans-Fung area and volume at N_E = 10, N_B = 12 against independent 1-D quadrature
/// (docs/validation.md §A): the target.
inline constexpr double kErythrocyteRelative = 1e-6;
/// Equivalent ellipsoid of an exact ellipsoid at N_B = 18: spectrally converged quadrature.
inline constexpr double kEllipsoidExact = 1e-10;
/// Its inclination in degrees (the tilted (2, 1, 0.5) ellipsoid at N_B = 18): an eigenvector of
/// the converged moments, times 180/π (measured 2.1e-14).
inline constexpr double kEllipsoidAngleDeg = 1e-8;
/// Area of the unit sphere on the cube-sphere with one element split in three, N_B = 12:
/// converged quadrature of a smooth map (measured 1.4e-14).
inline constexpr double kSplitSphereArea = 1e-8;
/// Normals (n · x = 1), area, volume and second moment of the unit sphere at N_B = 14 on
/// N_E = 6, 10, 14: first derivatives and converged quadrature of a smooth map (measured
/// 6.9e-15, 8.9e-15, 2.7e-15, 3.6e-16).
inline constexpr double kSphereGeometryNB14 = 1e-9;
/// Its centroid: the nodes are symmetric about the origin, round-off (measured 2.3e-16).
inline constexpr double kSphereCentroid = 1e-12;
/// Mean and Gaussian curvature of the sphere of radius 2 at N_E = 10, N_B = 16: the truncation
/// error of the second derivatives (measured 4.4e-7 both).
inline constexpr double kSphereCurvatureNB16 = 1e-6;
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

/// The capsule stepping experiment (protocols/capsules/skalak_extension_stepping.toml, (10,10),
/// RKC 1e-6): D at the end of each Ca step on the way down against the way up, Ca 2-2.75. The
/// last 2 units of a 10-unit step still drift by up to 2e-5 per unit, so equilibrium is reached
/// to about 2e-4 (measured differences 1.0e-4 to 1.9e-4).
inline constexpr double kSteppingHysteresis = 5e-4;
/// Its volume error with the volume correction (measured 3.5e-5 at t = 130; 2 % without).
inline constexpr double kSteppingVolume = 1e-4;
/// Its median step in each Ca window: the session-4 code's step halved every ~2 units from Ca
/// 2.25 on, to 1.2e-4 (docs/validation.md §J); measured now 7.2e-3 to 1.8e-2.
inline constexpr double kSteppingMedianStep = 2e-3;

/// follow_centroid (tests/dynamics/test_follow_centroid.cpp), a capsule at x = 0.1 in planar
/// extension, (6,6), RK4 0.01 to t = 0.4: the fixed-flow centroid against 0.1 e^{0.4}
/// (measured 5e-12: RK4's error in e^{0.4}, the fore-aft symmetric shape moving with u∞(x_c));
inline constexpr double kFollowCentroidDrift = 1e-9;
/// the followed centroid against 0.1 (measured 4e-17);
inline constexpr double kFollowCentroidStill = 1e-12;
/// D of either against the centred capsule's: translation invariance, round-off (measured 0 and
/// 1.7e-16).
inline constexpr double kFollowCentroidShape = 1e-12;

}  // namespace vekta::tol

// ---- printed and quoted values (docs/validation.md, the dissertation) ----
namespace vekta::tol {

/// docs/validation.md §A and §C print 4 decimals: agreement within half a unit of the last digit.
inline constexpr double kPrintedDigits4 = 0.5e-4;
/// The same for 5 decimals (a_eq = 2.82154 µm, docs/validation.md §A).
inline constexpr double kPrintedDigits5 = 0.5e-5;
/// The same for 3 decimals: the swollen cell's 133.884 µm² and 116.565 µm³ (docs/validation.md
/// §A), the normal cell's reduced volume 0.644 (measured 4.4e-4 off: 0.64444).
inline constexpr double kPrintedDigits3 = 0.5e-3;
/// A value quoted to 2 decimals, within one unit of the last digit: L/R0 ≈ 1.11 and S/R0 ≈ 0.36
/// of the rest cell (1.1087, 0.3592), Ca ≈ 3.48 of 3 Pa (3.4834), the dissertation's D ≈ 0.14
/// (docs/validation.md §D: D(0.15) = 0.14226).
inline constexpr double kOneUnitIn2Decimals = 0.01;
/// a_eq = 2.82154 µm (5 decimals) read back from a results file: within one unit of the last
/// digit (measured 2.5e-6).
inline constexpr double kOneUnitIn5Decimals = 1e-5;

}  // namespace vekta::tol

// ---- mechanics (src/mechanics) ----
namespace vekta::tol {

/// Bisection for the uniaxial λ2 runs to round-off; the tensions it gives are O(1).
inline constexpr double kBisection = 1e-12;
/// Pointwise laws and kinematics on O(1) inputs (stretches of explicit tangents, A T = t,
/// Mooney-Rivlin at Ψ = 0 against neo-Hookean × λ2²): a few operations (measured <= 2.3e-16).
inline constexpr double kPointwiseRoundOff = 1e-15;
/// Eigenpairs of V² = A Aᵀ from the 2x2 eigenproblem, residual against V² itself: round-off of
/// the 3x3 products of O(1) entries (measured 3.8e-16).
inline constexpr double kStretchEigenpair = 1e-14;
/// Tension tensor T (I - n n) of equal stretches 1.5 (Skalak C = 1, T = 10.4): round-off of
/// the O(T) entries (measured 0).
inline constexpr double kIsotropicTension = 1e-13;
/// Tension / e at an isotropic strain e = 1e-7 against the linearised modulus: the second-order
/// term (1 + 14C) e (measured 1.5e-6 at C = 1, 1.4e-5 at C = 10, 2.1e-6 neo-Hookean).
inline constexpr double kLinearisedModulus = 1e-4;
/// <v, dF[w]> against <w, dF[v]> (relative), both by central differences at eps = 1e-5: O(eps²)
/// truncation and round-off / eps of the nodal work (measured 3.8e-10).
inline constexpr double kStiffnessSymmetry = 1e-7;
/// Energy and nodal force of the hinge penalty measured from the reference, after a rigid
/// rotation of it: round-off of the rotated normals (measured 6.9e-29 and 4.4e-14).
inline constexpr double kRotatedHingeEnergy = 1e-26;
inline constexpr double kRotatedHingeForce = 1e-12;
/// The bending force against central differences of its energy (h = 1e-6), relative to the
/// largest force: O(h²) and round-off / h.
inline constexpr double kBendingGradient = 1e-6;
/// Bending energy and force of the reference shape after a rigid motion: round-off of the
/// rotated second derivatives.
inline constexpr double kRigidBendingEnergy = 1e-24;
inline constexpr double kRigidBendingForce = 1e-11;
/// Net force and torque of the bending force relative to its largest nodal value: round-off.
inline constexpr double kBendingBalance = 1e-11;
/// Bending energy of an inflated sphere at N_E = 6, N_B = 10-14, against 8πκ(R - 1)²: the
/// interpolation error of the sphere's director derivatives.
inline constexpr double kSphereBending = 1e-4;
/// Largest error of its nodal bending load against the pressure 4κ(R - 1)/R² at (6,14), relative
/// to it: the weak-form load's convergence at element corners (measured 3.0e-3).
inline constexpr double kSpherePressure = 1e-2;
/// The hinge force against central differences of the energy (h = 1e-6), relative to the
/// largest force: O(h²) and round-off / h (measured <= 3.8e-10).
inline constexpr double kHingeGradient = 1e-6;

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
/// The two zeros of P_2^{(2,2)}, ±1/√7, from the 2x2 eigenproblem: a few ulps (measured 1.1e-16).
inline constexpr double kJacobiTwoPoint = 1e-15;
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
/// True relative residual of GMRES on the 12x12 test matrix (I plus a small perturbation):
/// a full cycle to 1e-12 (measured 2.0e-16), one iteration with the exact LU preconditioner
/// (round-off of the LU solve, measured 1.3e-16), restarts of 3 to 1e-10 (measured 8.5e-11).
inline constexpr double kGmresFullCycle = 1e-11;
inline constexpr double kGmresExactPreconditioner = 1e-13;
inline constexpr double kGmresRestarted = 1e-9;
/// A paired evaluation (two densities at once) against two single ones where the same products
/// are summed in the same order, off the AVX-512 path (the compiler's own vectorisation of each
/// loop may differ): a few ulps of the largest value.
inline constexpr double kPairedRoundOff = 1e-13;
/// The fused response solve against the sequential one a step later, where the pair refreshes
/// its preconditioner on the larger count of the pair before and the sequential solves on the
/// second's: two GMRES solutions of the same system to the default relative tolerance 1e-9,
/// relative to max |u|.
inline constexpr double kFusedAfterRefresh = 1e-8;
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
/// The smallest tension that the normal erythrocyte's (10,6) rest shape, interpolated to (10,8),
/// shows against the (10,8) rest shape: the spurious load that moving the displacement removes
/// (measured below; a lower bound, so the test shows the effect is there to remove).
inline constexpr double kRefinedRestSpuriousTension = 1e-3;
/// The tension of that rest shape moved by its displacement: the finer rest shape itself, whose
/// stretches are 1 to round-off (units of G_s).
inline constexpr double kRestTension = 1e-12;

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

// ---- steady-state analysis (tests/analysis/test_oscillation.cpp) ----
// The synthetic records are sampled at Δt = 0.01, commensurate with their periods.
namespace vekta::tol {

/// Period from the parabola-refined maxima of L, 850 samples per period: the vertex of a sampled
/// sine is off by at most 1.4e-7 (computed over the sample offsets); measured 6.4e-14.
inline constexpr double kRefinedPeriod = 1e-4;
/// Phase lag of Φ behind L (a fraction of the period) from the same refined maxima (measured
/// 5.8e-14).
inline constexpr double kPhaseLag = 1e-3;
/// Means of D_xy and L over the last period (trapezoid, ends interpolated): measured 4.4e-16.
inline constexpr double kWindowMean = 1e-5;
/// Min, max and range of D_xy from its samples: a sample misses the peak of A sin by at most
/// A (1 - cos(π Δt / P)) = 4.1e-7 at A = 0.06 (measured 4.1e-7, the range 8.2e-7).
inline constexpr double kSampledExtremum = 1e-5;
/// The mean of Φ in degrees over the same window (measured 8.9e-15).
inline constexpr double kWindowMeanDeg = 1e-4;
/// Amplitude of Φ in degrees from its samples: A (1 - cos(π Δt / P)) again, 2.7e-5 at A = 4°
/// and 3.4e-6 at 0.5° (measured the same).
inline constexpr double kSampledAmplitudeDeg = 1e-4;
/// Tank-treading frequency from the unwrapped marker angle, which is linear in t: round-off
/// (measured 2.8e-16).
inline constexpr double kTankTreadingFrequency = 1e-6;
/// 5th percentile of D_xy over the window (time-weighted sample intervals): quantised by the
/// change of D_xy per sample there, 6.9e-5 (measured 1.7e-5).
inline constexpr double kWindowPercentile = 2e-3;
/// Period of a turn-over record from its wrap times, the midpoints of the sample step where Φ
/// jumps: each within Δt/2 of the turn-over, so the period within one step, 0.01, and 10 %
/// (measured 5.7e-14).
inline constexpr double kWrapPeriod = 0.011;
/// The same for the intermittent cycle of 13, bounded by two sample steps (measured 2.6e-12).
inline constexpr double kIntermittentPeriod = 0.02;
/// Mean of D_xy = 0.2 + A cos between wrap times: each end within Δt/2 moves it by at most
/// A Δt / P (1.7e-4 tumbling, 3.8e-5 intermittent); measured 5.8e-15.
inline constexpr double kWrapWindowMean = 1e-3;
/// Periods in the detector tests (the swing after turn-overs, L with a shoulder, maxima 6 then
/// 9 apart): they test which maxima are taken, a wrong one being off by O(1) (the shoulder gave
/// 3.6 against 8.3), not the refinement (vertex error <= 6.2e-7 at P = 4); measured <= 2.0e-11.
inline constexpr double kPeriodAfterTurnOvers = 0.01;
inline constexpr double kPeriodWithShoulder = 0.02;
inline constexpr double kPeriodOfUnequalMaxima = 0.05;
/// Trapezoid averages of data the rule integrates exactly (a constant signal; y = 2t on
/// non-uniform samples): round-off (measured 6.9e-16 and 0).
inline constexpr double kTrapezoidExact = 1e-12;
/// D_xy means of the section and the means tests, which end on the same last whole period: the
/// same sums (measured 0).
inline constexpr double kSameWindowMean = 1e-9;

}  // namespace vekta::tol

// ---- dynamics (tests/dynamics) ----
namespace vekta::tol {

/// L and volume of an unloaded sphere at rest after 20 steps: no load, no velocity (measured 0).
inline constexpr double kUnloadedSphere = 1e-14;
/// L, S and volume of the prestressed sphere at rest over t = 0.02: the BIE error at N_B = 8
/// gives |u| ~ 2e-6, ~4e-8 of displacement (measured 3.1e-11 in L and S, 9.1e-11 in volume).
inline constexpr double kPrestressedSphere = 1e-7;
/// Its centroid: the uniform load has no net force (measured 3.5e-17).
inline constexpr double kPrestressedCentroid = 1e-10;
/// L, S, area and volume errors of the rest erythrocyte over t = 0.1 with the hinge penalty off
/// or measured from rest: no load (measured 0).
inline constexpr double kRestErythrocyte = 1e-12;
/// Its L under the penalty measured from a flat edge, over t = 0.1 at (10,4): the relaxation of
/// the interpolant's edge kinks (docs/validation.md §E: 1.4e-4 over t = 1 at (10,6); measured
/// 2.5e-4).
inline constexpr double kFlatHingeRelaxation = 1e-3;
/// Its volume error with the volume correction: the time-integration error only (measured
/// 9.7e-13).
inline constexpr double kCorrectedVolume = 1e-9;
/// RKC (8 stages) on a stiff decay at 0.9 of its stability interval, error over unit time:
/// bounded and accurate (measured 2.7e-4; with 3 stages it exceeds 1).
inline constexpr double kRkcStiff = 1e-3;
/// D and L of a run resumed from its checkpoint against the uninterrupted run: the checkpoint
/// holds the state in full precision, so the same steps follow (measured 0).
inline constexpr double kCheckpointResume = 1e-13;
/// D(t)/t at t = 0.01 (Ca = 1, (6,6)) against Eshelby's 5/(2(2λ + 3)), relative: the O(t/Ca)
/// term and the mesh error; measured 3.2e-4, 8.7e-4, 5.2e-4 at λ = 0.1, 1, 5.
inline constexpr double kInitialDeformationRate = 0.02;
/// D at t = 0.2 with and without volume correction (ellipsoid, (6,6), λ = 0.1): the correction
/// removes a volume drift of 1.2e-5 and moves D by less (measured 1.8e-6).
inline constexpr double kVolumeCorrectionShape = 1e-3;
/// Mean of 50 equal steps of 3e-5: round-off of the sum, ~50 ulps (measured 2.0e-20).
inline constexpr double kMeanOfEqualSteps = 1e-18;
/// Observed order log2(e(2h) / e(h)) over unit time (h = 0.05; RKC on a damped rotation, 0.025):
/// the higher-order terms at these steps shift it. Measured 0.044 off (RK4), 0.042
/// (Bogacki-Shampine), 3.8e-13 (its error estimate over one step), <= 0.0095 (RKC, 2-10 stages).
inline constexpr double kRk4Order = 0.1;
inline constexpr double kBogackiShampineOrder = 0.15;
inline constexpr double kErrorEstimateOrder = 0.2;
inline constexpr double kRkcOrder = 0.2;
/// The controller's α against eq. 6.2 at its sample time (gains 1): the same sums of O(0.01)
/// errors (measured 0).
inline constexpr double kPidEquation = 1e-15;
/// α after the same time at Δt_0 and 2Δt_0 under a constant error e = 1e-3: the rescaled gains
/// keep the integral action per unit time, so at most the proportional kick K_p e = 1e-3 (and
/// round-off) may differ (measured 0).
inline constexpr double kPidSampleTimeScaling = 1e-3 * 1.0 + 1e-12;
/// α = K_p e + Σ K_i e after 100 steps of e = 1e-3: round-off of 100 additions (measured 6.9e-17).
inline constexpr double kPidIntegral = 1e-12;

}  // namespace vekta::tol

// ---- the command line (tests/cli) ----
namespace vekta::tol {

/// One double in the results file and in the --json output (nlohmann prints round-trip digits):
/// the same value (measured 0).
inline constexpr double kSameValueTwoOutputs = 1e-15;
/// The curve columns of a protocol killed after its first case and resumed, against the run that
/// was not: case 0 reused from its file, case 1 run again by the same deterministic steps
/// (measured 0).
inline constexpr double kProtocolResume = 1e-12;
/// The first D_xy of a case started from another case's (or a seed file's) last shape against
/// that shape's last D_xy: the same nodes (measured 0 and 3.3e-16).
inline constexpr double kContinuedShape = 1e-12;
/// The last time of a run continued to --t-max 0.008: the last step ends at the cap (measured 0).
inline constexpr double kTimeCap = 1e-12;
/// Inclination (degrees) of the rest cell in the --json summary against the scene's 20° tilt:
/// an eigenvector of the converged moments (measured 1.1e-14).
inline constexpr double kInitialTiltDeg = 1e-6;
/// Area and volume of the rest cell in R0 units (8.77, 1.57) against 134.0897 µm² / 3.91² and
/// 94.0911 µm³ / 3.91³: the spectral quadrature at (10,12) (measured 8.8e-7 and 6.0e-7).
inline constexpr double kSummaryAreaVolume = 1e-4;
/// SS½/EI_max in the --json output against SS½ / EI_max printed beside it: K/E (non-linear) or
/// the slope b against (b/a)/(1/a) (linear), a division or two (measured 0).
inline constexpr double kPrintedQuotient = 1e-12;
/// G_s fitted from noise-free data written at the stream's 6 significant digits against a
/// 31-point model of the same D(Ca), relative: measured 6e-7 to 2.0e-6.
inline constexpr double kFitCliGs = 1e-3;
/// LB parameters of the model's curve D = 0.7 Ca/(Ca + 2), exactly of the LB form: the linear
/// form to round-off (1.8e-15), the non-linear one to its Brent search in log SS½ (measured
/// 5.2e-9 on SS½).
inline constexpr double kFitCliLbModel = 1e-6;
/// The shipped protocols' [accuracy] D_xy_abs_tol at (10,6) (protocols/*.toml: within 1.9e-3
/// of the N_B -> infinity limit at Ca 1.5, 3.48 and 11, docs/validation.md "Resolution").
inline constexpr double kProtocolDxyTolerance = 0.002;

}  // namespace vekta::tol

// ---- optics (src/optics) ----
namespace vekta::tol {

/// An FFT of n² terms against the direct sum, relative to the peak: round-off of O(log n)
/// butterflies against O(n²) terms, both a few ulps times n² at n = 12-16.
inline constexpr double kFourierRoundOff = 1e-12;

}  // namespace vekta::tol
