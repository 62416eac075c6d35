// `vekta bench` input checks and a tiny run: a bad bench file ends with exit 2 naming the file,
// the key and the value; a setting with its own Duffy rule is run with it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "run_vekta.hpp"

namespace fs = std::filesystem;

namespace {

class BenchCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("vekta_bench_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    std::ofstream(dir_ / "scene.toml") << "[cell]\nshape = \"sphere\"\nlaw = \"neo_hookean\"\n"
                                          "[flow]\ntype = \"shear\"\ncapillary_number = 0.3\n"
                                          "[time]\nt_end = 0.02\n[output]\nframe_interval = 10.0\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write_bench(const std::string& setting) {
    std::ofstream(dir_ / "bench.toml")
        << "[bench]\nscene = \"scene.toml\"\n"
           "[reference]\nelements = 6\npoints = 6\nscheme = \"rk4\"\ndt = 1e-3\n"
           "[[setting]]\n"
        << setting;
  }
  vekta::testing::RunResult bench(const std::string& options = "") {
    return vekta::testing::run_vekta("bench " + (dir_ / "bench.toml").string() + " -o " +
                                         (dir_ / "bench.csv").string() + " --quiet" + options,
                                     dir_);
  }
  fs::path dir_;
};

}  // namespace

TEST_F(BenchCli, ADuffyRuleNeedsBothItsKeys) {
  write_bench("elements = 6\npoints = 4\nscheme = \"rk4\"\ndt = 1e-2\nsingular_radial = 20\n");
  const vekta::testing::RunResult r = bench();
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("bench.toml"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("singular_angular"), std::string::npos) << r.err;
}

TEST_F(BenchCli, ASettingWithItsOwnDuffyRuleRunsAndIsLabelledWithIt) {
  write_bench(
      "elements = 6\npoints = 4\nscheme = \"rk4\"\ndt = 1e-2\nsingular_radial = "
      "12\nsingular_angular = 8\n");
  const vekta::testing::RunResult r = bench();
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(dir_ / "bench.csv");
  const std::string csv((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(csv.find("Duffy 12x8"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",complete,"), std::string::npos) << csv;
}

TEST_F(BenchCli, PointsAboveTheSolversLimitAreAnInputError) {
  write_bench("elements = 6\npoints = 17\nscheme = \"rk4\"\ndt = 1e-2\n");
  const vekta::testing::RunResult r = bench();
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("points = 17"), std::string::npos) << r.err;
}

// The figure's data holds every measured setting, under its literal name, and its script fixes
// no range: both log axes autoscale over all the points.
TEST_F(BenchCli, FigureDrawsEverySettingOnAutoscaledAxes) {
  write_bench(
      "elements = 6\npoints = 4\nscheme = \"rk4\"\ndt = 1e-2\n"
      "[[setting]]\nelements = 6\npoints = 5\nscheme = \"rk4\"\ndt = 1e-2\n");
  const vekta::testing::RunResult r = bench(" --png " + (dir_ / "fig.png").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_GT(fs::file_size(dir_ / "fig.png"), 1000u);
  std::ifstream d(dir_ / "fig.dat"), g(dir_ / "fig.gp");
  const std::string data((std::istreambuf_iterator<char>(d)), std::istreambuf_iterator<char>());
  const std::string script((std::istreambuf_iterator<char>(g)), std::istreambuf_iterator<char>());
  int drawn = 0;
  std::istringstream lines(data);
  for (std::string line; std::getline(lines, line);)
    if (!line.empty() && line[0] != '#') ++drawn;
  EXPECT_EQ(drawn, 2) << data;
  EXPECT_NE(data.find("(6,4)"), std::string::npos) << data;
  EXPECT_NE(data.find("(6,5)"), std::string::npos) << data;
  EXPECT_EQ(script.find("range"), std::string::npos) << script;
  EXPECT_NE(script.find("noenhanced"), std::string::npos) << script;
}

TEST_F(BenchCli, ExtrapolationTimeNeedsMeasuredSteps) {
  write_bench("elements = 6\npoints = 4\nscheme = \"rk4\"\ndt = 1e-2\nextrapolate_to = 30.0\n");
  const vekta::testing::RunResult r = bench();
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("extrapolate_to"), std::string::npos) << r.err;
}

// The response lever is read like the others (a bad value names its key), labels its setting,
// and every setting reports how many times cheaper its evaluations are than the reference's.
TEST_F(BenchCli, ResponseLeverAndTheCostRatioToTheReference) {
  write_bench("elements = 6\npoints = 6\nscheme = \"rk4\"\ndt = 1e-3\nresponse = \"paired\"\n");
  const vekta::testing::RunResult bad = bench();
  EXPECT_EQ(bad.code, 2) << bad.err;
  EXPECT_NE(bad.err.find("response"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("paired"), std::string::npos) << bad.err;
  write_bench("elements = 6\npoints = 6\nscheme = \"rk4\"\ndt = 1e-3\nresponse = \"sequential\"\n");
  const vekta::testing::RunResult r = bench(" --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const nlohmann::json& s = j["settings"][0];
  EXPECT_NE(s["label"].get<std::string>().find("response sequential"), std::string::npos) << s;
  // The same mesh and scheme as the reference, so the same number of evaluations: the cost
  // ratio is the ratio of the wall times (whatever the machine's load made them).
  const double ratio = s["reference_cost_ratio"].get<double>();
  EXPECT_GT(ratio, 0.0) << s;
  EXPECT_EQ(s["steps"].get<long>(), j["reference"]["steps"].get<long>()) << s;
  EXPECT_NEAR(ratio, j["reference"]["wall_s"].get<double>() / s["wall_s"].get<double>(),
              1e-9 * ratio)
      << s;
  std::ifstream in(dir_ / "bench.csv");
  const std::string csv((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(csv.find(",reference_cost_ratio\n"), std::string::npos) << csv;
}
