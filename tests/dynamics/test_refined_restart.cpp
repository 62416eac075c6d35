// The restart of a refined protocol case (instrument/protocol_run.cpp, run_case): a shape moved
// to a finer N_B by its displacement from the rest shape continues the run as if it had been on
// the finer mesh, and a cell at rest stays at rest.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "config/scene_config.hpp"
#include "dynamics/simulation.hpp"
#include "geometry/refine.hpp"
#include "mechanics/membrane.hpp"
#include "tolerances.hpp"

using namespace vekta;
namespace fs = std::filesystem;

namespace {

// A neo-Hookean capsule in shear at Ca 0.3, lambda = 1, RK4 with a fixed step.
std::string scene_text(int nb, double t_end) {
  return "[cell]\nshape = \"sphere\"\nlaw = \"neo_hookean\"\ntilt_deg = 0.0\n"
         "[flow]\ntype = \"shear\"\ncapillary_number = 0.3\nviscosity_ratio = 1.0\n"
         "[mesh]\nelements = 6\npoints = " +
         std::to_string(nb) + "\n[time]\nt_end = " + std::to_string(t_end) +
         "\ndt = 0.004\n[output]\nframe_interval = 100.0\ncheckpoint_interval = 100.0\n";
}

dynamics::RunOutcome run(const std::string& text, const std::string& stem,
                         const Eigen::Matrix3Xd* initial = nullptr) {
  dynamics::Simulation sim(config::parse_scene(text, stem + ".toml"));
  const fs::path out =
      fs::temp_directory_path() / (stem + "_" + std::to_string(::getpid()) + ".h5");
  dynamics::RunOptions opt;
  opt.output_path = out.string();
  opt.quiet = true;
  opt.initial_x = initial;
  dynamics::RunOutcome r = sim.run(opt);
  fs::remove(out);
  return r;
}

}  // namespace

// On (6,8) to t = 0.2, interpolated to (6,10) and continued for 0.2 (the shear is steady, so
// the restart's clock may start at 0): the shape at t = 0.4 of the run that was on (6,10)
// throughout, to the (6,8) discretisation error of the first half, and closer to it than the
// run that stayed on (6,8).
TEST(RefinedRestart, ReproducesTheRunThatNeverRemeshed) {
  const dynamics::RunOutcome coarse_half = run(scene_text(8, 0.2), "refine_coarse_half");
  const dynamics::RunOutcome coarse = run(scene_text(8, 0.4), "refine_coarse");
  const dynamics::RunOutcome fine = run(scene_text(10, 0.4), "refine_fine");
  ASSERT_EQ(coarse_half.status, dynamics::RunStatus::complete) << coarse_half.failure;
  ASSERT_EQ(coarse.status, dynamics::RunStatus::complete) << coarse.failure;
  ASSERT_EQ(fine.status, dynamics::RunStatus::complete) << fine.failure;
  const geometry::SurfaceMesh m8(geometry::Topology::with_elements(6), 8),
      m10(geometry::Topology::with_elements(6), 10);
  const config::CellConfig cell = config::parse_scene(scene_text(8, 0.2), "cell.toml").cell;
  // As run_case moves it: by the displacement from each mesh's rest shape.
  const Eigen::Matrix3Xd start = geometry::interpolate_displacement_to_mesh(
      m8, coarse_half.final_x, dynamics::rest_positions(cell, m8), m10,
      dynamics::rest_positions(cell, m10));
  const dynamics::RunOutcome restarted = run(scene_text(10, 0.2), "refine_restarted", &start);
  ASSERT_EQ(restarted.status, dynamics::RunStatus::complete) << restarted.failure;
  const double stayed = std::abs(coarse.final.D - fine.final.D);
  const double refined = std::abs(restarted.final.D - fine.final.D);
  const double shape = (restarted.final_x - fine.final_x).cwiseAbs().maxCoeff();
  std::printf(
      "D(0.4): (6,10) %.10f, (6,8) %.10f, refined at 0.2 %.10f; |refined - (6,10)| %.2e, nodes "
      "%.2e, |(6,8) - (6,10)| %.2e\n",
      fine.final.D, coarse.final.D, restarted.final.D, refined, shape, stayed);
  EXPECT_LT(refined, stayed);
  EXPECT_LT(refined, tol::kRefinedRestartD);
  EXPECT_LT(shape, tol::kRefinedRestartNodes);
}

// The normal erythrocyte at rest on (10,6), moved to (10,8). By its displacement it is the finer
// mesh's rest shape exactly, so it carries no load. The shape itself, interpolated, carries the
// (10,6) interpolant of the biconcave shape, whose strain against the (10,8) rest shape loads the
// membrane with tensions that the coarse run never had.
TEST(RefinedRestart, ARestingCellStaysAtRestOnTheFinerMesh) {
  const config::CellConfig cell;  // normal, tilted 20 degrees in the shear plane
  const geometry::SurfaceMesh m6(geometry::Topology::with_elements(10), 6),
      m8(geometry::Topology::with_elements(10), 8);
  const Eigen::Matrix3Xd rest6 = dynamics::rest_positions(cell, m6),
                         rest8 = dynamics::rest_positions(cell, m8);
  const Eigen::Matrix3Xd moved =
      geometry::interpolate_displacement_to_mesh(m6, rest6, rest6, m8, rest8);
  EXPECT_EQ((moved - rest8).cwiseAbs().maxCoeff(), 0.0);

  const Eigen::Matrix3Xd by_shape = geometry::interpolate_to_mesh(m6, rest6, m8);
  const mechanics::ReferenceGeometry ref(m8, rest8);
  const mechanics::MembraneLaw law(mechanics::LawKind::skalak, 1.0);
  const auto tension = [&](const Eigen::Matrix3Xd& x) {
    const mechanics::MembraneState s = mechanics::compute_membrane_state(m8, ref, x, law, 0.0);
    return std::max(s.tension_max.cwiseAbs().maxCoeff(), s.tension_min.cwiseAbs().maxCoeff());
  };
  const double at_rest = tension(moved), spurious = tension(by_shape);
  std::printf(
      "(10,6) -> (10,8) at rest: max |tau| %.2e by the displacement, %.2e by the shape "
      "(node offset %.2e)\n",
      at_rest, spurious, (by_shape - rest8).cwiseAbs().maxCoeff());
  EXPECT_LT(at_rest, tol::kRestTension);
  EXPECT_GT(spurious, tol::kRefinedRestSpuriousTension);
}
