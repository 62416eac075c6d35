// The capsule stepping experiment (issue 14, item 5; dissertation §3.5): a Skalak C = 1 capsule
// in planar extension with Ca raised from 1.5 to 3 in steps of 0.25 and lowered back, 10 time
// units a step, the shipped scene protocols/capsules/skalak_extension_stepping.toml ((10,10), RKC
// at 1e-6, the volume correction). It must complete the down-branch, with
//  - no hysteresis: D at the end of each step on the way down equals the way up at Ca 2-2.75;
//  - no growing mode: the step does not collapse (the session-4 code's halved from Ca 2.25 on);
//  - the volume held.
// About 3 min on one core (161 s measured). Run with scripts/validate.sh -R SteppingExperiment.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "io/h5file.hpp"
#include "run_vekta.hpp"
#include "tolerances.hpp"

namespace fs = std::filesystem;

namespace {

struct Series {
  std::vector<double> t, D, dt, volume_error;
};

/// The mean of D over (from, to].
double mean_D(const Series& s, double from, double to) {
  double sum = 0.0;
  int n = 0;
  for (size_t k = 0; k < s.t.size(); ++k)
    if (s.t[k] > from && s.t[k] <= to) sum += s.D[k], ++n;
  EXPECT_GT(n, 10) << "too few steps in (" << from << ", " << to << "]";
  return n > 0 ? sum / n : 0.0;
}

/// The median step over (from, to].
double median_dt(const Series& s, double from, double to) {
  std::vector<double> dts;
  for (size_t k = 0; k < s.t.size(); ++k)
    if (s.t[k] > from && s.t[k] <= to) dts.push_back(s.dt[k]);
  if (dts.empty()) return 0.0;
  std::nth_element(dts.begin(), dts.begin() + dts.size() / 2, dts.end());
  return dts[dts.size() / 2];
}

}  // namespace

TEST(SteppingExperiment, TheDownBranchRetracesTheUpBranch) {
  const fs::path dir = fs::temp_directory_path() / ("vekta_stepping_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string scene =
      std::string(VEKTA_SOURCE_DIR) + "/protocols/capsules/skalak_extension_stepping.toml";
  const vekta::testing::RunResult r = vekta::testing::run_vekta(
      "simulate " + scene + " -o " + (dir / "run.h5").string() + " --json --quiet", dir,
      "OMP_NUM_THREADS=1 ");
  ASSERT_EQ(r.code, 0) << r.err;
  Series s;
  {
    const vekta::io::H5File h5((dir / "run.h5").string(), vekta::io::H5File::Mode::read_only);
    s.t = h5.read_doubles("/timeseries/t");
    s.D = h5.read_doubles("/timeseries/D");
    s.dt = h5.read_doubles("/timeseries/dt");
    s.volume_error = h5.read_doubles("/timeseries/volume_error");
  }
  ASSERT_FALSE(s.t.empty());
  EXPECT_NEAR(s.t.back(), 130.0, 1e-9);
  // Step k (k = 0..12) holds its Ca on [10k, 10k + 10); up at k, down at 12 - k.
  for (int k = 2; k <= 5; ++k) {
    const double Ca = 1.5 + 0.25 * k;
    const double up = mean_D(s, 10.0 * k + 8.0, 10.0 * k + 10.0);
    const double down = mean_D(s, 10.0 * (12 - k) + 8.0, 10.0 * (12 - k) + 10.0);
    std::printf("Ca %.2f: D up %.5f, down %.5f, down - up %+.1e\n", Ca, up, down, down - up);
    EXPECT_NEAR(down, up, vekta::tol::kSteppingHysteresis) << "Ca " << Ca;
  }
  for (int k = 0; k < 13; ++k)
    EXPECT_GT(median_dt(s, 10.0 * k, 10.0 * k + 10.0), vekta::tol::kSteppingMedianStep)
        << "step " << k;
  double worst = 0.0;
  for (double v : s.volume_error) worst = std::max(worst, std::abs(v));
  EXPECT_LT(worst, vekta::tol::kSteppingVolume);
  fs::remove_all(dir);
}
