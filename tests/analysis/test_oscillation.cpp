#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analysis/oscillation.hpp"
#include "tolerances.hpp"

using vekta::analysis::analyse_steady_state;
using vekta::analysis::ShapeSeries;

namespace {
constexpr double kPi = std::numbers::pi;

// A tank-treading-like signal: period P, phase lag `lag` (fraction of P) of Φ behind L,
// D_xy oscillating about 0.3 with range 0.12, after an exponentially decaying transient.
ShapeSeries synthetic(double P, double lag, double t_end, double dt, double omega_tt) {
  ShapeSeries s;
  for (double t = 0.0; t <= t_end; t += dt) {
    const double ph = 2.0 * kPi * t / P, tr = std::exp(-t);
    s.t.push_back(t);
    s.L.push_back(1.2 + 0.05 * std::sin(ph) + 0.3 * tr);
    s.W.push_back(0.9 - 0.03 * std::sin(ph));
    s.S.push_back(0.3);
    s.D.push_back(0.6 + 0.02 * std::sin(ph));
    s.D_xy.push_back(0.3 + 0.06 * std::sin(ph) + 0.1 * tr);
    s.phi_deg.push_back(15.0 + 4.0 * std::sin(ph - 2.0 * kPi * lag));
    s.marker_angle.push_back(std::remainder(-omega_tt * t, 2.0 * kPi));
  }
  return s;
}
}  // namespace

TEST(SteadyState, KnownPeriodPhaseLagRangeAndMeans) {
  const ShapeSeries s = synthetic(8.5, 0.2, 60.0, 0.01, kPi / 8.5);  // half a turn per period
  const auto r = analyse_steady_state(s, 1e-4);
  EXPECT_EQ(r.regime, vekta::analysis::Regime::swinging);  // Φ swings by ±4°
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.period, 8.5, vekta::tol::kRefinedPeriod);
  EXPECT_NEAR(r.phase_lag, 0.2, vekta::tol::kPhaseLag);
  EXPECT_NEAR(r.D_xy_mean, 0.3, vekta::tol::kWindowMean);
  EXPECT_NEAR(r.D_xy_range, 0.12, vekta::tol::kSampledExtremum);
  EXPECT_NEAR(r.D_xy_min, 0.24, vekta::tol::kSampledExtremum);
  EXPECT_NEAR(r.D_xy_max, 0.36, vekta::tol::kSampledExtremum);
  EXPECT_NEAR(r.L_mean, 1.2, vekta::tol::kWindowMean);
  EXPECT_NEAR(r.phi_mean_deg, 15.0, vekta::tol::kWindowMeanDeg);
  EXPECT_NEAR(r.phi_amplitude_deg, 4.0, vekta::tol::kSampledAmplitudeDeg);
  EXPECT_NEAR(r.tank_treading_frequency, kPi / 8.5, vekta::tol::kTankTreadingFrequency);
  // A sine's 5th percentile lies at 0.3 - 0.06 cos(0.05 pi)... = 0.3 - 0.06 * sin(0.45 pi).
  EXPECT_NEAR(r.D_xy_p05, 0.3 - 0.06 * std::sin(0.45 * kPi), vekta::tol::kWindowPercentile);
}

TEST(SteadyState, NotConvergedDuringTheTransient) {
  // Three maxima of L by t = 30; the e^{-t} transient still moves the period mean by ~1e-7.
  const ShapeSeries s = synthetic(8.5, 0.2, 30.0, 0.01, kPi / 8.5);
  const auto r = analyse_steady_state(s, 1e-9);
  EXPECT_EQ(r.regime, vekta::analysis::Regime::swinging);
  EXPECT_FALSE(r.converged);
  EXPECT_GT(r.mean_change, 1e-9);
}

TEST(SteadyState, TooShortIsTransient) {
  const auto r = analyse_steady_state(synthetic(8.5, 0.2, 12.0, 0.01, kPi / 8.5), 1e-3);
  EXPECT_EQ(r.regime, vekta::analysis::Regime::transient);
  EXPECT_FALSE(r.converged);
}

TEST(SteadyState, TumblingIsDetectedWithItsHalfTurnPeriod) {
  ShapeSeries s;
  const double half_turn = 6.0;  // Φ decreases by 180° every 6 time units
  for (double t = 0.0; t <= 40.0; t += 0.01) {
    double phi = 45.0 - 180.0 * t / half_turn;
    phi = phi - 180.0 * std::floor((phi + 90.0) / 180.0);  // fold into [-90, 90)
    s.t.push_back(t);
    s.phi_deg.push_back(phi);
    s.L.push_back(1.1);
    s.W.push_back(1.0);
    s.S.push_back(0.4);
    s.D.push_back(0.5);
    s.D_xy.push_back(0.2 + 0.1 * std::cos(2.0 * kPi * t / half_turn));
  }
  const auto r = analyse_steady_state(s, 1e-4);
  EXPECT_EQ(r.regime, vekta::analysis::Regime::tumbling);
  EXPECT_NEAR(r.period, half_turn, vekta::tol::kWrapPeriod);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.D_xy_mean, 0.2, vekta::tol::kWrapWindowMean);
}

namespace {
/// Φ of a cell that swings `swings` times (±8° about 20°, period P each), then turns over
/// (Φ falls by 180° in `turn` time units), and repeats; folded into [-90, 90).
ShapeSeries intermittent_signal(int swings, double P, double turn, double t_end) {
  ShapeSeries s;
  const double cycle = swings * P + turn;
  for (double t = 0.0; t <= t_end; t += 0.01) {
    const double c = std::fmod(t, cycle), k = std::floor(t / cycle);
    double phi = c < swings * P ? 20.0 + 8.0 * std::sin(2.0 * kPi * c / P)
                                : 20.0 - 180.0 * (c - swings * P) / turn;
    phi -= 180.0 * k;
    phi = phi - 180.0 * std::floor((phi + 90.0) / 180.0);
    s.t.push_back(t);
    s.phi_deg.push_back(phi);
    s.L.push_back(1.1 + 0.02 * std::cos(2.0 * kPi * c / P));
    s.W.push_back(1.0);
    s.S.push_back(0.4);
    s.D.push_back(0.5);
    s.D_xy.push_back(0.2 + 0.05 * std::cos(2.0 * kPi * c / cycle));
  }
  return s;
}
}  // namespace

TEST(SteadyState, IntermittentIsDetectedWithItsCyclePeriod) {
  // Two swings of 4 time units, then a turn-over in 5: the cycle is 13 long.
  const auto r = analyse_steady_state(intermittent_signal(2, 4.0, 5.0, 60.0), 1e-3);
  EXPECT_EQ(r.regime, vekta::analysis::Regime::intermittent);
  EXPECT_NEAR(r.period, 13.0, vekta::tol::kIntermittentPeriod);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.D_xy_mean, 0.2, vekta::tol::kWrapWindowMean);
}

TEST(SteadyState, OneTurnOverAmongSwingsIsIntermittentNotYetConverged) {
  // A cycle of six swings and one turn-over, recorded over one and a half cycles: L's maxima
  // would pass for swinging, but the cell turned over within the last period.
  const auto r = analyse_steady_state(intermittent_signal(6, 4.0, 5.0, 40.0), 1e-3);
  EXPECT_EQ(r.regime, vekta::analysis::Regime::intermittent);
  EXPECT_FALSE(r.converged);
}

namespace {
/// Three turn-overs (at t = 4.5, 10.5, 16.5), then from t = 20 swings of ±8° and period 4.
ShapeSeries turning_then_swinging(double t_end) {
  ShapeSeries s;
  for (double t = 0.0; t <= t_end; t += 0.01) {
    double phi = t < 20.0 ? 45.0 - 180.0 * t / 6.0
                          : 45.0 - 600.0 + 8.0 * std::sin(2.0 * kPi * (t - 20.0) / 4.0);
    phi = phi - 180.0 * std::floor((phi + 90.0) / 180.0);
    s.t.push_back(t);
    s.phi_deg.push_back(phi);
    s.L.push_back(1.1 + 0.02 * std::cos(2.0 * kPi * t / 4.0));
    s.W.push_back(1.0);
    s.S.push_back(0.4);
    s.D.push_back(0.5);
    s.D_xy.push_back(0.2 + 0.01 * std::cos(2.0 * kPi * t / 4.0));
  }
  return s;
}
}  // namespace

TEST(SteadyState, TurningOverThenSwingingIsNotTumbling) {
  // At t = 30 the last turn-over is two cycles back but in the later half: not tumbling any
  // more, and not yet a settled swing.
  const auto early = analyse_steady_state(turning_then_swinging(30.0), 1e-3);
  EXPECT_EQ(early.regime, vekta::analysis::Regime::intermittent);
  EXPECT_FALSE(early.converged);
  // By t = 60 the turn-overs are in the first half and the swing is the state.
  const auto late = analyse_steady_state(turning_then_swinging(60.0), 1e-3);
  EXPECT_EQ(late.regime, vekta::analysis::Regime::swinging);
  EXPECT_NEAR(late.period, 4.0, vekta::tol::kPeriodAfterTurnOvers);
}

TEST(SteadyState, SteadyInclinationIsTankTreadingNotSwinging) {
  // A periodic shape whose Φ moves by ±0.5°: below kSwingingAmplitudeDeg.
  ShapeSeries s = synthetic(8.5, 0.2, 60.0, 0.01, kPi / 8.5);
  for (size_t k = 0; k < s.t.size(); ++k) s.phi_deg[k] = 15.0 + 0.125 * (s.phi_deg[k] - 15.0);
  const auto r = analyse_steady_state(s, 1e-4);
  EXPECT_EQ(r.regime, vekta::analysis::Regime::tank_treading);
  EXPECT_NEAR(r.phi_amplitude_deg, 0.5, vekta::tol::kSampledAmplitudeDeg);
  EXPECT_TRUE(r.converged);
}

TEST(SteadyState, FlatSignalIsSteady) {
  ShapeSeries s;
  for (double t = 0.0; t <= 10.0; t += 0.01) {
    s.t.push_back(t);
    s.L.push_back(1.3);
    s.W.push_back(0.95);
    s.S.push_back(0.8);
    s.D.push_back(0.24);
    s.D_xy.push_back(0.2);
    s.phi_deg.push_back(25.0);
  }
  const auto r = analyse_steady_state(s, 1e-6);
  EXPECT_EQ(r.regime, vekta::analysis::Regime::steady);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.D_xy_mean, 0.2, vekta::tol::kTrapezoidExact);
  EXPECT_NEAR(r.D_xy_range, 0.0, vekta::tol::kTrapezoidExact);
}

TEST(TimeAverage, TrapezoidOnNonuniformSamples) {
  const std::vector<double> t = {0.0, 0.5, 2.0, 3.0}, y = {0.0, 1.0, 4.0, 6.0};  // y = 2t
  EXPECT_NEAR(vekta::analysis::time_average(t, y, 0.25, 2.5), 2.75, vekta::tol::kTrapezoidExact);
}

// The two ways a real run fooled the plain local-maximum detector (docs/validation.md §F): a
// secondary bump on the falling side of L (at Ca = 2 a shoulder half-way down gave a 3.6
// "period" against the true 8.3), and a small ripple right after a Ca step on a ramp (its
// 0.09 "period" passed the convergence test after 30 steps).
TEST(SteadyState, ShoulderOnTheFallingSideIsNotAMaximum) {
  ShapeSeries s = synthetic(8.3, 0.2, 40.0, 0.01, kPi / 8.3);
  for (size_t k = 0; k < s.t.size(); ++k) {  // a shoulder with a local maximum, 0.006 high
    const double ph = std::fmod(s.t[k], 8.3) / 8.3;
    s.L[k] += 0.006 * std::exp(-std::pow((ph - 0.62) / 0.03, 2.0)) * 4.0;
  }
  ASSERT_GT(vekta::analysis::local_maxima(s.t, s.L).size(), 8u);  // the bumps are local maxima
  const auto r = analyse_steady_state(s, 1e-3);
  EXPECT_EQ(r.regime, vekta::analysis::Regime::swinging);
  EXPECT_NEAR(r.period, 8.3, vekta::tol::kPeriodWithShoulder);
}

TEST(SteadyState, RippleAfterACaStepIsTransient) {
  ShapeSeries s;
  for (double t = 0.0; t <= 0.25; t += 0.002) {  // a 1e-4 ripple of period 0.09
    s.t.push_back(t);
    s.L.push_back(1.45 + 1e-4 * std::sin(2 * kPi * t / 0.09) + 0.002 * t);
    s.W.push_back(0.8);
    s.S.push_back(0.3);
    s.D.push_back(0.6);
    s.D_xy.push_back(0.28 + 1e-4 * std::sin(2 * kPi * t / 0.09));
    s.phi_deg.push_back(22.0);
  }
  ASSERT_GE(vekta::analysis::local_maxima(s.t, s.L).size(), 2u);
  const auto r = analyse_steady_state(s, 1e-3);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.regime, vekta::analysis::Regime::transient);
}

TEST(SteadyState, PeriodsThatDisagreeAreNotConverged) {
  // Equal period means (a pure sine in D_xy) but L's maxima 6 then 9 apart: not yet periodic.
  ShapeSeries s;
  const double peaks[] = {2.0, 8.0, 17.0};
  for (double t = 0.0; t <= 20.0; t += 0.01) {
    double L = 1.2;
    for (double p : peaks) L += 0.05 * std::exp(-std::pow((t - p) / 1.0, 2.0));
    s.t.push_back(t);
    s.L.push_back(L);
    s.W.push_back(0.9);
    s.S.push_back(0.3);
    s.D.push_back(0.6);
    s.D_xy.push_back(0.3);
    s.phi_deg.push_back(20.0);
  }
  const auto r = analyse_steady_state(s, 1e-3);
  EXPECT_EQ(r.regime, vekta::analysis::Regime::tank_treading);
  EXPECT_NEAR(r.period, 9.0, vekta::tol::kPeriodOfUnequalMaxima);
  EXPECT_FALSE(r.converged);
}

TEST(SteadyState, PeriodThatIsNotHalfAMembraneTurnIsNotConverged) {
  // A clean periodic signal, but its period is a quarter of the membrane's half turn: a fast
  // shape mode (seen after a stress step at Ca = 35), not the tank-treading oscillation.
  const ShapeSeries fast = synthetic(2.0, 0.2, 60.0, 0.01, kPi / 8.0);
  EXPECT_FALSE(analyse_steady_state(fast, 1e-3).converged);
  const ShapeSeries right = synthetic(8.0, 0.2, 60.0, 0.01, kPi / 8.0);
  EXPECT_TRUE(analyse_steady_state(right, 1e-3).converged);
}

namespace {
/// The first sample time at which the test declares the synthetic signal converged, or -1.
double first_converged(const ShapeSeries& full, double tolerance,
                       vekta::analysis::SteadyTest test) {
  ShapeSeries s;
  for (size_t k = 0; k < full.t.size(); ++k) {
    s.t.push_back(full.t[k]);
    s.L.push_back(full.L[k]);
    s.W.push_back(full.W[k]);
    s.S.push_back(full.S[k]);
    s.D.push_back(full.D[k]);
    s.D_xy.push_back(full.D_xy[k]);
    s.phi_deg.push_back(full.phi_deg[k]);
    s.marker_angle.push_back(full.marker_angle[k]);
    if (k % 20 == 0 && s.t.size() > 5 && analyse_steady_state(s, tolerance, test).converged)
      return s.t.back();
  }
  return -1.0;
}
}  // namespace

TEST(SteadyState, SectionTestConfirmsOnePeriodEarlierWithTheSameMeans) {
  using vekta::analysis::SteadyTest;
  const double P = 8.3;
  const ShapeSeries s = synthetic(P, 0.2, 60.0, 0.01, kPi / P);
  const double t_section = first_converged(s, 1e-3, SteadyTest::section);
  const double t_means = first_converged(s, 1e-3, SteadyTest::means);
  ASSERT_GT(t_section, 0.0);
  ASSERT_GT(t_means, 0.0);
  EXPECT_LT(t_section, t_means - 0.9 * P);  // one period fewer
  const auto a = analyse_steady_state(s, 1e-3, SteadyTest::section);
  const auto b = analyse_steady_state(s, 1e-3, SteadyTest::means);
  EXPECT_NEAR(a.D_xy_mean, b.D_xy_mean, vekta::tol::kSameWindowMean);  // the same last whole period
}

TEST(SteadyState, SectionTestWaitsForASlowTransient) {
  // A transient ten times slower than the period's decay (e^{-t/10}): its section change per
  // period, 0.1 e^{-t/10} (1 - e^{-P/10}), stays above 1e-3 until t ≈ 30.
  ShapeSeries s = synthetic(8.3, 0.2, 60.0, 0.01, kPi / 8.3);
  for (size_t k = 0; k < s.t.size(); ++k)
    s.D_xy[k] += 0.1 * std::exp(-s.t[k] / 10.0) - 0.1 * std::exp(-s.t[k]);
  const double t = first_converged(s, 1e-3, vekta::analysis::SteadyTest::section);
  EXPECT_GT(t, 30.0);
}

TEST(SteadyState, TwoUnequalMaximaOfLInAHalfTurnAreOnePeriod) {
  // A swinging cell whose half membrane turn P holds two unequal maxima of L (1.25 and 1.23),
  // as the normal cell with bending at Ca 0.2 does: one period of P, not two of about P/2.
  // A fast mode whose whole state repeats every P/2 is still not a period (a transient).
  const double P = 9.27;
  for (const bool fast : {false, true}) {
    ShapeSeries s;
    for (double t = 0.0; t <= 60.0; t += 0.01) {
      const double ph = 2.0 * kPi * t / P * (fast ? 2.0 : 1.0), tr = std::exp(-t);
      s.t.push_back(t);
      s.L.push_back(1.2 + 0.04 * std::cos(2.0 * ph) + 0.01 * std::cos(ph) + 0.3 * tr);
      s.W.push_back(0.9 - 0.03 * std::cos(2.0 * ph));
      s.S.push_back(0.3);
      s.D.push_back(0.5);
      s.D_xy.push_back(0.15 + 0.14 * std::sin(ph) + 0.1 * tr);
      s.phi_deg.push_back(30.0 + 7.0 * std::sin(ph - 0.5));
      s.marker_angle.push_back(std::remainder(-kPi / P * t, 2.0 * kPi));
    }
    const auto r = analyse_steady_state(s, 1e-3);
    if (!fast) {
      EXPECT_TRUE(r.converged);
      EXPECT_NEAR(r.period, P, vekta::tol::kRefinedPeriod);
      EXPECT_EQ(r.regime, vekta::analysis::Regime::swinging);
      EXPECT_NEAR(r.D_xy_mean, 0.15, vekta::tol::kWindowMean);
      EXPECT_NEAR(r.tank_treading_frequency, kPi / P, vekta::tol::kTankTreadingFrequency);
      EXPECT_GE(r.periods, 5);
    } else {
      EXPECT_FALSE(r.converged);
      EXPECT_LT(r.period, 0.5 * P + 0.1);  // the fast mode's own period between two maxima
    }
  }
}
