// The shipped master curve against freshly computed protocol curves at the same accuracy
// (issue 15): new runs of protocols/lorca_dense.toml (17 stresses over 0.3-30 Pa, 1.33x apart)
// and protocols/lorca_standard.toml (the instrument's 9, 1.78x apart), mesh (10,6), D_xy +-0.002.
//  1. The master curve's interpolant reproduces every fresh converged case's D_xy mean
//     (measured 2026-12-24 with the spline interpolant: within 2.2e-4 for both protocols).
//  2. `vekta fit` of the LoRRca healthy curve (0.3-9.5 Pa) with no --model answers in under a
//     second, and its G_s agrees with the fit against the fresh dense curve to 1e-3 (measured
//     4.9e-4), and with the fit against the fresh 9-case curve to 2e-3 (measured 1.35e-3: the 9
//     cases' own interpolant misses the master's cases by up to 8e-4 at Ca 0.45; with the pchip
//     interpolant of before it was 6.3e-3). docs/validation.md, "Master curve".
// Slow: the two protocols take about 5 min on 2 cores (290 s measured). Run with
// scripts/validate.sh -R MasterCurve.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli/model_curve.hpp"
#include "io/h5file.hpp"
#include "run_vekta.hpp"

namespace fs = std::filesystem;

namespace {

/// Runs `protocol` into dir/<name>.h5, checks the master curve's interpolant at its converged
/// cases to `case_tolerance`, and returns the G_s of `fit` against it.
double fresh_fit(const std::string& protocol, const fs::path& dir,
                 const vekta::cli::ModelFromFile& master, double case_tolerance,
                 const std::string& fit) {
  const std::string curve = (dir / (fs::path(protocol).stem().string() + ".h5")).string();
  const vekta::testing::RunResult sweep = vekta::testing::run_vekta(
      "protocol " + protocol + " -o " + curve + " --quiet --threads 2", dir);
  EXPECT_EQ(sweep.code, 0) << sweep.err;
  if (sweep.code != 0) return std::nan("");
  const vekta::io::H5File h5(curve, vekta::io::H5File::Mode::read_only);
  const std::vector<double> ca = h5.read_doubles("/curve/capillary_number"),
                            d = h5.read_doubles("/curve/D_xy_mean"),
                            ok = h5.read_doubles("/curve/converged");
  int compared = 0;
  for (size_t k = 0; k < ca.size(); ++k) {
    if (ok[k] == 0.0 || ca[k] < master.curve.Ca_min() || ca[k] > master.curve.Ca_max()) continue;
    const double diff = d[k] - master.curve(ca[k]);
    std::printf("%s, Ca %.4g: fresh D_xy %.5f, master %.5f, difference %+.1e\n",
                fs::path(protocol).stem().c_str(), ca[k], d[k], master.curve(ca[k]), diff);
    EXPECT_LT(std::abs(diff), case_tolerance) << protocol << ", Ca " << ca[k];
    ++compared;
  }
  EXPECT_GE(compared, static_cast<int>(ca.size()) - 2) << protocol;  // Ca 0.348 is below 0.45
  const vekta::testing::RunResult r = vekta::testing::run_vekta(fit + " --model " + curve, dir);
  EXPECT_EQ(r.code, 0) << r.err;
  if (r.code != 0) return std::nan("");
  const nlohmann::json f = nlohmann::json::parse(r.out);
  std::printf("%s: G_s %.6f [%.4f, %.4f]\n", fs::path(protocol).stem().c_str(),
              f["G_s_uN_per_m"].get<double>(), f["ci95_uN_per_m"][0].get<double>(),
              f["ci95_uN_per_m"][1].get<double>());
  return f["G_s_uN_per_m"].get<double>();
}

}  // namespace

TEST(MasterCurve, ReproducesFreshProtocolCurvesAndTheirFits) {
  const fs::path dir = fs::temp_directory_path() / ("vekta_master_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string src = VEKTA_SOURCE_DIR;
  // 0.3-9.49 Pa: inside the curves' Ca spans for every G_s the interval can reach.
  const std::string fit = "fit " + src + "/data/published/lorrca_healthy_blank_2024.csv" +
                          " --stress-range 0.3 9.5 --json --quiet";

  const auto t0 = std::chrono::steady_clock::now();
  const vekta::testing::RunResult master = vekta::testing::run_vekta(fit, dir);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(master.code, 0) << master.err;
  const nlohmann::json m = nlohmann::json::parse(master.out);
  ASSERT_EQ(m["model_kind"], "master curve");
  EXPECT_EQ(m["interpolant"], "spline");
  EXPECT_LT(seconds, 1.0);
  const double g_master = m["G_s_uN_per_m"].get<double>();
  std::printf("master curve: G_s %.6f [%.4f, %.4f] in %.3f s\n", g_master,
              m["ci95_uN_per_m"][0].get<double>(), m["ci95_uN_per_m"][1].get<double>(), seconds);
  const vekta::cli::ModelFromFile shipped =
      vekta::cli::read_model_curve(m["model"].get<std::string>());

  const double g_dense = fresh_fit(src + "/protocols/lorca_dense.toml", dir, shipped, 5e-4, fit);
  std::printf("relative difference, master against dense: %.2e\n",
              std::abs(g_master - g_dense) / g_dense);
  EXPECT_LT(std::abs(g_master - g_dense) / g_dense, 1e-3);

  const double g_standard =
      fresh_fit(src + "/protocols/lorca_standard.toml", dir, shipped, 5e-4, fit);
  std::printf("relative difference, master against standard: %.2e\n",
              std::abs(g_master - g_standard) / g_standard);
  EXPECT_LT(std::abs(g_master - g_standard) / g_standard, 2e-3);
  fs::remove_all(dir);
}
