// The mesh a protocol's cases start on (instrument/protocol_run.cpp, resolution_for): the
// resolution rule's tiers for [accuracy] D_xy_abs_tol (calibrated in docs/validation.md,
// "Resolution"), the images floor and hinge penalty, and [accuracy] points, which overrides the
// rule (images included: the mesh asked for is the mesh used) and says so.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>

#include "config/scene_config.hpp"
#include "core/errors.hpp"
#include "instrument/protocol_config.hpp"
#include "instrument/protocol_run.hpp"
#include "io/h5file.hpp"

using namespace vekta;
namespace fs = std::filesystem;

namespace {

/// Options of a one-thread, quiet run of a few steps (t = 0.002) into `curve`.
instrument::ProtocolRunOptions short_run(const fs::path& curve) {
  instrument::ProtocolRunOptions o;
  o.output_path = curve.string();
  o.threads = 1;
  o.quiet = true;
  o.t_max = 0.002;
  return o;
}

/// The scene a case ran, as its file records it.
config::SceneConfig scene_of(const instrument::CaseResult& r) {
  const io::H5File h5(r.run_file, io::H5File::Mode::read_only);
  return config::parse_scene(h5.read_string("/scene/text"), r.run_file);
}

}  // namespace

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
  // A drawn case runs on (10,6) at least (with the images' hinge penalty: below); finer tiers
  // keep their mesh.
  EXPECT_EQ(points(0.05, true), 6);
  EXPECT_EQ(points(0.005, true), 6);
  EXPECT_EQ(points(0.002, true), 6);
  EXPECT_EQ(points(0.001, true), 10);
}

TEST(ProtocolResolution, ADrawnCaseCarriesTheImagesHingePenaltyAndIsSteppedByRkc) {
  const std::string base = "[sweep]\nshear_stress_Pa = [1.69]\n[accuracy]\nD_xy_abs_tol = 0.05\n";
  const std::string drawn = base + "[output]\nimages = true\n";
  const auto k = [](const std::string& text, double Ca) {
    return instrument::case_hinge_penalty(instrument::parse_protocol(text, "p.toml"), Ca);
  };
  EXPECT_EQ(k(base, 1.0), config::kErythrocyteHingePenalty);
  EXPECT_EQ(k(base, 25.0), config::kErythrocyteHingePenalty);
  // Drawn: the floor up to Ca 5, then proportional to Ca.
  EXPECT_EQ(k(drawn, 0.35), 1.5);
  EXPECT_EQ(k(drawn, 5.0), 1.5);
  EXPECT_DOUBLE_EQ(k(drawn, 25.0), 7.5);
  EXPECT_EQ(k(drawn, 1000.0), config::kMaxHingePenalty);  // what a scene accepts
  // [accuracy] hinge_penalty wins, drawn or not.
  const std::string set = "hinge_penalty = 0.5\n";
  EXPECT_EQ(k(base + set, 25.0), 0.5);
  EXPECT_EQ(k(base + set + "[output]\nimages = true\n", 25.0), 0.5);
  // "auto" steps the normal cell on (10,6) at Ca 1.5 by the explicit pair under the default
  // penalty, and by RKC under a stiffer one; a forced scheme stays forced.
  using instrument::CaseTimeScheme;
  const auto scheme = [](CaseTimeScheme choice, double hinge) {
    return instrument::stepping_for(choice, {10, 6}, 1.5, instrument::CellGeometry::normal, hinge)
        .scheme;
  };
  EXPECT_EQ(scheme(CaseTimeScheme::automatic, config::kErythrocyteHingePenalty),
            config::TimeScheme::adaptive);
  EXPECT_EQ(scheme(CaseTimeScheme::automatic, instrument::kImageHingePenaltyMin),
            config::TimeScheme::rkc);
  EXPECT_EQ(scheme(CaseTimeScheme::adaptive, instrument::kImageHingePenaltyMin),
            config::TimeScheme::adaptive);

  // Run: the case records the penalty in its scene and says why it has its mesh; the same
  // output under another penalty is another protocol's, an input error naming both.
  const fs::path dir = fs::temp_directory_path() / ("vekta_images_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  instrument::ProtocolRunOptions o = short_run(dir / "curve.h5");
  const std::vector<instrument::CaseResult> rs =
      instrument::run_protocol(instrument::parse_protocol(drawn, "p.toml"), o);
  ASSERT_EQ(rs.size(), 1u);
  EXPECT_EQ(rs[0].resolution.points, 6);
  EXPECT_NE(rs[0].mesh_reason.find("raised to (10,6) for the case images"), std::string::npos)
      << rs[0].mesh_reason;
  EXPECT_EQ(scene_of(rs[0]).numerics.hinge_penalty, instrument::kImageHingePenaltyMin);  // Ca 1.96
  EXPECT_EQ(scene_of(rs[0]).time.scheme, config::TimeScheme::rkc);
  const std::string undrawn_on_6 = "[sweep]\nshear_stress_Pa = [1.69]\n[accuracy]\npoints = 6\n";
  try {
    instrument::run_protocol(instrument::parse_protocol(undrawn_on_6, "p.toml"), o);
    ADD_FAILURE() << "a case file under another hinge penalty was reused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("hinge penalty 1.5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("hinge penalty 0.05;"), std::string::npos) << e.what();
  }
  // A hand-set k reaches the scene and the stepping (a new output: another penalty).
  o.output_path = (dir / "set.h5").string();
  const std::vector<instrument::CaseResult> hand =
      instrument::run_protocol(instrument::parse_protocol(base + set, "p.toml"), o);
  ASSERT_EQ(hand.size(), 1u);
  const config::SceneConfig scene = scene_of(hand[0]);
  EXPECT_EQ(scene.numerics.hinge_penalty, 0.5);
  EXPECT_EQ(scene.mesh.points, 4);  // not drawn: the rule's (10,4)
  EXPECT_EQ(scene.time.scheme, config::TimeScheme::rkc);
  fs::remove_all(dir);
}

TEST(ProtocolResolution, AccuracyPointsOverridesTheRuleAndTheCaseSaysWhy) {
  const fs::path dir =
      fs::temp_directory_path() / ("vekta_resolution_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  // At 0.05 the rule gives (10,4); points = 5 puts the case on (10,5).
  const std::string text =
      "[sweep]\nshear_stress_Pa = [1.69]\n[accuracy]\nD_xy_abs_tol = 0.05\npoints = 5\n";
  const instrument::ProtocolRunOptions o = short_run(dir / "curve.h5");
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
