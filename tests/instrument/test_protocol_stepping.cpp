// How protocol cases are stepped ([accuracy] time_scheme; instrument/protocol_run.cpp,
// stepping_for): by mesh under "auto", one scheme when forced, and a resumed case goes on with
// the scheme it began with.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>

#include "core/errors.hpp"
#include "instrument/protocol_config.hpp"
#include "instrument/protocol_run.hpp"
#include "io/h5file.hpp"

using namespace vekta;
namespace fs = std::filesystem;

namespace {

// One stress, Ca 1.96 at the default G_s; D_xy within 0.05 puts the case on (10,4).
std::string protocol(const std::string& time_scheme) {
  std::string text = "[sweep]\nshear_stress_Pa = [1.69]\n[accuracy]\nD_xy_abs_tol = 0.05\n";
  if (!time_scheme.empty()) text += "time_scheme = \"" + time_scheme + "\"\n";
  return text;
}

fs::path temp_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("vekta_stepping_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

instrument::CaseResult run(const std::string& time_scheme, const fs::path& dir, double t_max) {
  instrument::ProtocolRunOptions o;
  o.output_path = (dir / "curve.h5").string();
  o.threads = 1;
  o.quiet = true;
  o.t_max = t_max;
  const std::vector<instrument::CaseResult> rs =
      instrument::run_protocol(instrument::parse_protocol(protocol(time_scheme), "p.toml"), o);
  EXPECT_EQ(rs.size(), 1u);
  return rs.at(0);
}

std::string scene_text(const instrument::CaseResult& r) {
  return io::H5File(r.run_file, io::H5File::Mode::read_only).read_string("/scene/text");
}

std::vector<double> D_xy(const instrument::CaseResult& r) {
  return io::H5File(r.run_file, io::H5File::Mode::read_only).read_doubles("/timeseries/D_xy");
}

}  // namespace

TEST(ProtocolStepping, AutoStepsWithThePairOnlyOnCoarseMeshesAtLargerCa) {
  using instrument::CaseTimeScheme;
  using instrument::CellGeometry;
  using vekta::config::TimeScheme;
  const auto step = [](CaseTimeScheme choice, int points, double Ca, CellGeometry g) {
    return instrument::stepping_for(choice, {10, points}, Ca, g, config::kErythrocyteHingePenalty);
  };
  const auto pair = [&](int points, double Ca) {
    const instrument::CaseStepping s =
        step(CaseTimeScheme::automatic, points, Ca, CellGeometry::normal);
    EXPECT_EQ(s.scheme, TimeScheme::adaptive) << points << " " << Ca;
    EXPECT_EQ(s.tolerance, 1e-5);
  };
  const auto rkc = [&](int points, double Ca, CellGeometry g) {
    const instrument::CaseStepping s = step(CaseTimeScheme::automatic, points, Ca, g);
    EXPECT_EQ(s.scheme, TimeScheme::rkc) << points << " " << Ca;
    EXPECT_EQ(s.tolerance, 1e-4);
  };
  for (int points : {4, 5, 6})
    for (double Ca : {1.0, 3.48, 170.0}) pair(points, Ca);
  for (int points : {4, 5}) pair(points, 0.6);
  for (int points : {4, 5}) rkc(points, 0.59, CellGeometry::normal);
  for (int points : {8, 10, 12}) rkc(points, 1.5, CellGeometry::normal);
  for (double Ca : {0.2, 0.6, 0.99}) rkc(6, Ca, CellGeometry::normal);
  for (int points : {5, 6})
    for (double Ca : {1.1, 3.48}) rkc(points, Ca, CellGeometry::swollen);  // RKC wins there
  EXPECT_EQ(step(CaseTimeScheme::rkc, 6, 3.48, CellGeometry::normal).scheme, TimeScheme::rkc);
  EXPECT_EQ(step(CaseTimeScheme::adaptive, 12, 0.2, CellGeometry::swollen).scheme,
            TimeScheme::adaptive);
}

TEST(ProtocolStepping, TheKeyIsReadAndABadValueNamesIt) {
  EXPECT_EQ(instrument::parse_protocol("", "p.toml").accuracy.time_scheme,
            instrument::CaseTimeScheme::automatic);
  EXPECT_EQ(instrument::parse_protocol(protocol("rkc"), "p.toml").accuracy.time_scheme,
            instrument::CaseTimeScheme::rkc);
  try {
    instrument::parse_protocol(protocol("rk4"), "bad.toml");
    ADD_FAILURE() << "rk4 accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "[accuracy] time_scheme");
    EXPECT_NE(std::string(e.what()).find("rk4"), std::string::npos) << e.what();
  }
}

TEST(ProtocolStepping, EachCaseSceneRecordsItsScheme) {
  const fs::path a = temp_dir("auto"), r = temp_dir("rkc");
  const instrument::CaseResult automatic = run("", a, 0.002);
  const instrument::CaseResult rkc = run("rkc", r, 0.002);
  ASSERT_EQ(automatic.status, instrument::CaseStatus::complete) << automatic.failure;
  ASSERT_EQ(rkc.status, instrument::CaseStatus::complete) << rkc.failure;
  EXPECT_NE(scene_text(automatic).find("scheme = \"adaptive\""), std::string::npos);
  EXPECT_NE(scene_text(rkc).find("scheme = \"rkc\""), std::string::npos);
  fs::remove_all(a);
  fs::remove_all(r);
}

// A case that reached its time cap under RKC is continued by a run with a later cap. Whatever
// the protocol says now, it goes on under RKC: bit for bit what a continuation under "rkc" gives.
TEST(ProtocolStepping, AResumedCaseGoesOnWithTheSchemeItBeganWith) {
  const fs::path kept = temp_dir("kept"), forced = temp_dir("forced");
  ASSERT_EQ(run("rkc", kept, 0.002).status, instrument::CaseStatus::complete);
  ASSERT_EQ(run("rkc", forced, 0.002).status, instrument::CaseStatus::complete);
  const instrument::CaseResult now_auto = run("", kept, 0.004);
  const instrument::CaseResult still_rkc = run("rkc", forced, 0.004);
  ASSERT_EQ(now_auto.status, instrument::CaseStatus::complete) << now_auto.failure;
  ASSERT_EQ(still_rkc.status, instrument::CaseStatus::complete) << still_rkc.failure;
  EXPECT_EQ(D_xy(now_auto), D_xy(still_rkc));
  EXPECT_GT(D_xy(now_auto).size(), 2u);
  // The continuation under the pair is another run: the comparison above can tell them apart.
  const fs::path pair = temp_dir("pair");
  ASSERT_EQ(run("adaptive", pair, 0.002).status, instrument::CaseStatus::complete);
  const instrument::CaseResult adaptive = run("adaptive", pair, 0.004);
  EXPECT_NE(D_xy(adaptive), D_xy(still_rkc));
  for (const fs::path& d : {kept, forced, pair}) fs::remove_all(d);
}
