#pragma once
// Tolerances of the instrument tests, each named, with the reason for its value.

namespace vekta::tol {

/// Unit conversions are a few products and quotients: round trips agree to a few ulps.
inline constexpr double kConversionRoundTrip = 1e-14;
/// Dissertation eq. 6.3 quotes Ca ≈ 3.5 for 3 Pa; 3 * 2.8215 / 2.43 = 3.4833, given to 2 decimals.
inline constexpr double kPrinted2Decimals = 0.005;
/// Ca = 3 × 3.91 / 2.43 = 4.82716 with l = R0, quoted as 4.827: one unit of the third decimal
/// (measured 1.6e-4).
inline constexpr double kOneUnitIn3Decimals = 1e-3;
/// a_eq of the normal cell (2.82154 µm) against the quoted 2.8215 µm (docs/method.md §1, eq. 6.3
/// of the dissertation): measured 4.3e-5; the bound is ten half-units of the last digit.
inline constexpr double kQuotedAeq = 5e-4;
/// Ca of 3 Pa with a_eq against 3 × 2.8215 / 2.43 (the quoted a_eq): σ Δa / G_s = 5e-5 (measured
/// 5.2e-5).
inline constexpr double kCaOfQuotedAeq = 1e-3;
/// A single quotient of exact inputs below 1 (λ = 10/35, the time unit 1/G = 0.01 s): a few ulps
/// (measured 0).
inline constexpr double kConversionQuotient = 1e-15;
/// Shear rates σ/η of 28.6 and 100 1/s: one quotient, ulp(100) = 1.4e-14 (measured 7.1e-15 for
/// 1.001 Pa / 35 mPa·s).
inline constexpr double kShearRate = 1e-12;
/// ω = 20 rad/s and f = ω/2π from 0.2 per 1/G at G = 100 1/s: a product or two (measured 0).
inline constexpr double kAngularFrequency = 1e-13;
/// Ca of the shipped Dodson protocol against the dissertation's grid 1.25-2.25, relative: its
/// stresses are given to 8 digits to reproduce the grid to 1e-6 (measured <= 3.2e-8).
inline constexpr double kDodsonGrid = 1e-6;

}  // namespace vekta::tol

namespace vekta::tol {

/// Per-point inversion of noise-free data: TOMS 748 in log Ca to 1e-13, so G_s to ~1e-13;
/// the brief's target is 1e-8.
inline constexpr double kPerPointInversion = 1e-8;
/// The monotone cubic through data linear in log Ca is that line (Fritsch-Butland slopes are the
/// common secant): round-off (measured 2.8e-17).
inline constexpr double kModelExact = 1e-15;
/// ModelCurve::inverse: TOMS 748 in log Ca to kLogTolerance = 1e-13 (instrument/least_squares.hpp),
/// at Ca = 1.9 (measured 2.2e-16).
inline constexpr double kModelInverse = 1e-12;
/// The model's monotone cubic against the smooth D(Ca) it samples over 3 decades: measured
/// 5.5e-4 at worst with 16 points, 1.4e-4 with 30 (6.8e-6 at 3 Pa).
inline constexpr double kModelInterpolation = 1e-3;
/// The not-a-knot spline through samples of a cubic (or 3 of a quadratic) in log Ca: exact but
/// for round-off in the slope solve and the Hermite evaluation (measured 2.2e-16).
inline constexpr double kModelCubicExact = 1e-13;
/// Error ratio on halving the spacing of a smooth curve: fourth order gives about 16, second
/// order about 4; 10 separates them (measured: spline 20.7, pchip 4.2, 16 against 31 points over Ca
/// 0.2-170).
inline constexpr double kSplineOrderRatio = 10.0;
/// G_s of noise-free data, relative: Brent's method (40 bits) in log G_s locates a quadratic
/// minimum to ~sqrt(eps) = 1.5e-8 (measured 2.2e-16; the objective is 0 at the true G_s).
inline constexpr double kNoiseFreeFit = 1e-7;
/// Ca = l σ / G_s at the fitted G_s: 3.48 × kNoiseFreeFit = 3.5e-7 (measured 4.4e-16).
inline constexpr double kFittedCa = 1e-6;
/// Reduced χ² of the seed-7 noisy fit against 8.624 / 8, χ² measured and quoted to 3 decimals
/// (6e-5 in χ²/8; measured 3.7e-5).
inline constexpr double kQuotedChi2 = 1e-3;
/// G_s of that noisy fit, relative: its 95 % half-width is 3.1 % (SD 1.6 %), so 3.2 SD
/// (measured 0.3 %).
inline constexpr double kNoisyFitGs = 0.05;
/// Coverage of a nominal 95 % interval over 200 seeded noise draws: binomial SD 1.5 %, so
/// [0.90, 0.99] is about -3.3 and +2.6 SD around 0.95.
inline constexpr double kCoverageLow = 0.90;
inline constexpr double kCoverageHigh = 0.99;

}  // namespace vekta::tol

namespace vekta::tol {

/// Diffraction EI of an exact ellipse (n = 256, 0.1 µm pixels, semi-axes 1.5-5 µm, 4x4
/// supersampled coverage, padding 4, contour at 0.5 of the peak) against (a-b)/(a+b):
/// measured worst 1.7e-3 (bilinear interpolation of the pattern and pixelisation; 7.7e-4 at
/// padding 8, 5x slower).
inline constexpr double kDiffractionEI = 3e-3;
/// The long axis's angle (rad) of the rotated ellipse (4, 2, 0.5 rad) in the same setting:
/// measured 5.2e-4 (EI error 8e-4).
inline constexpr double kDiffractionAngle = 5e-3;
/// EI of patterns whose answer is exact by construction, a circle (0 by symmetry) and a mask
/// summed with itself (the pattern scaled, the same contour): round-off (measured 0).
inline constexpr double kDiffractionExact = 1e-12;
/// The 720-gon rasterised against the exact ellipse (4, 2), area ratio and EI: the polygon is
/// 1.3e-5 smaller, a few 1/16-pixel samples at 4x4 supersampling (measured 0: no sample falls
/// between the two outlines).
inline constexpr double kPolygonRaster = 1e-3;

}  // namespace vekta::tol

namespace vekta::tol {

/// Second-moment D of a rasterised exact ellipse (256², 0.1 µm pixels, 4x4 supersampled
/// coverage, semi-axes 1.5-5 µm) against (a-b)/(a+b): the partial-coverage edge pixels bias
/// the moments by O(pixel/axis)²; measured worst 2e-4.
inline constexpr double kSilhouetteEllipseD = 1e-3;
/// Extent (µm) of the xy silhouette of the spectral (4, 2, 1) ellipsoid tilted 30°, the hull of
/// 64 x 64 samples per element, against the projected ellipse's semi-axes: the chord sag,
/// O((1/64)²) of an axis (measured 6.8e-5 and 3.1e-4).
inline constexpr double kSilhouetteOutline = 1e-3;
/// Diffraction EI of that silhouette rasterised (256², 0.05 µm pixels) against (A-B)/(A+B): the
/// diffraction error of kDiffractionEI and the outline's (measured 2.1e-3).
inline constexpr double kSilhouetteDiffractionEI = 3e-3;
/// The median lognormal G_s node and the product of the end nodes (symmetric in log): the node
/// formula exp(μ + s z_k), round-off (measured 0).
inline constexpr double kLognormalNodes = 1e-12;
/// Mean (relative) and coefficient of variation of 2001 equal-probability lognormal nodes against
/// 2.43 and 0.2: the nodes' quadrature of the moments (measured 1.4e-5 and 1.1e-4).
inline constexpr double kLognormalMean = 1e-3;
inline constexpr double kLognormalCv = 0.005;
/// Seeded sample counts and means within 4 SD of their expectations: a normal deviate beyond
/// 4 SD has probability 6e-5.
inline constexpr double kSdBand = 4.0;
/// SD of 4000 draws against the population's, relative: sampling SD 1/sqrt(2 n) = 1.1 %, so
/// 4.5 SD (measured 0.14 %).
inline constexpr double kSampleSdRatio = 0.05;
/// 2.5 and 97.5 % points of 4000 draws of 400 frames of 0.3 + 0.05 sin: their sampling SD is
/// 3e-5, frames there are 6e-5 apart (measured 0: both order statistics are one frame's value).
inline constexpr double kSamplePercentile = 0.002;

}  // namespace vekta::tol

namespace vekta::tol {

/// Lineweaver-Burk fits of an exact LB curve: both forms solve to ~1e-13 (the linear one in
/// closed form, the non-linear one by TOMS 748/Brent in log SS½).
inline constexpr double kLbExact = 1e-7;
/// Reduced χ² (0) and R² (1) of the fits of an exact LB curve: residuals at round-off (measured
/// 1.4e-16 and 1.1e-16).
inline constexpr double kLbExactResidual = 1e-12;
/// The linear form against an independent QR solve of its 9x2 regression of 1/EI on 1/σ: one
/// least-squares problem solved two ways (measured <= 1.3e-15).
inline constexpr double kLbLinearAgainstQr = 1e-12;
/// Its interval ends with Boost's t_7(0.975) against the 16-digit 2.364624251592785 (measured
/// 4.4e-15).
inline constexpr double kTQuantile = 1e-9;
/// Central differences (h = 1e-6) of χ² at the non-linear fit of the shipped curve, relative to
/// χ²: a Brent minimum and the differences' round-off χ² eps / h (measured <= 8.8e-9).
inline constexpr double kLbStationary = 1e-3;
/// Its reduced χ² against χ²/7 summed here, relative to χ²: the same sum (measured 0).
inline constexpr double kLbChi2Sum = 1e-9;
/// χ² minimised over EI_max at the SS½ interval ends against χ²_min (1 + F_{1,7}(0.95)/7): the
/// ends are TOMS 748 roots in log SS½ to kLogTolerance = 1e-13 (measured 8.2e-13).
inline constexpr double kLbProfileThreshold = 1e-6;
/// Coverage of the nominal 95 % LB intervals over kLbTrials seeded noisy curves: binomial SD
/// 0.69 %, so [0.93, 0.97] is ±2.9 SD; the profile-likelihood intervals of the non-linear form
/// are asymptotic, which the band also has to absorb.
inline constexpr int kLbTrials = 1000;
inline constexpr double kLbCoverageLow = 0.93;
inline constexpr double kLbCoverageHigh = 0.97;

}  // namespace vekta::tol
