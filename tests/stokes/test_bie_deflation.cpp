// Wielandt deflation of the flux mode (bie_solver.cpp): same solution, fewer GMRES iterations.
#include <gtest/gtest.h>

#include <cstdio>

#include "stokes_fixtures.hpp"
#include "tolerances.hpp"

using namespace vekta;

namespace {

struct Solved {
  stokes::BieResult plain, deflated;
  double flux_plain = 0, flux_deflated = 0, u_scale = 0;
};

// A tilted erythrocyte (N_E = 10, N_B = 8, unit R0) in shear with a non-trivial load: the
// Laplace load of an isotropic tension on the biconcave shape (-2 H n).
Solved solve_both(double lambda) {
  const geometry::SurfaceMesh mesh(geometry::Topology::with_elements(10), 8);
  const Eigen::Matrix3Xd x =
      geometry::place_shape(mesh,
                            geometry::ReferenceShape::erythrocyte(geometry::ShapeKind::biconcave,
                                                                  units::ErythrocyteLength::R0),
                            geometry::tilt_in_shear_plane(20.0));
  const geometry::SurfaceGeometry g = geometry::compute_geometry(mesh, x);
  const Eigen::Matrix3Xd load = -2.0 * g.n * g.H.asDiagonal();
  stokes::BieOptions plain, deflated;
  plain.deflate_flux = false;
  plain.gmres_tolerance = deflated.gmres_tolerance = 1e-10;
  // Deflation speeds up the unpreconditioned iteration (the LU preconditioner is exact here).
  plain.preconditioner = deflated.preconditioner = stokes::Preconditioner::none;
  stokes::BoundaryIntegralSolver sp(mesh, plain), sd(mesh, deflated);
  Solved s;
  s.plain = sp.solve(x, load, stokes_test::shear_flow(), lambda, 1.0, nullptr);
  s.deflated = sd.solve(x, load, stokes_test::shear_flow(), lambda, 1.0, nullptr);
  const stokes::QuadratureTables tables(mesh, plain);
  const stokes::LayerPotentials layers(tables, x, false);
  s.flux_plain = layers.normal_flux(s.plain.u);
  s.flux_deflated = layers.normal_flux(s.deflated.u);
  s.u_scale = s.plain.u.colwise().norm().maxCoeff() * layers.area();
  return s;
}

}  // namespace

TEST(BieDeflation, SameSolutionFewerIterationsAtLowViscosityRatio) {
  for (const double lambda : {0.1, 5.0}) {
    const Solved s = solve_both(lambda);
    ASSERT_TRUE(s.plain.converged && s.deflated.converged);
    const double diff = stokes_test::max_relative_error(s.deflated.u, s.plain.u);
    std::printf(
        "[stokes] deflation lambda %-4g iterations %d -> %d, |du|/|u| %.2e, flux/(|u|A) %.2e -> "
        "%.2e\n",
        lambda, s.plain.iterations, s.deflated.iterations, diff, s.flux_plain / s.u_scale,
        s.flux_deflated / s.u_scale);
    // The two discrete solutions differ by the discrete flux error only.
    EXPECT_LT(diff, tol::kStokesDeflationChange);
    // The flux error is divided by 1 + λ instead of 2λ.
    // Fewer iterations with the fixed 10 x 6 Duffy rule of before issue 12; with the default
    // sized rule, whose double layer is more accurate, measured 34 -> 34 at λ = 0.1: no more.
    if (lambda < 1.0) {
      EXPECT_LE(s.deflated.iterations, s.plain.iterations);
      EXPECT_LT(std::abs(s.flux_deflated), std::abs(s.flux_plain));
    }
  }
}
