// The shipped master curve against a freshly computed protocol curve (issue 15): `vekta fit`
// of the LoRRca healthy curve with no --model (data/model/normal_lambda0.1.curve.h5) gives the
// G_s that a fit against a new run of protocols/lorca_standard.toml at the same accuracy
// (D_xy +-0.002) gives, to 1e-3 relative, and answers in under a second. Slow: the protocol
// takes about 10 min on 2 cores. Run with scripts/validate.sh -R MasterCurve.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "run_vekta.hpp"

namespace fs = std::filesystem;

TEST(MasterCurve, FitEqualsTheFitAgainstAFreshProtocolCurve) {
  const fs::path dir = fs::temp_directory_path() / ("vekta_master_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string src = VEKTA_SOURCE_DIR;
  const std::string csv = src + "/data/published/lorrca_healthy_blank_2024.csv";
  // 0.3-9.49 Pa: inside both curves' Ca span (0.35-35) for every G_s the interval can reach.
  const std::string window = " --stress-range 0.3 9.5 --json --quiet";

  const auto t0 = std::chrono::steady_clock::now();
  const vekta::testing::RunResult master = vekta::testing::run_vekta("fit " + csv + window, dir);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(master.code, 0) << master.err;
  const nlohmann::json m = nlohmann::json::parse(master.out);
  ASSERT_EQ(m["model_kind"], "master curve");
  EXPECT_LT(seconds, 1.0);

  const vekta::testing::RunResult sweep = vekta::testing::run_vekta(
      "protocol " + src + "/protocols/lorca_standard.toml -o " + (dir / "lorca.h5").string() + " --quiet --threads 2",
      dir);
  ASSERT_EQ(sweep.code, 0) << sweep.err;
  const vekta::testing::RunResult fresh =
      vekta::testing::run_vekta("fit " + csv + " --model " + (dir / "lorca.h5").string() + window, dir);
  ASSERT_EQ(fresh.code, 0) << fresh.err;
  const nlohmann::json f = nlohmann::json::parse(fresh.out);

  const double g_master = m["G_s_uN_per_m"].get<double>(), g_fresh = f["G_s_uN_per_m"].get<double>();
  std::printf("G_s: master curve %.6f [%.4f, %.4f] in %.3f s; fresh lorca_standard %.6f [%.4f, %.4f]; "
              "relative difference %.2e\n",
              g_master, m["ci95_uN_per_m"][0].get<double>(), m["ci95_uN_per_m"][1].get<double>(), seconds, g_fresh,
              f["ci95_uN_per_m"][0].get<double>(), f["ci95_uN_per_m"][1].get<double>(),
              std::abs(g_master - g_fresh) / g_fresh);
  EXPECT_LT(std::abs(g_master - g_fresh) / g_fresh, 1e-3);
  fs::remove_all(dir);
}
