#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/errors.hpp"
#include "instrument/fit.hpp"
#include "instrument/units_conversion.hpp"
#include "instrument_tolerances.hpp"

using namespace vekta;
using namespace vekta::instrument;

namespace {

constexpr double kLength_um = 2.8215;  // a_eq of the normal cell
constexpr double kTrueGs = 2.43;
const std::vector<double> kLorcaStress_Pa{0.3, 0.53, 0.95, 1.69, 3.0, 5.33, 9.49, 16.87, 30.0};

/// A saturating analytic D(Ca), shaped like a measured EI curve (0 at rest, ~0.65 at high Ca).
double saturating_D(double ca) {
  return 0.7 * std::pow(ca, 0.8) / (std::pow(ca, 0.8) + 1.5);
}
/// Dissertation Fig. 6.8 regression (base-10 log), extended beyond its Ca range for the test.
double regression_D(double ca) {
  return 0.3663 * std::log10(ca) + 0.1133;
}

/// The model sampled at `n` log-spaced Ca in [lo, hi], as a sweep would give it.
template <class F>
ModelCurve sampled_model(F D, double lo, double hi, int n,
                         ModelInterpolant interpolant = ModelInterpolant::spline) {
  std::vector<double> ca(n), d(n);
  for (int k = 0; k < n; ++k) {
    ca[k] = lo * std::pow(hi / lo, static_cast<double>(k) / (n - 1));
    d[k] = D(ca[k]);
  }
  return ModelCurve(ca, d, "synthetic", interpolant);
}

/// max |model - D| over 2001 log-spaced Ca in the model's range.
template <class F>
double interpolation_error(F D, const ModelCurve& m) {
  double worst = 0.0;
  for (int k = 0; k <= 2000; ++k) {
    const double ca =
        std::min(m.Ca_max(), m.Ca_min() * std::pow(m.Ca_max() / m.Ca_min(), k / 2000.0));
    worst = std::max(worst, std::abs(m(ca) - D(ca)));
  }
  return worst;
}

/// Synthetic measurements EI_i = D(l σ_i/G_s) + N(0, sd²) at the LORCA stresses.
template <class F>
MeasuredCurve synthetic_curve(F D, double sd, bool with_sd, std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0.0, sd);
  MeasuredCurve c;
  c.source_path = "synthetic.csv";
  c.sd_column = with_sd ? "EI_sd" : "";
  int line = 2;
  for (const double s : kLorcaStress_Pa) {
    const double ei = D(capillary_number(s, kTrueGs, kLength_um)) + (sd > 0 ? noise(rng) : 0.0);
    c.points.push_back({s, ei, with_sd ? std::optional<double>(sd) : std::nullopt, line++});
  }
  return c;
}

template <class F>
double coverage(F D, const ModelCurve& model, bool with_sd, int draws) {
  std::mt19937_64 rng(20240601);
  int covered = 0;
  for (int k = 0; k < draws; ++k) {
    const FitResult fit =
        fit_shear_modulus(synthetic_curve(D, 0.005, with_sd, rng), model, kLength_um);
    covered += fit.ci_low_uN_per_m <= kTrueGs && kTrueGs <= fit.ci_high_uN_per_m;
  }
  return static_cast<double>(covered) / draws;
}

}  // namespace

TEST(ModelCurve, InterpolatesMonotonicallyInLogCa) {
  const ModelCurve m = sampled_model(saturating_D, 0.1, 100.0, 16);
  EXPECT_TRUE(m.increasing());
  double worst = 0.0, previous = -1.0;
  for (int k = 0; k <= 1000; ++k) {
    const double ca = 0.1 * std::pow(1000.0, k / 1000.0);
    const double d = m(std::min(ca, 100.0));
    worst = std::max(worst, std::abs(d - saturating_D(ca)));
    EXPECT_GE(d, previous);
    previous = d;
  }
  EXPECT_LT(worst, tol::kModelInterpolation);
  EXPECT_THROW(m(0.09), std::domain_error);
}

TEST(ModelCurve, ReproducesTheLogLinearRegressionExactly) {
  // Both interpolants' slopes of data linear in log Ca are the common secant: the cubic is exact.
  for (const ModelInterpolant kind : {ModelInterpolant::spline, ModelInterpolant::pchip}) {
    for (const int n : {2, 3, 5}) {
      const ModelCurve m = sampled_model(regression_D, 1.25, 2.25, n, kind);
      for (const double ca : {1.3, 1.6, 2.2})
        EXPECT_NEAR(m(ca), regression_D(ca), tol::kModelExact) << n << " points";
      EXPECT_NEAR(*m.inverse(regression_D(1.9)), 1.9, tol::kModelInverse);
      EXPECT_FALSE(m.inverse(0.0).has_value());
    }
  }
}

TEST(ModelCurve, SplineIsExactForACubicInLogCaWithUnequalSpacing) {
  // The not-a-knot spline reproduces cubics; the end rows' third-derivative closure included.
  const auto cubic = [](double ca) {
    const double x = std::log(ca);
    return 0.2 + 0.15 * x + 0.03 * x * x - 0.004 * x * x * x;
  };
  const std::vector<double> ca{0.3, 0.5, 0.6, 1.1, 2.0, 2.3, 4.1, 9.0};
  std::vector<double> d;
  for (const double c : ca) d.push_back(cubic(c));
  const ModelCurve m(ca, d, "cubic");
  EXPECT_LT(interpolation_error(cubic, m), tol::kModelCubicExact);
  // Three points: the parabola through them, exact for a quadratic in log Ca.
  const auto quadratic = [](double c) {
    return 0.1 + 0.2 * std::log(c) + 0.05 * std::pow(std::log(c), 2);
  };
  const ModelCurve p({1.0, 1.7, 4.0}, {quadratic(1.0), quadratic(1.7), quadratic(4.0)});
  EXPECT_LT(interpolation_error(quadratic, p), tol::kModelCubicExact);
}

TEST(ModelCurve, SplineConvergesAtFourthOrderAndPchipAtSecond) {
  // Doubling the points of a smooth curve divides the spline's error by about 2^4 and pchip's
  // (Fritsch-Butland slopes, one-sided at the ends) by about 2^2-2^3.
  const auto error = [](ModelInterpolant kind, int n) {
    return interpolation_error(saturating_D, sampled_model(saturating_D, 0.2, 170.0, n, kind));
  };
  const double spline_ratio =
      error(ModelInterpolant::spline, 16) / error(ModelInterpolant::spline, 31);
  const double pchip_ratio =
      error(ModelInterpolant::pchip, 16) / error(ModelInterpolant::pchip, 31);
  std::printf(
      "error ratio on halving the spacing: spline %.1f, pchip %.1f; at 16 points: %.2e, %.2e\n",
      spline_ratio, pchip_ratio, error(ModelInterpolant::spline, 16),
      error(ModelInterpolant::pchip, 16));
  EXPECT_GT(spline_ratio, tol::kSplineOrderRatio);
  EXPECT_LT(pchip_ratio, tol::kSplineOrderRatio);
  // At 16 points (5.5 a decade, about the master curve's spacing) the spline is ten times closer.
  EXPECT_LT(error(ModelInterpolant::spline, 16), 0.1 * error(ModelInterpolant::pchip, 16));
}

TEST(ModelCurve, SplineStaysMonotoneAcrossASteepStep) {
  // A step in D that the unfiltered spline would overshoot: Hyman's filter keeps each interval
  // monotone, and the interpolant still passes through the data.
  const std::vector<double> ca{0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 6.0};
  const std::vector<double> d{0.01, 0.011, 0.012, 0.30, 0.301, 0.302, 0.303};
  const ModelCurve m(ca, d, "step");
  ASSERT_TRUE(m.increasing());
  double previous = -1.0;
  for (int k = 0; k <= 3000; ++k) {
    const double c = std::min(6.0, 0.5 * std::pow(12.0, k / 3000.0));
    const double v = m(c);
    EXPECT_GE(v, previous) << "Ca " << c;
    EXPECT_GE(v, d.front());
    EXPECT_LE(v, d.back());
    previous = v;
  }
  for (size_t k = 0; k < ca.size(); ++k) EXPECT_NEAR(m(ca[k]), d[k], tol::kModelExact);
}

TEST(ModelCurve, RejectsBadTables) {
  EXPECT_THROW(ModelCurve({1.0}, {0.1}), std::invalid_argument);
  EXPECT_THROW(ModelCurve({1.0, 1.0}, {0.1, 0.2}), std::invalid_argument);
  EXPECT_THROW(ModelCurve({0.0, 1.0}, {0.1, 0.2}), std::invalid_argument);
  const ModelCurve flat({1.0, 2.0, 3.0}, {0.1, 0.2, 0.2});
  EXPECT_FALSE(flat.increasing());
  EXPECT_THROW((void)flat.inverse(0.15), std::logic_error);
}

TEST(Fit, NoiseFreeCurveGivesTheTrueModulus) {
  const ModelCurve model = sampled_model(regression_D, 0.1, 100.0, 25);
  std::mt19937_64 rng(1);
  const FitResult fit =
      fit_shear_modulus(synthetic_curve(regression_D, 0.0, false, rng), model, kLength_um);
  EXPECT_NEAR(fit.G_s_uN_per_m / kTrueGs, 1.0, tol::kNoiseFreeFit);
  EXPECT_LT(fit.objective, 1e-20);
  ASSERT_EQ(fit.residuals.size(), 9u);
  EXPECT_NEAR(fit.residuals[4].capillary_number, 3.0 * kLength_um / kTrueGs, tol::kFittedCa);
  EXPECT_EQ(fit.residuals[4].line, 6);
}

TEST(Fit, NoisyCurveIsFittedBackWithinItsInterval) {
  const ModelCurve model = sampled_model(saturating_D, 0.1, 100.0, 30);
  std::mt19937_64 rng(7);
  const FitResult fit =
      fit_shear_modulus(synthetic_curve(saturating_D, 0.005, true, rng), model, kLength_um);
  EXPECT_TRUE(fit.weighted);
  // Measured χ² = 8.624 for this seed (8.634 with the pchip interpolant of the model).
  EXPECT_NEAR(fit.reduced_chi2, 8.624 / 8, tol::kQuotedChi2);
  EXPECT_LE(fit.ci_low_uN_per_m, kTrueGs);
  EXPECT_GE(fit.ci_high_uN_per_m, kTrueGs);
  EXPECT_NEAR(fit.G_s_uN_per_m / kTrueGs, 1.0, tol::kNoisyFitGs);
  EXPECT_FALSE(fit.ci_low_at_range_end || fit.ci_high_at_range_end);
  // Measured: 2.437 [2.363, 2.513], a half-width of 3.1 % of G_s (sd = 0.005, 9 stresses).
  const double half = 0.5 * (fit.ci_high_uN_per_m - fit.ci_low_uN_per_m) / fit.G_s_uN_per_m;
  EXPECT_GT(half, 0.005);
  EXPECT_LT(half, 0.05);
  const auto curve = fitted_curve(fit, model, kLength_um, {3.0, 1000.0});
  EXPECT_NEAR(*curve[0], saturating_D(3.0 * kLength_um / fit.G_s_uN_per_m),
              tol::kModelInterpolation);
  EXPECT_FALSE(curve[1].has_value());
}

TEST(Fit, CoverageOfTheIntervalWithKnownSds) {
  const ModelCurve model = sampled_model(saturating_D, 0.1, 100.0, 30);
  const double c = coverage(saturating_D, model, true, 200);  // measured 0.930 (Δχ² = 3.84)
  RecordProperty("coverage", std::to_string(c));
  EXPECT_GE(c, tol::kCoverageLow);
  EXPECT_LE(c, tol::kCoverageHigh);
}

TEST(Fit, CoverageOfTheIntervalWithUnknownSds) {
  const ModelCurve model = sampled_model(saturating_D, 0.1, 100.0, 30);
  const double c = coverage(saturating_D, model, false, 200);  // measured 0.940 (F form)
  RecordProperty("coverage", std::to_string(c));
  EXPECT_GE(c, tol::kCoverageLow);
  EXPECT_LE(c, tol::kCoverageHigh);
}

TEST(Fit, StressOutsideTheModelRangeNamesTheLine) {
  // The LORCA stresses span a factor 100; a model over Ca 0.5-40 covers only 80.
  const ModelCurve model = sampled_model(regression_D, 0.5, 40.0, 10);
  std::mt19937_64 rng(1);
  try {
    fit_shear_modulus(synthetic_curve(regression_D, 0.0, false, rng), model, kLength_um);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "synthetic.csv");
    EXPECT_EQ(e.key(), "line 10, column shear_stress_Pa");
    EXPECT_EQ(e.value(), "30");
  }
}

TEST(Fit, IntervalStopsAtTheRangeEnd) {
  // A narrow model range: G_s can vary by only a factor 1.2, so the interval is clipped.
  const ModelCurve model = sampled_model(saturating_D, 0.2, 120.0, 30);
  std::mt19937_64 rng(3);
  const FitResult fit =
      fit_shear_modulus(synthetic_curve(saturating_D, 0.2, true, rng), model, kLength_um);
  EXPECT_TRUE(fit.ci_low_at_range_end || fit.ci_high_at_range_end);
  EXPECT_GE(fit.ci_low_uN_per_m, fit.range_low_uN_per_m);
  EXPECT_LE(fit.ci_high_uN_per_m, fit.range_high_uN_per_m);
}

TEST(Fit, UnweightedNeedsTwoPoints) {
  const ModelCurve model = sampled_model(regression_D, 0.1, 100.0, 10);
  MeasuredCurve one;
  one.source_path = "one.csv";
  one.points.push_back({3.0, 0.3, std::nullopt, 2});
  EXPECT_THROW(fit_shear_modulus(one, model, kLength_um), InputError);
}

TEST(PerPoint, NoiseFreeInversionReturnsTheTrueModulus) {
  const ModelCurve model = sampled_model(saturating_D, 0.1, 100.0, 30);
  // Data generated from the interpolant itself, so the inversion is exact up to the root finder.
  MeasuredCurve c;
  c.sd_column = "EI_sd";
  for (const double s : kLorcaStress_Pa)
    c.points.push_back({s, model(capillary_number(s, kTrueGs, kLength_um)), 0.01, 0});
  const std::vector<PointInversion> inv = invert_per_point(c, model, kLength_um);
  ASSERT_EQ(inv.size(), 9u);
  for (const PointInversion& q : inv) {
    ASSERT_TRUE(q.inside);
    EXPECT_NEAR(q.G_s_uN_per_m / kTrueGs, 1.0, tol::kPerPointInversion);
    EXPECT_LT(q.low_uN_per_m, q.G_s_uN_per_m);
    EXPECT_GT(q.high_uN_per_m, q.G_s_uN_per_m);
  }
}

TEST(PerPoint, PointsBeyondTheModelAreFlagged) {
  const ModelCurve model = sampled_model(regression_D, 1.25, 2.25, 5);
  MeasuredCurve c;
  c.points.push_back({1.5, 0.15, std::nullopt, 2});  // inside D(1.25..2.25) = 0.149..0.242
  c.points.push_back({30.0, 0.6, std::nullopt, 3});  // beyond
  const std::vector<PointInversion> inv = invert_per_point(c, model, kLength_um);
  EXPECT_TRUE(inv[0].inside);
  EXPECT_TRUE(std::isnan(inv[0].low_uN_per_m));  // no SD, no interval
  EXPECT_FALSE(inv[1].inside);
  EXPECT_TRUE(std::isnan(inv[1].G_s_uN_per_m));
}
