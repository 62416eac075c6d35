// The normal cell at the LORCA scan's lowest stress (0.3 Pa at G_s = 2.43 µN/m: Ca 0.348, the
// case scene of protocols/lorca_standard.toml) from rest to its periodic state on (10,6), with
// the default hinge penalty. Measured from the rest shape's own jumps (hinge_reference =
// "rest") the compressed membrane folded at them and an element collapsed at t = 5.18, which
// failed the protocol; the default ("flat") converges at t ≈ 34 with D_xy mean 0.0357 (docs/
// validation.md §E). About 80 s on one core. Run with scripts/validate.sh -R LowCa.
// With bending (the dissertation's E_B) the normal cell at Ca 0.2 on (10,8) swings through a
// large angle with two unequal maxima of L per half membrane turn, a period that the section test
// must join (docs/validation.md, "Finer meshes with bending"). 79 s on 2 idle threads.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "run_vekta.hpp"
#include "tolerances.hpp"

namespace fs = std::filesystem;

namespace {
/// `vekta simulate` of the scene `text` (written to dir/name.toml) on 2 threads: its exit code,
/// stderr and parsed --json summary.
struct Simulated {
  int code;
  std::string err;
  nlohmann::json summary;
};
Simulated simulate(const fs::path& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / (name + ".toml")) << text;
  const vekta::testing::RunResult r =
      vekta::testing::run_vekta("simulate " + (dir / (name + ".toml")).string() + " -o " +
                                    (dir / (name + ".h5")).string() + " --json --quiet",
                                dir, "OMP_NUM_THREADS=2 ");
  return {r.code, r.err, r.code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json()};
}
/// The normal cell (Skalak C = 1, tilted 20°, l = a_eq) in shear at λ = 0.1 from rest on (10, N_B),
/// RKC at 1e-4 until its section repeats to 1e-3 (at most t_end); `bending`: κ, or 0 for none.
std::string shear_scene(const std::string& capillary_number, int points, int t_end,
                        const std::string& bending) {
  return "[cell]\nshape = \"biconcave\"\nlaw = \"skalak\"\nC = 1.0\ntilt_deg = 20.0\n"
         "length_unit = \"a_eq\"\nbending_modulus = " +
         bending + "\n[flow]\ntype = \"shear\"\ncapillary_number = " + capillary_number +
         "\nviscosity_ratio = 0.1\n[mesh]\nelements = 10\npoints = " + std::to_string(points) +
         "\n[time]\nt_end = " + std::to_string(t_end) +
         "\nscheme = \"rkc\"\ntolerance = 0.0001\nuntil = \"steady\"\nsteady_tolerance = 0.001\n"
         "[output]\nframe_interval = 0.25\ncheckpoint_interval = 2.0\n";
}
}  // namespace

TEST(LowCa, NormalCellAtTheLorcaScansLowestStressConvergesFromRest) {
  const fs::path dir = fs::temp_directory_path() / ("vekta_low_ca_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const Simulated r = simulate(dir, "ca0.35", shear_scene("0.34833857541359015", 6, 200, "0.0"));
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json& j = r.summary;
  ASSERT_TRUE(j["steady"]["converged"].get<bool>());
  std::printf("Ca 0.348, (10,6), from rest: D_xy mean %.5f, range %.5f, steady at t = %.2f\n",
              j["steady"]["D_xy_mean"].get<double>(), j["steady"]["D_xy_range"].get<double>(),
              j["final"]["t"].get<double>());
  // The (10,6) value of docs/validation.md §I (0.0358) within the protocol's D_xy tolerance.
  EXPECT_NEAR(j["steady"]["D_xy_mean"].get<double>(), 0.0358, vekta::tol::kProtocolDxyTolerance);
  fs::remove_all(dir);
}

TEST(LowCa, SwingingCellWithBendingAtCa0_2ConvergesWithItsHalfTurnPeriod) {
  const fs::path dir =
      fs::temp_directory_path() / ("vekta_low_ca_bending_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const Simulated r = simulate(dir, "ca0.2", shear_scene("0.2", 8, 60, "9.3e-3"));
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json& j = r.summary;
  const nlohmann::json& st = j["steady"];
  std::printf(
      "Ca 0.2, bending 9.3e-3, (10,8): %s, period %.4f, D_xy mean %.5f, range %.5f, "
      "steady at t = %.2f\n",
      st["regime"].get<std::string>().c_str(), st["period"].get<double>(),
      st["D_xy_mean"].get<double>(), st["D_xy_range"].get<double>(), j["final"]["t"].get<double>());
  ASSERT_TRUE(st["converged"].get<bool>());
  EXPECT_EQ(st["regime"].get<std::string>(), "swinging");
  // The half membrane turn, two maxima of L apart (9.270 measured; successive maxima are 2.8
  // and 6.5 apart); the orbit's D_xy mean (0.0847) within the protocols' D_xy tolerance and its
  // range (0.294; its maximum varied by 3e-3 over the first six periods) within 0.01.
  EXPECT_NEAR(
      st["period"].get<double>() * st["tank_treading_frequency"].get<double>() / std::numbers::pi,
      1.0, 0.02);
  EXPECT_GT(st["period"].get<double>(), 8.0);
  EXPECT_NEAR(st["D_xy_mean"].get<double>(), 0.0847, vekta::tol::kProtocolDxyTolerance);
  EXPECT_NEAR(st["D_xy_range"].get<double>(), 0.294, 5.0 * vekta::tol::kProtocolDxyTolerance);
  fs::remove_all(dir);
}
