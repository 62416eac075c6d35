#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "instrument/units_conversion.hpp"
#include "instrument_tolerances.hpp"

using namespace vekta;
using namespace vekta::instrument;

TEST(UnitsConversion, CapillaryNumberOfDissertationEq63) {
  // 3 Pa, G_s = 2.43 µN/m, l = a_eq = 2.8215 µm: Ca = 3.48 (the dissertation's "Ca ≈ 3.5").
  const double a = length_unit_um(CellGeometry::normal, units::ErythrocyteLength::a_eq);
  EXPECT_NEAR(a, 2.8215, tol::kQuotedAeq);
  EXPECT_NEAR(capillary_number(3.0, 2.43, a), 3.48, tol::kPrinted2Decimals);
  // With l = R0 = 3.91 µm the same stress gives Ca = 4.83.
  const double r0 = length_unit_um(CellGeometry::normal, units::ErythrocyteLength::R0);
  EXPECT_DOUBLE_EQ(r0, 3.91);
  EXPECT_NEAR(capillary_number(3.0, 2.43, r0), 4.827, tol::kOneUnitIn3Decimals);
}

TEST(UnitsConversion, ShearRateOf3PaIn30mPas) {
  EXPECT_NEAR(shear_rate_per_s(3.0, 30.0), 100.0, tol::kShearRate);
  EXPECT_NEAR(shear_rate_per_s(1.001, 35.0), 28.6, tol::kShearRate);  // Tran-Son-Tay's lowest rate
}

TEST(UnitsConversion, RoundTripsBothWays) {
  const double l = 2.8215;
  for (double sigma : {0.3, 1.69, 30.0}) {
    for (double gs : {1.0, 2.43, 7.5}) {
      const double ca = capillary_number(sigma, gs, l);
      EXPECT_NEAR(shear_stress_Pa(ca, gs, l) / sigma, 1.0, tol::kConversionRoundTrip);
      EXPECT_NEAR(shear_modulus_uN_per_m(sigma, ca, l) / gs, 1.0, tol::kConversionRoundTrip);
    }
  }
}

TEST(UnitsConversion, ViscosityRatioAndFrequencies) {
  EXPECT_NEAR(viscosity_ratio(10.0, 35.0), 2.0 / 7.0, tol::kConversionQuotient);
  // ω = 0.2 per unit of 1/G at G = 100 1/s: 20 rad/s = 3.183 Hz.
  EXPECT_NEAR(angular_frequency_rad_per_s(0.2, 100.0), 20.0, tol::kAngularFrequency);
  EXPECT_NEAR(frequency_Hz(0.2, 100.0), 20.0 / (2.0 * std::numbers::pi), tol::kAngularFrequency);
}

TEST(UnitsConversion, DimensionlessCaseCollectsEverything) {
  PhysicalCase c;  // 3 Pa, 30 mPa·s, λ = 0.1, 2.43 µN/m, normal cell, l = a_eq
  const DimensionlessCase d = to_dimensionless(c);
  EXPECT_NEAR(d.capillary_number, 3.48, tol::kPrinted2Decimals);
  EXPECT_NEAR(d.shear_rate_per_s, 100.0, tol::kShearRate);
  EXPECT_NEAR(d.time_unit_s, 0.01, tol::kConversionQuotient);
  EXPECT_DOUBLE_EQ(d.viscosity_ratio, 0.1);
  c.geometry = CellGeometry::swollen;
  c.length = units::ErythrocyteLength::R0;
  EXPECT_DOUBLE_EQ(to_dimensionless(c).length_unit_um, 3.80);
}

TEST(UnitsConversion, GeometryNames) {
  EXPECT_EQ(names::find(kCellGeometryNames, "swollen"), CellGeometry::swollen);
  EXPECT_EQ(to_string(CellGeometry::normal), "normal");
  EXPECT_FALSE(names::find(kCellGeometryNames, "spherical").has_value());
}
