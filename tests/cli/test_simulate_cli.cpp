// Runs the real `vekta` binary on scene files, as a user would.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "core/build_info.hpp"
#include "io/h5file.hpp"
#include "tolerances.hpp"

namespace fs = std::filesystem;

namespace {

struct RunResult {
  int exit_code;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class SimulateCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("vekta_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }

  RunResult run(const std::string& args) {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string cmd = std::string(VEKTA_BINARY) + " " + args + " >" + out.string() + " 2>" +
                            err.string() + " </dev/null";
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  }

  fs::path dir_;
};

const char* kScene = R"([cell]
shape = "biconcave"
law = "skalak"
C = 1.0
tilt_deg = 20.0
[flow]
type = "shear"
capillary_number = 1.5
viscosity_ratio = 0.1
[mesh]
elements = 10
points = 12
[time]
t_end = 0.0
)";

/// kScene as a short dynamic run on (10,4), RK4 steps of 0.01 to t_end, with one more line
/// `from` replaced by `to`.
std::string dynamic_scene(const std::string& t_end, const std::string& from = "",
                          const std::string& to = "") {
  std::string text = kScene;
  text.replace(text.find("points = 12"), 11, "points = 4");
  text.replace(text.find("t_end = 0.0"), 11, "t_end = " + t_end + "\ndt = 0.01\nscheme = \"rk4\"");
  if (!from.empty()) text.replace(text.find(from), from.size(), to);
  return text;
}

}  // namespace

TEST_F(SimulateCli, StaticErythrocyteGivesJsonSummaryAndHdf5) {
  const fs::path scene = write("rbc.toml", kScene);
  const fs::path h5 = dir_ / "rbc.h5";
  const RunResult r = run("simulate " + scene.string() + " -o " + h5.string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "complete");
  const auto& init = j["initial"];
  for (const char* key : {"area", "volume", "L", "W", "S", "D", "D_xy", "phi_deg"})
    ASSERT_TRUE(init.contains(key)) << key;
  EXPECT_EQ(init["length_unit"], "R0");
  // Rest cell in R0 units: L/R0 = 1 (rim radius), S/R0 ≈ 0.36 (docs/method.md §1), tilt 20°.
  EXPECT_NEAR(init["L"].get<double>(), 1.11, vekta::tol::kOneUnitIn2Decimals);
  EXPECT_NEAR(init["S"].get<double>(), 0.36, vekta::tol::kOneUnitIn2Decimals);
  EXPECT_NEAR(init["phi_deg"].get<double>(), 20.0, vekta::tol::kInitialTiltDeg);
  EXPECT_NEAR(init["area"].get<double>(), 134.0897 / (3.91 * 3.91), vekta::tol::kSummaryAreaVolume);
  EXPECT_NEAR(init["volume"].get<double>(), 94.0911 / std::pow(3.91, 3),
              vekta::tol::kSummaryAreaVolume);

  vekta::io::H5File f(h5.string(), vekta::io::H5File::Mode::read_only);
  EXPECT_EQ(f.attribute("/", "status"), "complete");
  EXPECT_EQ(f.read_string("/scene/text"), kScene);
  EXPECT_FALSE(f.read_string("/scene/resolved").empty());
  std::vector<hsize_t> shape;
  const std::vector<double> nodes = f.read_doubles("/mesh/reference_nodes", &shape);
  EXPECT_EQ(shape, (std::vector<hsize_t>{10, 12, 12, 3}));
  EXPECT_EQ(nodes.size(), 10u * 12u * 12u * 3u);
  EXPECT_NEAR(f.read_doubles("/diagnostics/initial/D_xy")[0], init["D_xy"].get<double>(),
              vekta::tol::kSameValueTwoOutputs);
  EXPECT_NEAR(f.read_doubles("/units/a_eq_um")[0], 2.82154, vekta::tol::kOneUnitIn5Decimals);
}

// `vekta --version` names the project version and the commit; every results file carries both.
TEST_F(SimulateCli, VersionFlagAndResultsFilesNameTheBuild) {
  const RunResult v = run("--version");
  ASSERT_EQ(v.exit_code, 0) << v.err;
  EXPECT_EQ(v.out, vekta::build_info::describe() + "\n");
  EXPECT_EQ(std::string(vekta::build_info::version()), VEKTA_PROJECT_VERSION);
  // A commit id as `git describe --always --dirty` writes it (no tags in this repository), or
  // "unknown" from a tree that is not a git checkout.
  const std::regex commit("[0-9a-f]{7,40}(-dirty)?|unknown");
  EXPECT_TRUE(std::regex_match(vekta::build_info::commit(), commit)) << vekta::build_info::commit();
  // Where git can read the source tree now, it could at build time (the same tree and user).
  const bool git_checkout =
      std::system(("git -C " + std::string(VEKTA_SOURCE_DIR) + " rev-parse HEAD >/dev/null 2>&1")
                      .c_str()) == 0;
  if (git_checkout) {
    EXPECT_NE(std::string(vekta::build_info::commit()), "unknown");
  }

  const fs::path scene = write("rbc.toml", kScene);
  const fs::path h5 = dir_ / "rbc.h5";
  ASSERT_EQ(run("simulate " + scene.string() + " -o " + h5.string() + " --quiet").exit_code, 0);
  vekta::io::H5File f(h5.string(), vekta::io::H5File::Mode::read_only);
  EXPECT_EQ(f.attribute("/", "vekta_version"), VEKTA_PROJECT_VERSION);
  EXPECT_EQ(f.attribute("/", "vekta_commit"), vekta::build_info::commit());
}

TEST_F(SimulateCli, BadScenesExitWithCodeTwoNamingTheKey) {
  struct Bad {
    std::string from, to, key;
  };
  const std::vector<Bad> cases = {
      {"points = 12", "points = 12\nfoo = 1", "[mesh] foo"},
      {"capillary_number = 1.5", "capillary_number = \"fast\"", "[flow] capillary_number"},
      {"viscosity_ratio = 0.1", "viscosity_ratio = -2.0", "[flow] viscosity_ratio"},
      {"\"biconcave\"", "\"cube\"", "[cell] shape"},
      {"elements = 10", "elements = 7", "[mesh] elements"},
      {"points = 12", "points = 17",
       "[mesh] points"},  // above stokes::kMaxPoints: not an internal error
      {"law = \"skalak\"", "law = \"mooney_rivlin\"", "[cell] C = 1.0"},  // Mooney-Rivlin takes psi
      {"[mesh]", "[solver]\nsingular_radial = 10\n[mesh]",  // an expert key in its old table
       "[solver] singular_radial = 10: moved to [numerics] singular_radial"},
      {"t_end = 0.0", "t_end = 0.0\nstability = 0.25",
       "[time] stability = 0.25: moved to [numerics] stability"},
  };
  for (const Bad& b : cases) {
    std::string text = kScene;
    text.replace(text.find(b.from), b.from.size(), b.to);
    const fs::path scene = write("bad.toml", text);
    const RunResult r = run("simulate " + scene.string() + " -o " + (dir_ / "x.h5").string());
    EXPECT_EQ(r.exit_code, 2) << b.key;
    EXPECT_NE(r.err.find(b.key), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(scene.string()), std::string::npos) << r.err;
  }
}

TEST_F(SimulateCli, MissingFileExitsWithCodeTwo) {
  const RunResult r = run("simulate " + (dir_ / "nope.toml").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nope.toml"), std::string::npos);
}

// --resume on a run that has already answered reports that run's real final state and leaves
// the file alone; --t-end continues it to a later time.
TEST_F(SimulateCli, ResumingACompleteRunReportsItsFinalStateOrContinuesToANewEnd) {
  const fs::path scene = write("rbc.toml", dynamic_scene("0.02")), h5 = dir_ / "rbc.h5";
  const RunResult first =
      run("simulate " + scene.string() + " -o " + h5.string() + " --json --quiet");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const nlohmann::json a = nlohmann::json::parse(first.out);
  const RunResult again = run("simulate --resume " + h5.string() + " --json");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  const nlohmann::json b = nlohmann::json::parse(again.out);
  EXPECT_TRUE(b["already_complete"].get<bool>());
  EXPECT_NE(again.err.find("already complete"), std::string::npos) << again.err;
  EXPECT_DOUBLE_EQ(b["final"]["t"].get<double>(), 0.02);
  for (const char* key : {"D", "D_xy", "L", "alpha"})
    EXPECT_EQ(b["final"][key].get<double>(), a["final"][key].get<double>()) << key;
  EXPECT_NE(b["final"]["D_xy"].get<double>(), b["initial"]["D_xy"].get<double>());
  {
    vekta::io::H5File f(h5.string(), vekta::io::H5File::Mode::read_only);
    EXPECT_EQ(f.read_doubles("/timeseries/t").size(), 3u);
    EXPECT_EQ(f.attribute("/", "status"), "complete");
  }
  const RunResult more = run("simulate --resume " + h5.string() + " --t-end 0.04 --json --quiet");
  ASSERT_EQ(more.exit_code, 0) << more.err;
  const nlohmann::json c = nlohmann::json::parse(more.out);
  EXPECT_FALSE(c.contains("already_complete"));
  EXPECT_DOUBLE_EQ(c["final"]["t"].get<double>(), 0.04);
  vekta::io::H5File f(h5.string(), vekta::io::H5File::Mode::read_only);
  const std::vector<double> t = f.read_doubles("/timeseries/t");
  ASSERT_EQ(t.size(), 5u);
  EXPECT_DOUBLE_EQ(t[2], 0.02);
  EXPECT_EQ(f.attribute("/", "status"), "complete");
}

// [cell] roll_deg turns the cell out of the shear plane: the mirror y -> -y is gone, the solve is
// the one the inversion alone reduces, and the recorded asymmetry is the roll's (0 without it).
TEST_F(SimulateCli, RollOutOfTheShearPlaneBreaksTheMirrorAndIsRecordedAsAsymmetry) {
  for (const double roll : {0.0, 5.0}) {
    const std::string text = dynamic_scene("0.01", "tilt_deg = 20.0",
                                           "tilt_deg = 20.0\nroll_deg = " + std::to_string(roll));
    const fs::path scene = write("roll.toml", text), h5 = dir_ / "roll.h5";
    const RunResult r =
        run("simulate " + scene.string() + " -o " + h5.string() + " --json --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string symmetry = nlohmann::json::parse(r.out)["solver"]["symmetry"];
    vekta::io::H5File f(h5.string(), vekta::io::H5File::Mode::read_only);
    const double a0 = f.read_doubles("/timeseries/asymmetry").front();
    // The area constraint's two solves ran fused (the default), and the summary says so.
    EXPECT_EQ(nlohmann::json::parse(r.out)["solver"]["response"], "fused");
    if (roll == 0.0) {
      EXPECT_EQ(symmetry, "m_y, C2y, inversion");
      EXPECT_LT(a0, 1e-12);
    } else {
      EXPECT_EQ(symmetry, "inversion");
      // The rim (radius ~1.1 R0 about the axis) turned by 5 deg about x moves y by ~0.1 R0 each
      // way.
      EXPECT_GT(a0, 0.1);
      EXPECT_LT(a0, 0.25);
    }
  }
}

// symmetry = "auto" reduces the solve only where the symmetric state was measured to be the
// stable one (lambda <= 2; at lambda = 5 a roll grows: docs/validation.md, "Symmetry").
TEST_F(SimulateCli, AutomaticSymmetryStaysOffWhereTheSymmetricStateIsUnstable) {
  for (const double lambda : {2.0, 5.0}) {
    const fs::path scene =
        write("lambda.toml", dynamic_scene("0.01", "viscosity_ratio = 0.1",
                                           "viscosity_ratio = " + std::to_string(lambda)));
    const RunResult r =
        run("simulate " + scene.string() + " -o " + (dir_ / "l.h5").string() + " --json --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["solver"]["symmetry"],
              lambda <= 2.0 ? "m_y, C2y, inversion" : "none")
        << lambda;
  }
}
