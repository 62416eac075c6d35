#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <functional>

#include "mechanics/membrane.hpp"
#include "tolerances.hpp"

using namespace vekta::mechanics;
using vekta::mechanics::LawKind;

namespace {

/// λ2 in (0.2, 1] with T2(λ1, λ2) = 0 (uniaxial tension), by bisection to round-off.
double uniaxial_lambda2(const std::function<PrincipalTensions(double, double)>& law, double l1) {
  double lo = 0.2, hi = 1.0;  // T2 < 0 at lo, T2 > 0 at hi for λ1 > 1
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (law(l1, mid).t2 < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct UniaxialCase {
  double l1, t1_table;
};

}  // namespace

// docs/validation.md §C (Barthès-Biesel, Diaz & Dhenin 2002): T1/G_s in uniaxial tension.
TEST(MembraneLaw, NeoHookeanUniaxialTensionMatchesTable) {
  for (const UniaxialCase c : {UniaxialCase{1.1, 0.2869}, {1.3, 0.8076}, {1.6, 1.5298}}) {
    const double l2 = uniaxial_lambda2(neo_hookean_tensions, c.l1);
    EXPECT_NEAR(l2, 1.0 / std::sqrt(c.l1), vekta::tol::kBisection);
    const double t1 = neo_hookean_tensions(c.l1, l2).t1;
    RecordProperty("T1_at_" + std::to_string(c.l1), std::to_string(t1));
    EXPECT_NEAR(t1, c.t1_table, vekta::tol::kPrintedDigits4) << "lambda1 = " << c.l1;
    EXPECT_NEAR(t1, (std::pow(c.l1, 3) - 1.0) / std::pow(c.l1, 1.5), vekta::tol::kBisection);
  }
}

TEST(MembraneLaw, SkalakC1UniaxialTensionMatchesTable) {
  const auto skalak1 = [](double a, double b) { return skalak_tensions(a, b, 1.0); };
  for (const UniaxialCase c : {UniaxialCase{1.1, 0.3327}, {1.3, 1.2683}, {1.6, 3.8626}}) {
    const double l2 = uniaxial_lambda2(skalak1, c.l1);
    const double l1s = c.l1 * c.l1;
    EXPECT_NEAR(l2, std::sqrt((1.0 + l1s) / (1.0 + l1s * l1s)), vekta::tol::kBisection);
    const double t1 = skalak1(c.l1, l2).t1;
    RecordProperty("T1_at_" + std::to_string(c.l1), std::to_string(t1));
    EXPECT_NEAR(t1, c.t1_table, vekta::tol::kPrintedDigits4) << "lambda1 = " << c.l1;
  }
}

// Table 2.2: Psi = 1 is neo-Hookean; MembraneLaw dispatches to the named kernel.
TEST(MembraneLaw, MooneyRivlinPsi1IsNeoHookeanAndDispatchIsByKind) {
  const double l1 = 1.37, l2 = 0.81;
  EXPECT_DOUBLE_EQ(mooney_rivlin_tensions(l1, l2, 1.0).t1, neo_hookean_tensions(l1, l2).t1);
  EXPECT_DOUBLE_EQ(mooney_rivlin_tensions(l1, l2, 1.0).t2, neo_hookean_tensions(l1, l2).t2);
  // Psi = 0: tau_1 = NH tau_1 * l2².
  EXPECT_NEAR(mooney_rivlin_tensions(l1, l2, 0.0).t1, neo_hookean_tensions(l1, l2).t1 * l2 * l2,
              vekta::tol::kPointwiseRoundOff);
  EXPECT_DOUBLE_EQ(MembraneLaw(LawKind::skalak, 10.0).tensions(l1, l2).t2,
                   skalak_tensions(l1, l2, 10.0).t2);
  EXPECT_DOUBLE_EQ(MembraneLaw(LawKind::mooney_rivlin, 0.3).tensions(l1, l2).t1,
                   mooney_rivlin_tensions(l1, l2, 0.3).t1);
  EXPECT_DOUBLE_EQ(MembraneLaw(LawKind::neo_hookean, 0.0).tensions(l1, l2).t1,
                   neo_hookean_tensions(l1, l2).t1);
  EXPECT_THROW(MembraneLaw(LawKind::mooney_rivlin, 1.5), std::invalid_argument);
  EXPECT_THROW(MembraneLaw(LawKind::skalak, -1.0), std::invalid_argument);
}

// Small isotropic strain l = 1 + e, linearised Table 2.2: Skalak tau = 2(1 + 2C) e,
// neo-Hookean tau = 1 - l^-6 = 6 e.
TEST(MembraneLaw, SmallIsotropicStrainMatchesLinearisedModuli) {
  const double e = 1e-7;  // second-order terms (1 + 14C) e stay below the 1e-4 bound
  const double l = 1.0 + e;
  EXPECT_NEAR(skalak_tensions(l, l, 1.0).t1 / e, 2.0 * (1.0 + 2.0 * 1.0),
              vekta::tol::kLinearisedModulus);
  EXPECT_NEAR(skalak_tensions(l, l, 10.0).t1 / e, 2.0 * (1.0 + 2.0 * 10.0),
              vekta::tol::kLinearisedModulus);
  EXPECT_NEAR(neo_hookean_tensions(l, l).t1 / e, 6.0, vekta::tol::kLinearisedModulus);
  EXPECT_DOUBLE_EQ(skalak_tensions(1.0, 1.0, 3.0).t1, 0.0);
  EXPECT_DOUBLE_EQ(neo_hookean_tensions(1.0, 1.0).t2, 0.0);
}

// The pointwise kinematics: t1 = (2,0,0), t2 = (0,3,0) on a unit reference square.
TEST(PrincipalStretches, ExplicitStretchAndDegenerateCase) {
  const Eigen::Vector3d ex = Eigen::Vector3d::UnitX(), ey = Eigen::Vector3d::UnitY();
  const PrincipalStretches s = principal_stretches(2.0 * ex, 3.0 * ey, ex, ey);
  EXPECT_NEAR(s.l1, 3.0, vekta::tol::kPointwiseRoundOff);
  EXPECT_NEAR(s.l2, 2.0, vekta::tol::kPointwiseRoundOff);
  EXPECT_NEAR(std::abs(s.b1.dot(ey)), 1.0, vekta::tol::kPointwiseRoundOff);
  EXPECT_NEAR(std::abs(s.b2.dot(ex)), 1.0, vekta::tol::kPointwiseRoundOff);
  // Sheared tangents: A = t_a T^a, V² eigenvalues against a direct 3x3 eigen-solve.
  const Eigen::Vector3d t1(1.2, 0.3, 0.1), t2(-0.2, 0.9, 0.4);
  const Eigen::Vector3d T1(1.0, 0.1, 0.0), T2(0.2, 1.1, 0.0);
  const Eigen::Matrix2d Gm =
      (Eigen::Matrix2d() << T1.dot(T1), T1.dot(T2), T1.dot(T2), T2.dot(T2)).finished().inverse();
  const Eigen::Vector3d Tc1 = Gm(0, 0) * T1 + Gm(0, 1) * T2, Tc2 = Gm(1, 0) * T1 + Gm(1, 1) * T2;
  const Eigen::Matrix3d A = strain_tensor(t1, t2, Tc1, Tc2);
  EXPECT_NEAR((A * T1 - t1).norm(), 0.0, vekta::tol::kPointwiseRoundOff);
  const Eigen::Matrix3d V2 = A * A.transpose();
  const PrincipalStretches q = principal_stretches(t1, t2, Tc1, Tc2);
  EXPECT_NEAR((V2 * q.b1 - q.l1 * q.l1 * q.b1).norm(), 0.0, vekta::tol::kStretchEigenpair);
  EXPECT_NEAR((V2 * q.b2 - q.l2 * q.l2 * q.b2).norm(), 0.0, vekta::tol::kStretchEigenpair);
  // l1 = l2: tau is isotropic, T (I - n n), and finite.
  const PrincipalStretches d = principal_stretches(1.5 * ex, 1.5 * ey, ex, ey);
  const Eigen::Matrix3d tau = tension_tensor(d, skalak_tensions(d.l1, d.l2, 1.0));
  const double T = skalak_tensions(1.5, 1.5, 1.0).t1;
  Eigen::Matrix3d expect = T * Eigen::Matrix3d::Identity();
  expect(2, 2) = 0.0;
  EXPECT_TRUE(tau.allFinite());
  EXPECT_NEAR((tau - expect).norm(), 0.0, vekta::tol::kIsotropicTension);
}
