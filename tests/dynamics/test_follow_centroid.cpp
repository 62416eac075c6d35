// [flow] follow_centroid (dynamics/capsule_model.cpp, imposed_flow): planar extension about the
// cell's centroid. The stagnation point is a saddle: a capsule placed off it along the outflow
// axis moves away as e^{Gt} when the flow is fixed in space, and stays where it is when the flow
// follows it, with the same shape (the Stokes problem is translation invariant).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "config/scene_config.hpp"
#include "dynamics/simulation.hpp"
#include "tolerances.hpp"

using namespace vekta;
namespace fs = std::filesystem;

namespace {

// A Skalak capsule in planar extension at Ca 0.3, lambda = 1, every node solved (a symmetric
// solve would pin the centroid), RK4 with a fixed step to t = 0.4.
std::string scene_text(const std::string& follow) {
  std::string flow =
      "[flow]\ntype = \"extensional\"\ncapillary_number = 0.3\n"
      "viscosity_ratio = 1.0\n";
  if (!follow.empty()) flow += "follow_centroid = " + follow + "\n";
  return "[cell]\nshape = \"sphere\"\nlaw = \"skalak\"\nC = 1.0\n" + flow +
         "[mesh]\nelements = 6\npoints = 6\n[solver]\nsymmetry = \"none\"\n"
         "[time]\nt_end = 0.4\ndt = 0.01\n"
         "[output]\nframe_interval = 100.0\ncheckpoint_interval = 100.0\n";
}

constexpr double kOffset = 0.1;  // along x, the outflow axis, in capsule radii

dynamics::RunOutcome run(const std::string& follow, double offset) {
  const config::SceneConfig scene = config::parse_scene(scene_text(follow), "follow.toml");
  dynamics::Simulation sim(scene);
  Eigen::Matrix3Xd x = dynamics::rest_positions(scene.cell, sim.mesh());
  x.row(0).array() += offset;
  const fs::path out =
      fs::temp_directory_path() / ("follow_" + follow + "_" + std::to_string(::getpid()) + ".h5");
  dynamics::RunOptions opt;
  opt.output_path = out.string();
  opt.quiet = true;
  opt.initial_x = &x;
  dynamics::RunOutcome r = sim.run(opt);
  fs::remove(out);
  return r;
}

}  // namespace

TEST(FollowCentroid, IsOnByDefaultInExtensionOnly) {
  EXPECT_TRUE(config::parse_scene(scene_text(""), "e.toml").flow.follow_centroid);
  EXPECT_FALSE(config::parse_scene("[flow]\ntype = \"shear\"\n", "s.toml").flow.follow_centroid);
  EXPECT_FALSE(config::parse_scene(scene_text("false"), "e.toml").flow.follow_centroid);
}

TEST(FollowCentroid, AnOffCentreCapsuleStaysPutWithTheSameShape) {
  const dynamics::RunOutcome fixed = run("false", kOffset);
  const dynamics::RunOutcome follows = run("true", kOffset);
  const dynamics::RunOutcome centred = run("false", 0.0);
  for (const dynamics::RunOutcome* r : {&fixed, &follows, &centred})
    ASSERT_EQ(r->status, dynamics::RunStatus::complete) << r->failure;
  std::printf(
      "centroid x: fixed %.12f (0.1 e^0.4 = %.12f), followed %.3e off; D %.3e and %.3e "
      "off the centred capsule's\n",
      fixed.final.centroid.x(), kOffset * std::exp(0.4), follows.final.centroid.x() - kOffset,
      follows.final.D - centred.final.D, fixed.final.D - centred.final.D);
  // Fixed in space, the centroid is carried off by the undisturbed flow at its own position:
  // dx_c/dt = G x_c for this fore-aft symmetric shape.
  EXPECT_NEAR(fixed.final.centroid.x(), kOffset * std::exp(0.4), tol::kFollowCentroidDrift);
  EXPECT_NEAR(follows.final.centroid.x(), kOffset, tol::kFollowCentroidStill);
  // The shape is the centred capsule's, followed or not.
  EXPECT_NEAR(follows.final.D, centred.final.D, tol::kFollowCentroidShape);
  EXPECT_NEAR(fixed.final.D, centred.final.D, tol::kFollowCentroidShape);
  EXPECT_GT(follows.final.D, 0.05);  // it has deformed
}
