// A case that fails by a numerical failure is refined (instrument/protocol_run.cpp, run_case):
// the failure is forced here with an impossible area limit, so every attempt fails at once.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>

#include "instrument/protocol_config.hpp"
#include "instrument/protocol_run.hpp"
#include "io/h5file.hpp"

using namespace vekta;
namespace fs = std::filesystem;

namespace {

// Two stresses on one ramp; D_xy within 0.05 puts the cases on (10,4).
const char* kProtocol =
    "[sweep]\nshear_stress_Pa = [1.69, 3.0]\n[accuracy]\nD_xy_abs_tol = 0.05\nmax_points = 6\n";

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("vekta_refine_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

instrument::ProtocolRunOptions options(const fs::path& dir, const std::string& numerics) {
  instrument::ProtocolRunOptions o;
  o.output_path = (dir / "curve.h5").string();
  o.threads = 1;
  o.quiet = true;
  o.t_max = 0.002;
  o.case_numerics = numerics;
  return o;
}

}  // namespace

TEST(ProtocolRefinement, FailedCaseIsRefinedUpToMaxPointsAndKeepsEveryAttempt) {
  const fs::path dir = temp_dir();
  const instrument::ProtocolConfig p = instrument::parse_protocol(kProtocol, "refine.toml");
  const std::vector<instrument::CaseResult> rs =
      instrument::run_protocol(p, options(dir, "area_drift = 1e-14\n"));
  ASSERT_EQ(rs.size(), 2u);
  for (const instrument::CaseResult& r : rs) {
    // (10,4) failed, (10,6) failed, and (10,8) is beyond max_points: the case ends failed on
    // (10,6), naming the failure, with the (10,4) attempt kept beside it.
    EXPECT_EQ(r.status, instrument::CaseStatus::failed);
    EXPECT_EQ(r.resolution.points, 6);
    EXPECT_NE(r.failure.find("area"), std::string::npos) << r.failure;
    EXPECT_NE(r.mesh_reason.find("(10,6): (10,4) failed at t = "), std::string::npos)
        << r.mesh_reason;
    // Each attempt failed at its first step, so the finer one starts as the case did: at rest
    // on the finer mesh, not from the coarse interpolant of it.
    EXPECT_EQ(r.start, "rest");
    EXPECT_NE(r.mesh_reason.find("restarted from its start"), std::string::npos) << r.mesh_reason;
    const fs::path kept = fs::path(r.run_file).parent_path() /
                          (fs::path(r.run_file).stem().string() + ".mesh_10x4.failed.h5");
    ASSERT_TRUE(fs::exists(kept));
    const io::H5File old(kept.string(), io::H5File::Mode::read_only);
    EXPECT_EQ(old.attribute("/", "status"), "incomplete");
    EXPECT_NE(old.attribute("/", "failure").find("area"), std::string::npos);
    const io::H5File now(r.run_file, io::H5File::Mode::read_only);
    EXPECT_EQ(static_cast<int>(now.read_doubles("/mesh/n_b")[0]), 6);
    EXPECT_EQ(now.attribute("/", "mesh_reason"), r.mesh_reason);
  }
  {
    const io::H5File curve((dir / "curve.h5").string(), io::H5File::Mode::read_only);
    for (double points : curve.read_doubles("/curve/mesh_points")) EXPECT_EQ(points, 6.0);
  }
  // Without the forced failure a re-run keeps each case on the mesh it was refined to and
  // resumes it there (the resolution rule alone would say (10,4)).
  const std::vector<instrument::CaseResult> again = instrument::run_protocol(p, options(dir, ""));
  for (const instrument::CaseResult& r : again) {
    EXPECT_EQ(r.status, instrument::CaseStatus::complete) << r.failure;
    EXPECT_EQ(r.resolution.points, 6);
    EXPECT_NE(r.mesh_reason.find("(10,4) failed"), std::string::npos) << r.mesh_reason;
  }
  fs::remove_all(dir);
}

TEST(ProtocolRefinement, CaseOnTheRuleMeshSaysWhy) {
  const fs::path dir = temp_dir();
  const instrument::ProtocolConfig p = instrument::parse_protocol(
      "[sweep]\nshear_stress_Pa = [1.69]\n[accuracy]\nD_xy_abs_tol = 0.05\n", "rule.toml");
  const std::vector<instrument::CaseResult> rs = instrument::run_protocol(p, options(dir, ""));
  ASSERT_EQ(rs.size(), 1u);
  EXPECT_EQ(rs[0].status, instrument::CaseStatus::complete) << rs[0].failure;
  EXPECT_EQ(rs[0].mesh_reason, "(10,4): the resolution rule for D_xy within 0.05");
  fs::remove_all(dir);
}

// An area limit that the first steps on (10,4) exceed (2.1e-10) and those on (10,6) do not
// (8.5e-11; measured at 1.69 Pa, t = 0.002, under RKC, which the protocol sets for the limit to
// hold): the case is refined once and completes. A longer
// sweep (without the limit) then reuses it on (10,6), and its next case continues the ramp on
// (10,6) from its final shape; a third run reuses both.
TEST(ProtocolRefinement, RefinedCaseCompletesAndTheRampContinuesOnItsMesh) {
  const fs::path dir = temp_dir();
  const char* accuracy = "[accuracy]\nD_xy_abs_tol = 0.05\nmax_points = 6\ntime_scheme = \"rkc\"\n";
  const instrument::ProtocolConfig one = instrument::parse_protocol(
      std::string("[sweep]\nshear_stress_Pa = [1.69]\n") + accuracy, "one.toml");
  const std::vector<instrument::CaseResult> first =
      instrument::run_protocol(one, options(dir, "area_drift = 1.5e-10\n"));
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].status, instrument::CaseStatus::complete) << first[0].failure;
  EXPECT_EQ(first[0].resolution.points, 6);
  EXPECT_EQ(first[0].start, "rest");
  EXPECT_NE(first[0].mesh_reason.find("(10,6): (10,4) failed at t = "), std::string::npos)
      << first[0].mesh_reason;

  const instrument::ProtocolConfig two = instrument::parse_protocol(
      std::string("[sweep]\nshear_stress_Pa = [1.69, 1.8]\n") + accuracy, "two.toml");
  const std::vector<instrument::CaseResult> rs = instrument::run_protocol(two, options(dir, ""));
  ASSERT_EQ(rs.size(), 2u);
  EXPECT_EQ(rs[0].status, instrument::CaseStatus::reused);
  EXPECT_EQ(rs[0].resolution.points, 6);
  EXPECT_EQ(rs[1].status, instrument::CaseStatus::complete) << rs[1].failure;
  EXPECT_EQ(rs[1].resolution.points, 6);
  EXPECT_EQ(rs[1].start, "ramp from case 0");
  EXPECT_NE(rs[1].mesh_reason.find("continues the ramp from case 0"), std::string::npos)
      << rs[1].mesh_reason;
  const std::vector<instrument::CaseResult> again = instrument::run_protocol(two, options(dir, ""));
  for (size_t k = 0; k < again.size(); ++k) {
    EXPECT_EQ(again[k].status, instrument::CaseStatus::reused);
    EXPECT_EQ(again[k].resolution.points, 6);
    EXPECT_EQ(again[k].mesh_reason, rs[k].mesh_reason);
    EXPECT_EQ(again[k].steady.D_xy_mean, rs[k].steady.D_xy_mean);
  }
  fs::remove_all(dir);
}
