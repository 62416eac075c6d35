#pragma once
// Tolerances of the instrument tests, with the reason for each (style.md §7).

namespace vekta::tol {

/// Unit conversions are a few products and quotients: round trips agree to a few ulps.
inline constexpr double kConversionRoundTrip = 1e-14;
/// Dissertation eq. 6.3 quotes Ca ≈ 3.5 for 3 Pa; 3 * 2.8215 / 2.43 = 3.4833, given to 2 decimals.
inline constexpr double kPrinted2Decimals = 0.005;

}  // namespace vekta::tol
