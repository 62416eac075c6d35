// Validation of capsule dynamics against theory and published numerics (issue 4).
// Slow: run with `ctest --test-dir build -L validation` (scripts/validate.sh), not in CI.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "config/scene_config.hpp"
#include "convergence.hpp"
#include "dynamics/simulation.hpp"
#include "io/h5file.hpp"
#include "tolerances.hpp"

using namespace vekta;
namespace fs = std::filesystem;

namespace {

struct Capsule {
  std::string law = "neo_hookean";
  double C = 1.0;
  std::string flow = "shear";
  double lambda = 1.0, ca = 0.1, t_end = 1.0, dt = 1e-3;
  int ne = 6, nb = 10;
  std::string scheme = "rk4";
  int singular_radial = 0,
      singular_angular = 0;    // Duffy rule: 0, 0 the default sized rule (stokes/options.hpp)
  double hinge_penalty = 0.0;  // [numerics] hinge_penalty (mechanics/membrane.hpp)
};

/// Runs a scene; the run file is removed unless `keep` names where it was written.
dynamics::RunOutcome run_text(const std::string& text, std::string* keep = nullptr) {
  const fs::path out =
      fs::temp_directory_path() / ("vekta_validate_" + std::to_string(::getpid()) + ".h5");
  dynamics::Simulation sim(config::parse_scene(text, "validate.toml"));
  dynamics::RunOptions opt;
  opt.output_path = out.string();
  opt.quiet = true;
  dynamics::RunOutcome r = sim.run(opt);
  if (keep) {
    *keep = out.string();
  } else {
    fs::remove(out);
  }
  return r;
}

std::string scene_text(const Capsule& c) {
  const std::string text =
      "[cell]\nshape = \"sphere\"\nlaw = \"" + c.law + "\"\nC = " + std::to_string(c.C) +
      "\ntilt_deg = 0.0\n[flow]\ntype = \"" + c.flow +
      "\"\ncapillary_number = " + std::to_string(c.ca) +
      "\nviscosity_ratio = " + std::to_string(c.lambda) +
      "\n[mesh]\nelements = " + std::to_string(c.ne) + "\npoints = " + std::to_string(c.nb) +
      "\n[time]\nt_end = " + std::to_string(c.t_end) + "\ndt = " + std::to_string(c.dt) +
      "\nscheme = \"" + c.scheme + "\"\ntolerance = 1e-6\n[numerics]\n" +
      (c.singular_radial > 0
           ? "singular_radial = " + std::to_string(c.singular_radial) +
                 "\nsingular_angular = " + std::to_string(c.singular_angular) + "\n"
           : std::string()) +
      "hinge_penalty = " + std::to_string(c.hinge_penalty) +
      "\n[output]\nframe_interval = 1000.0\ncheckpoint_interval = 1000.0\n";
  return text;
}

dynamics::RunOutcome run(const Capsule& c) {
  return run_text(scene_text(c));
}

/// Leading-order steady Taylor deformation per unit Ca in simple shear (docs/validation.md §D):
/// (5/4)(2+3C)/(1+2C) for Skalak, 25/12 for neo-Hookean [BarthesBiesel1981].
double small_deformation_slope(const std::string& law, double C) {
  return law == "skalak" ? 1.25 * (2.0 + 3.0 * C) / (1.0 + 2.0 * C) : 25.0 / 12.0;
}

}  // namespace

// docs/validation.md §D. Leading-order theory: D/Ca -> slope (shear) or 2 slope (planar extension)
// as Ca -> 0, independent of the viscosity ratio.
//
// What limits the measurement (docs/validation.md §D″):
// - The membrane relaxes on a time ~Ca (units of 1/G): D/Ca is steady to 1e-4 by t = 40 Ca.
// - The steady tension field is partly compressive (tau_min ~ -4 Ca in extension), and a
//   membrane without bending stiffness buckles there. The buckling grows at a rate that does
//   not depend on Ca but rises with resolution (onset t = 1.0, 0.55, 0.48 at N_B = 6, 8, 10,
//   Ca = 0.02, neo-Hookean extension), so at Ca = 0.02 it overtakes the relaxation. The C0
//   hinge penalty k = 0.05 (zero on a C1 surface) delays the onset to t ~ 1.0 at N_B = 8 and
//   changes the relaxed D/Ca by < 1e-4 at Ca = 0.005, 0.01; the runs use it and stop at 40 Ca.
// - Symmetry makes the relative deviation from the leading order O(Ca²), not O(Ca): flow
//   reversal maps planar extension onto itself turned by 90 degrees about z, and simple shear
//   onto its mirror image x -> -x, so D is odd in Ca in both flows. The test asserts that it
//   shrinks at least linearly with Ca, that it does so as Ca² (dev(0.02)/dev(0.01) in [3, 5];
//   measured 3.5-4.5), and that the Ca -> 0 limit of dev = a + c2 Ca² + c4 Ca⁴ through
//   Ca = 0.005, 0.01, 0.02, the discretization and unrelaxed part |a|, is below 2e-4
//   (measured <= 5e-5 for all six law/flow pairs).
TEST(SmallDeformation, TaylorDeformationPerCaMatchesTheoryAndDeviationVanishesWithCa) {
  struct Law {
    std::string name;
    double C;
  };
  for (const Law& law : {Law{"neo_hookean", 1.0}, Law{"skalak", 1.0}, Law{"skalak", 10.0}})
    for (const std::string flow : {"shear", "extensional"}) {
      const double theory = small_deformation_slope(law.name, law.C) * (flow == "shear" ? 1 : 2);
      const double cas[3] = {0.005, 0.01, 0.02};
      double dev[3];
      for (int k = 0; k < 3; ++k) {
        Capsule c;
        c.law = law.name;
        c.C = law.C;
        c.flow = flow;
        c.ca = cas[k];
        c.t_end = 40.0 * cas[k];
        c.nb = 8;
        c.scheme = "adaptive";
        c.dt = 1e-4;
        c.hinge_penalty = 0.05;
        const dynamics::RunOutcome r = run(c);
        ASSERT_EQ(r.status, dynamics::RunStatus::complete) << r.failure;
        dev[k] = r.final.D / cas[k] / theory - 1.0;
        std::printf(
            "%s C=%g %s Ca=%.3f (t=%.2f): D/Ca = %.5f, theory %.5f, relative deviation %+.5f\n",
            law.name.c_str(), law.C, flow.c_str(), cas[k], c.t_end, r.final.D / cas[k], theory,
            dev[k]);
      }
      // Newton form of the quadratic in x = Ca² through the three points, evaluated at x = 0.
      double x[3];
      for (int k = 0; k < 3; ++k) x[k] = cas[k] * cas[k];
      const double d01 = (dev[1] - dev[0]) / (x[1] - x[0]);
      const double d12 = (dev[2] - dev[1]) / (x[2] - x[1]);
      const double d012 = (d12 - d01) / (x[2] - x[0]);
      const double limit = dev[0] - d01 * x[0] + d012 * x[0] * x[1];
      std::printf(
          "  -> dev(0.02)/dev(0.01) = %.3f (2 if O(Ca), 4 if O(Ca^2)); Ca -> 0 limit %+.6f\n",
          dev[2] / dev[1], limit);
      EXPECT_LT(std::abs(dev[1]), 0.03);  // D/Ca within 3 % of theory at Ca = 0.01
      EXPECT_LT(std::abs(dev[2]), 0.10);  // and within 10 % at Ca = 0.02
      EXPECT_GT(dev[1] / dev[0], 2.0);    // the deviation shrinks at least linearly with Ca ...
      EXPECT_GT(dev[2] / dev[1], 3.0);    // ... and as Ca², as the symmetry requires
      EXPECT_LT(dev[2] / dev[1], 5.0);
      EXPECT_LT(std::abs(limit), 2e-4);  // the leading-order theory is recovered as Ca -> 0
    }
}

// Dissertation Fig. 3.7: Skalak C = 1, planar extension, Ca = 0.35, t = 0.15, N_E = 6. The
// reference is N_B = 16; every run uses the default Duffy rule, sized with N_B (issue 12;
// duffy_rule.hpp). With the fixed 10 x 6 rule of before the error floored at ~1e-6 (measured
// 3e-7..1.7e-6 for N_B = 8..14; docs/validation.md §D); the sized rule must carry the
// exponential decay down to 1e-9.
TEST(SpectralConvergence, DeformationAtFixedTimeDecaysExponentiallyWithNB) {
  Capsule c;
  c.law = "skalak";
  c.flow = "extensional";
  c.ca = 0.35;
  c.t_end = 0.15;
  c.dt = 5e-4;
  c.nb = 16;
  const dynamics::RunOutcome ref = run(c);
  ASSERT_EQ(ref.status, dynamics::RunStatus::complete) << ref.failure;
  const double reference = ref.final.D;
  std::printf("reference D(0.15) = %.12f (N_B = 16, default Duffy rule)\n", reference);
  EXPECT_NEAR(reference, 0.14, tol::kOneUnitIn2Decimals);  // dissertation: D ≈ 0.14
  std::vector<double> n, err;
  for (int nb = 6; nb <= 14; nb += 2) {
    c.nb = nb;
    const dynamics::RunOutcome r = run(c);
    ASSERT_EQ(r.status, dynamics::RunStatus::complete) << r.failure;
    n.push_back(nb);
    err.push_back(std::abs(r.final.D / reference - 1.0));
    std::printf("default Duffy rule, N_B = %d: D(0.15) = %.12f, relative error %.3e, %.0f s\n", nb,
                r.final.D, err.back(), r.wall_seconds);
    std::fflush(stdout);
  }
  // Measured 6.8e-5, 2.7e-7, 2.6e-9, 1.3e-12, 1.6e-12 for N_B = 6..14: N_B = 12 and 14 are at the
  // reference's own level (kSpectralReferenceLevel), so the rate is fitted and the decay checked
  // above it.
  const double rate = vekta::testing::fitted_decay_rate(n, err, tol::kSpectralReferenceLevel);
  std::printf("default Duffy rule: fitted rate %.3f decades per N_B above %.0e\n", rate,
              tol::kSpectralReferenceLevel);
  EXPECT_GT(rate, tol::kSpectralConvergenceRate);
  for (size_t k = 1; k < err.size(); ++k) {
    if (err[k - 1] > tol::kSpectralReferenceLevel) {
      EXPECT_LT(err[k], err[k - 1]) << "N_B " << n[k];
    }
    if (n[k] >= 12) {
      EXPECT_LT(err[k], 1e-9) << "N_B " << n[k];  // down to 1e-9 (issue 12)
    }
  }
}

// The volume leak of a long run (docs/validation.md §J): neo-Hookean capsule in planar
// extension, Ca = 0.2, (6,10), adaptive 1e-6, steady from t ≈ 6. At a steady shape the volume
// should not change; the BIE's quadrature error makes it drift linearly. Measured with the
// fixed rules of before: -5.7e-4 V per unit time (10 x 6) and -3.5e-5 (20 x 12), slope over
// t = 4-8. Asserted with the default (sized) rule.
TEST(VolumeLeak, NeoHookeanExtensionCa02LeaksLessThanTheOldDefaultRule) {
  Capsule c;
  c.law = "neo_hookean";
  c.flow = "extensional";
  c.ca = 0.2;
  c.t_end = 8.0;
  c.scheme = "adaptive";
  c.nb = 10;
  std::string path;
  const dynamics::RunOutcome r = run_text(scene_text(c), &path);
  ASSERT_EQ(r.status, dynamics::RunStatus::complete) << r.failure;
  const io::H5File h5(path, io::H5File::Mode::read_only);
  const std::vector<double> t = h5.read_doubles("/timeseries/t"),
                            dv = h5.read_doubles("/timeseries/volume_error");
  fs::remove(path);
  // Least-squares slope of the volume error over t in [4, 8].
  double st = 0, sv = 0, stt = 0, stv = 0;
  int m = 0;
  for (size_t k = 0; k < t.size(); ++k) {
    if (t[k] < 4.0) continue;
    st += t[k];
    sv += dv[k];
    stt += t[k] * t[k];
    stv += t[k] * dv[k];
    ++m;
  }
  ASSERT_GT(m, 3);
  const double slope = (m * stv - st * sv) / (m * stt - st * st);
  std::printf(
      "neo-Hookean extension Ca 0.2 (6,10): leak %.3e V per unit time (t = 4-8), D(8) = %.5f, "
      "volume error %.2e, %ld steps, %.0f s\n",
      slope, r.final.D, r.final.volume_error, r.steps, r.wall_seconds);
  EXPECT_LT(std::abs(slope), tol::kVolumeLeakRate);
}

// docs/validation.md §E: steady D of a neo-Hookean capsule in shear, λ = 1.
TEST(NeoHookeanShear, SteadyDeformationMatchesPublishedNumerics) {
  struct Target {
    double ca, lo,
        hi;  // band spanned by Ramanujan & Pozrikidis 1998 and Doddi & Bagchi 2008, ±0.01
  };
  for (const Target& t : {Target{0.075, 0.140, 0.173}, Target{0.15, 0.251, 0.289}}) {
    Capsule c;
    c.ca = t.ca;
    c.t_end = 12.0;
    c.scheme = "adaptive";
    c.dt = 1e-3;
    const dynamics::RunOutcome r = run(c);
    ASSERT_EQ(r.status, dynamics::RunStatus::complete) << r.failure;
    std::printf("neo-Hookean shear Ca = %.3f: D(t=12) = %.4f (band %.3f-%.3f), steps %ld, %.0f s\n",
                t.ca, r.final.D, t.lo, t.hi, r.steps, r.wall_seconds);
    EXPECT_GT(r.final.D, t.lo);
    EXPECT_LT(r.final.D, t.hi);
  }
}

// Issue 4: with no flow a capsule stays put over 10^4 steps. The prestressed sphere (alpha =
// 0.05, a uniform isotropic tension) is the non-trivial case: its load is a uniform normal
// traction, whose exact velocity is zero; the discrete one is the BIE's quadrature error (a
// near-uniform normal velocity u_n ~ 4e-7 at N_B = 8), so the volume creeps linearly,
// |ΔV/V| ≈ 3 u_n t, and no mode may grow. Asserted: the shape stays within 1e-5, the creep
// is linear (the change over the second half of the run is within 10 % of the first half's;
// a growing mode would make it larger), and of the size 3 t max|u| that the solved velocity
// (the last one, in the checkpoint) implies. Measured (N_B = 8, 10^4 RK4 steps, t = 10):
// |ΔL| = |ΔS| = 4.0e-6, ΔV/V = 6.18e-6 + 5.87e-6 over the two halves, max|u| = 3.9e-7.
TEST(QuiescentCapsule, PrestressedSphereStaysPutOverTenThousandSteps) {
  const std::string text =
      "[cell]\nshape = \"sphere\"\nlaw = \"skalak\"\nC = 1.0\n[flow]\ntype = \"quiescent\"\n"
      "capillary_number = 0.1\nviscosity_ratio = 1.0\n[prestress]\nmode = \"fixed\"\nalpha = 0.05\n"
      "[mesh]\nelements = 6\npoints = 8\n[time]\nt_end = 10.0\ndt = 1e-3\nscheme = \"rk4\"\n"
      "[output]\nframe_interval = 1000.0\ncheckpoint_interval = 1000.0\n";
  const fs::path out =
      fs::temp_directory_path() / ("vekta_quiescent_" + std::to_string(::getpid()) + ".h5");
  dynamics::Simulation sim(config::parse_scene(text, "quiescent.toml"));
  dynamics::RunOptions opt;
  opt.output_path = out.string();
  opt.quiet = true;
  const dynamics::RunOutcome r = sim.run(opt);
  ASSERT_EQ(r.status, dynamics::RunStatus::complete) << r.failure;
  const io::H5File h5(out.string(), io::H5File::Mode::read_only);
  const std::vector<double> t = h5.read_doubles("/timeseries/t"),
                            dv = h5.read_doubles("/timeseries/volume_error");
  const std::vector<double> u_end = h5.read_doubles("/checkpoint/u");  // the last velocity solved
  fs::remove(out);
  double u_max = 0.0;
  for (size_t k = 0; k + 2 < u_end.size(); k += 3)
    u_max = std::max(u_max, std::sqrt(u_end[k] * u_end[k] + u_end[k + 1] * u_end[k + 1] +
                                      u_end[k + 2] * u_end[k + 2]));
  const size_t half =
      static_cast<size_t>(std::lower_bound(t.begin(), t.end(), 0.5 * t.back()) - t.begin());
  const double first = dv[half] - dv[0], second = dv.back() - dv[half];
  std::printf(
      "quiescent prestressed sphere: %ld steps, |dL| %.2e, |dS| %.2e, volume error %.3e (first "
      "half "
      "%.3e, second %.3e), max|u| %.2e, centroid %.2e, %.0f s\n",
      r.steps, std::abs(r.final.L - r.initial.L), std::abs(r.final.S - r.initial.S),
      r.final.volume_error, first, second, u_max, r.final.centroid.norm(), r.wall_seconds);
  EXPECT_GE(r.steps, 10000);
  EXPECT_LT(std::abs(r.final.L - r.initial.L), 1e-5);
  EXPECT_LT(std::abs(r.final.S - r.initial.S), 1e-5);
  EXPECT_LT(std::abs(second - first), 0.1 * std::abs(first));  // linear creep, no growth
  // The creep is the size the solved velocity implies: 3 t max|u| (measured ratio 1.03, above
  // 1 because the velocity was ~5 % larger early in the run and the volume is measured on the
  // interpolated surface); a factor 2 leaves room for both.
  EXPECT_LT(std::abs(r.final.volume_error), 2.0 * 3.0 * t.back() * u_max);
  EXPECT_LT(r.final.centroid.norm(), 1e-8);
}
