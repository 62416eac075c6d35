// `vekta fit` against a curve file: here a synthetic model D(Ca) = 0.7 Ca / (Ca + 2) written in
// the layout of `vekta protocol`, and data generated from it at a known G_s.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/h5file.hpp"
#include "run_vekta.hpp"
#include "tolerances.hpp"

namespace fs = std::filesystem;

namespace {

double model_D(double ca) {
  return 0.7 * ca / (ca + 2.0);
}

using Result = vekta::testing::RunResult;
Result run(const std::string& args, const fs::path& dir, const std::string& launcher = "") {
  return vekta::testing::run_vekta(args, dir, launcher);
}

/// A curve file of `vekta protocol`'s layout with model_D at `intervals` + 1 log-spaced Ca over
/// [0.1, 100], every case converged, the normal cell; the protocol text gives the defaults.
void write_model(const fs::path& path, int intervals) {
  vekta::io::H5File h5(path.string(), vekta::io::H5File::Mode::create);
  h5.write_string("/protocol/text", "[protocol]\nname = \"synthetic\"\n");  // a_eq, normal
  std::vector<double> ca, d, one, zero;
  for (int k = 0; k <= intervals; ++k) {
    ca.push_back(std::pow(10.0, -1.0 + 3.0 * k / intervals));
    d.push_back(model_D(ca.back()));
    one.push_back(1.0);
    zero.push_back(0.0);
  }
  const std::vector<hsize_t> n{ca.size()};
  h5.write_doubles("/curve/capillary_number", ca.data(), n);
  h5.write_doubles("/curve/D_xy_mean", d.data(), n);
  h5.write_doubles("/curve/converged", one.data(), n);
  h5.write_doubles("/curve/swollen", zero.data(), n);
}

class FitCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("vekta_fit_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    write_model(dir_ / "model.h5", 30);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

}  // namespace

TEST_F(FitCli, RecoversKnownShearModulusFromNoiseFreeData) {
  const double G_s = 3.0, a_eq = 2.82154;  // µN/m, µm
  std::ofstream csv(dir_ / "data.csv");
  csv << "# synthetic\nshear_stress_Pa,EI,EI_sd\n";
  for (double s : {0.3, 0.53, 0.95, 1.69, 3.0, 5.33, 9.49, 16.87, 30.0})
    csv << s << "," << model_D(a_eq * s / G_s) << ",0.005\n";
  csv.close();
  const Result r = run("fit " + (dir_ / "data.csv").string() + " --model " +
                           (dir_ / "model.h5").string() + " --per-point --json",
                       dir_);
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["G_s_uN_per_m"].get<double>(), G_s, vekta::tol::kFitCliGs * G_s);
  EXPECT_LT(j["ci95_uN_per_m"][0].get<double>(), G_s);
  EXPECT_GT(j["ci95_uN_per_m"][1].get<double>(), G_s);
  EXPECT_EQ(j["residuals"].size(), 9u);
  ASSERT_EQ(j["per_point"].size(), 9u);
  EXPECT_NEAR(j["per_point"][4]["G_s_uN_per_m"].get<double>(), G_s, vekta::tol::kFitCliGs * G_s);
}

TEST_F(FitCli, StressRangeFitsOnlyTheWindowAndListsTheRest) {
  // Points outside [0.9, 6] Pa are off the model by +0.1 EI; only the window's four are fitted,
  // so G_s is still recovered, and the five others are reported as excluded.
  const double G_s = 3.0, a_eq = 2.82154;
  std::ofstream csv(dir_ / "data.csv");
  csv << "shear_stress_Pa,EI,EI_sd\n";
  for (double s : {0.3, 0.53, 0.95, 1.69, 3.0, 5.33, 9.49, 16.87, 30.0}) {
    const bool inside = s >= 0.9 && s <= 6.0;
    csv << s << "," << model_D(a_eq * s / G_s) + (inside ? 0.0 : 0.1) << ",0.005\n";
  }
  csv.close();
  const std::string base =
      "fit " + (dir_ / "data.csv").string() + " --model " + (dir_ / "model.h5").string();
  const Result r = run(base + " --stress-range 0.9 6 --json", dir_);
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["G_s_uN_per_m"].get<double>(), G_s, vekta::tol::kFitCliGs * G_s);
  EXPECT_EQ(j["residuals"].size(), 4u);
  EXPECT_EQ(j["excluded"].size(), 5u);
  const Result all = run(base + " --json", dir_);  // the whole curve is pulled off G_s
  ASSERT_EQ(all.code, 0) << all.err;
  EXPECT_GT(std::abs(nlohmann::json::parse(all.out)["G_s_uN_per_m"].get<double>() - G_s),
            0.05 * G_s);
  const Result empty = run(base + " --stress-range 40 50", dir_);
  EXPECT_EQ(empty.code, 2);
  EXPECT_NE(empty.err.find("--stress-range"), std::string::npos) << empty.err;
  const Result reversed = run(base + " --stress-range 6 0.9", dir_);
  EXPECT_EQ(reversed.code, 2);
  EXPECT_NE(reversed.err.find("--stress-range"), std::string::npos) << reversed.err;
}

TEST_F(FitCli, InterpolantIsChosenAndRecorded) {
  // A model of 9 cases 2.4x apart in Ca (a quick sweep), noise-free data at G_s = 3: both
  // interpolants fit it back, differently, and the JSON says which one was used. (Which one is
  // more accurate is ModelCurve's unit tests' business: in a fit, signed interpolation errors
  // partly cancel, so a fitted G_s does not rank them.)
  write_model(dir_ / "coarse.h5", 8);
  const double G_s = 3.0, a_eq = 2.82154;
  std::ofstream csv(dir_ / "data.csv");
  csv << "shear_stress_Pa,EI,EI_sd\n";
  for (double s : {0.3, 0.53, 0.95, 1.69, 3.0, 5.33, 9.49, 16.87, 30.0})
    csv << s << "," << model_D(a_eq * s / G_s) << ",0.005\n";
  csv.close();
  const std::string base =
      "fit " + (dir_ / "data.csv").string() + " --model " + (dir_ / "coarse.h5").string();
  const auto fitted = [&](const std::string& interpolant) {
    const Result r =
        run(base + " --json" + (interpolant.empty() ? "" : " --interpolant " + interpolant), dir_);
    EXPECT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["interpolant"], interpolant.empty() ? "spline" : interpolant);
    return j["G_s_uN_per_m"].get<double>();
  };
  const double spline = fitted(""), pchip = fitted("pchip");
  EXPECT_NEAR(spline, G_s, vekta::tol::kFitCliGs * G_s);
  EXPECT_NEAR(pchip, G_s, vekta::tol::kFitCliGs * G_s);
  EXPECT_NE(spline, pchip);
  const Result bad = run(base + " --interpolant akima", dir_);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--interpolant"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("akima"), std::string::npos) << bad.err;
}

TEST_F(FitCli, CsvWithoutEiColumnExitsWithCodeTwoNamingTheLine) {
  std::ofstream(dir_ / "bad.csv") << "shear_stress_Pa,EL\n1.0,0.2\n";
  const Result r =
      run("fit " + (dir_ / "bad.csv").string() + " --model " + (dir_ / "model.h5").string(), dir_);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.csv"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("line 1"), std::string::npos) << r.err;
}

TEST_F(FitCli, PlotWritesAPngWithMeasuredPointsAndFit) {
  {
    vekta::io::H5File h5((dir_ / "model.h5").string(), vekta::io::H5File::Mode::read_write);
    std::vector<double> s, d, lo, hi, ei;
    for (int k = 0; k <= 30; ++k) {
      const double ca = std::pow(10.0, -1.0 + 3.0 * k / 30.0);
      s.push_back(ca * 2.43 / 2.82154);
      d.push_back(model_D(ca));
      lo.push_back(d.back() - 0.03);
      hi.push_back(d.back() + 0.03);
      ei.push_back(d.back() * 0.95);
    }
    const std::vector<hsize_t> n{s.size()};
    h5.write_doubles("/curve/shear_stress_Pa", s.data(), n);
    h5.write_doubles("/curve/D_xy_p05", lo.data(), n);
    h5.write_doubles("/curve/D_xy_p95", hi.data(), n);
    h5.write_doubles("/curve/EI_diffraction", ei.data(), n);
  }
  const Result r =
      run("plot " + (dir_ / "model.h5").string() + " --data " + std::string(VEKTA_SOURCE_DIR) +
              "/data/published/lorrca_healthy_blank_2024.csv -o " + (dir_ / "c.png").string(),
          dir_);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(vekta::testing::is_png_picture(dir_ / "c.png"));
  // A fitting window: all points drawn, two or more fitted; fewer than two is a clear error.
  const std::string base =
      "plot " + (dir_ / "model.h5").string() + " --data " + std::string(VEKTA_SOURCE_DIR) +
      "/data/published/lorrca_healthy_blank_2024.csv -o " + (dir_ / "w.png").string();
  const Result windowed = run(base + " --stress-range 0.9 3.1", dir_);
  ASSERT_EQ(windowed.code, 0) << windowed.err;
  EXPECT_GT(fs::file_size(dir_ / "w.png"), 10000u);
  const Result empty = run(base + " --stress-range 40 50", dir_);
  EXPECT_EQ(empty.code, 2);
  EXPECT_NE(empty.err.find("--stress-range"), std::string::npos) << empty.err;
}

TEST_F(FitCli, LbGivesEImaxAndSSHalfOfTheLorrcaCurveInBothFormsWithoutAModel) {
  const std::string csv =
      std::string(VEKTA_SOURCE_DIR) + "/data/published/lorrca_healthy_blank_2024.csv";
  // (The G_s fit needs a window inside the master curve's Ca span; the LB parameters take every
  // point.)
  const Result r = run("fit " + csv + " --lb --stress-range 0.3 9.5 --json", dir_);
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["model_kind"], "master curve");  // no --model: the shipped curve
  EXPECT_FALSE(
      j["lorca_parameters"].contains("model"));  // a master curve has no simulated LORCA curve
  const nlohmann::json& data = j["lorca_parameters"]["data"];
  for (const char* form : {"linear", "nonlinear"}) {
    const nlohmann::json& f = data[form];
    EXPECT_EQ(f["points"], 9) << form;
    for (const auto& [value, ci] :
         {std::pair{"EI_max", "EI_max_ci95"}, std::pair{"SS_half_Pa", "SS_half_ci95_Pa"},
          std::pair{"SS_half_over_EI_max_Pa", "SS_half_over_EI_max_ci95_Pa"}}) {
      ASSERT_TRUE(f[ci][0].is_number() && f[ci][1].is_number()) << form << " " << ci;
      EXPECT_LT(f[ci][0].get<double>(), f[value].get<double>()) << form << " " << value;
      EXPECT_GT(f[ci][1].get<double>(), f[value].get<double>()) << form << " " << value;
    }
    EXPECT_NEAR(f["SS_half_over_EI_max_Pa"].get<double>(),
                f["SS_half_Pa"].get<double>() / f["EI_max"].get<double>(),
                vekta::tol::kPrintedQuotient)
        << form;
  }
  EXPECT_TRUE(data["nonlinear"]["weighted"].get<bool>());  // the CSV has EI_sd
  const Result text = run("fit " + csv + " --lb --stress-range 0.3 9.5", dir_);
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("SS½"), std::string::npos) << text.out;
}

// Without --model, vekta fit reads the shipped master curve of --geometry and --viscosity-ratio
// (data/model/, data/SOURCES.md) and runs no simulation; a pair with no shipped curve, or an
// empty data folder, ends with exit 2 naming the option and listing what is shipped.
TEST_F(FitCli, WithoutAModelFitsTheShippedMasterCurveAndSaysSo) {
  const std::string csv =
      std::string(VEKTA_SOURCE_DIR) + "/data/published/lorrca_healthy_blank_2024.csv";
  // 0.3-9.49 Pa: the stresses span a factor 32, inside the curve's Ca span (0.45-50, 111x) with
  // room.
  const Result r = run("fit " + csv + " --stress-range 0.3 9.5 --json", dir_);
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["model_kind"], "master curve");
  EXPECT_NE(j["model"].get<std::string>().find("data/model/normal_lambda0.1.curve.h5"),
            std::string::npos)
      << j["model"];
  const double G_s = j["G_s_uN_per_m"].get<double>();
  EXPECT_GT(G_s, j["ci95_uN_per_m"][0].get<double>());
  EXPECT_LT(G_s, j["ci95_uN_per_m"][1].get<double>());
  EXPECT_EQ(j["residuals"].size(), 7u);                        // 0.3 ... 9.49 Pa
  EXPECT_FALSE(fs::exists(dir_ / "lorca_standard.curve.h5"));  // no sweep was run
  const Result text = run("fit " + csv + " --stress-range 0.3 9.5", dir_);
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.err.find("shipped master curve of the normal cell at lambda = 0.1"),
            std::string::npos)
      << text.err;

  const Result swollen =
      run("fit " + csv + " --stress-range 0.3 3.1 --geometry swollen --json", dir_);
  ASSERT_EQ(swollen.code, 0) << swollen.err;
  EXPECT_NE(nlohmann::json::parse(swollen.out)["model"].get<std::string>().find(
                "swollen_lambda0.1.curve.h5"),
            std::string::npos);

  // Each shipped viscosity ratio has its own curve, and a fit against it differs from λ = 0.1's.
  const Result lambda2 =
      run("fit " + csv + " --stress-range 0.3 9.5 --viscosity-ratio 0.2 --json", dir_);
  ASSERT_EQ(lambda2.code, 0) << lambda2.err;
  const nlohmann::json j2 = nlohmann::json::parse(lambda2.out);
  EXPECT_NE(j2["model"].get<std::string>().find("normal_lambda0.2.curve.h5"), std::string::npos)
      << j2["model"];
  EXPECT_NE(j2["G_s_uN_per_m"].get<double>(), G_s);

  const Result other = run("fit " + csv + " --stress-range 0.3 9.5 --viscosity-ratio 0.37", dir_);
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.err.find("--viscosity-ratio"), std::string::npos) << other.err;
  EXPECT_NE(other.err.find("lambda = 0.37"), std::string::npos) << other.err;
  EXPECT_NE(other.err.find("normal_lambda0.1.curve.h5"), std::string::npos)
      << other.err;  // what is shipped
  const Result none =
      run("fit " + csv + " --stress-range 0.3 9.5", dir_, "VEKTA_DATA_DIR=" + dir_.string() + " ");
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.err.find("shipped: none"), std::string::npos) << none.err;
  const Result bad = run("fit " + csv + " --geometry flat", dir_);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--geometry = flat"), std::string::npos) << bad.err;
}

TEST_F(FitCli, JsonGivesTheLbParametersOfTheModelsSimulatedCurves) {
  // D = 0.7 Ca/(Ca + 2) with Ca = l σ/G_s is itself of the LB form in σ: EI_max = 0.7 and
  // SS½ = 2 G_s/l; the simulated diffraction EI (0.95 D here) has EI_max = 0.665.
  const double G_s = 2.43, a_eq = 2.82154;
  {
    vekta::io::H5File h5((dir_ / "model.h5").string(), vekta::io::H5File::Mode::read_write);
    const std::vector<double> ca = h5.read_doubles("/curve/capillary_number");
    std::vector<double> s, g, ei;
    for (const double c : ca) {
      s.push_back(c * G_s / a_eq);
      g.push_back(G_s);
      ei.push_back(0.95 * model_D(c));
    }
    const std::vector<hsize_t> n{s.size()};
    h5.write_doubles("/curve/shear_stress_Pa", s.data(), n);
    h5.write_doubles("/curve/G_s_uN_per_m", g.data(), n);
    h5.write_doubles("/curve/EI_diffraction", ei.data(), n);
  }
  std::ofstream(dir_ / "data.csv") << "shear_stress_Pa,EI\n0.95,0.26\n1.69,0.35\n3.0,0.42\n";
  const Result r = run("fit " + (dir_ / "data.csv").string() + " --model " +
                           (dir_ / "model.h5").string() + " --json",
                       dir_);
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("G_s_uN_per_m"));
  const nlohmann::json& model = j["lorca_parameters"]["model"];
  ASSERT_EQ(model.size(), 1u);
  EXPECT_EQ(model[0]["geometry"], "normal");
  for (const char* form : {"linear", "nonlinear"}) {
    EXPECT_NEAR(model[0]["D_xy_mean"][form]["EI_max"].get<double>(), 0.7,
                vekta::tol::kFitCliLbModel)
        << form;
    EXPECT_NEAR(model[0]["D_xy_mean"][form]["SS_half_Pa"].get<double>(), 2 * G_s / a_eq,
                vekta::tol::kFitCliLbModel)
        << form;
    EXPECT_NEAR(model[0]["EI_diffraction"][form]["EI_max"].get<double>(), 0.665,
                vekta::tol::kFitCliLbModel)
        << form;
    EXPECT_EQ(model[0]["D_xy_mean"][form]["points"], 31) << form;
  }
  EXPECT_EQ(j["lorca_parameters"]["data"]["linear"]["points"], 3);
}

// Data whose stresses span nearly the model's whole Ca range leave G_s almost no room: the
// interval then ends at the admissible range, and the text output says that the model curve,
// not the data, bounds it.
TEST_F(FitCli, IntervalBoundedByTheModelsRangeIsNamed) {
  const double a_eq = 2.82154;
  std::ofstream csv(dir_ / "wide.csv");
  csv << "# synthetic, stresses at Ca 0.101 ... 99 for G_s = 3\nshear_stress_Pa,EI\n";
  for (const double ca : {0.101, 0.3, 1.0, 3.0, 10.0, 30.0, 99.0})
    csv << ca * 3.0 / a_eq << "," << model_D(ca) + (ca < 1 ? 0.02 : -0.02) << "\n";
  csv.close();
  const Result r =
      run("fit " + (dir_ / "wide.csv").string() + " --model " + (dir_ / "model.h5").string(), dir_);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("bounded by the model curve"), std::string::npos) << r.out << r.err;
  const Result narrow = run("fit " + (dir_ / "wide.csv").string() + " --model " +
                                (dir_ / "model.h5").string() + " --stress-range 0.3 3.5",
                            dir_);
  ASSERT_EQ(narrow.code, 0) << narrow.err;
  EXPECT_EQ(narrow.err.find("bounded by the model curve"), std::string::npos)
      << narrow.out << narrow.err;
}
