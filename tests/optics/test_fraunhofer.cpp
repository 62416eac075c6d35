// The Fraunhofer pattern that the ektacytometer reads and the diffraction view draws.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "optics/fraunhofer.hpp"
#include "tolerances.hpp"

namespace vekta::optics {
namespace {

/// |Σ m(x, y) exp(-2πi (kx x + ky y)/n)|², summed directly.
double direct_intensity(const Mask& m, int kx, int ky) {
  std::complex<double> f = 0.0;
  for (int y = 0; y < m.n; ++y)
    for (int x = 0; x < m.n; ++x)
      f += m.coverage[static_cast<size_t>(y) * m.n + x] *
           std::polar(1.0, -2.0 * std::numbers::pi * (kx * x + ky * y) / m.n);
  return std::norm(f);
}

TEST(Fraunhofer, PatternIsTheDirectTransformsSquaredModulus) {
  const Mask m = rasterise_ellipse(12, 0.5, 2.0, 1.1, 0.4);
  const DiffractionPattern p = diffraction_pattern({m}, 1);
  ASSERT_EQ(p.size(), 12);
  for (int ky = -5; ky <= 6; ++ky)
    for (int kx = -5; kx <= 6; ++kx)
      EXPECT_NEAR(p.at(kx, ky), direct_intensity(m, kx, ky), tol::kFourierRoundOff * p.peak())
          << kx << ", " << ky;
}

TEST(Fraunhofer, CentredIntensityPutsZeroFrequencyAtTheCentreAndPeaksThere) {
  const Mask m = rasterise_ellipse(16, 0.5, 3.0, 1.5, 0.2);
  const DiffractionPattern p = diffraction_pattern({m}, 1);
  const std::vector<double> I = centred_intensity(p);
  ASSERT_EQ(I.size(), 256u);
  EXPECT_EQ(I[8 * 16 + 8], 1.0);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      EXPECT_LE(I[static_cast<size_t>(y) * 16 + x], 1.0);
      EXPECT_NEAR(I[static_cast<size_t>(y) * 16 + x], p.at(x - 8, y - 8) / p.peak(),
                  tol::kFourierRoundOff);
    }
  // A real silhouette's pattern is centrosymmetric: I(k) = I(-k), about (n/2, n/2).
  for (int y = 1; y < 16; ++y)
    for (int x = 1; x < 16; ++x)
      EXPECT_NEAR(I[static_cast<size_t>(y) * 16 + x],
                  I[static_cast<size_t>(16 - y) * 16 + (16 - x)], tol::kFourierRoundOff);
}

}  // namespace
}  // namespace vekta::optics
