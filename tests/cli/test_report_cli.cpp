// `vekta report`: a real (short) protocol run whose curve table is replaced by a known model,
// D = 0.7 Ca/(Ca + 2), so that the G_s fit to the LoRRca curve is defined; the page is checked
// by tests/cli/check_report.py (well-formed, self-contained, every image decodes, every number
// of `vekta fit --json` and of the curve table present).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/h5file.hpp"
#include "run_vekta.hpp"

namespace fs = std::filesystem;

namespace {

using Result = vekta::testing::RunResult;
Result run(const std::string& args, const fs::path& dir) {
  return vekta::testing::run_vekta(args, dir);
}

/// Creates `dir`, keeps OpenMP to one thread (ctest runs tests side by side), and runs the protocol
/// `toml` there to t = t_max into `curve` (quiet).
Result run_protocol_in(const fs::path& dir, const std::string& toml, const fs::path& curve,
                       double t_max) {
  fs::create_directories(dir);
  ::setenv("OMP_NUM_THREADS", "1", 1);
  std::ofstream(dir / "p.toml") << toml;
  return run("protocol " + (dir / "p.toml").string() + " -o " + curve.string() + " --t-max " +
                 std::to_string(t_max) + " --threads 1 --quiet",
             dir);
}

const std::string kLorrca =
    std::string(VEKTA_SOURCE_DIR) + "/data/published/lorrca_healthy_blank_2024.csv";

class ReportCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("vekta_report_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    ::setenv("OMP_NUM_THREADS", "1", 1);  // ctest runs tests side by side: no oversubscribed team
    // Two stresses, Ca 0.62 and 6.2 at G_s = 2.43 (a span wider than the fitting window's 3.3x),
    // mesh (10,4), each run to t = 0.3 (frames at t = 0 and 0.25).
    std::ofstream(dir_ / "p.toml") << "[protocol]\nname = \"report_test\"\n[sweep]\n"
                                      "shear_stress_Pa = [0.53, 5.33]\nchains = 2\n"
                                      "[accuracy]\nD_xy_abs_tol = 0.05\n";
    const Result r = run("protocol " + (dir_ / "p.toml").string() + " -o " + curve().string() +
                             " --t-max 0.3 --threads 1 --quiet",
                         dir_);
    ASSERT_EQ(r.code, 0) << r.err;
    vekta::io::H5File h5(curve().string(), vekta::io::H5File::Mode::read_write);
    const std::vector<double> ca = h5.read_doubles("/curve/capillary_number");
    std::vector<double> d, lo, hi, ei, ok;
    for (const double c : ca) {
      d.push_back(0.7 * c / (c + 2.0));
      lo.push_back(d.back() - 0.01);
      hi.push_back(d.back() + 0.01);
      ei.push_back(0.95 * d.back());
      ok.push_back(1.0);
    }
    for (const auto& [name, v] :
         {std::pair{"D_xy_mean", &d}, std::pair{"D_xy_p05", &lo}, std::pair{"D_xy_p95", &hi},
          std::pair{"EI_diffraction", &ei}, std::pair{"converged", &ok}})
      h5.replace_doubles(std::string("/curve/") + name, v->data(), {v->size()});
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path curve() const { return dir_ / "c.h5"; }
  fs::path dir_;
};

}  // namespace

TEST_F(ReportCli, OneSelfContainedPageWithEveryImageAndEveryNumber) {
  const std::string window = " --stress-range 0.9 3.1";
  const Result r = run("report " + curve().string() + " --data " + kLorrca + window + " -o " +
                           (dir_ / "report.html").string(),
                       dir_);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, (dir_ / "report.html").string() + "\n");  // its path is what it prints
  const Result fit =
      run("fit " + kLorrca + " --model " + curve().string() + window + " --per-point --json", dir_);
  ASSERT_EQ(fit.code, 0) << fit.err;
  std::ofstream(dir_ / "fit.json") << fit.out;
  const std::string cmd = std::string(VEKTA_PYTHON) + " " + VEKTA_SOURCE_DIR +
                          "/tests/cli/check_report.py " + (dir_ / "report.html").string() + " " +
                          (dir_ / "fit.json").string() + " " + curve().string() + " >" +
                          (dir_ / "check.json").string() + " 2>" + (dir_ / "check.err").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << std::ifstream(dir_ / "check.err").rdbuf();
  const nlohmann::json c = nlohmann::json::parse(std::ifstream(dir_ / "check.json"));
  EXPECT_TRUE(c["well_formed"].get<bool>());
  EXPECT_EQ(c["external_refs"].size(), 0u) << c["external_refs"];
  EXPECT_EQ(c["images"], 1 + 2 * 2);  // the curve plot, and xy and 3-D per case
  EXPECT_EQ(c["image_errors"].size(), 0u) << c["image_errors"];
  EXPECT_EQ(c["image_sizes"][1], nlohmann::json::array({440, 440}));
  EXPECT_GT(c["numbers_checked"].get<int>(), 100);
  EXPECT_EQ(c["missing"].size(), 0u) << c["missing"];
  // The assumptions are stated.
  const std::string page = vekta::testing::read_text(dir_ / "report.html");
  for (const char* phrase :
       {"no membrane viscosity", "no bending stiffness", "viscosity ratio λ = 0.1",
        "Ca = l σ / G_s with l = a_eq = 2.822 µm",
        // the settings the cases ran with: the section test, the area constraint
        "at successive maxima of L repeats within", "area control constraint",
        // the hinge penalty the cases ran with: the erythrocyte default, one number
        "penalty k = 0.05 G_s l on normal jumps"})
    EXPECT_NE(page.find(phrase), std::string::npos) << phrase;
}

TEST(ReportCliDrawn, GivesTheHingePenaltyOfDrawnCasesAsTheirRange) {
  // Drawn cases carry k = max(1.5, 0.3 Ca) (instrument/protocol_run.hpp): 1.5 at Ca 0.615 and
  // 1.857 at Ca 6.19; the report states the range and the rule, not the first case's k.
  const fs::path dir =
      fs::temp_directory_path() / ("vekta_report_drawn_" + std::to_string(::getpid()));
  const fs::path curve = dir / "d.h5";
  const Result r = run_protocol_in(dir,
                                   "[protocol]\nname = \"drawn\"\n[sweep]\nshear_stress_Pa = "
                                   "[0.53, 5.33]\n[accuracy]\nD_xy_abs_tol = 0.05\n[output]\n"
                                   "images = true\n",
                                   curve, 0.002);
  ASSERT_EQ(r.code, 0) << r.err;
  const Result rep = run("report " + curve.string() + " -o " + (dir / "d.html").string(), dir);
  ASSERT_EQ(rep.code, 0) << rep.err;
  const std::string page = vekta::testing::read_text(dir / "d.html");
  EXPECT_NE(page.find("penalty k = 1.5–1.857 G_s l (by case; drawn cases carry k = max(1.5, 0.3 "
                      "Ca)) on normal jumps"),
            std::string::npos);
  fs::remove_all(dir);
}

TEST_F(ReportCli, WithoutDataAndOnBadInput) {
  const Result r =
      run("report " + curve().string() + " -o " + (dir_ / "model.html").string(), dir_);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string page = vekta::testing::read_text(dir_ / "model.html");
  EXPECT_NE(page.find("no fit"), std::string::npos);
  EXPECT_NE(page.find("D_xy mean"), std::string::npos);  // the model's own EI_max and SS½
  const Result not_curve =
      run("report " + (dir_ / "c.h5.cases" / "case_000.h5").string() + " -o x.html", dir_);
  EXPECT_EQ(not_curve.code, 2);
  EXPECT_NE(not_curve.err.find("case_000.h5"), std::string::npos) << not_curve.err;
  const Result window = run("report " + curve().string() + " --data " + kLorrca +
                                " --stress-range 40 50 -o " + (dir_ / "w.html").string(),
                            dir_);
  EXPECT_EQ(window.code, 2);
  EXPECT_NE(window.err.find("--stress-range"), std::string::npos) << window.err;
}

TEST(ReportCliRheoscope, DrawsThePopulationBesideTheCurve) {
  const fs::path dir =
      fs::temp_directory_path() / ("vekta_report_rheo_" + std::to_string(::getpid()));
  const fs::path curve = dir / "r.h5";
  const Result r = run_protocol_in(dir,
                                   "[protocol]\nname = \"rheo_report\"\ninstrument = "
                                   "\"rheoscope\"\n[sweep]\nshear_stress_Pa = [3.0]\n"
                                   "[accuracy]\nD_xy_abs_tol = 0.05\n[rheoscope]\ncells = 40\n",
                                   curve, 0.3);
  ASSERT_EQ(r.code, 0) << r.err;
  {  // as if converged, so that the curve section draws (the reading itself stays flagged)
    vekta::io::H5File h5(curve.string(), vekta::io::H5File::Mode::read_write);
    const std::vector<double> one(h5.read_doubles("/curve/converged").size(), 1.0);
    h5.replace_doubles("/curve/converged", one.data(), {one.size()});
  }
  const Result rep = run("report " + curve.string() + " -o " + (dir / "r.html").string(), dir);
  ASSERT_EQ(rep.code, 0) << rep.err;
  const std::string page = vekta::testing::read_text(dir / "r.html");
  EXPECT_NE(page.find("alt=\"rheoscope D_xy distribution\""), std::string::npos);
  size_t images = 0;
  for (size_t at = page.find("data:image/png"); at != std::string::npos;
       at = page.find("data:image/png", at + 1))
    ++images;
  EXPECT_EQ(images, 1u + 1u + 2u);  // the curve, the distribution, and xy and 3-D of the one case
  // The curve figure is the EI curve, not a second copy of the distribution.
  const auto image_of = [&](const std::string& alt) {
    const size_t end = page.find("\" alt=\"" + alt + "\"");
    const size_t begin = page.rfind("data:image/png;base64,", end);
    return end == std::string::npos || begin == std::string::npos ? std::string()
                                                                  : page.substr(begin, end - begin);
  };
  const std::string curve_png = image_of("EI against shear stress"),
                    rheo_png = image_of("rheoscope D_xy distribution");
  ASSERT_FALSE(curve_png.empty());
  ASSERT_FALSE(rheo_png.empty());
  EXPECT_NE(curve_png, rheo_png);
  fs::remove_all(dir);
}
