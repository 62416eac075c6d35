#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "instrument/diffraction.hpp"
#include "instrument_tolerances.hpp"

using namespace vekta;
using namespace vekta::instrument;
using namespace vekta::optics;

namespace {
constexpr int kN = 256;
constexpr double kPixel_um = 0.1;
}  // namespace

TEST(Diffraction, ExactEllipseGivesItsGeometricEI) {
  for (const auto& [a, b] : {std::pair{4.0, 2.0}, {4.0, 3.0}, {5.0, 1.5}}) {
    const double ei = diffraction_ei({rasterise_ellipse(kN, kPixel_um, a, b, 0.0)});
    EXPECT_NEAR(ei, (a - b) / (a + b), tol::kDiffractionEI) << "a = " << a << ", b = " << b;
  }
}

TEST(Diffraction, CircleGivesZero) {
  EXPECT_NEAR(diffraction_ei({rasterise_ellipse(kN, kPixel_um, 3.0, 3.0, 0.0)}), 0.0,
              tol::kDiffractionExact);
}

TEST(Diffraction, CellElongatedAlongYGivesNegativeEI) {
  EXPECT_NEAR(diffraction_ei({rasterise_ellipse(kN, kPixel_um, 2.0, 4.0, 0.0)}), -1.0 / 3.0,
              tol::kDiffractionEI);
}

TEST(Diffraction, RotatedEllipseGivesItsAxesAndAngle) {
  const DiffractionEllipse e = fit_diffraction_ellipse(
      diffraction_pattern({rasterise_ellipse(kN, kPixel_um, 4.0, 2.0, 0.5)}, 4));
  EXPECT_NEAR(e.EI, 1.0 / 3.0, tol::kDiffractionEI);
  EXPECT_NEAR(e.angle_rad, 0.5, tol::kDiffractionAngle);
}

TEST(Diffraction, SummingIdenticalMasksKeepsTheEI) {
  const Mask m = rasterise_ellipse(kN, kPixel_um, 4.0, 2.5, 0.0);
  EXPECT_NEAR(diffraction_ei({m, m}), diffraction_ei({m}), tol::kDiffractionExact);
}

TEST(Diffraction, PopulationAverageLiesBetweenItsMembers) {
  const Mask elongated = rasterise_ellipse(kN, kPixel_um, 4.0, 2.0, 0.0);
  const Mask round = rasterise_ellipse(kN, kPixel_um, 2.83, 2.83, 0.0);  // about equal area
  const double ei = diffraction_ei({elongated, round});
  EXPECT_GT(ei, 0.05);
  EXPECT_LT(ei, 1.0 / 3.0 - 0.05);
}

TEST(Diffraction, PolygonRasteriserMatchesTheEllipse) {
  std::vector<std::array<double, 2>> v;
  for (int k = 0; k < 720; ++k) {
    const double t = 2.0 * std::numbers::pi * k / 720;
    v.push_back({4.0 * std::cos(t), 2.0 * std::sin(t)});
  }
  const Mask poly = rasterise_polygon(kN, kPixel_um, v);
  const Mask ell = rasterise_ellipse(kN, kPixel_um, 4.0, 2.0, 0.0);
  double area_poly = 0.0, area_ell = 0.0;
  for (std::size_t i = 0; i < poly.coverage.size(); ++i) {
    area_poly += poly.coverage[i];
    area_ell += ell.coverage[i];
  }
  // 4x4 supersampling: areas in pixels agree to a few samples; the 720-gon is 1.3e-5 smaller.
  EXPECT_NEAR(area_poly / area_ell, 1.0, tol::kPolygonRaster);
  EXPECT_NEAR(diffraction_ei({poly}), diffraction_ei({ell}), tol::kPolygonRaster);
}

TEST(Diffraction, PatternIsCentrosymmetricWithPeakAtZero) {
  const DiffractionPattern p =
      diffraction_pattern({rasterise_ellipse(64, kPixel_um, 1.5, 0.8, 0.3)}, 2);
  EXPECT_EQ(p.size(), 128);
  for (const auto& [kx, ky] : {std::pair{3, 5}, {-7, 2}, {10, -1}}) {
    EXPECT_DOUBLE_EQ(p.at(kx, ky), p.at(-kx, -ky));
    EXPECT_LT(p.at(kx, ky), p.peak());
  }
}

TEST(Diffraction, MasksMustShareTheGrid) {
  const Mask a = rasterise_ellipse(64, kPixel_um, 1.0, 1.0, 0.0);
  const Mask b = rasterise_ellipse(32, kPixel_um, 1.0, 1.0, 0.0);
  EXPECT_THROW(diffraction_pattern({a, b}, 2), std::invalid_argument);
  EXPECT_THROW(diffraction_pattern({}, 2), std::invalid_argument);
}
