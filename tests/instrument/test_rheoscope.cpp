// The rheoscope's pieces: the silhouette ellipse, the lognormal G_s nodes and the sampling of
// cells at random phases, on inputs whose answers are known.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "core/errors.hpp"
#include "instrument/protocol_config.hpp"
#include "instrument/rheoscope.hpp"
#include "instrument_tolerances.hpp"

namespace vekta::instrument {
namespace {

constexpr double kPi = 3.141592653589793;

TEST(Rheoscope, SilhouetteEllipseOfAnExactEllipse) {
  for (const auto& [a, b, angle] : {std::tuple{4.0, 2.0, 0.0}, std::tuple{5.0, 1.5, 0.5},
                                    std::tuple{3.0, 2.9, -1.0}, std::tuple{2.0, 2.0, 0.0}}) {
    const double d = silhouette_deformation(optics::rasterise_ellipse(256, 0.1, a, b, angle));
    EXPECT_NEAR(d, (a - b) / (a + b), tol::kSilhouetteEllipseD) << a << " " << b << " " << angle;
  }
}

TEST(Rheoscope, LognormalNodesHaveTheRequestedMeanAndSpread) {
  const std::vector<double> few = lognormal_nodes(2.43, 0.2, 5);
  ASSERT_EQ(few.size(), 5u);
  const double s2 = std::log1p(0.04);
  EXPECT_NEAR(few[2], 2.43 * std::exp(-0.5 * s2), tol::kLognormalNodes);  // the median node
  EXPECT_NEAR(few[0] * few[4], few[2] * few[2], tol::kLognormalNodes);    // symmetric in log
  EXPECT_TRUE(std::is_sorted(few.begin(), few.end()));
  const std::vector<double> many = lognormal_nodes(2.43, 0.2, 2001);  // quadrature of the moments
  const double mean = std::accumulate(many.begin(), many.end(), 0.0) / 2001.0;
  double var = 0;
  for (double g : many) var += (g - mean) * (g - mean) / 2001.0;
  EXPECT_NEAR(mean / 2.43, 1.0, tol::kLognormalMean);
  EXPECT_NEAR(std::sqrt(var) / mean, 0.2, tol::kLognormalCv);
  EXPECT_EQ(lognormal_nodes(2.43, 0.0, 3), std::vector<double>(3, 2.43));
  EXPECT_THROW(lognormal_nodes(-1.0, 0.2, 3), std::invalid_argument);
}

TEST(Rheoscope, SamplingAPeriodGivesItsMeanAndSpread) {
  // D_xy = 0.3 + 0.05 sin over one period, 400 equally spaced frames: mean 0.3, SD 0.05/√2,
  // 2.5-97.5 % at 0.3 -+ 0.05 cos(0.025 π).
  RheoscopeStratum s;
  for (int k = 0; k < 400; ++k) s.frame_D_xy.push_back(0.3 + 0.05 * std::sin(2 * kPi * k / 400.0));
  const RheoscopeDistribution d = sample_rheoscope({s}, 4000, 0.0, 7);
  const double sd = 0.05 / std::sqrt(2.0);
  EXPECT_NEAR(d.mean, 0.3, tol::kSdBand * sd / std::sqrt(4000.0));
  EXPECT_NEAR(d.sd / sd, 1.0, tol::kSampleSdRatio);
  EXPECT_NEAR(d.p975, 0.3 + 0.05 * std::cos(0.025 * kPi), tol::kSamplePercentile);
  EXPECT_NEAR(d.p025, 0.3 - 0.05 * std::cos(0.025 * kPi), tol::kSamplePercentile);
  EXPECT_EQ(std::accumulate(d.counts.begin(), d.counts.end(), 0), 4000);
  EXPECT_EQ(d.bin_edges.size(), d.counts.size() + 1);
  EXPECT_LE(d.bin_edges.front(), d.min);
  EXPECT_GE(d.bin_edges.back(), d.max);
  // Deterministic for a seed, and another seed draws other cells.
  EXPECT_EQ(sample_rheoscope({s}, 4000, 0.0, 7).samples, d.samples);
  EXPECT_NE(sample_rheoscope({s}, 4000, 0.0, 8).samples, d.samples);
}

TEST(Rheoscope, PopulationMixesGeometriesAndStrataInProportion) {
  const RheoscopeStratum normal_a{false, {0.20}}, normal_b{false, {0.30}}, swollen{true, {0.10}};
  const RheoscopeDistribution d = sample_rheoscope({normal_a, normal_b, swollen}, 10000, 0.3, 3);
  const auto n = [&](double v) { return std::count(d.samples.begin(), d.samples.end(), v); };
  // Binomial SDs: sqrt(10^4 p (1 - p)) = 46 (p = 0.3) and 48 (p = 0.35); 4 SD bands.
  EXPECT_NEAR(static_cast<double>(n(0.10)), 3000.0, tol::kSdBand * 46.0);
  EXPECT_NEAR(static_cast<double>(n(0.20)), 3500.0, tol::kSdBand * 48.0);
  EXPECT_NEAR(static_cast<double>(n(0.30)), 3500.0, tol::kSdBand * 48.0);
  EXPECT_THROW(sample_rheoscope({normal_a}, 10, 0.3, 1), std::invalid_argument);
  EXPECT_THROW(sample_rheoscope({swollen}, 10, 0.0, 1), std::invalid_argument);
}

TEST(Rheoscope, PopulationProtocolSimulatesTheLognormalNodes) {
  const std::string text =
      "[protocol]\ninstrument = \"rheoscope\"\n[cell]\nG_s_uN_per_m = [2.43]\n"
      "[sweep]\nshear_stress_Pa = [1.0, 3.0]\n[rheoscope]\nG_s_cv = 0.25\nG_s_nodes = 3\n";
  const ProtocolConfig p = parse_protocol(text, "pop.toml");
  EXPECT_EQ(simulated_G_s(p), lognormal_nodes(2.43, 0.25, 3));
  EXPECT_EQ(expand_cases(p).size(), 6u);
  try {
    parse_protocol(
        "[protocol]\ninstrument = \"rheoscope\"\n[cell]\nG_s_uN_per_m = [2.0, 3.0]\n"
        "[rheoscope]\nG_s_cv = 0.25\n",
        "two.toml");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "[rheoscope] G_s_cv");
    EXPECT_EQ(e.value(), "0.25");
  }
}

}  // namespace
}  // namespace vekta::instrument
