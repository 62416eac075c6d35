// Boundary integral identities of docs/method.md §5 and docs/validation.md §B,
// at N_E = 10, N_B = 10.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "stokes/kernels.hpp"
#include "stokes_fixtures.hpp"
#include "tolerances.hpp"

using namespace vekta;
using stokes::LinearFlow;

namespace {

constexpr double kPi = std::numbers::pi;

struct Case {
  geometry::SurfaceMesh mesh;
  mutable stokes::BoundaryIntegralSolver solver;  // a workspace: solving changes its state
  Eigen::Matrix3Xd x, zero;
  Case(int n_elements, int n_b, Eigen::Matrix3Xd (*shape)(const geometry::SurfaceMesh&))
      : mesh(geometry::Topology::with_elements(n_elements), n_b),
        solver(mesh),
        x(shape(mesh)),
        zero(Eigen::Matrix3Xd::Zero(3, mesh.n_nodes())) {}
};

Eigen::Matrix3Xd unit_sphere(const geometry::SurfaceMesh& m) {
  return stokes_test::sphere_nodes(m);
}
Eigen::Matrix3Xd tilted_ellipsoid(const geometry::SurfaceMesh& m) {
  return stokes_test::ellipsoid_nodes(m, geometry::tilt_in_shear_plane(20.0));
}

const Case& sphere_case() {
  static const Case c(10, 10, unit_sphere);
  return c;
}

double report(const char* what, double lambda, double err) {
  std::printf("[stokes] %-28s lambda %-4g error %.3e\n", what, lambda, err);
  return err;
}

}  // namespace

TEST(Kernels, StressletFluxFromInsideIsMinusEightPi) {
  // ∮ T(x - x0)·n dS = -8π I for x0 inside [Pozrikidis1992 eq. 2.3.19]; half of it, -4π I, is
  // the principal value on the surface used by the double layer.
  const geometry::SurfaceMesh mesh(geometry::Topology::with_elements(6), 12);
  const Eigen::Matrix3Xd x = stokes_test::sphere_nodes(mesh);
  const geometry::SurfaceQuadrature quad(mesh, 16);
  const geometry::SurfaceGeometry g = geometry::compute_quadrature_geometry(quad, x);
  const Eigen::Matrix3Xd xq = quad.values(x);
  const Eigen::Vector3d x0(0.2, -0.1, 0.15);
  Eigen::Matrix3d flux = Eigen::Matrix3d::Zero(), sflux = Eigen::Matrix3d::Zero();
  for (Eigen::Index q = 0; q < xq.cols(); ++q) {
    flux += stokes::stresslet_normal(Eigen::Vector3d(xq.col(q)) - x0, g.n.col(q)) * g.dS(q);
    sflux += stokes::stokeslet(Eigen::Vector3d(xq.col(q)) - x0) * g.dS(q);
  }
  EXPECT_LT((flux + 8.0 * kPi * Eigen::Matrix3d::Identity()).norm(), tol::kStokesKernelQuadrature);
  // ∮ S dS about an interior point of the unit sphere is (16π/3) I (independent of x0).
  EXPECT_LT((sflux - (16.0 * kPi / 3.0) * Eigen::Matrix3d::Identity()).norm(),
            tol::kStokesKernelQuadrature);
}

class ViscosityRatio : public ::testing::TestWithParam<double> {};
INSTANTIATE_TEST_SUITE_P(Stokes, ViscosityRatio, ::testing::Values(0.1, 1.0, 5.0));

TEST_P(ViscosityRatio, TranslationGivesUniformVelocity) {
  const Case& c = sphere_case();
  LinearFlow flow;
  flow.U = Eigen::Vector3d(1.0, 0.3, -0.2);
  const stokes::BieResult r = c.solver.solve(c.x, c.zero, flow, GetParam(), 1.0, &c.zero);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(report("translation", GetParam(), stokes_test::max_relative_error(r.u, flow.at(c.x))),
            tol::kStokesRigidMotion);
}

TEST_P(ViscosityRatio, RotationGivesRigidRotation) {
  const Case& c = sphere_case();
  const LinearFlow flow = stokes_test::rotation_flow(Eigen::Vector3d(0.2, 1.0, -0.5));
  const stokes::BieResult r = c.solver.solve(c.x, c.zero, flow, GetParam(), 1.0, &c.zero);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(report("rotation", GetParam(), stokes_test::max_relative_error(r.u, flow.at(c.x))),
            tol::kStokesRigidMotion);
}

TEST_P(ViscosityRatio, UniformNormalLoadOnSphereGivesZeroVelocity) {
  const Case& c = sphere_case();
  const geometry::SurfaceGeometry g = geometry::compute_first_order_geometry(c.mesh, c.x);
  const stokes::BieResult r = c.solver.solve(c.x, g.n, LinearFlow{}, GetParam(), 1.0, nullptr);
  // Scale: the single layer of |Δf| = 1 alone gives velocities of order 1/(1+λ).
  EXPECT_LT(report("uniform normal load", GetParam(),
                   r.u.colwise().norm().maxCoeff() * (1.0 + GetParam())),
            tol::kStokesSingleLayer);
}

TEST_P(ViscosityRatio, SphereInShearMatchesEshelby) {
  const Case& c = sphere_case();
  const double lambda = GetParam();
  const LinearFlow flow = stokes_test::shear_flow();
  const Eigen::Matrix3d E = 0.5 * (flow.grad + flow.grad.transpose());
  const Eigen::Matrix3d W = 0.5 * (flow.grad - flow.grad.transpose());
  // interior strain rate 5E/(2λ+3) [BilbyEshelbyKundu1975]
  const Eigen::Matrix3Xd exact = (5.0 / (2.0 * lambda + 3.0)) * E * c.x + W * c.x;
  const stokes::BieResult r = c.solver.solve(c.x, c.zero, flow, lambda, 1.0, nullptr);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(report("Eshelby shear", lambda, stokes_test::max_relative_error(r.u, exact)),
            tol::kStokesEshelby);
}

TEST_P(ViscosityRatio, SphereInPlanarExtensionMatchesEshelby) {
  const Case& c = sphere_case();
  const double lambda = GetParam();
  const LinearFlow flow = stokes_test::extension_flow();
  const Eigen::Matrix3Xd exact = (5.0 / (2.0 * lambda + 3.0)) * flow.grad * c.x;
  const stokes::BieResult r = c.solver.solve(c.x, c.zero, flow, lambda, 1.0, nullptr);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(report("Eshelby extension", lambda, stokes_test::max_relative_error(r.u, exact)),
            tol::kStokesEshelby);
}

TEST_P(ViscosityRatio, RigidSphereTractionGivesRigidRotation) {
  // A rigid force-free sphere in E·x + Ω×x carries f = -p n + 5 E·n (docs/validation.md §B, μ = 1).
  // Rigid motion solves the Stokes equations inside for every λ, so with Δf = f the BIE must
  // return u = Ω×x whatever λ is.
  const Case& c = sphere_case();
  LinearFlow flow = stokes_test::shear_flow();
  const Eigen::Matrix3d E = 0.5 * (flow.grad + flow.grad.transpose());
  const Eigen::Matrix3d W = 0.5 * (flow.grad - flow.grad.transpose());
  const geometry::SurfaceGeometry g = geometry::compute_first_order_geometry(c.mesh, c.x);
  const Eigen::Matrix3Xd load = -0.7 * g.n + 5.0 * E * g.n;
  const stokes::BieResult r = c.solver.solve(c.x, load, flow, GetParam(), 1.0, nullptr);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(
      report("rigid-sphere traction", GetParam(), stokes_test::max_relative_error(r.u, W * c.x)),
      tol::kStokesSingleLayer);
}

TEST_P(ViscosityRatio, EllipsoidTranslatesAndRotatesRigidly) {
  static const Case c(10, 12, tilted_ellipsoid);
  LinearFlow flow = stokes_test::rotation_flow(Eigen::Vector3d(0.3, -0.4, 1.0));
  flow.U = Eigen::Vector3d(0.5, -1.0, 0.2);
  const stokes::BieResult r = c.solver.solve(c.x, c.zero, flow, GetParam(), 1.0, &c.zero);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(report("ellipsoid rigid motion", GetParam(),
                   stokes_test::max_relative_error(r.u, flow.at(c.x))),
            tol::kStokesEllipsoidRigid);
}
