// Validation of capsule dynamics against theory and published numerics (issue 4).
// Slow: run with `ctest --test-dir build -L validation` (scripts/validate.sh), not in CI.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "config/scene_config.hpp"
#include "convergence.hpp"
#include "dynamics/simulation.hpp"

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
};

dynamics::RunOutcome run(const Capsule& c) {
  const std::string text =
      "[cell]\nshape = \"sphere\"\nlaw = \"" + c.law + "\"\nC = " + std::to_string(c.C) +
      "\ntilt_deg = 0.0\n[flow]\ntype = \"" + c.flow + "\"\ncapillary_number = " +
      std::to_string(c.ca) + "\nviscosity_ratio = " + std::to_string(c.lambda) +
      "\n[mesh]\nelements = " + std::to_string(c.ne) + "\npoints = " + std::to_string(c.nb) +
      "\n[time]\nt_end = " + std::to_string(c.t_end) + "\ndt = " + std::to_string(c.dt) +
      "\nscheme = \"" + c.scheme + "\"\ntolerance = 1e-6\n[output]\nframe_interval = 1000.0\n"
      "checkpoint_interval = 1000.0\n";
  const fs::path out = fs::temp_directory_path() / ("vekta_validate_" + std::to_string(::getpid()) + ".h5");
  dynamics::Simulation sim(config::parse_scene(text, "validate.toml"));
  dynamics::RunOptions opt;
  opt.output_path = out.string();
  opt.quiet = true;
  dynamics::RunOutcome r = sim.run(opt);
  fs::remove(out);
  return r;
}

/// Leading-order steady Taylor deformation per unit Ca in simple shear (validation.md §D):
/// (5/4)(2+3C)/(1+2C) for Skalak, 25/12 for neo-Hookean [BarthesBiesel1981].
double small_deformation_slope(const std::string& law, double C) {
  return law == "skalak" ? 1.25 * (2.0 + 3.0 * C) / (1.0 + 2.0 * C) : 25.0 / 12.0;
}

}  // namespace

TEST(SmallDeformation, TaylorDeformationPerCaMatchesTheoryAndDeviationIsLinearInCa) {
  struct Law {
    std::string name;
    double C;
  };
  for (const Law& law : {Law{"neo_hookean", 1.0}, Law{"skalak", 1.0}, Law{"skalak", 10.0}})
    for (const std::string flow : {"shear", "extensional"}) {
      const double theory = small_deformation_slope(law.name, law.C) * (flow == "shear" ? 1 : 2);
      double dev[2];
      int k = 0;
      for (double ca : {0.01, 0.02}) {
        Capsule c;
        c.law = law.name;
        c.C = law.C;
        c.flow = flow;
        c.ca = ca;
        // Steady after a few relaxation times ~ Ca; the step is bounded by Ca dx_min (eq. 3.6).
        c.t_end = 0.4;
        c.nb = 8;
        c.scheme = "adaptive";
        c.dt = 1e-4;
        const dynamics::RunOutcome r = run(c);
        ASSERT_EQ(r.status, "complete") << r.failure;
        dev[k++] = r.final.D / ca / theory - 1.0;
        std::printf("%s C=%g %s Ca=%.2f: D/Ca = %.5f, theory %.5f, relative deviation %+.4f\n",
                    law.name.c_str(), law.C, flow.c_str(), ca, r.final.D / ca, theory, dev[k - 1]);
      }
      EXPECT_LT(std::abs(dev[0]), 0.03);
      // O(Ca) deviation: doubling Ca roughly doubles it.
      EXPECT_GT(std::abs(dev[1] / dev[0]), 1.4);
      EXPECT_LT(std::abs(dev[1] / dev[0]), 2.8);
    }
}

// Dissertation Fig. 3.7: Skalak C = 1, planar extension, Ca = 0.35, t = 0.15, N_E = 6.
TEST(SpectralConvergence, DeformationAtFixedTimeDecaysExponentiallyWithNB) {
  Capsule c;
  c.law = "skalak";
  c.flow = "extensional";
  c.ca = 0.35;
  c.t_end = 0.15;
  c.dt = 5e-4;
  c.nb = 16;
  const dynamics::RunOutcome ref = run(c);
  ASSERT_EQ(ref.status, "complete") << ref.failure;
  const double reference = ref.final.D;
  std::vector<double> n, err;
  for (int nb = 6; nb <= 14; nb += 2) {
    c.nb = nb;
    const dynamics::RunOutcome r = run(c);
    ASSERT_EQ(r.status, "complete") << r.failure;
    n.push_back(nb);
    err.push_back(std::abs(r.final.D / reference - 1.0));
    std::printf("N_B = %d: D(0.15) = %.10f, relative error %.3e\n", nb, r.final.D, err.back());
  }
  const double rate = vekta::testing::fitted_decay_rate(n, err, 1e-11);
  std::printf("reference D(0.15) = %.10f (N_B = 16); fitted rate %.3f decades per N_B\n", reference,
              rate);
  EXPECT_NEAR(reference, 0.14, 0.01);  // dissertation: D ≈ 0.14
  EXPECT_GT(rate, 0.3);
}

// validation.md §E: steady D of a neo-Hookean capsule in shear, λ = 1.
TEST(NeoHookeanShear, SteadyDeformationMatchesPublishedNumerics) {
  struct Target {
    double ca, lo, hi;  // band spanned by Ramanujan & Pozrikidis 1998 and Doddi & Bagchi 2008, ±0.01
  };
  for (const Target& t : {Target{0.075, 0.140, 0.173}, Target{0.15, 0.251, 0.289}}) {
    Capsule c;
    c.ca = t.ca;
    c.t_end = 12.0;
    c.scheme = "adaptive";
    c.dt = 1e-3;
    const dynamics::RunOutcome r = run(c);
    ASSERT_EQ(r.status, "complete") << r.failure;
    std::printf("neo-Hookean shear Ca = %.3f: D(t=12) = %.4f (band %.3f-%.3f), steps %ld, %.0f s\n",
                t.ca, r.final.D, t.lo, t.hi, r.steps, r.wall_seconds);
    EXPECT_GT(r.final.D, t.lo);
    EXPECT_LT(r.final.D, t.hi);
  }
}
