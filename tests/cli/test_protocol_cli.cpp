// `vekta protocol` on the shipped demo protocol, capped to a few steps per case: the sweep
// machinery (cases, ramp, curve table, reuse on a second run, exit codes), not the physics.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "io/h5file.hpp"
#include "run_vekta.hpp"
#include "tolerances.hpp"

namespace fs = std::filesystem;

namespace {

using Result = vekta::testing::RunResult;
Result run(const std::string& args, const fs::path& dir) {
  return vekta::testing::run_vekta(args, dir);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("vekta_protocol_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST(ProtocolCli, DemoSweepWritesCurveAndReusesFinishedCases) {
  const fs::path dir = temp_dir(), curve = dir / "demo.h5";
  const std::string args = "protocol " + std::string(VEKTA_SOURCE_DIR) +
                           "/protocols/demo.toml -o " + curve.string() + " --t-max 0.002 --json";
  const Result first = run(args, dir);
  ASSERT_EQ(first.code, 0) << first.err;
  const nlohmann::json j = nlohmann::json::parse(first.out);
  ASSERT_EQ(j["cases"].size(), 3u);
  // 3 Pa, 2.43 µN/m.
  EXPECT_NEAR(j["cases"][1]["capillary_number"].get<double>(), 3.48,
              vekta::tol::kOneUnitIn2Decimals);
  for (const auto& c : j["cases"]) {
    EXPECT_EQ(c["status"], "complete");
    EXPECT_FALSE(c["converged"].get<bool>());  // capped at t = 0.002: not steady, and says so
  }
  {
    vekta::io::H5File h5(curve.string(), vekta::io::H5File::Mode::read_only);
    std::vector<hsize_t> shape;
    const std::vector<double> s = h5.read_doubles("/curve/shear_stress_Pa", &shape);
    EXPECT_EQ(shape, (std::vector<hsize_t>{3}));
    EXPECT_DOUBLE_EQ(s[0], 0.95);
    EXPECT_EQ(h5.read_doubles("/curve/D_xy_mean").size(), 3u);
    EXPECT_EQ(h5.attribute("/", "vekta_version"), VEKTA_PROJECT_VERSION);  // which build wrote it
    vekta::io::H5File case0((dir / "demo.h5.cases" / "case_000.h5").string(),
                            vekta::io::H5File::Mode::read_only);
    EXPECT_EQ(case0.attribute("/", "vekta_commit"), h5.attribute("/", "vekta_commit"));
  }
  const Result second = run(args, dir);
  ASSERT_EQ(second.code, 0) << second.err;
  const nlohmann::json again = nlohmann::json::parse(second.out);  // must outlive the loop
  for (const auto& c : again["cases"]) EXPECT_EQ(c["status"], "reused");
  fs::remove_all(dir);
}

TEST(ProtocolCli, ImagesPerCaseWhenAsked) {
  const fs::path dir = temp_dir(), p = dir / "img.toml";
  std::ofstream(p) << "[sweep]\nshear_stress_Pa = [1.69]\n[accuracy]\nD_xy_abs_tol = 0.05\n"
                      "[output]\nimages = true\n";
  const Result r = run(
      "protocol " + p.string() + " -o " + (dir / "c.h5").string() + " --t-max 0.002 --json", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  // At 0.05 a case without pictures runs on (10,4); one that is drawn on (10,6), under the
  // images' hinge penalty, which keeps its element edges from showing (instrument/protocol_run.hpp,
  // case_hinge_penalty). The JSON says which penalty each case had.
  const nlohmann::json c = nlohmann::json::parse(r.out)["cases"][0];
  EXPECT_EQ(c["mesh"]["points"], 6) << r.out;
  EXPECT_EQ(c["hinge_penalty"], 1.5) << r.out;
  EXPECT_GT(fs::file_size(dir / "c.h5.cases" / "case_000_xy.png"), 1000u);
  EXPECT_GT(fs::file_size(dir / "c.h5.cases" / "case_000_3d.png"), 1000u);
  fs::remove_all(dir);
}

TEST(ProtocolCli, BadProtocolExitsWithCodeTwo) {
  const fs::path dir = temp_dir(), p = dir / "bad.toml";
  std::ofstream(p) << "[sweep]\nshear_stress_Pa = [3.0, 1.0]\n";
  const Result r = run("protocol " + p.string() + " -o " + (dir / "x.h5").string(), dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("shear_stress_Pa"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

TEST(ProtocolCli, RheoscopePopulationGivesADistributionPerStress) {
  // Two lognormal G_s nodes x two geometries at one stress: four cases (capped at a few
  // steps, so each is seen in its last frame), 50 cells drawn from them.
  const fs::path dir = temp_dir(), p = dir / "rheo.toml";
  std::ofstream(p)
      << "[protocol]\ninstrument = \"rheoscope\"\n"
         "[cell]\ngeometry = [\"normal\", \"swollen\"]\nG_s_uN_per_m = 2.43\n"
         "[sweep]\nshear_stress_Pa = [3.0]\n[accuracy]\nD_xy_abs_tol = 0.05\n"
         "[rheoscope]\ncells = 50\nG_s_cv = 0.3\nG_s_nodes = 2\nswollen_fraction = 0.5\n";
  const fs::path curve = dir / "rheo.h5";
  const Result r =
      run("protocol " + p.string() + " -o " + curve.string() + " --t-max 0.002 --json", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["cases"].size(), 4u);
  ASSERT_EQ(j["rheoscope"].size(), 1u);
  const nlohmann::json& d = j["rheoscope"][0];
  EXPECT_EQ(d["cells"], 50);
  EXPECT_DOUBLE_EQ(d["shear_stress_Pa"].get<double>(), 3.0);
  EXPECT_GT(d["D_xy_sd"].get<double>(), 0.0);  // two geometries and two G_s: not one value
  EXPECT_GE(d["D_xy_mean"].get<double>(), d["D_xy_min"].get<double>());
  EXPECT_LE(d["D_xy_mean"].get<double>(), d["D_xy_max"].get<double>());
  int total = 0;
  for (const auto& c : d["histogram"]["counts"]) total += c.get<int>();
  EXPECT_EQ(total, 50);
  vekta::io::H5File h5(curve.string(), vekta::io::H5File::Mode::read_only);
  EXPECT_NEAR(h5.read_doubles("/rheoscope/D_xy_mean")[0], d["D_xy_mean"].get<double>(),
              vekta::tol::kSameValueTwoOutputs);
  EXPECT_EQ(h5.read_doubles("/rheoscope/stress_000/samples").size(), 50u);
  // Capped after a few steps, no case has its periodic state: the reading says so.
  EXPECT_FALSE(d["converged"].get<bool>());
  EXPECT_EQ(h5.read_doubles("/rheoscope/converged")[0], 0.0);
  // vekta plot draws rheoscope files side by side, and refuses to mix them with a curve's data.
  const Result plot =
      run("plot " + curve.string() + " " + curve.string() + " -o " + (dir / "h.png").string(), dir);
  ASSERT_EQ(plot.code, 0) << plot.err;
  EXPECT_TRUE(vekta::testing::is_png_picture(dir / "h.png"));
  const std::string csv =
      std::string(VEKTA_SOURCE_DIR) + "/data/published/lorrca_healthy_blank_2024.csv";
  const Result with_data =
      run("plot " + curve.string() + " --data " + csv + " -o " + (dir / "d.png").string(), dir);
  EXPECT_EQ(with_data.code, 2);
  EXPECT_NE(with_data.err.find("--data"), std::string::npos) << with_data.err;
  const std::string master =
      std::string(VEKTA_SOURCE_DIR) + "/data/model/normal_lambda0.1.curve.h5";
  const Result mixed =
      run("plot " + curve.string() + " " + master + " -o " + (dir / "m.png").string(), dir);
  EXPECT_EQ(mixed.code, 2);
  EXPECT_NE(mixed.err.find("cannot share a plot"), std::string::npos) << mixed.err;
  const Result two = run("plot " + master + " " + master + " -o " + (dir / "t.png").string(), dir);
  EXPECT_EQ(two.code, 2);
  EXPECT_NE(two.err.find("one ektacytometer curve per plot"), std::string::npos) << two.err;
  const Result not_hdf5 = run("plot " + p.string() + " -o " + (dir / "n.png").string(), dir);
  EXPECT_EQ(not_hdf5.code, 2);
  EXPECT_NE(not_hdf5.err.find("not an HDF5 file"), std::string::npos) << not_hdf5.err;
  for (const char* name : {"d.png", "m.png", "t.png", "n.png"})
    EXPECT_FALSE(fs::exists(dir / name)) << name;
  fs::remove_all(dir);
}

TEST(ProtocolCli, SweepStoppedAfterItsFirstCaseResumesToTheSameCurve) {
  // One ramp of two stresses, capped at a few steps per case. The "killed" sweep is the state a
  // kill after the first case leaves: that case's complete file and nothing else. Resuming it
  // must reuse the first case (its final shape continues the ramp from its checkpoint) and give
  // the uninterrupted sweep's curve.
  const fs::path dir = temp_dir(), p = dir / "ramp.toml";
  std::ofstream(p) << "[sweep]\nshear_stress_Pa = [1.0, 2.0]\n[accuracy]\nD_xy_abs_tol = 0.05\n";
  const std::string tail = " --t-max 0.004 --json --threads 1";
  const Result full =
      run("protocol " + p.string() + " -o " + (dir / "full.h5").string() + tail, dir);
  ASSERT_EQ(full.code, 0) << full.err;
  fs::create_directories(dir / "killed.h5.cases");
  fs::copy_file(dir / "full.h5.cases" / "case_000.h5", dir / "killed.h5.cases" / "case_000.h5");
  const Result resumed =
      run("protocol " + p.string() + " -o " + (dir / "killed.h5").string() + tail, dir);
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  const nlohmann::json a = nlohmann::json::parse(full.out), b = nlohmann::json::parse(resumed.out);
  EXPECT_EQ(b["cases"][0]["status"], "reused");
  EXPECT_EQ(b["cases"][1]["status"], "complete");
  vekta::io::H5File fa((dir / "full.h5").string(), vekta::io::H5File::Mode::read_only);
  vekta::io::H5File fb((dir / "killed.h5").string(), vekta::io::H5File::Mode::read_only);
  for (const char* column : {"D_xy_mean", "D_xy_range", "EI_diffraction", "capillary_number"}) {
    const std::vector<double> x = fa.read_doubles(std::string("/curve/") + column);
    const std::vector<double> y = fb.read_doubles(std::string("/curve/") + column);
    ASSERT_EQ(x.size(), 2u);
    for (size_t k = 0; k < x.size(); ++k)
      EXPECT_NEAR(x[k], y[k], vekta::tol::kProtocolResume) << column << " case " << k;
  }
  // The second case really continued the ramp: it starts from the first case's last shape.
  vekta::io::H5File c1((dir / "killed.h5.cases" / "case_001.h5").string(),
                       vekta::io::H5File::Mode::read_only);
  vekta::io::H5File c0((dir / "full.h5.cases" / "case_000.h5").string(),
                       vekta::io::H5File::Mode::read_only);
  const std::vector<double> d0 = c0.read_doubles("/timeseries/D_xy"),
                            d1 = c1.read_doubles("/timeseries/D_xy");
  EXPECT_NEAR(d1.front(), d0.back(), vekta::tol::kContinuedShape);
  EXPECT_GT(std::abs(d1.front() - d0.front()), 1e-4);  // not the rest shape
  fs::remove_all(dir);
}

// Ctrl-C during a ramp's first case: that case checkpoints and the sweep starts no further case
// (the interrupted case has no final shape, so the next would begin, and resume, from rest
// instead of the ramp). The same command then finishes the first case and ramps the second.
TEST(ProtocolCli, InterruptedSweepStartsNoFurtherCaseAndTheRerunKeepsTheRamp) {
  const fs::path dir = temp_dir(), p = dir / "ramp.toml", curve = dir / "c.h5";
  std::ofstream(p) << "[sweep]\nshear_stress_Pa = [2.0, 2.5]\n[accuracy]\nD_xy_abs_tol = 0.015\n";
  const std::string args =
      "protocol " + p.string() + " -o " + curve.string() + " --t-max 2.5 --threads 1";
  const fs::path pid = dir / "pid", rc = dir / "rc";
  // In the background: its pid, then (once it ends) its exit code, each written whole.
  const std::string background = "(" + std::string(VEKTA_BINARY) + " " + args +
                                 " >/dev/null 2>/dev/null </dev/null & echo $! >" + pid.string() +
                                 ".tmp; mv " + pid.string() + ".tmp " + pid.string() +
                                 "; wait $!; echo $? >" + rc.string() + ".tmp; mv " + rc.string() +
                                 ".tmp " + rc.string() + ") &";
  ASSERT_EQ(std::system(background.c_str()), 0);
  const fs::path first = dir / "c.h5.cases" / "case_000.h5",
                 second = dir / "c.h5.cases" / "case_001.h5";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!(fs::exists(pid) && fs::exists(first)) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(fs::exists(first)) << "the first case did not start";
  ASSERT_EQ(::kill(std::stoi(slurp(pid)), SIGINT), 0);
  while (!fs::exists(rc) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(fs::exists(rc)) << "vekta did not stop";
  EXPECT_EQ(std::stoi(slurp(rc)), 130);
  EXPECT_FALSE(fs::exists(second)) << "a case started after the interrupt";
  const Result rerun = run(args + " --json", dir);
  ASSERT_EQ(rerun.code, 0) << rerun.err;
  const nlohmann::json j = nlohmann::json::parse(rerun.out);
  EXPECT_EQ(j["cases"][0]["status"], "complete");  // resumed from its checkpoint
  EXPECT_EQ(j["cases"][1]["start"], "ramp from case 0");
  fs::remove_all(dir);
}

// A case file left by another protocol in the same output is not reused as if it were this
// one's case: exit 2 naming the file.
TEST(ProtocolCli, CaseFileOfAnotherProtocolIsAnInputError) {
  const fs::path dir = temp_dir(), p = dir / "a.toml", q = dir / "b.toml";
  std::ofstream(p) << "[sweep]\nshear_stress_Pa = [1.0]\n[accuracy]\nD_xy_abs_tol = 0.05\n";
  std::ofstream(q) << "[sweep]\nshear_stress_Pa = [2.0]\n[accuracy]\nD_xy_abs_tol = 0.05\n";
  const std::string out = " -o " + (dir / "stale.h5").string() + " --t-max 0.004 --quiet";
  ASSERT_EQ(run("protocol " + p.string() + out, dir).code, 0);
  const Result r = run("protocol " + q.string() + out, dir);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("stale.h5.cases/case_000.h5"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("another protocol"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

// One converged case (3 Pa on the coarse mesh, ~30 s), then two things that need one:
// - reused, it reads its whole steady-state analysis back (the averaging window t_start and the
//   period among it), so its instrument readings equal the first run's;
// - a chain with no ramp predecessor starts from the nearest converged case of a --seed curve:
//   the new 2.5 Pa case starts from the 3 Pa case's last shape.
TEST(ProtocolCli, ConvergedCaseIsReusedWithItsReadingsAndSeedsAnotherChain) {
  const fs::path dir = temp_dir(), p = dir / "seed.toml", q = dir / "new.toml";
  std::ofstream(p) << "[sweep]\nshear_stress_Pa = [3.0]\n[accuracy]\nD_xy_abs_tol = 0.05\n";
  std::ofstream(q) << "[sweep]\nshear_stress_Pa = [2.5]\n[accuracy]\nD_xy_abs_tol = 0.05\n";
  const std::string args =
      "protocol " + p.string() + " -o " + (dir / "seed.h5").string() + " --t-max 60 --json --quiet";
  const Result seed = run(args, dir);
  ASSERT_EQ(seed.code, 0) << seed.err;
  const Result again = run(args, dir);
  ASSERT_EQ(again.code, 0) << again.err;
  const nlohmann::json a = nlohmann::json::parse(seed.out)["cases"][0],
                       b = nlohmann::json::parse(again.out)["cases"][0];
  ASSERT_TRUE(a["converged"].get<bool>());
  EXPECT_EQ(b["status"], "reused");
  for (const char* key : {"D_xy_mean", "D_xy_range", "EI_diffraction", "D_xy_p05", "D_xy_p95",
                          "period_s", "tank_treading_Hz", "wall_seconds"})
    EXPECT_EQ(a[key].get<double>(), b[key].get<double>()) << key;
  EXPECT_EQ(a["start"], b["start"]);
  const Result r = run("protocol " + q.string() + " -o " + (dir / "new.h5").string() +
                           " --t-max 0.004 --json --quiet --seed " + (dir / "seed.h5").string(),
                       dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json c = nlohmann::json::parse(r.out)["cases"][0];
  EXPECT_NE(c["start"].get<std::string>().find("seed"), std::string::npos) << c["start"];
  vekta::io::H5File s0((dir / "seed.h5.cases" / "case_000.h5").string(),
                       vekta::io::H5File::Mode::read_only);
  vekta::io::H5File n0((dir / "new.h5.cases" / "case_000.h5").string(),
                       vekta::io::H5File::Mode::read_only);
  EXPECT_NEAR(n0.read_doubles("/timeseries/D_xy").front(),
              s0.read_doubles("/timeseries/D_xy").back(), vekta::tol::kContinuedShape);
  fs::remove_all(dir);
}

// A case that reached its --t-max without converging continues when the protocol is run again
// with a larger --t-max (it has not answered its question; the resume does not stop at once).
TEST(ProtocolCli, UnconvergedCaseContinuesToALargerTimeCap) {
  const fs::path dir = temp_dir(), p = dir / "cap.toml";
  std::ofstream(p) << "[sweep]\nshear_stress_Pa = [1.0]\n[accuracy]\nD_xy_abs_tol = 0.05\n";
  const std::string out = " -o " + (dir / "cap.h5").string() + " --quiet";
  ASSERT_EQ(run("protocol " + p.string() + out + " --t-max 0.004", dir).code, 0);
  ASSERT_EQ(run("protocol " + p.string() + out + " --t-max 0.008", dir).code, 0);
  vekta::io::H5File f((dir / "cap.h5.cases" / "case_000.h5").string(),
                      vekta::io::H5File::Mode::read_only);
  EXPECT_NEAR(f.read_doubles("/timeseries/t").back(), 0.008, vekta::tol::kTimeCap);
  fs::remove_all(dir);
}
