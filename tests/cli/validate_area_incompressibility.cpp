// What the dissertation's area control does to D_xy (docs/validation.md, "Area
// incompressibility"). The normal cell at Ca 1.5, λ = 0.1, on (10,6), from rest to its periodic
// state, with Skalak C = 1 and the adaptive prestress as a stretch factor (the dissertation's
// model, the product's default) against a locally area-incompressible membrane, C = 100, with the
// prestress as a stretch factor and as an isotropic tension. The two C = 100 forms agree
// (measured 0.2296 and 0.2312: α is 0.003 there), the C = 1 model lies 0.055 below them
// (0.1746): its prestress of α ~ 0.1 evaluates the law at stretches 10 % larger, where the
// Skalak network is stiffer in shear. About 6 min on 2 cores. Run with
// scripts/validate.sh -R AreaIncompressibility.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "run_vekta.hpp"

namespace fs = std::filesystem;

namespace {

/// D_xy mean at the periodic state of the Ca 1.5 cell with Skalak `C` and prestress `form`.
double steady_D_xy(const fs::path& dir, const std::string& C, const std::string& form) {
  const fs::path scene = dir / ("C" + C + "_" + form + ".toml");
  std::ofstream(scene) << "[cell]\nshape = \"biconcave\"\nlaw = \"skalak\"\nC = " << C
                       << "\ntilt_deg = 20.0\n"
                          "[flow]\ntype = \"shear\"\ncapillary_number = 1.5\n"
                          "viscosity_ratio = 0.1\n[mesh]\nelements = 10\npoints = 6\n"
                          "[time]\nt_end = 60\nscheme = \"rkc\"\ntolerance = 1e-4\n"
                          "until = \"steady\"\nsteady_tolerance = 1e-3\n"
                          "[prestress]\nform = \""
                       << form
                       << "\"\n[output]\nframe_interval = 0.25\ncheckpoint_interval = 2.0\n";
  const vekta::testing::RunResult r = vekta::testing::run_vekta(
      "simulate " + scene.string() + " -o " + (dir / (scene.stem().string() + ".h5")).string() +
          " --json --quiet",
      dir, "OMP_NUM_THREADS=2 ");
  EXPECT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["steady"]["converged"].get<bool>());
  const double d = j["steady"]["D_xy_mean"].get<double>();
  std::printf("Ca 1.5, (10,6), C = %s, form %s: D_xy mean %.5f, range %.5f, alpha %.4f\n",
              C.c_str(), form.c_str(), d, j["steady"]["D_xy_range"].get<double>(),
              j["final"]["alpha"].get<double>());
  return d;
}

}  // namespace

TEST(AreaIncompressibility, DissertationPrestressStiffensTheCellInShear) {
  const fs::path dir = fs::temp_directory_path() / ("vekta_area_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const double dissertation = steady_D_xy(dir, "1.0", "stretch");
  const double stretch = steady_D_xy(dir, "100.0", "stretch");
  const double tension = steady_D_xy(dir, "100.0", "tension");
  // The forms meet as the local area modulus grows, to within the ±0.002 this mesh is chosen for.
  EXPECT_NEAR(stretch, tension, 0.004);
  // The dissertation's model lies well outside that: 0.055 below, measured.
  EXPECT_GT(stretch - dissertation, 0.04);
  fs::remove_all(dir);
}
