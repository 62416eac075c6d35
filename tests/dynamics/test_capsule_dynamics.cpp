// Short runs of the full SBE dynamics (mechanics + smoothing + BIE + RK4) at coarse resolution.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "config/scene_config.hpp"
#include "dynamics/run_file.hpp"
#include "dynamics/simulation.hpp"
#include "io/h5file.hpp"
#include "tolerances.hpp"

using namespace vekta;
namespace fs = std::filesystem;

namespace {

std::string scene_text(const std::string& flow, double lambda, double ca, double t_end, double dt,
                       int ne = 6, int nb = 8) {
  return "[cell]\nshape = \"sphere\"\nlaw = \"neo_hookean\"\ntilt_deg = 0.0\n"
         "[flow]\ntype = \"" +
         flow + "\"\ncapillary_number = " + std::to_string(ca) +
         "\nviscosity_ratio = " + std::to_string(lambda) +
         "\n[mesh]\nelements = " + std::to_string(ne) + "\npoints = " + std::to_string(nb) +
         "\n[time]\nt_end = " + std::to_string(t_end) + "\ndt = " + std::to_string(dt) +
         "\n[output]\nframe_interval = 100.0\ncheckpoint_interval = 100.0\n";
}

fs::path temp_file(const std::string& stem) {
  return fs::temp_directory_path() /
         (stem + "_" + std::to_string(::getpid()) + "_" +
          ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".h5");
}

dynamics::RunOutcome run(const std::string& text, const fs::path& out) {
  dynamics::Simulation sim(config::parse_scene(text, "test.toml"));
  dynamics::RunOptions opt;
  opt.output_path = out.string();
  opt.quiet = true;
  return sim.run(opt);
}

/// run() into a temporary results file that is removed afterwards (only the outcome is kept).
dynamics::RunOutcome run_discarding(const std::string& text, const std::string& stem) {
  const fs::path out = temp_file(stem);
  dynamics::RunOutcome r = run(text, out);
  fs::remove(out);
  return r;
}

}  // namespace

// A sphere at rest in its reference shape carries no load: it must stay put to round-off.
TEST(QuiescentCapsule, UnloadedSphereStaysPutToRoundOff) {
  const dynamics::RunOutcome r =
      run_discarding(scene_text("quiescent", 1.0, 1.0, 0.02, 1e-3, 6, 6), "quiescent0");
  ASSERT_EQ(r.status, dynamics::RunStatus::complete) << r.failure;
  EXPECT_EQ(r.steps, 20);
  EXPECT_LT(std::abs(r.final.L - r.initial.L), tol::kUnloadedSphere);
  EXPECT_LT(std::abs(r.final.volume_error), tol::kUnloadedSphere);
}

// A prestressed sphere at rest carries a uniform isotropic tension, i.e. a uniform normal
// load, whose single layer vanishes on a sphere (docs/method.md §5): it stays put up to the
// BIE discretization error, which at N_B = 8 gives |u| ~ 2e-6 (measured over 500 steps).
TEST(QuiescentCapsule, PrestressedSphereStaysPut) {
  std::string text = scene_text("quiescent", 1.0, 1.0, 0.02, 1e-3, 6, 8);
  text.replace(text.find("[mesh]"), 6, "[prestress]\nmode = \"fixed\"\nalpha = 0.05\n[mesh]");
  const dynamics::RunOutcome r = run_discarding(text, "quiescent");
  ASSERT_EQ(r.status, dynamics::RunStatus::complete) << r.failure;
  EXPECT_LT(std::abs(r.final.L - r.initial.L), tol::kPrestressedSphere);
  EXPECT_LT(std::abs(r.final.S - r.initial.S), tol::kPrestressedSphere);
  EXPECT_LT(std::abs(r.final.volume_error), tol::kPrestressedSphere);
  EXPECT_LT(r.final.centroid.norm(), tol::kPrestressedCentroid);
}

// docs/method.md §5: a spherical capsule starts deforming at dD/dt(0) = 5/(2(2λ+3)) in simple
// shear, the interior strain rate of Bilby, Eshelby & Kundu 1975.
TEST(InitialDeformationRate, MatchesEshelbyForThreeViscosityRatios) {
  for (double lambda : {0.1, 1.0, 5.0}) {
    const double t = 0.01;
    const dynamics::RunOutcome r =
        run_discarding(scene_text("shear", lambda, 1.0, t, 2e-3, 6, 6), "rate");
    ASSERT_EQ(r.status, dynamics::RunStatus::complete) << r.failure;
    const double expected = 5.0 / (2.0 * (2.0 * lambda + 3.0));
    // D(t) = rate t + O(t^2/Ca): at t = 0.01, Ca = 1 the relative deviation is ~1e-2.
    EXPECT_NEAR(r.final.D / t, expected, tol::kInitialDeformationRate * expected)
        << "lambda = " << lambda;
  }
}

TEST(CapsuleRun, CheckpointResumeMatchesUninterruptedRun) {
  const std::string text = scene_text("extensional", 1.0, 0.2, 0.02, 2e-3, 6, 6);
  std::string with_ckpt = text;
  with_ckpt.replace(with_ckpt.find("checkpoint_interval = 100.0"), 27,
                    "checkpoint_interval = 0.01");
  const fs::path a = temp_file("full"), b = temp_file("part");
  const dynamics::RunOutcome full = run(with_ckpt, a);
  ASSERT_EQ(full.status, dynamics::RunStatus::complete);
  // A run stopped after its first checkpoint (t = 0.01), then resumed to t = 0.02.
  std::string part = with_ckpt;
  part.replace(part.find("t_end = "), std::string("t_end = 0.020000").size(), "t_end = 0.010000");
  ASSERT_EQ(run(part, b).status, dynamics::RunStatus::complete);
  {
    // Put back the full t_end in the stored scene so that resume continues to 0.02.
    io::H5File h5(b.string(), io::H5File::Mode::read_write);
    H5Ldelete(h5.id(), "/scene/text", H5P_DEFAULT);
    h5.write_string("/scene/text", with_ckpt);
  }
  dynamics::Simulation sim(config::parse_scene(with_ckpt, "resume.toml"));
  dynamics::RunOptions opt;
  opt.output_path = b.string();
  opt.resume = true;
  opt.quiet = true;
  const dynamics::RunOutcome resumed = sim.run(opt);
  ASSERT_EQ(resumed.status, dynamics::RunStatus::complete);
  EXPECT_DOUBLE_EQ(resumed.final.t, full.final.t);
  EXPECT_NEAR(resumed.final.D, full.final.D, tol::kCheckpointResume);
  EXPECT_NEAR(resumed.final.L, full.final.L, tol::kCheckpointResume);
  io::H5File ha(a.string(), io::H5File::Mode::read_only),
      hb(b.string(), io::H5File::Mode::read_only);
  EXPECT_EQ(ha.rows("/timeseries/t"), hb.rows("/timeseries/t"));
  fs::remove(a);
  fs::remove(b);
}

// Results are deterministic for a fixed thread count: two identical runs agree bit for bit.
TEST(CapsuleRun, RepeatedRunIsBitwiseIdentical) {
  const std::string text = scene_text("shear", 0.5, 0.3, 0.004, 2e-3, 6, 6);
  const fs::path a = temp_file("det_a"), b = temp_file("det_b");
  const dynamics::RunOutcome ra = run(text, a), rb = run(text, b);
  fs::remove(a);
  fs::remove(b);
  ASSERT_EQ(ra.status, dynamics::RunStatus::complete);
  EXPECT_EQ(ra.final.D, rb.final.D);
  EXPECT_EQ(ra.final.L, rb.final.L);
  EXPECT_EQ(ra.final.tau_max, rb.final.tau_max);
  EXPECT_EQ(ra.final.gmres_iterations, rb.final.gmres_iterations);
}

// The solver sums every target in a fixed order and keeps GMRES and the LU serial, so its
// results do not depend on the number of threads: a protocol can hand a finished chain's
// threads to the running ones. An erythrocyte (symmetric solve, LU preconditioner, the area
// constraint) and a sphere in shear at λ = 0.5, each with 1 and 2 threads, bit for bit.
TEST(CapsuleRun, ResultsDoNotDependOnTheThreadCount) {
  const std::string rbc =
      "[cell]\nshape = \"biconcave\"\n[flow]\ncapillary_number = 1.5\n[mesh]\nelements = 10\n"
      "points = 5\n[time]\nt_end = 0.05\nscheme = \"adaptive\"\ntolerance = 1e-5\n"
      "[output]\nframe_interval = 100.0\ncheckpoint_interval = 100.0\n";
  for (const std::string& text : {rbc, scene_text("shear", 0.5, 0.3, 0.006, 2e-3, 6, 6)}) {
    const int threads = omp_get_max_threads();
    omp_set_num_threads(1);
    const dynamics::RunOutcome one = run_discarding(text, "threads1");
    omp_set_num_threads(2);
    const dynamics::RunOutcome two = run_discarding(text, "threads2");
    omp_set_num_threads(threads);
    ASSERT_EQ(one.status, dynamics::RunStatus::complete);
    EXPECT_EQ(one.steps, two.steps);
    EXPECT_EQ((one.final_x - two.final_x).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(one.final_alpha, two.final_alpha);
    EXPECT_EQ(one.final.D_xy, two.final.D_xy);
  }
}

// Every field of the steady-state analysis survives the results file (dynamics/run_file.hpp):
// a reused protocol case reads its averaging window back, not a default.
TEST(RunFile, SteadyStateRoundTripsEveryField) {
  analysis::SteadyState st;
  double v = 0.125;
  for (const analysis::SteadyField& f : analysis::kSteadyFields) st.*f.member = (v += 1.0);
  st.periods = 3;
  st.converged = true;
  st.regime = analysis::Regime::tank_treading;
  const fs::path path = temp_file("steady");
  {
    io::H5File h5(path.string(), io::H5File::Mode::create);
    dynamics::write_steady(h5, st);
  }
  const io::H5File h5(path.string(), io::H5File::Mode::read_only);
  const analysis::SteadyState back = dynamics::read_steady(h5);
  for (const analysis::SteadyField& f : analysis::kSteadyFields)
    EXPECT_EQ(back.*f.member, st.*f.member) << f.name;
  EXPECT_EQ(back.periods, 3);
  EXPECT_TRUE(back.converged);
  EXPECT_EQ(back.regime, analysis::Regime::tank_treading);
  fs::remove(path);
}

// [numerics] volume_correction removes the discrete velocity's net normal flux with the quadrature
// the volume is measured with, so the volume then changes only by the time-integration error:
// an ellipsoidal capsule in shear at λ = 0.1 on a coarse mesh ((6,6)), 0.2 time units of RK4.
TEST(VolumeCorrection, HoldsTheVolumeThatTheDiscreteFluxWouldDrift) {
  std::string text = scene_text("shear", 0.1, 0.5, 0.2, 2e-3, 6, 6);
  text.replace(text.find("shape = \"sphere\""), 16,
               "shape = \"ellipsoid\"\naxes = [1.3, 1.0, 0.7]");
  const dynamics::RunOutcome off = run_discarding(text, "volume");
  const dynamics::RunOutcome on =
      run_discarding(text + "[numerics]\nvolume_correction = true\n", "volume");
  ASSERT_EQ(off.status, dynamics::RunStatus::complete) << off.failure;
  ASSERT_EQ(on.status, dynamics::RunStatus::complete) << on.failure;
  EXPECT_GT(std::abs(off.final.volume_error), 1e-6);  // the discretisation's own flux error
  EXPECT_LT(std::abs(on.final.volume_error), 1e-3 * std::abs(off.final.volume_error));
  // The shape is otherwise the same.
  EXPECT_NEAR(on.final.D, off.final.D, tol::kVolumeCorrectionShape);
}

// A resting erythrocyte with no flow, in its reference shape. With the hinge penalty off, and
// with the penalty (k = 0.05) measured from the reference's own normal jumps (hinge_reference =
// "rest"), it carries no load and stays put to round-off. Measured from a flat edge (the
// default), the penalty relaxes the small jumps that the (10,4) interpolant of the Evans-Fung
// shape has at element edges, a shape change at the mesh's own resolution level
// (docs/validation.md §E: 1.4e-4 in L over t = 1 at (10,6)). The bending energy, measured from
// the reference's curvature, loads nothing at rest either.
TEST(QuiescentErythrocyte, StaysPutWithTheHingePenaltyMeasuredFromRest) {
  const std::string base =
      "[cell]\nshape = \"biconcave\"\n[flow]\ntype = \"quiescent\"\n[mesh]\nelements = 10\npoints "
      "= 4\n"
      "[time]\nt_end = 0.1\nscheme = \"rk4\"\ndt = 0.01\n"
      "[output]\nframe_interval = 100.0\ncheckpoint_interval = 100.0\n";
  const dynamics::RunOutcome off =
      run_discarding(base + "[numerics]\nhinge_penalty = 0.0\n", "rest_rbc");
  const dynamics::RunOutcome on =
      run_discarding(base + "[numerics]\nhinge_reference = \"rest\"\n", "rest_rbc");
  const dynamics::RunOutcome flat = run_discarding(base, "rest_rbc");
  const std::string bent =
      std::string(base).insert(base.find("[flow]"), "bending_modulus = 0.01\n");
  const dynamics::RunOutcome bending =
      run_discarding(bent + "[numerics]\nhinge_reference = \"rest\"\n", "rest_rbc");
  for (const dynamics::RunOutcome* r : {&off, &on, &bending}) {
    ASSERT_EQ(r->status, dynamics::RunStatus::complete) << r->failure;
    EXPECT_LT(std::abs(r->final.L - r->initial.L), tol::kRestErythrocyte);
    EXPECT_LT(std::abs(r->final.S - r->initial.S), tol::kRestErythrocyte);
    EXPECT_LT(std::abs(r->final.area_error), tol::kRestErythrocyte);
    EXPECT_LT(std::abs(r->final.volume_error), tol::kRestErythrocyte);
  }
  ASSERT_EQ(flat.status, dynamics::RunStatus::complete) << flat.failure;
  EXPECT_GT(std::abs(flat.final.L - flat.initial.L), 1e-7);  // the flat penalty does act at rest
  EXPECT_LT(std::abs(flat.final.L - flat.initial.L), tol::kFlatHingeRelaxation);
  EXPECT_LT(std::abs(flat.final.volume_error), tol::kCorrectedVolume);  // volume correction
}
