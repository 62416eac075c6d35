// EI_max and SS½ of the Lineweaver-Burk form EI = EI_max σ/(SS½ + σ), linear and non-linear
// fits: exact curves, the coverage of their 95 % intervals over noisy curves, and the shipped
// LoRRca curve checked against the optimality conditions.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <iostream>
#include <random>

#include "core/errors.hpp"
#include "instrument/curve_csv.hpp"
#include "instrument/lorca_parameters.hpp"
#include "instrument_tolerances.hpp"

using namespace vekta;
using namespace vekta::instrument;

namespace {

const std::vector<double> kLorcaStress_Pa{0.3, 0.53, 0.95, 1.69, 3.0, 5.33, 9.49, 16.87, 30.0};
constexpr double kEImax = 0.62, kSShalf_Pa = 1.7;  // about the LoRRca healthy curve's

/// The replicate SDs of the shipped LoRRca curve, point by point (0.3 to 30 Pa).
const std::vector<double> kLorrcaSd{0.0057, 0.0094, 0.0055, 0.0059, 0.0052,
                                    0.0028, 0.0017, 0.0017, 0.0012};

/// LB curve on the LORCA grid, EI_i = perturb(EI_true, sd_i, rng), with an EI_sd column when
/// `with_sd`.
using Perturb = std::function<double(double, double, std::mt19937_64&)>;
MeasuredCurve lb_curve(const Perturb& perturb, bool with_sd, std::mt19937_64& rng) {
  MeasuredCurve c;
  c.source_path = "synthetic";
  c.sd_column = with_sd ? "EI_sd" : "";
  for (size_t i = 0; i < kLorcaStress_Pa.size(); ++i) {
    const double s = kLorcaStress_Pa[i];
    c.points.push_back({s, perturb(lineweaver_burk_EI(s, kEImax, kSShalf_Pa), kLorrcaSd[i], rng),
                        with_sd ? std::optional<double>(kLorrcaSd[i]) : std::nullopt,
                        static_cast<int>(i) + 2});
  }
  return c;
}

/// EI + N(0, sd_i²), independent points: the measurement model of a LORCA curve with SDs.
double additive(double ei, double sd, std::mt19937_64& rng) {
  return ei + std::normal_distribution<>(0, sd)(rng);
}

bool covers(const Estimate& e, double truth) {
  return e.low <= truth && truth <= e.high;
}

struct Coverage {
  double EI_max = 0, SS_half = 0, ratio = 0;
};

Coverage coverage_of(const LineweaverBurkFit LorcaParameters::*form, int trials, bool with_sd,
                     const Perturb& perturb) {
  std::mt19937_64 rng(20240517);
  Coverage c;
  for (int k = 0; k < trials; ++k) {
    const LineweaverBurkFit f = fit_lorca_parameters(lb_curve(perturb, with_sd, rng)).*form;
    c.EI_max += covers(f.EI_max, kEImax) / double(trials);
    c.SS_half += covers(f.SS_half_Pa, kSShalf_Pa) / double(trials);
    c.ratio += covers(f.SS_half_over_EI_max_Pa, kSShalf_Pa / kEImax) / double(trials);
  }
  return c;
}

void expect_nominal(const Coverage& c, const std::string& what) {
  std::cout << what << ": coverage EI_max " << c.EI_max << ", SS_half " << c.SS_half
            << ", SS_half/EI_max " << c.ratio << "\n";
  for (const double v : {c.EI_max, c.SS_half, c.ratio}) {
    EXPECT_GE(v, tol::kLbCoverageLow) << what;
    EXPECT_LE(v, tol::kLbCoverageHigh) << what;
  }
}

}  // namespace

TEST(LineweaverBurk, BothFormsRecoverAnExactCurve) {
  std::mt19937_64 rng(1);
  const auto exact = [](double ei, double, std::mt19937_64&) { return ei; };
  const LorcaParameters p = fit_lorca_parameters(lb_curve(exact, true, rng));
  for (const LineweaverBurkFit* f : {&p.linear, &p.nonlinear}) {
    EXPECT_NEAR(f->EI_max.value, kEImax, tol::kLbExact * kEImax);
    EXPECT_NEAR(f->SS_half_Pa.value, kSShalf_Pa, tol::kLbExact * kSShalf_Pa);
    EXPECT_NEAR(f->SS_half_over_EI_max_Pa.value, kSShalf_Pa / kEImax,
                tol::kLbExact * kSShalf_Pa / kEImax);
    EXPECT_EQ(f->points, 9);
  }
  // No residual: the intervals, scaled by the residuals, shrink to the estimates.
  EXPECT_TRUE(p.nonlinear.weighted);
  EXPECT_NEAR(p.nonlinear.EI_max.high - p.nonlinear.EI_max.low, 0.0, tol::kLbExact);
  EXPECT_NEAR(p.nonlinear.SS_half_Pa.high - p.nonlinear.SS_half_Pa.low, 0.0, tol::kLbExact);
  EXPECT_NEAR(p.nonlinear.reduced_chi2, 0.0, tol::kLbExactResidual);
  EXPECT_NEAR(p.linear.r_squared, 1.0, tol::kLbExactResidual);
}

TEST(LineweaverBurk, NonlinearIntervalsCoverAtTheirNominalRate) {
  // Noise with the LoRRca curve's own SDs (0.0012-0.0094), weighted by them and unweighted.
  expect_nominal(coverage_of(&LorcaParameters::nonlinear, tol::kLbTrials, true, additive),
                 "non-linear, weights 1/sd^2, EI + N(0, sd_i^2)");
  const auto uniform = [](double ei, double, std::mt19937_64& rng) {
    return additive(ei, 0.01, rng);
  };
  expect_nominal(coverage_of(&LorcaParameters::nonlinear, tol::kLbTrials, false, uniform),
                 "non-linear, unweighted, EI + N(0, 0.01^2)");
}

TEST(LineweaverBurk, LinearIntervalsCoverOnlyWhenTheErrorIsIn1OverEI) {
  // The linear form's t intervals assume homoscedastic errors in 1/EI: exact then.
  const auto in_reciprocal = [](double ei, double, std::mt19937_64& rng) {
    return 1.0 / (1.0 / ei + std::normal_distribution<>(0, 0.03)(rng));
  };
  expect_nominal(coverage_of(&LorcaParameters::linear, tol::kLbTrials, false, in_reciprocal),
                 "linear, 1/EI + N(0, 0.03^2)");
  // With the instrument's errors (in EI, largest relative error at low stress) the 1/EI
  // points are heteroscedastic and the unweighted regression's intervals miss their rate.
  const Coverage c = coverage_of(&LorcaParameters::linear, tol::kLbTrials, true, additive);
  std::cout << "linear, EI + N(0, sd_i^2): coverage EI_max " << c.EI_max << ", SS_half "
            << c.SS_half << ", SS_half/EI_max " << c.ratio << "\n";
  EXPECT_LT(c.SS_half, tol::kLbCoverageLow);
  EXPECT_LT(c.ratio, tol::kLbCoverageLow);
}

TEST(LineweaverBurk, LinearFormIsTheOrdinaryRegressionOf1OverEIOn1OverSigma) {
  const MeasuredCurve c = read_curve_csv(std::string(VEKTA_SOURCE_DIR) +
                                         "/data/published/lorrca_healthy_blank_2024.csv");
  Eigen::MatrixXd X(9, 2);
  Eigen::VectorXd y(9);
  for (int i = 0; i < 9; ++i) {
    X(i, 0) = 1.0;
    X(i, 1) = 1.0 / c.points[i].shear_stress_Pa;
    y(i) = 1.0 / c.points[i].EI;
  }
  const Eigen::Vector2d ab = X.colPivHouseholderQr().solve(y);  // independent of the fit's sums
  const LineweaverBurkFit f = fit_lorca_parameters(c).linear;
  EXPECT_NEAR(f.EI_max.value, 1.0 / ab(0), tol::kLbLinearAgainstQr);
  EXPECT_NEAR(f.SS_half_Pa.value, ab(1) / ab(0), tol::kLbLinearAgainstQr);
  EXPECT_NEAR(f.SS_half_over_EI_max_Pa.value, ab(1), tol::kLbLinearAgainstQr);
  // The intercept's t interval: Var(a) = s² [(XᵀX)⁻¹]₀₀, t_{7}(0.975) = 2.3646.
  const Eigen::VectorXd r = y - X * ab;
  const double s2 = r.squaredNorm() / 7.0, va = s2 * (X.transpose() * X).inverse()(0, 0);
  EXPECT_NEAR(f.EI_max.high, 1.0 / (ab(0) - 2.364624251592785 * std::sqrt(va)), tol::kTQuantile);
  EXPECT_NEAR(f.EI_max.low, 1.0 / (ab(0) + 2.364624251592785 * std::sqrt(va)), tol::kTQuantile);
}

TEST(LineweaverBurk, LorrcaNonlinearFitIsStationaryAndItsIntervalEndsMeetTheThreshold) {
  const MeasuredCurve c = read_curve_csv(std::string(VEKTA_SOURCE_DIR) +
                                         "/data/published/lorrca_healthy_blank_2024.csv");
  const LineweaverBurkFit f = fit_lorca_parameters(c).nonlinear;
  ASSERT_TRUE(f.weighted);
  const auto chi2 = [&](double E, double K) {
    double s = 0.0;
    for (const CurvePoint& p : c.points) {
      const double r = (p.EI - lineweaver_burk_EI(p.shear_stress_Pa, E, K)) / *p.EI_sd;
      s += r * r;
    }
    return s;
  };
  const double E = f.EI_max.value, K = f.SS_half_Pa.value, h = 1e-6;
  EXPECT_NEAR((chi2(E + h, K) - chi2(E - h, K)) / (2 * h), 0.0, tol::kLbStationary * chi2(E, K));
  EXPECT_NEAR((chi2(E, K + h) - chi2(E, K - h)) / (2 * h), 0.0, tol::kLbStationary * chi2(E, K));
  EXPECT_NEAR(f.reduced_chi2, chi2(E, K) / 7.0, tol::kLbChi2Sum * chi2(E, K));
  // At each end of the SS½ interval, χ² minimised over EI_max (linear: closed form) is
  // χ²_min (1 + F_{1,7}(0.95)/7), F_{1,7}(0.95) = 5.5914.
  for (const double end : {f.SS_half_Pa.low, f.SS_half_Pa.high}) {
    double num = 0.0, den = 0.0;
    for (const CurvePoint& p : c.points) {
      const double g = p.shear_stress_Pa / (end + p.shear_stress_Pa),
                   w = 1.0 / (*p.EI_sd * *p.EI_sd);
      num += w * g * p.EI, den += w * g * g;
    }
    EXPECT_NEAR(chi2(num / den, end), chi2(E, K) * (1.0 + 5.591447851220738 / 7.0),
                tol::kLbProfileThreshold);
  }
  EXPECT_LT(f.EI_max.low, E);
  EXPECT_GT(f.EI_max.high, E);
  EXPECT_FALSE(f.at_search_end);
}

TEST(LineweaverBurk, FewerThanTwoPositivePointsIsAnInputErrorNamingTheFile) {
  const MeasuredCurve c =
      parse_curve_csv("shear_stress_Pa,EI\n0.3,-0.01\n0.5,0.0\n3.0,0.4\n", "few.csv");
  try {
    fit_lorca_parameters(c);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "few.csv");
  }
  const MeasuredCurve ok =
      parse_curve_csv("shear_stress_Pa,EI\n0.3,-0.01\n1.0,0.25\n3.0,0.4\n", "two.csv");
  const LorcaParameters p = fit_lorca_parameters(ok);
  EXPECT_EQ(p.excluded_lines, std::vector<int>{2});
  EXPECT_EQ(p.nonlinear.points, 2);
  EXPECT_TRUE(std::isnan(p.linear.EI_max.low));  // two points: no degrees of freedom
}
