// The mesh a protocol's cases start on (instrument/protocol_run.cpp, resolution_for): the
// resolution rule's tiers for [accuracy] D_xy_abs_tol (calibrated in docs/validation.md,
// "Resolution"), the images floor, and [accuracy] points, which overrides the rule (images
// included: the mesh asked for is the mesh used) and says so.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>

#include "instrument/protocol_config.hpp"
#include "instrument/protocol_run.hpp"

using namespace vekta;
namespace fs = std::filesystem;

TEST(ProtocolResolution, EachToleranceGetsTheCheapestMeshWhoseEstimatedErrorIsWithinIt) {
  const auto points = [](double tol, bool images = false) {
    const instrument::Resolution r = instrument::resolution_for(tol, images);
    EXPECT_EQ(r.elements, 10) << tol;
    return r.points;
  };
  // Estimated |D_xy_mean - limit|: (10,5) 1.6e-3, (10,6) 1.9e-3 (its range twice as close),
  // (10,10) 9.7e-4, (10,12) 5.4e-4, (10,14) 3.3e-4; (10,4) 0.019.
  EXPECT_EQ(points(0.1), 4);
  EXPECT_EQ(points(0.04), 4);
  EXPECT_EQ(points(0.0399), 5);
  EXPECT_EQ(points(0.005), 5);
  EXPECT_EQ(points(0.0049), 6);
  EXPECT_EQ(points(0.002), 6);
  EXPECT_EQ(points(0.0019), 10);  // (10,8) is no closer in the mean than (10,6)
  EXPECT_EQ(points(0.001), 10);
  EXPECT_EQ(points(0.0009), 12);
  EXPECT_EQ(points(0.0006), 12);
  EXPECT_EQ(points(0.0005), 14);
  EXPECT_EQ(points(1e-5), 14);  // below what the rule has measured: its finest mesh
  // A drawn case runs on (10,8) at least; finer tiers keep their mesh.
  EXPECT_EQ(points(0.05, true), 8);
  EXPECT_EQ(points(0.002, true), 8);
  EXPECT_EQ(points(0.001, true), 10);
}

TEST(ProtocolResolution, AccuracyPointsOverridesTheRuleAndTheCaseSaysWhy) {
  const fs::path dir =
      fs::temp_directory_path() / ("vekta_resolution_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  // At 0.05 the rule gives (10,4); points = 5 puts the case on (10,5).
  const std::string text =
      "[sweep]\nshear_stress_Pa = [1.69]\n[accuracy]\nD_xy_abs_tol = 0.05\npoints = 5\n";
  instrument::ProtocolRunOptions o;
  o.output_path = (dir / "curve.h5").string();
  o.threads = 1;
  o.quiet = true;
  o.t_max = 0.002;
  const std::vector<instrument::CaseResult> rs =
      instrument::run_protocol(instrument::parse_protocol(text, "p.toml"), o);
  ASSERT_EQ(rs.size(), 1u);
  EXPECT_EQ(rs[0].resolution.elements, 10);
  EXPECT_EQ(rs[0].resolution.points, 5);
  EXPECT_NE(rs[0].mesh_reason.find("set by [accuracy] points"), std::string::npos)
      << rs[0].mesh_reason;
  EXPECT_NE(rs[0].mesh_reason.find("gives (10,4)"), std::string::npos) << rs[0].mesh_reason;
  // The same protocol again reuses the case: its mesh follows from the protocol.
  const std::vector<instrument::CaseResult> again =
      instrument::run_protocol(instrument::parse_protocol(text, "p.toml"), o);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].status, instrument::CaseStatus::reused);
  EXPECT_EQ(again[0].resolution.points, 5);
  fs::remove_all(dir);
}
